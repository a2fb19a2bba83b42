"""The reach bound: exact where the shortest walk is plain (dead ends
too, a set reaching across branches counted where it must), below the
brute-force shortest walk through the points' sets, below exhaustive
optima, divided among several UGVs, and tighter than the other bounds on a
road with far-flung points."""

import itertools

import numpy as np
import pytest
from helpers import assert_valid

from uavugv import UAV, UGV, RoadNetwork, Scenario, plan, road_scenario
from uavugv.experiments.suites import make_scenario
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive
from uavugv.solvers.bounds import (
    distance_to_road,
    fleet_lower_bound,
    mission_lower_bound,
)
from uavugv.solvers.reach import (
    SLACK,
    bridge_walk_bound,
    reach_time,
    set_distances,
    subset_tour_bound,
)


def _walk(scenario, radius):
    """The bound on the walk, ``W``: the larger of the subset tour and the
    dead ends."""
    subset = subset_tour_bound(set_distances(scenario, radius), radius)
    return max(subset, bridge_walk_bound(scenario, radius))


def _line_road(length, pieces=1):
    nodes = np.column_stack(
        [np.linspace(0.0, length, pieces + 1), np.zeros(pieces + 1)]
    )
    edges = np.column_stack([np.arange(pieces), np.arange(1, pieces + 1)])
    return RoadNetwork(nodes, edges)


def test_point_at_the_end_of_a_straight_road():
    """A point at the end of a road ``L`` long is reached by driving to
    within ``r`` of it and back: ``2 (L - r)``, however the road is cut."""
    r = 2000.0
    for pieces in (1, 7):
        s = Scenario(
            (0.0, 0.0),
            np.array([[10_000.0, 0.0]]),
            _line_road(10_000.0, pieces),
        )
        assert _walk(s, r) == pytest.approx(2 * (10_000.0 - r))


def test_point_beside_a_road_is_reached_where_the_disk_meets_it():
    """A point 1.2 km off a straight road, above its 6 km mark: the disk of
    radius 2 km meets the road from 4.4 km on."""
    r = 2000.0
    s = Scenario(
        (0.0, 0.0), np.array([[6000.0, 1200.0]]), _line_road(10_000.0, 3)
    )
    assert _walk(s, r) == pytest.approx(2 * (6000.0 - 1600.0))


def test_free_terrain_point_is_reached_from_its_disk():
    s = Scenario((0.0, 0.0), np.array([[0.0, 9000.0], [100.0, 0.0]]))
    assert _walk(s, 3000.0) == pytest.approx(2 * 6000.0)


def _comb(teeth, tooth=3000.0, step=2000.0):
    """A road along the x axis from the depot, ``teeth`` dead ends of
    ``tooth`` m going up from it every ``step`` m."""
    nodes = [(0.0, 0.0)]
    edges = []
    for i in range(1, teeth + 1):
        nodes += [(i * step, 0.0), (i * step, tooth)]
        base = len(nodes) - 2
        edges += [(base - 2 if i > 1 else 0, base), (base, base + 1)]
    return RoadNetwork(np.array(nodes), np.array(edges))


def test_dead_ends_of_a_comb_are_driven_down_and_back():
    """Points 500 m beyond the tips of a comb's teeth, radius 1 km: the walk
    drives the whole back (8 km) and each tooth up to 1.5 km below its tip
    (within the disk, 0.5 km of it), each twice."""
    road = _comb(4)
    tips = road.nodes[2::2] + np.array([0.0, 500.0])
    s = Scenario((0.0, 0.0), tips, road)
    expected = 2 * (8000.0 + 4 * (3000.0 - 500.0))
    assert bridge_walk_bound(s, 1000.0) == pytest.approx(expected)
    assert _walk(s, 1000.0) == pytest.approx(expected)
    assert _walk(s, 1000.0) <= _brute_walk(s, 1000.0) + 1e-6


def test_a_set_across_two_dead_ends_counts_only_where_both_are_reached():
    """A point between the tips of two teeth 2 km apart, radius 1.2 km: its
    disk meets both teeth (the UAV may reach it from either), so neither
    tooth must be driven, only the back up to the second tooth's foot;
    the tip points of a third tooth count in full."""
    road = _comb(3)
    between = [[3000.0, 2800.0]]
    far_tip = [[6000.0, 3500.0]]
    s = Scenario((0.0, 0.0), np.array(between + far_tip), road)
    r = 1200.0
    # The back to x = 6 km, then the third tooth to r below 3.5 km.
    expected = 2 * (6000.0 + 3500.0 - r)
    assert bridge_walk_bound(s, r) == pytest.approx(expected)
    assert _walk(s, r) <= _brute_walk(s, r) + 1e-6


def test_a_ring_road_has_no_dead_end():
    """Every edge of a ring lies on a cycle: no bridge, no dead-end bound."""
    nodes = np.array([[0.0, 0.0], [8000.0, 0.0], [8000.0, 8000.0], [0, 8000]])
    ring = RoadNetwork(nodes, np.array([[0, 1], [1, 2], [2, 3], [3, 0]]))
    s = Scenario((0.0, 0.0), np.array([[8000.0, 8500.0]]), ring)
    assert bridge_walk_bound(s, 1000.0) == 0.0
    assert _walk(s, 1000.0) > 0


def test_dead_ends_on_both_sides_of_the_depot():
    """The depot in the middle of a straight road: both halves are dead
    ends, driven out and back each."""
    nodes = np.array([[-6000.0, 0.0], [0.0, 0.0], [9000.0, 0.0]])
    road = RoadNetwork(nodes, np.array([[0, 1], [1, 2]]))
    s = Scenario((0.0, 0.0), np.array([[-6000.0, 0], [9000.0, 0]]), road)
    assert bridge_walk_bound(s, 2000.0) == pytest.approx(2 * (4000 + 7000))


def test_dead_ends_tighten_the_walk_on_a_road_suite_tree():
    """The road suite's roads are trees: on large-03 the dead ends give a
    longer walk than Held and Karp's bound on the subsets."""
    s = make_scenario("road", "large", 3)
    radius = UAV().coverage_radius + SLACK
    subset = subset_tour_bound(set_distances(s, radius), radius)
    assert bridge_walk_bound(s, radius) > 1.1 * subset


def test_near_points_need_no_drive():
    """Points within the coverage radius of the depot: nothing to drive."""
    s = Scenario(
        (0.0, 0.0),
        np.array([[1000.0, 0.0], [0.0, -1500.0]]),
        _line_road(5000.0),
    )
    assert _walk(s, 2000.0) == 0.0


def _brute_walk(scenario, radius, spacing=50.0):
    """The shortest closed walk from the depot through a road node within
    ``radius`` of every point (the road split every ``spacing`` m), over
    every order of the points: no shorter than the shortest walk through
    the sets themselves, which may stand between nodes."""
    road = scenario.road.split(spacing)
    dist = road.distances
    depot = road.nearest_node(scenario.depot)[0]
    near = [
        np.flatnonzero(np.hypot(*(road.nodes - p).T) <= radius)
        for p in scenario.points
    ]
    best = np.inf
    for order in itertools.permutations(range(len(near))):
        # Least walk from the depot ending at each node of the set so far.
        cost = dist[depot, near[order[0]]]
        for a, b in itertools.pairwise(order):
            cost = (cost[:, None] + dist[np.ix_(near[a], near[b])]).min(axis=0)
        best = min(best, float((cost + dist[near[order[-1]], depot]).min()))
    return best


@pytest.mark.parametrize("seed", range(4))
def test_walk_bound_below_the_brute_force_walk(seed):
    """On a generated road (type B: points off it too) with five points and
    a short coverage radius, the bound stays below the shortest walk found
    by brute force, and is not far from it."""
    s = road_scenario("small", "B", seed=seed)
    radius = 1500.0
    # Points whose disk meets the road (the others no walk can serve).
    near = np.flatnonzero(distance_to_road(s.points, s.road) < 0.8 * radius)
    rng = np.random.default_rng(seed)
    s = s.replace(points=s.points[rng.choice(near, 5, replace=False)])
    exact = _brute_walk(s, radius)
    bound = _walk(s, radius)
    assert 0 < bound <= exact + 1e-6
    assert bound >= 0.8 * exact


@pytest.mark.parametrize("seed", range(3))
def test_reach_bound_below_the_exhaustive_optimum(seed):
    """On 5 points of a road, the bound is below the exhaustive search's
    optimum (which stops only at points) and below ``best``'s plan."""
    uav, ugv = UAV(), UGV()
    s = road_scenario("medium", "A", seed=seed)
    far = np.argsort(-np.hypot(*(s.points - np.asarray(s.depot)).T))[:5]
    s = s.replace(points=s.points[np.sort(far)])
    exact = exhaustive(Ground.of(s), uav, ugv)
    assert_valid(exact)
    bound = mission_lower_bound(s, uav, ugv)
    assert 0 < bound.reach <= exact.mission_time
    best = plan(s, "best", time_limit=10)
    assert_valid(best)
    assert bound.reach <= best.mission_time


def test_several_ugvs_share_the_walk():
    """With m UGVs the walk is shared (W / m) but the farthest set is still
    a round trip for one of them."""
    s = Scenario(
        (0.0, 0.0),
        np.array([[20_000.0, 0.0], [-20_000.0, 0.0]]),
        RoadNetwork(
            np.array([[0.0, 0.0], [20_000.0, 0.0], [-20_000.0, 0.0]]),
            np.array([[0, 1], [0, 2]]),
        ),
    )
    uav, ugv = UAV(), UGV()
    r = uav.coverage_radius + SLACK
    one = reach_time(s, (uav,), (ugv,))
    assert one == pytest.approx(4 * (20_000.0 - r) / ugv.speed)
    two = reach_time(s, (uav, uav), (ugv, ugv))
    assert two == pytest.approx(2 * (20_000.0 - r) / ugv.speed)
    assert fleet_lower_bound(s, (uav, uav), (ugv, ugv)).reach == two


def test_reach_is_the_bound_on_a_road_with_points_along_it():
    """On a large road scenario whose points are the road's nodes (type A),
    the reach bound is the largest part but for the arm bound
    (:mod:`uavugv.solvers.arms`), which the tree's straight arms allow."""
    s = make_scenario("road", "large", 1)
    bound = mission_lower_bound(s, UAV(), UGV())
    assert bound.reach > max(bound.standing, bound.tour, bound.farthest)
    assert bound.bound == max(bound.reach, bound.arms)
