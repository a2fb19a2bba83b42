"""Benchmark figures (not a test): time limits and a 300-point scenario.

Usage: python benchmarks/bench_limits.py

1. ``--time-limit`` adherence: plans a generated large scenario with
   ``best`` under budgets of 5, 15 and 40 s and prints wall time / budget.
2. Scale: plans a 300-point free scenario (scale factor 9) with ``best``
   and ``paper-cp`` in fresh processes; prints wall time and peak RSS.
"""

import json
import subprocess
import sys

CHILD = r"""
import json, resource, sys, time
from uavugv import plan, verify
from uavugv.experiments.generate import free_scenario
n, method, limit = int(sys.argv[1]), sys.argv[2], float(sys.argv[3])
s = free_scenario("large" if n == 100 else 9.0, n, seed=1)
t = time.perf_counter()
p = plan(s, method, time_limit=limit)
wall = time.perf_counter() - t
print(json.dumps({"wall": wall, "mission_min": p.mission_time / 60,
                  "valid": verify(p).ok, "chosen": p.info.chosen,
                  "rss_mib": resource.getrusage(
                      resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def run(n, method, limit):
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(n), method, str(limit)],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout)


print("time limits, large (100 points), best:")
for limit in (5, 15, 40):
    r = run(100, "best", limit)
    print(
        f"  budget {limit:>4} s: wall {r['wall']:6.1f} s "
        f"({r['wall'] / limit:.2f} x), mission {r['mission_min']:.0f} "
        f"min, valid {r['valid']}, chosen {r['chosen']}"
    )
print("300 points, scale factor 9, default budget (120 s):")
for method in ("paper-cp", "best"):
    r = run(300, method, 120)
    print(
        f"  {method:<9} wall {r['wall']:6.1f} s, peak {r['rss_mib']:.0f} "
        f"MiB, mission {r['mission_min']:.0f} min, valid {r['valid']}"
    )
