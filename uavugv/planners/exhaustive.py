"""Exhaustive search on tiny scenarios, to judge the heuristics.

:func:`exhaustive_leapfrog` tries every visiting order of the points (n!
orders; meant for n <= 8) and, for each, the best way of splitting it into
UGV rendezvous and UAV flights (the exact split of
:mod:`uavugv.planners.leapfrog`).
:func:`exhaustive_with_spans` (n <= 6) also lets a UAV flight span several
UGV moves (the UGV stops at other points while the UAV is in the air).
:func:`exhaustive` is the better of the two.

Rendezvous are at stop candidates (the points the UGV can visit, and the
depot). The search is exact for the split objective (a full recharge after
every flight, paid at landing); the plans are then built with lazy
recharges, which can only shorten them, and the shortest built plan of a
shortlist is returned. It is not the optimum over every plan docs/model.md
allows; the lower bound of :mod:`uavugv.solvers.bounds` brackets that
from below.
"""

from __future__ import annotations

import heapq
import itertools

import numpy as np

from ..errors import InputError
from ..model.geometry import polyline_length
from ..model.ground import Ground
from ..model.mission import Plan
from ..model.records import SplitDetails
from ..model.vehicles import UAV, UGV
from .leapfrog import build_leapfrog, split_tour, start_tour


def _search(ground, split, build, uav, ugv, shortlist):
    """Every order ranked by ``split``; the best ``shortlist`` built and
    timed; the shortest kept (``None`` if no order has a split)."""
    ranked = []
    for order in itertools.permutations(range(ground.scenario.n_points)):
        found = split(ground, order, uav, ugv)
        if found is not None:
            ranked.append((found[0], order, found[1]))
    best = None
    for _, order, legs in heapq.nsmallest(
        shortlist, ranked, key=lambda r: r[0]
    ):
        p = build(ground, order, legs, uav, ugv, "exhaustive")
        if best is None or p.mission_time < best.mission_time:
            best = p
    return best


def exhaustive_leapfrog(
    ground: Ground, uav: UAV, ugv: UGV, *, shortlist: int = 60
) -> Plan | None:
    """The best plan over every order and split (module docstring).

    The split's estimate ranks the orders; the ``shortlist`` best are built
    with lazy recharges and timed exactly, and the shortest kept.
    """
    n = ground.scenario.n_points
    if n > 8:
        raise InputError(f"exhaustive search is for <= 8 points, got {n}")
    return _search(ground, split_tour, build_leapfrog, uav, ugv, shortlist)


def split_with_spans(ground: Ground, order, uav: UAV, ugv: UGV):
    """Like :func:`uavugv.planners.leapfrog.split_tour`, but a UAV flight
    may span several UGV moves: between two rendezvous i < j the UGV may
    stop at any subset S of the points in between that it can visit, while
    the UAV flies the others. Exponential in the gap: for tiny scenarios only.

    Returns (cost, legs) with legs (i, j, S) or ``None``.
    """
    s = ground.scenario
    order = list(order)
    n = len(order)
    xy = np.vstack([s.depot, s.points[order], s.depot])
    sites = [0, *(int(ground.point_sites[p]) for p in order), 0]
    meet = [k for k in range(n + 2) if sites[k] >= 0]
    cap = uav.usable_energy - 1e-6
    recharge = uav.recharge.duration
    best = {0: (0.0, None, ())}
    for j in meet[1:]:
        for i in [r for r in meet if r < j]:
            if i not in best:
                continue
            between = list(range(i + 1, j))
            optional = [k for k in between if sites[k] >= 0]
            for size in range(len(optional) + 1):
                for stops in itertools.combinations(optional, size):
                    way = [i, *stops, j]
                    drive = (
                        sum(
                            ground.distances[sites[a], sites[b]]
                            for a, b in itertools.pairwise(way)
                        )
                        / ugv.speed
                    )
                    flown = [i, *(k for k in between if k not in stops), j]
                    if len(flown) == 2:
                        cost = drive
                    else:
                        f = polyline_length(xy[flown]) / uav.speed
                        if uav.power * f > cap:
                            continue
                        cost = max(drive, f)
                        if j != n + 1:
                            cost += recharge(uav.power * f)
                    total = best[i][0] + cost
                    if j not in best or total < best[j][0]:
                        best[j] = (total, i, stops)
    if n + 1 not in best:
        return None
    legs = []
    j = n + 1
    while j:
        _, i, stops = best[j]
        legs.append((i, j, stops))
        j = i
    return best[n + 1][0], legs[::-1]


def build_with_spans(
    ground: Ground, order, legs, uav: UAV, ugv: UGV, method: str = "exhaustive"
) -> Plan:
    """The timeline of :func:`split_with_spans` legs, lazy recharges."""
    s = ground.scenario
    order = list(order)
    seq, sites, b = start_tour(ground, order, uav, ugv)

    def drive_through(way):
        spans = []
        for a, c in itertools.pairwise(way):
            if sites[a] != sites[c]:
                spans.append(b.ugv_drive(*ground.drive(sites[a], sites[c])))
        return spans

    for i, j, stops in legs:
        between = list(range(i + 1, j))
        flown = [k for k in between if k not in stops]
        way = [i, *stops, j]
        if not flown:
            for t0, t1 in drive_through(way):
                b.uav_ride(t0, t1)
            continue
        route = [seq[k] for k in (i, *flown, j)]
        b.fly_while_driving(
            route,
            [order[k - 1] for k in flown],
            lambda way=way: drive_through(way),
        )
    return b.to_plan(
        s, method, SplitDetails(stops=(), order=tuple(int(p) for p in order))
    )


def exhaustive_with_spans(
    ground: Ground, uav: UAV, ugv: UGV, *, shortlist: int = 200
) -> Plan | None:
    """Best plan over every order and every spanning split (n <= 6)."""
    n = ground.scenario.n_points
    if n > 6:
        raise InputError(
            f"spanning exhaustive search is for <= 6 points, got {n}"
        )
    return _search(
        ground, split_with_spans, build_with_spans, uav, ugv, shortlist
    )


def exhaustive(ground: Ground, uav: UAV, ugv: UGV) -> Plan | None:
    """The better of both exhaustive searches (spans only up to 6 points)."""
    found = [exhaustive_leapfrog(ground, uav, ugv)]
    if ground.scenario.n_points <= 6:
        found.append(exhaustive_with_spans(ground, uav, ugv))
    found = [p for p in found if p is not None]
    return min(found, key=lambda p: p.mission_time) if found else None
