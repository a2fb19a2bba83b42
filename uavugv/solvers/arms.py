"""The arm bound: on a tree-shaped road, what a UAV can save the UGV at the
far ends of the road's straight arms, and no more.

Notation: ``v_a``, ``P``, ``F`` the UAV's speed, power and usable energy,
``R = F v_a / P`` its range; ``v_g`` the UGV's speed; ``c = 1 / v_g - 1 /
v_a``. One UAV and one UGV.

**Arms.** The road is a tree, the depot on a node. An *arm* is the path
from a leaf ``e`` (a road node other than the depot's that is one of the
scenario's points) to the first node ``h`` that branches (three edges or
more) or is the depot's. Its *bend* ``eps`` is the most by which the road from
``e`` to a place of the arm is longer than the straight line (0 on a
straight arm; at most its value at the nodes). An arm is *good* when it
is longer than ``D* + eps``, with ``D* = R (1 + v_g / v_a) / 2``, and the
rest of the road, the depot's node with it, lies farther than ``D*``
from ``e``.

**Trips.** Cut the UAV's timeline at the times it is on the UGV or at the
depot: a *trip* runs from a take-off (from the UGV, where the UGV then
is, or from the depot) to the next landing on the UGV (where it then is)
or at the depot, and may stop on the way, landed at places where the UGV
stands at some other time. Between them it can neither recharge nor
ride, so it flies ``l <= R`` in all. Take a trip that visits a good arm's
leaf ``e``, from ``p`` to ``q``: ``l >= |pe| + |eq|``. Measure places on
the arm by their road distance from ``h``: the leaf at ``|A|``, the
farthest place the UGV reaches at ``b = |A| - delta``. The road from a
place at ``x`` to ``e`` is at most ``eps`` longer than the straight line,
so a place of the arm at ``x`` lies at least ``|A| - x - eps`` from
``e``; a place off the arm farther than ``D*``.

- Both ends off the arm (the UGV's or the depot's): ``l > 2 D* > R``,
  impossible. So the UGV enters every good arm, through its ``h`` (an end
  on the arm is the UGV's, or the depot at ``h``): it drives ``K``, the
  least subtree holding the depot and every good arm's ``h``, at least
  twice, its walk being closed on a tree. The rest of the road outside
  the good arms it may leave out altogether: at most ``2 |rest| / v_g``
  saved there.
- One end off the arm: ``l >= D* + delta - eps`` (the other end, at most
  ``b``, lies ``delta - eps`` from ``e`` at least), so the UGV drives at
  most ``2 delta <= 2 (l - D* + eps)`` less on the arm, and ``2 (l - D*)
  / v_g <= c l`` for ``l <= R``: it saves at most ``c l + 2 eps / v_g``.
- Both ends on the arm, the UGV's (at ``h``, the depot counts as off the
  arm): ``l' = l + 2 eps >= 2 delta + (b - p) + (b - q)``, so ``p + q >=
  2 |A| - l'``. If the UGV leaves the arm while the trip lasts, it drives
  every place of the arm below ``min(p, q)`` four times, its walk on the
  arm at least ``2 b + 2 min(p, q) >= 4 |A| - 2 l'``: it saves at most
  ``2 (l' - |A|) / v_g``, less than ``c l + 2 eps / v_g`` as above. If it
  stays, the trip lasts at least ``l / v_a``, the UGV on the arm,
  driving ``x`` and standing the rest; before the trip it came from
  ``h`` to ``p``, after it goes from ``q`` back to ``h``, so its walk on
  the arm is at least ``max(2 b, p + q + x) >= 2 b + max(0, x - (l' - 2
  delta))``, and its time on the arm, driving and standing during the
  trip, at least ``2 b / v_g + max(0, x - l' + 2 delta) / v_g + l / v_a -
  x / v_g``: least over ``x`` at ``2 |A| / v_g - min(2 delta / v_g, c l +
  2 eps / v_g)``.

So on each good arm the UGV's time (its drive there, and where a trip
has both ends on the arm, its stands during that trip) is at least ``2
|A| / v_g - s`` with ``s = c R + 2 eps / v_g``. A trip with both ends on
one good arm has both ends farther than ``D*`` from every other good
leaf (they lie off that leaf's arm, or at an ``h`` the two arms share),
so it visits no other good leaf (``l > 2 D*`` if it did); one UAV's
trips do not overlap in time, and the UGV is on one arm at a time: these
times add up, and::

    T >= (2 L - 2 |rest|) / v_g - sum_A s_A

with ``L`` the road's length (a few metres of each saving taken long:
places and visits count within a metre, :data:`SLACK`). A flight of
``R`` from the turning place, the UGV waiting or driving home, saves ``c
R``, 29 min by default, which plans reach. Where no arm is good, the
bound is 0.

**Not counted: the recharges.** A second arm's flight needs a recharge,
but the UAV may take it at the depot while the UGV drives elsewhere (a
third arm, say), so the UGV need not stand for it; the bound charges the
UGV nothing for it. On the generated road scenarios whose points are the
road nodes (type A), the two far arms are good at the large scale, and
the bound is ``2 L / v_g - 2 c R`` (58.0 min less), where ``best``
(which recharges on the standing UGV) reaches ``2 L / v_g - 2 c R + F /
rho``.
"""

from __future__ import annotations

import numpy as np

from ..model.geometry import SAME_PLACE, distance_to_segments
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .reach import tree_parents

#: Metres each arm's saving is taken long: visits and places count within
#: SAME_PLACE, and a millimetre for rounding.
SLACK = 4 * SAME_PLACE + 1e-3


def arm_bound(scenario: Scenario, uav: UAV, ugv: UGV) -> float:
    """The arm bound on the mission time, s (module docstring); 0 where the
    road is not a tree, the depot is not on a node, there is no road or no
    good arm.

    Parameters
    ----------
    scenario, uav, ugv
        The scenario and its one UAV and one UGV.
    """
    road = scenario.road
    if road is None or scenario.n_points == 0:
        return 0.0
    tree = tree_parents(scenario)
    if tree is None:
        return 0.0
    parent, up = tree
    nodes, edges = road.nodes, road.edges
    depot = scenario.depot_node
    lengths = np.hypot(*(nodes[edges[:, 0]] - nodes[edges[:, 1]]).T)
    total = float(lengths.sum())
    v_a, v_g = uav.speed, ugv.speed
    c = 1.0 / v_g - 1.0 / v_a
    apart = uav.range * (1.0 + v_g / v_a) / 2.0
    arms = _good_arms(scenario, lengths, parent, up, apart)
    if not arms:
        return 0.0
    kept = _subtree(lengths, parent, up, depot, [arm[0] for arm in arms])
    rest = total - kept - sum(arm[1] for arm in arms)
    saved = sum(
        c * uav.range + SLACK * (2.0 / v_g + c) + 2.0 * arm[3] / v_g
        for arm in arms
    )
    return max(0.0, 2.0 * (total - rest) / v_g - saved)


def _good_arms(scenario: Scenario, lengths, parent, up, apart):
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
    return arms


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
