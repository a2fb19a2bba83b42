"""The subtree bound: on a tree-shaped road, how far the UGV drives against
how much the UAV must then fly.

Notation as in :mod:`uavugv.solvers.bounds`: ``v_a``, ``P``, ``F`` the
UAV's speed, power and usable energy, ``rho`` its fastest recharge (W),
``v_g`` the UGV's speed. The road is a tree (``n`` nodes, ``n - 1`` edges,
connected) holding the depot.

**The UGV's part of the road.** Let ``S`` be the road the UGV drives over
in a plan (pieces of edges, where the plan splits them), with the depot;
it is connected. Removing a piece of a tree's edge disconnects the tree,
and a closed walk from the depot crosses such a cut an even number of
times, twice at least once it crosses at all, so the UGV drives every
piece of ``S`` at least twice: ``T >= 2 l(S) / v_g`` (``l`` counted
four metres short on each path to a leaf, for the metre by which a
plan's road may lie beside the scenario's).

**The UAV's flight.** The UAV takes off and lands only at the depot or on
the UGV (a wait at a stop before the UGV comes is at a place of ``S``
too), and it visits a point only in flight or on the UGV. So every point
farther than a metre from ``S`` is visited in flight, and every flight
runs from ``S`` to ``S``. Contract ``S`` to one node ``o``:
``d_S(p, q) = min(|pq|, d(p, S) + d(q, S))`` and ``d_S(o, p) = d(p, S)``.
The flights become closed walks through ``o``, and their union, joined
at ``o``, has even degrees and passes every such point: it holds a closed
tour through ``o`` and them, so the flown distance ``f`` is at least the
shortest such tour, and at least Held and Karp's bound ``H(S)`` on it.
A visit counts within a metre of the point and a plan's road may lie a
metre beside the scenario's, so every distance of ``d_S`` is taken two
metres short, and never below zero: each is then at most the
corresponding distance between the places the flights pass. The UAV
cannot fly while it recharges and starts with
``F``, so ``T >= g(f) = f / v_a + max(0, (P f / v_a - F) / rho)``, which
grows with ``f``.

**Every S at once.** ``S`` is connected and holds the depot, so on a tree
it is the union of the paths from the depot to one turning point on each
path from the depot to a leaf. Take grid nodes on each such path (every
``step``-th node, and the leaf): each turning point lies between two
consecutive grid nodes ``lo`` and ``hi`` of its path (both the leaf at
the leaf). Moving every turning point back to its ``lo`` gives ``S_lo``,
forward to its ``hi`` gives ``S_hi``, and ``S_lo <= S <= S_hi``. Then
``l(S) >= l(S_lo)``; fewer points lie off ``S_hi``, each no nearer to
it, so ``H(S_hi) <= tour(S_hi) <= tour(S) <= f``. Each plan lies in some
cell ``(lo, hi)``, where ``T >= max(2 l(S_lo) / v_g, g(H(S_hi)))``; the
bound is the least of this over all cells.

**The search.** A cell's flight bound ``g(H(S_hi))`` holds as well for
every cell whose ``S_hi`` lies within its own (the same argument). The
cells are taken from the largest ``S_hi`` down, each carrying the
largest flight bound of the cells just above it in each path; a cell
whose drive or carried flight bound already reaches the least found so
far cannot lower it and is skipped without a Held and Karp ascent, so
only the cells along the crossing of the two terms need one. The grid is
as fine as :data:`MAX_CELLS` allows.

**On a split road.** Cutting an edge into collinear pieces
(:meth:`~uavugv.model.scenario.RoadNetwork.split`) leaves the road and
every plan on it as they were: the argument above never asks a turning
point to be a node. The new nodes refine the grid, so the cells
pin the turning points closer and the bound is mostly a little higher
(road medium-02: 192.06 min, 192.20 split every 500 m; at most 1.7 min
more on the road suite's small and medium scenarios; lower where the
longer paths need a wider step), and each bounds every plan on the
unsplit road.

On a road that is not a tree the bound is 0; with several UAVs or UGVs it
is not used (:func:`~uavugv.solvers.bounds.fleet_lower_bound`).
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from ..model.geometry import SAME_PLACE, distance_matrix, distance_to_segments
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .held_karp import contracted_ascent
from .reach import tree_parents

#: The most cells of the grid (the product of the grid nodes per path).
MAX_CELLS = 5000


def subtree_bound(
    scenario: Scenario, uav: UAV, ugv: UGV, rate: float
) -> float:
    """The subtree bound (module docstring), s; 0 in free terrain, on a
    road that is not a tree, or without points. ``rate`` is the UAV's
    fastest recharge, W."""
    tree = tree_parents(scenario)
    if tree is None or scenario.n_points == 0:
        return 0.0
    paths = _leaf_paths(tree[0], scenario.depot_node)
    if not paths:
        return 0.0
    power, energy = uav.power, uav.usable_energy

    def flight_time(f: float) -> float:
        flying = f / uav.speed
        return flying + max(0.0, (power * flying - energy) / rate)

    step = _step(paths)
    grids = [[*range(0, len(p) - 1, step), len(p) - 1] for p in paths]
    part = _Part(scenario, paths)
    best, carried = math.inf, {}
    ranges = [range(len(g) - 1, -1, -1) for g in grids]
    for cell in itertools.product(*ranges):
        above = [
            carried.get((*cell[:d], cell[d] + 1, *cell[d + 1 :]), 0.0)
            for d in range(len(cell))
        ]
        flown = max(above)
        lo = [g[c] for g, c in zip(grids, cell)]
        hi = [g[min(c + 1, len(g) - 1)] for g, c in zip(grids, cell)]
        drive = 2 * part.length(lo) / ugv.speed
        if drive < best and flown < best:
            flown = max(flown, flight_time(part.flight(hi)))
            best = min(best, max(drive, flown))
        carried[cell] = flown
    return best


def _leaf_paths(parent: np.ndarray, depot: int) -> list[list[int]]:
    """The node paths from the depot to each leaf (the depot first), from
    each node's ``parent`` towards the depot."""
    children = np.bincount(parent[parent >= 0], minlength=len(parent))
    paths = []
    for leaf in np.flatnonzero(children == 0).tolist():
        if leaf == depot:
            continue
        path = [leaf]
        while path[-1] != depot:
            path.append(int(parent[path[-1]]))
        paths.append(path[::-1])
    return paths


def _step(paths) -> int:
    """The least grid step (nodes) that keeps the cells within
    :data:`MAX_CELLS`."""
    step = 1
    while math.prod(len(range(0, len(p) - 1, step)) + 1 for p in paths) > (
        MAX_CELLS
    ):
        step += 1
    return step


class _Part:
    """The road up to given turning points (a grid node index on each leaf
    path), its length and the flight bound off it, computed once each."""

    def __init__(self, scenario: Scenario, paths) -> None:
        self.scenario, self.paths = scenario, paths
        self._flights: dict[frozenset, float] = {}

    def _edges(self, turns) -> np.ndarray:
        """(k, 2) node pairs of the road up to ``turns``."""
        pairs = {
            tuple(sorted(e))
            for path, t in zip(self.paths, turns)
            for e in itertools.pairwise(path[: t + 1])
        }
        return np.array(sorted(pairs), dtype=np.int64).reshape(-1, 2)

    def length(self, turns) -> float:
        """The length of the road up to ``turns``, m, four metres short
        on each path that leaves the depot (module docstring)."""
        nodes = self.scenario.road.nodes
        e = self._edges(turns)
        total = float(np.hypot(*(nodes[e[:, 0]] - nodes[e[:, 1]]).T).sum())
        slack = 4 * SAME_PLACE * sum(1 for t in turns if t > 0)
        return max(0.0, total - slack)

    def flight(self, turns) -> float:
        """Held and Karp's bound on the flight off the road up to
        ``turns`` (module docstring, "The UAV's flight"), m."""
        e = self._edges(turns)
        key = frozenset(map(tuple, e.tolist()))
        if key not in self._flights:
            self._flights[key] = self._flight(e)
        return self._flights[key]

    def _flight(self, e: np.ndarray) -> float:
        s = self.scenario
        nodes, points = s.road.nodes, s.points
        if len(e):
            off = distance_to_segments(points, nodes[e[:, 0]], nodes[e[:, 1]])
        else:
            off = np.hypot(*(points - np.asarray(s.depot)).T)
        # Two metres short, never below zero (module docstring).
        short = 2 * SAME_PLACE
        far = off > short
        between = np.maximum(distance_matrix(points[far]) - short, 0)
        return contracted_ascent(between, off[far] - short)
