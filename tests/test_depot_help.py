"""Depot helpers: the far points for the lead (alone or in relay with a
like UAV), the near ones in round trips out of the depot; every option
verifies and every step keeps to the team's deadline."""

from __future__ import annotations

import time

import pytest
from helpers import UNBOUND, assert_valid, near_and_far_scenario

from uavugv import plan
from uavugv.model.fleet import Fleet, FleetPlan
from uavugv.model.legs import Leg, Mode
from uavugv.model.vehicles import UAV, UGV
from uavugv.planners import depot_help
from uavugv.planners.options import PlannerOptions
from uavugv.planners.sectors import Team

FAST = {**UNBOUND, "rendezvous_max_evals": 3000}


@pytest.fixture(scope="module")
def near_and_far():
    return near_and_far_scenario()


def _one(sub, method, *, uav, ugv, options, searches_only=False):
    return plan(sub, method, uav=uav, ugv=ugv, options=options)


def _options(scenario, fleet, plan_one=_one, deadline=None):
    options = PlannerOptions().with_overrides(**FAST, workers=1)
    team = Team(0, tuple(range(fleet.k)), tuple(range(scenario.n_points)))
    if deadline is None:
        deadline = time.perf_counter() + options.time_limit
    return depot_help.with_depot_helpers(
        scenario,
        fleet,
        team,
        0,
        plan_one,
        {"options": options},
        team.points,
        deadline,
    )


def _as_fleet_plan(scenario, fleet, option):
    """The team's option as a fleet plan, a UAV it leaves out at home."""
    timelines = dict(option[0])
    for vid in fleet.uav_ids:
        full = fleet.uav(vid).capacity
        home = Leg(Mode.WAIT, 0.0, 0.0, (scenario.depot,), (), full, full)
        timelines.setdefault(vid, (home,))
    return FleetPlan(scenario, fleet, timelines, "best")


def test_three_like_uavs_give_a_relay_with_a_helper(near_and_far):
    """Three like UAVs: the lead alone with two helpers, and the lead and
    its mate in relay with one; every option a plan that verifies, its
    record's mission time the plan's."""
    fleet = Fleet.of(3, 1)
    options = _options(near_and_far, fleet)
    methods = [o[1].method for o in options]
    assert "best+depot" in methods and "relay+depot" in methods
    for option in options:
        p = _as_fleet_plan(near_and_far, fleet, option)
        assert_valid(p)
        assert p.mission_time == pytest.approx(option[1].mission_time)
        if option[1].method == "relay+depot":
            # Lead and mate in relay, the third UAV on the near points.
            assert len(option[1].uavs) == 3
            helper = option[0]["uav3"]
            visits = {j for leg in helper for j in leg.visits}
            assert visits and visits <= {0, 1, 2, 3}


@pytest.mark.parametrize(
    "fleet",
    [
        Fleet.of(2, 1),
        Fleet(
            uavs=(UAV(), UAV(speed=12.0), UAV(speed=14.0)),
            ugvs=(UGV(),),
            chargers=(1,),
        ),
    ],
    ids=["two-uavs", "unlike-uavs"],
)
def test_no_relay_without_a_like_uav_to_spare(near_and_far, fleet):
    """Two UAVs leave no helper beside a relay, and a lead with no UAV
    like it has no mate: only the lead alone with its helpers."""
    options = _options(near_and_far, fleet)
    assert options
    assert {o[1].method for o in options} == {"best+depot"}
    for option in options:
        assert_valid(_as_fleet_plan(near_and_far, fleet, option))


def test_every_step_keeps_to_the_deadline(near_and_far, monkeypatch):
    """Each far plan is given no more than the time left when it starts,
    and the relay half of it (they once shared a limit set before the
    first share was planned, and ran past the fleet's limit)."""
    calls, relays = [], []

    def timed(sub, method, *, uav, ugv, options, searches_only=False):
        calls.append((time.perf_counter(), options.time_limit))
        return plan(sub, method, uav=uav, ugv=ugv, options=options)

    relay_team = depot_help.relay_team

    def timed_relay(warm, sub, fleet, team, lead, plan_args, ids):
        relays.append((time.perf_counter(), plan_args["options"].time_limit))
        return relay_team(warm, sub, fleet, team, lead, plan_args, ids)

    monkeypatch.setattr(depot_help, "relay_team", timed_relay)
    deadline = time.perf_counter() + 30.0
    options = _options(near_and_far, Fleet.of(3, 1), timed, deadline)
    assert options and calls and relays
    # A millisecond for the clock between a step's cap and its call.
    for start, given in calls:
        assert given <= deadline - start + 1e-3
    for start, given in relays:
        assert given <= (deadline - start) * depot_help.RELAY_SHARE + 1e-3
