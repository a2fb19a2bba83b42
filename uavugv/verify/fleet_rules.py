"""The verifier's fleet rules (``uavugv-plan/2``).

A fleet plan is read into a :class:`FleetRecord`: one
:class:`~uavugv.verify.record.PlanRecord` per UAV, whose ``ugvs`` map every
UGV's timeline, so that each of the single-vehicle rules checks the UAV's
rides, recharges and landed waits against the UGV each leg names, and one
per UGV for its drives. On top of them, the rules only a fleet has:

- every UAV leg that rides, recharges or waits names a UGV of the fleet,
  or ``null`` at the depot (a ride always names one);
- at no instant do more UAVs recharge on a UGV than it has ``chargers``,
  or ride on it than it may ``carry`` (the depot charges any number);
- every point is visited by some vehicle; the metrics are the fleet's.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..model.fleet import FLEET_FORMAT, Fleet, fleet_metrics
from ..model.legs import (
    UAV_MODES,
    UGV_MODES,
    Leg,
    Metrics,
    Mode,
    most_at_once,
)
from ..model.mission import uav_from_dict, ugv_from_dict
from .record import TIME_TOL, PlanRecord, as_point, close, finite
from .rules import (
    check_timeline,
    check_visits,
    compare_metrics,
    drives_rule,
    flights_rule,
    fuel_rule,
    recharges_rule,
    rides_rule,
    vehicles_rule,
    waits_rule,
)


@dataclass(frozen=True)
class FleetRecord:
    """A fleet plan as the verifier reads it.

    Attributes
    ----------
    uavs, ugvs
        Vehicle id -> a :class:`~uavugv.verify.record.PlanRecord` of that
        vehicle (a UAV's with every UGV's timeline in ``ugvs``; a UGV's with no
        UAV legs).
    chargers, carry
        Per UGV id, as the file gives them.
    fleet
        The vehicles, to recompute the metrics.
    """

    uavs: dict[str, PlanRecord]
    ugvs: dict[str, PlanRecord]
    chargers: dict[str, int]
    carry: dict[str, int]
    fleet: Fleet | None
    claimed: dict

    def metrics(self) -> Metrics:
        legs = {v: r.uav_legs for v, r in self.uavs.items()}
        legs |= {v: r.ugv_legs for v, r in self.ugvs.items()}
        return fleet_metrics(self.fleet, legs)


def parse_fleet(data: dict) -> FleetRecord | str:
    """Read a ``uavugv-plan/2`` file, or return why it cannot be read."""
    try:
        uavs, ugvs, legs = data["uavs"], data["ugvs"], data["legs"]
        if not isinstance(legs, dict):
            return "legs must map each vehicle id to its legs"
        ids = [str(v["id"]) for v in (*uavs, *ugvs)]
        if len(set(ids)) != len(ids):
            return f"vehicle ids repeat: {ids}"
        if not uavs or not ugvs:
            return "a fleet plan needs at least one UAV and one UGV"
        missing = [v for v in ids if v not in legs]
        if missing:
            return f"no legs for {', '.join(missing)}"
        timelines = {v: tuple(Leg.from_dict(x) for x in legs[v]) for v in ids}
        road = data.get("road") or {}
        edges = set()
        for i, j in road.get("edges", []):
            edges.update({(int(i), int(j)), (int(j), int(i))})
        ugv_legs = {str(g["id"]): timelines[str(g["id"])] for g in ugvs}
        base = dict(
            depot=as_point(data["depot"]),
            points=tuple(as_point(p) for p in data["points"]),
            road_nodes=tuple(as_point(p) for p in road.get("nodes", [])),
            road_edges=frozenset(edges),
            claimed=dict(data.get("metrics") or {}),
        )
        by_uav = {}
        for u in uavs:
            vid = str(u["id"])
            by_uav[vid] = _record(
                base, u, ugvs[0], timelines[vid], (), vid, ugv_legs
            )
        by_ugv = {}
        for g in ugvs:
            vid = str(g["id"])
            by_ugv[vid] = _record(
                base, uavs[0], g, (), timelines[vid], vid, {}
            )
        return FleetRecord(
            uavs=by_uav,
            ugvs=by_ugv,
            chargers={str(g["id"]): g.get("chargers", 1) for g in ugvs},
            carry={str(g["id"]): g.get("carry", len(uavs)) for g in ugvs},
            fleet=_fleet_or_none(uavs, ugvs),
            claimed=base["claimed"],
        )
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        return f"unreadable plan: {type(exc).__name__} {exc}"


def _record(base, u, g, uav_legs, ugv_legs, vid, ugvs) -> PlanRecord:
    return PlanRecord(
        **base,
        speed_a=float(u["speed"]),
        power_a=float(u["power"]),
        capacity=float(u["capacity"]),
        reserve=float(u.get("reserve", 0)),
        recharge=dict(u["recharge"]),
        speed_g=float(g["speed"]),
        power_g=float(g["power"]),
        idle_power=float(g.get("idle_power", 0.0)),
        uav_legs=uav_legs,
        ugv_legs=ugv_legs,
        uav_label=f"legs.{vid}",
        ugv_label=f"legs.{vid}",
        ugvs=ugvs,
    )


def _fleet_or_none(uavs, ugvs) -> Fleet | None:
    """The fleet, for the metrics; ``None`` if its numbers are unusable
    (the vehicle rules report why)."""
    try:
        return Fleet(
            tuple(uav_from_dict(u) for u in uavs),
            tuple(ugv_from_dict(g) for g in ugvs),
        )
    except (ValueError, TypeError, KeyError):
        return None


def fleet_vehicles_rule(f: FleetRecord) -> list[str]:
    """Every vehicle's parameters are usable; chargers and carry are
    whole numbers of at least 1."""
    bad = []
    for vid, r in f.uavs.items():
        bad += [f"{vid}: {b}" for b in vehicles_rule(r)]
    for vid, r in f.ugvs.items():
        if not (finite(r.speed_g, r.power_g) and r.speed_g > 0):
            bad.append(f"{vid}: speed must be a positive number")
        for name, table in (("chargers", f.chargers), ("carry", f.carry)):
            v = table[vid]
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                bad.append(f"{vid}: {name} must be a whole number >= 1")
    return bad


def fleet_timelines_rule(f: FleetRecord) -> list[str]:
    """Each vehicle's timeline is contiguous from t = 0 at the depot back
    to it, with its own modes."""
    bad = []
    for vid, r in f.uavs.items():
        if not r.uav_legs:
            bad.append(f"{vid} needs at least one leg")
        bad += check_timeline(r, r.uav_label, r.uav_legs, UAV_MODES)
    for vid, r in f.ugvs.items():
        if not r.ugv_legs:
            bad.append(f"{vid} needs at least one leg")
        bad += check_timeline(r, r.ugv_label, r.ugv_legs, UGV_MODES)
    return bad


def ugv_names_rule(f: FleetRecord) -> list[str]:
    """A UAV leg that rides, recharges or waits names a UGV of the fleet,
    or ``null`` at the depot; a ride always names one."""
    bad = []
    for r in f.uavs.values():
        for k, leg in enumerate(r.uav_legs):
            if leg.mode not in (Mode.RIDE, Mode.RECHARGE, Mode.WAIT):
                continue
            where = f"{r.uav_label}[{k}]"
            if leg.ugv is None:
                if leg.mode == Mode.RIDE:
                    bad.append(f'{where}: a ride must name its UGV ("ugv")')
                elif leg.path and not close(leg.start, r.depot):
                    bad.append(
                        f"{where}: {leg.mode} away from the depot names no "
                        'UGV ("ugv": null is for the depot)'
                    )
            elif leg.ugv not in f.ugvs:
                bad.append(f"{where}: names UGV {leg.ugv!r}, not in the fleet")
    return bad


def _capacity_rule(f: FleetRecord, mode: Mode, table, verb, noun):
    bad = []
    for gid in f.ugvs:
        spans = [
            (leg.t0, leg.t1)
            for r in f.uavs.values()
            for leg in r.uav_legs
            if leg.mode == mode and leg.ugv == gid
        ]
        most, t0, t1 = most_at_once(spans, TIME_TOL)
        limit = table[gid]
        if isinstance(limit, int) and most > limit:
            bad.append(
                f"{gid}: {most} UAVs {verb} on it at once (t = {t0:.1f} s to "
                f"{t1:.1f} s) but it has {limit} {noun}"
            )
    return bad


def chargers_rule(f: FleetRecord) -> list[str]:
    """At most ``chargers`` UAVs recharge on a UGV at any instant."""
    return _capacity_rule(
        f, Mode.RECHARGE, f.chargers, "recharge", "charger(s)"
    )


def carry_rule(f: FleetRecord) -> list[str]:
    """At most ``carry`` UAVs ride on a UGV at any instant."""
    return _capacity_rule(f, Mode.RIDE, f.carry, "ride", "seat(s) (carry)")


def fleet_visits_rule(f: FleetRecord) -> list[str]:
    """Every visit on its leg's path; every point visited by a vehicle."""
    some = next(iter(f.uavs.values()))
    timelines = [(r.uav_label, r.uav_legs) for r in f.uavs.values()]
    timelines += [(r.ugv_label, r.ugv_legs) for r in f.ugvs.values()]
    return check_visits(some.points, timelines)


def fleet_metrics_rule(f: FleetRecord) -> list[str]:
    """The file's metrics are those the legs give (the fleet's sums)."""
    if f.fleet is None:
        return []
    return compare_metrics(f.metrics(), f.claimed)


#: Single-vehicle rules run on each UAV's record.
UAV_RULES = (fuel_rule, flights_rule, rides_rule, recharges_rule, waits_rule)
#: Fleet rules over the legs, in report order.
FLEET_LEG_RULES = (
    ugv_names_rule,
    chargers_rule,
    carry_rule,
    fleet_visits_rule,
)


def fleet_findings(f: FleetRecord) -> tuple[list[str], bool]:
    """Every fleet rule's violations, and whether the legs were complete
    enough to check the metrics."""
    bad = fleet_vehicles_rule(f) + fleet_timelines_rule(f)
    if any(not r.uav_legs for r in f.uavs.values()) or any(
        not r.ugv_legs for r in f.ugvs.values()
    ):
        return bad, False
    for rule in FLEET_LEG_RULES[:1]:
        bad += rule(f)
    for r in f.ugvs.values():
        bad += drives_rule(r)
    for r in f.uavs.values():
        for rule in UAV_RULES:
            bad += rule(r)
    for rule in FLEET_LEG_RULES[1:]:
        bad += rule(f)
    bad += fleet_metrics_rule(f)
    return bad, f.fleet is not None


def is_fleet(data) -> bool:
    return isinstance(data, dict) and data.get("format") == FLEET_FORMAT
