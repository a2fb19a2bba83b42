"""The README's mission figure: `paper-cp` and `best` side by side on a
small type-B road scenario (targets off the roads), with their timelines.

Usage::

    python benchmarks/readme_figure.py

writes ``data/results/figures/readme-mission.png``.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import uavugv
from uavugv.views.plotting import plot_mission, plot_timeline


def main() -> None:
    scenario = uavugv.road_scenario("small", "B", seed=1)
    plans = [
        uavugv.plan(scenario, m, time_limit=20, sortie_time_limit=0.5)
        for m in ("paper-cp", "best")
    ]
    for p in plans:
        assert uavugv.verify(p).ok
    fig = plt.figure(figsize=(12, 8.2))
    grid = fig.add_gridspec(3, 2, height_ratios=[5, 0.9, 0.9])
    for k, p in enumerate(plans):
        plot_mission(p, ax=fig.add_subplot(grid[0, k]))
        plot_timeline(p, ax=fig.add_subplot(grid[1 + k, :]))
    fig.tight_layout()
    out = "data/results/figures/readme-mission.png"
    fig.savefig(out, dpi=90, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
