from __future__ import annotations

import matplotlib.patches as mpatches

from ...model.mission import Plan
from ._style import MODE_COLOURS, axes


def plot_timeline(plan: Plan, ax=None) -> None:
    """Both vehicles' timelines: fly, ride, recharge, wait, drive."""
    if hasattr(plan, "fleet"):
        from .plot_fleet import plot_fleet_timeline

        plot_fleet_timeline(plan, ax=ax)
        return
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(10, 2.2))
    ax = axes(ax)
    for row, legs in ((1, plan.uav_legs), (0, plan.ugv_legs)):
        for leg in legs:
            if leg.t1 > leg.t0:
                ax.broken_barh(
                    [(leg.t0 / 60, (leg.t1 - leg.t0) / 60)],
                    (row - 0.35, 0.7),
                    facecolors=MODE_COLOURS[leg.mode],
                )
    ax.set_yticks([0, 1], ["UGV", "UAV"])
    ax.set_xlabel("time (min)")
    ax.set_xlim(0, max(plan.mission_time / 60, 1e-9))
    handles = [
        mpatches.Patch(color=c, label=m) for m, c in MODE_COLOURS.items()
    ]
    ax.legend(
        handles=handles,
        ncol=5,
        fontsize="x-small",
        loc="upper center",
        bbox_to_anchor=(0.5, 1.35),
    )
