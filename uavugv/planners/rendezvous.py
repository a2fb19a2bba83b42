"""Meet anywhere: the UAV lands wherever the UGV can stand, and the UGV
keeps working while the UAV is away.

The leapfrog planner (:mod:`uavugv.planners.leapfrog`) meets only at task
points and lets a flight span one UGV move. Here a solution is a giant
tour through every point plus the set of points the UGV visits itself (on
its road; in free terrain anywhere). The tour is read as a sequence of
*entries* (:mod:`uavugv.planners.meetings`): the points, and between two
consecutive points of which at least one is the UAV's a *meeting place*:
on a road, the node of the road split every ``split_spacing`` metres where
landing costs the UAV the least detour; in free terrain, with
``free_meets`` on, a point of the UAV's straight flight near a smoothed
tour (off by default, the points themselves being meeting places there).

An exact label-setting programme (:func:`~uavugv.planners.meetings.split`)
then cuts the entries into legs between two entries where the UGV can
stand, i < j: the UAV flies the UAV's points between them while the UGV
drives through its own points between them, and both meet at j; whoever is
first waits. A leg with no UAV point is a ride. The UAV recharges lazily at
the start of a leg (only what the leg lacks, the UGV standing by). Labels
are (time, fuel) pairs, so the programme's cost is exactly the mission
time of the plan :func:`build` makes.

A first-improvement local search (:func:`improve`) hands on-road points
between the vehicles, moves runs of 1-3 points (Or-opt) and reverses
stretches (2-opt), judged by the split, for a fixed number of evaluations
(a count, so plans are deterministic; the time budget only caps it). It
starts from the best of leapfrog's tour (when given), the shortest flown
tour and, on roads, the UGV's road tour with the UAV's points inserted.
"""

from __future__ import annotations

import time
from itertools import pairwise

import numpy as np

from ..model.geometry import points_at
from ..model.mission import Plan
from ..model.records import RendezvousDetails
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from ..solvers.tour import solve_tour
from .leapfrog import road_first_tour
from .meetings import (
    UAV_POINT,
    UGV_POINT,
    Context,
    Entries,
    Solution,
    evaluate,
)
from .options import LeapfrogOptions, RendezvousOptions, TourOptions
from .timeline import MissionBuilder


def build(ctx: Context, sol: Solution, e: Entries, legs) -> Plan:
    """The timeline of a split solution, with lazy recharges."""
    s, g = ctx.scenario, ctx.ground
    b = MissionBuilder(s.depot, ctx.uav, ctx.ugv)
    at_depot = points_at(s.points, s.depot)
    if at_depot:
        b.ugv_visit_here(at_depot)
    meets, flights = [], 0
    for i, j in legs:
        inside = range(i + 1, j)
        flown = [k for k in inside if e.kind[k] == UAV_POINT]
        way = [i, *(k for k in inside if e.kind[k] == UGV_POINT), j]

        def drive(way=way):
            for a, c in pairwise(way):
                if ctx.free:  # straight, visiting the point driven to
                    seen = [e.point[c]] if e.point[c] >= 0 else []
                    if e.xy[a] != e.xy[c]:
                        b.ugv_drive([e.xy[a], e.xy[c]], seen)
                    elif seen:
                        b.ugv_visit_here(seen)
                elif e.site[a] != e.site[c]:
                    b.ugv_drive(*g.drive(e.site[a], e.site[c]))

        if not flown:
            t0 = b.ugv_time
            drive()
            if b.ugv_time > t0:
                b.uav_ride(t0, b.ugv_time)
            continue
        route = [e.xy[i], *(e.xy[k] for k in flown), e.xy[j]]
        b.fly_while_driving(route, [e.point[k] for k in flown], drive)
        flights += 1
        if j != len(e.xy) - 1:
            meets.append(e.xy[j])
    details = RendezvousDetails(
        stops=tuple(meets),
        order=tuple(int(p) for p in sol.order),
        driven=tuple(sorted(int(p) for p in sol.driven)),
        flights_planned=flights,
    )
    return b.to_plan(s, "rendezvous", details)


def _moves_at(sol: Solution, i: int, near, can_drive):
    """Neighbours that change the tour at position ``i``: hand its point
    to the other vehicle, move a run of 1-3 points starting there next to
    a near point (either way round), or reverse the stretch between it
    and a near point (2-opt)."""
    order = list(sol.order)
    p = order[i]
    if can_drive[p]:
        yield Solution(sol.order, sol.driven ^ {p})
    for size in (1, 2, 3):
        if i + size > len(order):
            break
        seg = order[i : i + size]
        rest = order[:i] + order[i + size :]
        where = {q: k for k, q in enumerate(rest)}
        for q in near[seg[0]]:
            k = where.get(q)
            if k is None:
                continue
            runs = (seg, seg[::-1]) if size > 1 else (seg,)
            for at in (k, k + 1):
                for run in runs:
                    yield Solution(
                        tuple(rest[:at] + run + rest[at:]), sol.driven
                    )
    where = {q: k for k, q in enumerate(order)}
    for q in near[p]:
        k = where[q]
        a, b = sorted((i, k))
        if b - a > 1:
            yield Solution(
                tuple(
                    order[: a + 1]
                    + order[a + 1 : b + 1][::-1]
                    + order[b + 1 :]
                ),
                sol.driven,
            )


def improve(ctx: Context, sol: Solution, found, *, deadline: float):
    """First-improvement local search over ``_moves_at``, scanning
    the tour's positions in turn, until a whole pass finds nothing or the
    evaluations are spent: ``options.max_evals``, fewer on big scenarios
    (``options.max_work`` over the number of entries); never past
    ``deadline``, a ``time.perf_counter`` value, as a cap."""
    opts = ctx.options
    n = len(sol.order)
    d = ctx.flown[1:, 1:]
    near = np.argsort(d, axis=1, kind="stable")[:, 1 : opts.neighbours + 1]
    near = near.tolist()
    size = len(found[1].xy)
    budget = min(opts.max_evals, max(1, opts.max_work // size))
    evals, pos, idle = 0, 0, 0
    while idle < n and evals < budget:
        improved = False
        for cand in _moves_at(sol, pos % n, near, ctx.can_drive):
            evals += 1
            trial = evaluate(ctx, cand, found)
            if trial is not None and trial[0] < found[0] - 1e-6:
                sol, found, improved = cand, trial, True
                break
            if evals >= budget or time.perf_counter() > deadline:
                return sol, found
        idle = 0 if improved else idle + 1
        pos += 1
    return sol, found


def starts(
    ctx: Context,
    tour: TourOptions,
    time_limit: float,
    reach_fraction: float = LeapfrogOptions.reach_fraction,
):
    """Initial solutions: the shortest flown tour with the UAV flying
    everything and with the UGV on its own points, and on a road the UGV's
    road tour with the UAV's points inserted (as in leapfrog, within
    ``reach_fraction`` of the UAV's range); each in both directions."""
    s, g = ctx.scenario, ctx.ground
    flown = solve_tour(
        ctx.flown, time_limit=time_limit, solution_limit=tour.solution_limit
    )
    on_road = frozenset(int(p) for p in np.flatnonzero(ctx.can_drive))
    tours = [([k - 1 for k in flown.order[1:]], frozenset())]
    if s.road is not None:
        tours.append((tours[0][0], on_road))
        reach = reach_fraction * ctx.uav.range
        for sorties in (False, True):
            order = road_first_tour(
                g, ctx.flown, time_limit, tour.solution_limit, reach, sorties
            )
            tours.append((order, on_road))
    for order, driven in tours:
        for way in (order, order[::-1]):
            # A point the road-first tour repeats (a round trip) once.
            seen = list(dict.fromkeys(way))
            yield Solution(tuple(seen), driven)


def rendezvous(
    scenario: Scenario,
    uav: UAV,
    ugv: UGV,
    *,
    time_limit: float,
    tour: TourOptions | None = None,
    options: RendezvousOptions | None = None,
    warm: tuple[tuple[int, ...], ...] = (),
    leapfrog: LeapfrogOptions | None = None,
) -> Plan | None:
    """The meet-anywhere mission (module docstring), or ``None``.

    ``time_limit`` caps the whole search (each tour solver call and the
    local search); ``tour`` gives the tour solver's solution limit;
    ``warm`` holds giant tours to start from as well (the leapfrog
    planner's, so that this search starts where that one ended);
    ``leapfrog`` the leapfrog options its road-first starts share.
    """
    if scenario.n_points == 0:
        return None
    start = time.perf_counter()
    tour = tour or TourOptions()
    options = options or RendezvousOptions()
    ctx = Context(scenario, uav, ugv, options)
    best = None
    warm_starts = (Solution(tuple(o), frozenset()) for o in warm)
    fraction = (leapfrog or LeapfrogOptions()).reach_fraction
    found_starts = starts(ctx, tour, time_limit, fraction)
    for sol in (*warm_starts, *found_starts):
        found = evaluate(ctx, sol)
        if found is not None and (best is None or found[0] < best[1][0]):
            best = (sol, found)
    if best is None:
        return None
    sol, found = improve(ctx, *best, deadline=start + time_limit)
    return build(ctx, sol, found[1], found[2])
