"""Exhaustive search on tiny scenarios, to judge the heuristics.

:func:`exhaustive_leapfrog` tries every visiting order of the points (n!
orders; meant for n <= 8) and, for each, every way of splitting it into UGV
rendezvous and UAV flights (the exact split of :mod:`uavugv.leapfrog`):
the optimum over that whole family of plans, with rendezvous at stop
candidates (the points the UGV can visit, and the depot). It is not the
optimum over every plan MODEL.md allows (a flight may also span several
UGV moves, or rendezvous at a road node that is not a point); the lower
bound of :mod:`uavugv.bounds` brackets that optimum from below.
"""

from __future__ import annotations

import heapq
import itertools

from .errors import InputError
from .ground import Ground
from .leapfrog import build_leapfrog, split_tour
from .plan import Plan
from .vehicles import UAV, UGV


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
    ranked = []
    for order in itertools.permutations(range(n)):
        split = split_tour(ground, order, uav, ugv)
        if split is not None:
            ranked.append((split[0], order, split[1]))
    best = None
    for _, order, legs in heapq.nsmallest(
        shortlist, ranked, key=lambda r: r[0]
    ):
        p = build_leapfrog(ground, order, legs, uav, ugv, "exhaustive")
        if best is None or p.mission_time < best.mission_time:
            best = p
    return best
