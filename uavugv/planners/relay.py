"""Two UAVs on one UGV in relay: one flies while the other charges.

The meet-anywhere search (:mod:`uavugv.planners.rendezvous`) cuts a giant
tour into legs between rendezvous, one UAV flying each leg while the UGV
drives it. With one UAV the UGV, at each rendezvous, first waits for the
UAV to land and then stands while it charges for the next leg. Two UAVs
take the legs in turn instead:

- at rendezvous ``i`` the UGV arrives (time ``a``); the UAV on board (the
  *rider*) charges at once, by only what the next leg's flight lacks, and
  takes off (time ``s``), while the other UAV may still be flying the
  previous leg towards ``i``;
- the UGV leaves once that UAV has landed (at ``l``) and the rider has
  taken off: at ``max(s, l)``; the UAV that landed rides on and is the
  next leg's rider;
- with two chargers the landed UAV charges too while the UGV stands;
  with one, the charger is the rider's until it takes off, and the UGV
  leaves as soon as the landed UAV is on board;
- a leg with no UAV point is a ride for both; after it, either UAV may
  fly next.

So each stand costs the UGV ``max(charge, wait for the landing)`` where
one UAV costs it the sum of the two: the charge overlaps the other UAV's
flight. The label-setting programme (:func:`relay_split`) is the one-UAV
split's (:func:`~uavugv.planners.meetings.split`) with labels ``(a, l,
f_landed, f_rider)``: the UGV's arrival, the flying UAV's landing (never
before ``a``) and both fuels, one dominating another when no later in
either time and holding no less of either fuel. Every step adds times,
takes maxima and charges from a time on, which commute with a shift in
time, so the one-UAV split's reuse of an earlier split (and its early
stop, :mod:`uavugv.planners.reuse`) holds here too. The cost is exactly
the mission time of the timelines :func:`build_relay` writes. With one
charger every step is monotone (earlier in, earlier out; more fuel in,
no less out), so dominance loses nothing and the programme is exact over
its cuts (tested against every cut of tiny tours); with two, the landed
UAV's charge grows with the UGV's stand, so a dominated label may end
with more fuel, and the programme is a heuristic there.

Both UAVs must be alike (one range and one charge): a fleet of unlike UAVs
is not flown in relay.
"""

from __future__ import annotations

import math
import time
from itertools import pairwise

from ..model.geometry import points_at
from ..model.mission import Plan
from ..model.records import RendezvousDetails, SplitDetails, TeamRecord
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .leapfrog import FLIGHT_MARGIN
from .meetings import (
    UAV_POINT,
    UGV_POINT,
    Context,
    Entries,
    Solution,
    _chains,
    _distances,
)
from .options import LeapfrogOptions, RendezvousOptions, TourOptions
from .reuse import reuse, settled
from .sectors import Team, to_fleet_ids
from .squad import UavTrack, UgvTrack

#: Labels kept per rendezvous, as a multiple of the one-UAV split's
#: ``keep_labels`` (a label has two fuels and two times here). Halved, the
#: search runs 3-6 times as many evaluations within a fleet's time limit
#: but measured no better: on free large 01-05 with two chargers 743.9 min
#: against 745.4 (within the clock's noise), on road medium-02 with one
#: charger 294.7 against 288.1.
KEEP_FACTOR = 2


class RelayContext(Context):
    """A :class:`~uavugv.planners.meetings.Context` whose split is the
    relay's, for two UAVs like ``uav`` and a UGV with ``chargers``."""

    def __init__(self, scenario, uav, ugv, options, chargers: int) -> None:
        super().__init__(scenario, uav, ugv, options)
        self.chargers = chargers
        self.splitter = relay_split


def prune_relay(labels: list, keep: int) -> list:
    """The labels (a, l, f_landed, f_rider, ...) no other dominates (no
    later in ``a`` or ``l``, no less of either fuel), by landing time, at
    most ``keep``."""
    labels.sort(key=_by_landing)
    out: list = []
    # Sorted by landing, every kept label lands no later than the next:
    # only the other three are compared (a plain loop, the hot spot of the
    # relay's split).
    for lab in labels:
        a, f1, f2 = lab[0] + 1e-9, lab[2] - 1e-9, lab[3] - 1e-9
        for k in out:
            if k[0] <= a and k[2] >= f1 and k[3] >= f2:
                break
        else:
            out.append(lab)
            if len(out) >= keep:
                break
    return out


def _by_landing(lab):
    return lab[1]


class _Charge:
    """The UAV's charge as the split weighs it (plain numbers)."""

    def __init__(self, uav: UAV, chargers: int) -> None:
        self.rate = uav.recharge.model == "rate"
        self.rho, self.fixed = uav.recharge.power, uav.recharge.time
        self.reserve, self.capacity = uav.reserve, uav.capacity
        self.power = uav.power
        self.two = chargers >= 2

    def flight(self, here, fly: float, drive: float, i: int, out) -> None:
        """The labels after a leg flown for ``fly`` s and driven for
        ``drive`` s from the labels ``here`` (module docstring)."""
        need = self.power * fly
        rate, rho, capacity = self.rate, self.rho, self.capacity
        for lab in here:
            a, land, f_landed, f_rider = lab[0], lab[1], lab[2], lab[3]
            short = need - (f_rider - self.reserve)
            if short <= 0:
                charge = 0.0
            elif rate:
                charge, f_rider = short / rho, f_rider + short
            else:
                charge, f_rider = self.fixed, capacity
            s = a + charge
            leave = s if s > land else land
            if self.two and leave > land:
                if rate:
                    f_landed = min(capacity, f_landed + rho * (leave - land))
                elif leave - land >= self.fixed:
                    f_landed = capacity
            a2 = leave + drive
            land2 = s + fly
            if land2 < a2:
                land2 = a2
            out.append((a2, land2, f_rider - need, f_landed, i, lab, False))

    def ride(self, here, drive: float, i: int, out) -> None:
        """The labels after a leg both UAVs ride (``drive`` s): the UGV
        waits for the landing; then either UAV may fly next."""
        for lab in here:
            t = lab[1] + drive
            out.append((t, t, lab[2], lab[3], i, lab, False))
            out.append((t, t, lab[3], lab[2], i, lab, True))


def relay_split(ctx: RelayContext, e: Entries, base=None, full: bool = True):
    """The fastest relay cut of the entries into legs (module docstring):
    :func:`~uavugv.planners.meetings.split`'s programme and returns, each
    leg (i, j, swap) with ``swap`` true where, after a ride, the UAV that
    had landed flies next."""
    ctx.splits += 1
    uav, site, n = ctx.uav, e.site, len(e.site)
    flown_many, driven_many = _distances(ctx, e)
    free, hypot, into = ctx.free, math.hypot, ctx.road_into
    xs, ys = e.xy_array.T.tolist() if free else (None, None)
    cum_a, next_a, prev_a, out_a, in_a = _chains(e, UAV_POINT, flown_many)
    cum_g, next_g, prev_g, out_g, in_g = _chains(e, UGV_POINT, driven_many)
    v_a, v_g = uav.speed, ctx.ugv.speed
    cap = uav.usable_energy - FLIGHT_MARGIN
    reach = cap / uav.power * v_a
    window = ctx.options.window
    keep = ctx.options.keep_labels * KEEP_FACTOR
    charge = _Charge(uav, ctx.chargers)
    rendezvous = [k for k in range(n) if site[k] >= 0]
    start = (0.0, 0.0, uav.capacity, uav.capacity, None, None, False)
    front, first, tail = reuse(e, base, rendezvous, full, start)
    work = 0
    for jj in range(first, len(rendezvous)):
        j = rendezvous[jj]
        top_a = cum_a[prev_a[j - 1]]
        end_a, end_g = top_a + in_a[j], cum_g[prev_g[j - 1]] + in_g[j]
        if free:
            xj, yj = xs[j], ys[j]
        else:
            col = into[site[j]]
        labels: list = []
        ii = jj
        for ii in range(jj - 1, -1, -1):
            i = rendezvous[ii]
            if j - i > window:
                break
            fa = next_a[i + 1]
            has_a = fa < j
            if has_a and top_a - cum_a[fa] > reach:
                break
            here = front.get(i)
            if here is None:
                continue
            has_g = next_g[i + 1] < j
            if not has_a and has_g:
                continue  # a ride through UGV points: legs between them
            if has_g:
                d = out_g[i] - cum_g[next_g[i + 1]] + end_g
            else:
                d = hypot(xj - xs[i], yj - ys[i]) if free else col[site[i]]
            if not has_a:
                charge.ride(here, d / v_g, i, labels)
                continue
            fly = (out_a[i] - cum_a[fa] + end_a) / v_a
            if uav.power * fly <= cap:
                charge.flight(here, fly, d / v_g, i, labels)
        work += jj - ii
        if labels:
            front[j] = prune_relay(labels, keep)
        if j >= tail.start and jj + 1 < len(rendezvous):
            chain = (cum_a, next_a, prev_a)
            shift = settled(
                jj, rendezvous, front, tail, chain, window, reach, times=2
            )
            if shift is not None:
                ctx.work += work
                end = tail.fronts[n - 1 + tail.offset][0][1]
                return end + shift, None, None
    ctx.work += work
    if n - 1 not in front:
        return None
    best = front[n - 1][0]
    legs = []
    j, lab = n - 1, best
    while lab[5] is not None:
        legs.append((lab[4], j, lab[6]))
        j, lab = lab[4], lab[5]
    return best[1], legs[::-1], front


def build_relay(ctx: RelayContext, e: Entries, legs, ugv_id: str):
    """The timelines of a relay split (``legs`` as :func:`relay_split`
    gives them): (the two UAVs' legs, the UGV's legs), each UAV leg on the
    UGV naming ``ugv_id``."""
    s, uav = ctx.scenario, ctx.uav
    depot = (float(s.depot[0]), float(s.depot[1]))
    ugv = UgvTrack(ctx.ugv, 0.0, depot)
    tracks = [UavTrack(uav, 0.0, depot, uav.capacity) for _ in range(2)]
    at_depot = points_at(s.points, s.depot)
    if at_depot:
        ugv.visit_here(at_depot)
    # The second UAV stands for the one that "landed" at the start.
    rider, landed = tracks
    last = len(e.xy) - 1
    for i, j, swap in legs:
        inside = range(i + 1, j)
        flown = [k for k in inside if e.kind[k] == UAV_POINT]
        way = [i, *(k for k in inside if e.kind[k] == UGV_POINT), j]
        a = ugv.time
        landed.wait_until(a, ugv_id)  # landed before the UGV came
        land = landed.time
        if flown:
            route = [e.xy[i], *(e.xy[k] for k in flown), e.xy[j]]
            fly = _length(route) / uav.speed
            short = uav.power * fly - (rider.fuel - uav.reserve)
            if short > 0:
                _charge(rider, short * (1 + 1e-12) + 1e-9, ugv_id)
            leave = max(rider.time, land)
            if ctx.chargers >= 2 and leave > land:
                _charge(
                    landed,
                    uav.recharge.power * (leave - land),
                    ugv_id,
                    within=leave - land,
                )
        else:
            leave = land
            rider.wait_until(land, ugv_id)
        landed.wait_until(leave, ugv_id)
        ugv.wait_until(leave)
        _drive(ctx, e, ugv, way)
        landed.ride(ugv.legs, leave, ugv.time, ugv_id)
        if flown:
            rider.fly(route, [e.point[k] for k in flown])
            rider, landed = landed, rider
        else:
            rider.ride(ugv.legs, leave, ugv.time, ugv_id)
            if swap:
                rider, landed = landed, rider
        if j == last:  # home: the UGV waits for the last landing
            ugv.wait_until(landed.time)
            for track in tracks:
                track.wait_until(ugv.time, None)
    return [tuple(t.legs) for t in tracks], tuple(ugv.legs)


def _length(route) -> float:
    return sum(math.dist(p, q) for p, q in pairwise(route))


def _charge(track: UavTrack, energy: float, ugv_id: str, within=None):
    """Charge ``track`` by ``energy`` J (at most to full) on the standing
    UGV; under the constant model a charge is a full one of the fixed
    time, taken only if it fits ``within`` seconds (when given)."""
    recharge = track.uav.recharge
    room = track.uav.capacity - track.fuel
    if recharge.model == "constant":
        if room <= 1e-9 or (within is not None and within < recharge.time):
            return
        energy = room
    track.charge_by(energy, ugv_id)


def _drive(ctx: Context, e: Entries, ugv: UgvTrack, way) -> None:
    """The UGV's drive through the entries ``way`` (as the one-UAV
    :func:`~uavugv.planners.rendezvous.build` drives them)."""
    for a, c in pairwise(way):
        if ctx.free:  # straight, visiting the point driven to
            seen = [e.point[c]] if e.point[c] >= 0 else []
            if e.xy[a] != e.xy[c] or seen:
                ugv.drive([e.xy[a], e.xy[c]], seen)
        elif e.site[a] != e.site[c]:
            ugv.drive(*ctx.ground.drive(e.site[a], e.site[c]))


def relay_mission(
    scenario: Scenario,
    uav: UAV,
    ugv: UGV,
    chargers: int,
    *,
    time_limit: float,
    tour: TourOptions | None = None,
    options: RendezvousOptions | None = None,
    warm: tuple[Solution, ...] = (),
    leapfrog: LeapfrogOptions | None = None,
):
    """The meet-anywhere search
    (:func:`~uavugv.planners.rendezvous.rendezvous`: its starts, local
    search and polish) on the relay split, from ``warm`` solutions too (a
    one-UAV plan's, :func:`warm_from`): (context, entries, legs, mission
    time), or ``None``."""
    from .rendezvous import improve, polish
    from .seeds import evaluated, shortest, starts

    if scenario.n_points == 0:
        return None
    start = time.perf_counter()
    tour = tour or TourOptions()
    options = options or RendezvousOptions()
    ctx = RelayContext(scenario, uav, ugv, options, chargers)
    fraction = (leapfrog or LeapfrogOptions()).reach_fraction
    feasible = evaluated(
        ctx, (*warm, *starts(ctx, tour, time_limit, fraction))
    )
    if not feasible:
        return None
    deadline = start + time_limit
    _sol, found = improve(ctx, *shortest(feasible), deadline=deadline)
    found = polish(
        ctx, found, max_evals=options.polish_evals, deadline=deadline
    )
    return ctx, found[1], found[2], found[0]


def warm_from(plan: Plan) -> tuple[Solution, ...]:
    """The solution of a one-UAV ``best`` plan, where it was a split
    tour's (meet anywhere: the tour and the driven points; leapfrog: its
    tour, each point once), to start the relay's search from."""
    details = plan.info.details
    if isinstance(details, RendezvousDetails):
        return (Solution(details.order, frozenset(details.driven)),)
    if isinstance(details, SplitDetails):
        return (Solution(tuple(dict.fromkeys(details.order)), frozenset()),)
    return ()


def meeting_places(e: Entries, legs) -> list:
    """Where a UAV landed after each flight of the legs, the depot
    excluded."""
    last = len(e.xy) - 1
    return [
        e.xy[j]
        for i, j, _ in legs
        if j != last and any(e.kind[k] == UAV_POINT for k in range(i + 1, j))
    ]


def like_mate(fleet, uavs, lead):
    """The first of ``uavs`` (indices into ``fleet.uavs``), other than
    ``lead``, that is like the lead and so can fly in relay with it; None
    where there is none."""
    return next(
        (i for i in uavs if i != lead and fleet.uavs[i] == fleet.uavs[lead]),
        None,
    )


def relay_team(warm, sub, fleet, team: Team, lead, plan_args, ids):
    """The lead and a UAV like it in relay (:mod:`uavugv.planners.relay`),
    its search started from the one-UAV plans ``warm`` too (the lead's
    ``best``, and with two chargers the fast-charged one's); none where
    no other UAV of the team is like the lead or the UGV carries only
    one."""
    uav = fleet.uavs[lead]
    mate = like_mate(fleet, team.uavs, lead)
    if mate is None or fleet.carry[team.ugv] < 2:
        return []
    options = plan_args["options"]
    found = relay_mission(
        sub,
        uav,
        fleet.ugvs[team.ugv],
        fleet.chargers[team.ugv],
        time_limit=options.time_limit,
        tour=options.tour,
        options=options.rendezvous,
        warm=tuple(sol for one in warm for sol in warm_from(one)),
        leapfrog=options.leapfrog,
    )
    if found is None:
        return []
    ctx, e, legs, _ = found
    ugv_id = fleet.ugv_ids[team.ugv]
    uav_legs, ugv_legs = build_relay(ctx, e, legs, ugv_id)
    out = {ugv_id: to_fleet_ids(ugv_legs, ids)}
    for i, own in zip((lead, mate), uav_legs):
        out[fleet.uav_ids[i]] = to_fleet_ids(own, ids)
    end = max(leg[-1].t1 for leg in out.values() if leg)
    used = (fleet.uav_ids[lead], fleet.uav_ids[mate])
    record = TeamRecord(ugv_id, used, tuple(ids), "relay", end)
    return [(out, record, meeting_places(e, legs), ctx.scenario.road)]
