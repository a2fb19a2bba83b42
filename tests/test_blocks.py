"""Flights in turn and in blocks (:mod:`uavugv.planners.blocks`): blocks
share the flights and the standing, and `best` for two UAVs on two
chargers weighs the fast-charged mission flown in blocks. The replays'
validity for every way is tested in test_pairs.py."""

from __future__ import annotations

from helpers import UNBOUND, shared_fleet_plan

import uavugv
from uavugv import UAV
from uavugv.planners.blocks import fly_in_blocks


def test_blocks_share_the_flights_and_the_standing():
    """In blocks of two on two chargers, every other flight is the second
    UAV's, and on a mission planned for a UAV that charges twice as fast
    the UGV stands less than in the one UAV's own mission: the two charge
    side by side."""
    scenario = uavugv.free_scenario("small", 20, seed=5)
    budget = {**UNBOUND, "rendezvous_max_evals": 3000}
    fast = UAV().replace(recharge=uavugv.RechargeModel(power=2 * 311.0))
    planned = uavugv.plan(scenario, "best", uav=fast, **budget)
    one = uavugv.plan(scenario, "best", **budget)
    shared = shared_fleet_plan(planned.replace(uav=UAV()), fly_in_blocks, 2, 2)
    assert shared is not None
    report = uavugv.verify(shared)
    assert report.ok, str(report)
    flights = {
        v: sum(g.mode.value == "fly" for g in shared.legs[v])
        for v in ("uav1", "uav2")
    }
    assert flights["uav1"] - flights["uav2"] in (0, 1)
    assert planned.metrics.flights == sum(flights.values())
    assert shared.metrics.ugv_wait_time < one.metrics.ugv_wait_time


def test_best_for_two_uavs_and_two_chargers_weighs_the_fast_charged_mission():
    """`best` for 2 UAVs on 2 chargers is no slower than the one-UAV
    mission of a UAV charging twice as fast (leapfrog and meet-anywhere
    only, as the team planner makes it) flown in blocks by the two real
    UAVs; that flown mission verifies (a time limit that does not bind:
    the same budgets, the same plans)."""
    from uavugv.planners.api import _team_plan
    from uavugv.planners.options import PlannerOptions

    scenario = uavugv.free_scenario("small", 20, seed=5)
    budget = {**UNBOUND, "rendezvous_max_evals": 3000}
    fast = UAV().replace(recharge=uavugv.RechargeModel(power=2 * 311.0))
    options = PlannerOptions().with_overrides(**budget)
    virtual = _team_plan(
        scenario, "best", uav=fast, ugv=uavugv.UGV(), options=options,
        searches_only=True,
    )  # fmt: skip
    assert {c.method for c in virtual.info.candidates} <= {
        "leapfrog",
        "rendezvous",
    }
    blocks = shared_fleet_plan(virtual.replace(uav=UAV()), fly_in_blocks, 2, 2)
    assert blocks is not None
    assert uavugv.verify(blocks).ok, str(uavugv.verify(blocks))
    pair = uavugv.plan(scenario, "best", uavs=2, chargers=2, **budget)
    assert uavugv.verify(pair).ok, str(uavugv.verify(pair))
    assert pair.mission_time <= blocks.mission_time + 1e-6
