"""Planning work in spawned processes: how many, and a script that
forgets the main guard is told how to fix it."""

from __future__ import annotations

import multiprocessing
import os
import subprocess
import sys
import time
import types

from uavugv.planners.processes import process_count, wall_clock


def test_process_count(monkeypatch):
    """No more processes than teams, one per core for 0, and none in a
    daemonic process (a Dask worker may not start any)."""
    assert process_count(0, 1) == 1
    assert process_count(1, 3) == 1
    assert process_count(2, 3) == 2
    assert process_count(5, 3) == 3
    assert process_count(0, 3) == min(os.cpu_count() or 1, 3)
    daemon = types.SimpleNamespace(daemon=True)
    monkeypatch.setattr(multiprocessing, "current_process", lambda: daemon)
    assert process_count(2, 3) == 1


def _run(script, text: str) -> subprocess.CompletedProcess:
    """Run ``text`` as the script ``script``, in a fresh interpreter."""
    script.write_text(text)
    return subprocess.run(
        [sys.executable, str(script)], capture_output=True, text=True,
        timeout=300,
    )  # fmt: skip


#: A fleet planned in two processes, as a line of a script.
PLAN = (
    "uavugv.plan(uavugv.free_scenario('small', 6, seed=1), "
    "'paper-greedy', uavs=2, ugvs=2, workers=2)"
)


def test_an_unguarded_script_is_told_how_to_plan_in_processes(tmp_path):
    """A script that plans a fleet in processes at import time (the
    spawned processes run it again) ends with the one-line error saying
    how to fix it, not with a crash of the process pool; guarded, the
    same script plans."""
    done = _run(
        tmp_path / "unguarded.py",
        f"import uavugv\ntry:\n    {PLAN}\n"
        "except uavugv.InputError as exc:\n    print('refused:', exc)\n",
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "refused:" in done.stdout and "__main__" in done.stdout
    done = _run(
        tmp_path / "guarded.py",
        f"import uavugv\nif __name__ == '__main__':\n    p = {PLAN}\n"
        "    print('valid' if uavugv.verify(p).ok else 'invalid')\n",
    )
    assert done.stdout.strip() == "valid", done.stderr[-2000:]


def test_a_deadline_travels_as_wall_clock_time():
    """A deadline 10 s ahead on this process's clock is 10 s ahead on the
    wall clock that other processes read."""
    ahead = wall_clock(time.perf_counter() + 10.0) - time.time()
    assert 9.0 < ahead <= 10.0
