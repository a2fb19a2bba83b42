"""How much of what the committed ``best`` plans fly on type B roads the
UAV's range forces: the least flight of any plan
(:mod:`uavugv.solvers.flown`, the off-road points partitioned into
flights within one battery), against the contracted tour without the
range and the flights of the committed plans.

Usage::

    python benchmarks/road_flown.py [--out data/results/road-flown.md]

On type B roads every point lies off the road, so the UAV flies to each
(:func:`uavugv.experiments.generate.road_scenario`). Without its range the
least it could fly is a tour through the points with the road contracted
to one node (Held and Karp's bound on it,
:func:`uavugv.solvers.held_karp.contracted_ascent`); with the range, the
least flight is :func:`uavugv.solvers.flown.least_flown`'s. The least
flight with its recharges is also a bound on the UAV's time, and so on the
mission, next to the benchmark's lower bound.
"""

from __future__ import annotations

import argparse
import csv
import math
from itertools import pairwise
from pathlib import Path

import numpy as np

from uavugv.model.geometry import distance_matrix
from uavugv.model.io import read_scenario
from uavugv.model.legs import Mode
from uavugv.model.mission import load_plan
from uavugv.model.vehicles import UAV
from uavugv.solvers.bounds import distance_to_road
from uavugv.solvers.flown import least_flown
from uavugv.solvers.held_karp import contracted_ascent

ROOT = Path(__file__).resolve().parents[1]
SCALES = ("small", "medium", "large")


def flown(plan) -> float:
    """The distance the plan's UAV flies, m."""
    return sum(
        math.dist(a, b)
        for leg in plan.uav_legs
        if leg.mode == Mode.FLY
        for a, b in pairwise(leg.path)
    )


def contracted_tour(scenario) -> float:
    """Held and Karp's bound on the tour through the off-road points with
    the road contracted to a node, m."""
    off = scenario.points[scenario.point_nodes < 0]
    gap = distance_to_road(off, scenario.road)
    return contracted_ascent(distance_matrix(off), gap)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--out", type=Path, default=ROOT / "data/results/road-flown.md"
    )
    args = parser.parse_args()
    uav = UAV()
    table = (ROOT / "data/results/benchmark.csv").read_text()
    rows = {
        (r["scale"], r["scenario"]): r
        for r in csv.DictReader(table.splitlines())
        if r["suite"] == "road"
        and r["method"] == "best"
        and r["fleet"] == "1x1c1"
        and r["recharge"] == "rate"
    }
    lines = [
        "# Type B roads: what the UAV's range makes it fly",
        "",
        "Written by `benchmarks/road_flown.py` from the committed benchmark"
        " (rate model, `best`). Tour: Held and Karp's bound on a tour"
        " through the off-road points with the road contracted to a node"
        " (no range); least: the least flight of any plan within the"
        " range (`uavugv.solvers.flown`, proven optimal unless marked *);"
        " flown: the committed plan's. Distances in km; the UAV bound is"
        " the least flight with its recharges, next to the benchmark's"
        " lower bound and the plan's mission, min.",
        "",
        "| scenario | points | flights | tour | least | flown | flown / "
        "least | UAV bound | lower bound | best |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    summary, above = [], []
    for scale in SCALES:
        ratios = []
        for k in (2, 4, 6, 8, 10):
            name = f"{scale}-{k:02d}"
            row = rows[(scale, name)]
            s = read_scenario(ROOT / f"data/scenarios/road/{name}.json")
            least = least_flown(s, uav, time_limit=60.0)
            plan = load_plan(ROOT / "data/results" / row["plan"])
            tour, got = contracted_tour(s), flown(plan)
            ratios.append((got / least.distance, least.distance / tour))
            if least.uav_time / 60 > float(row["lower_bound_min"]):
                above.append(name)
            mark = "" if least.proven else "*"
            lines.append(
                f"| road {name} | {len(least.points)} | {least.flights} | "
                f"{tour / 1000:.1f} | {least.distance / 1000:.1f}{mark} | "
                f"{got / 1000:.1f} | {got / least.distance:.2f} | "
                f"{least.uav_time / 60:.1f} | "
                f"{float(row['lower_bound_min']):.1f} | "
                f"{float(row['mission_time_min']):.1f} |"
            )
        mean = np.mean(ratios, axis=0)
        summary.append(
            f"- {scale}: the plans fly {100 * (mean[0] - 1):.0f} % more "
            f"than the least flight, which is {100 * (mean[1] - 1):.1f} % "
            "above the tour without the range (means)."
        )
    summary.append(
        f"- The UAV bound is above the benchmark's lower bound on "
        f"{len(above)} of {5 * len(SCALES)} scenarios"
        + (f" ({', '.join(above)})." if above else ".")
    )
    lines += ["", *summary]
    args.out.write_text("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
