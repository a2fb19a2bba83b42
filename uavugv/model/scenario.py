"""Scenarios: a depot, assignment points and, optionally, a road network.

Lengths are metres. A scenario is immutable; its arrays are read-only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property
from itertools import pairwise

import numpy as np

from ..errors import InputError
from .geometry import SAME_PLACE


def _as_points(name: str, value, allow_empty: bool = True) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(
            f"{name} must be a list of [x, y] pairs of numbers"
        ) from None
    if array.size == 0 and allow_empty:
        return np.zeros((0, 2))
    if array.ndim != 2 or array.shape[1] != 2:
        raise InputError(
            f"{name} must be a list of [x, y] pairs, got an array of shape "
            f"{array.shape}"
        )
    bad = np.flatnonzero(~np.isfinite(array).all(axis=1))
    if bad.size:
        i = int(bad[0])
        raise InputError(
            f"{name}[{i}] = {array[i].tolist()} is not finite (NaN or "
            "infinite): give every coordinate as a finite number"
        )
    array = array.copy()
    array.setflags(write=False)
    return array


#: Above this many nodes shortest paths come from Dijkstra, not
#: Floyd-Warshall (``RoadNetwork._shortest``).
DIJKSTRA_FROM = 600


@dataclass(frozen=True, eq=False)
class RoadNetwork:
    """Road nodes joined by straight edges; the UGV drives only on them.

    Parameters
    ----------
    nodes
        (N, 2) node coordinates, m.
    edges
        (E, 2) pairs of node indices; edges are two-way.
    """

    nodes: np.ndarray
    edges: np.ndarray

    def __post_init__(self) -> None:
        nodes = _as_points("road_nodes", self.nodes, allow_empty=False)
        try:
            edges = np.asarray(self.edges)
        except (TypeError, ValueError):
            raise InputError(
                "road_edges must be a list of [i, j] pairs"
            ) from None
        if edges.size == 0:
            edges = np.zeros((0, 2), dtype=np.int64)
        if edges.ndim != 2 or edges.shape[1] != 2:
            raise InputError(
                f"road_edges must be a list of [i, j] pairs, got shape "
                f"{edges.shape}"
            )
        if not np.issubdtype(edges.dtype, np.integer):
            if not (
                np.issubdtype(edges.dtype, np.number)
                and np.all(np.mod(edges, 1) == 0)
            ):
                raise InputError("road_edges must hold integer node indices")
            edges = edges.astype(np.int64)
        for k, (i, j) in enumerate(edges.tolist()):
            for end in (i, j):
                if not 0 <= end < len(nodes):
                    raise InputError(
                        f"road edge {k} = [{i}, {j}] names node {end}, but "
                        f"there are only {len(nodes)} road nodes "
                        f"(0..{len(nodes) - 1})"
                    )
        edges = np.array(edges, dtype=np.int64)
        edges.setflags(write=False)
        object.__setattr__(self, "nodes", nodes)
        object.__setattr__(self, "edges", edges)

    @cached_property
    def _shortest(self) -> tuple[np.ndarray, np.ndarray]:
        # Floyd-Warshall with a next-hop matrix: on the few hundred nodes of
        # the generated suites it is fast in numpy and gives every path at
        # once. Beyond DIJKSTRA_FROM nodes (real street maps) Dijkstra from
        # every node (scipy's sparse graph search) is far faster; both give
        # shortest paths, which may differ between equally short ones.
        n = len(self.nodes)
        if n > DIJKSTRA_FROM:
            return self._dijkstra()
        dist = np.full((n, n), np.inf)
        np.fill_diagonal(dist, 0.0)
        nxt = np.full((n, n), -1, dtype=np.int64)
        nxt[np.arange(n), np.arange(n)] = np.arange(n)
        for i, j in self.edges.tolist():
            length = float(np.hypot(*(self.nodes[i] - self.nodes[j])))
            if length < dist[i, j]:
                dist[i, j] = dist[j, i] = length
                nxt[i, j], nxt[j, i] = j, i
        for k in range(n):
            via = dist[:, k : k + 1] + dist[k : k + 1, :]
            better = via < dist
            if better.any():
                dist = np.where(better, via, dist)
                nxt = np.where(better, nxt[:, k : k + 1], nxt)
        dist.setflags(write=False)
        nxt.setflags(write=False)
        return dist, nxt

    def _dijkstra(self) -> tuple[np.ndarray, np.ndarray]:
        """Distances and next hops by Dijkstra from every node: the next
        hop from i towards j is j's predecessor on the search from j."""
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import dijkstra

        n = len(self.nodes)
        i, j = self.edges[:, 0], self.edges[:, 1]
        length = np.hypot(*(self.nodes[i] - self.nodes[j]).T)
        graph = coo_matrix((length, (i, j)), shape=(n, n)).tocsr()
        dist, pred = dijkstra(graph, directed=False, return_predecessors=True)
        # pred[j, i] is the node before i on a shortest path from j, so the
        # node after i on the way to j (undirected, the same path).
        nxt = pred.T.astype(np.int64)
        nxt[np.arange(n), np.arange(n)] = np.arange(n)
        nxt[~np.isfinite(dist)] = -1
        dist.setflags(write=False)
        nxt.setflags(write=False)
        return dist, nxt

    @property
    def distances(self) -> np.ndarray:
        """(N, N) shortest road distances, m (inf where unconnected)."""
        return self._shortest[0]

    def path(self, i: int, j: int) -> list[int]:
        """Node indices of a shortest road path from node i to node j."""
        nxt = self._shortest[1]
        if nxt[i, j] < 0:
            raise InputError(f"road nodes {i} and {j} are not connected")
        path = [i]
        while path[-1] != j:
            path.append(int(nxt[path[-1], j]))
        return path

    def nearest_node(self, xy) -> tuple[int, float]:
        """The node nearest to ``xy`` and its distance, m."""
        d = np.hypot(*(self.nodes - np.asarray(xy, dtype=float)).T)
        k = int(np.argmin(d))
        return k, float(d[k])

    def to_dict(self) -> dict:
        return {
            "nodes": self.nodes.tolist(),
            "edges": self.edges.tolist(),
        }

    def split(self, spacing: float) -> RoadNetwork:
        """The same roads with every edge longer than ``spacing`` cut into
        equal collinear pieces no longer than it.

        The original nodes keep their indices; new nodes follow, edge by
        edge. Every new edge lies on an edge of this network, so a UGV
        driving the split network drives these roads (and may stand
        between two of their nodes).
        """
        if not spacing > 0:
            raise InputError(f"split spacing must be positive, got {spacing}")
        nodes = [tuple(p) for p in self.nodes.tolist()]
        edges = []
        for i, j in self.edges.tolist():
            a, b = np.asarray(nodes[i]), np.asarray(nodes[j])
            pieces = max(1, math.ceil(float(np.hypot(*(b - a))) / spacing))
            chain = [i]
            for k in range(1, pieces):
                nodes.append(tuple((a + (b - a) * k / pieces).tolist()))
                chain.append(len(nodes) - 1)
            chain.append(j)
            edges += list(pairwise(chain))
        return RoadNetwork(np.asarray(nodes), np.asarray(edges).reshape(-1, 2))

    @property
    def length(self) -> float:
        """Total length of the edges, m."""
        ends = self.nodes[self.edges]
        return float(np.hypot(*(ends[:, 1] - ends[:, 0]).T).sum())


@dataclass(frozen=True, eq=False)
class Scenario:
    """A depot, the assignment points and the terrain.

    Parameters
    ----------
    depot
        (x, y) of the depot, m. Both vehicles start and end there.
    points
        (n, 2) assignment points, m. A point's id is its row index;
        duplicates and points on the depot are allowed.
    road
        The road network, or ``None`` for free terrain, where the UGV drives
        in straight lines. On a road network the depot must be a road node.
    name
        A label for tables and plots.
    crs
        The metric CRS of the coordinates (``"EPSG:32635"``) when the
        scenario came from a map, so that plans can be put back on it;
        ``None`` for synthetic scenarios.
    """

    depot: tuple[float, float]
    points: np.ndarray
    road: RoadNetwork | None = None
    name: str = ""
    crs: str | None = None

    def __post_init__(self) -> None:
        depot = _as_points("depot", [self.depot], allow_empty=False)[0]
        object.__setattr__(self, "depot", (float(depot[0]), float(depot[1])))
        object.__setattr__(self, "points", _as_points("points", self.points))
        if self.road is not None:
            node, gap = self.road.nearest_node(self.depot)
            if gap > SAME_PLACE:
                raise InputError(
                    f"the depot {list(self.depot)} is off the road: the "
                    f"nearest road node ({node}) is {gap:.1f} m away; put "
                    "the depot on a road node"
                )

    def replace(self, **changes) -> Scenario:
        """A copy with some fields changed (``road=...``)."""
        return replace(self, **changes)

    @property
    def n_points(self) -> int:
        return len(self.points)

    @property
    def is_road(self) -> bool:
        return self.road is not None

    @cached_property
    def depot_node(self) -> int | None:
        """Index of the road node at the depot (``None`` on free terrain)."""
        if self.road is None:
            return None
        return self.road.nearest_node(self.depot)[0]

    @cached_property
    def point_nodes(self) -> np.ndarray:
        """Road node of each point, or -1 where the UGV cannot visit it.

        On free terrain every entry is -1 (the UGV can drive anywhere; see
        :mod:`uavugv.model.ground`).
        """
        out = np.full(self.n_points, -1, dtype=np.int64)
        if self.road is None:
            return out
        nodes = self.road.nodes
        for i, p in enumerate(self.points):
            d = np.hypot(*(nodes - p).T)
            k = int(np.argmin(d))
            if d[k] <= SAME_PLACE:
                out[i] = k
        return out

    @property
    def extent(self) -> float:
        """Side of the smallest square holding everything, m."""
        parts = [self.points, np.asarray([self.depot])]
        if self.road is not None:
            parts.append(self.road.nodes)
        allxy = np.vstack(parts)
        return float(np.max(allxy.max(axis=0) - allxy.min(axis=0)))

    def describe(self) -> str:
        terrain = (
            f"road network ({len(self.road.nodes)} nodes)"
            if self.road is not None
            else "free terrain"
        )
        name = f"{self.name}: " if self.name else ""
        return (
            f"{name}{self.n_points} points, {terrain}, "
            f"{self.extent / 1000:.1f} km across"
        )


def farthest_distance(scenario: Scenario) -> float:
    """Distance from the depot to the farthest point, m (0 if none)."""
    if scenario.n_points == 0:
        return 0.0
    d = np.hypot(*(scenario.points - np.asarray(scenario.depot)).T)
    return float(d.max())


def map_side(scale_factor: float, coverage_radius: float) -> float:
    """Side of a square map with this scale factor, m (paper Eq. 20).

    scale factor = map area / (pi r^2), r the UAV's coverage radius.
    """
    if not (math.isfinite(scale_factor) and scale_factor > 0):
        raise InputError(
            f"scale factor must be positive, got {scale_factor!r}"
        )
    return math.sqrt(scale_factor * math.pi * coverage_radius**2)
