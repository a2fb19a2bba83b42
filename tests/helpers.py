"""Helpers shared by the tests (imported as ``from helpers import ...``;
fixtures live in ``conftest.py``)."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

from uavugv import (
    UAV,
    UGV,
    Fleet,
    FleetPlan,
    RoadNetwork,
    Scenario,
    verify,
)
from uavugv import plan as plan_mission
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive

#: The paper authors' own scenarios: where UAVUGV_PEER_SCENARIOS points
#: (.ci/run sets it where they are). Tests that read them skip when it is
#: not set or they are absent.
PEER = Path(os.environ.get("UAVUGV_PEER_SCENARIOS") or "/nonexistent")
#: Time limits that never bind, for tests that compare plans: the plan
#: then follows the counted budgets only (solutions, evaluations, legs
#: weighed), the same on every machine. With the defaults (a 10 s tour
#: cap, 2 s per sortie, 120 s in all) a machine a few times slower than
#: the one the defaults were set on stops on a clock, and plans differ.
UNBOUND = {
    "time_limit": 3600.0,
    "tour_time_limit": 600.0,
    "sortie_time_limit": 600.0,
}
#: A shorter meet-anywhere search (a fifth of the default evaluations),
#: for tests of properties that hold whatever the budget (best never
#: worse than its candidates, a seed giving one plan): the defaults are
#: the reference plans' to check.
SHORT_SEARCH = {"rendezvous_max_evals": 6000}
#: Fields of a plan file that hold wall times, which vary between runs.
TIMINGS = frozenset({"seconds", "compute_time"})


def near_and_far_scenario() -> Scenario:
    """Four points within a depot helper's round trip of the depot, eight
    beyond it (a UAV's range is 14.6 km): the depot helpers' and the
    relay's scenario."""
    rng = np.random.default_rng(5)
    near = rng.uniform(-3000.0, 3000.0, size=(4, 2))
    far = rng.uniform(9000.0, 22000.0, size=(8, 2))
    return Scenario((0.0, 0.0), np.vstack([near, far]))


def assert_valid(plan):
    """The plan passes the verifier, visits every point, and is no shorter
    than the lower bound it records (every plan a test makes checks the
    bound once more)."""
    report = verify(plan)
    assert report.ok, str(report)
    bound = plan.info.lower_bound
    if bound is not None:
        assert bound.bound <= plan.mission_time * (1 + 1e-9), (
            f"bound {bound} above the mission {plan.mission_time}"
        )
    seen = set()
    timelines = (
        plan.legs.values()
        if hasattr(plan, "legs")
        else (plan.uav_legs, plan.ugv_legs)
    )
    for legs in timelines:
        for leg in legs:
            seen.update(leg.visits)
    assert seen == set(range(plan.scenario.n_points))
    return report


def assert_below_optimum_and_best(scenario, bound: float, time_limit):
    """``bound`` (s) is positive and no more than the exhaustive optimum of
    ``scenario`` and ``best``'s plan (``time_limit`` s), each verified, for
    the default vehicles."""
    assert bound > 0
    exact = exhaustive(Ground.of(scenario), UAV(), UGV())
    assert_valid(exact)
    assert bound <= exact.mission_time
    best = plan_mission(scenario, "best", time_limit=time_limit)
    assert_valid(best)
    assert bound <= best.mission_time


def assert_reuse_costs_as_fresh(split, ctx, e, base) -> None:
    """A ``split`` of entries ``e`` that reuses ``base`` (the base's
    entries and fronts) is infeasible where a fresh split is, and
    otherwise costs the same: run whole with the same legs, stopped early
    for a cost within a microsecond (the one-UAV and the relay split
    share the reuse, :mod:`uavugv.planners.reuse`)."""
    whole = split(ctx, e)
    if whole is None:
        assert split(ctx, e, base) is None
        return
    again = split(ctx, e, base)
    quick = split(ctx, e, base, full=False)
    assert again[0] == whole[0] and again[1] == whole[1]
    assert quick[0] == pytest.approx(whole[0], abs=1e-6)


def without_timings(value):
    """A plan file's contents with every wall-time field left out."""
    if isinstance(value, dict):
        return {
            k: without_timings(v) for k, v in value.items() if k not in TIMINGS
        }
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def differences(a, b, where="plan") -> list[str]:
    """Where two JSON values differ (floats to 1e-12 relative)."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        if a.keys() != b.keys():
            out.append(f"{where}: keys {sorted(set(a) ^ set(b))} differ")
        for k in a.keys() & b.keys():
            out += differences(a[k], b[k], f"{where}.{k}")
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: {len(a)} items, reference {len(b)}"]
        out = []
        for k, (x, y) in enumerate(zip(a, b)):
            out += differences(x, y, f"{where}[{k}]")
        return out
    if isinstance(a, float) and isinstance(b, (int, float)):
        same = math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-9)
        return [] if same else [f"{where}: {a!r}, reference {b!r}"]
    return [] if a == b else [f"{where}: {a!r}, reference {b!r}"]


def line_road() -> Scenario:
    """A 12 km road with nodes every 3 km from the depot; points 0, 2 and
    4 on it (3, 6 and 12 km), 1 and 3 off it (2.5 and 2 km away)."""
    nodes = np.c_[np.linspace(0, 12000, 5), np.zeros(5)]
    edges = np.c_[np.arange(4), np.arange(1, 5)]
    points = np.array(
        [[3000, 0], [4500, 2500], [6000, 0], [7500, -2000], [12000, 0]]
    )
    return Scenario((0.0, 0.0), points, RoadNetwork(nodes, edges))


def shared_fleet_plan(one, share, k, chargers):
    """The one-UAV plan ``one`` flown by ``k`` copies of its UAV on a UGV
    with ``chargers`` chargers, the way ``share`` (a function of
    :mod:`uavugv.planners.pairs` or :mod:`uavugv.planners.blocks`), as a
    fleet plan; ``None`` where that way does not fit."""
    uavs = [one.uav] * k
    depot = tuple(map(float, one.scenario.depot))
    out = share(
        one.scenario.points, depot, one.uav_legs, one.ugv_legs, uavs,
        chargers, "ugv1",
    )  # fmt: skip
    if out is None:
        return None
    fleet = Fleet.of(uavs=k, chargers=chargers, uav=one.uav, ugv=one.ugv)
    legs = {f"uav{i + 1}": own for i, own in enumerate(out[0])}
    legs["ugv1"] = out[1]
    return FleetPlan(one.scenario, fleet, legs, "best", one.info)


def record_time_limits(monkeypatch, name, *modules) -> list[float]:
    """The ``time_limit`` of every call of the function ``name`` that the
    ``modules`` (dotted names, each holding the same function) make, in
    order, each call still run: the function replaced there by a
    recorder."""
    import importlib

    real = getattr(importlib.import_module(modules[0]), name)
    limits: list[float] = []

    def recording(*args, time_limit, **kwargs):
        limits.append(time_limit)
        return real(*args, time_limit=time_limit, **kwargs)

    for module in modules:
        assert getattr(importlib.import_module(module), name) is real
        monkeypatch.setattr(f"{module}.{name}", recording)
    return limits
