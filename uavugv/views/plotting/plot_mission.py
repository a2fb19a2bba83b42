from __future__ import annotations

from ...model.mission import Plan
from ._style import (
    BOTH,
    STOP,
    UAV,
    UGV,
    axes,
    draw_ground,
    finish_map,
    km,
)


def plot_mission(plan: Plan, ax=None) -> None:
    """The whole mission: UGV route, UAV flights, stops (paper Fig. 4c).

    Points are coloured by the vehicle that visits them.
    """
    if hasattr(plan, "fleet"):
        from .plot_fleet import plot_fleet_mission

        plot_fleet_mission(plan, ax=ax)
        return
    ax = axes(ax)
    scenario = plan.scenario
    draw_ground(ax, scenario, points=False)
    for k, leg in enumerate(g for g in plan.ugv_legs if g.mode == "drive"):
        ax.plot(
            *km(leg.path).T,
            color=UGV,
            lw=2.5,
            zorder=2,
            label="UGV route" if k == 0 else None,
        )
    for k, leg in enumerate(a for a in plan.uav_legs if a.mode == "fly"):
        ax.plot(
            *km(leg.path).T,
            color=UAV,
            lw=1,
            ls="--",
            zorder=3,
            label="UAV flights" if k == 0 else None,
        )
    by = plan.visited_by()
    colours = {1: UAV, 2: UGV, 3: BOTH}
    names = {1: "visited by UAV", 2: "visited by UGV", 3: "by both"}
    for code, colour in colours.items():
        mask = by == code
        if mask.any():
            ax.scatter(
                *km(scenario.points[mask]).T,
                s=18,
                color=colour,
                zorder=4,
                label=names[code],
            )
    if plan.stops:
        ax.scatter(
            *km(plan.stops).T,
            marker="^",
            s=90,
            color=STOP,
            zorder=6,
            label="refuel stops",
        )
        for k, (x, y) in enumerate(km(plan.stops), start=1):
            ax.annotate(
                str(k),
                (x, y),
                textcoords="offset points",
                xytext=(5, 5),
                fontsize=8,
                color=STOP,
            )
    m = plan.metrics
    finish_map(
        ax,
        f"{plan.method}: {m.mission_time / 60:.0f} min, "
        f"{m.total_energy / 1e6:.1f} MJ",
    )
    ax.legend(loc="best", fontsize="x-small")
