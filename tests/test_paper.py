"""The paper's framework: the stop set kept, subproblem records that
match the legs, riding off, the reserve."""

import numpy as np
import pytest
from helpers import assert_valid

from uavugv import UAV, Scenario, free_scenario, plan
from uavugv.model.records import PaperDetails

FAST = {"time_limit": 30.0, "sortie_time_limit": 0.5}


def test_paper_cp_keeps_the_best_stop_set(tiny_free):
    """paper-cp's mission is the shortest among the sets it evaluated."""
    p = plan(tiny_free, "paper-cp", **FAST)
    assert_valid(p)
    times = [e.mission_time for e in p.info.details.stop_sets_evaluated]
    assert p.mission_time == pytest.approx(min(times))


def test_everything_within_reach_of_the_depot():
    """With no stop but the depot the UAV flies round trips from home."""
    s = Scenario((0.0, 0.0), np.array([[3000, 0], [0, 4000], [-5000, 0]]))
    p = plan(s, "paper-cp")
    assert_valid(p)
    assert p.stops == ()


def test_riding_off_flies_every_leg():
    """With riding off no leg is a ride and the plan verifies."""
    s = free_scenario("small", 10, seed=4)
    p = plan(s, "paper-greedy", allow_ride=False, **FAST)
    assert_valid(p)
    assert all(leg.mode != "ride" for leg in p.uav_legs)


def test_reserve_is_respected():
    """With a 30 % reserve no leg dips below it."""
    uav = UAV(reserve_fraction=0.3)
    s = free_scenario("small", 10, seed=5, uav=uav)
    p = plan(s, "paper-greedy", uav=uav, **FAST)
    assert_valid(p)
    assert min(leg.fuel1 for leg in p.uav_legs) >= uav.reserve - 1e-6


@pytest.mark.parametrize("method", ["paper-greedy", "paper-cp"])
def test_subproblem_records_match_the_legs(method):
    """Every point a subproblem record flies is visited by a UAV flight,
    and the records' flights add up to the plan's."""
    s = free_scenario("small", 14, seed=3)
    p = plan(s, method, **FAST)
    assert_valid(p)
    details = p.info.details
    assert isinstance(details, PaperDetails)
    assert len(details.subproblems) == max(1, len(details.stop_sites) - 1)
    flown = {i for leg in p.uav_legs if leg.mode == "fly" for i in leg.visits}
    for sp in details.subproblems:
        routes = [sp.first, *sp.origin_sorties, *sp.sorties]
        assert {i for r in routes for i in r} == set(sp.points)
        assert set(sp.points) <= flown
    assert sum(sp.flights for sp in details.subproblems) == p.metrics.flights
    assert p.stops == details.stops


def test_a_shared_block_plans_each_paper_mission_once(tiny_free):
    """Inside ``shared_paper_plans`` the same scenario, vehicles, options
    and method give the plan made the first time (no stop set planned
    again); a copy of the scenario, another method or leaving the block
    plan afresh, and the shared plan is the one a fresh run makes."""
    import dataclasses

    from uavugv.planners import paper as framework

    planned = []
    real = framework.paper_mission

    def counted(*args, **kwargs):
        planned.append(args[-1])
        return real(*args, **kwargs)

    fresh = plan(tiny_free, "paper-cp", **FAST)
    counts = []
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(framework, "paper_mission", counted)
        with framework.shared_paper_plans():
            first = plan(tiny_free, "paper-cp", **FAST)
            counts.append(len(planned))
            again = plan(tiny_free, "paper-cp", **FAST)
            counts.append(len(planned))
            plan(dataclasses.replace(tiny_free), "paper-cp", **FAST)
            counts.append(len(planned))
            plan(tiny_free, "paper-greedy", **FAST)
            counts.append(len(planned))
        plan(tiny_free, "paper-cp", **FAST)
        counts.append(len(planned))
    sets = counts[0]
    assert sets >= 1
    assert counts == [sets, sets, 2 * sets, 2 * sets + 1, 3 * sets + 1]
    assert again.uav_legs == first.uav_legs == fresh.uav_legs
    assert again.ugv_legs == first.ugv_legs == fresh.ugv_legs
