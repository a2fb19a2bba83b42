"""The UGV's ground: stop candidates, driving distances, paths and the
points it passes over."""

import itertools

import numpy as np
import pytest

from uavugv import RoadNetwork, Scenario
from uavugv.model.ground import Ground


def test_free_terrain_sites_are_the_depot_and_the_points():
    """Site 0 is the depot, site k + 1 point k; distances are straight."""
    s = Scenario((0.0, 0.0), np.array([[3000, 4000], [6000, 0]]))
    g = Ground.of(s)
    assert g.n_sites == 3
    assert g.sites[0].tolist() == [0.0, 0.0]
    assert g.point_sites.tolist() == [1, 2]
    assert g.distances[0, 1] == pytest.approx(5000)


def test_straight_drive_visits_the_points_it_passes():
    """Driving from the depot to (10 km, 0) passes the point at (4 km,
    0.5 m): it becomes a path vertex and a visit, in order."""
    s = Scenario((0.0, 0.0), np.array([[10000, 0], [4000, 0.5], [5000, 3000]]))
    path, visits = Ground.of(s).drive(0, 1)
    assert visits == [1, 0]
    assert len(path) == 3
    assert path[1] == pytest.approx((4000, 0.0))


def test_road_drive_follows_the_shortest_road_path(line_road):
    """On the line road, depot to node 10 passes every node between; only
    road points are the UGV's."""
    g = Ground.of(line_road)
    assert (g.point_sites >= 0).tolist() == [True, True, True, False, False]
    end = int(g.point_sites[2])
    path, visits = g.drive(0, end)
    assert len(path) == 11
    assert visits == [0, 1, 2]
    assert g.distances[0, end] == pytest.approx(20000)


def test_unreachable_road_nodes_are_no_sites():
    """A road node cut off from the depot is not a stop candidate."""
    nodes = np.array([[0, 0], [1000, 0], [5000, 5000]])
    s = Scenario((0.0, 0.0), np.zeros((0, 2)), RoadNetwork(nodes, [[0, 1]]))
    g = Ground.of(s)
    assert g.n_sites == 2
    assert g.site_nodes.tolist() == [0, 1]


def _street_grid(side: int, block: float = 50.0):
    from uavugv import RoadNetwork, Scenario

    ij = np.array([(i, j) for i in range(side) for j in range(side)])
    k = ij[:, 0] * side + ij[:, 1]
    edges = [(a, a + 1) for a in k if (a + 1) % side]
    edges += [(a, a + side) for a in k if a + side < side * side]
    rng = np.random.default_rng(3)
    points = rng.uniform(0, (side - 1) * block, (12, 2))
    points[:4] = ij[rng.choice(len(ij), 4, replace=False)] * block  # on it
    return Scenario((0.0, 0.0), points, RoadNetwork(ij * block, edges))


def test_a_street_map_gets_sampled_sites_and_searches_from_them():
    """Beyond ALL_PAIRS_UP_TO nodes: the depot, the points' nodes and
    about MAP_SITES spread nodes are sites; their distances are the true
    grid (Manhattan) distances, and every drive follows road edges."""
    from uavugv.model import ground as g

    s = _street_grid(56)  # 3136 nodes
    assert len(s.road.nodes) > g.ALL_PAIRS_UP_TO
    ground = Ground.of(s)
    assert ground.predecessors is not None
    assert ground.site_nodes[0] == s.depot_node
    assert ground.n_sites <= g.MAP_SITES + 1 + 4 + 50
    on = s.point_nodes[s.point_nodes >= 0]
    assert set(on.tolist()) <= set(ground.site_nodes.tolist())
    manhattan = np.abs(ground.sites[:, None] - ground.sites[None]).sum(axis=2)
    assert np.allclose(ground.distances, manhattan)
    edges = {tuple(e) for e in s.road.edges.tolist()}
    for a, b in [(0, 5), (7, 0), (3, ground.n_sites - 1)]:
        path, _ = ground.drive(a, b)
        nodes = [s.road.nearest_node(p)[0] for p in path]
        for u, v in itertools.pairwise(nodes):
            assert (u, v) in edges or (v, u) in edges
        length = sum(
            np.hypot(*np.subtract(q, p)) for p, q in itertools.pairwise(path)
        )
        assert length == pytest.approx(ground.distances[a, b])


def test_a_street_map_plans_and_verifies():
    from helpers import assert_valid

    from uavugv import plan

    s = _street_grid(56)
    for method in ("paper-greedy", "best"):
        assert_valid(plan(s, method, time_limit=20, sortie_time_limit=0.5))
