"""2D figures of fleet plans: every vehicle its own colour and legend
entry; the timeline one row per vehicle with each UGV's charger use."""

from __future__ import annotations

from ..playback import charging_on, is_uav, timelines
from ._style import (
    MODE_COLOURS,
    STOP,
    axes,
    draw_ground,
    draw_leg_bar,
    finish_map,
    finish_timeline,
    km,
)

#: One colour per vehicle in id order; the first ones match a one-UAV plan.
UAV_COLOURS = ("tab:blue", "tab:cyan", "tab:purple", "tab:pink", "tab:olive")
UGV_COLOURS = ("tab:orange", "tab:brown", "tab:gray")


def vehicle_colours(plan) -> dict[str, str]:
    """Vehicle id -> its colour."""
    out, seen = {}, {True: 0, False: 0}
    for vid, _ in timelines(plan):
        kind = is_uav(vid)
        palette = UAV_COLOURS if kind else UGV_COLOURS
        out[vid] = palette[seen[kind] % len(palette)]
        seen[kind] += 1
    return out


def plot_fleet_mission(plan, ax=None) -> None:
    """Every UGV's route (solid) and UAV's flights (dashed) in its own
    colour; points in the colour of the vehicle that visited them first."""
    ax = axes(ax)
    scenario = plan.scenario
    draw_ground(ax, scenario, points=False)
    colours = vehicle_colours(plan)
    first: dict[int, str] = {}
    for vid, legs in sorted(
        timelines(plan), key=lambda item: not is_uav(item[0])
    ):
        uav = is_uav(vid)
        mode = "fly" if uav else "drive"
        drawn = False
        for leg in legs:
            for i in leg.visits:
                first.setdefault(i, vid)
            if leg.mode != mode:
                continue
            ax.plot(
                *km(leg.path).T,
                color=colours[vid],
                lw=1 if uav else 2.5,
                ls="--" if uav else "-",
                zorder=3 if uav else 2,
                label=None
                if drawn
                else f"{vid} {'flights' if uav else 'route'}",
            )
            drawn = True
    for vid, colour in colours.items():
        mine = [i for i, v in first.items() if v == vid]
        if mine:
            ax.scatter(
                *km(scenario.points[mine]).T,
                s=18,
                color=colour,
                zorder=4,
                edgecolors="k" if is_uav(vid) else "none",
                linewidths=0.4,
            )
    if plan.stops:
        ax.scatter(
            *km(plan.stops).T,
            marker="^",
            s=70,
            color=STOP,
            zorder=6,
            label="refuel stops",
        )
    m = plan.metrics
    f = plan.fleet
    finish_map(
        ax,
        f"{plan.method}, {f.k} UAV(s) and {f.m} UGV(s): "
        f"{m.mission_time / 60:.0f} min, {m.total_energy / 1e6:.1f} MJ",
    )
    ax.legend(loc="best", fontsize="x-small")


def plot_fleet_timeline(plan, ax=None) -> None:
    """One row per vehicle (fly, ride, recharge, wait, drive), and under
    each UGV the number of UAVs charging on it against its chargers."""
    if ax is None:
        import matplotlib.pyplot as plt

        rows = len(plan.legs) + plan.fleet.m
        _, ax = plt.subplots(figsize=(10, 0.5 + 0.45 * rows))
    ax = axes(ax)
    labels, row = [], 0
    for vid, legs in reversed(timelines(plan)):
        if not is_uav(vid):
            times, count = charging_on(plan, vid)
            chargers = plan.fleet.chargers[plan.fleet.ugv_ids.index(vid)]
            top = max(chargers, int(count.max()) if len(count) else 1)
            ax.step(
                times / 60,
                row - 0.4 + 0.8 * count / top,
                where="post",
                color=MODE_COLOURS["recharge"],
                lw=1.2,
            )
            labels.append(f"{vid} charging (of {chargers})")
            row += 1
        for leg in legs:
            draw_leg_bar(ax, leg, row)
        labels.append(vid)
        row += 1
    finish_timeline(ax, plan, labels, loc="lower center", anchor=(0.5, 1.0))
