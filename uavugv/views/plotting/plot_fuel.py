from __future__ import annotations

from ...model.mission import Plan
from ..playback import fuel_curve
from ._style import UAV, axes


def plot_fuel(plan: Plan, ax=None) -> None:
    """The UAV's energy over the mission, with capacity and reserve."""
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(10, 2.5))
    ax = axes(ax)
    if hasattr(plan, "fleet"):  # a fleet: one curve per UAV, its colour
        from .plot_fleet import vehicle_colours

        colours = vehicle_colours(plan)
        for vid in plan.fleet.uav_ids:
            t, fuel = fuel_curve(plan.legs[vid])
            ax.plot(t / 60, fuel / 1000, color=colours[vid], lw=1.5, label=vid)
        uav = plan.fleet.uavs[0]
    else:
        t, fuel = fuel_curve(plan.uav_legs)
        ax.plot(t / 60, fuel / 1000, color=UAV, lw=1.5)
        uav = plan.uav
    ax.axhline(
        uav.capacity / 1000, color="0.5", ls=":", lw=1, label="capacity"
    )
    ax.axhline(
        uav.reserve / 1000, color="tab:red", ls=":", lw=1, label="reserve"
    )
    ax.set_xlabel("time (min)")
    ax.set_ylabel("UAV energy (kJ)")
    ax.set_ylim(bottom=min(0, uav.reserve / 1000 - 5))
    ax.legend(fontsize="x-small", loc="lower right")
