"""Shared colours and helpers of the 2D figures (kilometres on the axes)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

UAV = "tab:blue"
UGV = "tab:orange"
BOTH = "tab:purple"
POINT = "0.35"
DEPOT = "black"
STOP = "tab:red"
ROAD = "0.75"
MODE_COLOURS = {
    "fly": UAV,
    "ride": "tab:cyan",
    "recharge": "tab:green",
    "wait": "0.8",
    "drive": UGV,
}
KM = 1000.0


def axes(ax):
    """The axes to draw on: ``ax``, or new ones."""
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    return ax


def km(xy) -> np.ndarray:
    return np.asarray(xy, dtype=float).reshape(-1, 2) / KM


def finish_map(ax, title: str | None = None) -> None:
    ax.set_aspect("equal")
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    if title:
        ax.set_title(title)


def draw_ground(ax, scenario, *, points: bool = True) -> None:
    """Roads, points and the depot, under everything else."""
    if scenario.road is not None:
        nodes = km(scenario.road.nodes)
        for i, j in scenario.road.edges.tolist():
            ax.plot(
                *nodes[[i, j]].T,
                color=ROAD,
                lw=3,
                zorder=1,
                solid_capstyle="round",
            )
    if points and scenario.n_points:
        ax.scatter(
            *km(scenario.points).T,
            s=14,
            color=POINT,
            zorder=3,
            label="assignment points",
        )
    ax.scatter(
        *km(scenario.depot).T,
        marker="s",
        s=70,
        color=DEPOT,
        zorder=5,
        label="depot",
    )


def draw_leg_bar(ax, leg, row: float) -> None:
    """One leg of a timeline as a bar in its mode's colour (minutes)."""
    if leg.t1 > leg.t0:
        ax.broken_barh(
            [(leg.t0 / 60, (leg.t1 - leg.t0) / 60)],
            (row - 0.35, 0.7),
            facecolors=MODE_COLOURS[leg.mode],
        )


def finish_timeline(ax, plan, labels, *, loc: str, anchor) -> None:
    """Rows labelled, time in minutes over the mission, the mode key."""
    import matplotlib.patches as mpatches

    ax.set_yticks(range(len(labels)), labels)
    ax.set_xlabel("time (min)")
    ax.set_xlim(0, max(plan.mission_time / 60, 1e-9))
    handles = [
        mpatches.Patch(color=c, label=m) for m, c in MODE_COLOURS.items()
    ]
    ax.legend(
        handles=handles,
        ncol=5,
        fontsize="x-small",
        loc=loc,
        bbox_to_anchor=anchor,
    )
