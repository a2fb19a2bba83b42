"""The verifier's reading of a plan file: a :class:`PlanRecord` of plain
numbers and legs (:func:`parse`), the tolerances, and the small
comparisons every rule uses."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

from ..model.legs import Leg, Metrics
from ..model.legs import compute_metrics as _metrics
from ..model.mission import FORMAT, Plan

#: Tolerances: positions (m), times (s, plus a relative part), energy (J).
POS_TOL = 1e-3
TIME_TOL = 1e-6
REL_TOL = 1e-9
ENERGY_TOL = 1e-3
#: A visit must lie within this distance of a path vertex ("within 1 m").
VISIT_TOL = 1.0

Point = tuple[float, float]


@dataclass(frozen=True)
class PlanRecord:
    """A plan file as the verifier reads it: plain numbers and legs.

    Attributes
    ----------
    depot, points
        Where the mission starts and ends; the points to visit, m.
    speed_a, power_a, capacity, reserve
        The UAV: m/s, W, J, J.
    recharge
        The file's recharge object (``model`` and ``power`` or ``time``).
    speed_g, power_g, idle_power
        The UGV: m/s, W, W.
    uav_legs, ugv_legs
        The two timelines.
    road_nodes, road_edges
        The road network (empty on free terrain); edges in both directions.
    claimed
        The file's ``metrics`` object.
    uav_label, ugv_label
        How violations name the two timelines (``uav_legs``; in a fleet
        plan ``legs.uav2``).
    ugvs
        In a fleet plan, every UGV's timeline by id: a UAV leg on a UGV is
        checked against the UGV it names (:mod:`uavugv.verify.fleet_rules`).
        Empty for ``uavugv-plan/1``, where it is ``ugv_legs``.
    """

    depot: Point
    points: tuple[Point, ...]
    speed_a: float
    power_a: float
    capacity: float
    reserve: float
    recharge: dict
    speed_g: float
    power_g: float
    idle_power: float
    uav_legs: tuple[Leg, ...]
    ugv_legs: tuple[Leg, ...]
    road_nodes: tuple[Point, ...]
    road_edges: frozenset[tuple[int, int]]
    claimed: dict
    uav_label: str = "uav_legs"
    ugv_label: str = "ugv_legs"
    ugvs: Mapping[str, tuple[Leg, ...]] = field(default_factory=dict)

    @property
    def has_road(self) -> bool:
        return bool(self.road_nodes)

    def ugv_legs_of(self, leg: Leg) -> tuple[Leg, ...]:
        """The timeline of the UGV a UAV leg is on: the one it names in a
        fleet plan (none for ``None``, the depot), else the only one."""
        if not self.ugvs:
            return self.ugv_legs
        return self.ugvs.get(leg.ugv, ()) if leg.ugv is not None else ()

    @cached_property
    def _node_cells(self) -> dict[tuple[int, int], list[int]]:
        """Road nodes by cell of side POS_TOL, so that a lookup is a few
        dict probes, not a pass over every node (street maps)."""
        cells: dict[tuple[int, int], list[int]] = {}
        for k, (x, y) in enumerate(self.road_nodes):
            if finite(x, y):
                key = (math.floor(x / POS_TOL), math.floor(y / POS_TOL))
                cells.setdefault(key, []).append(k)
        return cells

    def node_at(self, p) -> int | None:
        """The road node at ``p`` (the first, within POS_TOL), if any."""
        if not finite(*p):
            return None
        cx, cy = math.floor(p[0] / POS_TOL), math.floor(p[1] / POS_TOL)
        found = [
            k
            for dx in (-1, 0, 1)
            for dy in (-1, 0, 1)
            for k in self._node_cells.get((cx + dx, cy + dy), ())
            if close(p, self.road_nodes[k])
        ]
        return min(found) if found else None

    def metrics(self) -> Metrics:
        """The metrics the legs give."""
        return _metrics(
            self.uav_legs,
            self.ugv_legs,
            self.power_a,
            self.power_g,
            self.idle_power,
        )


def close(a, b, tol=POS_TOL) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= tol


def tclose(a: float, b: float) -> bool:
    return abs(a - b) <= TIME_TOL + REL_TOL * max(abs(a), abs(b))


def finite(*values) -> bool:
    return all(
        isinstance(v, (int, float)) and math.isfinite(v) for v in values
    )


def as_point(p) -> Point:
    x, y = p
    return (float(x), float(y))


def parse(data) -> PlanRecord | str:
    """Read a plan file's contents into a :class:`PlanRecord`, or return
    one line saying why it cannot be read."""
    if isinstance(data, Plan):
        data = data.to_dict()
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        fmt = data.get("format") if isinstance(data, dict) else None
        return f"format is {fmt!r}, not {FORMAT!r}"
    try:
        u, g = data["uav"], data["ugv"]
        road = data.get("road") or {}
        edges = set()
        for i, j in road.get("edges", []):
            edges.update({(int(i), int(j)), (int(j), int(i))})
        return PlanRecord(
            depot=as_point(data["depot"]),
            points=tuple(as_point(p) for p in data["points"]),
            speed_a=float(u["speed"]),
            power_a=float(u["power"]),
            capacity=float(u["capacity"]),
            reserve=float(u.get("reserve", 0)),
            recharge=dict(u["recharge"]),
            speed_g=float(g["speed"]),
            power_g=float(g["power"]),
            idle_power=float(g.get("idle_power", 0.0)),
            uav_legs=tuple(Leg.from_dict(x) for x in data["uav_legs"]),
            ugv_legs=tuple(Leg.from_dict(x) for x in data["ugv_legs"]),
            road_nodes=tuple(as_point(p) for p in road.get("nodes", [])),
            road_edges=frozenset(edges),
            claimed=dict(data.get("metrics") or {}),
        )
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        return f"unreadable plan: {type(exc).__name__} {exc}"
