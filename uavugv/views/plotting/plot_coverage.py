from __future__ import annotations

import matplotlib.patches as mpatches

from ...model.scenario import Scenario
from ._style import STOP, axes, draw_ground, finish_map, km


def plot_coverage(scenario: Scenario, stops, radius: float, ax=None) -> None:
    """Refuel stops with the UAV's coverage circles (paper Fig. 3b).

    Parameters
    ----------
    scenario
        The scenario.
    stops
        (k, 2) stop coordinates, m (the depot may be among them).
    radius
        Coverage radius, m (``uav.coverage_radius``).
    """
    ax = axes(ax)
    draw_ground(ax, scenario)
    for k, (x, y) in enumerate(km(stops)):
        ax.add_patch(
            mpatches.Circle(
                (x, y),
                radius / 1000,
                fill=True,
                alpha=0.08,
                color=STOP,
                zorder=0,
            )
        )
        ax.add_patch(
            mpatches.Circle(
                (x, y), radius / 1000, fill=False, color=STOP, lw=1, zorder=2
            )
        )
        ax.scatter(
            [x],
            [y],
            marker="^",
            s=80,
            color=STOP,
            zorder=6,
            label="refuel stops" if k == 0 else None,
        )
    finish_map(ax, f"{len(stops)} refuel stops, radius {radius / 1000:.2f} km")
    ax.autoscale_view()
    ax.legend(loc="best", fontsize="small")
