"""``uavugv sweep`` from the command line, and the processes a run's
plans use."""

from __future__ import annotations

import csv

import pytest

import uavugv.experiments.reproduce as reproduce_module
import uavugv.experiments.sweep as sweep_module
from uavugv.cli import main


def test_sweep_from_the_command_line(tmp_path, capsys):
    out = tmp_path / "sweep"
    code = main(
        ["sweep", "--suites", "free", "--scales", "small", "--count", "1",
         "--methods", "paper-greedy", "--capacities", "250", "350",
         "--jobs", "1", "--out", str(out), "--scenarios",
         str(tmp_path / "scenarios"), "--time-limit", "20"]
    )  # fmt: skip
    assert code == 0
    assert (
        "2 plans: 2 planned (0 failing verification)"
        in capsys.readouterr().out
    )
    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert sorted(float(r["capacity_kj"]) for r in rows) == [250.0, 350.0]


def test_sweep_rejects_a_bad_capacity(capsys):
    try:
        main(["sweep", "--capacities", "-1"])
    except SystemExit as exc:
        assert exc.code == 2
    assert "must be positive" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["reproduce", "sweep"])
def test_jobs_and_workers_reach_the_run(command, monkeypatch):
    """``--jobs 1 --workers 2`` is handed to ``reproduce`` or ``sweep`` as
    it is given (one plan at a time, each on two processes)."""
    module = {"reproduce": reproduce_module, "sweep": sweep_module}[command]
    seen = {}

    def recording(**kwargs):
        seen.update(kwargs)
        return []

    monkeypatch.setattr(module, command, recording)
    assert main([command, "--jobs", "1", "--workers", "2"]) == 0
    assert (seen["jobs"], seen["workers"]) == (1, 2)
