"""Scenarios and road networks: validation with messages that say how to
fix the input, read-only arrays, shortest road paths."""

import itertools

import numpy as np
import pytest

from uavugv import InputError, RoadNetwork, Scenario
from uavugv.model.scenario import farthest_distance, map_side


def test_arrays_are_read_only():
    """A scenario's points cannot be changed behind its back."""
    s = Scenario((0.0, 0.0), [[1.0, 2.0]])
    with pytest.raises(ValueError):
        s.points[0, 0] = 5.0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"points": [[0.0, float("nan")]]}, "not finite"),
        ({"points": [[1.0, 2.0, 3.0]]}, r"\[x, y\] pairs"),
        ({"depot": (float("inf"), 0.0)}, "depot"),
    ],
)
def test_bad_coordinates_are_refused(kwargs, message):
    """NaN, infinite and badly shaped coordinates are one-line errors."""
    args = {"depot": (0.0, 0.0), "points": [[1.0, 1.0]], **kwargs}
    with pytest.raises(InputError, match=message):
        Scenario(**args)


def test_depot_must_be_on_the_road():
    """A depot 50 m from the nearest road node is refused with the gap."""
    road = RoadNetwork([[0, 0], [1000, 0]], [[0, 1]])
    with pytest.raises(InputError, match=r"50\.0 m away"):
        Scenario((0.0, 50.0), [], road)


def test_edge_naming_no_node_is_refused():
    """An edge to node 5 of a 2-node road says how many nodes there are."""
    with pytest.raises(InputError, match="only 2 road nodes"):
        RoadNetwork([[0, 0], [1, 0]], [[0, 5]])


def test_shortest_road_paths():
    """On a square with one diagonal, the diagonal is the short way."""
    nodes = [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]
    road = RoadNetwork(nodes, [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]])
    assert road.path(0, 2) == [0, 2]
    assert road.distances[0, 2] == pytest.approx(1000 * np.sqrt(2))
    assert road.distances[1, 3] == pytest.approx(2000)
    cut = RoadNetwork([[0, 0], [1, 0], [5, 5]], [[0, 1]])
    assert np.isinf(cut.distances[0, 2])
    with pytest.raises(InputError, match="not connected"):
        cut.path(0, 2)


def test_points_on_road_nodes_are_the_ugvs():
    """A point within 1 m of a node is on it; others are off the road."""
    road = RoadNetwork([[0, 0], [1000, 0]], [[0, 1]])
    s = Scenario((0.0, 0.0), [[1000.5, 0], [500, 300]], road)
    assert s.point_nodes.tolist() == [1, -1]
    assert farthest_distance(s) == pytest.approx(1000.5)
    assert map_side(1.0, 1000.0) == pytest.approx(np.sqrt(np.pi) * 1000)


def test_split_road_lies_on_the_road():
    """Splitting every 400 m keeps the nodes, adds collinear ones, and
    keeps the length and the shortest distances between old nodes."""
    road = RoadNetwork([[0, 0], [1000, 0], [1000, 2000]], [[0, 1], [1, 2]])
    split = road.split(400.0)
    assert split.nodes[:3].tolist() == road.nodes.tolist()
    assert len(split.nodes) == 3 + 2 + 4  # 1000 m in 3, 2000 m in 5 pieces
    assert split.length == pytest.approx(road.length)
    lengths = np.hypot(
        *(split.nodes[split.edges[:, 1]] - split.nodes[split.edges[:, 0]]).T
    )
    assert lengths.max() <= 400.0 + 1e-9
    assert split.distances[0, 2] == pytest.approx(road.distances[0, 2])
    for x, y in split.nodes[3:]:
        assert (y == 0 and 0 < x < 1000) or (x == 1000 and 0 < y < 2000)
    with pytest.raises(InputError, match="spacing"):
        road.split(0)


def test_dijkstra_and_floyd_warshall_agree(monkeypatch):
    """Big networks take Dijkstra: the same distances as Floyd-Warshall,
    and every path as long as its distance."""
    import uavugv.model.scenario as sc

    rng = np.random.default_rng(5)
    nodes = rng.uniform(0, 5000, (60, 2))
    edges = [(i, i + 1) for i in range(59)]
    edges += [tuple(rng.choice(60, 2, replace=False)) for _ in range(40)]
    floyd = sc.RoadNetwork(nodes, edges)
    monkeypatch.setattr(sc, "DIJKSTRA_FROM", 10)
    fast = sc.RoadNetwork(nodes, edges)
    assert np.allclose(fast.distances, floyd.distances, rtol=1e-12)
    for i, j in [(0, 59), (7, 33), (58, 2), (5, 5)]:
        path = fast.path(i, j)
        assert path[0] == i and path[-1] == j
        hops = itertools.pairwise(path)
        length = sum(np.hypot(*(nodes[a] - nodes[b])) for a, b in hops)
        assert length == pytest.approx(fast.distances[i, j])
