"""Fleets: ``k`` UAVs and ``m`` UGVs, their plans and the ``uavugv-plan/2``
file.

A :class:`Fleet` names its vehicles ``uav1`` ... ``uavK`` and ``ugv1`` ...
``ugvM``; each UGV has ``chargers`` (how many UAVs may recharge on it at
the same instant) and ``carry`` (how many may ride on it). A
:class:`FleetPlan` holds one timeline per vehicle; a UAV leg that rides,
recharges or waits on a UGV names it (``Leg.ugv``,
:class:`~uavugv.model.legs.Leg`, ``None`` at the depot). A fleet of one UAV and
one UGV is written as ``uavugv-plan/1``, exactly as
:class:`~uavugv.model.mission.Plan` writes it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

import numpy as np

from ..errors import InputError
from .files import write_json
from .geojson import mission_geojson
from .info import PlanInfo
from .legs import Leg, Metrics, Mode, Point, compute_metrics
from .mission import Plan, _scenario_of, uav_from_dict, ugv_from_dict
from .scenario import Scenario
from .vehicles import UAV, UGV

FLEET_FORMAT = "uavugv-plan/2"
#: UAV modes during which the UAV stands on (or rides) a vehicle.
_ON_VEHICLE = (Mode.RIDE, Mode.RECHARGE, Mode.WAIT)


def _count(name: str, value, least: int, hint: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(f"{name} must be a whole number, got {value!r}")
    if value < least:
        raise InputError(
            f"{name} must be at least {least}, got {value}: {hint}"
        )
    return value


@dataclass(frozen=True)
class Fleet:
    """The vehicles of a mission.

    Parameters
    ----------
    uavs
        The UAVs, ``uav1`` first; they may differ.
    ugvs
        The UGVs, ``ugv1`` first.
    chargers
        Per UGV, how many UAVs may recharge on it at the same instant.
        Default 1 each.
    carry
        Per UGV, how many UAVs may ride on it at the same instant. Default
        every UAV.
    """

    uavs: tuple[UAV, ...] = (UAV(),)
    ugvs: tuple[UGV, ...] = (UGV(),)
    chargers: tuple[int, ...] = ()
    carry: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "uavs", tuple(self.uavs))
        object.__setattr__(self, "ugvs", tuple(self.ugvs))
        _count("the number of UAVs", len(self.uavs), 1, "give at least one")
        _count("the number of UGVs", len(self.ugvs), 1, "give at least one")
        for name, default in (("chargers", 1), ("carry", len(self.uavs))):
            values = tuple(getattr(self, name)) or (default,) * len(self.ugvs)
            if len(values) != len(self.ugvs):
                raise InputError(
                    f"{name} has {len(values)} values for {len(self.ugvs)} "
                    "UGVs: give one per UGV"
                )
            for v in values:
                _count(f"UGV {name}", v, 1, "every UGV needs at least one")
            object.__setattr__(self, name, values)

    @staticmethod
    def of(
        uavs: int = 1,
        ugvs: int = 1,
        chargers: int = 1,
        uav: UAV | None = None,
        ugv: UGV | None = None,
    ) -> Fleet:
        """``uavs`` copies of ``uav`` and ``ugvs`` of ``ugv``, each UGV with
        ``chargers`` chargers."""
        _count("--uavs", uavs, 1, "a mission needs at least one UAV")
        _count("--ugvs", ugvs, 1, "a mission needs at least one UGV")
        _count("--chargers", chargers, 1, "a UGV needs at least one charger")
        return Fleet(
            (uav or UAV(),) * uavs, (ugv or UGV(),) * ugvs, (chargers,) * ugvs
        )

    @property
    def k(self) -> int:
        """Number of UAVs."""
        return len(self.uavs)

    @property
    def m(self) -> int:
        """Number of UGVs."""
        return len(self.ugvs)

    @property
    def uav_ids(self) -> tuple[str, ...]:
        return tuple(f"uav{i + 1}" for i in range(self.k))

    @property
    def ugv_ids(self) -> tuple[str, ...]:
        return tuple(f"ugv{i + 1}" for i in range(self.m))

    @property
    def ids(self) -> tuple[str, ...]:
        """Every vehicle id, UAVs first."""
        return self.uav_ids + self.ugv_ids

    @property
    def is_single(self) -> bool:
        """One UAV and one UGV: the ``uavugv-plan/1`` case."""
        return self.k == 1 and self.m == 1

    def uav(self, vid: str) -> UAV:
        return self.uavs[self.uav_ids.index(vid)]

    def ugv(self, vid: str) -> UGV:
        return self.ugvs[self.ugv_ids.index(vid)]

    def replace(self, **changes) -> Fleet:
        return replace(self, **changes)


def _vehicle_metrics(fleet: Fleet, legs: Mapping[str, tuple[Leg, ...]]):
    """Per vehicle id, the metrics of its own timeline (a UAV's against no
    UGV, a UGV's against no UAV)."""
    out = {}
    for vid, uav in zip(fleet.uav_ids, fleet.uavs):
        m = compute_metrics(legs[vid], (), uav.power, 0.0)
        out[vid] = {
            "end": m.mission_time,
            "energy": m.uav_energy,
            "flight_time": m.uav_flight_time,
            "flights": m.flights,
            "recharges": m.recharges,
        }
    for vid, ugv in zip(fleet.ugv_ids, fleet.ugvs):
        m = compute_metrics((), legs[vid], 0.0, ugv.power, ugv.idle_power)
        out[vid] = {
            "end": m.mission_time,
            "energy": m.ugv_energy,
            "drive_time": m.ugv_drive_time,
            "wait_time": m.ugv_wait_time,
        }
    return out


def fleet_metrics(
    fleet: Fleet, legs: Mapping[str, tuple[Leg, ...]]
) -> Metrics:
    """The fleet's metrics: the last vehicle home, energies and times summed
    over the vehicles (also used by the verifier)."""
    uav_m = [
        compute_metrics(legs[u], (), a.power, 0.0)
        for u, a in zip(fleet.uav_ids, fleet.uavs)
    ]
    ugv_m = [
        compute_metrics((), legs[g], 0.0, b.power, b.idle_power)
        for g, b in zip(fleet.ugv_ids, fleet.ugvs)
    ]
    uav_e = sum(m.uav_energy for m in uav_m)
    ugv_e = sum(m.ugv_energy for m in ugv_m)
    return Metrics(
        mission_time=max(m.mission_time for m in uav_m + ugv_m),
        uav_energy=uav_e,
        ugv_energy=ugv_e,
        total_energy=uav_e + ugv_e,
        uav_flight_time=sum(m.uav_flight_time for m in uav_m),
        ugv_drive_time=sum(m.ugv_drive_time for m in ugv_m),
        ugv_wait_time=sum(m.ugv_wait_time for m in ugv_m),
        flights=sum(m.flights for m in uav_m),
        recharges=sum(m.recharges for m in uav_m),
    )


@dataclass(frozen=True, eq=False)
class FleetPlan:
    """A mission of a fleet: one timeline per vehicle.

    Attributes
    ----------
    scenario, fleet
        What was planned for.
    legs
        Vehicle id -> its timeline, contiguous from t = 0 at the depot back
        to it; UAV legs on a UGV name it (``Leg.ugv``,
        :class:`~uavugv.model.legs.Leg`).
    method
        The planning method.
    info
        How the plan was made (:class:`~uavugv.model.info.PlanInfo`).
    """

    scenario: Scenario
    fleet: Fleet
    legs: Mapping[str, tuple[Leg, ...]]
    method: str
    info: PlanInfo = field(default_factory=PlanInfo)

    def __post_init__(self) -> None:
        missing = [v for v in self.fleet.ids if v not in self.legs]
        if missing:
            raise ValueError(f"no timeline for {', '.join(missing)}")
        object.__setattr__(
            self, "legs", {v: tuple(self.legs[v]) for v in self.fleet.ids}
        )

    @cached_property
    def metrics(self) -> Metrics:
        return fleet_metrics(self.fleet, self.legs)

    @property
    def mission_time(self) -> float:
        """When the last vehicle is back at the depot, s."""
        return self.metrics.mission_time

    @property
    def total_energy(self) -> float:
        return self.metrics.total_energy

    @property
    def stops(self) -> tuple[Point, ...]:
        return self.info.stops

    def visited_by(self):
        """(n,) per point: 1 visited by a UAV, 2 by a UGV, 3 both."""
        out = np.zeros(self.scenario.n_points, dtype=np.int64)
        for vid, legs in self.legs.items():
            bit = 1 if vid.startswith("uav") else 2
            for leg in legs:
                for i in leg.visits:
                    out[i] |= bit
        return out

    def vehicle_metrics(self) -> dict[str, dict]:
        """Per vehicle id: its end time, energy, flight or drive time."""
        return _vehicle_metrics(self.fleet, self.legs)

    def replace(self, **changes) -> FleetPlan:
        return replace(self, **changes)

    def summary(self) -> str:
        m = self.metrics
        return (
            f"{self.method} ({self.fleet.k} UAV, {self.fleet.m} UGV): "
            f"mission {m.mission_time / 60:.1f} min, energy "
            f"{m.total_energy / 1e6:.2f} MJ, {m.flights} flights"
        )

    @staticmethod
    def from_plan(plan: Plan) -> FleetPlan:
        """A one-UAV, one-UGV plan as a fleet plan (UAV legs on the UGV
        name ``ugv1``)."""
        fleet = Fleet((plan.uav,), (plan.ugv,))
        uav_legs = tuple(
            _named(leg, plan.scenario.depot) for leg in plan.uav_legs
        )
        return FleetPlan(
            plan.scenario,
            fleet,
            {"uav1": uav_legs, "ugv1": plan.ugv_legs},
            plan.method,
            plan.info,
        )

    def as_plan(self) -> Plan:
        """The ``uavugv-plan/1`` plan of a one-UAV, one-UGV fleet."""
        if not self.fleet.is_single:
            raise ValueError("only a fleet of one UAV and one UGV is a Plan")
        return Plan(
            self.scenario,
            self.fleet.uavs[0],
            self.fleet.ugvs[0],
            tuple(replace(leg, ugv=None) for leg in self.legs["uav1"]),
            self.legs["ugv1"],
            self.method,
            self.info,
        )

    def to_dict(self) -> dict:
        """The plan file: ``uavugv-plan/2``, or ``uavugv-plan/1`` for one
        UAV and one UGV."""
        if self.fleet.is_single:
            return self.as_plan().to_dict()
        s, f = self.scenario, self.fleet
        legs = {}
        for vid in f.uav_ids:
            legs[vid] = [
                leg.to_dict(with_ugv=leg.mode in _ON_VEHICLE)
                for leg in self.legs[vid]
            ]
        for vid in f.ugv_ids:
            legs[vid] = [leg.to_dict() for leg in self.legs[vid]]
        return {
            "format": FLEET_FORMAT,
            "name": s.name,
            "method": self.method,
            "depot": list(s.depot),
            "points": s.points.tolist(),
            "road": None if s.road is None else s.road.to_dict(),
            **({"crs": s.crs} if s.crs else {}),
            "uavs": [
                {"id": vid, **uav.to_dict()}
                for vid, uav in zip(f.uav_ids, f.uavs)
            ],
            "ugvs": [
                {"id": vid, **ugv.to_dict(), "chargers": c, "carry": n}
                for vid, ugv, c, n in zip(
                    f.ugv_ids, f.ugvs, f.chargers, f.carry
                )
            ],
            "legs": legs,
            "metrics": {
                **self.metrics.to_dict(),
                "stops": len(self.stops),
                "compute_time": self.info.compute_time,
                "vehicles": self.vehicle_metrics(),
            },
            "info": self.info.to_dict(),
        }

    def to_geojson(self) -> dict:
        """Every vehicle's mission in longitude/latitude
        (:func:`uavugv.model.geojson.mission_geojson`)."""
        return mission_geojson(self)

    def save(self, path) -> Path:
        """Write the plan file atomically."""
        return write_json(path, self.to_dict())

    @staticmethod
    def from_dict(d: dict) -> FleetPlan:
        """Rebuild a fleet plan from a ``uavugv-plan/2`` (or ``/1``) file."""
        if d.get("format") != FLEET_FORMAT:
            return FleetPlan.from_plan(Plan.from_dict(d))
        try:
            uavs = sorted(d["uavs"], key=lambda u: _index(u["id"], "uav"))
            ugvs = sorted(d["ugvs"], key=lambda g: _index(g["id"], "ugv"))
            fleet = Fleet(
                tuple(uav_from_dict(u) for u in uavs),
                tuple(ugv_from_dict(g) for g in ugvs),
                tuple(int(g.get("chargers", 1)) for g in ugvs),
                tuple(int(g.get("carry", len(uavs))) for g in ugvs),
            )
            return FleetPlan(
                _scenario_of(d),
                fleet,
                {
                    vid: tuple(Leg.from_dict(x) for x in d["legs"][vid])
                    for vid in fleet.ids
                },
                str(d.get("method", "")),
                PlanInfo.from_dict(d.get("info")),
            )
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            if isinstance(exc, InputError):
                raise
            raise InputError(
                f"not a valid {FLEET_FORMAT} plan: {type(exc).__name__} {exc}"
            ) from None


def _index(vid, kind: str) -> int:
    text = str(vid)
    if not (text.startswith(kind) and text[len(kind) :].isdigit()):
        raise ValueError(f"vehicle id {vid!r} is not {kind}1, {kind}2, ...")
    return int(text[len(kind) :])


def _named(leg: Leg, depot) -> Leg:
    """``leg`` naming ``ugv1`` where the UAV is on it (not at the depot
    while landed there)."""
    if leg.mode not in _ON_VEHICLE:
        return leg
    x, y = leg.start
    at_depot = abs(x - depot[0]) <= 1e-3 and abs(y - depot[1]) <= 1e-3
    if leg.mode != Mode.RIDE and at_depot:
        return leg
    return replace(leg, ugv="ugv1")
