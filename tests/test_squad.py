"""Several UAVs on one UGV: the paper's mission flown by a squad."""

from __future__ import annotations

import math

import pytest
from helpers import assert_valid

from uavugv import UAV, RechargeModel, free_scenario, plan
from uavugv.model.fleet import Fleet
from uavugv.model.legs import Mode
from uavugv.planners.squad import UavTrack, schedule_round_trips

# A tenth of the meet-anywhere search's evaluations: the properties
# tested hold for any budget, and no time limit binds.
FAST = {
    "time_limit": 20.0,
    "sortie_time_limit": 0.5,
    "rendezvous_max_evals": 3000,
}


@pytest.fixture(scope="module")
def scenario():
    return free_scenario("small", 14, seed=2)


@pytest.fixture(scope="module")
def alone(scenario):
    return plan(scenario, "paper-cp", **FAST)


def test_one_uav_squad_is_the_paper_mission(scenario, alone):
    from uavugv.model.ground import Ground
    from uavugv.planners.squad import paper_squad

    uav_legs, ugv_legs = paper_squad(
        Ground.of(scenario), alone.info.details, [alone.uav], alone.ugv, 1, 1
    )
    end = max(uav_legs[0][-1].t1, ugv_legs[-1].t1)
    assert end == pytest.approx(alone.mission_time, rel=1e-9)


@pytest.mark.parametrize("k, chargers", [(2, 1), (2, 2), (3, 1), (4, 2)])
def test_squads_verify_and_are_no_slower(scenario, alone, k, chargers):
    p = plan(scenario, "paper-cp", uavs=k, chargers=chargers, **FAST)
    assert_valid(p)
    assert p.fleet.k == k
    assert p.mission_time <= alone.mission_time + 1e-6
    team = p.info.details.teams[0]
    assert team.method == "squad"


def test_more_uavs_shorten_the_stops(scenario, alone):
    two = plan(scenario, "paper-cp", uavs=2, chargers=2, **FAST)
    assert two.mission_time < alone.mission_time
    # Both UAVs fly.
    flown = {
        vid
        for vid, legs in two.legs.items()
        if any(leg.mode == Mode.FLY for leg in legs)
    }
    assert flown == {"uav1", "uav2"}


def test_different_uavs_plan_and_verify(scenario):
    fleet = Fleet(
        (
            UAV(),
            UAV(capacity=400_000.0, speed=12.0),
            UAV(recharge=RechargeModel("constant")),
        ),
        Fleet.of().ugvs,
    )
    for method in ("paper-cp", "best"):
        p = plan(scenario, method, fleet=fleet, **FAST)
        assert_valid(p)


def _trips(n, radius):
    """n round trips to single points at ``radius`` from the base."""
    angles = [2 * math.pi * i / n for i in range(n)]
    points = [(radius * math.cos(a), radius * math.sin(a)) for a in angles]
    return [(i,) for i in range(n)], points


@pytest.mark.parametrize("k, trips", [(1, 3), (2, 4), (3, 7)])
def test_enough_chargers_give_rounds_of_trip_plus_charge(k, trips):
    """Equal trips, a charger per UAV: ceil(trips / k) rounds of one flight
    and one full-energy recharge each."""
    uav = UAV()
    routes, points = _trips(trips, 2000.0)
    tracks = [UavTrack(uav, 0.0, (0.0, 0.0), uav.capacity) for _ in range(k)]
    schedule_round_trips(tracks, (0.0, 0.0), routes, points, k, "ugv1")
    flight = 4000.0 / uav.speed
    charge = uav.recharge.duration(uav.power * flight)
    end = max(t.time for t in tracks)
    assert end == pytest.approx(math.ceil(trips / k) * (flight + charge))
    assert all(t.fuel == pytest.approx(uav.capacity) for t in tracks)


def test_one_charger_is_shared_in_turn():
    """Two UAVs, one charger, two equal trips: both fly at once, then
    charge one after the other."""
    uav = UAV()
    routes, points = _trips(2, 2000.0)
    tracks = [UavTrack(uav, 0.0, (0.0, 0.0), uav.capacity) for _ in range(2)]
    schedule_round_trips(tracks, (0.0, 0.0), routes, points, 1, "ugv1")
    flight = 4000.0 / uav.speed
    charge = uav.recharge.duration(uav.power * flight)
    assert max(t.time for t in tracks) == pytest.approx(flight + 2 * charge)
    spans = sorted(
        (leg.t0, leg.t1)
        for t in tracks
        for leg in t.legs
        if leg.mode == Mode.RECHARGE
    )
    assert spans[0][1] <= spans[1][0] + 1e-9
