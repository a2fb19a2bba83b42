"""Several UAVs fly one UAV's mission, together or in turn.

On one UGV a UAV recharges only while the UGV stands, so a one-UAV
mission is the UGV's drive plus its standing, mostly the UAV's recharges.
Both ways here keep the one-UAV mission's UGV route (its drives, the
points it visits) and its flights (launched where the UGV stands, landing
where it will be), and replay them stand by stand (:func:`replay`): the
UGV stands only where UAVs launch or land, each UAV charges exactly what
its next sortie needs on the first free charger, UAVs on board top up on
a free charger while the UGV stands anyway, and the UGV leaves when every
charge is done and every UAV landing there is on board.

- :func:`fly_together`: each flight cut between the UAVs into contiguous
  runs (:func:`cut_flight`), all launched and landing together; each run
  is no longer than the flight (triangle inequality), and with ``c``
  chargers ``c`` of them charge side by side.
- in turn (:func:`~uavugv.planners.blocks.fly_in_turn`): flight ``n``
  by UAV ``n mod k``, landing where that UAV is next needed, so each UAV
  has ``k`` UGV moves per flight and the UGV stands for one UAV's charge
  at a time.
- in blocks (:func:`~uavugv.planners.blocks.fly_in_blocks`): the flights
  in blocks of ``b`` consecutive ones, a UAV each, all launched where the
  block's first flight is and landing where its last lands, so that they
  fly side by side and charge side by side on ``b`` chargers; the mission
  to share is one planned for a UAV that charges ``b`` times as fast.

All are candidates of ``best`` for fleets; the planner keeps one only
where it is faster than the one-UAV plan.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..model.geometry import polyline_length
from ..model.legs import Leg, Mode, Point
from ..model.vehicles import UAV

#: Times (s) and places (m) within these of each other are the same.
_EPS, _NEAR = 1e-6, 1e-3


@dataclass(frozen=True)
class Stand:
    """A place on the UGV's route between two of its drives.

    Attributes
    ----------
    at
        Where, m.
    arrival, departure
        When the UGV arrived and left in the one-UAV mission, s.
    visits
        Points the UGV visits there (without driving).
    """

    at: Point
    arrival: float
    departure: float
    visits: tuple[int, ...]


@dataclass(frozen=True)
class Flight:
    """One flight of the one-UAV mission, anchored to the UGV's stands.

    Attributes
    ----------
    launch, land
        Indices of the stands it leaves from and lands at.
    visits
        The points it visits, in order.
    """

    launch: int
    land: int
    visits: tuple[int, ...]


def _same(a, b) -> bool:
    return abs(a[0] - b[0]) <= _NEAR and abs(a[1] - b[1]) <= _NEAR


def route_of(ugv_legs) -> tuple[list[Stand], list[Leg]]:
    """The UGV's drives and the stands between them (stand ``i`` is where
    drive ``i`` starts; the last is where the route ends)."""
    drives = [g for g in ugv_legs if g.mode == Mode.DRIVE]
    places = [ugv_legs[0].start] + [d.end for d in drives]
    arrivals = [ugv_legs[0].t0] + [d.t1 for d in drives]
    departures = [d.t0 for d in drives] + [ugv_legs[-1].t1]
    stands, taken = [], set()
    for at, t0, t1 in zip(places, arrivals, departures):
        # Each of the UGV's visits without driving, at the first stand
        # that holds it.
        mine = [
            n
            for n, g in enumerate(ugv_legs)
            if g.mode == Mode.WAIT
            and n not in taken
            and g.visits
            and t0 - _EPS <= g.t0
            and g.t1 <= t1 + _EPS
            and _same(g.start, at)
        ]
        taken.update(mine)
        visits = tuple(v for n in mine for v in ugv_legs[n].visits)
        stands.append(Stand(at, t0, t1, visits))
    return stands, drives


def flights_of(uav_legs, stands: list[Stand]) -> list[Flight] | None:
    """The flights anchored to stands, or ``None`` if some flight leaves
    or lands where the UGV does not stand between two drives (the mission
    then cannot be shared this way)."""
    flights, last = [], 0
    for leg in uav_legs:
        if leg.mode != Mode.FLY:
            continue
        launch = next(
            (
                i
                for i in range(last, len(stands))
                if _same(stands[i].at, leg.start)
                and stands[i].arrival <= leg.t0 + _EPS
                and leg.t0 <= stands[i].departure + _EPS
            ),
            None,
        )
        if launch is None:
            return None
        land = next(
            (
                i
                for i in range(launch, len(stands))
                if _same(stands[i].at, leg.end)
                and stands[i].departure >= leg.t1 - _EPS
            ),
            None,
        )
        if land is None:
            return None
        flights.append(Flight(launch, land, tuple(leg.visits)))
        last = land
    return flights


def cut_flight(
    start: Point,
    end: Point,
    coords: np.ndarray,
    uavs: list[UAV],
    fuel: list[float],
    drive: float = 0.0,
) -> list[tuple[int, int]] | None:
    """Cut a flight's points into contiguous runs, one per UAV (empty runs
    allowed), minimising when the UGV can leave the landing place: each
    UAV charges what its run needs, then flies it, while the UGV, once
    every charge is done, drives there in ``drive`` s; so the cut
    minimises the largest charge + max(``drive``, flight).

    Parameters
    ----------
    start, end
        Where the flight leaves and lands, m.
    coords
        (M, 2) coordinates of its points in visiting order, m.
    uavs, fuel
        The UAVs in the order runs are given, and their fuel now, J.
    drive
        The UGV's drive from the launch to the landing place, s.

    Returns
    -------
    list of (first, stop) or None
        Run ``i`` (UAV ``i``) visits ``coords[first:stop]``; ``None`` if
        no cut lets every run fit its UAV's usable battery.
    """
    m, k = len(coords), len(uavs)
    inf = float("inf")

    def cost(i: int, a: int, b: int) -> float:
        if a == b:
            return 0.0
        u = uavs[i]
        length = polyline_length((start, *coords[a:b], end))
        energy = u.power * length / u.speed
        if energy > u.usable_energy * (1 - 1e-9):
            return inf
        need = max(0.0, energy + u.reserve - fuel[i])
        return u.recharge.duration(need) + max(drive, length / u.speed)

    # best[i][b]: least latest time when UAVs 0..i-1 fly coords[:b].
    best = [[inf] * (m + 1) for _ in range(k + 1)]
    cut = [[0] * (m + 1) for _ in range(k + 1)]
    best[0][0] = 0.0
    for i in range(k):
        for b in range(m + 1):
            for a in range(b + 1):
                if best[i][a] == inf:
                    continue
                t = max(best[i][a], cost(i, a, b))
                if t < best[i + 1][b] - 1e-9:
                    best[i + 1][b], cut[i + 1][b] = t, a
    if best[k][m] == inf:
        return None
    runs, b = [], m
    for i in range(k, 0, -1):
        runs.insert(0, (cut[i][b], b))
        b = cut[i][b]
    return runs


class Replay:
    """The shared mission as it is built: the UGV's legs and clock, the
    UAVs' tracks, the stand the UGV is at."""

    def __init__(self, stands, drives, uavs, chargers, ugv_id, depot):
        from .squad import UavTrack

        self.stands, self.drives = stands, drives
        self.chargers, self.ugv_id, self.depot = chargers, ugv_id, depot
        start = stands[0].arrival
        self.tracks = [UavTrack(u, start, depot, u.capacity) for u in uavs]
        self.ugv: list[Leg] = []
        self.time, self.stand, self.since = start, 0, start
        self.visited: set[int] = set()
        self.boarded = False

    def on(self, at) -> str | None:
        """The UGV a UAV landed at ``at`` is on (none at the depot)."""
        return None if _same(at, self.depot) else self.ugv_id

    def leave_stand(self) -> None:
        """Close the UGV's stand here: one wait from its arrival to now,
        with the points it visits here, and every UAV on board."""
        stand = self.stands[self.stand]
        visits = () if self.stand in self.visited else stand.visits
        self.visited.add(self.stand)
        if self.time > self.since + _EPS or visits or self.boarded:
            self.ugv.append(
                Leg(Mode.WAIT, self.since, self.time, (stand.at,), visits)
            )
        self.boarded = False

    def drive_to(self, target: int, riders) -> None:
        """Drive on to stand ``target``; ``riders`` ride along."""
        if target == self.stand:
            return
        self.leave_stand()
        t0 = self.time
        for r in riders:
            r.wait_until(t0, self.on(r.at))
        for i in range(self.stand, target):
            if i > self.stand and self.stands[i].visits:
                at = self.stands[i]
                self.ugv.append(
                    Leg(Mode.WAIT, self.time, self.time, (at.at,), at.visits)
                )
                self.visited.add(i)
            d = self.drives[i]
            t1 = self.time + (d.t1 - d.t0)
            self.ugv.append(Leg(Mode.DRIVE, self.time, t1, d.path, d.visits))
            self.time = t1
        for r in riders:
            r.ride(self.ugv, t0, self.time, self.ugv_id)
        self.stand, self.since = target, self.time

    def charge(self, track, start: float, energy: float) -> float:
        """Put ``energy`` back into ``track`` from ``start``; the end."""
        track.wait_until(start, self.on(track.at))
        duration = track.uav.recharge.duration(energy)
        if duration > 0:
            t1 = track.time + duration
            fuel1 = min(track.uav.capacity, track.fuel + energy)
            if track.uav.recharge.model == "constant":
                fuel1 = track.uav.capacity
            track.legs.append(
                Leg(
                    Mode.RECHARGE,
                    track.time,
                    t1,
                    (track.at,),
                    (),
                    track.fuel,
                    fuel1,
                    self.on(track.at),
                )
            )
            track.time, track.fuel = t1, fuel1
        return track.time


@dataclass(frozen=True)
class Sortie:
    """One UAV's flight in the shared mission.

    Attributes
    ----------
    uav
        Which UAV (its index).
    land
        The stand it lands at.
    visits, path
        The points it visits and its path, m (from the UGV's stand to the
        landing stand).
    """

    uav: int
    land: int
    visits: tuple[int, ...]
    path: tuple[Point, ...]


#: ``assign(flight, index, replay) -> sorties or None``: who flies a flight.
Assign = Callable[[Flight, int, "Replay"], "list[Sortie] | None"]


def replay(
    stands: list[Stand],
    drives: list[Leg],
    flights: list[Flight],
    assign: Assign,
    uavs: list[UAV],
    chargers: int,
    ugv_id: str,
    depot: Point,
) -> tuple[list[tuple[Leg, ...]], tuple[Leg, ...]] | None:
    """Drive the UGV's route stand by stand; at each stand the UAVs that
    land there board, each flight launched there is flown by the sorties
    ``assign`` gives (each UAV charging first what its sortie needs, on
    the first free charger), and the UGV leaves when every charge is done
    and every UAV landing there is on board.

    Returns
    -------
    tuple or None
        Each UAV's legs and the UGV's legs; ``None`` if a sortie asks for
        a UAV still in the air elsewhere or one is airborne at the end.
    """
    r = Replay(stands, drives, uavs, chargers, ugv_id, depot)
    by_launch: dict[int, list[int]] = {}
    for n, f in enumerate(flights):
        by_launch.setdefault(f.launch, []).append(n)
    airborne: dict[int, Sortie] = {}
    for s in range(len(stands)):
        riders = [t for i, t in enumerate(r.tracks) if i not in airborne]
        r.drive_to(s, riders)
        arrived = r.time
        free = [arrived] * chargers
        for n in by_launch.get(s, []):
            sorties = assign(flights[n], n, r)
            if sorties is None:
                return None
            for so in sorties:
                if so.uav in airborne:
                    if airborne[so.uav].land != s:
                        return None
                    # Landed here and off again: the UGV stood here.
                    del airborne[so.uav]
                    r.boarded = True
                _fly(r, so, free, arrived)
                airborne[so.uav] = so
        here = [u for u, so in airborne.items() if so.land == s]
        leave = max([arrived, *free] + [r.tracks[u].time for u in here])
        for u in here:
            del airborne[u]
            r.boarded = True
        on_board = [t for i, t in enumerate(r.tracks) if i not in airborne]
        _top_up(r, [t for t in on_board if t.time <= leave], free, leave)
        r.time = leave
        for t in on_board:
            t.wait_until(leave, r.on(t.at))
    if airborne:
        return None
    r.leave_stand()
    return [tuple(t.legs) for t in r.tracks], tuple(r.ugv)


def _fly(r: Replay, so: Sortie, free: list[float], arrived: float) -> None:
    """Charge what the sortie needs on the first free charger, then fly."""
    t = r.tracks[so.uav]
    ready = max(arrived, t.time)
    energy = t.uav.power * polyline_length(so.path) / t.uav.speed
    need = max(0.0, energy + t.uav.reserve - t.fuel)
    if need > 0:
        j = min(range(r.chargers), key=lambda c: free[c])
        free[j] = r.charge(t, max(ready, free[j]), need)
    else:
        t.wait_until(ready, r.on(t.at))
    t.fly(so.path, so.visits)


def _top_up(r: Replay, riders, free: list[float], leave: float) -> None:
    """UAVs on board charge on free chargers while the UGV stands anyway
    (rate model: a part charge; not past ``leave``)."""
    for t in sorted(riders, key=lambda t: t.fuel):
        if t.uav.recharge.model != "rate" or t.fuel >= t.uav.capacity:
            continue
        j = min(range(r.chargers), key=lambda c: free[c])
        start = max(free[j], t.time)
        room = t.uav.capacity - t.fuel
        energy = min(room, t.uav.recharge.power * (leave - start))
        if energy > 1.0:
            free[j] = r.charge(t, start, energy)


def _anchored(uav_legs, ugv_legs):
    """The UGV's stands and drives and the one-UAV mission's flights
    anchored to them, or ``None`` if a flight is not anchored."""
    stands, drives = route_of(ugv_legs)
    last = stands[-1]
    # The UAV may land at the route's end after the UGV has arrived.
    stands[-1] = Stand(last.at, last.arrival, float("inf"), last.visits)
    flights = flights_of(uav_legs, stands)
    stands[-1] = last
    return None if flights is None else (stands, drives, flights)


def share(who_flies, uav_legs, ugv_legs, uavs, chargers, ugv_id, depot):
    """Anchor the one-UAV mission's flights to the UGV's stands and
    replay the flights and ``assign`` that ``who_flies(stands, drives,
    flights)`` gives (the anchored flights, or others made of them; its
    ``None``: the way does not fit); ``None`` if a flight is not
    anchored or the way does not fit."""
    anchored = _anchored(uav_legs, ugv_legs)
    if anchored is None:
        return None
    stands, drives, flights = anchored
    way = who_flies(stands, drives, flights)
    if way is None:
        return None
    flown, assign = way
    return replay(stands, drives, flown, assign, uavs, chargers, ugv_id, depot)


def fly_together(
    points: np.ndarray,
    depot: Point,
    uav_legs,
    ugv_legs,
    uavs: list[UAV],
    chargers: int,
    ugv_id: str,
) -> tuple[list[tuple[Leg, ...]], tuple[Leg, ...]] | None:
    """The one-UAV mission ``uav_legs``, ``ugv_legs`` flown by ``uavs``
    together: every flight cut between them (:func:`cut_flight`), all
    launched from its stand and landing at its landing stand.

    Returns
    -------
    tuple or None
        Each UAV's legs and the UGV's legs; ``None`` where the mission's
        flights are not anchored to the UGV's stands or a flight cannot
        be cut to fit the UAVs.
    """

    def who_flies(stands, drives, flights):
        return flights, lambda f, _n, r: _cut(
            points, uavs, stands, drives, f, r
        )

    return share(who_flies, uav_legs, ugv_legs, uavs, chargers, ugv_id, depot)


def _cut(points, uavs, stands, drives, f: Flight, r: Replay):
    """The sorties of flight ``f`` flown together: its cut runs."""
    here, there = stands[f.launch].at, stands[f.land].at
    coords = points[list(f.visits)]
    drive = sum(d.t1 - d.t0 for d in drives[f.launch : f.land])
    fuel = [t.fuel for t in r.tracks]
    runs = cut_flight(here, there, coords, uavs, fuel, drive)
    if runs is None:
        return None
    return [
        Sortie(i, f.land, f.visits[a:b], (here, *coords[a:b], there))
        for i, (a, b) in enumerate(runs)
        if a < b
    ]
