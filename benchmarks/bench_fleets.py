"""The fleet benchmark: mission time against the number of UAVs, chargers
and UGVs on the free and road suites (medium and large).

Usage::

    python benchmarks/bench_fleets.py [--count 5] [--jobs 2] [--workers 1]
        [--suites free road] [--scales medium large]
        [--fleets 1x1c1 2x1c1 ...] [--methods paper-cp best]
        [--name fleets]
    python benchmarks/bench_fleets.py --rewrite [--name fleets]

Plans ``best`` and ``paper-cp`` with one UAV and one UGV (read back from
the committed benchmark's plan files, which the same code wrote), 2, 3 and
4 UAVs on one UGV with one charger, 2 and 4 UAVs with two chargers, and 4
UAVs on 2 UGVs; writes ``data/results/fleets.{csv,md}`` and the plan files
under ``data/results/plans`` (fleet plans end in ``-{k}x{m}c{c}``). The
options pick a part of that (``--name`` then names its own results, for
instance ``fleets-free-large``). ``--rewrite`` plans nothing: it writes
``{name}.md`` again from ``{name}.csv`` (after a change of the report's
layout, say).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

from uavugv.experiments.report import fleet_of_label
from uavugv.experiments.reproduce import (
    read_results,
    reproduce,
    write_reports,
)

FLEETS = (
    (1, 1, 1),
    (2, 1, 1),
    (3, 1, 1),
    (4, 1, 1),
    (2, 1, 2),
    (4, 1, 2),
    (4, 2, 1),
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=5)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument(
        "--workers",
        type=int,
        default=1,
        help="processes per plan (--jobs 1 --workers 2: a plan on 2 cores)",
    )
    parser.add_argument("--time-limit", type=float, default=120.0)
    parser.add_argument("--suites", nargs="+", default=["free", "road"])
    parser.add_argument("--scales", nargs="+", default=["medium", "large"])
    parser.add_argument(
        "--fleets",
        nargs="+",
        default=[f"{k}x{m}c{c}" for k, m, c in FLEETS],
        help="fleets as {uavs}x{ugvs}c{chargers}, e.g. 2x1c2",
    )
    parser.add_argument("--name", default="fleets")
    parser.add_argument(
        "--methods", nargs="+", default=["paper-cp", "best"], help="methods"
    )
    parser.add_argument(
        "--rewrite",
        action="store_true",
        help="write {name}.md again from {name}.csv, planning nothing",
    )
    args = parser.parse_args()
    if args.rewrite:
        results = Path("data/results") / f"{args.name}.csv"
        if not results.is_file():
            parser.error(f"--rewrite: no {results} (run from the checkout)")
        rows = read_results(results)
        write_reports(rows, "data/results", name=args.name, figures=False)
        return
    try:
        fleets = tuple(fleet_of_label(label) for label in args.fleets)
    except ValueError:
        parser.error(
            f"--fleets takes labels like 2x1c2, got {' '.join(args.fleets)}"
        )
    matplotlib.use("Agg")
    rows = reproduce(
        suites=tuple(args.suites),
        scales=tuple(args.scales),
        count=args.count,
        methods=tuple(args.methods),
        fleets=fleets,
        jobs=args.jobs,
        workers=args.workers,
        out="data/results",
        name=args.name,
        time_limit=args.time_limit,
        figures=False,
    )
    bad = [r for r in rows if r["feasible"] and not r["valid"]]
    print(f"{len(rows)} plans, {len(bad)} failing verification")


if __name__ == "__main__":
    main()
