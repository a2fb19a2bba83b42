"""The meet-anywhere split: a solution read as entries (points and
meeting places) and the exact label-setting programme that cuts them into
legs (:mod:`uavugv.planners.rendezvous` explains the plan space).

:class:`Context` holds what the programme needs of a scenario (the split
road, the UGV's driving distances, the distances from every point to every
place the UGV can stand); :meth:`Context.entries` turns a
:class:`Solution` into entries; :func:`split` cuts them; :func:`evaluate`
does both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..model.geometry import SAME_PLACE, distance_matrix
from ..model.ground import Ground
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .leapfrog import FLIGHT_MARGIN, prune_labels
from .options import RendezvousOptions
from .reuse import reuse, settled

#: Entry kinds: a point the UAV flies over, a point the UGV drives to, a
#: place where they may only meet.
UAV_POINT, UGV_POINT, MEET = 0, 1, 2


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


@dataclass(frozen=True, eq=False)
class Entries:
    """A solution as the split reads it, the depot first and last: per
    entry its position (``xy_array``, m), the site where the UGV can stand
    there (``site_array``, -1 where it cannot), its ``kind`` and its point
    (``point_array``, -1 for the depot and meeting places). The same as
    plain lists: ``xy`` (tuples), ``site``, ``kind``, ``point``."""

    xy_array: np.ndarray
    site_array: np.ndarray
    kind_array: np.ndarray
    point_array: np.ndarray

    @cached_property
    def xy(self) -> list[tuple[float, float]]:
        return [tuple(p) for p in self.xy_array.tolist()]

    @cached_property
    def site(self) -> list[int]:
        return self.site_array.tolist()

    @cached_property
    def kind(self) -> list[int]:
        return self.kind_array.tolist()

    @cached_property
    def point(self) -> list[int]:
        return self.point_array.tolist()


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
        # Column j of the UGV's road distances, as lists (``split``).
        self.road_into = self.ground.distances.T.tolist()
        # Row 0 the depot, row p + 1 point p.
        self.xy = np.vstack([scenario.depot, scenario.points]).astype(float)
        self.to_sites = distance_matrix(self.xy, self.ground.sites)
        self.flown = distance_matrix(self.xy)
        self.can_drive = self.ground.point_sites >= 0
        self.free = scenario.road is None
        #: Legs the split has weighed so far (from each rendezvous, the
        #: earlier ones it tried): the compute a search budgets, counted,
        #: so that the budget gives one plan whatever the machine.
        self.work = 0
        #: Candidates the searches have judged (``evaluations``, their
        #: budget, answers from memory included) and splits run.
        self.evaluations = 0
        self.splits = 0
        #: The split that reads a solution (the relay's, for two UAVs, in
        #: :class:`~uavugv.planners.relay.RelayContext`).
        self.splitter = split

    def entries(self, sol: Solution) -> Entries:
        """The entries of ``sol``, with the best meeting place in every
        gap next to a UAV point."""
        order = np.asarray(sol.order, dtype=np.int64)
        rows = np.concatenate(([0], order + 1, [0]))
        driven = np.zeros(len(self.can_drive), dtype=bool)
        driven[list(sol.driven)] = True
        kinds = np.full(len(rows), MEET, dtype=np.int64)
        kinds[1:-1] = np.where(driven[order], UGV_POINT, UAV_POINT)
        sites = np.zeros(len(rows), dtype=np.int64)
        sites[1:-1] = self.ground.point_sites[order]
        points = rows - 1
        # A meeting place in gap g (between rows g and g + 1) goes where
        # one of its two ends is a UAV point and a place was found.
        meet_xy, meet_site, found = self._meets(rows, sites)
        flies = kinds == UAV_POINT
        meet = found & (flies[:-1] | flies[1:])
        # Entry rows[g + 1] moves down by the meeting places before it.
        at = np.arange(len(rows))
        at[1:] += np.cumsum(meet)
        n = len(rows) + int(meet.sum())
        xy = np.empty((n, 2))
        site = np.empty(n, dtype=np.int64)
        kind = np.full(n, MEET, dtype=np.int64)
        point = np.full(n, -1, dtype=np.int64)
        xy[at], site[at], kind[at], point[at] = (
            self.xy[rows],
            sites,
            kinds,
            points,
        )
        places = at[1:][meet] - 1
        xy[places], site[places] = meet_xy[meet], meet_site[meet]
        return Entries(xy, site, kind, point)

    def _meets(self, rows, sites):
        """The meeting place of each gap between consecutive tour entries
        (``rows`` of :attr:`flown`): (xy, site, found) arrays, one per gap.

        On a road: the site (node of the split road) that costs the UAV the
        least detour. In free terrain, where the UGV can stand anywhere:
        the point of the UAV's straight flight across the gap nearest to a
        smoothed tour (each tour point averaged with its two neighbours on
        either side), so that the UAV loses nothing and the UGV, driving
        from meeting place to meeting place, cuts the tour's corners.
        """
        gaps = len(rows) - 1
        if self.free and not self.options.free_meets:
            return (
                np.zeros((gaps, 2)),
                np.zeros(gaps, np.int64),
                (np.zeros(gaps, dtype=bool)),
            )
        if not self.free:
            detour = self.to_sites[rows[:-1]] + self.to_sites[rows[1:]]
            best = np.argmin(detour, axis=1)
            found = (best != sites[:-1]) & (best != sites[1:])
            return self.ground.sites[best], best, found
        xy = self.xy[rows]
        n = len(xy)
        cum = np.vstack([np.zeros(2), np.cumsum(xy, axis=0)])
        lo = np.clip(np.arange(n) - 2, 0, n)
        hi = np.clip(np.arange(n) + 3, 0, n)
        smooth = (cum[hi] - cum[lo]) / (hi - lo)[:, None]
        target = (smooth[:-1] + smooth[1:]) / 2
        a, b = xy[:-1], xy[1:]
        ab = b - a
        length2 = (ab * ab).sum(axis=1)
        t = np.clip(
            ((target - a) * ab).sum(axis=1) / np.maximum(length2, 1e-12),
            0.0,
            1.0,
        )
        foot = a + t[:, None] * ab
        ends = np.minimum(np.hypot(*(foot - a).T), np.hypot(*(foot - b).T))
        return foot, np.zeros(gaps, dtype=np.int64), ends > SAME_PLACE


def _spacing(scenario: Scenario, options: RendezvousOptions) -> float:
    """The split spacing, widened so the split road has at most
    ``options.max_sites`` nodes (shortest paths are all-pairs)."""
    road = scenario.road
    room = max(1, options.max_sites - len(road.nodes))
    return max(options.split_spacing, road.length / room)


def _chains(e: Entries, kind: int, hop):
    """Prefix lengths along the entries of ``kind``: (cum, next, prev,
    out, into) as lists, where cum[k] is the length from the first such
    entry to entry k (for entries of that kind), next[k] the first such
    entry at or after k (len if none), prev[k] the last at or before k (-1
    if none), out[k] the hop from entry k to ``next[k + 1]`` and into[k]
    from ``prev[k - 1]`` to k (0 where there is none). ``hop(a, b)`` gives
    the lengths between entry arrays ``a`` and ``b``."""
    n = len(e.kind_array)
    ids = np.flatnonzero(e.kind_array == kind)
    cum = np.zeros(n)
    cum[ids[1:]] = np.cumsum(hop(ids[:-1], ids[1:]))
    k = np.arange(n)
    # With a sentinel on either side: -1 before the first, n after the
    # last.
    padded = np.concatenate(([-1], ids, [n]))
    prv = padded[np.searchsorted(ids, k, side="right")]
    nxt = padded[np.searchsorted(ids, np.arange(n + 1), side="left") + 1]
    out, into = np.zeros(n), np.zeros(n)
    after = nxt[1:]  # next[k + 1]
    has = after < n
    out[has] = hop(k[has], after[has])
    before = np.concatenate(([-1], prv[:-1]))  # prev[k - 1]
    has = before >= 0
    into[has] = hop(before[has], k[has])
    return (
        cum.tolist(),
        nxt.tolist(),
        prv.tolist(),
        out.tolist(),
        into.tolist(),
    )


def split(ctx: Context, e: Entries, base=None, full: bool = True):
    """The fastest cut of the entries into legs (module docstring).

    ``base`` is (entries, fronts) of an earlier split: the labels of every
    rendezvous before the first entry that differs are taken from it (a
    label depends only on the entries up to its own), so a local move
    re-runs only the part of the programme it changes
    (:mod:`uavugv.planners.reuse`).

    With ``full`` off and a ``base``, the programme also stops early once
    it is past the last entry that differs and the labels of every
    rendezvous a later leg can start from equal the base's, all later by
    one time ``shift``: the legs from there on are the base's (the same
    entries), and every step of the programme (adding leg times, charging,
    pruning) commutes with a shift in time, so every later label is the
    base's plus ``shift`` and so is the mission. Only the cost is known
    then; legs and fronts are ``None``.

    Returns
    -------
    (cost, legs, fronts) or None
        The mission time, s, the legs as (i, j) entry positions, and the
        labels per rendezvous (for a later ``base``); ``None`` if no cut is
        feasible.
    """
    ctx.splits += 1
    uav, site, n = ctx.uav, e.site, len(e.site)
    flown_many, driven_many = _distances(ctx, e)
    # The UGV's drive from entry i to entry j, inline in the hot loop: in
    # free terrain straight, on a road read from j's column.
    free, hypot, into = ctx.free, math.hypot, ctx.road_into
    xs, ys = e.xy_array.T.tolist() if free else (None, None)
    # The hops from each entry to the next point of a kind and from the
    # last one before it, once, not once per leg.
    cum_a, next_a, prev_a, out_a, in_a = _chains(e, UAV_POINT, flown_many)
    cum_g, next_g, prev_g, out_g, in_g = _chains(e, UGV_POINT, driven_many)
    # Plain numbers in the hot loop (properties evaluate polynomials).
    power, v_a, v_g = uav.power, uav.speed, ctx.ugv.speed
    reserve, capacity = uav.reserve, uav.capacity
    cap = uav.usable_energy - FLIGHT_MARGIN
    reach = cap / power * v_a
    rate = uav.recharge.model == "rate"
    rho, fixed = uav.recharge.power, uav.recharge.time
    window, keep = ctx.options.window, ctx.options.keep_labels
    rendezvous = [k for k in range(n) if site[k] >= 0]
    front, first, tail = reuse(
        e, base, rendezvous, full, (0.0, capacity, None, None)
    )
    chain_a = (cum_a, next_a, prev_a)
    work = 0
    for jj in range(first, len(rendezvous)):
        j = rendezvous[jj]
        la, lg = prev_a[j - 1], prev_g[j - 1]
        top_a = cum_a[la]
        end_a, end_g = top_a + in_a[j], cum_g[lg] + in_g[j]
        if free:
            xj, yj = xs[j], ys[j]
        else:
            col = into[site[j]]
        labels = []
        append = labels.append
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
            fg = next_g[i + 1]
            has_g = fg < j
            if not has_a:
                if has_g:  # a ride through UGV points: legs between them
                    continue
                d = hypot(xj - xs[i], yj - ys[i]) if free else col[site[i]]
                drive = d / v_g
                labels += [(lab[0] + drive, lab[1], i, lab) for lab in here]
                continue
            fly = (out_a[i] - cum_a[fa] + end_a) / v_a
            need = power * fly
            if need > cap:
                continue
            if has_g:
                d = out_g[i] - cum_g[fg] + end_g
            else:
                d = hypot(xj - xs[i], yj - ys[i]) if free else col[site[i]]
            busy = d / v_g
            if fly > busy:
                busy = fly
            # Every label that must charge leaves with the same fuel
            # (the reserve, or a full tank less the flight): only the
            # earliest of them can be on the front.
            charged = None
            for lab in here:
                t, fuel = lab[0], lab[1]
                short = need - (fuel - reserve)
                if short <= 0:
                    append((t + busy, fuel - need, i, lab))
                    continue
                if rate:
                    t += short / rho
                    fuel += short
                else:
                    t += fixed
                    fuel = capacity
                if charged is None or t + busy < charged[0]:
                    charged = (t + busy, fuel - need, i, lab)
            if charged is not None:
                append(charged)
        work += jj - ii
        if labels:
            front[j] = prune_labels(labels, rate, rho, keep)
        if j >= tail.start and jj + 1 < len(rendezvous):
            shift = settled(
                jj, rendezvous, front, tail, chain_a, window, reach
            )
            if shift is not None:
                ctx.work += work
                return (
                    tail.fronts[n - 1 + tail.offset][0][0] + shift,
                    None,
                    None,
                )
    ctx.work += work
    if n - 1 not in front:
        return None
    best = front[n - 1][0]
    return best[0], _legs(best, n), front


def _distances(ctx: Context, e: Entries):
    """(flown_many, driven_many): the flown and driven lengths between
    entry arrays (in free terrain the UGV drives straight)."""
    pts, sites = e.xy_array, e.site_array

    def flown_many(a, b):
        return np.hypot(*(pts[b] - pts[a]).T)

    if ctx.free:
        return flown_many, flown_many

    def driven_many(a, b):
        return ctx.ground.distances[sites[a], sites[b]]

    return flown_many, driven_many


def _legs(best, n: int) -> list[tuple[int, int]]:
    """The legs, as (i, j) entry positions, of the label ``best`` at the
    last entry ``n - 1``, traced back through the labels it came from."""
    legs = []
    j, lab = n - 1, best
    while lab[3] is not None:
        legs.append((lab[2], j))
        j, lab = lab[2], lab[3]
    return legs[::-1]


def evaluate(ctx: Context, sol: Solution, base=None, full: bool = True):
    """(cost, entries, legs, fronts) of a solution, or ``None`` if
    infeasible; ``base`` is an earlier full result to reuse, ``full`` off
    asks only for the cost (legs and fronts may be ``None``; :func:`split`).
    """
    e = ctx.entries(sol)
    reuse = None if base is None else (base[1], base[3])
    found = ctx.splitter(ctx, e, reuse, full)
    if found is None:
        return None
    return found[0], e, found[1], found[2]
