"""uavugv reproduce: tasks, skipping, reports, executors (Dask too)."""

import csv
import re

import pytest

import uavugv.experiments.runner as runner
from uavugv import InputError
from uavugv.cli import main
from uavugv.experiments.reproduce import COLUMNS, read_results, reproduce
from uavugv.views.scene3d import free_port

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
    linked = set(re.findall(r"!\[[^]]+\]\(figures/([\w.-]+)\)", text))
    assert linked == figures, "the report shows every figure it wrote"


def test_type_b_road_refuses_ugv_only(first_run):
    """ugv-only on a type-B road scenario is a refused, explained row."""
    _, rows = first_run
    refused = [r for r in rows if not r["feasible"]]
    assert refused and all(r["method"] == "ugv-only" for r in refused)
    assert all("off the road" in r["reason"] for r in refused)


def test_rerun_skips_written_plans(first_run, monkeypatch):
    """A second run plans nothing and gives the same rows."""
    out, rows = first_run

    def boom(work):
        raise AssertionError(f"re-planned {work['plan_rel']}")

    monkeypatch.setattr(runner, "run_task", boom)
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
    assert text.startswith("# Benchmark results (2 plans)"), "every row"
    # The fleets lead, each scenario's missions too; the one-pair tables
    # that would be empty (no ugv-only, no best here) are left out.
    sections = [line for line in text.splitlines() if line.startswith("## ")]
    assert sections[:2] == [
        "## Fleets: mean mission against the number of vehicles",
        "## Fleets: mission per scenario (min)",
    ]
    missions = " | ".join(f"{r['mission_time_min']:.1f}" for r in rows)
    assert f"| free | small | paper-cp | small-01 | {missions} |" in text
    assert not any("ugv-only" in s or "best" in s for s in sections)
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


class _Cluster:
    """``dask scheduler`` and ``dask worker`` processes on 127.0.0.1,
    started from ``where`` (not the project), as on any cluster."""

    def __init__(self, where, workers: int = 2) -> None:
        import subprocess
        import sys
        import time
        from pathlib import Path

        dask = str(Path(sys.executable).parent / "dask")
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
        self.scheduler = subprocess.Popen(
            [dask, "scheduler", "--host", "127.0.0.1", "--port",
             str(self.port), "--no-dashboard"],
            cwd=where, start_new_session=True, **quiet,
        )  # fmt: skip
        time.sleep(2)
        self.workers = [
            subprocess.Popen(
                [
                    dask,
                    "worker",
                    self.address,
                    "--nworkers",
                    "1",
                    "--nthreads",
                    "1",
                    "--no-dashboard",
                ],
                cwd=where,
                start_new_session=True,
                **quiet,
            )
            for _ in range(workers)
        ]
        from distributed import Client

        with Client(self.address, timeout=30) as client:
            client.wait_for_workers(workers, timeout=60)

    def kill(self, process) -> None:
        import os
        import signal

        os.killpg(process.pid, signal.SIGKILL)
        process.wait()

    def close(self) -> None:
        for p in [*self.workers, self.scheduler]:
            if p.poll() is None:
                self.kill(p)


CLUSTER = {
    "suites": ("free",),
    "scales": ("small",),
    "count": 2,
    "methods": ("ugv-only", "paper-greedy"),
    "time_limit": 30,
    "progress": False,
    "figures": False,
}


def test_a_real_cluster_started_elsewhere_gives_the_local_plans(tmp_path):
    """Workers in another directory, sharing nothing with the client: the
    plans come back to the client, the same files as a local run."""
    pytest.importorskip("distributed")
    import json

    from helpers import without_timings

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    scenarios = tmp_path / "scenarios"
    cluster = _Cluster(elsewhere)
    try:
        remote = reproduce(
            executor=cluster.address,
            out=tmp_path / "remote",
            scenarios=scenarios,
            **CLUSTER,
        )
    finally:
        cluster.close()
    local = reproduce(
        jobs=1, out=tmp_path / "local", scenarios=scenarios, **CLUSTER
    )
    assert not list(elsewhere.rglob("*.json")), "a worker wrote a file"
    assert [r["reason"] for r in remote] == [r["reason"] for r in local]
    for r in local:
        if not r["plan"]:
            continue
        a = json.loads((tmp_path / "remote" / r["plan"]).read_text())
        b = json.loads((tmp_path / "local" / r["plan"]).read_text())
        assert without_timings(a) == without_timings(b), r["plan"]


def test_a_worker_killed_mid_run_loses_no_plan(tmp_path):
    """One of two workers is killed once the first plan is back: its tasks
    go to the other, and every plan is written."""
    pytest.importorskip("distributed")
    import threading
    import time

    cluster = _Cluster(tmp_path)
    out = tmp_path / "run"
    done = {}
    settings = {**CLUSTER, "count": 3, "methods": ("paper-greedy", "paper-cp")}

    def run():
        done["rows"] = reproduce(
            executor=cluster.address,
            out=out,
            scenarios=tmp_path / "scenarios",
            **settings,
        )

    thread = threading.Thread(target=run)
    try:
        thread.start()
        deadline = time.time() + 300
        while not list(out.rglob("*.json")) and time.time() < deadline:
            time.sleep(0.2)
        cluster.kill(cluster.workers[0])
        thread.join(timeout=600)
    finally:
        cluster.close()
    rows = done["rows"]
    assert len(rows) == 6
    assert all(r["feasible"] and r["valid"] for r in rows), [
        r["reason"] for r in rows
    ]
    assert all((out / r["plan"]).exists() for r in rows)


@pytest.mark.parametrize(
    "bad", [{"jobs": 0}, {"workers": 0}, {"workers": 1.5}, {"jobs": True}]
)
def test_no_jobs_or_workers_is_refused_in_one_line(bad, tmp_path):
    name = next(iter(bad))
    with pytest.raises(
        InputError, match=f"^{name} must be a whole number of at least 1"
    ):
        reproduce(
            suites=("free",),
            scales=("small",),
            count=1,
            methods=("ugv-only",),
            out=tmp_path,
            scenarios=tmp_path / "scenarios",
            progress=False,
            **bad,
        )
