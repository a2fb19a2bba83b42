"""Where the UGV can stop and what it drives between stops.

A *site* is a place where the UGV may stop to recharge the UAV (a refuel stop
candidate): on free terrain the depot and every assignment point; on a road
network every road node reachable from the depot. Site 0 is always the depot.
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

    @staticmethod
    def of(scenario: Scenario) -> Ground:
        """The ground model of ``scenario``."""
        depot = np.asarray([scenario.depot])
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
            nodes = scenario.road.path(
                int(self.site_nodes[a]), int(self.site_nodes[b])
            )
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
