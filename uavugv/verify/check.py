"""``verify(data) -> Report``: parse, then run every rule."""

from __future__ import annotations

from dataclasses import dataclass

from ..model.fleet import FleetPlan
from ..model.legs import Metrics
from .fleet_rules import fleet_findings, is_fleet, parse_fleet
from .record import parse
from .rules import BASIC_RULES, LEG_RULES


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


def verify(data) -> Report:
    """Check a plan against every rule of a feasible mission.

    Parameters
    ----------
    data
        The parsed JSON of a plan file (``uavugv-plan/1`` or ``/2``), or a
        :class:`~uavugv.model.mission.Plan` or
        :class:`~uavugv.model.fleet.FleetPlan`. Malformed contents give a
        report naming the problem, never an exception.
    """
    if isinstance(data, FleetPlan):
        data = data.to_dict()
    if is_fleet(data):
        return _verify_fleet(data)
    record = parse(data)
    if isinstance(record, str):
        return Report((record,), None)
    bad: list[str] = []
    try:
        for rule in BASIC_RULES:
            bad += rule(record)
        if not record.uav_legs or not record.ugv_legs:
            return Report(tuple(bad), None)
        for rule in LEG_RULES:
            bad += rule(record)
        return Report(tuple(bad), record.metrics())
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as e:
        return Report((f"unreadable plan: {type(e).__name__} {e}",), None)


def _verify_fleet(data: dict) -> Report:
    """:func:`verify` for ``uavugv-plan/2``
    (:mod:`uavugv.verify.fleet_rules`)."""
    record = parse_fleet(data)
    if isinstance(record, str):
        return Report((record,), None)
    try:
        bad, complete = fleet_findings(record)
        return Report(tuple(bad), record.metrics() if complete else None)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as e:
        return Report((f"unreadable plan: {type(e).__name__} {e}",), None)
