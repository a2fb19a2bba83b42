"""A valid lower bound on the mission time of any feasible plan.

``mission_lower_bound(scenario, uav, ugv)`` is the larger of two bounds,
each valid for every plan that MODEL.md calls feasible.

**Farthest point.** Every point is visited by the UAV or by the UGV. The
UAV needs at least ``2 d / v_a`` to reach a point at distance ``d`` from
the depot and come back (flying straight, never faster); the UGV at least
``2 d_g / v_g`` (``d_g`` its shortest driving distance; infinite off the
road). So T >= max over points of min(2 d / v_a, 2 d_g / v_g).

**Tour.** Both vehicles' trajectories are closed walks from the depot, so
their union is a connected Eulerian multigraph through the depot and every
point: it contains a closed tour through all of them, of length at most
L_a + L_g, hence L_a + L_g >= TSP* >= the 1-tree bound B (Held and Karp's
1-tree: a minimum spanning tree of all nodes but one plus that node's two
shortest edges, maximised over the node; Euclidean lengths, which road
paths can only exceed). The UGV drives at most ``v_g T``. The UAV flies for
``tau_f`` and recharges for ``tau_r`` with ``tau_f + tau_r <= T`` (it cannot
fly while recharging) and ``P tau_f <= F_u + rho tau_r`` (energy drawn is
at most the usable charge plus what recharging put back at rate ``rho``:
the rate model's power, or for the constant model capacity / time, since a
recharge of at least that time puts back at most a full battery). Hence
``tau_f <= (T + F_u / rho) / (1 + P / rho)`` and

    B <= v_g T + v_a (T + F_u / rho) / (1 + P / rho),

which solved for T gives the bound.
"""

from __future__ import annotations

import numpy as np

from ..model.geometry import distance_matrix
from ..model.ground import Ground
from ..model.records import LowerBound
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV


def _mst_length(d: np.ndarray) -> float:
    """Length of a minimum spanning tree of a complete graph (Prim)."""
    n = len(d)
    if n <= 1:
        return 0.0
    in_tree = np.zeros(n, dtype=bool)
    in_tree[0] = True
    best = d[0].copy()
    total = 0.0
    for _ in range(n - 1):
        best_masked = np.where(in_tree, np.inf, best)
        k = int(np.argmin(best_masked))
        total += float(best_masked[k])
        in_tree[k] = True
        best = np.minimum(best, d[k])
    return total


def one_tree_bound(xy: np.ndarray) -> float:
    """Held-Karp 1-tree lower bound on the shortest closed tour, m."""
    n = len(xy)
    if n <= 1:
        return 0.0
    d = distance_matrix(xy)
    if n == 2:
        return 2 * float(d[0, 1])
    best = 0.0
    for k in range(n):
        rest = np.delete(np.delete(d, k, axis=0), k, axis=1)
        two = np.sort(np.delete(d[k], k))[:2].sum()
        best = max(best, _mst_length(rest) + float(two))
    return best


def mission_lower_bound(scenario: Scenario, uav: UAV, ugv: UGV) -> LowerBound:
    """Lower bounds on the mission time, s (module docstring).

    Returns
    -------
    LowerBound
        ``farthest``, ``tour`` and ``bound`` (their maximum).
    """
    if scenario.n_points == 0:
        return LowerBound(0.0, 0.0, 0.0)
    ground = Ground.of(scenario)
    d = np.hypot(*(scenario.points - np.asarray(scenario.depot)).T)
    by_air = 2 * d / uav.speed
    by_road = np.full(len(d), np.inf)
    ok = ground.point_sites >= 0
    by_road[ok] = 2 * ground.distances[0, ground.point_sites[ok]] / ugv.speed
    farthest = float(np.max(np.minimum(by_air, by_road)))
    xy = np.vstack([scenario.depot, scenario.points])
    if len(xy) > 150:
        # The 1-tree maximised over every node is cubic; above 150 nodes
        # the plain spanning tree (a weaker valid bound) is used.
        length = _mst_length(distance_matrix(xy))
    else:
        length = one_tree_bound(xy)
    if uav.recharge.model == "rate":
        rho = uav.recharge.power
    else:
        rho = uav.capacity / uav.recharge.time
    p, fu = uav.power, uav.usable_energy
    share = 1 + p / rho
    tour = (length - uav.speed * fu / (rho * share)) / (
        ugv.speed + uav.speed / share
    )
    tour = max(tour, 0.0)
    return LowerBound(farthest, float(tour), max(farthest, float(tour)))
