"""Meet anywhere: the UAV lands wherever the UGV can stand, and the UGV
keeps working while the UAV is away.

The leapfrog planner (:mod:`uavugv.planners.leapfrog`) meets only at task
points and lets a flight span one UGV move. Here a solution is a giant
tour through every point plus the set of points the UGV visits itself (on
its road; in free terrain anywhere). The tour is read as a sequence of
*entries*: the points, and between two consecutive points of which at
least one is the UAV's a *virtual rendezvous*, the UGV site (any road
node of the road network split every ``split_spacing`` metres, or any
point in free terrain) where landing costs the UAV the least detour.

An exact label-setting programme (:func:`split`) then cuts the entries
into legs between two rendezvous i < j (entries with a UGV site): the
UAV flies the UAV's points between them while the UGV drives through its
own points between them, and both meet at j; whoever is first waits. A leg
with no UAV point is a ride. The UAV recharges lazily at the start of a
leg (only what the leg lacks, the UGV standing by). Labels are (time,
fuel) pairs, so the programme's cost is exactly the mission time of the
plan :func:`build` makes.

A local search (:func:`improve`) moves runs of 1-3 points (Or-opt) and
hands on-road points between the vehicles, judged by the split, for a
fixed number of evaluations (a count, so plans are deterministic).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from ..model.geometry import distance_matrix, points_at
from ..model.ground import Ground
from ..model.mission import Plan
from ..model.records import RendezvousDetails
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from ..solvers.tour import solve_tour
from .leapfrog import road_first_tour
from .options import RendezvousOptions, TourOptions
from .timeline import MissionBuilder

#: Entry kinds: a point the UAV flies over, a point the UGV drives to, a
#: place where they may only meet.
UAV_POINT, UGV_POINT, MEET = 0, 1, 2
#: Energy margin kept when checking that a flight fits, J (rounding).
_MARGIN = 1e-6


@dataclass(frozen=True)
class Solution:
    """A giant tour and the points the UGV visits itself.

    Attributes
    ----------
    order
        Every point id once, in visiting order.
    driven
        Points the UGV visits (each on its road, or anywhere in free
        terrain); the UAV flies over the others.
    """

    order: tuple[int, ...]
    driven: frozenset[int]


@dataclass(frozen=True)
class _Entries:
    """A solution as the split reads it: ``xy``, ``site`` (-1 where the
    UGV cannot stand), ``kind`` and ``point`` (-1 for the depot and
    meeting places) of each entry, the depot first and last."""

    xy: list[tuple[float, float]]
    site: list[int]
    kind: list[int]
    point: list[int]


class Context:
    """What the split needs of a scenario, computed once.

    Parameters
    ----------
    scenario
        The scenario; on a road network its road is split every
        ``options.split_spacing`` metres (longer edges into equal pieces)
        so that the UGV can stand between the scenario's nodes.
    uav, ugv, options
        The vehicles and the search's parameters.
    """

    def __init__(
        self,
        scenario: Scenario,
        uav: UAV,
        ugv: UGV,
        options: RendezvousOptions,
    ) -> None:
        if scenario.road is not None:
            scenario = scenario.replace(
                road=scenario.road.split(_spacing(scenario, options))
            )
        self.scenario = scenario
        self.ground = Ground.of(scenario)
        self.uav, self.ugv, self.options = uav, ugv, options
        self.road = self.ground.distances.tolist()
        xy = np.vstack([scenario.depot, scenario.points])
        # Row 0 the depot, row p + 1 point p: distances to every site.
        self.to_sites = distance_matrix(xy, self.ground.sites)
        self.flown = distance_matrix(xy)
        self.can_drive = self.ground.point_sites >= 0

    def entries(self, sol: Solution) -> _Entries:
        """The entries of ``sol``, with the best meeting place in every
        gap next to a UAV point."""
        g = self.ground
        xy = [tuple(self.scenario.depot)]
        site, kind, point = [0], [MEET], [-1]
        rows = [0, *(p + 1 for p in sol.order), 0]
        kinds = [
            MEET,
            *(UGV_POINT if p in sol.driven else UAV_POINT for p in sol.order),
            MEET,
        ]
        sites = [0, *(int(g.point_sites[p]) for p in sol.order), 0]
        detour = self.to_sites[rows[:-1]] + self.to_sites[rows[1:]]
        best = np.argmin(detour, axis=1).tolist()
        for k in range(1, len(rows)):
            if UAV_POINT in (kinds[k - 1], kinds[k]):
                s = best[k - 1]
                if s not in (sites[k - 1], sites[k]):
                    xy.append(tuple(map(float, g.sites[s])))
                    site.append(s)
                    kind.append(MEET)
                    point.append(-1)
            if k < len(rows) - 1:
                p = sol.order[k - 1]
                xy.append(tuple(map(float, self.scenario.points[p])))
                site.append(sites[k])
                kind.append(kinds[k])
                point.append(p)
        xy.append(tuple(self.scenario.depot))
        site.append(0)
        kind.append(MEET)
        point.append(-1)
        return _Entries(xy, site, kind, point)


def _spacing(scenario: Scenario, options: RendezvousOptions) -> float:
    """The split spacing, widened so the split road has at most
    ``options.max_sites`` nodes (shortest paths are all-pairs)."""
    road = scenario.road
    room = max(1, options.max_sites - len(road.nodes))
    return max(options.split_spacing, road.length / room)


def _chains(e: _Entries, kind: int, hop):
    """Prefix lengths along the entries of ``kind``: (cum, next, prev),
    where cum[k] is the length from the first such entry to entry k (for
    entries of that kind), next[k] the first such entry at or after k
    (len if none) and prev[k] the last at or before k (-1 if none)."""
    n = len(e.kind)
    cum = [0.0] * n
    nxt, prv = [n] * (n + 1), [-1] * n
    last, total = -1, 0.0
    for k in range(n):
        if e.kind[k] == kind:
            if last >= 0:
                total += hop(last, k)
            cum[k], last = total, k
        prv[k] = last
    for k in range(n - 1, -1, -1):
        nxt[k] = k if e.kind[k] == kind else nxt[k + 1]
    return cum, nxt, prv


def _prune(labels, uav: UAV, keep: int):
    """Non-dominated (time, fuel, ...) labels, fastest first (see
    :func:`uavugv.planners.leapfrog.split_tour`)."""
    rate = uav.recharge.model == "rate"
    out = []
    for lab in sorted(labels, key=lambda x: (x[0], -x[1])):
        t, fuel = lab[0], lab[1]
        if any(
            f1 >= fuel - 1e-9
            or (rate and t1 + (fuel - f1) / uav.recharge.power <= t + 1e-9)
            for t1, f1, *_ in out
        ):
            continue
        out.append(lab)
        if len(out) >= keep:
            break
    return out


def split(ctx: Context, e: _Entries):
    """The fastest cut of the entries into legs (module docstring).

    Returns
    -------
    (cost, legs) or None
        The mission time, s, and the legs as (i, j) entry positions;
        ``None`` if no cut is feasible.
    """
    uav, ugv, road = ctx.uav, ctx.ugv, ctx.road
    xy, site, n = e.xy, e.site, len(e.xy)

    def flown(a, b):
        return math.hypot(xy[b][0] - xy[a][0], xy[b][1] - xy[a][1])

    cum_a, next_a, prev_a = _chains(e, UAV_POINT, flown)
    cum_g, next_g, prev_g = _chains(
        e, UGV_POINT, lambda a, b: road[site[a]][site[b]]
    )
    reach = (uav.usable_energy - _MARGIN) / uav.power * uav.speed
    cap = uav.usable_energy - _MARGIN
    rate = uav.recharge.model == "rate"
    window = ctx.options.window
    rendezvous = [k for k in range(n) if site[k] >= 0]
    front = {0: [(0.0, uav.capacity, None, None)]}
    for jj in range(1, len(rendezvous)):
        j = rendezvous[jj]
        labels = []
        for ii in range(jj - 1, -1, -1):
            i = rendezvous[ii]
            if j - i > window:
                break
            fa, la = next_a[i + 1], prev_a[j - 1]
            has_a = fa < j
            if has_a:
                chain = cum_a[la] - cum_a[fa]
                if chain > reach:
                    break
            if i not in front:
                continue
            fg, lg = next_g[i + 1], prev_g[j - 1]
            has_g = fg < j
            if not has_a:
                if has_g:  # a ride through UGV points: legs between them
                    continue
                drive = road[site[i]][site[j]] / ugv.speed
                labels += [
                    (t + drive, f, i, lab)
                    for lab in front[i]
                    for t, f in [lab[:2]]
                ]
                continue
            fly = (flown(i, fa) + chain + flown(la, j)) / uav.speed
            need = uav.power * fly
            if need > cap:
                continue
            if has_g:
                d = road[site[i]][site[fg]] + cum_g[lg] - cum_g[fg]
                d += road[site[lg]][site[j]]
            else:
                d = road[site[i]][site[j]]
            busy = max(d / ugv.speed, fly)
            for lab in front[i]:
                t, fuel = lab[0], lab[1]
                short = need - (fuel - uav.reserve)
                charge, full = 0.0, fuel
                if short > 0:
                    charge = uav.recharge.duration(short)
                    full = fuel + short if rate else uav.capacity
                labels.append((t + charge + busy, full - need, i, lab))
        if labels:
            front[j] = _prune(labels, uav, ctx.options.keep_labels)
    if n - 1 not in front:
        return None
    best = front[n - 1][0]
    legs = []
    j, lab = n - 1, best
    while lab[3] is not None:
        legs.append((lab[2], j))
        j, lab = lab[2], lab[3]
    return best[0], legs[::-1]


def evaluate(ctx: Context, sol: Solution):
    """(cost, entries, legs) of a solution, or ``None`` if infeasible."""
    e = ctx.entries(sol)
    found = split(ctx, e)
    if found is None:
        return None
    return found[0], e, found[1]


def build(ctx: Context, sol: Solution, e: _Entries, legs) -> Plan:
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
        way = [e.site[i]]
        way += [e.site[k] for k in inside if e.kind[k] == UGV_POINT]
        way.append(e.site[j])

        def drive(way=way):
            for a, c in pairwise(way):
                if a != c:
                    b.ugv_drive(*g.drive(a, c))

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
    """First-improvement local search over :func:`_moves_at`, scanning
    the tour's positions in turn, until a whole pass finds nothing or
    ``options.max_evals`` evaluations are spent (never past ``deadline``,
    a ``time.perf_counter`` value, as a cap)."""
    opts = ctx.options
    n = len(sol.order)
    d = ctx.flown[1:, 1:]
    near = np.argsort(d, axis=1, kind="stable")[:, 1 : opts.neighbours + 1]
    near = near.tolist()
    evals, pos, idle = 0, 0, 0
    while idle < n and evals < opts.max_evals:
        improved = False
        for cand in _moves_at(sol, pos % n, near, ctx.can_drive):
            evals += 1
            trial = evaluate(ctx, cand)
            if trial is not None and trial[0] < found[0] - 1e-6:
                sol, found, improved = cand, trial, True
                break
            if evals >= opts.max_evals or time.perf_counter() > deadline:
                return sol, found
        idle = 0 if improved else idle + 1
        pos += 1
    return sol, found


def starts(ctx: Context, tour: TourOptions, time_limit: float):
    """Initial solutions: the shortest flown tour with the UAV flying
    everything and with the UGV on its own points, and on a road the UGV's
    road tour with the UAV's points inserted (as in leapfrog); each in
    both directions."""
    s, g = ctx.scenario, ctx.ground
    flown = solve_tour(
        ctx.flown, time_limit=time_limit, solution_limit=tour.solution_limit
    )
    on_road = frozenset(int(p) for p in np.flatnonzero(ctx.can_drive))
    tours = [([k - 1 for k in flown.order[1:]], frozenset())]
    if s.road is not None:
        tours.append((tours[0][0], on_road))
        reach = 0.95 * ctx.uav.range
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
) -> Plan | None:
    """The meet-anywhere mission (module docstring), or ``None``.

    ``time_limit`` caps the whole search (each tour solver call and the
    local search); ``tour`` gives the tour solver's solution limit.
    """
    if scenario.n_points == 0:
        return None
    start = time.perf_counter()
    tour = tour or TourOptions()
    options = options or RendezvousOptions()
    ctx = Context(scenario, uav, ugv, options)
    best = None
    for sol in starts(ctx, tour, time_limit):
        found = evaluate(ctx, sol)
        if found is not None and (best is None or found[0] < best[1][0]):
            best = (sol, found)
    if best is None:
        return None
    sol, found = improve(ctx, *best, deadline=start + time_limit)
    return build(ctx, sol, found[1], found[2])
