"""The mission builder: contiguous legs, fuel kept, lazy recharges, rides
that copy the UGV, rendezvous where both wait for each other."""

import pytest

from uavugv import UAV, UGV, Plan, RechargeModel, Scenario, verify
from uavugv.model.legs import Mode
from uavugv.model.records import SplitDetails
from uavugv.planners.timeline import MissionBuilder

DEPOT = (0.0, 0.0)


def _plan(builder, points):
    scenario = Scenario(DEPOT, points)
    return builder.to_plan(scenario, "test", SplitDetails((), ()))


def test_round_trip_flight_with_recharge_verifies():
    """Fly out and back, recharge at the depot: contiguous, fuel right."""
    uav = UAV()
    b = MissionBuilder(DEPOT, uav, UGV())
    b.uav_fly([DEPOT, (3000.0, 0.0), DEPOT], [0])
    b.uav_recharge()
    b.ugv_wait_until(b.uav_time)
    p = _plan(b, [[3000.0, 0.0]])
    assert verify(p).ok, str(verify(p))
    fly, charge = p.uav_legs
    assert fly.fuel0 - fly.fuel1 == pytest.approx(uav.power * fly.duration)
    assert charge.fuel1 == pytest.approx(uav.capacity)
    assert charge.duration == pytest.approx(
        (uav.capacity - fly.fuel1) / uav.recharge.power
    )


def test_ride_copies_the_ugv_legs():
    """A ride has exactly the path and times of the UGV's drive legs."""
    b = MissionBuilder(DEPOT, UAV(), UGV())
    t0, _ = b.ugv_drive([DEPOT, (1000.0, 0.0)], [0])
    _, t3 = b.ugv_drive([(1000.0, 0.0), DEPOT])
    b.uav_ride(t0, t3)
    rides = [leg for leg in b.uav_legs if leg.mode == Mode.RIDE]
    drives = [leg for leg in b.ugv_legs if leg.mode == Mode.DRIVE]
    assert [(r.t0, r.t1, r.path) for r in rides] == [
        (d.t0, d.t1, d.path) for d in drives
    ]
    assert verify(_plan(b, [[1000.0, 0.0]])).ok


@pytest.mark.parametrize("model", ["rate", "constant"])
def test_fly_while_driving_meets_and_charges_lazily(model):
    """The UAV flies a detour while the UGV drives the chord; the second
    flight's charge is only what it lacks (rate model)."""
    uav = UAV(capacity=120_000.0, recharge=RechargeModel(model))
    b = MissionBuilder(DEPOT, uav, UGV())
    meet = (4000.0, 0.0)
    legs = (
        (DEPOT, meet, (2000.0, 1000.0)),
        (meet, DEPOT, (2000.0, -1000.0)),
    )
    for k, (start, end, detour) in enumerate(legs):
        b.fly_while_driving(
            [start, detour, end],
            [k],
            lambda s=start, e=end: b.ugv_drive([s, e]),
        )
    p = _plan(b, [[2000.0, 1000.0], [2000.0, -1000.0]])
    report = verify(p)
    assert report.ok, str(report)
    charges = [leg for leg in p.uav_legs if leg.mode == Mode.RECHARGE]
    flights = [leg for leg in p.uav_legs if leg.mode == Mode.FLY]
    assert len(flights) == 2 and charges
    for c in charges:
        if model == "rate":
            used = flights[1].fuel0 - flights[1].fuel1
            assert c.fuel1 - c.fuel0 <= used + 1e-3
    # both vehicles end together at the depot
    assert p.uav_legs[-1].t1 == pytest.approx(p.ugv_legs[-1].t1)


def test_idle_vehicles_get_a_stationary_leg():
    """A builder that did nothing gives one zero-length wait each."""
    uav_legs, ugv_legs = MissionBuilder(DEPOT, UAV(), UGV()).legs()
    assert [leg.mode for leg in uav_legs] == [Mode.WAIT]
    assert ugv_legs[0].duration == 0
    assert isinstance(_plan(MissionBuilder(DEPOT, UAV(), UGV()), []), Plan)
