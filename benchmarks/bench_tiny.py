"""Benchmark (not a test): best against exhaustive search on tiny scenarios.

Usage: python benchmarks/bench_tiny.py [--seeds 10] [--points 6]

For free-terrain scenarios of a few points (scale factor 1, so stops are
needed), compares the mission time of ``best`` with the exhaustive optimum
over every visiting order and split
(:mod:`uavugv.planners.exhaustive`) and with the
lower bound.
"""

import argparse
import statistics

from uavugv import UAV, UGV, plan
from uavugv.experiments.generate import free_scenario
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive
from uavugv.solvers.bounds import mission_lower_bound

ap = argparse.ArgumentParser()
ap.add_argument("--seeds", type=int, default=10)
ap.add_argument("--points", type=int, default=6)
args = ap.parse_args()
ratios, gaps = [], []
print(
    f"{'seed':>4} {'best min':>9} {'exhaustive':>11} {'bound':>7} "
    f"{'best/exh':>9} chosen"
)
for seed in range(args.seeds):
    s = free_scenario(1.0, args.points, seed=seed)
    best = plan(s, "best")
    exact = exhaustive(Ground.of(s), UAV(), UGV())
    bound = mission_lower_bound(s, UAV(), UGV()).bound
    ratios.append(best.mission_time / exact.mission_time)
    gaps.append(1 - bound / exact.mission_time)
    print(
        f"{seed:>4} {best.mission_time / 60:>9.1f} "
        f"{exact.mission_time / 60:>11.1f} {bound / 60:>7.1f} "
        f"{ratios[-1]:>9.3f} {best.info.chosen}"
    )
print(
    f"mean best/exhaustive {statistics.mean(ratios):.3f}, max "
    f"{max(ratios):.3f}; exhaustive within {100 * max(gaps):.0f} % of "
    "the bound at worst"
)
