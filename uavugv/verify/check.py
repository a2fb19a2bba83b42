"""``verify(data) -> Report``: parse, then run every rule."""

from __future__ import annotations

from dataclasses import dataclass

from ..model.legs import Metrics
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
        The parsed JSON of a plan file, or a :class:`Plan`. Malformed
        contents give a report naming the problem, never an exception.
    """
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
