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

import numpy as np

from ..model.geometry import SAME_PLACE, distance_matrix
from ..model.ground import Ground
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .leapfrog import FLIGHT_MARGIN, prune_labels
from .options import RendezvousOptions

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


@dataclass(frozen=True)
class Entries:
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
        self.free = scenario.road is None

    def entries(self, sol: Solution) -> Entries:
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
        meets = self._meets(rows, sites)
        for k in range(1, len(rows)):
            if UAV_POINT in (kinds[k - 1], kinds[k]) and meets[k - 1]:
                place, s = meets[k - 1]
                xy.append(place)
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
        return Entries(xy, site, kind, point)

    def _meets(self, rows, sites) -> list:
        """The meeting place of each gap between consecutive tour entries
        (``rows`` of :attr:`flown`), as (xy, site), or ``None``.

        On a road: the site (node of the split road) that costs the UAV the
        least detour. In free terrain, where the UGV can stand anywhere:
        the point of the UAV's straight flight across the gap nearest to a
        smoothed tour (each tour point averaged with its two neighbours on
        either side), so that the UAV loses nothing and the UGV, driving
        from meeting place to meeting place, cuts the tour's corners.
        """
        if self.free and not self.options.free_meets:
            return [None] * (len(rows) - 1)
        if not self.free:
            detour = self.to_sites[rows[:-1]] + self.to_sites[rows[1:]]
            best = np.argmin(detour, axis=1).tolist()
            sites_xy = self.ground.sites
            return [
                None
                if s in (sites[k], sites[k + 1])
                else (tuple(map(float, sites_xy[s])), s)
                for k, s in enumerate(best)
            ]
        xy = np.vstack([self.scenario.depot, self.scenario.points])[rows]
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
        return [
            (tuple(map(float, f)), 0) if gap > SAME_PLACE else None
            for f, gap in zip(foot, ends)
        ]


def _spacing(scenario: Scenario, options: RendezvousOptions) -> float:
    """The split spacing, widened so the split road has at most
    ``options.max_sites`` nodes (shortest paths are all-pairs)."""
    road = scenario.road
    room = max(1, options.max_sites - len(road.nodes))
    return max(options.split_spacing, road.length / room)


def _chains(e: Entries, kind: int, hop):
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


def _hops(nxt, prv, hop, n):
    """(out, into): ``out[k]`` the hop from entry k to the next entry of a
    chain after it (``nxt[k + 1]``), ``into[k]`` from the last one before
    it (``prv[k - 1]``) to k; 0 where there is none."""
    out, into = [0.0] * n, [0.0] * n
    for k in range(n):
        if k + 1 < n and nxt[k + 1] < n:
            out[k] = hop(k, nxt[k + 1])
        if k > 0 and prv[k - 1] >= 0:
            into[k] = hop(prv[k - 1], k)
    return out, into


def _first_change(a: Entries, b: Entries) -> int:
    """The first entry position where ``a`` and ``b`` differ."""
    n = min(len(a.site), len(b.site))
    for k in range(n):
        if (
            a.site[k] != b.site[k]
            or a.kind[k] != b.kind[k]
            or (a.xy[k] != b.xy[k])
        ):
            return k
    return n


def split(ctx: Context, e: Entries, base=None):
    """The fastest cut of the entries into legs (module docstring).

    ``base`` is (entries, fronts) of an earlier split: the labels of every
    rendezvous before the first entry that differs are taken from it (a
    label depends only on the entries up to its own), so a local move
    re-runs only the part of the programme it changes.

    Returns
    -------
    (cost, legs, fronts) or None
        The mission time, s, the legs as (i, j) entry positions, and the
        labels per rendezvous (for a later ``base``); ``None`` if no cut is
        feasible.
    """
    uav, road = ctx.uav, ctx.road
    xy, site, n = e.xy, e.site, len(e.xy)
    xs, ys = [p[0] for p in xy], [p[1] for p in xy]
    hypot = math.hypot

    def flown(a, b):
        return hypot(xs[b] - xs[a], ys[b] - ys[a])

    if ctx.free:  # the UGV drives straight

        def gd(a, b):
            return hypot(xs[b] - xs[a], ys[b] - ys[a])

    else:

        def gd(a, b):
            return road[site[a]][site[b]]

    cum_a, next_a, prev_a = _chains(e, UAV_POINT, flown)
    cum_g, next_g, prev_g = _chains(e, UGV_POINT, gd)
    # The hops from each entry to the next point of a kind and from the
    # last one before it, once, not once per leg.
    out_a, in_a = _hops(next_a, prev_a, flown, n)
    out_g, in_g = _hops(next_g, prev_g, gd, n)
    # Plain numbers in the hot loop (properties evaluate polynomials).
    power, v_a, v_g = uav.power, uav.speed, ctx.ugv.speed
    reserve, capacity = uav.reserve, uav.capacity
    cap = uav.usable_energy - FLIGHT_MARGIN
    reach = cap / power * v_a
    rate = uav.recharge.model == "rate"
    rho, fixed = uav.recharge.power, uav.recharge.time
    window, keep = ctx.options.window, ctx.options.keep_labels
    rendezvous = [k for k in range(n) if site[k] >= 0]
    front = {0: [(0.0, capacity, None, None)]}
    first = 1
    if base is not None:
        m = _first_change(base[0], e)
        front = {j: f for j, f in base[1].items() if j < m}
        first = next(
            (jj for jj, j in enumerate(rendezvous) if j >= m),
            len(rendezvous),
        )
        first = max(first, 1)
    for jj in range(first, len(rendezvous)):
        j = rendezvous[jj]
        la, lg = prev_a[j - 1], prev_g[j - 1]
        end_a, end_g = cum_a[la] + in_a[j], cum_g[lg] + in_g[j]
        labels = []
        for ii in range(jj - 1, -1, -1):
            i = rendezvous[ii]
            if j - i > window:
                break
            fa = next_a[i + 1]
            has_a = fa < j
            if has_a and cum_a[la] - cum_a[fa] > reach:
                break
            here = front.get(i)
            if here is None:
                continue
            fg = next_g[i + 1]
            has_g = fg < j
            if not has_a:
                if has_g:  # a ride through UGV points: legs between them
                    continue
                drive = gd(i, j) / v_g
                labels += [(lab[0] + drive, lab[1], i, lab) for lab in here]
                continue
            fly = (out_a[i] - cum_a[fa] + end_a) / v_a
            need = power * fly
            if need > cap:
                continue
            d = out_g[i] - cum_g[fg] + end_g if has_g else gd(i, j)
            busy = max(d / v_g, fly)
            for lab in here:
                t, fuel = lab[0], lab[1]
                short = need - (fuel - reserve)
                if short > 0:
                    if rate:
                        t += short / rho
                        fuel += short
                    else:
                        t += fixed
                        fuel = capacity
                labels.append((t + busy, fuel - need, i, lab))
        if labels:
            front[j] = prune_labels(labels, rate, rho, keep)
    if n - 1 not in front:
        return None
    best = front[n - 1][0]
    legs = []
    j, lab = n - 1, best
    while lab[3] is not None:
        legs.append((lab[2], j))
        j, lab = lab[2], lab[3]
    return best[0], legs[::-1], front


def evaluate(ctx: Context, sol: Solution, base=None):
    """(cost, entries, legs, fronts) of a solution, or ``None`` if
    infeasible; ``base`` is an earlier result to reuse (:func:`split`)."""
    e = ctx.entries(sol)
    reuse = None if base is None else (base[1], base[3])
    found = split(ctx, e, reuse)
    if found is None:
        return None
    return found[0], e, found[1], found[2]
