"""plan(): every method gives verified plans, best is never worse than
ugv-only or paper-cp and carries its gap; bad or odd scenarios are
handled."""

import numpy as np
import pytest
from helpers import assert_valid, record_time_limits

from uavugv import (
    METHODS,
    UAV,
    UGV,
    InfeasibleError,
    InputError,
    RechargeModel,
    RoadNetwork,
    Scenario,
    free_scenario,
    plan,
    road_scenario,
)
from uavugv.experiments.suites import make_scenario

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


def test_unreachable_point_is_explained():
    """A point far from every road node is refused with its distance."""
    nodes = np.array([[0, 0], [1000, 0]])
    s = Scenario(
        (0.0, 0.0), np.array([[500, 20000]]), RoadNetwork(nodes, [[0, 1]])
    )
    with pytest.raises(InfeasibleError, match=r"point 0 .* 20\.\d+ km"):
        plan(s, "paper-cp")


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


@pytest.mark.parametrize(
    ("suite", "scale", "index"),
    [
        ("free", "small", 1),
        ("free", "small", 2),
        ("road", "small", 1),
        ("road", "small", 2),
        ("free", "medium", 3),
    ],
)
def test_best_is_never_worse(suite, scale, index):
    """best <= ugv-only (where feasible) and <= paper-cp; plans verify.
    best weighs both (and its own searches' plans) before it chooses, so
    this holds for any budget: a twentieth of the meet-anywhere search's
    default evaluations."""
    s = make_scenario(suite, scale, index)
    best = plan(s, "best", rendezvous_max_evals=1500)
    assert_valid(best)
    cp = plan(s, "paper-cp")
    assert best.mission_time <= cp.mission_time + 1e-6
    try:
        alone = plan(s, "ugv-only")
    except InfeasibleError:
        alone = None
    if alone is not None:
        assert best.mission_time <= alone.mission_time + 1e-6
    bound = best.info.lower_bound.bound
    assert 0 < bound <= best.mission_time
    assert best.info.gap == pytest.approx(1 - bound / best.mission_time)
    assert best.info.candidate(best.info.chosen) is not None


def test_every_method_reports_a_bound_below_its_mission(four_points):
    """The lower bound holds under every method's plan."""
    for method in ("ugv-only", "paper-greedy", "paper-cp", "best"):
        p = plan(four_points, method)
        assert p.info.lower_bound.bound <= p.mission_time + 1e-9


@pytest.mark.parametrize("seed", range(4))
def test_best_is_the_exhaustive_optimum_on_tiny_scenarios(seed):
    """With at most 6 points best is at least as short as the exhaustive
    search over every order and split (spanning flights included)."""
    from uavugv.model.ground import Ground
    from uavugv.planners.exhaustive import exhaustive

    s = free_scenario(1.0, 5, seed=seed)
    exact = exhaustive(Ground.of(s), UAV(), UGV())
    best = plan(s, "best")
    assert_valid(best)
    assert best.mission_time <= exact.mission_time + 1e-6
    off = plan(s, "best", exact_up_to=0)
    assert off.mission_time >= best.mission_time - 1e-6


def test_best_without_rides_has_none():
    """With riding off, best keeps only plans in which the UAV never
    rides."""
    s = free_scenario("small", 10, seed=4)
    p = plan(s, "best", allow_ride=False, time_limit=30)
    assert_valid(p)
    assert all(leg.mode != "ride" for leg in p.uav_legs)


def test_best_with_its_budget_spent_keeps_the_plans_it_has(monkeypatch):
    """Past the time limit ``best`` keeps the candidates it has rather than
    start leapfrog (whose tours and splits ran past the limit); with none
    yet (a fleet's shared mission, searches only) leapfrog still runs."""
    from uavugv.model.ground import Ground
    from uavugv.planners.api import _best
    from uavugv.planners.options import Budget, PlannerOptions

    calls = record_time_limits(monkeypatch, "leapfrog", "uavugv.planners.api")
    ground = Ground.of(free_scenario("small", 12, seed=2))
    options = PlannerOptions()
    spent = Budget(-1.0)
    p = _best(ground, UAV(), UGV(), options, spent)
    assert calls == []
    assert p.info.chosen in ("ugv-only", "paper-cp")
    assert_valid(p)
    p = _best(ground, UAV(), UGV(), options, spent, searches_only=True)
    assert calls == [0.01]
    assert p.info.chosen == "leapfrog"
    assert_valid(p)
