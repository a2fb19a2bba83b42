"""Plans: both vehicles' timelines, their metrics, how they were made, and
the ``uavugv-plan/1`` file.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

import numpy as np

from ..errors import InputError
from .files import read_json, write_json
from .geojson import mission_geojson
from .info import PlanInfo
from .legs import Leg, Metrics, Point, compute_metrics
from .scenario import RoadNetwork, Scenario
from .vehicles import UAV, UGV, RechargeModel

FORMAT = "uavugv-plan/1"


@dataclass(frozen=True, eq=False)
class Plan:
    """A cooperative mission: what each vehicle does, when.

    Attributes
    ----------
    scenario, uav, ugv
        What was planned for.
    uav_legs, ugv_legs
        The two timelines, contiguous from t = 0 at the depot back to it.
    method
        The planning method.
    info
        How the plan was made (:class:`~uavugv.model.info.PlanInfo`):
        the method's record, the candidates of ``best``, the lower bound,
        the compute time.
    """

    scenario: Scenario
    uav: UAV
    ugv: UGV
    uav_legs: tuple[Leg, ...]
    ugv_legs: tuple[Leg, ...]
    method: str
    info: PlanInfo = field(default_factory=PlanInfo)

    @cached_property
    def metrics(self) -> Metrics:
        return compute_metrics(
            self.uav_legs,
            self.ugv_legs,
            self.uav.power,
            self.ugv.power,
            self.ugv.idle_power,
        )

    @property
    def mission_time(self) -> float:
        """When the last vehicle is back at the depot, s."""
        return self.metrics.mission_time

    @property
    def total_energy(self) -> float:
        """Total energy, J."""
        return self.metrics.total_energy

    @property
    def stops(self) -> tuple[Point, ...]:
        """Refuel stops in visiting order, the depot excluded."""
        return self.info.stops

    def replace(self, **changes) -> Plan:
        """A copy with some fields changed (``info``, ``method``, ...)."""
        return replace(self, **changes)

    def visited_by(self) -> np.ndarray:
        """(n,) per point: 1 visited by the UAV, 2 by the UGV, 3 both."""
        out = np.zeros(self.scenario.n_points, dtype=np.int64)
        for legs, bit in ((self.uav_legs, 1), (self.ugv_legs, 2)):
            for leg in legs:
                for i in leg.visits:
                    out[i] |= bit
        return out

    def summary(self) -> str:
        m = self.metrics
        return (
            f"{self.method}: mission {m.mission_time / 60:.1f} min, "
            f"energy {m.total_energy / 1e6:.2f} MJ, "
            f"{len(self.stops)} stops, {m.flights} flights"
        )

    def to_dict(self) -> dict:
        """The contents of the plan file."""
        s = self.scenario
        return {
            "format": FORMAT,
            "name": s.name,
            "method": self.method,
            "depot": list(s.depot),
            "points": s.points.tolist(),
            "road": None if s.road is None else s.road.to_dict(),
            **({"crs": s.crs} if s.crs else {}),
            "uav": self.uav.to_dict(),
            "ugv": self.ugv.to_dict(),
            "uav_legs": [leg.to_dict() for leg in self.uav_legs],
            "ugv_legs": [leg.to_dict() for leg in self.ugv_legs],
            "metrics": {
                **self.metrics.to_dict(),
                "stops": len(self.stops),
                "compute_time": self.info.compute_time,
            },
            "info": self.info.to_dict(),
        }

    def to_geojson(self) -> dict:
        """The mission in longitude/latitude, styled for GIS tools
        (:func:`uavugv.model.geojson.mission_geojson`; the scenario needs a
        ``crs``)."""
        return mission_geojson(self)

    def save(self, path) -> Path:
        """Write the plan file atomically (no partial file on failure)."""
        return write_json(path, self.to_dict())

    @staticmethod
    def from_dict(d: dict) -> Plan:
        """Rebuild a plan from its file contents."""
        try:
            return Plan(
                scenario=_scenario_of(d),
                uav=uav_from_dict(d["uav"]),
                ugv=ugv_from_dict(d["ugv"]),
                uav_legs=tuple(Leg.from_dict(x) for x in d["uav_legs"]),
                ugv_legs=tuple(Leg.from_dict(x) for x in d["ugv_legs"]),
                method=str(d.get("method", "")),
                info=PlanInfo.from_dict(d.get("info")),
            )
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            if isinstance(exc, InputError):
                raise
            raise InputError(
                f"not a valid {FORMAT} plan: {type(exc).__name__} {exc}"
            ) from None


def _scenario_of(d: dict) -> Scenario:
    road = d.get("road")
    return Scenario(
        depot=tuple(d["depot"]),
        points=d["points"],
        road=None if not road else RoadNetwork(road["nodes"], road["edges"]),
        name=d.get("name", ""),
        crs=d.get("crs"),
    )


def uav_from_dict(u: dict) -> UAV:
    """The UAV of a plan file's ``uav`` object (its power as a constant)."""
    rech = u["recharge"]
    recharge = (
        RechargeModel("rate", power=float(rech["power"]))
        if rech["model"] == "rate"
        else RechargeModel("constant", time=float(rech["time"]))
    )
    return UAV(
        speed=float(u["speed"]),
        capacity=float(u["capacity"]),
        reserve_fraction=float(u.get("reserve", 0.0)) / float(u["capacity"]),
        recharge=recharge,
        power_coefficients=(float(u["power"]),),
    )


def ugv_from_dict(g: dict) -> UGV:
    """The UGV of a plan file's ``ugv`` object."""
    return UGV(
        speed=float(g["speed"]),
        power_coefficients=(float(g["power"]),),
        idle_power=float(g.get("idle_power", 0.0)),
    )


def load_plan(path):
    """Read a plan file: a :class:`Plan` for ``uavugv-plan/1``, a
    :class:`~uavugv.model.fleet.FleetPlan` for ``uavugv-plan/2``."""
    data = read_json(path)
    if data.get("format") == "uavugv-plan/2":
        from .fleet import FleetPlan  # the fleet module builds on this one

        return FleetPlan.from_dict(data)
    if data.get("format") != FORMAT:
        raise InputError(
            f"{path}: not a {FORMAT} or uavugv-plan/2 file (format is "
            f"{data.get('format')!r})"
        )
    return Plan.from_dict(data)
