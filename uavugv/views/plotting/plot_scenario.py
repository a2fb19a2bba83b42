from __future__ import annotations

from ...model.scenario import Scenario
from ._style import axes, draw_ground, finish_map


def plot_scenario(scenario: Scenario, ax=None) -> None:
    """The scenario: points, depot and roads (paper Fig. 3a)."""
    ax = axes(ax)
    draw_ground(ax, scenario)
    finish_map(ax, scenario.name or "scenario")
    ax.legend(loc="best", fontsize="small")
