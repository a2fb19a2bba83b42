"""The UGV's ground: stop candidates, driving distances, paths and the
points it passes over."""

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
