"""Every 2D figure draws on the axes it is given."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from uavugv import plan
from uavugv.experiments.generate import free_scenario, road_scenario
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


@pytest.fixture(scope="module")
def fleet_plan():
    """Two UAVs sharing one charger on one UGV, with a second UGV."""
    return plan(
        free_scenario("small", 12, seed=4),
        "paper-cp",
        uavs=3,
        ugvs=2,
        time_limit=20,
        sortie_time_limit=0.5,
    )


def test_fleet_map_has_a_legend_entry_per_moving_vehicle(fleet_plan):
    fig, ax = plt.subplots()
    plot_mission(fleet_plan, ax=ax)
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    for vid, legs in fleet_plan.legs.items():
        moves = any(leg.mode in ("fly", "drive") for leg in legs)
        kind = "flights" if vid.startswith("uav") else "route"
        assert (f"{vid} {kind}" in labels) == moves
    colours = {
        line.get_color()
        for line in ax.get_lines()
        if line.get_label().startswith(("uav", "ugv"))
    }
    assert len(colours) == len(
        [label for label in labels if label.startswith(("uav", "ugv"))]
    )
    plt.close(fig)


def test_fleet_timeline_has_a_row_per_vehicle_and_charger_use(fleet_plan):
    fig, ax = plt.subplots()
    plot_timeline(fleet_plan, ax=ax)
    rows = [t.get_text() for t in ax.get_yticklabels()]
    assert set(fleet_plan.legs) <= set(rows)
    assert "ugv1 charging (of 1)" in rows
    plt.close(fig)


def test_fleet_fuel_has_a_curve_per_uav(fleet_plan):
    fig, ax = plt.subplots()
    plot_fuel(fleet_plan, ax=ax)
    labels = {line.get_label() for line in ax.get_lines()}
    assert {"uav1", "uav2", "uav3"} <= labels
    plt.close(fig)


def test_sweep_figure_has_median_lines_per_method():
    from uavugv.views.plotting.plot_sweep import plot_sweep

    rows = [
        {
            "method": m,
            "capacity_kj": c,
            "feasible": True,
            "valid": True,
            "mission_time_min": t + c / 10,
            "energy_mj": 10.0,
        }
        for m in ("paper-cp", "best")
        for c in (200.0, 300.0)
        for t in (1.0, 2.0, 3.0)
    ]
    fig, axes = plt.subplots(1, 2)
    plot_sweep(rows, "capacity_kj", axes=axes)
    labels = [line.get_label() for line in axes[0].get_lines()]
    assert labels == ["paper-cp", "best"] or set(labels) == {
        "paper-cp",
        "best",
    }
    ys = axes[0].get_lines()[0].get_ydata()
    assert list(ys) == [22.0, 32.0]  # medians
    plt.close(fig)
