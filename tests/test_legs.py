"""Legs, leg modes and metrics."""

import json

import pytest

from uavugv.model.legs import (
    UAV_MODES,
    UGV_MODES,
    Leg,
    Mode,
    compute_metrics,
)


def test_modes_read_and_write_as_their_names():
    """A Mode equals its file name and is written as it."""
    assert Mode.FLY == "fly" and str(Mode.RECHARGE) == "recharge"
    leg = Leg("fly", 0.0, 10.0, ((0, 0), (100, 0)), (), 5.0, 4.0)
    assert leg.mode is Mode.FLY
    assert json.loads(json.dumps(leg.to_dict()))["mode"] == "fly"
    assert set(UAV_MODES) & set(UGV_MODES) == {Mode.WAIT}


def test_unknown_mode_is_kept_for_the_verifier():
    """A mode no vehicle has is kept as given, so it can be reported."""
    leg = Leg.from_dict({"mode": "hover", "t0": 0, "t1": 1, "path": [[0, 0]]})
    assert leg.mode == "hover" and not isinstance(leg.mode, Mode)


def test_round_trip_and_length():
    """to_dict / from_dict give the leg back; length is the path's."""
    leg = Leg(Mode.DRIVE, 1.0, 3.0, ((0.0, 0.0), (3.0, 4.0)), (2,))
    assert Leg.from_dict(leg.to_dict()) == leg
    assert leg.length == 5.0 and leg.duration == 2.0
    assert leg.with_visits((5,)).visits == (2, 5)


def test_metrics_of_hand_made_timelines():
    """Flight and drive time, energies, mission end, counts."""
    uav = (
        Leg(Mode.FLY, 0, 100, ((0, 0), (1000, 0)), (), 10_000, 9_000),
        Leg(Mode.RECHARGE, 100, 150, ((1000, 0),), (), 9_000, 9_500),
        Leg(Mode.RIDE, 150, 250, ((1000, 0), (0, 0)), (), 9_500, 9_500),
    )
    ugv = (
        Leg(Mode.DRIVE, 0, 50, ((0, 0), (1000, 0))),
        Leg(Mode.WAIT, 50, 150, ((1000, 0),)),
        Leg(Mode.DRIVE, 150, 250, ((1000, 0), (0, 0))),
    )
    m = compute_metrics(uav, ugv, 10.0, 100.0, idle_power=1.0)
    assert m.mission_time == 250
    assert m.uav_flight_time == 100 and m.uav_energy == 1000
    assert m.ugv_drive_time == 150 and m.ugv_wait_time == 100
    assert m.ugv_energy == pytest.approx(150 * 100 + 100 * 1.0)
    assert m.total_energy == m.uav_energy + m.ugv_energy
    assert (m.flights, m.recharges) == (1, 1)
