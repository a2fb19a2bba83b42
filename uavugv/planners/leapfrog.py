"""An improved planner: route first, then split the route between the two
vehicles ("leapfrog").

The paper's framework makes the UGV stand still while the UAV works. Here
the UAV works while the UGV drives:

1. A giant tour through every point from the depot (the shortest closed
   tour, flown distances).
2. A dynamic programme splits it: the UGV drives from rendezvous to
   rendezvous (points it can visit, and the depot) and the UAV flies the
   points between two consecutive rendezvous while the UGV drives the
   chord; where nothing lies between, the UAV rides. The UAV recharges
   lazily: at a rendezvous, only what its next flight lacks (partial
   recharges, never above capacity; none before the last flight home).
   The programme tracks (time, fuel) labels, so its cost is the built
   mission's time, and the split where the UAV only rides is among those
   it weighs: the mission is never longer than the UGV driving the same
   tour alone.

Giant tours tried, each in both directions: the shortest flown tour, and
on a road network the UGV's shortest road tour through the points it can
visit with the others inserted where they lengthen the flown tour least
(this keeps off-road points next to road points a flight can reach). The
tour whose split is shortest is then improved by Or-opt moves judged by
the split itself (:func:`improve_tour`).
"""

from __future__ import annotations

import math
import time
from operator import itemgetter

import numpy as np

from ..model.geometry import distance_matrix, points_at
from ..model.ground import Ground
from ..model.mission import Plan
from ..model.records import SplitDetails
from ..model.vehicles import UAV, UGV
from ..solvers.tour import solve_tour
from .options import Budget, LeapfrogOptions, TourOptions
from .timeline import MissionBuilder

#: Energy margin kept when checking that a flight fits, J (rounding).
FLIGHT_MARGIN = 1e-6


_time = itemgetter(0)


def prune_labels(labels: list, rate: bool, rho: float, keep: int) -> list:
    """The labels no other label dominates, fastest first, at most ``keep``.

    A label is (time, fuel, ...). One dominates another if it is no later
    and has no less fuel, or, under the rate model (``rate``, charging at
    ``rho`` W), if it could charge up to the other's fuel (the UGV stands
    at every rendezvous) and still be no later. Sorts ``labels`` in place.
    """
    out = []
    # By time alone (a tuple key costs twice as much): a label tied in
    # time with a kept one and holding more fuel is then kept as well, so
    # the front may hold a dominated label, never lose a needed one.
    labels.sort(key=_time)
    top = -math.inf  # the most fuel of a kept label
    for lab in labels:
        t, fuel = lab[0], lab[1]
        if top >= fuel - 1e-9:
            continue
        if rate and any(
            kept[0] + (fuel - kept[1]) / rho <= t + 1e-9 for kept in out
        ):
            continue
        out.append(lab)
        top = fuel
        if len(out) >= keep:
            break
    return out


def split_tour(ground: Ground, order, uav: UAV, ugv: UGV, *, keep: int = 12):
    """Best split of the tour ``order`` (point ids) into UAV and UGV work.

    A label-setting dynamic programme over the rendezvous: each label is a
    (time, fuel) state, legs charge lazily (only the deficit of the next
    flight, the UGV standing by), so the cost is the mission time of the
    plan :func:`build_leapfrog` builds. At most ``keep`` non-dominated
    labels are kept per rendezvous (exact when none is cut).

    Returns
    -------
    (cost, legs) or None
        The mission time, s, and the chosen legs as (i, j) pairs of
        positions in ``[depot, *order, depot]``; ``None`` if no split is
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
    cap = uav.usable_energy - FLIGHT_MARGIN
    rate = uav.recharge.model == "rate"
    front = {0: [(0.0, uav.capacity, None, None)]}
    for j in rendezvous[1:]:
        labels = []
        for i in reversed([r for r in rendezvous if r < j]):
            if i not in front:
                continue
            drive = ground.distances[sites[i], sites[j]] / ugv.speed
            if j == i + 1:  # nothing between: the UAV rides
                labels += [
                    (t + drive, fuel, i, lab)
                    for lab in front[i]
                    for t, fuel in [lab[:2]]
                ]
                continue
            f = float(hop[i:j].sum()) / uav.speed
            need = uav.power * f
            if need > cap:
                break  # longer chunks only fly farther
            for lab in front[i]:
                t, fuel = lab[0], lab[1]
                short = need - (fuel - uav.reserve)
                charge, full = 0.0, fuel
                if short > 0:
                    charge = uav.recharge.duration(short)
                    full = fuel + short if rate else uav.capacity
                labels.append(
                    (t + charge + max(drive, f), full - need, i, lab)
                )
        if labels:
            front[j] = prune_labels(labels, rate, uav.recharge.power, keep)
    if n + 1 not in front:
        return None
    best = front[n + 1][0]
    legs = []
    j, lab = n + 1, best
    while lab[3] is not None:
        legs.append((lab[2], j))
        j, lab = lab[2], lab[3]
    return best[0], legs[::-1]


def start_tour(ground: Ground, order, uav: UAV, ugv: UGV):
    """What every split-tour builder starts from.

    Returns the coordinates and sites of ``[depot, *order, depot]`` and a
    :class:`~uavugv.planners.timeline.MissionBuilder` whose UGV has already
    visited the points at the depot.
    """
    s = ground.scenario
    seq = [
        tuple(s.depot),
        *(tuple(map(float, s.points[p])) for p in order),
        tuple(s.depot),
    ]
    sites = [0, *(int(ground.point_sites[p]) for p in order), 0]
    b = MissionBuilder(s.depot, uav, ugv)
    at_depot = points_at(s.points, s.depot)
    if at_depot:
        b.ugv_visit_here(at_depot)
    return seq, sites, b


def build_leapfrog(
    ground: Ground, order, legs, uav: UAV, ugv: UGV, method: str = "leapfrog"
) -> Plan:
    """The timeline of a split tour, with lazy (partial) recharges."""
    s = ground.scenario
    order = list(order)
    seq_xy, sites, b = start_tour(ground, order, uav, ugv)
    ids = [None, *order, None]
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
        b.fly_while_driving(
            route,
            [ids[k] for k in chunk],
            lambda path=path, visits=visits: b.ugv_drive(path, visits),
        )
        flights += 1
    details = SplitDetails(
        stops=tuple(
            (
                float(ground.sites[sites[j]][0]),
                float(ground.sites[sites[j]][1]),
            )
            for i, j in legs
            if j - i > 1 and j != len(sites) - 1
        ),
        order=tuple(int(p) for p in order),
        legs=tuple((int(i), int(j)) for i, j in legs),
        flights_planned=flights,
    )
    return b.to_plan(s, method, details)


def road_first_tour(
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


def improve_tour(
    ground: Ground,
    order,
    uav: UAV,
    ugv: UGV,
    *,
    max_evals: int = 500,
    neighbours: int = 8,
    keep: int = 12,
    deadline: float = math.inf,
):
    """Or-opt on the giant tour, judged by the split's mission time.

    Moves a run of 1-3 points next to one of its ``neighbours`` nearest
    points (either orientation), keeps the first move that shortens the
    split mission, and repeats; stops after ``max_evals`` evaluations (a
    count, not a clock, so the result is deterministic).

    Returns
    -------
    (order, cost, legs) or None
        The improved tour and its split; ``None`` if ``order`` has no
        feasible split.
    """
    order = list(order)
    split = split_tour(ground, order, uav, ugv, keep=keep)
    if split is None:
        return None
    cost, legs = split
    d = distance_matrix(ground.scenario.points)
    near = np.argsort(d, axis=1, kind="stable")[:, 1 : neighbours + 1]
    evals = 0
    improved = True
    while improved and evals < max_evals:
        improved = False
        for size in (1, 2, 3):
            for i in range(len(order) - size + 1):
                seg = order[i : i + size]
                rest = order[:i] + order[i + size :]
                where = {p: k for k, p in enumerate(rest)}
                for q in near[seg[0]].tolist():
                    if q not in where:
                        continue
                    k = where[q]
                    for at, run in (
                        (k, seg),
                        (k + 1, seg),
                        (k, seg[::-1]),
                        (k + 1, seg[::-1]),
                    ):
                        candidate = rest[:at] + run + rest[at:]
                        evals += 1
                        trial = split_tour(
                            ground, candidate, uav, ugv, keep=keep
                        )
                        if trial is not None and trial[0] < cost - 1e-6:
                            order, (cost, legs) = candidate, trial
                            improved = True
                            break
                        if evals >= max_evals or (
                            time.perf_counter() > deadline
                        ):
                            break
                    if improved or evals >= max_evals:
                        break
                if improved or evals >= max_evals:
                    break
            if improved or evals >= max_evals:
                break
    return order, cost, legs


def leapfrog(
    ground: Ground,
    uav: UAV,
    ugv: UGV,
    *,
    time_limit: float,
    tour: TourOptions | None = None,
    options: LeapfrogOptions | None = None,
    deadline: float = math.inf,
) -> Plan | None:
    """The leapfrog mission (module docstring), or ``None`` if infeasible.

    ``time_limit`` caps each tour solver call, ``tour`` gives its solution
    limit, ``options`` the search's own parameters; ``deadline`` (a
    ``time.perf_counter`` value) caps the tour calls too (each gets at most
    the time left), and past it the Or-opt search stops.
    """
    s = ground.scenario
    if s.n_points == 0:
        return None
    tour = tour or TourOptions()
    options = options or LeapfrogOptions()
    keep = options.keep_labels
    d = distance_matrix(np.vstack([s.depot, s.points]))
    # Each of the (up to three) tour calls gets what is left of the time,
    # not the limit as it stood when the search began.
    clock = Budget(deadline - time.perf_counter())
    flown = solve_tour(
        d, time_limit=clock.cap(time_limit), solution_limit=tour.solution_limit
    )
    tours = [[k - 1 for k in flown.order[1:]]]
    reach = options.reach_fraction * uav.range
    if s.road is not None:
        for sorties in (False, True):
            tours.append(
                road_first_tour(
                    ground,
                    d,
                    clock.cap(time_limit),
                    tour.solution_limit,
                    reach,
                    sorties,
                )
            )
    best = None
    for order in (t for base in tours for t in (base, base[::-1])):
        split = split_tour(ground, order, uav, ugv, keep=keep)
        if split is not None and (best is None or split[0] < best[1]):
            best = (order, split[0])
    if best is None:
        return None
    order, _, legs = improve_tour(
        ground,
        best[0],
        uav,
        ugv,
        max_evals=options.max_evals,
        neighbours=options.neighbours,
        keep=keep,
        deadline=deadline,
    )
    return build_leapfrog(ground, order, legs, uav, ugv)
