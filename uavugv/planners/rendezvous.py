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
``free_meets`` on (the default), also a point of the UAV's straight
flight near a smoothed tour (the points themselves are meeting places
there as well).

An exact label-setting programme (:func:`~uavugv.planners.meetings.split`)
then cuts the entries into legs between two entries where the UGV can
stand, i < j: the UAV flies the UAV's points between them while the UGV
drives through its own points between them, and both meet at j; whoever is
first waits. A leg with no UAV point is a ride. The UAV recharges lazily at
the start of a leg (only what the leg lacks, the UGV standing by). Labels
are (time, fuel) pairs, so the programme's cost is exactly the mission
time of the plan :func:`build` makes.

A local search (:func:`improve`) hands on-road points between the
vehicles, moves runs of 1-3 points (Or-opt) and reverses stretches
(2-opt), judged by the split (on tours of ``granular_from`` points or
more only the moves that lengthen the giant tour by at most
``granularity`` times its mean edge, :mod:`uavugv.planners.moves`), from
a queue of points (each change queues
the points next to it) until the queue is empty; then
rounds of ruin and recreate (remove a few neighbouring points, put each
back where the split finds it cheapest, on the vehicle it finds cheapest,
and descend again) keep the shorter mission, for a fixed number of
evaluations (a count and a seeded random draw, so plans are
deterministic; the time budget only caps it). It runs from the seeds of
:mod:`uavugv.planners.seeds` (the shortest start, the shortest flown
tour and on a road the road-first tours; with ``every_start``, every
start),
each on a budget of its own (``restarts`` times, each with its own random
draw), and the shortest result stands. Last, :func:`polish`
moves the meeting places the legs use (a pattern search on the split:
the rule that placed them weighs only the UAV's detour).
"""

from __future__ import annotations

import math
import random
import time
from collections import deque
from itertools import pairwise

import numpy as np

from ..model.geometry import points_at
from ..model.mission import Plan
from ..model.records import RendezvousDetails
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .meetings import (
    MEET,
    UAV_POINT,
    UGV_POINT,
    Context,
    Entries,
    Solution,
    evaluate,
)
from .moves import moves_at, tour_length
from .options import LeapfrogOptions, RendezvousOptions, TourOptions
from .processes import in_processes, process_count, wall_clock
from .seeds import seeds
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


def improve(
    ctx: Context, sol: Solution, found, *, deadline: float, seed: int = 0
):
    """Local search, then ruin and recreate, within one budget:
    ``options.max_evals`` evaluations, and ``options.max_work`` legs
    weighed by the split (``Context.work``), whichever runs out first;
    never past ``deadline``, a ``time.perf_counter`` value, as a cap.

    The local search (``_Search.descend``) takes first improvements
    among the moves (:func:`~uavugv.planners.moves.moves_at`; on tours of
    ``options.granular_from`` points or more only those that lengthen the
    tour by at most ``options.granularity`` times its mean edge) of the
    points in a queue (at first the whole tour),
    requeueing the points next to each change, until the queue is empty
    (so every point was looked at, and again after a change next to it; a
    further sweep of the whole tour measured worse, the budget being
    better spent on the rounds). Each
    round of the second phase then removes a point and its nearest
    neighbours from the best solution, puts each back where the split
    says it costs least (``_Search.recreate``), descends again from
    the points it touched, and keeps the result if it is shorter. The
    rounds draw from a ``random.Random(seed)``, so a seed and a budget
    give one plan. A move tried again from the same solution is answered
    from memory (``_Search._improves``), its evaluation and work still
    counted, so the plan is the one the budget gives, only sooner.
    """
    search = _Search(ctx, deadline)
    sol, found = search.descend(sol, found, sol.order)
    rng = random.Random(seed)
    while search.left():
        trial = search.recreate(sol, found, rng)
        if trial is None:
            continue
        cand, cand_found, touched = trial
        cand, cand_found = search.descend(cand, cand_found, touched)
        if cand_found[0] < found[0] - 1e-6:
            sol, found = cand, cand_found
    return sol, found


class _Search:
    """The moves and the evaluation budget that :func:`improve` shares
    between its two phases."""

    def __init__(self, ctx: Context, deadline: float) -> None:
        opts = ctx.options
        self.ctx, self.deadline = ctx, deadline
        # Both budgets run on the context's counts (a memory answer
        # counted as the split it stands for).
        self.evals_until = ctx.evaluations + opts.max_evals
        self.work_until = ctx.work + opts.max_work
        #: Moves found no shorter, by (move, solution): the work each cost.
        self.rejected: dict[tuple[Solution, Solution], int] = {}
        d = ctx.flown[1:, 1:]
        ranked = np.argsort(d, axis=1, kind="stable")
        self.near = ranked[:, 1 : opts.neighbours + 1].tolist()
        # Ruins take up to this many of a point's neighbours.
        self.ruin = ranked[:, 1 : 2 * opts.neighbours + 1].tolist()
        # The granular filter, on tours of granular_from points or more.
        n = len(ctx.can_drive)
        use = opts.granularity > 0 and n >= opts.granular_from
        self.granularity = opts.granularity if use else 0.0

    def left(self) -> bool:
        """Whether evaluations and time remain."""
        return (
            self.ctx.evaluations < self.evals_until
            and self.ctx.work < self.work_until
            and time.perf_counter() <= self.deadline
        )

    def _evaluate(self, cand: Solution, base):
        """The cost of a candidate (legs and labels may be missing:
        ``split`` with ``full`` off), counted against the budget."""
        self.ctx.evaluations += 1
        return evaluate(self.ctx, cand, base, full=False)

    def _improves(self, cand: Solution, sol: Solution, found):
        """``cand``'s cost if it is shorter than ``sol`` (whose result is
        ``found``), else ``None``; counted against the budget.

        A rejected move is remembered with the work it cost: the cost of a
        candidate against a base is a function of the two solutions alone
        (the base's labels are a function of its entries), so when the
        search comes back to the same solution and tries the same move
        (on small tours, most of the moves it tries), the answer and the
        work are known without running the split again, and the budget
        runs down exactly as if it had run: the same plan, sooner.
        """
        key = (cand, sol)
        work = self.rejected.get(key) if _REMEMBER else None
        if work is not None:
            self.ctx.evaluations += 1
            self.ctx.work += work
            return None
        before = self.ctx.work
        trial = self._evaluate(cand, found)
        if trial is not None and trial[0] < found[0] - 1e-6:
            return trial
        if _REMEMBER:
            if len(self.rejected) >= _REMEMBER:
                self.rejected.clear()
            self.rejected[key] = self.ctx.work - before
        return None

    def _complete(self, cand: Solution, found, base):
        """``found`` with its legs and labels: the split again, reusing
        ``base``, if the shortcut left them out."""
        if found[3] is not None:
            return found
        return evaluate(self.ctx, cand, base)

    def descend(self, sol: Solution, found, queue):
        """First improvements from the points of ``queue`` until none is
        left (each change queues its point again and the two points on
        either side of it in the new tour)."""
        waiting = deque(dict.fromkeys(queue))
        queued = set(waiting)
        can_drive = self.ctx.can_drive
        while waiting and self.left():
            p = waiting.popleft()
            queued.discard(p)
            i = sol.order.index(p)
            flown, limit = self.granular_limit(sol)
            moves = moves_at(sol, i, self.near, can_drive, flown, limit)
            for cand in moves:
                trial = self._improves(cand, sol, found)
                if trial is not None:
                    sol, found = cand, self._complete(cand, trial, found)
                    k = sol.order.index(p)
                    around = sol.order[max(0, k - 2) : k + 3]
                    for q in (p, *around):
                        if q not in queued:
                            waiting.append(q)
                            queued.add(q)
                    break
                if not self.left():
                    break
        return sol, found

    def granular_limit(self, sol: Solution):
        """(flown, limit) for :func:`~uavugv.planners.moves.moves_at`:
        the granular filter's bound on a move's lengthening, m, the
        ``granularity`` times the mean edge of ``sol``'s tour; none (an
        infinite limit) with the filter off."""
        if not self.granularity:
            return None, math.inf
        flown = self.ctx.flown
        mean_edge = tour_length(flown, sol.order) / (len(sol.order) + 1)
        return flown, self.granularity * mean_edge

    def _spots(self, p, where, wide=False):
        """Tour positions next to ``p``'s near points (``where`` maps a
        point to its position); with ``wide``, the wider ring of ruins,
        and the tour's end if none of those is in the tour either."""
        ring = self.ruin[p] if wide else self.near[p]
        spots = {
            where[q] + side for q in ring if q in where for side in (0, 1)
        }
        if wide and not spots:
            spots = {len(where)}
        return sorted(spots)

    def recreate(self, sol: Solution, found, rng: random.Random):
        """Remove a random point and 2-7 of its nearest neighbours, and
        put each back (in random order) at the place and with the vehicle
        that the split finds shortest: (solution, found, touched points),
        or ``None`` if some point found no feasible place."""
        centre = rng.randrange(len(sol.order))
        size = rng.randint(2, 7)
        removed = [centre, *self.ruin[centre][:size]]
        rng.shuffle(removed)
        out = set(removed)
        order = [p for p in sol.order if p not in out]
        driven = sol.driven - out
        can_drive = self.ctx.can_drive
        base = found
        for p in removed:
            where = {q: k for k, q in enumerate(order)}
            # Next to its nearest points still in the tour (or, all of
            # those removed, next to the nearest of a wider ring).
            spots = self._spots(p, where) or self._spots(p, where, wide=True)
            best = None
            for at in spots:
                for drive in (False, True) if can_drive[p] else (False,):
                    cand = Solution(
                        (*order[:at], p, *order[at:]),
                        driven | {p} if drive else driven,
                    )
                    trial = self._evaluate(cand, base)
                    if trial is not None and (
                        best is None or trial[0] < best[1][0] - 1e-6
                    ):
                        best = (cand, trial)
                    if not self.left():
                        return None
            if best is None:
                return None
            sol, base = best[0], self._complete(*best, base)
            order, driven = list(sol.order), sol.driven
        return sol, base, removed


#: Rejected moves the search remembers at most, then it forgets them all
#: and starts again: never more than the evaluations (``max_evals``, 30000
#: by default: some 100 MB on a 100-point tour), a cap for larger budgets;
#: 0 remembers none.
_REMEMBER = 200_000

#: Steps of the polish of the meeting places in free terrain, m, largest
#: first, and the directions tried at each (evenly spaced); on a road, the
#: nearest road nodes tried instead.
POLISH_STEPS = (2000.0, 1000.0, 500.0, 250.0, 100.0)
POLISH_DIRECTIONS = 8
POLISH_NODES = 12


def polish(ctx: Context, found, *, max_evals: int, deadline: float):
    """Move the meeting places the legs start and end at, where the split
    leaves them (``found`` is its full result): a pattern search on the
    exact split.

    The search places meetings by a rule (in free terrain on the UAV's
    way near a smoothed tour, on a road at the node of least detour for
    the gap, :meth:`~uavugv.planners.meetings.Context.entries`), which
    weighs the UAV's detour, not the UGV's drive or the fuel. Here each
    place a leg meets at moves, in free terrain by each of
    ``POLISH_STEPS`` in ``POLISH_DIRECTIONS`` directions (a step at a
    time, largest first), on a road to each of its ``POLISH_NODES``
    nearest nodes; a move is kept when the split's mission is shorter,
    sweep after sweep until none is. ``max_evals`` splits at most (a
    count, so the result is deterministic; ``deadline``, a
    ``time.perf_counter`` value, caps it). Returns ``found`` with the
    moved entries.
    """
    cost, e, legs, fronts = found
    if ctx.free:
        angles = 2 * np.pi * np.arange(POLISH_DIRECTIONS) / POLISH_DIRECTIONS
        unit = np.column_stack([np.cos(angles), np.sin(angles)])
        rounds = [unit * step for step in POLISH_STEPS]
    else:
        sites = ctx.ground.sites
        rounds = [None]
    last = len(e.kind) - 1
    evals = 0

    def left() -> bool:
        return evals < max_evals and time.perf_counter() <= deadline

    def moves(k, shifts):
        if shifts is not None:
            return [(e.xy_array[k] + d, e.site[k]) for d in shifts]
        near = np.argsort(np.hypot(*(sites - e.xy_array[k]).T), kind="stable")
        return [
            (sites[q], int(q))
            for q in near[: POLISH_NODES + 1]
            if q != e.site[k]
        ]

    for shifts in rounds:
        moved = True
        while moved and left():
            moved = False
            for k in sorted({k for leg in legs for k in leg[:2]}):
                if e.kind[k] != MEET or k in (0, last):
                    continue
                for xy_k, site_k in moves(k, shifts):
                    if not left():
                        break
                    xy, site = e.xy_array.copy(), e.site_array.copy()
                    xy[k], site[k] = xy_k, site_k
                    cand = Entries(xy, site, e.kind_array, e.point_array)
                    evals += 1
                    trial = ctx.splitter(ctx, cand, (e, fronts), full=False)
                    if trial is None or trial[0] >= cost - 1e-6:
                        continue
                    cost, legs, fronts = ctx.splitter(ctx, cand, (e, fronts))
                    e, moved = cand, True
                    break
    return cost, e, legs, fronts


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
    workers: int = 1,
) -> Plan | None:
    """The meet-anywhere mission (module docstring), or ``None``.

    ``time_limit`` caps the whole search (each tour solver call and the
    local search); ``tour`` gives the tour solver's solution limit;
    ``warm`` holds giant tours to start from as well (the leapfrog
    planner's, so that this search starts where that one ended);
    ``leapfrog`` the leapfrog options its road-first starts share.
    ``workers`` processes search from the seeds at once (0: one per core;
    :func:`~uavugv.planners.processes.process_count`): each search's
    budget is a count, so the plan is the one a single process finds as
    long as the time limit does not bind.
    """
    if scenario.n_points == 0:
        return None
    start = time.perf_counter()
    tour = tour or TourOptions()
    options = options or RendezvousOptions()
    ctx = Context(scenario, uav, ugv, options)
    deadline = start + time_limit
    fraction = (leapfrog or LeapfrogOptions()).reach_fraction
    found_seeds = seeds(
        ctx, warm, tour, time_limit, fraction, options.every_start
    )
    runs = [
        (seed, draw)
        for seed in found_seeds
        for draw in range(options.restarts)
    ]
    processes = process_count(workers, len(runs))
    if processes > 1:
        until = wall_clock(deadline)
        job = (scenario, uav, ugv, options, until)
        tasks = [(sol, draw, *job) for (sol, _), draw in runs]
        ended = in_processes(_search_job, tasks, processes)
    else:
        ended = []
        for (sol, found), draw in runs:
            if ended and time.perf_counter() > deadline:
                break
            ended.append(_search(ctx, sol, found, draw, deadline))
    best = None
    for sol, found in ended:
        if best is None or found[0] < best[1][0] - 1e-6:
            best = (sol, found)
    if best is None:
        return None
    sol, found = best
    return build(ctx, sol, found[1], found[2])


def _search(ctx: Context, sol: Solution, found, draw: int, deadline: float):
    """One search from a seed: :func:`improve` with random draw ``draw``,
    then :func:`polish`; returns the solution and its split."""
    sol, found = improve(ctx, sol, found, deadline=deadline, seed=draw)
    found = polish(
        ctx, found, max_evals=ctx.options.polish_evals, deadline=deadline
    )
    return sol, found


def _search_job(sol, draw, scenario, uav, ugv, options, until):
    """One search from a seed in a process of its own, due by ``until``
    (a ``time.time`` value): the context built again and the seed's split
    found again (the same, a split being deterministic); the split's
    fronts are left out of the result, :func:`build` not needing them."""
    ctx = Context(scenario, uav, ugv, options)
    deadline = time.perf_counter() + max(until - time.time(), 0.0)
    sol, (cost, e, legs, _fronts) = _search(
        ctx, sol, evaluate(ctx, sol), draw, deadline
    )
    return sol, (cost, e, legs, None)
