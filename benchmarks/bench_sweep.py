"""The committed capacity sweep: 200-400 kJ in 9 steps over the medium
scenarios of the free and road suites, with ``paper-cp`` and ``best``.

Usage::

    python benchmarks/bench_sweep.py [--count 10] [--jobs 2]

Writes ``data/results/sweep/sweep.{csv,md,png}`` (plan files under
``data/results/sweep/plans``, not committed); a rerun with a larger
``--count`` plans only the scenarios not yet planned.
"""

from __future__ import annotations

import argparse

import matplotlib

from uavugv.experiments.sweep import sweep

CAPACITIES = (200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    matplotlib.use("Agg")
    rows = sweep(
        suites=("free", "road"),
        scales=("medium",),
        count=args.count,
        methods=("paper-cp", "best"),
        capacities=CAPACITIES,
        jobs=args.jobs,
        out="data/results/sweep",
        time_limit=60,
    )
    bad = [r for r in rows if r["feasible"] and not r["valid"]]
    print(f"{len(rows)} plans, {len(bad)} failing verification")


if __name__ == "__main__":
    main()
