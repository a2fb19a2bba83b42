from __future__ import annotations

import math

import matplotlib.patches as mpatches
import matplotlib.pyplot as plt

from ...model.mission import Plan
from ...model.records import PaperDetails, SubproblemRecord
from ._style import STOP, UAV, UGV, axes, draw_ground, finish_map, km


def plot_subproblem(
    plan: Plan, index: int, ax=None, *, flights: bool = True
) -> None:
    """One subproblem: its stops, allocated points and flights.

    The UGV's leg from O to D, the coverage circle of D and the points given
    to this subproblem: the allocation of paper Fig. 3c-d; with ``flights``
    (default) also the UAV's flights that visit them, the solution of
    Fig. 4a-b.
    """
    subproblems = _subproblems(plan)
    if not 0 <= index < len(subproblems):
        raise IndexError(
            f"subproblem {index} does not exist: the plan has "
            f"{len(subproblems)}"
        )
    sp = subproblems[index]
    ax = axes(ax)
    scenario = plan.scenario
    draw_ground(ax, scenario)
    o, d = km(sp.origin)[0], km(sp.destination)[0]
    radius = plan.uav.coverage_radius / 1000
    ax.add_patch(mpatches.Circle(d, radius, fill=False, color=STOP, lw=1))
    ax.plot(*zip(o, d), color=UGV, lw=2.5, label="UGV leg O to D")
    ax.scatter(*zip(o, d), marker="^", s=90, color=STOP, zorder=6)
    ax.annotate("O", o, textcoords="offset points", xytext=(6, -10))
    ax.annotate("D", d, textcoords="offset points", xytext=(6, -10))
    pts = scenario.points
    mine = sp.points
    if mine:
        ax.scatter(
            *km(pts[list(mine)]).T,
            s=26,
            color=UAV,
            zorder=5,
            label=f"{len(mine)} allocated points",
        )
    routes = []
    if sp.first:
        routes.append((sp.origin, sp.first, sp.destination))
    for r in sp.origin_sorties:
        routes.append((sp.origin, r, sp.origin))
    for r in sp.sorties:
        routes.append((sp.destination, r, sp.destination))
    for k, (a, route, b) in enumerate(routes if flights else []):
        path = km([a, *(pts[i] for i in route), b])
        ax.plot(
            *path.T,
            color=UAV,
            lw=1,
            ls="--",
            label="UAV flights" if k == 0 else None,
        )
    how = "rides" if sp.ride else f"{len(routes)} flights"
    finish_map(ax, f"subproblem {index + 1}: {len(mine)} points, {how}")
    ax.autoscale_view()
    ax.legend(loc="best", fontsize="x-small")


def plot_subproblems(plan: Plan, columns: int = 3) -> None:
    """Every subproblem in a grid of small maps."""
    n = len(_subproblems(plan))
    if n == 0:
        raise ValueError(f"a {plan.method} plan has no subproblems")
    rows = math.ceil(n / columns)
    cols = min(columns, n)
    fig, axs = plt.subplots(
        rows, cols, figsize=(4 * cols, 4 * rows), squeeze=False
    )
    for k, ax in enumerate(axs.flat):
        if k < n:
            plot_subproblem(plan, k, ax=ax)
        else:
            ax.set_visible(False)
    fig.tight_layout()


def _subproblems(plan: Plan) -> tuple[SubproblemRecord, ...]:
    """The subproblems a paper-framework plan records (none otherwise)."""
    details = plan.info.details
    return details.subproblems if isinstance(details, PaperDetails) else ()
