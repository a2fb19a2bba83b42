from __future__ import annotations

from ...model.mission import Plan
from ._style import axes, draw_leg_bar, finish_timeline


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
            draw_leg_bar(ax, leg, row)
    finish_timeline(
        ax, plan, ["UGV", "UAV"], loc="upper center", anchor=(0.5, 1.35)
    )
