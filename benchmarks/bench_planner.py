"""Benchmark figures for the planner (not a test): wall time and peak memory.

Usage: python benchmarks/bench_planner.py [--seeds 0 1 2] [--peer DIR]

For each generated large (100-point) free scenario, and for the authors'
three scenarios if their folder is given, plans with each method in a fresh
process and prints mission time, energy, wall time and peak RSS.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time

CHILD = r"""
import json, resource, sys, time
from uavugv import plan, verify
from uavugv.experiments.generate import free_scenario
from uavugv.model.io import read_scenario
src, method = sys.argv[1], sys.argv[2]
s = read_scenario(src) if src.endswith(".json") else free_scenario(
    "large", seed=int(src))
t = time.perf_counter()
p = plan(s, method)
wall = time.perf_counter() - t
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"mission_min": p.mission_time / 60,
                  "energy_mj": p.total_energy / 1e6, "wall_s": wall,
                  "peak_mib": rss, "stops": len(p.stops),
                  "valid": verify(p).ok}))
"""


def run(src: str, method: str) -> dict:
    out = subprocess.run(
        [sys.executable, "-c", CHILD, src, method],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, nargs="*", default=[0, 1, 2])
    ap.add_argument("--peer", default=None)
    ap.add_argument(
        "--methods",
        nargs="*",
        default=["ugv-only", "paper-greedy", "paper-cp"],
    )
    args = ap.parse_args()
    sources = [str(s) for s in args.seeds]
    if args.peer:
        sources += [
            f"{args.peer}/{n}.json" for n in ("small", "medium", "large")
        ]
    print(
        f"{'scenario':<28}{'method':<14}{'mission min':>12}"
        f"{'energy MJ':>10}{'stops':>6}{'wall s':>8}{'peak MiB':>10}"
        f"{'valid':>7}"
    )
    for src in sources:
        for method in args.methods:
            try:
                r = run(src, method)
            except subprocess.CalledProcessError as exc:
                print(
                    f"{src:<28}{method:<14}  refused: "
                    f"{exc.stderr.strip().splitlines()[-1]}"
                )
                continue
            label = src if src.endswith(".json") else f"free-large-{src}"
            print(
                f"{label[-28:]:<28}{method:<14}{r['mission_min']:>12.1f}"
                f"{r['energy_mj']:>10.2f}{r['stops']:>6}{r['wall_s']:>8.1f}"
                f"{r['peak_mib']:>10.0f}{r['valid']!s:>7}"
            )


if __name__ == "__main__":
    t0 = time.perf_counter()
    main()
    print(
        f"total {time.perf_counter() - t0:.0f} s; "
        f"self peak {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}"
    )
