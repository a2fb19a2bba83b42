"""The lower bound: valid below exact tours and exhaustive optima, and
the largest of its parts."""

import itertools

import numpy as np
import pytest

from uavugv import UAV, UGV, Scenario, free_scenario
from uavugv.model.geometry import distance_matrix
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive
from uavugv.solvers.bounds import (
    held_karp_bound,
    mission_lower_bound,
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
