"""Legs: the stretches a vehicle's timeline is made of, and the metrics
of two timelines.

A timeline is a tuple of :class:`Leg` contiguous in time, from t = 0 at
the depot back to the depot. What each :class:`Mode` means for each
vehicle is is said by :class:`Mode`; the verifier
(:mod:`uavugv.verify`) checks the rules.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from .geometry import polyline_length

Point = tuple[float, float]


class Mode(str, Enum):
    """What a vehicle does during a leg.

    The UAV flies (``FLY``), rides on the UGV (``RIDE``), recharges on a
    standing UGV or at the depot (``RECHARGE``) or waits landed
    (``WAIT``); the UGV drives (``DRIVE``) or stands (``WAIT``). Members
    compare equal to their names in the plan file (``Mode.FLY == "fly"``).
    """

    FLY = "fly"
    RIDE = "ride"
    RECHARGE = "recharge"
    WAIT = "wait"
    DRIVE = "drive"

    def __str__(self) -> str:
        return self.value


#: The modes each vehicle may use, in the order the plan format lists them.
UAV_MODES = (Mode.FLY, Mode.RIDE, Mode.RECHARGE, Mode.WAIT)
UGV_MODES = (Mode.DRIVE, Mode.WAIT)
#: Modes in which a vehicle does not move (a one-point path).
STATIONARY = (Mode.WAIT, Mode.RECHARGE)


def as_mode(value) -> Mode | str:
    """``value`` as a :class:`Mode`, or unchanged if it names none (the
    verifier reports such a leg rather than failing to read it)."""
    try:
        return Mode(value)
    except ValueError:
        return value


@dataclass(frozen=True)
class Leg:
    """One stretch of a vehicle's timeline.

    Attributes
    ----------
    mode
        A :class:`Mode`: UAV ``fly``, ``ride``, ``recharge``, ``wait``; UGV
        ``drive``, ``wait``.
    t0, t1
        Start and end, s.
    path
        Vertices, m; a stationary leg has one.
    visits
        Ids of the points the leg passes over.
    fuel0, fuel1
        The UAV's energy at the start and end, J (UAV legs only).
    ugv
        In a fleet plan, the id of the UGV a UAV ``ride``, ``recharge`` or
        ``wait`` leg is on (``None`` at the depot); unused with one UGV.
    """

    mode: Mode
    t0: float
    t1: float
    path: tuple[Point, ...]
    visits: tuple[int, ...] = ()
    fuel0: float | None = None
    fuel1: float | None = None
    ugv: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "mode", as_mode(self.mode))

    @property
    def duration(self) -> float:
        return self.t1 - self.t0

    @property
    def start(self) -> Point:
        return self.path[0]

    @property
    def end(self) -> Point:
        return self.path[-1]

    @property
    def length(self) -> float:
        """Length of the path, m."""
        return polyline_length(self.path)

    def with_visits(self, visits) -> Leg:
        """A copy that also visits ``visits``."""
        return Leg(
            self.mode,
            self.t0,
            self.t1,
            self.path,
            self.visits + tuple(visits),
            self.fuel0,
            self.fuel1,
            self.ugv,
        )

    def to_dict(self, with_ugv: bool = False) -> dict:
        """The leg as the plan file writes it; ``with_ugv`` adds the
        ``ugv`` field (fleet plans, UAV legs that stand on a vehicle)."""
        out = {
            "mode": str(self.mode),
            "t0": self.t0,
            "t1": self.t1,
            "path": [list(p) for p in self.path],
            "visits": list(self.visits),
        }
        if self.fuel0 is not None:
            out["fuel0"] = self.fuel0
            out["fuel1"] = self.fuel1
        if with_ugv:
            out["ugv"] = self.ugv
        return out

    @staticmethod
    def from_dict(d: dict) -> Leg:
        return Leg(
            mode=d["mode"],
            t0=float(d["t0"]),
            t1=float(d["t1"]),
            path=tuple((float(x), float(y)) for x, y in d["path"]),
            visits=tuple(int(i) for i in d.get("visits", [])),
            fuel0=None if d.get("fuel0") is None else float(d["fuel0"]),
            fuel1=None if d.get("fuel1") is None else float(d["fuel1"]),
            ugv=None if d.get("ugv") is None else str(d["ugv"]),
        )


@dataclass(frozen=True)
class Metrics:
    """What a plan costs. Times in s, energies in J.

    ``mission_time`` is when the last vehicle is back at the depot; energy
    is UAV flight energy plus UGV driving energy (plus idle energy, 0 W by
    default).
    """

    mission_time: float
    uav_energy: float
    ugv_energy: float
    total_energy: float
    uav_flight_time: float
    ugv_drive_time: float
    ugv_wait_time: float
    flights: int
    recharges: int

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def compute_metrics(
    uav_legs, ugv_legs, uav_power: float, ugv_power: float, idle_power=0.0
) -> Metrics:
    """Metrics of two timelines (also used by the verifier)."""

    def total(legs, mode):
        return sum(leg.duration for leg in legs if leg.mode == mode)

    flight = total(uav_legs, Mode.FLY)
    drive = total(ugv_legs, Mode.DRIVE)
    wait = total(ugv_legs, Mode.WAIT)
    uav_energy = uav_power * flight
    ugv_energy = ugv_power * drive + idle_power * wait
    ends = [legs[-1].t1 for legs in (uav_legs, ugv_legs) if legs]
    return Metrics(
        mission_time=max(ends, default=0.0),
        uav_energy=uav_energy,
        ugv_energy=ugv_energy,
        total_energy=uav_energy + ugv_energy,
        uav_flight_time=flight,
        ugv_drive_time=drive,
        ugv_wait_time=wait,
        flights=sum(1 for leg in uav_legs if leg.mode == Mode.FLY),
        recharges=sum(1 for leg in uav_legs if leg.mode == Mode.RECHARGE),
    )


def most_at_once(intervals, tol: float = 1e-6) -> tuple[int, float, float]:
    """The most intervals (t0, t1) open at one instant, and when (a
    sweep); intervals that only touch, within ``tol`` s, do not overlap."""
    events = []
    for t0, t1 in intervals:
        if t1 - t0 > tol:
            events += [(t0 + tol, 1), (t1 - tol, -1)]
    events.sort(key=lambda e: (e[0], e[1]))
    most, now, when = 0, 0, (0.0, 0.0)
    for k, (t, step) in enumerate(events):
        now += step
        if now > most:
            most = now
            after = events[k + 1][0] if k + 1 < len(events) else t
            when = (t - tol, after + tol)
    return most, *when
