"""Every method gives verified plans; bad or odd scenarios are handled."""

import numpy as np
import pytest
from conftest import assert_valid

from uavugv import (
    METHODS,
    UAV,
    InfeasibleError,
    InputError,
    RechargeModel,
    RoadNetwork,
    Scenario,
    plan,
)
from uavugv import free_scenario, road_scenario

FAST = {"time_limit": 30.0, "sortie_time_limit": 0.5}


@pytest.mark.parametrize("method", METHODS)
def test_four_points_every_method(four_points, method):
    """Each method plans the four-point scenario and the plan verifies."""
    assert_valid(plan(four_points, method, **FAST))


@pytest.mark.parametrize("method", ["paper-greedy", "paper-cp"])
def test_road_scenario_keeps_the_ugv_on_the_road(line_road, method):
    """On a road the plan verifies (the verifier checks road edges)."""
    p = plan(line_road, method, **FAST)
    assert_valid(p)
    # the off-road points can only be the UAV's
    by = p.visited_by()
    assert by[3] & 1 and by[4] & 1


def test_ugv_only_refuses_off_road_points(line_road):
    """ugv-only names an off-road point instead of skipping it."""
    with pytest.raises(InfeasibleError, match="point 3"):
        plan(line_road, "ugv-only")


@pytest.mark.parametrize("model", ["rate", "constant"])
@pytest.mark.parametrize("seed", [1, 2])
def test_generated_small_scenarios(model, seed):
    """Generated small free scenarios plan and verify under both models."""
    uav = UAV(recharge=RechargeModel(model))
    s = free_scenario("small", 12, seed=seed, uav=uav)
    for method in ("paper-greedy", "paper-cp"):
        assert_valid(plan(s, method, uav=uav, **FAST))


@pytest.mark.parametrize("kind", ["A", "B"])
def test_generated_road_scenarios(kind):
    """Generated road scenarios of both types plan and verify."""
    s = road_scenario("small", kind, seed=3)
    assert_valid(plan(s, "paper-greedy", **FAST))


@pytest.mark.parametrize("scale", ["medium", "large"])
def test_generated_table_2_scales(scale):
    """Generated medium and large scenarios (60, 100 points) verify."""
    s = free_scenario(scale, seed=0)
    assert_valid(plan(s, "paper-greedy", **FAST))


def test_paper_cp_keeps_the_best_stop_set(tiny_free):
    """paper-cp's mission is the shortest among the sets it evaluated."""
    p = plan(tiny_free, "paper-cp", **FAST)
    assert_valid(p)
    times = [e.mission_time for e in p.info.details.stop_sets_evaluated]
    assert p.mission_time == pytest.approx(min(times))


def test_duplicates_and_points_on_the_depot_are_planned():
    """Duplicate points and points at the depot are visited, not refused."""
    pts = np.array([[0, 0], [9000, 0], [9000, 0], [0, 0.5], [16000, 2000]])
    s = Scenario((0.0, 0.0), pts)
    for method in METHODS:
        assert_valid(plan(s, method, **FAST))


def test_empty_scenario_is_a_trivial_plan():
    """No points: both vehicles stay at the depot, mission time 0."""
    s = Scenario((5.0, 5.0), np.zeros((0, 2)))
    for method in METHODS:
        p = plan(s, method)
        assert_valid(p)
        assert p.mission_time == 0


def test_everything_within_reach_of_the_depot():
    """With no stop but the depot the UAV flies round trips from home."""
    s = Scenario((0.0, 0.0), np.array([[3000, 0], [0, 4000], [-5000, 0]]))
    p = plan(s, "paper-cp")
    assert_valid(p)
    assert p.stops == ()


def test_unreachable_point_is_explained():
    """A point far from every road node is refused with its distance."""
    nodes = np.array([[0, 0], [1000, 0]])
    s = Scenario(
        (0.0, 0.0), np.array([[500, 20000]]), RoadNetwork(nodes, [[0, 1]])
    )
    with pytest.raises(InfeasibleError, match=r"point 0 .* 20\.\d+ km"):
        plan(s, "paper-cp")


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


def test_same_input_same_plan(tiny_free):
    """Planning twice gives the same plan file (timings aside)."""
    a = plan(tiny_free, "paper-cp").to_dict()
    b = plan(tiny_free, "paper-cp").to_dict()
    for d in (a, b):
        d["info"].pop("compute_time")
        d["metrics"].pop("compute_time")
        d["info"].pop("cover")
        d["info"].pop("tour")
        for sp in d["info"]["subproblems"]:
            sp.pop("seconds")
    assert a == b


def test_unknown_method_and_option():
    """Unknown methods and options are InputErrors."""
    s = Scenario((0.0, 0.0), np.array([[1.0, 1.0]]))
    with pytest.raises(InputError, match="unknown method"):
        plan(s, "magic")
    with pytest.raises(InputError, match="option"):
        plan(s, "paper-cp", colour="red")
    with pytest.raises(InputError, match="time limit"):
        plan(s, "paper-cp", time_limit=0)
