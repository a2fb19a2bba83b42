"""Argument types and groups the command line's sub-commands share."""

from __future__ import annotations

import argparse


def positive(kind):
    """An argparse type: a number of ``kind`` above zero."""

    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{text!r} is not a number"
            ) from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"must be positive, got {text}")
        return value

    return parse


def fleet_args(p: argparse.ArgumentParser, many: bool = False) -> None:
    """--uavs, --ugvs, --chargers: one number each, or (``many``) lists
    whose every combination is planned."""
    for flag, meta, what in (
        ("--uavs", "K", "number of UAVs"),
        ("--ugvs", "M", "number of UGVs"),
        ("--chargers", "C", "UAVs that recharge on one UGV at once"),
    ):
        p.add_argument(
            flag,
            type=positive(int),
            nargs="+" if many else None,
            default=[1] if many else 1,
            metavar=meta,
            help=f"{what} (default 1{'; several: each' if many else ''})",
        )


def time_limit(p, default: float | None, help: str) -> None:
    p.add_argument(
        "--time-limit",
        type=positive(float),
        default=default,
        metavar="S",
        help=help,
    )


def run_args(p: argparse.ArgumentParser) -> None:
    """--jobs, --workers, --executor: where a benchmark's plans run."""
    p.add_argument(
        "--jobs",
        type=positive(int),
        default=2,
        help="local worker processes, a plan each (default 2)",
    )
    p.add_argument(
        "--workers",
        type=positive(int),
        default=1,
        metavar="N",
        help="processes each plan may use (default 1: the jobs use the "
        "cores; --jobs 1 --workers 2 plans one at a time on two cores, "
        "as uavugv plan does)",
    )
    p.add_argument(
        "--executor",
        metavar="ADDRESS",
        help="a Dask scheduler, tcp://HOST:PORT, instead of local processes",
    )
