"""The committed benchmark (data/results/benchmark.csv) states the bound
this release proves: one bound per scenario and vehicles, the gap it
gives, and today's bound on a scenario of each generated suite."""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path

import pytest

from uavugv import UAV, UGV
from uavugv.experiments.reproduce import read_results
from uavugv.experiments.suites import load
from uavugv.model.vehicles import RechargeModel
from uavugv.solvers.bounds import mission_lower_bound

ROOT = Path(__file__).resolve().parent.parent
ROWS = read_results(ROOT / "data" / "results" / "benchmark.csv")


def _bounded(rows):
    return [r for r in rows if r["lower_bound_min"] != ""]


def test_every_method_on_a_scenario_holds_one_bound():
    """The bound depends on the scenario and the vehicles only: a row
    whose bound differs from its scenario's other rows was left behind
    when the bound changed."""
    bounds = defaultdict(set)
    for r in _bounded(ROWS):
        key = (r["suite"], r["scenario"], r["recharge"], r["fleet"])
        bounds[key].add(r["lower_bound_min"])
    assert len(bounds) > 90
    mixed = {k: v for k, v in bounds.items() if len(v) > 1}
    assert not mixed


def test_every_gap_is_the_bound_against_the_mission():
    for r in _bounded(ROWS):
        mission, bound = (
            float(r["mission_time_min"]),
            float(r["lower_bound_min"]),
        )
        assert 0 < bound <= mission + 1e-3, r
        assert math.isclose(
            float(r["gap"]), 1 - bound / mission, abs_tol=2e-4
        ), r


@pytest.mark.parametrize("suite", ["free", "road", "grid"])
def test_the_bound_is_todays(suite):
    """Scenario small-02 of each generated suite (on the road suite, a
    tree with points beside it, where every bound of this release
    applies): the committed bound is the one this code proves."""
    row = next(
        r
        for r in _bounded(ROWS)
        if (r["suite"], r["scenario"], r["fleet"])
        == (suite, "small-02", "1x1c1")
    )
    scenario = load(ROOT / "data" / "scenarios" / suite / "small-02.json")
    uav = UAV(recharge=RechargeModel(row["recharge"]))
    bound = mission_lower_bound(scenario, uav, UGV()).bound
    assert math.isclose(
        float(row["lower_bound_min"]), bound / 60, abs_tol=1e-4
    )
