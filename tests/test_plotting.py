"""Every 2D figure draws on the axes it is given."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from uavugv import plan
from uavugv.experiments.generate import road_scenario
from uavugv.views.plotting import (
    plot_coverage,
    plot_fuel,
    plot_mission,
    plot_scenario,
    plot_subproblem,
    plot_subproblems,
    plot_timeline,
)


@pytest.fixture(scope="module")
def road_plan():
    """A verified paper-greedy plan on a small type-B road scenario."""
    return plan(road_scenario("small", "B", seed=1), "paper-greedy")


def drawn(ax) -> int:
    return len(ax.lines) + len(ax.collections) + len(ax.patches)


@pytest.mark.parametrize(
    "draw",
    [
        lambda p, ax: plot_scenario(p.scenario, ax=ax),
        lambda p, ax: plot_coverage(
            p.scenario,
            [p.scenario.depot, *p.stops],
            p.uav.coverage_radius,
            ax=ax,
        ),
        lambda p, ax: plot_subproblem(p, 0, ax=ax),
        lambda p, ax: plot_mission(p, ax=ax),
        lambda p, ax: plot_timeline(p, ax=ax),
        lambda p, ax: plot_fuel(p, ax=ax),
    ],
)
def test_plot_draws_on_given_axes(road_plan, draw):
    """The function draws onto the axes passed and returns nothing."""
    fig, ax = plt.subplots()
    assert draw(road_plan, ax) is None
    assert drawn(ax) > 0
    plt.close(fig)


def test_mission_plot_draws_every_drive_and_flight(road_plan):
    """One line per UGV drive and per UAV flight (plus the roads)."""
    fig, ax = plt.subplots()
    plot_mission(road_plan, ax=ax)
    drives = sum(leg.mode == "drive" for leg in road_plan.ugv_legs)
    flights = sum(leg.mode == "fly" for leg in road_plan.uav_legs)
    roads = len(road_plan.scenario.road.edges)
    assert len(ax.lines) == drives + flights + roads
    plt.close(fig)


def test_timeline_covers_the_mission(road_plan):
    """Timeline bars span the whole mission on both rows."""
    fig, ax = plt.subplots()
    plot_timeline(road_plan, ax=ax)
    assert ax.get_xlim()[1] == pytest.approx(road_plan.mission_time / 60)
    plt.close(fig)


def test_subproblem_index_is_checked(road_plan):
    """Asking for a subproblem that does not exist is an IndexError."""
    with pytest.raises(IndexError, match="does not exist"):
        plot_subproblem(road_plan, 99)
    plot_subproblems(road_plan)
    plt.close("all")


def test_allocation_only_draws_no_flights(road_plan):
    """flights=False draws the allocation (Fig. 3c-d) without flights."""
    with_flights, alone = plt.subplots()[1], plt.subplots()[1]
    plot_subproblem(road_plan, 0, ax=with_flights)
    plot_subproblem(road_plan, 0, ax=alone, flights=False)
    n = road_plan.info.details.subproblems[0].flights
    assert len(with_flights.lines) - len(alone.lines) == n
    plt.close("all")
