"""Builds the two vehicles' timelines leg by leg.

Planners say what happens ("the UGV drives this path", "the UAV flies this
route", "the UAV recharges to full"); the builder keeps both clocks, the
UAV's fuel and the legs contiguous, so that every planner writes timelines
of the same shape.
"""

from __future__ import annotations

from ..model.geometry import polyline_length
from ..model.info import PlanInfo
from ..model.legs import Leg, Mode, Point
from ..model.mission import Plan
from ..model.records import Details
from ..model.vehicles import UAV, UGV


class MissionBuilder:
    """Appends legs to the UAV's and the UGV's timelines.

    Both vehicles start at ``depot`` at t = 0, the UAV full.
    """

    def __init__(self, depot: Point, uav: UAV, ugv: UGV) -> None:
        self.depot = (float(depot[0]), float(depot[1]))
        self.uav = uav
        self.ugv = ugv
        self.uav_legs: list[Leg] = []
        self.ugv_legs: list[Leg] = []
        self.uav_time = 0.0
        self.ugv_time = 0.0
        self.uav_at = self.depot
        self.ugv_at = self.depot
        self.fuel = uav.capacity

    # UGV -------------------------------------------------------------
    def ugv_drive(self, path, visits=()) -> tuple[float, float]:
        """Drive ``path`` (starting where the UGV is); returns (t0, t1)."""
        path = tuple((float(x), float(y)) for x, y in path)
        assert path[0] == self.ugv_at, (path[0], self.ugv_at)
        t0 = self.ugv_time
        t1 = t0 + polyline_length(path) / self.ugv.speed
        if len(path) > 1 and t1 > t0:
            self.ugv_legs.append(Leg(Mode.DRIVE, t0, t1, path, tuple(visits)))
        elif visits:
            self.ugv_visit_here(visits)
        self.ugv_time, self.ugv_at = t1, path[-1]
        return t0, t1

    def ugv_visit_here(self, visits) -> None:
        """The UGV visits ``visits`` where it stands now."""
        if self.ugv_legs and self.ugv_legs[-1].end == self.ugv_at:
            self.ugv_legs[-1] = self.ugv_legs[-1].with_visits(visits)
        else:
            t = self.ugv_time
            self.ugv_legs.append(
                Leg(Mode.WAIT, t, t, (self.ugv_at,), tuple(visits))
            )

    def ugv_wait_until(self, t: float) -> None:
        """Stand still until ``t`` (nothing if ``t`` is not later)."""
        if t > self.ugv_time:
            self.ugv_legs.append(
                Leg(Mode.WAIT, self.ugv_time, t, (self.ugv_at,))
            )
            self.ugv_time = t

    def ugv_stop(self) -> None:
        """Stop for an instant (a zero-length wait leg): a rendezvous
        where the UGV takes the UAV on board without waiting."""
        if not (
            self.ugv_legs
            and self.ugv_legs[-1].mode == Mode.WAIT
            and self.ugv_legs[-1].end == self.ugv_at
        ):
            t = self.ugv_time
            self.ugv_legs.append(Leg(Mode.WAIT, t, t, (self.ugv_at,)))

    # UAV -------------------------------------------------------------
    def uav_fly(self, path, visits=()) -> tuple[float, float]:
        """Fly ``path`` straight at cruise speed; returns (t0, t1)."""
        path = tuple((float(x), float(y)) for x, y in path)
        assert path[0] == self.uav_at, (path[0], self.uav_at)
        t0 = self.uav_time
        duration = polyline_length(path) / self.uav.speed
        t1 = t0 + duration
        fuel1 = self.fuel - self.uav.power * duration
        self.uav_legs.append(
            Leg(Mode.FLY, t0, t1, path, tuple(visits), self.fuel, fuel1)
        )
        self.uav_time, self.uav_at, self.fuel = t1, path[-1], fuel1
        return t0, t1

    def uav_wait_until(self, t: float) -> None:
        """Stay landed until ``t`` (nothing if ``t`` is not later)."""
        if t > self.uav_time:
            self.uav_legs.append(
                Leg(
                    Mode.WAIT,
                    self.uav_time,
                    t,
                    (self.uav_at,),
                    (),
                    self.fuel,
                    self.fuel,
                )
            )
            self.uav_time = t

    def uav_recharge(self, energy: float | None = None) -> float:
        """Recharge by ``energy`` J (default: to full); returns the end.

        The caller makes sure the UGV stands here (or this is the depot)
        for the whole recharge.
        """
        room = self.uav.capacity - self.fuel
        energy = room if energy is None else min(energy, room)
        duration = self.uav.recharge.duration(energy)
        if self.uav.recharge.model == "constant" and energy > 0:
            energy = room  # a constant-time recharge always fills up
        if duration <= 0:
            return self.uav_time
        t0, t1 = self.uav_time, self.uav_time + duration
        fuel1 = self.fuel + energy
        self.uav_legs.append(
            Leg(Mode.RECHARGE, t0, t1, (self.uav_at,), (), self.fuel, fuel1)
        )
        self.uav_time, self.fuel = t1, fuel1
        return t1

    def fly_while_driving(self, route, visits, drive) -> None:
        """The UAV flies ``route`` while the UGV drives; both meet at its end.

        Both start together where they stand. The UAV is first charged
        lazily, by only what the flight lacks (the UGV waits). ``drive()``
        appends the UGV's drive legs; whoever arrives first waits, and the
        UGV stops at the meeting point to take the UAV on board.
        """
        need = self.uav.power * polyline_length(route) / self.uav.speed
        short = need - (self.fuel - self.uav.reserve)
        if short > 0:
            room = self.uav.capacity - self.fuel
            self.uav_recharge(min(short * (1 + 1e-12) + 1e-9, room))
            self.ugv_wait_until(self.uav_time)
        self.uav_wait_until(self.ugv_time)
        self.ugv_wait_until(self.uav_time)
        drive()
        self.uav_fly(route, visits)
        if self.uav_time < self.ugv_time:
            self.uav_wait_until(self.ugv_time)
        else:
            self.ugv_wait_until(self.uav_time)
        self.ugv_stop()

    def uav_ride(self, t0: float, t1: float) -> None:
        """Ride on the UGV through its legs from ``t0`` to ``t1``.

        The UAV must be where the UGV is at ``t0``; the ride copies the UGV
        legs of that interval exactly (docs/model.md).
        """
        self.uav_wait_until(t0)
        assert self.uav_time == t0, (self.uav_time, t0)
        for leg in self.ugv_legs:
            if leg.t0 >= t0 and leg.t1 <= t1 and leg.t1 > leg.t0:
                assert leg.start == self.uav_at, (leg.start, self.uav_at)
                self.uav_legs.append(
                    Leg(
                        Mode.RIDE,
                        leg.t0,
                        leg.t1,
                        leg.path,
                        (),
                        self.fuel,
                        self.fuel,
                    )
                )
                self.uav_at = leg.end
        self.uav_time = t1

    def to_plan(self, scenario, method: str, details: Details) -> Plan:
        """The finished plan of ``scenario``, with the method's record."""
        uav_legs, ugv_legs = self.legs()
        return Plan(
            scenario,
            self.uav,
            self.ugv,
            uav_legs,
            ugv_legs,
            method,
            PlanInfo(details=details),
        )

    def legs(self) -> tuple[tuple[Leg, ...], tuple[Leg, ...]]:
        """The finished timelines (a stationary leg for an idle vehicle)."""
        uav = self.uav_legs or [
            Leg(Mode.WAIT, 0.0, 0.0, (self.depot,), (), self.fuel, self.fuel)
        ]
        ugv = self.ugv_legs or [Leg(Mode.WAIT, 0.0, 0.0, (self.depot,))]
        return tuple(uav), tuple(ugv)
