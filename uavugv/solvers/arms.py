"""The arm bound: on a tree-shaped road, what a UAV can save the UGV at the
far ends of the road's straight arms, and no more.

Notation: ``v_a``, ``P``, ``F`` the UAV's speed, power and usable energy,
``e = P / v_a`` its energy per metre, ``R = F / e`` its range, ``rho`` its
fastest recharge (W; for the constant model capacity / time); ``v_g`` the
UGV's speed; ``c = 1 / v_g - 1 / v_a``. One UAV and one UGV.

**Arms.** The road is a tree, the depot on a node. An *arm* is the path
from a leaf ``e`` (a road node other than the depot's that is one of the
scenario's points) to the first node ``h`` that branches (three edges or
more) or is the depot's. Its *bend* ``eps`` is the most by which the road from
``e`` to a place of the arm is longer than the straight line (0 on a
straight arm; at most its value at the nodes). An arm is *good* when it
is longer than ``D* + eps``, with ``D* = R (1 + v_g / v_a) / 2``, the
rest of the road lies farther than ``D*`` from ``e``, and no other good
arm's leaf lies within ``R`` of ``e`` (so no flight visits two of
them).

**The UGV's walk.** It is closed, on a tree, so it drives every edge it
uses at least twice. Every flight takes off and lands on the UGV or at the
depot, both on the road. A flight that visits a good arm's leaf lands
within ``R`` of it, and a flight cannot have both ends off the arm
(``2 D* > R``), so the UGV enters every good arm, through its ``h``: it
drives ``K``, the least subtree holding the depot and every good arm's
``h``, at least twice. The rest of the road outside the good arms it may
leave out altogether: at most ``2 |rest| / v_g`` saved there.

**One good arm.** Measure places on the arm by their distance from ``h``:
the leaf at ``|A|``, the farthest place the UGV reaches at ``b = |A| -
delta``. Take the flight of length ``l`` that visits the leaf, from ``p``
to ``q``; write ``l' = l + 2 eps``. If ``p`` (or ``q``) is off the arm,
``l >= D* + delta - eps``, so the UGV saves at most ``2 delta / v_g <=
2 (l - D* + eps) / v_g <= c l + 2 eps / v_g`` on the arm (as ``l <=
R``). Else both lie on it, and the flight, to the leaf and back, is
``l' >= 2 delta + (b - p) + (b - q)``. While it lasts (``l / v_a``) the
UGV cannot leave the arm (that takes ``2 |A| - l'`` metres, more than
``v_g l / v_a``); it drives some ``x`` and stands the rest. Before the
flight it came from ``h`` to ``p``, after it goes from ``q`` back to
``h``, so its walk on the arm is at least ``max(2 b, p + q + x) >= 2 b +
max(0, x - (l' - 2 delta))``. So its time on the arm, driving, and
standing during that flight, is at least ``2 b / v_g + max(0, x - l' + 2
delta) / v_g + l / v_a - x / v_g``, least over ``x`` at ``2 |A| / v_g -
min(2 delta / v_g, c l + 2 eps / v_g)``: the arm saves at most ``s =
min(2 |A| / v_g, c l + 2 eps / v_g)``, whatever the UGV does meanwhile.
(A flight of ``R`` from the turning place, the UGV waiting or driving
home, saves ``c R``, 29 min by default, which plans reach.)

**The mission.** Flights to different good leaves are different flights,
at different times, so the UGV's stands during them add up, and add to
its stands while the UAV recharges on it, at least ``(e L_f - F) / rho``
for a flight of ``L_f`` in all (the UAV starts full). The UAV flies at
least the lengths ``l_A`` of those flights and at least the off-road
flight ``D_off`` (:func:`~uavugv.solvers.bounds.off_road_flight`). So::

    T >= (2 L - 2 |rest|) / v_g - sum_A s_A
         + max(0, (e max(sum_A l_A, D_off) - F) / rho)

for some ``l_A`` in ``[0, R]``: the bound is its least value over them,
a concave piecewise-linear function of ``sum_A l_A`` checked at its
corners, less ``2 eps / v_g`` for each arm. Places and visits count
within a metre, so each arm's saving is taken a few metres long too
(:data:`SLACK`).

On the generated road scenarios whose points are the road's nodes (type
A), the two far arms are good at the large scale, and the bound is ``2 L
/ v_g - 42.5 min``: ``c R`` for one arm flown on the first charge, and
``c R - R e / rho`` for the other, whose charge the UGV stands for.
"""

from __future__ import annotations

import numpy as np

from ..model.geometry import SAME_PLACE, distance_to_segments
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .reach import _bridges

#: Metres each arm's saving is taken long: visits and places count within
#: SAME_PLACE, and a millimetre for rounding.
SLACK = 4 * SAME_PLACE + 1e-3


def arm_bound(
    scenario: Scenario, uav: UAV, ugv: UGV, rho: float, off_road: float
) -> float:
    """The arm bound on the mission time, s (module docstring); 0 where the
    road is not a tree, the depot is not on a node, or there is no road.

    Parameters
    ----------
    scenario, uav, ugv
        The scenario and its one UAV and one UGV.
    rho
        The UAV's fastest recharge, W.
    off_road
        A lower bound on the UAV's flown distance, m.
    """
    road = scenario.road
    if road is None or scenario.n_points == 0:
        return 0.0
    nodes, edges = road.nodes, road.edges
    n = len(nodes)
    depot = scenario.depot_node
    first, _, bridges = _bridges(n, edges, depot)
    if (
        len(edges) != n - 1
        or (first < 0).any()  # with n - 1 edges, connected: a tree
        or np.hypot(*(nodes[depot] - scenario.depot)) > SAME_PLACE
    ):
        return 0.0
    # Every edge of a tree is a bridge: (edge, near node, far node), the
    # near node the far one's parent towards the depot.
    parent, up = np.full(n, -1), np.full(n, -1)
    for k, near, far in bridges:
        parent[far], up[far] = near, k
    lengths = np.hypot(*(nodes[edges[:, 0]] - nodes[edges[:, 1]]).T)
    total = float(lengths.sum())
    v_a, v_g = uav.speed, ugv.speed
    c = 1.0 / v_g - 1.0 / v_a
    reach = uav.range
    apart = reach * (1.0 + v_g / v_a) / 2.0
    arms = _good_arms(scenario, lengths, parent, up, reach, apart)
    if not arms:
        return 0.0
    kept = _subtree(lengths, parent, up, depot, [arm[0] for arm in arms])
    arm_length = sum(arm[1] for arm in arms)
    rest = total - kept - arm_length
    # Each arm's flight: at most R, and no longer than its saving can use.
    caps = [min(reach, 2.0 * arm[1] / (v_g * c)) for arm in arms]
    per_metre = uav.power / v_a
    usable = uav.usable_energy

    def saved(flown: float) -> float:
        charge = max(0.0, (per_metre * max(flown, off_road) - usable) / rho)
        return c * flown - charge

    top = sum(caps)
    corners = {0.0, top, min(top, usable / per_metre), min(top, off_road)}
    best = max(saved(x) for x in corners)
    slack = sum(SLACK * (2.0 / v_g + c) + 2.0 * arm[3] / v_g for arm in arms)
    return max(0.0, (2.0 * (total - rest)) / v_g - best - slack)


def _good_arms(scenario: Scenario, lengths, parent, up, reach, apart):
    """The good arms (module docstring) as (h, length, leaf, bend): the
    node it hangs from, its length, its leaf and its bend, m; ``parent``
    and ``up`` give each node's parent towards the depot and the edge to
    it."""
    road = scenario.road
    nodes, edges = road.nodes, road.edges
    degree = np.bincount(edges.ravel(), minlength=len(nodes))
    depot = scenario.depot_node
    is_point = np.zeros(len(nodes), dtype=bool)
    at = scenario.point_nodes
    is_point[at[at >= 0]] = True
    arms = []
    for leaf in np.flatnonzero((degree == 1) & is_point).tolist():
        if leaf == depot:
            continue
        # From the leaf towards the depot, to the first node that branches
        # or is the depot's.
        path, used, here = [leaf], [], leaf
        while True:
            used.append(int(up[here]))
            here = int(parent[here])
            path.append(here)
            if degree[here] != 2 or here == depot:
                break
        length = float(lengths[used].sum())
        bend = _bend(nodes[path])
        if length > apart + bend + 2 * SAME_PLACE and _far(
            nodes, edges, used, leaf, apart
        ):
            arms.append((here, length, leaf, bend))
    good = []
    for arm in arms:
        leaf = arm[2]
        if all(
            np.hypot(*(nodes[leaf] - nodes[other[2]])) > reach + 2 * SAME_PLACE
            for other in good
        ):
            good.append(arm)
    return good


def _bend(xy: np.ndarray) -> float:
    """How much longer the path ``xy`` is than the straight line from its
    first node to any of its places, m: the most over its nodes (on an
    edge it is no more than at the edge's far end)."""
    steps = np.hypot(*np.diff(xy, axis=0).T)
    along = np.concatenate(([0.0], np.cumsum(steps)))
    direct = np.hypot(*(xy - xy[0]).T)
    return float(max(0.0, np.max(along - direct)))


def _far(nodes, edges, used, leaf: int, apart: float) -> bool:
    """Whether every road edge off the arm (``used`` its edges) lies more
    than ``apart`` (and SAME_PLACE) from the leaf."""
    off = np.ones(len(edges), dtype=bool)
    off[used] = False
    if not off.any():
        return True
    a, b = nodes[edges[off, 0]], nodes[edges[off, 1]]
    gap = distance_to_segments(nodes[leaf], a, b)[0]
    return bool(gap > apart + 2 * SAME_PLACE)


def _subtree(lengths, parent, up, depot: int, ends) -> float:
    """The length of the least subtree of the tree holding the depot and
    every node of ``ends`` (``parent`` and ``up``: each node's parent
    towards the depot and the edge to it), m."""
    kept: set[int] = set()
    for end in ends:
        while end != depot and up[end] not in kept:
            kept.add(int(up[end]))
            end = int(parent[end])
    return float(sum(lengths[k] for k in kept))
