"""Benchmark tasks: what a worker gets (no file names) and returns."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

import uavugv
import uavugv.experiments.runner as runner
from uavugv.experiments.reproduce import build_tasks
from uavugv.experiments.runner import (
    keep_result,
    run_task,
    run_tasks,
    work_of,
)
from uavugv.experiments.suites import load
from uavugv.solvers.bounds import mission_lower_bound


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


#: Where the first local worker to start a task notes that it died.
_DIED = {"marker": None}


def _dies_once(work):
    """``run_task``, except that the first process to call it dies."""
    marker = Path(_DIED["marker"])
    try:
        marker.touch(exist_ok=False)
    except FileExistsError:
        return run_task(work)
    os._exit(1)


def test_a_local_worker_that_dies_loses_no_plan(tasks, tmp_path, monkeypatch):
    """A local process killed mid-run breaks its pool: a new pool plans
    the unfinished tasks and every plan is still written and verified."""
    fresh = [
        {**t, "plan_path": tmp_path / f"{k}.json",
         "refused_path": tmp_path / f"{k}.refused.json"}
        for k, t in enumerate(tasks)
    ]  # fmt: skip
    _DIED["marker"] = str(tmp_path / "died")
    monkeypatch.setattr(runner, "run_task", _dies_once)
    rows = runner.run_tasks(fresh, jobs=2, progress=False)
    assert (tmp_path / "died").exists(), "no worker died: the test is void"
    assert len(rows) == len(fresh)
    for task, row in zip(fresh, rows):
        assert not row.get("reason", "").startswith("A process"), row
        written = task["plan_path" if row["feasible"] else "refused_path"]
        assert Path(written).exists()
        assert row["valid"] or not row["feasible"]


def test_a_plan_read_back_holds_the_bound_of_its_scenario(tmp_path):
    """A resumed run weighs a plan on disk with the bound of the task's
    scenario, not of the plan's road: a meet-anywhere plan records its
    road split into pieces, on which the subtree bound differs (road
    medium-02), and the row would then not be the fresh run's."""
    tasks = build_tasks(
        ("road",),
        ("medium",),
        2,
        ("paper-greedy",),
        ("rate",),
        tmp_path / "results",
        tmp_path / "scenarios",
        20.0,
    )
    task = next(t for t in tasks if t["scenario"] == "medium-02")
    s = load(task["scenario_path"])
    p = uavugv.plan(s, "paper-greedy")
    split = p.replace(scenario=s.replace(road=s.road.split(500.0)))
    Path(task["plan_path"]).parent.mkdir(parents=True, exist_ok=True)
    split.save(task["plan_path"])
    bound = mission_lower_bound(s, p.uav, p.ugv).bound
    on_split = mission_lower_bound(split.scenario, p.uav, p.ugv).bound
    assert abs(on_split - bound) > 1.0  # the case: the two differ
    (row,) = run_tasks([task], jobs=1, progress=False)
    assert row["lower_bound_min"] == round(bound / 60, 4)


def test_a_task_may_plan_on_two_cores(tasks, monkeypatch):
    """A task's ``workers`` reaches the planner (``reproduce(jobs=1,
    workers=2)`` plans one task at a time on two cores), and its plan is
    the one-process plan, verified."""
    seen = []

    def recording_plan(*args, **kwargs):
        seen.append(kwargs["workers"])
        return uavugv.plan(*args, **kwargs)

    monkeypatch.setattr(runner, "plan", recording_plan)
    small = load(tasks[0]["scenario_path"])
    work = {
        **work_of(tasks[0]),
        "scenario_data": uavugv.model.io.scenario_to_dict(
            small.replace(points=small.points[:6])
        ),
        "method": "best",
    }
    one = run_task(work)
    two = run_task({**work, "workers": 2})
    assert seen == [1, 2]
    assert one["row"]["valid"] and two["row"]["valid"]
    assert two["row"]["mission_time_min"] == one["row"]["mission_time_min"]
