"""The shared argument types and groups of the command line."""

from __future__ import annotations

import argparse

import pytest

from uavugv.cli_args import fleet_args, positive, run_args, time_limit


def test_positive_numbers_only():
    assert positive(float)("2.5") == 2.5
    with pytest.raises(argparse.ArgumentTypeError, match="must be positive"):
        positive(int)("0")
    with pytest.raises(argparse.ArgumentTypeError, match="is not a number"):
        positive(int)("two")


def test_fleet_args_one_or_many():
    one, many = argparse.ArgumentParser(), argparse.ArgumentParser()
    fleet_args(one)
    fleet_args(many, many=True)
    time_limit(one, 30.0, "budget")
    a = one.parse_args(["--uavs", "3"])
    assert (a.uavs, a.ugvs, a.chargers, a.time_limit) == (3, 1, 1, 30.0)
    b = many.parse_args(["--uavs", "1", "2", "4"])
    assert b.uavs == [1, 2, 4] and b.chargers == [1]


def test_run_args_jobs_workers_executor():
    p = argparse.ArgumentParser()
    run_args(p)
    a = p.parse_args([])
    assert (a.jobs, a.workers, a.executor) == (2, 1, None)
    b = p.parse_args(["--jobs", "1", "--workers", "2"])
    assert (b.jobs, b.workers) == (1, 2)
    with pytest.raises(SystemExit):
        p.parse_args(["--workers", "0"])
