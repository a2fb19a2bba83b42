"""The subtree bound (uavugv.solvers.subtree): against its formula on a
straight road, below exhaustive optima and ``best``, and where it is the
bound."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import assert_below_optimum_and_best, assert_valid

from uavugv import UAV, UGV, RoadNetwork, Scenario, plan
from uavugv.experiments.suites import make_scenario
from uavugv.solvers.bounds import mission_lower_bound
from uavugv.solvers.subtree import subtree_bound

UAV_, UGV_ = UAV(), UGV()


def _bound(s: Scenario) -> float:
    return subtree_bound(s, UAV_, UGV_, UAV_.recharge.power)


def _line(length: float, spacing: float, points) -> Scenario:
    count = round(length / spacing) + 1
    nodes = np.c_[np.linspace(0, length, count), np.zeros(count)]
    edges = np.c_[np.arange(count - 1), np.arange(1, count)]
    return Scenario((0.0, 0.0), np.array(points), RoadNetwork(nodes, edges))


def _uav_time(flown: float) -> float:
    """Flight and its recharges, s, for ``flown`` m."""
    flying = flown / UAV_.speed
    over = UAV_.power * flying - UAV_.usable_energy
    return flying + max(0.0, over / UAV_.recharge.power)


def test_a_point_beside_the_end_of_a_straight_road():
    """One point 3 km beside the end of a 30 km road: turning back at x,
    the UGV drives 2 x and the UAV flies at least twice the point's
    distance to [0, x]. The bound is the least over x of the larger of
    the two, less at most one node spacing of drive (the grid)."""
    length, spacing, h = 30e3, 1e3, 3e3
    s = _line(length, spacing, [[length, h]])
    x = np.linspace(0, length, 30001)
    flown = 2 * (np.hypot(length - x, h) - 2.0)
    exact = min(
        max(2 * xi / UGV_.speed, _uav_time(f)) for xi, f in zip(x, flown)
    )
    bound = _bound(s)
    assert exact - 2 * spacing / UGV_.speed - 1 <= bound <= exact + 1e-6
    # Without the point the UGV need not leave the depot.
    assert _bound(s.replace(points=np.array([[0.0, 0.0]]))) == 0.0


@pytest.mark.parametrize("seed", range(2))
def test_below_the_exhaustive_optimum(seed):
    """A 14 km road, two of its nodes and three points off it (up to 5 km
    away, near its far half): the bound is below the exhaustive optimum
    and below ``best``, and above 0."""
    rng = np.random.default_rng(seed)
    s = _line(14e3, 3.5e3, [[7e3, 0.0], [14e3, 0.0]])
    off = np.c_[rng.uniform(6e3, 16e3, 3), rng.uniform(1e3, 5e3, 3)]
    s = s.replace(points=np.vstack([s.points, off]))
    assert_below_optimum_and_best(s, _bound(s), time_limit=8)


@pytest.mark.parametrize("seed", range(2))
def test_below_best_on_a_fork_with_points_off_it(seed):
    """A fork of two 12-16 km arms from a 4 km trunk, nodes every 2 km, a
    dozen points off the road: the bound stays below ``best``."""
    rng = np.random.default_rng(seed)
    hub = np.array([4e3, 0.0])
    nodes, edges = [[0.0, 0.0], hub.tolist()], [[0, 1]]
    for angle in (rng.uniform(20, 70), -rng.uniform(20, 70)):
        way = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
        steps = int(rng.uniform(12e3, 16e3) // 2e3)
        for k in range(1, steps + 1):
            nodes.append((hub + 2e3 * k * way).tolist())
            edges.append([1 if k == 1 else len(nodes) - 2, len(nodes) - 1])
    nodes = np.array(nodes)
    near = nodes[rng.integers(1, len(nodes), 12)]
    points = near + rng.normal(0, 2500, (12, 2))
    s = Scenario((0.0, 0.0), points, RoadNetwork(nodes, np.array(edges)))
    bound = _bound(s)
    best = plan(s, "best", time_limit=8)
    assert_valid(best)
    assert 0 < bound <= best.mission_time


def test_the_bound_on_a_road_suite_type_b_tree():
    """Road large-02 (type B: points scattered beside the road): the
    subtree bound is the plan's bound, above the standing bound by more
    than 15 min."""
    s = make_scenario("road", "large", 2)
    bound = mission_lower_bound(s, UAV_, UGV_)
    assert bound.bound == bound.subtree
    assert bound.subtree > bound.standing + 15 * 60


def test_no_subtree_bound_on_a_ring_or_without_a_road():
    nodes = np.array([[0.0, 0.0], [15e3, 0.0], [15e3, 15e3], [0.0, 15e3]])
    ring = RoadNetwork(nodes, np.array([[0, 1], [1, 2], [2, 3], [3, 0]]))
    off = nodes[1:] + np.array([0.0, 3e3])  # beside the ring
    s = Scenario((0.0, 0.0), off, ring)
    assert _bound(s) == 0.0
    assert _bound(Scenario((0.0, 0.0), np.array([[14e3, 0.0]]))) == 0.0


@pytest.mark.parametrize("seed", range(2))
def test_on_a_split_road_still_below_the_unsplit_optimum(seed):
    """The same road cut into 1.2 km pieces: its bound is still below the
    exhaustive optimum and ``best`` on the unsplit road (the split leaves
    the road and its plans as they were), and no lower than the unsplit
    road's: both grids take every node, so each cell of the split road
    lies in a cell of the unsplit one."""
    rng = np.random.default_rng(seed)
    s = _line(14e3, 3.5e3, [[7e3, 0.0], [14e3, 0.0]])
    off = np.c_[rng.uniform(6e3, 16e3, 3), rng.uniform(1e3, 5e3, 3)]
    s = s.replace(points=np.vstack([s.points, off]))
    split = s.replace(road=s.road.split(1.2e3))
    assert len(split.road.nodes) > len(s.road.nodes)
    bound = _bound(split)
    assert bound >= _bound(s)
    assert_below_optimum_and_best(s, bound, time_limit=8)
