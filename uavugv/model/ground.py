"""Where the UGV can stop and what it drives between stops.

A *site* is a place where the UGV may stop to recharge the UAV (a refuel stop
candidate): on free terrain the depot and every assignment point; on a road
network every road node reachable from the depot. Site 0 is always the depot.

On a street map of more than :data:`ALL_PAIRS_UP_TO` nodes the sites are the
depot, the nodes at points and about :data:`MAP_SITES` more nodes spread
over the map (one per cell of a square grid, the node nearest the cell's
centre); shortest paths are then searched only from the sites (Dijkstra,
sites x nodes), never between every pair of nodes, so memory and time grow
with the map's size, not its square.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .geometry import SAME_PLACE, distance_matrix
from .scenario import Scenario

Path = list[tuple[float, float]]


@dataclass(frozen=True, eq=False)
class Ground:
    """The UGV's view of a scenario.

    Build it with :meth:`Ground.of`.

    Attributes
    ----------
    scenario
        The scenario.
    sites
        (K, 2) candidate stop locations; row 0 is the depot.
    site_nodes
        (K,) road node of each site (-1 on free terrain).
    distances
        (K, K) driving distances between sites, m.
    point_sites
        (n,) site at each point where the UGV can visit it, -1 where only
        the UAV can.
    """

    scenario: Scenario
    sites: np.ndarray
    site_nodes: np.ndarray
    distances: np.ndarray
    point_sites: np.ndarray
    #: Street maps only: (K, N) predecessor of every node on a shortest path
    #: from each site (Dijkstra), for :meth:`drive`.
    predecessors: np.ndarray | None = None

    @staticmethod
    def of(scenario: Scenario) -> Ground:
        """The ground model of ``scenario``."""
        depot = np.asarray([scenario.depot])
        if (
            scenario.road is not None
            and len(scenario.road.nodes) > ALL_PAIRS_UP_TO
        ):
            return _map_ground(scenario)
        if scenario.road is None:
            sites = np.vstack([depot, scenario.points])
            nodes = np.full(len(sites), -1, dtype=np.int64)
            distances = distance_matrix(sites)
            point_sites = np.arange(1, scenario.n_points + 1)
        else:
            road = scenario.road
            d0 = road.distances[scenario.depot_node]
            reachable = [
                k
                for k in range(len(road.nodes))
                if k != scenario.depot_node and np.isfinite(d0[k])
            ]
            nodes = np.array([scenario.depot_node, *reachable])
            sites = road.nodes[nodes]
            distances = road.distances[np.ix_(nodes, nodes)]
            site_of_node = {int(k): s for s, k in enumerate(nodes)}
            point_sites = np.array(
                [site_of_node.get(int(k), -1) for k in scenario.point_nodes],
                dtype=np.int64,
            )
        for a in (sites, nodes, distances, point_sites):
            a.setflags(write=False)
        return Ground(scenario, sites, nodes, distances, point_sites)

    def _road_path(self, a: int, b: int) -> list[int]:
        """Road nodes of a shortest path from site ``a`` to site ``b``."""
        start, goal = int(self.site_nodes[a]), int(self.site_nodes[b])
        if self.predecessors is None:
            return self.scenario.road.path(start, goal)
        back, pred = [goal], self.predecessors[a]
        while back[-1] != start:
            back.append(int(pred[back[-1]]))
        return back[::-1]

    @property
    def n_sites(self) -> int:
        return len(self.sites)

    @cached_property
    def _points_at_node(self) -> dict[int, list[int]]:
        out: dict[int, list[int]] = {}
        for i, k in enumerate(self.scenario.point_nodes.tolist()):
            if k >= 0:
                out.setdefault(k, []).append(i)
        return out

    def drive(self, a: int, b: int) -> tuple[Path, list[int]]:
        """The UGV's path from site ``a`` to site ``b`` and what it visits.

        Returns
        -------
        path
            Vertices from ``a`` to ``b``. On a road, the road nodes of a
            shortest path; on free terrain the straight segment, with a vertex
            added where it passes a point (within 1 m), so that every visit
            coincides with a vertex.
        visits
            Ids of the points the UGV passes over (within 1 m of a vertex),
            in order, those at ``a`` and ``b`` included.
        """
        scenario = self.scenario
        if scenario.road is not None:
            nodes = self._road_path(a, b)
            path = [tuple(map(float, scenario.road.nodes[k])) for k in nodes]
            visits = [
                i for k in nodes for i in self._points_at_node.get(k, [])
            ]
            return path, visits
        pa, pb = self.sites[a], self.sites[b]
        start, end = tuple(map(float, pa)), tuple(map(float, pb))
        if scenario.n_points == 0:
            return [start, end], []
        seg = pb - pa
        length2 = float(seg @ seg)
        rel = scenario.points - pa
        if length2:
            s = np.clip(rel @ seg / length2, 0.0, 1.0)
        else:
            s = np.zeros(len(rel))
        foot = pa + s[:, None] * seg
        gap = np.hypot(*(scenario.points - foot).T)
        on = np.flatnonzero(gap <= SAME_PLACE)
        order = on[np.argsort(s[on], kind="stable")]
        path = [start]
        for i in order.tolist():
            vertex = tuple(map(float, foot[i]))
            # Snap to the ends so that no needless tiny segment appears.
            for snap in (start, end):
                if (
                    np.hypot(vertex[0] - snap[0], vertex[1] - snap[1])
                    <= (SAME_PLACE)
                    and np.hypot(*(scenario.points[i] - np.asarray(snap)))
                    <= SAME_PLACE
                ):
                    vertex = snap
            if vertex != path[-1]:
                path.append(vertex)
        if path[-1] != end:
            path.append(end)
        return path, [int(i) for i in order]


#: Road networks up to this many nodes get every node as a site and
#: all-pairs shortest paths; bigger ones are street maps (module docstring).
ALL_PAIRS_UP_TO = 600
#: About how many nodes of a street map become sites besides the depot and
#: the points' nodes.
MAP_SITES = 600


def _spread_nodes(nodes: np.ndarray, count: int) -> list[int]:
    """About ``count`` nodes, one per cell of a square grid over them: the
    node nearest each occupied cell's centre."""
    lo, hi = nodes.min(axis=0), nodes.max(axis=0)
    area = max(float(np.prod(hi - lo)), 1.0)
    cell = max(np.sqrt(area / count), 1.0)
    ij = np.floor((nodes - lo) / cell).astype(np.int64)
    centre = lo + (ij + 0.5) * cell
    gap = np.hypot(*(nodes - centre).T)
    best: dict[tuple[int, int], int] = {}
    for k, key in enumerate(map(tuple, ij.tolist())):
        if key not in best or gap[k] < gap[best[key]]:
            best[key] = k
    return sorted(best.values())


def _map_ground(scenario: Scenario) -> Ground:
    """The ground of a street map: sampled sites, searches from them."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    road = scenario.road
    n = len(road.nodes)
    i, j = road.edges[:, 0], road.edges[:, 1]
    length = np.hypot(*(road.nodes[i] - road.nodes[j]).T)
    graph = coo_matrix((length, (i, j)), shape=(n, n)).tocsr()
    wanted = [scenario.depot_node]
    wanted += [int(k) for k in scenario.point_nodes if k >= 0]
    wanted += _spread_nodes(road.nodes, MAP_SITES)
    nodes = list(dict.fromkeys(int(k) for k in wanted))
    dist, pred = dijkstra(
        graph, directed=False, indices=nodes, return_predecessors=True
    )
    reachable = [
        s for s in range(len(nodes)) if np.isfinite(dist[0, nodes[s]])
    ]
    nodes = np.array([nodes[s] for s in reachable], dtype=np.int64)
    dist, pred = dist[reachable], pred[reachable].astype(np.int32)
    distances = dist[:, nodes]
    site_of_node = {int(k): s for s, k in enumerate(nodes)}
    point_sites = np.array(
        [site_of_node.get(int(k), -1) for k in scenario.point_nodes],
        dtype=np.int64,
    )
    sites = road.nodes[nodes]
    for a in (sites, nodes, distances, point_sites, pred):
        a.setflags(write=False)
    return Ground(scenario, sites, nodes, distances, point_sites, pred)
