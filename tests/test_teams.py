"""Fleet missions by teams: the division of the points, the plans, and
``best`` never slower with more vehicles."""

from __future__ import annotations

import time

import pytest
from helpers import (
    UNBOUND,
    assert_valid,
    near_and_far_scenario,
    without_timings,
)

from uavugv import free_scenario, plan, road_scenario
from uavugv.errors import InfeasibleError
from uavugv.model.fleet import Fleet
from uavugv.planners import teams as teams_module
from uavugv.planners.options import PlannerOptions
from uavugv.solvers.bounds import fleet_lower_bound, mission_lower_bound

# A tenth of the meet-anywhere search's evaluations: the properties
# tested hold for any budget, and no time limit binds.
FAST = {**UNBOUND, "rendezvous_max_evals": 3000}


@pytest.fixture(scope="module")
def scenario():
    return free_scenario("small", 12, seed=7)


@pytest.mark.parametrize("method", ["paper-greedy", "paper-cp", "best"])
def test_two_teams_verify(scenario, method):
    p = plan(scenario, method, uavs=2, ugvs=2, **FAST)
    assert_valid(p)
    assert p.info.lower_bound.bound <= p.mission_time + 1e-6


def test_a_ugv_without_a_uav_serves_its_points_alone():
    s = road_scenario("small", "A", seed=1)
    p = plan(s, "paper-cp", uavs=1, ugvs=2, **FAST)
    assert_valid(p)
    alone = [t for t in p.info.details.teams if not t.uavs]
    assert alone and alone[0].method == "ugv-only"


def test_best_is_never_slower_with_more_vehicles(scenario):
    one = plan(scenario, "best", **FAST)
    for k, m in ((2, 1), (2, 2), (4, 2)):
        p = plan(scenario, "best", uavs=k, ugvs=m, **FAST)
        assert_valid(p)
        assert p.mission_time <= one.mission_time + 1e-6, (k, m)


def test_best_with_two_ugvs_is_never_slower_than_one_pair(
    scenario, monkeypatch
):
    """However badly the sectors fall (here one UGV gets every point and
    no UAV), ``best`` with two UGVs keeps the one-UAV, one-UGV plan."""
    one = plan(scenario, "best", **FAST)

    def lopsided(s, fleet, teams):
        return (
            teams_module.Team(0, (), tuple(range(s.n_points))),
            teams_module.Team(1, tuple(range(fleet.k)), ()),
        )

    monkeypatch.setattr(teams_module, "divide", lopsided)
    p = plan(scenario, "best", uavs=2, ugvs=2, **FAST)
    assert_valid(p)
    assert p.mission_time == pytest.approx(one.mission_time)
    (team,) = [t for t in p.info.details.teams if t.points]
    assert len(team.uavs) == 1


def test_fleet_bound_is_the_single_bound_for_one_pair(scenario):
    f = Fleet.of()
    single = mission_lower_bound(scenario, f.uavs[0], f.ugvs[0])
    assert fleet_lower_bound(scenario, f.uavs, f.ugvs) == single


def test_fleet_bound_falls_with_more_vehicles(scenario):
    bounds = [
        fleet_lower_bound(scenario, f.uavs, f.ugvs).tour
        for f in (Fleet.of(1, 1), Fleet.of(2, 1), Fleet.of(2, 2))
    ]
    assert bounds[0] >= bounds[1] >= bounds[2]
    assert bounds[0] > bounds[2]


def test_more_helpers_than_depot_trips():
    """Four UAVs where one round trip out of the depot serves every point
    near it: the helpers without a trip stay home, and the plan verifies
    (a crash the fleet benchmark found)."""
    import numpy as np

    from uavugv import Scenario

    points = np.array(
        [[500.0, 0.0], [600.0, 100.0], [20000.0, 0.0], [21000.0, 500.0]]
    )
    s = Scenario((0.0, 0.0), points)
    p = plan(s, "best", uavs=4, **FAST)
    assert_valid(p)
    assert p.mission_time <= plan(s, "best", **FAST).mission_time + 1e-6


def test_fleets_on_a_road_the_search_cut_verify():
    """On roads the meet-anywhere search cuts long edges; a fleet plan
    holds the finest network and every team's drives and rides through
    its cut nodes (plans of the fleet benchmark failed here once)."""
    s = road_scenario("small", "B", seed=2)
    # The road is cut before the search starts: any budget cuts it.
    brief = {**FAST, "rendezvous_max_evals": 500}
    for k, m in ((2, 1), (2, 2)):
        p = plan(s, "best", uavs=k, ugvs=m, **brief)
        assert_valid(p)
        assert len(p.scenario.road.nodes) >= len(s.road.nodes)


def test_teams_planned_in_processes_are_the_serial_plans(scenario):
    """Two UGVs' teams and the one-pair plan ``best`` weighs against them,
    planned in spawned processes: the same plan file as one after
    another (each team's budgets are counts, not seconds)."""
    serial = plan(scenario, "best", uavs=2, ugvs=2, workers=1, **FAST)
    spread = plan(scenario, "best", uavs=2, ugvs=2, workers=3, **FAST)
    assert_valid(spread)
    assert without_timings(spread.to_dict()) == without_timings(
        serial.to_dict()
    )


def test_teams_one_after_another_keep_to_the_time_limit(scenario):
    """Two UGVs' teams planned one after another: every one-UAV plan a
    team asks for is given a time limit that ends by the fleet's own, so
    the fleet plan keeps to ``--time-limit`` (each team once had the
    whole limit, and two teams could take twice as long)."""
    calls = []

    def timed(sub, method, *, uav, ugv, options, searches_only=False):
        calls.append((time.perf_counter(), options.time_limit))
        return plan(sub, method, uav=uav, ugv=ugv, options=options)

    # A limit short enough for the shares to matter (the property holds
    # whether or not it binds).
    short = {**FAST, "time_limit": 20.0}
    options = PlannerOptions().with_overrides(**short, workers=1)
    deadline = time.perf_counter() + options.time_limit
    p = teams_module.plan_fleet(
        scenario, Fleet.of(2, 2), "best", timed, options=options
    )
    assert_valid(p)
    assert len(calls) >= 2  # both sectors' teams
    # However late a team starts, it gets a sixth of the limit (half of
    # an equal share among the two sectors and the one-pair plan).
    floor = options.time_limit / 6
    for start, given in calls:
        # A millisecond for the clock between a team's cap and its call.
        assert given <= max(floor, deadline - start) + 1e-3
    # The first team had a share, not the whole limit.
    assert calls[0][1] < options.time_limit * 0.75


def test_a_one_pair_plan_that_finds_nothing_leaves_the_sectors(scenario):
    """The one-pair plan weighed against two UGVs' teams is speculative:
    where it finds no mission in the time left, the sectors' plan
    stands (it once ended the fleet plan with the pair's error)."""

    def no_pair(sub, method, *, uav, ugv, options, searches_only=False):
        if sub.n_points == scenario.n_points:
            raise InfeasibleError("no tour within the time left")
        return plan(sub, method, uav=uav, ugv=ugv, options=options)

    options = PlannerOptions().with_overrides(**FAST, workers=1)
    p = teams_module.plan_fleet(
        scenario, Fleet.of(2, 2), "best", no_pair, options=options
    )
    assert_valid(p)
    assert [t.ugv for t in p.info.details.teams] == ["ugv1", "ugv2"]


def test_two_chargers_leave_the_relay_half_the_time(monkeypatch):
    """With two chargers the depot helpers run before the relay and take
    at most ``HELPERS_SHARE`` of the time left; the relay comes last, on
    what they leave (it once ran first and took all the time, and the
    helpers, which win medium plans, never ran)."""
    scenario = near_and_far_scenario()
    calls = []

    def record(name, function, at):
        def timed(*args):
            start = time.perf_counter()
            calls.append((name, start, at(args, start)))
            return function(*args)

        monkeypatch.setattr(teams_module, name, timed)

    # The helpers' deadline, and the relay's time limit, in seconds left.
    record(
        "with_depot_helpers",
        teams_module.with_depot_helpers,
        lambda args, start: args[-1] - start,
    )
    record(
        "relay_team",
        teams_module.relay_team,
        lambda args, start: args[-2]["options"].time_limit,
    )
    limit = 60.0
    deadline = time.perf_counter() + limit
    p = plan(
        scenario, "best", uavs=2, chargers=2, **{**FAST, "time_limit": limit}
    )
    assert_valid(p)
    assert [name for name, _, _ in calls] == [
        "with_depot_helpers",
        "relay_team",
    ]
    (_, start, given), (_, relay_start, relay_given) = calls
    # A millisecond for the clock between a step's cap and its call.
    assert given <= (deadline - start) * teams_module.HELPERS_SHARE + 1e-3
    assert relay_given <= deadline - relay_start + 1e-3
