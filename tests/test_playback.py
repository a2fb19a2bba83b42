"""Playback: where each vehicle is at a time, and the UAV's fuel curve."""

import pytest

from uavugv.model.legs import Leg, Mode
from uavugv.views.playback import fuel_curve, state_at

LEGS = (
    Leg(
        Mode.FLY,
        0.0,
        100.0,
        ((0.0, 0.0), (600.0, 0.0), (600.0, 400.0)),
        (),
        1000.0,
        800.0,
    ),
    Leg(Mode.RECHARGE, 100.0, 150.0, ((600.0, 400.0),), (), 800.0, 900.0),
)


def test_position_moves_along_the_path_by_length():
    """Half-way through a 1 km flight the UAV is 500 m along its path."""
    state = state_at(LEGS, 50.0)
    assert state["mode"] == "fly" and state["leg"] == 0
    assert state["xy"] == pytest.approx((500.0, 0.0))
    assert state["fuel"] == pytest.approx(900.0)
    assert state_at(LEGS, 80.0)["xy"] == pytest.approx((600.0, 200.0))


def test_after_the_end_the_vehicle_is_done_where_it_stopped():
    """Past the last leg: mode done, at the last place, last fuel."""
    state = state_at(LEGS, 1e6)
    assert state["mode"] == "done"
    assert state["xy"] == (600.0, 400.0) and state["fuel"] == 900.0
    assert state_at((), 5.0)["mode"] == "done"


def test_fuel_curve_breakpoints():
    """Two breakpoints per leg: start and end of each."""
    times, fuel = fuel_curve(LEGS)
    assert times.tolist() == [0.0, 100.0, 100.0, 150.0]
    assert fuel.tolist() == [1000.0, 800.0, 800.0, 900.0]


def test_charging_counts_uavs_on_each_ugv():
    from uavugv import free_scenario, plan
    from uavugv.verify.fleet_rules import most_at_once
    from uavugv.views.playback import charging_on, timelines

    p = plan(
        free_scenario("small", 12, seed=4),
        "paper-cp",
        uavs=3,
        chargers=2,
        time_limit=20,
        sortie_time_limit=0.5,
    )
    times, count = charging_on(p, "ugv1")
    spans = [
        (leg.t0, leg.t1)
        for vid, legs in timelines(p)
        if vid.startswith("uav")
        for leg in legs
        if leg.mode == "recharge" and leg.ugv == "ugv1"
    ]
    assert count.max() == most_at_once(spans)[0] <= 2
    assert count[-1] == 0 and (times[1:] >= times[:-1]).all()
