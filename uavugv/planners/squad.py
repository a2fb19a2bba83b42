"""Several UAVs on one UGV: the paper's framework with ``k`` UAVs.

:func:`paper_squad` takes the paper's mission for one UAV (its stops, UGV
tour and per-subproblem flights, :class:`~uavugv.model.records.PaperDetails`)
and flies it with a squad of UAVs sharing the UGV's chargers:

- the UGV tours the same stops; on each drive one UAV flies the
  subproblem's first flight (O to D), the others ride;
- at D the round trips go to whichever UAV is charged first, longest trip
  first; a UAV that lands queues for a charger (first landed, first
  charged; ``chargers`` at once on the UGV, any number at the depot) and
  charges to full;
- the UGV leaves D when every UAV is on board and full, as in the paper
  (Eq. 8); after the last stop all ride home.

The round trips were planned for the UAV of least range, so every UAV of
the squad can fly every trip; each flies it at its own speed and power.
This is the E-VRPTW of each subproblem with ``k`` vehicles solved in two
steps (routes, then a schedule on the chargers), not jointly.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field

from ..errors import InfeasibleError
from ..model.geometry import points_at, polyline_length
from ..model.ground import Ground
from ..model.legs import Leg, Mode, Point
from ..model.records import PaperDetails
from ..model.vehicles import UAV, UGV
from ..solvers.sorties import solve_sorties


@dataclass
class UavTrack:
    """One UAV's timeline as it is built: clock, place, fuel, legs."""

    uav: UAV
    time: float
    at: Point
    fuel: float
    legs: list[Leg] = field(default_factory=list)

    def fly(self, path, visits=()) -> float:
        """Fly ``path`` from here; returns the landing time."""
        path = tuple((float(x), float(y)) for x, y in path)
        length = polyline_length(path)
        duration = length / self.uav.speed
        fuel1 = self.fuel - self.uav.power * duration
        t1 = self.time + duration
        self.legs.append(
            Leg(Mode.FLY, self.time, t1, path, tuple(visits), self.fuel, fuel1)
        )
        self.time, self.at, self.fuel = t1, path[-1], fuel1
        return t1

    def wait_until(self, t: float, ugv: str | None) -> None:
        if t > self.time:
            self.legs.append(
                Leg(
                    Mode.WAIT,
                    self.time,
                    t,
                    (self.at,),
                    (),
                    self.fuel,
                    self.fuel,
                    ugv,
                )
            )
            self.time = t

    def recharge_from(self, t: float, ugv: str | None) -> float:
        """Wait until ``t``, then charge to full; returns the end."""
        self.wait_until(t, ugv)
        return self.charge_by(self.uav.capacity - self.fuel, ugv)

    def charge_by(self, energy: float, ugv: str | None) -> float:
        """Charge by ``energy`` J from now, at most to full (on ``ugv``, or
        at the depot); returns the end."""
        room = self.uav.capacity - self.fuel
        energy = min(energy, room)
        if energy <= 1e-9:
            return self.time
        t1 = self.time + self.uav.recharge.duration(energy)
        fuel1 = self.uav.capacity if energy >= room else self.fuel + energy
        self.legs.append(
            Leg(
                Mode.RECHARGE,
                self.time,
                t1,
                (self.at,),
                (),
                self.fuel,
                fuel1,
                ugv,
            )
        )
        self.time, self.fuel = t1, fuel1
        return self.time

    def ride(self, ugv_legs, t0: float, t1: float, ugv: str) -> None:
        """Ride on the UGV through its legs from ``t0`` to ``t1``."""
        self.wait_until(t0, ugv)
        for leg in ugv_legs:
            if leg.t0 >= t0 - 1e-9 and leg.t1 <= t1 + 1e-9 and leg.t1 > leg.t0:
                self.legs.append(
                    Leg(
                        Mode.RIDE,
                        leg.t0,
                        leg.t1,
                        leg.path,
                        (),
                        self.fuel,
                        self.fuel,
                        ugv,
                    )
                )
                self.at = leg.end
        self.time = t1


@dataclass
class UgvTrack:
    """The UGV's timeline as it is built."""

    ugv: UGV
    time: float
    at: Point
    legs: list[Leg] = field(default_factory=list)

    def drive(self, path, visits=()) -> tuple[float, float]:
        path = tuple((float(x), float(y)) for x, y in path)
        length = polyline_length(path)
        t0, t1 = self.time, self.time + length / self.ugv.speed
        if len(path) > 1 and t1 > t0:
            self.legs.append(Leg(Mode.DRIVE, t0, t1, path, tuple(visits)))
        elif visits:
            self.visit_here(visits)
        self.time, self.at = t1, path[-1]
        return t0, t1

    def visit_here(self, visits) -> None:
        self.legs.append(
            Leg(Mode.WAIT, self.time, self.time, (self.at,), tuple(visits))
        )

    def wait_until(self, t: float) -> None:
        if t > self.time:
            self.legs.append(Leg(Mode.WAIT, self.time, t, (self.at,)))
            self.time = t
        elif not self.legs or self.legs[-1].mode != Mode.WAIT:
            # A zero-length stand: where the UAVs board.
            self.legs.append(Leg(Mode.WAIT, self.time, self.time, (self.at,)))


def schedule_round_trips(
    tracks: list[UavTrack],
    base: Point,
    trips,
    points,
    chargers: int | None,
    ugv: str | None,
    charge_at_end: bool = True,
) -> None:
    """Fly ``trips`` (round trips from ``base``, tuples of point ids) with
    the UAVs of ``tracks``, all landed at ``base``, sharing ``chargers``
    (``None``: the depot, any number); every UAV ends full unless
    ``charge_at_end`` is off.

    An event loop: the next event is either a charged UAV taking the next
    trip (longest first) or a landed UAV taking the next free charger
    (first landed, first served; charges before take-offs at a tie).
    """

    def energy(track, trip):
        return (
            track.uav.power
            * _trip_length(base, trip, points)
            / track.uav.speed
        )

    left = sorted(trips, key=lambda r: -_trip_length(base, r, points))
    free = [0.0] * (chargers if chargers is not None else len(tracks))
    heapq.heapify(free)
    needs = [t.fuel < t.uav.capacity - 1e-6 for t in tracks]
    while True:
        ready = (
            [(tr.time, k) for k, tr in enumerate(tracks) if not needs[k]]
            if left
            else []
        )
        landed = [(tr.time, k) for k, tr in enumerate(tracks) if needs[k]]
        if not left and not charge_at_end:
            break
        if not ready and not landed:
            break
        if landed and (not ready or min(landed) <= min(ready)):
            _, k = min(landed)
            start = max(tracks[k].time, heapq.heappop(free))
            end = tracks[k].recharge_from(start, ugv)
            heapq.heappush(free, end)
            needs[k] = False
            continue
        _, k = min(ready)
        trip = left.pop(0)
        track = tracks[k]
        if energy(track, trip) > track.fuel - track.uav.reserve + 1e-6:
            raise InfeasibleError(
                f"a round trip of {_trip_length(base, trip, points):.0f} m "
                "is beyond a UAV's range"
            )
        track.fly([base, *(points[i] for i in trip), base], trip)
        needs[k] = True


def _trip_length(base, trip, points) -> float:
    stops = [base, *(points[i] for i in trip), base]
    return polyline_length(stops)


def planning_uav(uavs) -> UAV:
    """The UAV whose range is least: routes planned for it suit all."""
    return min(uavs, key=lambda u: u.range)


def paper_squad(
    ground: Ground,
    details: PaperDetails,
    uavs,
    ugv: UGV,
    chargers: int,
    carry: int,
    ugv_id: str = "ugv1",
    allow_ride: bool = True,
) -> tuple[list[list[Leg]], list[Leg]]:
    """Fly the paper's one-UAV mission ``details`` with the squad ``uavs``
    on one UGV (module docstring); returns each UAV's legs and the UGV's.

    Raises
    ------
    InfeasibleError
        If more UAVs must ride at once than the UGV can carry and a drive
        is beyond their range.
    """
    scenario = ground.scenario
    points = [tuple(map(float, p)) for p in scenario.points]
    depot = (float(scenario.depot[0]), float(scenario.depot[1]))
    tracks = [UavTrack(u, 0.0, depot, u.capacity) for u in uavs]
    truck = UgvTrack(ugv, 0.0, depot)
    at_depot = points_at(scenario.points, scenario.depot)
    if set(details.ugv_points) & set(at_depot):
        truck.visit_here(at_depot)
    order = list(details.stop_sites)
    subs = details.subproblems
    flyer = 0
    for n, sp in enumerate(subs):
        o_xy, d_xy = sp.origin, sp.destination
        if sp.origin_sorties:
            schedule_round_trips(
                tracks, o_xy, sp.origin_sorties, points, None, None
            )
        leave = max([truck.time, *(t.time for t in tracks)])
        truck.wait_until(leave)
        a, b = order[n], order[n + 1] if n + 1 < len(order) else 0
        if a != b:
            path, visits = ground.drive(a, b)
        else:
            path, visits = [o_xy, d_xy], []
        t0, t1 = truck.drive(path, visits) if a != b else (truck.time,) * 2
        at_home = b == 0
        moved = t1 > t0
        for k, track in enumerate(tracks):
            track.wait_until(t0, None if _same(o_xy, depot) else ugv_id)
            if k == flyer and sp.first:
                route = [o_xy, *(points[i] for i in sp.first), d_xy]
                track.fly(route, sp.first)
            elif moved and allow_ride:
                track.ride(truck.legs, t0, t1, ugv_id)
            elif moved:
                track.fly([o_xy, d_xy])
        _check_carry(tracks, bool(sp.first), carry, moved and allow_ride)
        on = None if at_home else ugv_id
        last = n == len(subs) - 1 and at_home
        # Whoever flew lands at D and waits for the UGV there.
        for track in tracks:
            track.wait_until(t1, on)
        schedule_round_trips(
            tracks,
            d_xy,
            sp.sorties,
            points,
            None if at_home else chargers,
            on,
            charge_at_end=not last,
        )
        truck.wait_until(max(t.time for t in tracks))
        flyer = (flyer + 1) % len(tracks)
    last = order[-1]
    if last != 0:
        path, visits = ground.drive(last, 0)
        t0, t1 = truck.drive(path, visits)
        for track in tracks:
            if allow_ride:
                track.ride(truck.legs, t0, t1, ugv_id)
            else:
                track.fly([tuple(ground.sites[last]), depot])
        _check_carry(tracks, False, carry, allow_ride)
    return [t.legs for t in tracks], truck.legs


def _same(a, b) -> bool:
    return math.dist(a, b) <= 1e-3


def _check_carry(tracks, flew, carry, moved) -> None:
    riding = len(tracks) - (1 if flew else 0)
    if moved and riding > carry:
        raise InfeasibleError(
            f"{riding} UAVs must ride at once but the UGV carries {carry}: "
            "raise carry or use fewer UAVs"
        )


def depot_sorties(
    scenario,
    ids,
    uavs,
    time_limit: float,
    solution_limit: int = 200,
) -> list[list[Leg]]:
    """Round trips out of the depot over the points ``ids``, flown by
    ``uavs`` that recharge at the depot (any number at once) and need no
    UGV; returns each UAV's legs.

    The trips are the E-VRPTW of a subproblem whose two stops are the
    depot, planned for the UAV of least range.
    """
    depot = (float(scenario.depot[0]), float(scenario.depot[1]))
    tracks = [UavTrack(u, 0.0, depot, u.capacity) for u in uavs]
    if not len(ids):
        return [t.legs for t in tracks]
    flights = solve_sorties(
        depot,
        depot,
        scenario.points[list(ids)],
        ids,
        drive_time=0.0,
        uav=planning_uav(uavs),
        time_limit=time_limit,
        solution_limit=solution_limit,
    )
    trips = [r for r in (flights.first, *flights.sorties) if r]
    points = [tuple(map(float, p)) for p in scenario.points]
    schedule_round_trips(
        tracks, depot, trips, points, None, None, charge_at_end=False
    )
    return [t.legs for t in tracks]
