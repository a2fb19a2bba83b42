"""Benchmark tasks: what a worker gets (no file names) and returns."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from uavugv.experiments.reproduce import build_tasks
from uavugv.experiments.runner import keep_result, run_task, work_of


@pytest.fixture(scope="module")
def tasks(tmp_path_factory):
    out = tmp_path_factory.mktemp("runner")
    return build_tasks(
        ("free", "road"),
        ("small",),
        1,
        ("ugv-only",),
        ("rate",),
        out / "results",
        out / "scenarios",
        20.0,
    )


def test_a_worker_gets_no_file_name(tasks):
    work = work_of(tasks[0])
    text = json.dumps(work)
    assert "scenario_data" in work
    assert str(tasks[0]["scenario_path"]) not in text
    assert str(tasks[0]["plan_path"]) not in text


def test_the_client_writes_what_the_worker_returns(tasks):
    free, road_b = tasks[0], tasks[1]
    planned = run_task(work_of(free))
    assert "plan" in planned and planned["row"]["valid"]
    row = keep_result(free, planned)
    assert json.loads(Path(free["plan_path"]).read_text()) == planned["plan"]
    assert row["feasible"]
    answer = run_task(work_of(road_b))
    keep_result(road_b, answer)
    written = "plan_path" if "plan" in answer else "refused_path"
    assert Path(road_b[written]).exists()
