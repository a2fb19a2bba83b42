"""The committed benchmark (data/results/benchmark.csv) states the bound
this release proves: one bound per scenario and vehicles, the gap it
gives, and today's bound on a scenario of each generated suite. The fleet
benchmarks (data/results/fleets*.csv) hold the same bound wherever they
plan one UAV with one UGV, and gaps against it."""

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
RESULTS = ROOT / "data" / "results"
ROWS = read_results(RESULTS / "benchmark.csv")
FLEET_FILES = sorted(RESULTS.glob("fleets*.csv"))


def _bounded(rows):
    return [r for r in rows if r["lower_bound_min"] != ""]


def _key(r):
    return (r["suite"], r["scenario"], r["recharge"], r["fleet"])


def test_every_method_on_a_scenario_holds_one_bound():
    """The bound depends on the scenario and the vehicles only: a row
    whose bound differs from its scenario's other rows was left behind
    when the bound changed."""
    bounds = defaultdict(set)
    for r in _bounded(ROWS):
        bounds[_key(r)].add(r["lower_bound_min"])
    assert len(bounds) > 90
    mixed = {k: v for k, v in bounds.items() if len(v) > 1}
    assert not mixed


@pytest.mark.parametrize("path", FLEET_FILES, ids=lambda p: p.stem)
def test_a_fleet_benchmark_holds_the_benchmarks_bound(path):
    """A fleet benchmark reads its one-UAV plans back from files, each
    with the bound it was written with; a row whose bound is not the
    committed benchmark's for that scenario was left behind when the
    bound changed (and its gap with it)."""
    ours = {_key(r): r["lower_bound_min"] for r in _bounded(ROWS)}
    singles = [
        r for r in _bounded(read_results(path)) if r["fleet"] == "1x1c1"
    ]
    assert singles
    stale = [
        (r["scenario"], r["method"], r["lower_bound_min"], ours[_key(r)])
        for r in singles
        if not math.isclose(
            float(r["lower_bound_min"]), float(ours[_key(r)]), abs_tol=1e-3
        )
    ]
    assert not stale


@pytest.mark.parametrize(
    "path",
    [RESULTS / "benchmark.csv", *FLEET_FILES],
    ids=lambda p: p.stem,
)
def test_every_gap_is_the_bound_against_the_mission(path):
    for r in _bounded(read_results(path)):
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
