"""An improved planner: route first, then split the route between the two
vehicles ("leapfrog").

The paper's framework makes the UGV stand still while the UAV works. Here
the UAV works while the UGV drives:

1. A giant tour through every point from the depot (the shortest closed
   tour, flown distances).
2. An exact dynamic programme splits it: the UGV drives from rendezvous to
   rendezvous (points it can visit, and the depot) and the UAV flies the
   points between two consecutive rendezvous while the UGV drives the
   chord; where nothing lies between, the UAV rides. A leg costs
   ``max(drive, flight) + recharge(flight)``; the split minimises the sum,
   so the mission is never longer than the UGV driving the same tour
   alone (the split where the UAV only rides).
3. The timeline recharges lazily: the UAV is charged at a rendezvous only
   by what its next flight needs (partial recharges, never above capacity),
   and not at all before the last flight home.

Giant tours tried, each in both directions: the shortest flown tour, and
on a road network the UGV's shortest road tour through the points it can
visit with the others inserted where they lengthen the flown tour least
(this keeps off-road points next to road points a flight can reach). The
shortest mission is kept.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np

from .ground import Ground
from .plan import Plan
from .timeline import MissionBuilder
from .tour import solve_tour
from .vehicles import UAV, UGV

#: Energy margin kept when checking that a flight fits, J (rounding).
_MARGIN = 1e-6


def split_tour(ground: Ground, order, uav: UAV, ugv: UGV):
    """Best split of the tour ``order`` (point ids) into UAV and UGV work.

    Returns
    -------
    (cost, legs) or None
        The estimated mission time, s, and the chosen legs as (i, j) pairs
        of positions in ``[depot, *order, depot]``; ``None`` if no split is
        feasible (a point off the road too far from every rendezvous).
    """
    s = ground.scenario
    order = list(order)
    n = len(order)
    xy = (
        np.vstack([s.depot, s.points[order], s.depot])
        if n
        else np.array([s.depot, s.depot])
    )
    sites = [0, *(int(ground.point_sites[p]) for p in order), 0]
    hop = np.hypot(*np.diff(xy, axis=0).T)  # flown distance k -> k+1
    rendezvous = [k for k in range(n + 2) if sites[k] >= 0]
    cap = uav.usable_energy - _MARGIN
    best = {0: (0.0, None)}
    recharge = uav.recharge.duration
    for j in rendezvous[1:]:
        for i in reversed([r for r in rendezvous if r < j]):
            if i not in best:
                continue
            flown = float(hop[i:j].sum())
            f = flown / uav.speed
            drive = ground.distances[sites[i], sites[j]] / ugv.speed
            if j == i + 1:
                cost = drive  # nothing between: the UAV rides
            else:
                if uav.power * f > cap:
                    break  # longer chunks only fly farther
                cost = max(drive, f)
                if j != n + 1:
                    cost += recharge(uav.power * f)
            total = best[i][0] + cost
            if j not in best or total < best[j][0]:
                best[j] = (total, i)
    if n + 1 not in best:
        return None
    legs = []
    j = n + 1
    while j:
        i = best[j][1]
        legs.append((i, j))
        j = i
    return best[n + 1][0], legs[::-1]


def build_leapfrog(
    ground: Ground, order, legs, uav: UAV, ugv: UGV, method: str = "leapfrog"
) -> Plan:
    """The timeline of a split tour, with lazy (partial) recharges."""
    s = ground.scenario
    order = list(order)
    seq_xy = [
        tuple(s.depot),
        *(tuple(map(float, s.points[p])) for p in order),
        tuple(s.depot),
    ]
    sites = [0, *(int(ground.point_sites[p]) for p in order), 0]
    ids = [None, *order, None]
    b = MissionBuilder(s.depot, uav, ugv)
    at_depot = [
        i for i in range(s.n_points) if math.dist(s.points[i], s.depot) <= 1.0
    ]
    if at_depot:
        b._ugv_visit_here(at_depot)
    flights = 0
    for i, j in legs:
        chunk = list(range(i + 1, j))
        if sites[i] != sites[j]:
            path, visits = ground.drive(sites[i], sites[j])
        else:
            path, visits = [tuple(ground.sites[sites[i]])] * 2, []
        if not chunk:
            t0, t1 = b.ugv_drive(path, visits)
            if t1 > t0:
                b.uav_ride(t0, t1)
            continue
        route = [seq_xy[k] for k in (i, *chunk, j)]
        need = (
            uav.power
            * sum(math.dist(a, c) for a, c in pairwise(route))
            / uav.speed
        )
        short = need - (b.fuel - uav.reserve)
        if short > 0:
            # Charge only what this flight needs (the UGV stands by).
            b.uav_recharge(
                min(short * (1 + 1e-12) + 1e-9, uav.capacity - b.fuel)
            )
            b.ugv_wait_until(b.uav_time)
        b.uav_wait_until(b.ugv_time)
        b.ugv_wait_until(b.uav_time)
        b.ugv_drive(path, visits)
        b.uav_fly(route, [ids[k] for k in chunk])
        flights += 1
        if b.uav_time < b.ugv_time:
            b.uav_wait_until(b.ugv_time)
        else:
            b.ugv_wait_until(b.uav_time)
        b.ugv_stop()  # the UGV stops to take the UAV on board
    return b.to_plan(
        s,
        method,
        info={
            "stops": [
                list(map(float, ground.sites[sites[j]]))
                for i, j in legs
                if j - i > 1 and j != len(sites) - 1
            ],
            "tour": [int(p) for p in order],
            "legs": [[int(i), int(j)] for i, j in legs],
            "flights_planned": flights,
        },
    )


def _road_first(
    ground: Ground,
    flown: np.ndarray,
    time_limit: float,
    solution_limit: int,
    reach: float,
    sorties: bool = False,
) -> list[int]:
    """The UGV's road tour through its points, the rest inserted cheapest.

    ``flown`` is the (n+1, n+1) flown-distance matrix, depot first;
    ``reach`` the longest flight, m. With
    ``sorties``, each off-road point is instead attached to the nearest
    road point q of the tour as ``q, p, q``: a round trip from q while the
    UGV stands there, which the split may merge with its neighbours.
    """
    s = ground.scenario
    mine = [p for p in range(s.n_points) if ground.point_sites[p] >= 0]
    sites = sorted({int(ground.point_sites[p]) for p in mine})
    order: list[int] = []
    at: dict[int, list[int]] = {}
    for p in mine:
        at.setdefault(int(ground.point_sites[p]), []).append(p)
    if sites:
        keys = [0, *(k for k in sites if k != 0)]
        tour = solve_tour(
            ground.distances[np.ix_(keys, keys)],
            time_limit=time_limit,
            solution_limit=solution_limit,
        )
        order += at.get(0, [])  # points at the depot's road node
        for k in tour.order[1:]:
            order += at.get(keys[k], [])
    seq = [-1, *order, -1]  # -1: the depot (row 0 of ``flown``)
    for p in range(s.n_points):
        if ground.point_sites[p] >= 0:
            continue
        inner = [
            k
            for k in range(1, len(seq) - 1)
            if ground.point_sites[seq[k]] >= 0
        ]
        if sorties and inner:
            k = min(inner, key=lambda k: flown[seq[k] + 1, p + 1])
            seq[k + 1 : k + 1] = [p, seq[k]]
            continue
        node = np.array(seq) + 1
        gain = (
            flown[node[:-1], p + 1]
            + flown[p + 1, node[1:]]
            - flown[node[:-1], node[1:]]
        )
        # Only gaps whose flight between the rendezvous around them stays
        # within reach after the insertion; else a round trip from the
        # nearest road point.
        meet = np.array(
            [q < 0 or ground.point_sites[q] >= 0 for q in seq], dtype=bool
        )
        hops = flown[node[:-1], node[1:]]
        prefix = np.concatenate([[0.0], np.cumsum(hops)])
        idx = np.arange(len(seq))
        before = np.maximum.accumulate(np.where(meet, idx, 0))[:-1]
        after = np.minimum.accumulate(np.where(meet, idx, len(seq) - 1)[::-1])[
            ::-1
        ][1:]
        chain = prefix[after] - prefix[before] + gain
        gain = np.where(chain <= reach, gain, np.inf)
        if np.isfinite(gain).any():
            seq.insert(int(np.argmin(gain)) + 1, p)
        elif inner:
            k = min(inner, key=lambda k: flown[seq[k] + 1, p + 1])
            seq[k + 1 : k + 1] = [p, seq[k]]
        else:
            seq.insert(1, p)
    return seq[1:-1]


def leapfrog(
    ground: Ground,
    uav: UAV,
    ugv: UGV,
    *,
    time_limit: float,
    solution_limit: int = 300,
) -> Plan | None:
    """The leapfrog mission (module docstring), or ``None`` if infeasible."""
    s = ground.scenario
    if s.n_points == 0:
        return None
    xy = np.vstack([s.depot, s.points])
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    tour = solve_tour(d, time_limit=time_limit, solution_limit=solution_limit)
    tours = [[k - 1 for k in tour.order[1:]]]
    reach = 0.95 * uav.range
    if s.road is not None:
        for sorties in (False, True):
            tours.append(
                _road_first(
                    ground, d, time_limit, solution_limit, reach, sorties
                )
            )
    best = None
    for order in (t for base in tours for t in (base, base[::-1])):
        split = split_tour(ground, order, uav, ugv)
        if split is None:
            continue
        candidate = build_leapfrog(ground, order, split[1], uav, ugv)
        if best is None or candidate.mission_time < best.mission_time:
            best = candidate
    return best
