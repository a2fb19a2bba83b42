"""Plans: both vehicles' timelines as legs, their metrics, and the
``uavugv-plan/1`` file (MODEL.md).
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from .errors import InputError
from .scenario import RoadNetwork, Scenario
from .vehicles import UAV, UGV, RechargeModel

FORMAT = "uavugv-plan/1"

Point = tuple[float, float]


@dataclass(frozen=True)
class Leg:
    """One stretch of a vehicle's timeline.

    Attributes
    ----------
    mode
        UAV: ``fly``, ``ride``, ``recharge``, ``wait``; UGV: ``drive``,
        ``wait``.
    t0, t1
        Start and end, s.
    path
        Vertices, m; a stationary leg has one.
    visits
        Ids of the points the leg passes over.
    fuel0, fuel1
        The UAV's energy at the start and end, J (UAV legs only).
    """

    mode: str
    t0: float
    t1: float
    path: tuple[Point, ...]
    visits: tuple[int, ...] = ()
    fuel0: float | None = None
    fuel1: float | None = None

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
        xy = np.asarray(self.path)
        if len(xy) < 2:
            return 0.0
        return float(np.hypot(*np.diff(xy, axis=0).T).sum())

    def to_dict(self) -> dict:
        out = {
            "mode": self.mode,
            "t0": self.t0,
            "t1": self.t1,
            "path": [list(p) for p in self.path],
            "visits": list(self.visits),
        }
        if self.fuel0 is not None:
            out["fuel0"] = self.fuel0
            out["fuel1"] = self.fuel1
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
        )


@dataclass(frozen=True)
class Metrics:
    """What a plan costs. Times in s, energies in J.

    ``mission_time`` is when the last vehicle is back at the depot; energy
    is UAV flight energy plus UGV driving energy (plus idle energy, 0 W by
    default), as in MODEL.md.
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

    flight = total(uav_legs, "fly")
    drive = total(ugv_legs, "drive")
    wait = total(ugv_legs, "wait")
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
        flights=sum(1 for leg in uav_legs if leg.mode == "fly"),
        recharges=sum(1 for leg in uav_legs if leg.mode == "recharge"),
    )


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
        Solver details: stops, stop sets evaluated, timings, statuses.
    """

    scenario: Scenario
    uav: UAV
    ugv: UGV
    uav_legs: tuple[Leg, ...]
    ugv_legs: tuple[Leg, ...]
    method: str
    info: dict = field(default_factory=dict)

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
        return tuple(tuple(p) for p in self.info.get("stops", []))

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
        s = self.scenario
        return {
            "format": FORMAT,
            "name": s.name,
            "method": self.method,
            "depot": list(s.depot),
            "points": s.points.tolist(),
            "road": None if s.road is None else s.road.to_dict(),
            "uav": self.uav.to_dict(),
            "ugv": self.ugv.to_dict(),
            "uav_legs": [leg.to_dict() for leg in self.uav_legs],
            "ugv_legs": [leg.to_dict() for leg in self.ugv_legs],
            "metrics": {
                **self.metrics.to_dict(),
                "stops": len(self.stops),
                "compute_time": self.info.get("compute_time"),
            },
            "info": _plain(self.info),
        }

    def save(self, path) -> Path:
        """Write the plan file atomically (no partial file on failure)."""
        return write_json(path, self.to_dict())

    @staticmethod
    def from_dict(d: dict) -> Plan:
        """Rebuild a plan from its file contents."""
        try:
            road = d.get("road")
            scenario = Scenario(
                depot=tuple(d["depot"]),
                points=d["points"],
                road=None
                if not road
                else RoadNetwork(road["nodes"], road["edges"]),
                name=d.get("name", ""),
            )
            u, g = d["uav"], d["ugv"]
            rech = u["recharge"]
            recharge = (
                RechargeModel("rate", power=float(rech["power"]))
                if rech["model"] == "rate"
                else RechargeModel("constant", time=float(rech["time"]))
            )
            uav = UAV(
                speed=float(u["speed"]),
                capacity=float(u["capacity"]),
                reserve_fraction=float(u.get("reserve", 0.0))
                / float(u["capacity"]),
                recharge=recharge,
                power_coefficients=(float(u["power"]),),
            )
            ugv = UGV(
                speed=float(g["speed"]),
                power_coefficients=(float(g["power"]),),
                idle_power=float(g.get("idle_power", 0.0)),
            )
            return Plan(
                scenario=scenario,
                uav=uav,
                ugv=ugv,
                uav_legs=tuple(Leg.from_dict(x) for x in d["uav_legs"]),
                ugv_legs=tuple(Leg.from_dict(x) for x in d["ugv_legs"]),
                method=str(d.get("method", "")),
                info=dict(d.get("info") or {}),
            )
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            if isinstance(exc, InputError):
                raise
            raise InputError(
                f"not a valid {FORMAT} plan: {type(exc).__name__} {exc}"
            ) from None


def _plain(value):
    """``value`` with numpy scalars and arrays made plain Python."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.generic, np.ndarray)):
        return value.tolist()
    return value


def _json_default(value):
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"cannot write {type(value).__name__} to JSON")


def write_json(path, data: dict) -> Path:
    """Write JSON atomically (see :func:`write_text`)."""
    text = json.dumps(data, default=_json_default, allow_nan=False)
    return write_text(path, text + "\n")


def write_text(path, text: str) -> Path:
    """Write a text file atomically: a temporary file renamed into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(
        dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"
    )
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def read_json(path) -> dict:
    """Read a JSON object from a file, with a one-line error if it fails."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory, not a file") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text (JSON) file") from None
    if not text.strip():
        raise InputError(f"{path}: the file is empty")
    try:
        data = json.loads(text, parse_constant=_reject_constant)
    except json.JSONDecodeError as exc:
        raise InputError(
            f"{path}: not valid JSON ({exc.msg} at line {exc.lineno}, "
            f"column {exc.colno}); is the file truncated?"
        ) from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a JSON object at the top level")
    return data


def _reject_constant(name: str):
    raise InputError(
        f"the file holds {name}, which is not a number: give finite values"
    )


def load_plan(path) -> Plan:
    """Read a ``uavugv-plan/1`` file."""
    data = read_json(path)
    if data.get("format") != FORMAT:
        raise InputError(
            f"{path}: not a {FORMAT} file (format is {data.get('format')!r})"
        )
    return Plan.from_dict(data)
