"""Planning on a city-sized street network: wall time and peak memory.

Usage::

    python benchmarks/bench_map_scale.py [--side 141] [--targets 100]

A synthetic street grid of ``side`` x ``side`` nodes (50 m blocks, so 141
gives 19,881 nodes and 7 km across), with every street drawn through its
crossings as OpenStreetMap draws them, ``targets`` sites up to 150 m beside
the streets (none on them), projected nowhere (metres). Plans it with
``best`` (120 s budget) and ``paper-cp``, verifies each plan, and prints
the wall time and the process's peak resident memory.
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

import uavugv
from uavugv import RoadNetwork, Scenario


def street_grid(side: int, targets: int, seed: int = 0) -> Scenario:
    block = 50.0
    ij = np.array([(i, j) for i in range(side) for j in range(side)])
    nodes = ij * block
    index = ij[:, 0] * side + ij[:, 1]
    edges = [(k, k + 1) for k in index if (k + 1) % side != 0] + [
        (k, k + side) for k in index if k + side < side * side
    ]
    rng = np.random.default_rng(seed)
    # Beside a random street, 20-150 m off it.
    at = rng.uniform(0, (side - 1) * block, (targets, 2))
    off = rng.uniform(20, 150, targets) * rng.choice([-1, 1], targets)
    along_x = rng.random(targets) < 0.5
    at[along_x, 1] = np.round(at[along_x, 1] / block) * block + off[along_x]
    at[~along_x, 0] = np.round(at[~along_x, 0] / block) * block + off[~along_x]
    centre = nodes[len(nodes) // 2 + side // 2]
    return Scenario(tuple(centre), at, RoadNetwork(nodes, edges), name="grid")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--side", type=int, default=141)
    parser.add_argument("--targets", type=int, default=100)
    parser.add_argument(
        "--capacity",
        type=float,
        default=287.7,
        help="UAV battery, kJ (40 gives about 2 km of range: many stops)",
    )
    args = parser.parse_args()
    start = time.perf_counter()
    s = street_grid(args.side, args.targets)
    built = time.perf_counter() - start
    print(f"{s.describe()}, {len(s.road.edges)} edges; built in {built:.1f} s")
    for method in ("paper-cp", "best"):
        start = time.perf_counter()
        uav = uavugv.UAV(capacity=args.capacity * 1000)
        p = uavugv.plan(s, method, uav=uav, time_limit=120)
        wall = time.perf_counter() - start
        ok = uavugv.verify(p).ok
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(
            f"{method} ({args.capacity:g} kJ): {p.mission_time / 60:.1f} min, "
            f"{len(p.stops)} stops, {wall:.1f} s, "
            f"verified {ok}, peak memory so far {peak:.0f} MiB"
        )


if __name__ == "__main__":
    main()
