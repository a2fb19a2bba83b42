"""How many of the meet-anywhere search's evaluations its memory of
rejected moves answers without running the split: a count, the same on
every machine.

Usage::

    python benchmarks/search_memory.py [--out data/results/search-memory.md]

The search (:func:`uavugv.planners.rendezvous.improve`) is run as ``best``
runs it (the default options, limits that do not bind) from the shortest
flown tour, on the first scenario of each suite and scale given. Each
evaluation the budget counts either runs the split or, for a move already
rejected from the same solution, is answered from memory with the work it
cost (the same plan either way: ``tests/test_rendezvous.py``). The table
gives both counts and the share the memory saved, with the seconds this
machine took, for scale.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import uavugv.planners.rendezvous as rv
from uavugv.experiments.suites import make_scenario
from uavugv.model.vehicles import UAV, UGV
from uavugv.planners.meetings import Context, evaluate
from uavugv.planners.options import RendezvousOptions, TourOptions

ROOT = Path(__file__).resolve().parents[1]


def count(suite: str, scale: str, index: int = 1) -> dict:
    """Evaluations counted and splits run by one search."""
    s = make_scenario(suite, scale, index)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    sol = next(rv.starts(ctx, TourOptions(time_limit=600.0), 5))
    found = evaluate(ctx, sol)
    splits = ctx.splits
    start = time.perf_counter()
    _, best = rv.improve(ctx, sol, found, deadline=math.inf)
    seconds = time.perf_counter() - start
    return {
        "suite": suite,
        "scale": scale,
        "points": s.n_points,
        "evaluations": ctx.evaluations,
        "splits": ctx.splits - splits,
        "seconds": seconds,
        "mission_min": best[0] / 60,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--out", type=Path, default=ROOT / "data/results/search-memory.md"
    )
    parser.add_argument(
        "--suites", nargs="+", default=["free", "road", "grid"]
    )
    parser.add_argument("--scales", nargs="+", default=["small", "medium"])
    args = parser.parse_args()
    rows = []
    for suite in args.suites:
        for scale in args.scales:
            rows.append(count(suite, scale))
            r = rows[-1]
            print(f"{suite} {scale}: {r['splits']} of {r['evaluations']}")
    lines = [
        "# The meet-anywhere search's memory of rejected moves",
        "",
        "Written by `python benchmarks/search_memory.py`. One search as",
        "`best` runs it (default budget: 30 000 evaluations), from the",
        "shortest flown tour, on scenario 01 of each suite and scale. An",
        "evaluation the budget counts runs the split, or is answered from",
        "memory (a move already rejected from the same solution): the same",
        "plan either way, so the share answered is compute saved.",
        "",
        "| suite | scale | points | evaluations | splits run | answered "
        "from memory % | search s (this machine) | mission min |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        saved = 100 * (1 - r["splits"] / max(r["evaluations"], 1))
        lines.append(
            f"| {r['suite']} | {r['scale']} | {r['points']} | "
            f"{r['evaluations']} | {r['splits']} | {saved:.1f} | "
            f"{r['seconds']:.1f} | {r['mission_min']:.1f} |"
        )
    lines += [
        "",
        "Splits run include the full re-evaluations of accepted moves, "
        "which the budget does not count.",
        "",
    ]
    args.out.write_text("\n".join(lines), encoding="utf-8")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
