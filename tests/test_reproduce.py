"""uavugv reproduce: tasks, skipping, reports, executors (Dask too)."""

import csv

import pytest

import uavugv.experiments.reproduce as rep
from uavugv.cli import main
from uavugv.experiments.reproduce import COLUMNS, read_results, reproduce

SMALL = {
    "suites": ("free", "road"),
    "scales": ("small",),
    "count": 2,
    "methods": ("ugv-only", "paper-greedy"),
    "time_limit": 30,
    "progress": False,
}


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    """One local run over 2 small scenarios of each suite."""
    out = tmp_path_factory.mktemp("rep")
    rows = reproduce(out=out, scenarios=out / "scenarios", jobs=1, **SMALL)
    return out, rows


def test_rows_and_files(first_run):
    """8 rows; every feasible plan is written and verified; CSV columns."""
    out, rows = first_run
    assert len(rows) == 8
    for r in rows:
        if r["feasible"]:
            assert r["valid"] and (out / r["plan"]).exists()
    with open(out / "results.csv") as f:
        header = next(csv.reader(f))
    assert tuple(header) == COLUMNS
    text = (out / "results.md").read_text()
    assert "Route time (min)" in text and "Computational time" in text
    figures = {p.name for p in (out / "figures").iterdir()}
    assert {
        "compute-time.png",
        "cooperative-vs-ugv.png",
        "free-mission.png",
        "road-energy.png",
    } <= figures


def test_type_b_road_refuses_ugv_only(first_run):
    """ugv-only on a type-B road scenario is a refused, explained row."""
    _, rows = first_run
    refused = [r for r in rows if not r["feasible"]]
    assert refused and all(r["method"] == "ugv-only" for r in refused)
    assert all("off the road" in r["reason"] for r in refused)


def test_rerun_skips_written_plans(first_run, monkeypatch):
    """A second run plans nothing and gives the same rows."""
    out, rows = first_run

    def boom(task):
        raise AssertionError(f"re-planned {task['plan_path']}")

    monkeypatch.setattr(rep, "run_task", boom)
    again = reproduce(out=out, scenarios=out / "scenarios", jobs=1, **SMALL)
    assert [r["mission_time_min"] for r in again] == [
        r["mission_time_min"] for r in rows
    ]
    parsed = read_results(out / "results.csv")
    assert [r["feasible"] for r in parsed] == [r["feasible"] for r in rows]


def test_dask_cluster_executor(tmp_path):
    """The same work runs on a Dask LocalCluster given by its address."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=1,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        rows = reproduce(
            out=tmp_path,
            scenarios=tmp_path / "s",
            executor=cluster.scheduler_address,
            **{**SMALL, "suites": ("free",), "count": 1},
        )
    assert len(rows) == 2 and all(r["valid"] for r in rows)


def test_cli_reproduce(tmp_path, capsys):
    """The command line runs a small reproduce in local processes."""
    code = main(
        [
            "reproduce",
            "--suites",
            "free",
            "--scales",
            "small",
            "--count",
            "1",
            "--methods",
            "ugv-only",
            "paper-greedy",
            "--out",
            str(tmp_path),
            "--scenarios",
            str(tmp_path / "s"),
            "--jobs",
            "2",
            "--time-limit",
            "30",
        ]
    )
    assert code == 0
    assert "2 plans: 2 planned" in capsys.readouterr().out


def test_bad_arguments():
    """Unknown suites and counts out of range are InputErrors."""
    from uavugv import InputError

    with pytest.raises(InputError, match="suite"):
        reproduce(suites=("moon",), progress=False)
    with pytest.raises(InputError, match="count"):
        reproduce(count=11, progress=False)


def test_fleets_get_their_own_files_and_table(tmp_path):
    """reproduce(fleets=...) plans each fleet, names its files by it,
    verifies every plan and writes the fleet table."""
    out = tmp_path / "fleets"
    rows = reproduce(
        suites=("free",),
        scales=("small",),
        count=1,
        methods=("paper-cp",),
        fleets=((1, 1, 1), (2, 1, 2)),
        out=out,
        scenarios=tmp_path / "scenarios",
        jobs=1,
        time_limit=20.0,
        progress=False,
        figures=False,
    )
    assert [r["fleet"] for r in rows] == ["1x1c1", "2x1c2"]
    assert all(r["valid"] for r in rows)
    assert rows[1]["plan"].endswith("small-01-paper-cp-2x1c2.json")
    assert (out / rows[1]["plan"]).exists()
    text = (out / "results.md").read_text()
    assert "| free | small | paper-cp | 2x1c2 | 1 |" in text
    # A rerun reads the fleet plan back instead of planning it again.
    again = reproduce(
        suites=("free",),
        scales=("small",),
        count=1,
        methods=("paper-cp",),
        fleets=((2, 1, 2),),
        out=out,
        scenarios=tmp_path / "scenarios",
        jobs=1,
        progress=False,
        figures=False,
    )
    assert again[0]["mission_time_min"] == rows[1]["mission_time_min"]
