"""How long a large ``best`` plan takes on 2 cores, alone.

Usage::

    python benchmarks/large_compute.py [--workers 2] [--suites free road grid]
        [--out data/results/large-compute.md]

``uavugv reproduce`` plans two scenarios at a time, each on one core, so
its compute column is a plan's time on one core beside another plan. Here
each large scenario (01-10 of each generated suite) is planned alone with
``best`` as ``uavugv plan`` does it (its seeds searched in ``--workers``
processes, default 2), one after another; every plan is verified and its
mission compared with the committed benchmark's (``benchmark.csv``): the
search's budgets are counts, so the two are the same plan unless the
time limit bound in one of them.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import uavugv
from uavugv.experiments.reproduce import read_results
from uavugv.experiments.suites import make_scenario

ROOT = Path(__file__).resolve().parents[1]

#: Two missions within this many seconds are the same plan's
#: (``benchmark.csv`` rounds minutes to 4 decimals, 0.003 s).
SAME = 0.01


def committed(results: Path) -> dict:
    """The committed benchmark's large ``best`` missions (rate model),
    s, and compute, s, by (suite, scenario)."""
    return {
        (r["suite"], r["scenario"]): (
            float(r["mission_time_min"]) * 60,
            float(r["compute_s"]),
        )
        for r in read_results(results)
        if r["method"] == "best"
        and r["scale"] == "large"
        and r["recharge"] == "rate"
        and r["feasible"]
    }


def plan_alone(suite: str, index: int, workers: int) -> dict:
    """One large scenario planned alone: mission, s, wall time, s, and
    whether the plan verifies."""
    scenario = make_scenario(suite, "large", index)
    start = time.perf_counter()
    p = uavugv.plan(scenario, "best", workers=workers)
    wall = time.perf_counter() - start
    return {
        "scenario": scenario.name,
        "mission": p.mission_time,
        "wall": wall,
        "valid": uavugv.verify(p).ok,
        "chosen": p.info.chosen,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--suites", nargs="+", default=["free", "road", "grid"]
    )
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    out = args.out or ROOT / "data/results/large-compute.md"
    before = committed(ROOT / "data/results/benchmark.csv")
    lines = [
        "# A large `best` plan on 2 cores, alone",
        "",
        "Written by `python benchmarks/large_compute.py`. Each large "
        f"scenario planned alone with `best`, its seeds searched in "
        f"{args.workers} processes (as `uavugv plan` does on 2 cores), one "
        "plan after another; wall time of the whole plan (every candidate "
        "method and the bound in it, the verifier not). *Committed*: the "
        "benchmark's plan of the same scenario (`benchmark.csv`, one core "
        "per plan, two plans at a time): its mission and compute. Every "
        "plan verified.",
        "",
        "| scenario | mission min | committed min | same plan | chosen "
        "| wall s | committed compute s |",
        "|---|---|---|---|---|---|---|",
    ]
    summary = [
        "",
        "| suite | n | mean wall s | max wall s | at most 60 s | same plans "
        "| committed mean / max s |",
        "|---|---|---|---|---|---|---|",
    ]
    for suite in args.suites:
        rows = []
        for index in range(1, 11):
            row = plan_alone(suite, index, args.workers)
            if not row["valid"]:
                raise SystemExit(f"{row['scenario']}: fails the verifier")
            key = (suite, f"large-{index:02d}")
            old_mission, old_compute = before[key]
            row["same"] = abs(row["mission"] - old_mission) <= SAME
            rows.append((row, old_mission, old_compute))
            print(row, flush=True)
            lines.append(
                f"| {row['scenario']} | {row['mission'] / 60:.2f} "
                f"| {old_mission / 60:.2f} "
                f"| {'yes' if row['same'] else 'no'} | {row['chosen']} "
                f"| {row['wall']:.1f} | {old_compute:.1f} |"
            )
        walls = [r["wall"] for r, _, _ in rows]
        olds = [c for _, _, c in rows]
        summary.append(
            f"| {suite} | {len(rows)} | {statistics.mean(walls):.1f} "
            f"| {max(walls):.1f} | {sum(w <= 60 for w in walls)} "
            f"| {sum(r['same'] for r, _, _ in rows)} "
            f"| {statistics.mean(olds):.1f} / {max(olds):.1f} |"
        )
    text = "\n".join(lines + summary) + "\n"
    out.write_text(text, encoding="utf-8")
    print(text)


if __name__ == "__main__":
    main()
