"""The plan checker: every rule of MODEL.md, from the plan file alone.

``verify(data)`` takes the contents of a ``uavugv-plan/1`` file (a dict, or
a :class:`~uavugv.plan.Plan`) and returns a :class:`Report` naming each
violation. It shares no code with the planners beyond the metric formulas,
so a planner bug shows up here rather than being repeated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise

from .plan import FORMAT, Leg, Metrics, Plan, compute_metrics

#: Tolerances: positions (m), times (s, plus a relative part), energy (J).
POS_TOL = 1e-3
TIME_TOL = 1e-6
REL_TOL = 1e-9
ENERGY_TOL = 1e-3
#: A visit must lie within this distance of a path vertex (MODEL.md).
VISIT_TOL = 1.0

UAV_MODES = ("fly", "ride", "recharge", "wait")
UGV_MODES = ("drive", "wait")


@dataclass(frozen=True)
class Report:
    """What :func:`verify` found.

    Attributes
    ----------
    violations
        One line per broken rule, naming the leg (``uav_legs[4]``) or point.
    metrics
        The metrics recomputed from the legs (``None`` if unreadable).
    """

    violations: tuple[str, ...]
    metrics: Metrics | None

    @property
    def ok(self) -> bool:
        return not self.violations

    def __str__(self) -> str:
        if self.ok:
            m = self.metrics
            return (
                f"valid: mission {m.mission_time / 60:.1f} min, energy "
                f"{m.total_energy / 1e6:.2f} MJ"
            )
        head = f"{len(self.violations)} violation(s):"
        return "\n".join([head, *(f"  - {v}" for v in self.violations)])


def _close(a, b, tol=POS_TOL) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= tol


def _tclose(a: float, b: float) -> bool:
    return abs(a - b) <= TIME_TOL + REL_TOL * max(abs(a), abs(b))


def _length(path) -> float:
    return sum(math.hypot(q[0] - p[0], q[1] - p[1]) for p, q in pairwise(path))


def _finite(*values) -> bool:
    return all(
        isinstance(v, (int, float)) and math.isfinite(v) for v in values
    )


def verify(data) -> Report:
    """Check a plan against every rule of MODEL.md.

    Parameters
    ----------
    data
        The parsed JSON of a plan file, or a :class:`Plan`. Malformed
        contents give a report naming the problem, never an exception.
    """
    try:
        return _verify(data)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as e:
        return Report((f"unreadable plan: {type(e).__name__} {e}",), None)


def _verify(data) -> Report:
    if isinstance(data, Plan):
        data = data.to_dict()
    bad: list[str] = []
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        fmt = data.get("format") if isinstance(data, dict) else None
        return Report((f"format is {fmt!r}, not {FORMAT!r}",), None)
    try:
        depot = tuple(map(float, data["depot"]))
        points = [tuple(map(float, p)) for p in data["points"]]
        u, g = data["uav"], data["ugv"]
        speed_a, power_a = float(u["speed"]), float(u["power"])
        capacity, reserve = float(u["capacity"]), float(u.get("reserve", 0))
        recharge = u["recharge"]
        speed_g, power_g = float(g["speed"]), float(g["power"])
        idle = float(g.get("idle_power", 0.0))
        uav = [Leg.from_dict(x) for x in data["uav_legs"]]
        ugv = [Leg.from_dict(x) for x in data["ugv_legs"]]
        road = data.get("road")
    except (KeyError, TypeError, ValueError) as exc:
        return Report((f"unreadable plan: {type(exc).__name__} {exc}",), None)
    if not _finite(*depot, speed_a, power_a, capacity, reserve, speed_g):
        bad.append("depot or vehicle parameters are not finite numbers")
    if not (speed_a > 0 and speed_g > 0 and capacity > 0 and power_a > 0):
        bad.append("speeds, UAV power and capacity must be positive")
    if recharge.get("model") not in ("rate", "constant"):
        bad.append(f"unknown recharge model {recharge.get('model')!r}")
    if not uav or not ugv:
        bad.append("both vehicles need at least one leg")
        return Report(tuple(bad), None)

    edges = set()
    nodes: list = []
    if road:
        nodes = [tuple(map(float, p)) for p in road["nodes"]]
        for i, j in road["edges"]:
            edges.add((int(i), int(j)))
            edges.add((int(j), int(i)))

    def node_at(p):
        for k, q in enumerate(nodes):
            if _close(p, q):
                return k
        return None

    def check_timeline(name, legs, modes):
        for k, leg in enumerate(legs):
            where = f"{name}[{k}]"
            if leg.mode not in modes:
                bad.append(f"{where}: mode {leg.mode!r} is not one of {modes}")
            if not _finite(leg.t0, leg.t1) or leg.t1 < leg.t0 - TIME_TOL:
                bad.append(
                    f"{where}: ends ({leg.t1}) before it starts ({leg.t0})"
                )
            if not leg.path or not all(_finite(*p) for p in leg.path):
                bad.append(f"{where}: empty or non-finite path")
                continue
            if k == 0:
                if not _tclose(leg.t0, 0.0):
                    bad.append(f"{where}: starts at t = {leg.t0}, not 0")
                if not _close(leg.start, depot):
                    bad.append(
                        f"{where}: starts at {list(leg.start)}, not "
                        "at the depot"
                    )
            else:
                prev = legs[k - 1]
                if not _tclose(leg.t0, prev.t1):
                    bad.append(
                        f"{where}: starts at t = {leg.t0:.6f} but the leg "
                        f"before ends at {prev.t1:.6f} (a gap or overlap)"
                    )
                if prev.path and not _close(leg.start, prev.end):
                    bad.append(
                        f"{where}: starts at {list(leg.start)} but the leg "
                        f"before ends at {list(prev.end)} (a teleport)"
                    )
            if leg.mode in ("wait", "recharge") and len(leg.path) != 1:
                bad.append(f"{where}: a stationary leg needs a one-point path")
            for i in leg.visits:
                if not 0 <= i < len(points):
                    bad.append(f"{where}: visits unknown point {i}")
                elif not any(
                    _close(points[i], p, VISIT_TOL) for p in leg.path
                ):
                    bad.append(
                        f"{where}: visits point {i}, which is not on its path"
                    )
        if legs and legs[-1].path and not _close(legs[-1].end, depot):
            bad.append(
                f"{name}: the last leg ends at {list(legs[-1].end)}, "
                "not at the depot"
            )

    check_timeline("uav_legs", uav, UAV_MODES)
    check_timeline("ugv_legs", ugv, UGV_MODES)

    # The UGV: speed, roads.
    for k, leg in enumerate(ugv):
        where = f"ugv_legs[{k}]"
        if leg.mode == "drive":
            expected = _length(leg.path) / speed_g
            if not _tclose(leg.duration, expected):
                bad.append(
                    f"{where}: drives {_length(leg.path):.1f} m in "
                    f"{leg.duration:.3f} s, not at {speed_g} m/s "
                    f"({expected:.3f} s)"
                )
            if road:
                ks = [node_at(p) for p in leg.path]
                if None in ks:
                    p = leg.path[ks.index(None)]
                    bad.append(
                        f"{where}: drives through {list(p)}, which is "
                        "no road node"
                    )
                else:
                    for a, b in pairwise(ks):
                        if a != b and (a, b) not in edges:
                            bad.append(
                                f"{where}: drives from road node {a} "
                                f"to {b}, which no edge joins"
                            )

    def ugv_still_at(place, t0, t1) -> bool:
        """The UGV stands at ``place`` during all of [t0, t1]."""
        covered = False
        for leg in ugv:
            if leg.t1 <= t0 + TIME_TOL or leg.t0 >= t1 - TIME_TOL:
                continue
            if leg.mode != "wait" or not _close(leg.start, place):
                return False
            covered = True
        return covered or t1 - t0 <= TIME_TOL

    def ugv_waits_at_some_time(place) -> bool:
        return any(
            leg.mode == "wait" and _close(leg.start, place) for leg in ugv
        )

    def ride_matches(leg) -> bool:
        start = next(
            (j for j, g_ in enumerate(ugv) if _tclose(g_.t0, leg.t0)), None
        )
        if start is None:
            return False
        path: list = []
        j = start
        while j < len(ugv):
            gl = ugv[j]
            seg = list(gl.path)
            if path and _close(path[-1], seg[0]):
                seg = seg[1:]
            path.extend(seg)
            if _tclose(gl.t1, leg.t1):
                break
            if gl.t1 > leg.t1 + TIME_TOL:
                return False
            j += 1
        else:
            return False
        ride = list(leg.path)
        return len(ride) == len(path) and all(
            _close(a, b) for a, b in zip(ride, path)
        )

    # The UAV: fuel, speed, where it may stand.
    rate = recharge.get("model") == "rate"
    fuel_prev = None
    for k, leg in enumerate(uav):
        where = f"uav_legs[{k}]"
        if leg.fuel0 is None or not _finite(leg.fuel0, leg.fuel1):
            bad.append(f"{where}: fuel0 and fuel1 are required numbers")
            continue
        if k == 0 and abs(leg.fuel0 - capacity) > ENERGY_TOL:
            bad.append(
                f"{where}: the UAV starts with {leg.fuel0:.1f} J, not "
                f"full ({capacity:.1f} J)"
            )
        if fuel_prev is not None and abs(leg.fuel0 - fuel_prev) > ENERGY_TOL:
            bad.append(
                f"{where}: fuel jumps from {fuel_prev:.1f} J to "
                f"{leg.fuel0:.1f} J between legs"
            )
        fuel_prev = leg.fuel1
        for f in (leg.fuel0, leg.fuel1):
            if f < reserve - ENERGY_TOL:
                bad.append(
                    f"{where}: fuel {f:.1f} J is below the reserve "
                    f"({reserve:.1f} J)"
                )
                break
            if f > capacity + ENERGY_TOL:
                bad.append(
                    f"{where}: fuel {f:.1f} J is above the capacity "
                    f"({capacity:.1f} J)"
                )
                break
        if leg.mode == "fly":
            expected = _length(leg.path) / speed_a
            if not _tclose(leg.duration, expected):
                bad.append(
                    f"{where}: flies {_length(leg.path):.1f} m in "
                    f"{leg.duration:.3f} s, not at {speed_a} m/s "
                    f"({expected:.3f} s)"
                )
            used = power_a * leg.duration
            if abs(leg.fuel0 - leg.fuel1 - used) > ENERGY_TOL + 1e-9 * used:
                bad.append(
                    f"{where}: fuel falls by {leg.fuel0 - leg.fuel1:.1f} J "
                    f"but flying {leg.duration:.1f} s at {power_a:.2f} W "
                    f"uses {used:.1f} J"
                )
        elif leg.mode == "ride":
            if abs(leg.fuel1 - leg.fuel0) > ENERGY_TOL:
                bad.append(f"{where}: fuel changes during a ride")
            if not ride_matches(leg):
                bad.append(
                    f"{where}: the ride does not follow the UGV (its path "
                    "and times must be those of consecutive UGV legs)"
                )
        elif leg.mode == "recharge":
            place = leg.start
            if not (
                _close(place, depot) or ugv_still_at(place, leg.t0, leg.t1)
            ):
                bad.append(
                    f"{where}: recharges at {list(place)} from "
                    f"t = {leg.t0:.1f} s to {leg.t1:.1f} s with no UGV "
                    "standing there"
                )
            gain = leg.fuel1 - leg.fuel0
            if gain < -ENERGY_TOL:
                bad.append(f"{where}: fuel falls while recharging")
            if rate:
                most = float(recharge["power"]) * leg.duration
                if gain > most + ENERGY_TOL + 1e-9 * most:
                    bad.append(
                        f"{where}: puts back {gain:.1f} J in "
                        f"{leg.duration:.1f} s, faster than "
                        f"{recharge['power']} W"
                    )
            elif leg.duration < float(recharge["time"]) - TIME_TOL:
                bad.append(
                    f"{where}: a recharge takes {recharge['time']} s, "
                    f"this one {leg.duration:.1f} s"
                )
        elif leg.mode == "wait":
            if abs(leg.fuel1 - leg.fuel0) > ENERGY_TOL:
                bad.append(f"{where}: fuel changes while waiting")
            place = leg.start
            if not (
                _close(place, depot)
                or ugv_waits_at_some_time(place)
                or ugv_still_at(place, leg.t0, leg.t1)
            ):
                bad.append(
                    f"{where}: waits at {list(place)}, which is neither the "
                    "depot nor a refuel stop (the UAV cannot hover-wait)"
                )

    visited = {i for leg in (*uav, *ugv) for i in leg.visits}
    missing = [i for i in range(len(points)) if i not in visited]
    if missing:
        head = ", ".join(map(str, missing[:10]))
        more = f" and {len(missing) - 10} more" if len(missing) > 10 else ""
        bad.append(f"points never visited: {head}{more}")

    metrics = compute_metrics(uav, ugv, power_a, power_g, idle)
    claimed = data.get("metrics") or {}
    for key in ("mission_time", "uav_energy", "ugv_energy", "total_energy"):
        if key not in claimed:
            bad.append(f"metrics.{key} is missing")
            continue
        mine = getattr(metrics, key)
        if not _finite(claimed[key]) or abs(claimed[key] - mine) > (
            1e-6 * max(1.0, abs(mine))
        ):
            bad.append(
                f"metrics.{key} is {claimed[key]!r} but the legs "
                f"give {mine:.6g}"
            )
    return Report(tuple(bad), metrics)
