"""The lower bound: valid below exact tours and exhaustive optima, and
the largest of its parts."""

import itertools

import numpy as np
import pytest

from uavugv import UAV, UGV, RoadNetwork, Scenario, free_scenario
from uavugv.model.geometry import distance_matrix
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive
from uavugv.solvers.bounds import (
    held_karp_bound,
    mission_lower_bound,
    off_road_flight,
)
from uavugv.solvers.tour import tour_length


@pytest.mark.parametrize("seed", range(3))
def test_one_tree_bound_below_the_shortest_tour(seed):
    """The plain 1-tree bound (no penalties: one step of the ascent) never
    exceeds the exact tour (brute force)."""
    rng = np.random.default_rng(seed)
    xy = rng.random((7, 2)) * 1000
    d = distance_matrix(xy)
    best = min(
        tour_length(d, (0, *q)) for q in itertools.permutations(range(1, 7))
    )
    assert held_karp_bound(xy, iterations=1) <= best + 1e-9


@pytest.mark.parametrize("seed", range(3))
def test_bound_below_the_exhaustive_optimum(seed):
    """On 5 points the bound is below the exhaustive search's optimum."""
    uav, ugv = UAV(), UGV()
    s = free_scenario(1.0, 5, seed=10 + seed)
    exact = exhaustive(Ground.of(s), uav, ugv)
    bound = mission_lower_bound(s, uav, ugv)
    assert 0 < bound.bound <= exact.mission_time + 1e-9
    assert bound.bound == max(bound.farthest, bound.tour, bound.standing)


def test_farthest_point_round_trip():
    """One point 10 km out: the bound is at least the UAV's round trip."""
    uav, ugv = UAV(), UGV()
    s = Scenario((0.0, 0.0), np.array([[10_000.0, 0.0]]))
    bound = mission_lower_bound(s, uav, ugv)
    assert bound.farthest == pytest.approx(2 * 10_000 / uav.speed)


def _straight_road(scenario_points):
    road = RoadNetwork(np.array([[-5000.0, 0.0], [5000.0, 0.0]]), [[0, 1]])
    return Scenario((-5000.0, 0.0), np.array(scenario_points), road)


def test_off_road_flight_of_a_lone_point_is_its_way_out_and_back():
    """A point 1 km off the road: out and back, each end two metres short
    (a visit counts within a metre)."""
    s = _straight_road([[0.0, 1000.0]])
    assert off_road_flight(s) == pytest.approx(2 * (1000.0 - 2.0))


def test_off_road_flight_of_two_points_shares_the_edge_between_them():
    """Two points 300 m apart, 1 km off the road: road, one, the other,
    road is 2.3 km; the bound counts each point's way to the road once
    and half the edge between them for each, less the tolerances, and
    stays below that flight. Beyond a radius only the far point counts,
    its edge to the near one still half."""
    s = _straight_road([[0.0, 1000.0], [300.0, 1000.0]])
    per_point = (1000.0 - 2.0) + (150.0 - 2.0)
    assert off_road_flight(s) == pytest.approx(2 * per_point)
    assert off_road_flight(s) <= 2300.0
    # The depot is at x = -5 km: the second point is 5.39 km from it.
    assert off_road_flight(s, beyond=5200.0) == pytest.approx(per_point)


def test_no_points_no_bound():
    """An empty scenario's bound is 0."""
    s = Scenario((0.0, 0.0), np.zeros((0, 2)))
    assert mission_lower_bound(s, UAV(), UGV()).bound == 0.0


@pytest.mark.parametrize("seed", range(6))
def test_held_karp_below_the_shortest_tour(seed):
    """Held-Karp's ascent stays below the exact tour (brute force on 8
    points) and is at least the plain 1-tree with the depot special."""
    rng = np.random.default_rng(100 + seed)
    xy = rng.random((8, 2)) * 5000
    d = distance_matrix(xy)
    exact = min(
        tour_length(d, (0, *q)) for q in itertools.permutations(range(1, 8))
    )
    hk = held_karp_bound(xy)
    assert hk <= exact + 1e-6
    assert hk >= 0.95 * exact  # and close: what makes it worth it
    assert hk >= held_karp_bound(xy, iterations=1) - 1e-9
