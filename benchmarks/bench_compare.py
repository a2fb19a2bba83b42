"""Compare two benchmark runs: mean ``best`` mission per suite, scale and
road type, scenarios that got worse, UGV standing still, bound gaps and
compute, as a Markdown report.

Usage::

    python benchmarks/bench_compare.py OLD.csv NEW.csv [--plans DIR] > out.md

``OLD.csv`` and ``NEW.csv`` are ``results.csv`` files of ``uavugv
reproduce``; ``--plans`` is the new run's folder (``data/results``), to
read the UGV's standing time from the plan files.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from uavugv import load_plan
from uavugv.experiments.reproduce import read_results


def _index(rows, method="best"):
    return {
        (r["suite"], r["scale"], r["scenario"], r["recharge"]): r
        for r in rows
        if r["method"] == method and r["feasible"]
    }


def _road_type(suite: str, scenario: str) -> str:
    if suite != "road":
        return ""
    return "A" if int(scenario.split("-")[1]) % 2 else "B"


def _standing(plans: Path, row) -> float:
    p = load_plan(plans / row["plan"])
    waits = sum(leg.duration for leg in p.ugv_legs if leg.mode == "wait")
    return waits / p.mission_time if p.mission_time else 0.0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--plans", default="data/results")
    args = ap.parse_args()
    old, new = read_results(args.old), read_results(args.new)
    ob, nb, ncp = _index(old), _index(new), _index(new, "paper-cp")
    groups = {}
    for key in nb:
        suite, scale, name, recharge = key
        if recharge != "rate":
            continue
        kind = _road_type(suite, name)
        groups.setdefault((suite, kind, scale), []).append(key)
    print(
        "| suite | type | scale | n | previous best min | best min | change %"
        " | best vs paper-cp % | worse than previous | gap previous % | "
        "gap % | UGV standing % | compute max s |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    order = {"small": 0, "medium": 1, "large": 2}
    for (suite, kind, scale), keys in sorted(
        groups.items(), key=lambda g: (g[0][0], g[0][1], order[g[0][2]])
    ):
        f = lambda r, k: float(r[k])  # noqa: E731
        now = [f(nb[k], "mission_time_min") for k in keys]
        then = [f(ob[k], "mission_time_min") for k in keys if k in ob]
        cp = [f(ncp[k], "mission_time_min") for k in keys if k in ncp]
        worse = sum(
            f(nb[k], "mission_time_min") > f(ob[k], "mission_time_min") + 1e-6
            for k in keys
            if k in ob
        )
        gap_then = [100 * f(ob[k], "gap") for k in keys if k in ob]
        gap_now = [100 * f(nb[k], "gap") for k in keys]
        stand = [100 * _standing(Path(args.plans), nb[k]) for k in keys]
        vs_cp = (
            f"{100 * (statistics.mean(now) / statistics.mean(cp) - 1):+.1f}"
            if len(cp) == len(now)
            else "n/a"
        )
        m_then = statistics.mean(then) if then else float("nan")
        change = (
            f"{100 * (statistics.mean(now) / m_then - 1):+.1f}"
            if then
            else "n/a"
        )
        print(
            f"| {suite} | {kind or '-'} | {scale} | {len(keys)} | "
            f"{m_then:.1f} | {statistics.mean(now):.1f} | {change} | {vs_cp}"
            f" | {worse} | "
            f"{statistics.mean(gap_then) if gap_then else float('nan'):.1f}"
            f" | {statistics.mean(gap_now):.1f} | "
            f"{statistics.mean(stand):.0f} | "
            f"{max(f(nb[k], 'compute_s') for k in keys):.1f} |"
        )


if __name__ == "__main__":
    main()
