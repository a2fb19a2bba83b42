"""Benchmark figures (not a test): how long a slider re-plan takes.

Usage: python benchmarks/bench_widgets.py

Moves the capacity slider of a PlannerWidget through three values on a
small (scale factor 1.5, 30 points) and a medium (3, 60 points) scenario
with each cooperative method, and prints the re-plan times (figure and
metrics refresh included), then one cached revisit.
"""

import time

import matplotlib

matplotlib.use("Agg")

from uavugv.views.widgets import PlannerWidget


def timed(widget, kj):
    start = time.perf_counter()
    widget.capacity.value = kj
    return time.perf_counter() - start


for label, scale, n in (("small", 1.5, 30), ("medium", 3.0, 60)):
    for method in ("paper-greedy", "paper-cp"):
        widget = PlannerWidget(scale_factor=scale, n_points=n, method=method)
        times = [timed(widget, kj) for kj in (250.0, 350.0, 420.0)]
        cached = timed(widget, 250.0)
        print(
            f"{label:<7}{method:<14} re-plans: "
            + ", ".join(f"{t:.2f}" for t in times)
            + f" s; cached revisit {cached * 1000:.2f} ms"
        )
