"""The reach bound: how far the UGVs must drive so that the UAVs can reach
every point.

Notation: ``R`` a UAV's range (its usable energy flown at its speed), ``r
= R / 2`` its coverage radius, the largest of the fleet's; ``v_g`` the
fastest UGV's speed, ``m`` the number of UGVs.

**Every point lies within r of a UGV's way.** A point the UAV visits lies
on a flight that takes off at a place ``p`` and lands at ``q``, each on a
UGV (which stood or drove there) or at the depot (where every UGV starts):
flying straight, ``|pP| + |Pq| <= R``, so ``min(|pP|, |Pq|) <= r``. A point
a UGV visits lies on its way. (A visit counts within a metre of the
point, so ``r`` is taken :data:`SLACK` larger.) So for every point ``P``
some UGV passes through ``N(P)``, the places it can stand within ``r`` of
``P``: in free terrain the disk of radius ``r``, on a road network the
parts of the road edges inside that disk (intervals, computed exactly).

**One UGV.** Its way is a closed walk from the depot through every
``N(P)``. Take the points in the order the walk first enters their
``N(P)``: the walk between two consecutive first entries is at least the
shortest distance between the two sets, ``D(P, Q)``, and from and back to
the depot at least ``D(o, P)``. So the walk is at least the shortest
closed tour through the depot and the points under the costs ``D``, and
that through any subset of the points. ``D`` need not satisfy the triangle
inequality (overlapping sets are at distance 0, far ends of a chain of
them are not), so Held and Karp's bound on all points can be as small as
0; on a subset of points whose sets lie apart it is not. The bound is the
best over a few such subsets (:data:`APART`: the points farthest from the
depot first, each kept if its set lies more than a fraction of ``r`` from
those kept; at most two points: the exact tour), and at least twice the
farthest ``D(o, P)``.

Distances: in free terrain ``D(P, Q) = max(0, |PQ| - 2 r)``, ``D(o, P) =
max(0, |oP| - r)``. On a road, a place ``x`` of ``N(P)`` on an edge
``(u, v)`` at ``s1 <= |ux|`` and ``|vx| >= L - s2`` (the edge's interval
``[s1, s2]``) reaches any place off that edge through ``u`` or ``v``, so a
shortest-path search from a source joined to every such ``u`` at ``s1``
and ``v`` at ``L - s2`` gives, at every node, no more than its distance
from ``N(P)``; two sets on one edge are also no farther apart than the gap
between their intervals.

**Dead ends.** Take a bridge ``e = (u, v)`` of the road (an edge whose
removal disconnects it), ``u`` on the depot's side. If some ``N(P)`` lies
wholly on ``e`` and beyond it, at no less than ``t`` from ``u`` along
``e`` (``t = L_e`` if it lies wholly beyond ``v``), the walk reaches a
place of ``N(P)`` and returns to the depot, and every way from the depot
there runs along ``e`` from ``u``: it covers the first ``t`` of ``e`` at
least twice. Distinct bridges are distinct edges, so the walk is at least
``2 sum_e t_e``, with ``t_e`` the largest such ``t`` over the points
(:func:`bridge_walk_bound`). On a tree-shaped road, whose every edge is a
bridge, that is the subtree the walk must enter, the dead ends that Held
and Karp's bound on a subset of the points (below) can only partly see.
The bound on the walk, ``W``, is the larger of the two.

**Several UGVs.** Their walks all pass through the depot, so together they
form a connected closed walk through every ``N(P)``: the longest of the
``m`` is at least the bound ``W`` over ``m``, and one of them reaches the
farthest set and comes back. So ``T >= max(W / m, 2 max D(o, P)) / v_g``.
"""

from __future__ import annotations

import numpy as np

from ..model.geometry import SAME_PLACE, distance_matrix
from ..model.scenario import Scenario
from .held_karp import ascent_steps, held_karp_ascent

#: How far apart (fractions of the coverage radius) the sets of the points
#: of a subset must lie; each gives a valid bound, the best is kept.
APART = (0.0, 0.25, 0.5, 1.0)

#: Added to the coverage radius, m: a visit counts within SAME_PLACE of the
#: point, and positions and energies within tolerances far below a metre.
SLACK = 2 * SAME_PLACE


def reach_time(scenario: Scenario, uavs, ugvs) -> float:
    """The reach bound on the mission time (module docstring), s; 0 without
    points."""
    return walk_time(reach_walk(scenario, uavs), ugvs)


def walk_time(walks: tuple[float, float], ugvs) -> float:
    """The time the ``ugvs`` need for the walks of :func:`reach_walk` (the
    whole walk ``W`` shared, the farthest set one UGV's round trip), s."""
    walk, farthest = walks
    return max(walk / len(ugvs), farthest) / max(g.speed for g in ugvs)


def reach_walk(scenario: Scenario, uavs) -> tuple[float, float]:
    """``W``, the least the UGVs' closed walks drive together, and the
    least one of them drives (the farthest set and back), m, for the
    coverage radius of the fleet's ``uavs`` (module docstring); 0 without
    points."""
    if scenario.n_points == 0:
        return 0.0, 0.0
    radius = max(u.coverage_radius for u in uavs) + SLACK
    d = set_distances(scenario, radius)
    walk = subset_tour_bound(d, radius)
    if scenario.road is not None:
        walk = max(walk, bridge_walk_bound(scenario, radius))
    return walk, 2 * float(d[0, 1:].max())


def bridge_walk_bound(scenario: Scenario, radius: float) -> float:
    """The dead-end bound on the closed walk from the depot through every
    ``N(P)`` (module docstring, "Dead ends"), m: twice the part of each
    bridge of the road some point's set lies beyond; 0 in free terrain."""
    road = scenario.road
    if road is None or scenario.n_points == 0 or len(road.edges) == 0:
        return 0.0
    nodes, edges = road.nodes, road.edges
    hit, s1, s2, length = _intervals(scenario.points, nodes, edges, radius)
    first, last, bridges = road_bridges(len(nodes), edges, scenario.depot_node)
    # An edge lies beyond a bridge (near, far) iff its endpoint nearer the
    # depot in the search tree is in the far node's subtree: the numbers
    # first[far] .. last[far]. Edges the search never reached count as
    # outside every subtree, so a point they can serve proves nothing.
    ends = first[edges]
    top = np.where((ends < 0).any(axis=1), -1, ends.min(axis=1))
    served = hit.any(axis=1)
    total = 0.0
    for e, near, far in bridges:
        beyond = (top >= first[far]) & (top <= last[far])
        beyond[e] = True
        wholly = served & ~(hit & ~beyond[None]).any(axis=1)
        if not wholly.any():
            continue
        # How far along e, from its depot end, each set begins.
        start = s1[:, e] if edges[e, 0] == near else length[e] - s2[:, e]
        depth = np.where(hit[:, e], start, length[e])
        total += float(depth[wholly].max())
    return 2 * total


def road_bridges(n_nodes: int, edges: np.ndarray, root: int):
    """Tarjan's bridges of a road, from ``root``.

    Parameters
    ----------
    n_nodes
        The road's number of nodes.
    edges
        (m, 2) node pairs.
    root
        The node the depth-first search starts from (the depot).

    Returns
    -------
    (first, last, bridges)
        Each node's number in the depth-first search (``first``, -1 if
        unreached) and the last number in its subtree (``last``), so that
        node ``b`` lies in ``a``'s subtree exactly when ``first[a] <=
        first[b] <= last[a]``; the bridges as (edge, near node, far node),
        the far node the one whose subtree the bridge leads into.
    """
    adjacent: list[list[tuple[int, int]]] = [[] for _ in range(n_nodes)]
    for k, (a, b) in enumerate(edges.tolist()):
        if a != b:
            adjacent[a].append((b, k))
            adjacent[b].append((a, k))
    first = np.full(n_nodes, -1)
    last = np.full(n_nodes, -1)
    low = np.zeros(n_nodes, dtype=int)
    bridges = []
    first[root] = low[root] = 0
    count = 1
    # Iterative: a road may be thousands of edges deep. Each entry is a
    # node, the edge it was entered by, and its neighbours still to see.
    stack = [(root, -1, iter(adjacent[root]))]
    while stack:
        node, entered_by, todo = stack[-1]
        for other, k in todo:
            if k == entered_by:
                continue  # a parallel edge is another k, so no bridge
            if first[other] >= 0:
                low[node] = min(low[node], first[other])
                continue
            first[other] = low[other] = count
            count += 1
            stack.append((other, k, iter(adjacent[other])))
            break
        else:
            stack.pop()
            last[node] = count - 1
            if stack:
                parent = stack[-1][0]
                low[parent] = min(low[parent], low[node])
                if low[node] > first[parent]:
                    bridges.append((entered_by, parent, node))
    return first, last, bridges


def tree_parents(scenario: Scenario):
    """The scenario's road as a tree hanging from the depot.

    Returns
    -------
    (parent, up) or None
        Each road node's neighbour towards the depot (``parent``, -1 at the
        depot) and the edge to it (``up``, -1 at the depot), as arrays;
        ``None`` in free terrain and where the road is not a tree (``n``
        nodes, ``n - 1`` edges, every node reached from the depot).
    """
    road = scenario.road
    if road is None:
        return None
    nodes, edges = road.nodes, road.edges
    n = len(nodes)
    depot = scenario.depot_node
    first, _, bridges = road_bridges(n, edges, depot)
    if (
        len(edges) != n - 1
        or (first < 0).any()  # with n - 1 edges, connected: a tree
        or np.hypot(*(nodes[depot] - scenario.depot)) > SAME_PLACE
    ):
        return None
    # Every edge of a tree is a bridge: (edge, near node, far node), the
    # near node the far one's parent towards the depot.
    parent, up = np.full(n, -1), np.full(n, -1)
    for k, near, far in bridges:
        parent[far], up[far] = near, k
    return parent, up


def set_distances(scenario: Scenario, radius: float) -> np.ndarray:
    """(n + 1, n + 1) lower bounds on the distance a UGV drives between
    ``N(P)`` and ``N(Q)`` (row and column 0: the depot), m; 0 where a set is
    empty or out of reach (module docstring)."""
    points = scenario.points
    depot = np.asarray(scenario.depot, dtype=float)
    n = len(points)
    d = np.zeros((n + 1, n + 1))
    if scenario.road is None:
        d[0, 1:] = d[1:, 0] = np.maximum(
            np.hypot(*(points - depot).T) - radius, 0.0
        )
        d[1:, 1:] = np.maximum(distance_matrix(points) - 2 * radius, 0.0)
    else:
        d[:] = _road_set_distances(scenario, radius)
    d[~np.isfinite(d)] = 0.0
    np.fill_diagonal(d, 0.0)
    return d


def _intervals(points, nodes, edges, radius):
    """Per point and edge, whether the edge passes within ``radius`` of the
    point, and the interval ``[s1, s2]`` of it (distances from the edge's
    first node) inside the disk, each (n, E); and the edges' lengths."""
    a, b = nodes[edges[:, 0]], nodes[edges[:, 1]]
    length = np.hypot(*(b - a).T)
    unit = (b - a) / np.maximum(length, 1e-12)[:, None]
    rel = points[:, None, :] - a[None]
    along = (rel * unit[None]).sum(axis=2)
    across2 = np.maximum((rel * rel).sum(axis=2) - along * along, 0.0)
    half = np.sqrt(np.maximum(radius * radius - across2, 0.0))
    s1 = np.clip(along - half, 0.0, length)
    s2 = np.clip(along + half, 0.0, length)
    hit = (
        (across2 <= radius * radius)
        & (along + half >= 0.0)
        & (along - half <= length)
    )
    return hit, s1, s2, length


def _road_set_distances(scenario: Scenario, radius: float) -> np.ndarray:
    """:func:`set_distances` on a road network: a search from each set."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    road = scenario.road
    nodes, edges = road.nodes, road.edges
    n_nodes, n = len(nodes), scenario.n_points
    d = np.full((n + 1, n + 1), np.inf)
    if len(edges) == 0:
        return d
    hit, s1, s2, length = _intervals(scenario.points, nodes, edges, radius)
    # From each edge's ends to the interval on it.
    to_u, to_v = s1, length - s2
    rows = np.concatenate([edges[:, 0], edges[:, 1]])
    cols = np.concatenate([edges[:, 1], edges[:, 0]])
    weights = np.concatenate([length, length])
    # The source is node n_nodes; a zero weight would read as no edge, so
    # every source edge is a micrometre longer, taken off after.
    lift = 1e-6
    reach = np.full((n, n_nodes), np.inf)
    for k in range(n):
        e = np.flatnonzero(hit[k])
        if not len(e):
            continue
        graph = coo_matrix(
            (
                np.concatenate(
                    [weights, to_u[k, e] + lift, to_v[k, e] + lift]
                ),
                (
                    np.concatenate([rows, np.full(2 * len(e), n_nodes)]),
                    np.concatenate([cols, edges[e, 0], edges[e, 1]]),
                ),
            ),
            shape=(n_nodes + 1, n_nodes + 1),
        ).tocsr()
        found = dijkstra(graph, directed=True, indices=n_nodes)[:n_nodes]
        reach[k] = np.maximum(found - lift, 0.0)
    d[0, 1:] = reach[:, scenario.depot_node]
    for q in range(n):
        e = np.flatnonzero(hit[q])
        if not len(e):
            continue
        through = np.minimum(
            reach[:, edges[e, 0]] + to_u[q, e][None],
            reach[:, edges[e, 1]] + to_v[q, e][None],
        ).min(axis=1)
        # Sets on one edge: the gap between their intervals.
        gap = np.maximum(np.maximum(s1[q] - s2, s1 - s2[q]), 0.0)
        gap = np.where(hit & hit[q], gap, np.inf).min(axis=1)
        d[1:, q + 1] = np.minimum(through, gap)
    d[1:, 0] = d[0, 1:]
    return np.minimum(d, d.T)


def subset_tour_bound(d: np.ndarray, radius: float) -> float:
    """A lower bound on the shortest closed tour from node 0 through every
    node under the costs ``d`` (the set distances), m: the best over the
    subsets of :data:`APART` (module docstring), and twice the farthest
    node."""
    best = 2 * float(d[0, 1:].max()) if len(d) > 1 else 0.0
    order = np.argsort(-d[0, 1:], kind="stable") + 1
    for fraction in APART:
        kept: list[int] = []
        for p in order.tolist():
            if all(d[p, c] > fraction * radius for c in kept):
                kept.append(p)
        sub = d[np.ix_([0, *kept], [0, *kept])]
        if len(sub) == 2:
            value = 2 * float(sub[0, 1])
        elif len(sub) == 3:
            value = float(sub[0, 1] + sub[1, 2] + sub[2, 0])
        else:
            value = held_karp_ascent(sub, ascent_steps(len(sub)))
        best = max(best, value)
    return best
