"""Sweeps: one task per swept combination, a column per parameter, the
summary and the figure; bad values are one-line errors."""

from __future__ import annotations

import csv

import matplotlib
import pytest

matplotlib.use("Agg")

from uavugv import InputError
from uavugv.experiments.sweep import summary, sweep, sweep_tasks, swept


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    return out, sweep(
        suites=("free",),
        scales=("small",),
        count=2,
        methods=("paper-greedy",),
        capacities=(200.0, 300.0),
        uavs=(1, 2),
        jobs=1,
        out=out,
        scenarios=out / "scenarios",
        time_limit=20,
        progress=False,
    )


def test_every_combination_is_planned_and_verified(rows):
    out, found = rows
    assert len(found) == 2 * 2 * 2
    assert all(r["feasible"] and r["valid"] for r in found)
    combos = {(r["scenario"], r["capacity_kj"], r["uavs"]) for r in found}
    assert len(combos) == 8
    with open(out / "sweep.csv", newline="") as f:
        head = next(csv.reader(f))
    assert {"capacity_kj", "uav_speed", "recharge", "uavs"} <= set(head)
    assert (out / "sweep.png").exists()
    text = (out / "sweep.md").read_text()
    assert "## Against capacity_kj" in text and "## Against uavs" in text
    assert "](sweep.png)" in text, "the table shows its figure"


def test_more_fuel_and_more_uavs_are_reflected(rows):
    _, found = rows
    assert swept(found) == ["capacity_kj", "uavs"]
    by_cap = {s["capacity_kj"]: s for s in summary(found, "capacity_kj")}
    assert by_cap[300.0]["n"] == by_cap[200.0]["n"] == 4
    # Same routes flown by two UAVs at once: never slower (the paper's
    # framework flown as a squad).
    for scenario in {r["scenario"] for r in found}:
        for cap in (200.0, 300.0):
            one, two = (
                next(
                    float(r["mission_time_min"])
                    for r in found
                    if r["scenario"] == scenario
                    and r["capacity_kj"] == cap
                    and r["uavs"] == k
                )
                for k in (1, 2)
            )
            assert two <= one + 1e-6


def test_a_rerun_resumes(rows, monkeypatch):
    import uavugv.experiments.runner as runner

    out, found = rows

    def boom(work):
        raise AssertionError("re-planned")

    monkeypatch.setattr(runner, "run_task", boom)
    again = sweep(
        suites=("free",),
        scales=("small",),
        count=2,
        methods=("paper-greedy",),
        capacities=(200.0, 300.0),
        uavs=(1, 2),
        jobs=1,
        out=out,
        scenarios=out / "scenarios",
        progress=False,
        figures=False,
    )
    assert [r["mission_time_min"] for r in again] == [
        r["mission_time_min"] for r in found
    ]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"capacities": (0,)}, "capacities must be positive"),
        ({"uavs": ()}, "give at least one uavs"),
        ({"methods": ("magic",)}, "unknown method"),
        ({"count": 0}, "count must be 1 to 10"),
    ],
)
def test_bad_sweeps(kwargs, message, tmp_path):
    with pytest.raises(InputError, match=message):
        sweep(out=tmp_path, progress=False, **kwargs)


def test_each_task_carries_the_processes_its_plan_may_use(tmp_path):
    common = {
        "suites": ("free",),
        "scales": ("small",),
        "count": 1,
        "methods": ("best",),
        "capacities": (287.7,),
        "speeds": (10.0,),
        "recharges": ("rate",),
        "uavs": (1, 2),
        "out": tmp_path,
        "scenarios": tmp_path / "scenarios",
        "time_limit": 5.0,
    }
    assert {t["workers"] for t in sweep_tasks(**common)} == {1}
    two = sweep_tasks(**common, workers=2)
    assert len(two) == 2 and {t["workers"] for t in two} == {2}


def test_no_workers_is_refused_in_one_line(tmp_path):
    with pytest.raises(
        InputError, match=r"^workers must be a whole number of at least 1"
    ):
        sweep(out=tmp_path, scenarios=tmp_path / "s", workers=0)
