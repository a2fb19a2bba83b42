"""The rules of a feasible mission, one function each.

Every rule takes a :class:`~uavugv.verify.record.PlanRecord` and returns
the violations it finds, one line each, naming the leg (``uav_legs[4]``)
or point; :data:`RULES` lists them in the order a report shows them.
"""

from __future__ import annotations

from collections.abc import Callable
from itertools import pairwise

from ..model.geometry import polyline_length
from ..model.legs import STATIONARY, UAV_MODES, UGV_MODES, Leg, Mode
from .record import (
    ENERGY_TOL,
    TIME_TOL,
    VISIT_TOL,
    PlanRecord,
    close,
    finite,
    tclose,
)


def vehicles_rule(r: PlanRecord) -> list[str]:
    """Vehicle parameters are finite and positive; a known recharge model."""
    bad = []
    if not finite(
        *r.depot, r.speed_a, r.power_a, r.capacity, r.reserve, r.speed_g
    ):
        bad.append("depot or vehicle parameters are not finite numbers")
    if not (
        r.speed_a > 0 and r.speed_g > 0 and r.capacity > 0 and r.power_a > 0
    ):
        bad.append("speeds, UAV power and capacity must be positive")
    if r.recharge.get("model") not in ("rate", "constant"):
        bad.append(f"unknown recharge model {r.recharge.get('model')!r}")
    return bad


def check_timeline(r: PlanRecord, name: str, legs, modes) -> list[str]:
    """One vehicle's timeline: modes, contiguity, start and end."""
    bad = []
    for k, leg in enumerate(legs):
        where = f"{name}[{k}]"
        if leg.mode not in modes:
            shown = tuple(str(m) for m in modes)
            bad.append(f"{where}: mode {leg.mode!r} is not one of {shown}")
        if not finite(leg.t0, leg.t1) or leg.t1 < leg.t0 - TIME_TOL:
            bad.append(f"{where}: ends ({leg.t1}) before it starts ({leg.t0})")
        if not leg.path or not all(finite(*p) for p in leg.path):
            bad.append(f"{where}: empty or non-finite path")
            continue
        if k == 0:
            if not tclose(leg.t0, 0.0):
                bad.append(f"{where}: starts at t = {leg.t0}, not 0")
            if not close(leg.start, r.depot):
                bad.append(
                    f"{where}: starts at {list(leg.start)}, not at the depot"
                )
        else:
            prev = legs[k - 1]
            if not tclose(leg.t0, prev.t1):
                bad.append(
                    f"{where}: starts at t = {leg.t0:.6f} but the leg "
                    f"before ends at {prev.t1:.6f} (a gap or overlap)"
                )
            if prev.path and not close(leg.start, prev.end):
                bad.append(
                    f"{where}: starts at {list(leg.start)} but the leg "
                    f"before ends at {list(prev.end)} (a teleport)"
                )
        if leg.mode in STATIONARY and len(leg.path) != 1:
            bad.append(f"{where}: a stationary leg needs a one-point path")
    if legs and legs[-1].path and not close(legs[-1].end, r.depot):
        bad.append(
            f"{name}: the last leg ends at {list(legs[-1].end)}, "
            "not at the depot"
        )
    return bad


def timelines_rule(r: PlanRecord) -> list[str]:
    """Both timelines are contiguous from t = 0 at the depot back to it,
    with each vehicle's own modes."""
    if not r.uav_legs or not r.ugv_legs:
        return ["both vehicles need at least one leg"]
    return [
        *check_timeline(r, r.uav_label, r.uav_legs, UAV_MODES),
        *check_timeline(r, r.ugv_label, r.ugv_legs, UGV_MODES),
    ]


def visits_rule(r: PlanRecord) -> list[str]:
    """Every visit names a point on its leg's path; every point is
    visited."""
    return check_visits(
        r.points, ((r.uav_label, r.uav_legs), (r.ugv_label, r.ugv_legs))
    )


def check_visits(points, timelines) -> list[str]:
    """:func:`visits_rule` over ``(label, legs)`` timelines: each visit on
    its leg's path, every one of ``points`` visited by some vehicle."""
    bad = []
    for name, legs in timelines:
        for k, leg in enumerate(legs):
            for i in leg.visits:
                if not 0 <= i < len(points):
                    bad.append(f"{name}[{k}]: visits unknown point {i}")
                elif not any(close(points[i], p, VISIT_TOL) for p in leg.path):
                    bad.append(
                        f"{name}[{k}]: visits point {i}, which is not on "
                        "its path"
                    )
    visited = {i for _, legs in timelines for leg in legs for i in leg.visits}
    missing = [i for i in range(len(points)) if i not in visited]
    if missing:
        head = ", ".join(map(str, missing[:10]))
        more = f" and {len(missing) - 10} more" if len(missing) > 10 else ""
        bad.append(f"points never visited: {head}{more}")
    return bad


def _at_speed(where: str, leg: Leg, speed: float, verb: str) -> list[str]:
    """The leg covers its path at ``speed`` (straight segments)."""
    length = polyline_length(leg.path)
    expected = length / speed
    if tclose(leg.duration, expected):
        return []
    return [
        f"{where}: {verb} {length:.1f} m in {leg.duration:.3f} s, "
        f"not at {speed} m/s ({expected:.3f} s)"
    ]


def drives_rule(r: PlanRecord) -> list[str]:
    """The UGV drives at its speed, on a road network along its edges."""
    bad = []
    for k, leg in enumerate(r.ugv_legs):
        if leg.mode != Mode.DRIVE:
            continue
        where = f"{r.ugv_label}[{k}]"
        bad += _at_speed(where, leg, r.speed_g, "drives")
        if r.has_road:
            bad += _on_road(r, where, leg)
    return bad


def _on_road(r: PlanRecord, where: str, leg: Leg) -> list[str]:
    ks = [r.node_at(p) for p in leg.path]
    if None in ks:
        p = leg.path[ks.index(None)]
        return [f"{where}: drives through {list(p)}, which is no road node"]
    return [
        f"{where}: drives from road node {a} to {b}, which no edge joins"
        for a, b in pairwise(ks)
        if a != b and (a, b) not in r.road_edges
    ]


def _fuelled(r: PlanRecord):
    """(index, leg) of the UAV legs with finite fuel figures."""
    for k, leg in enumerate(r.uav_legs):
        if leg.fuel0 is not None and finite(leg.fuel0, leg.fuel1):
            yield k, leg


def fuel_rule(r: PlanRecord) -> list[str]:
    """The UAV starts full, its fuel is continuous between legs and stays
    between the reserve and the capacity."""
    bad = []
    fuel_prev = None
    for k, leg in enumerate(r.uav_legs):
        where = f"{r.uav_label}[{k}]"
        if leg.fuel0 is None or not finite(leg.fuel0, leg.fuel1):
            bad.append(f"{where}: fuel0 and fuel1 are required numbers")
            continue
        if k == 0 and abs(leg.fuel0 - r.capacity) > ENERGY_TOL:
            bad.append(
                f"{where}: the UAV starts with {leg.fuel0:.1f} J, not "
                f"full ({r.capacity:.1f} J)"
            )
        if fuel_prev is not None and abs(leg.fuel0 - fuel_prev) > ENERGY_TOL:
            bad.append(
                f"{where}: fuel jumps from {fuel_prev:.1f} J to "
                f"{leg.fuel0:.1f} J between legs"
            )
        fuel_prev = leg.fuel1
        for f in (leg.fuel0, leg.fuel1):
            if f < r.reserve - ENERGY_TOL:
                bad.append(
                    f"{where}: fuel {f:.1f} J is below the reserve "
                    f"({r.reserve:.1f} J)"
                )
                break
            if f > r.capacity + ENERGY_TOL:
                bad.append(
                    f"{where}: fuel {f:.1f} J is above the capacity "
                    f"({r.capacity:.1f} J)"
                )
                break
    return bad


def flights_rule(r: PlanRecord) -> list[str]:
    """Flights are straight at the UAV's speed and burn its power."""
    bad = []
    for k, leg in _fuelled(r):
        if leg.mode != Mode.FLY:
            continue
        where = f"{r.uav_label}[{k}]"
        bad += _at_speed(where, leg, r.speed_a, "flies")
        used = r.power_a * leg.duration
        if abs(leg.fuel0 - leg.fuel1 - used) > ENERGY_TOL + 1e-9 * used:
            bad.append(
                f"{where}: fuel falls by {leg.fuel0 - leg.fuel1:.1f} J "
                f"but flying {leg.duration:.1f} s at {r.power_a:.2f} W "
                f"uses {used:.1f} J"
            )
    return bad


def _ride_matches(r: PlanRecord, leg: Leg) -> bool:
    """The ride's path and times are those of consecutive UGV legs."""
    ugv = r.ugv_legs_of(leg)
    start = next((j for j, g in enumerate(ugv) if tclose(g.t0, leg.t0)), None)
    if start is None:
        return False
    path: list = []
    for g in ugv[start:]:
        seg = list(g.path)
        if path and close(path[-1], seg[0]):
            seg = seg[1:]
        path.extend(seg)
        if tclose(g.t1, leg.t1):
            break
        if g.t1 > leg.t1 + TIME_TOL:
            return False
    else:
        return False
    ride = list(leg.path)
    return len(ride) == len(path) and all(
        close(a, b) for a, b in zip(ride, path)
    )


def rides_rule(r: PlanRecord) -> list[str]:
    """A ride uses no fuel and follows the UGV exactly."""
    bad = []
    for k, leg in _fuelled(r):
        if leg.mode != Mode.RIDE:
            continue
        where = f"{r.uav_label}[{k}]"
        if abs(leg.fuel1 - leg.fuel0) > ENERGY_TOL:
            bad.append(f"{where}: fuel changes during a ride")
        if not _ride_matches(r, leg):
            bad.append(
                f"{where}: the ride does not follow the UGV (its path "
                "and times must be those of consecutive UGV legs)"
            )
    return bad


def _ugv_still_at(ugv_legs, place, t0, t1) -> bool:
    """The UGV of ``ugv_legs`` stands at ``place`` during all of [t0, t1]."""
    covered = False
    for leg in ugv_legs:
        if leg.t1 <= t0 + TIME_TOL or leg.t0 >= t1 - TIME_TOL:
            continue
        if leg.mode != Mode.WAIT or not close(leg.start, place):
            return False
        covered = True
    return covered or t1 - t0 <= TIME_TOL


def recharges_rule(r: PlanRecord) -> list[str]:
    """Recharges happen at the depot or on a standing UGV, no faster than
    the recharge model allows."""
    bad = []
    rate = r.recharge.get("model") == "rate"
    for k, leg in _fuelled(r):
        if leg.mode != Mode.RECHARGE:
            continue
        where = f"{r.uav_label}[{k}]"
        place = leg.start
        if not (
            close(place, r.depot)
            or _ugv_still_at(r.ugv_legs_of(leg), place, leg.t0, leg.t1)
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
            power = r.recharge["power"]
            most = float(power) * leg.duration
            if gain > most + ENERGY_TOL + 1e-9 * most:
                bad.append(
                    f"{where}: puts back {gain:.1f} J in "
                    f"{leg.duration:.1f} s, faster than {power} W"
                )
        elif leg.duration < float(r.recharge["time"]) - TIME_TOL:
            bad.append(
                f"{where}: a recharge takes {r.recharge['time']} s, "
                f"this one {leg.duration:.1f} s"
            )
    return bad


def waits_rule(r: PlanRecord) -> list[str]:
    """The UAV waits landed: at the depot or where the UGV stops."""
    bad = []
    for k, leg in _fuelled(r):
        if leg.mode != Mode.WAIT:
            continue
        ugv = r.ugv_legs_of(leg)
        stands = [g.start for g in ugv if g.mode == Mode.WAIT]
        where = f"{r.uav_label}[{k}]"
        if abs(leg.fuel1 - leg.fuel0) > ENERGY_TOL:
            bad.append(f"{where}: fuel changes while waiting")
        place = leg.start
        if not (
            close(place, r.depot)
            or any(close(place, q) for q in stands)
            or _ugv_still_at(ugv, place, leg.t0, leg.t1)
        ):
            bad.append(
                f"{where}: waits at {list(place)}, which is neither the "
                "depot nor a refuel stop (the UAV cannot hover-wait)"
            )
    return bad


def metrics_rule(r: PlanRecord) -> list[str]:
    """The file's metrics are those the legs give."""
    return compare_metrics(r.metrics(), r.claimed)


def compare_metrics(mine, claimed: dict) -> list[str]:
    """Where a file's ``metrics`` differ from those its legs give."""
    bad = []
    for key in ("mission_time", "uav_energy", "ugv_energy", "total_energy"):
        if key not in claimed:
            bad.append(f"metrics.{key} is missing")
            continue
        value, given = getattr(mine, key), claimed[key]
        if not finite(given) or abs(given - value) > (
            1e-6 * max(1.0, abs(value))
        ):
            bad.append(
                f"metrics.{key} is {given!r} but the legs give {value:.6g}"
            )
    return bad


#: Rules that need no legs: run first, on every plan.
BASIC_RULES: tuple[Callable[[PlanRecord], list[str]], ...] = (
    vehicles_rule,
    timelines_rule,
)
#: Rules over the legs: run when both vehicles have some.
LEG_RULES: tuple[Callable[[PlanRecord], list[str]], ...] = (
    visits_rule,
    drives_rule,
    fuel_rule,
    flights_rule,
    rides_rule,
    recharges_rule,
    waits_rule,
    metrics_rule,
)
#: Every rule, in the order their violations are listed.
RULES = BASIC_RULES + LEG_RULES
