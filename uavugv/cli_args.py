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
