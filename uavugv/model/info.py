"""How a plan was made, as one typed value: :class:`PlanInfo`.

It holds the method's own record (:mod:`uavugv.model.records`), the
candidates ``best`` weighed, the lower bound and the compute time, and it
writes and reads the plan file's ``info`` object, so that layout lives in
one place (:meth:`PlanInfo.to_dict`, :meth:`PlanInfo.from_dict`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from .records import (
    Details,
    FleetDetails,
    PaperDetails,
    Point,
    RendezvousDetails,
    SplitDetails,
    UgvOnlyDetails,
)

#: The keys of ``info`` each kind of details writes.
_DETAIL_KEYS = {
    "stops",
    "stop_sites",
    "ugv_points",
    "tour",
    "subproblems",
    "cover",
    "stop_sets_evaluated",
    "legs",
    "flights_planned",
    "driven",
    "teams",
}


@dataclass(frozen=True)
class Candidate:
    """A plan ``best`` weighed: its method and mission (s, J)."""

    method: str
    mission_time: float
    total_energy: float


@dataclass(frozen=True)
class LowerBound:
    """Lower bounds on any feasible mission's time, s
    (:mod:`uavugv.solvers.bounds`): the farthest point's round trip, the
    UAV's work for the points only it can visit, the tour bound, their
    maximum ``bound`` and, for one UAV and one UGV, the standing bound
    (:mod:`uavugv.solvers.standing`; 0 for fleets and for plan files
    written before it, which have none) and the reach bound
    (:mod:`uavugv.solvers.reach`; 0 in plan files written before it) and
    the arm bound (:mod:`uavugv.solvers.arms`) and the subtree bound
    (:mod:`uavugv.solvers.subtree`; each 0 where it does not apply and in
    plan files written before it)."""

    farthest: float
    work: float
    tour: float
    bound: float
    standing: float = 0.0
    reach: float = 0.0
    arms: float = 0.0
    subtree: float = 0.0

    def to_dict(self) -> dict:
        return {
            "farthest": self.farthest,
            "work": self.work,
            "tour": self.tour,
            "standing": self.standing,
            "reach": self.reach,
            "arms": self.arms,
            "subtree": self.subtree,
            "bound": self.bound,
        }


@dataclass(frozen=True)
class PlanInfo:
    """Everything a plan records about how it was made.

    Attributes
    ----------
    details
        The method's own record (``None`` for a plan read from a file
        whose ``info`` is not one of this project's).
    chosen, candidates
        For ``best``: the method whose plan was kept, and every plan
        weighed.
    lower_bound, gap
        A lower bound on any mission and ``1 - bound / mission_time``.
    compute_time
        Wall time of the planning, s.
    extra
        Fields of a file's ``info`` that none of the above holds, kept so
        that a plan file round-trips.
    """

    details: Details | None = None
    chosen: str | None = None
    candidates: tuple[Candidate, ...] = ()
    lower_bound: LowerBound | None = None
    gap: float | None = None
    compute_time: float | None = None
    extra: dict = field(default_factory=dict)

    @property
    def stops(self) -> tuple[Point, ...]:
        """Refuel stops (or rendezvous) in order, the depot excluded."""
        return () if self.details is None else tuple(self.details.stops)

    def candidate(self, method: str) -> Candidate | None:
        """The candidate of ``method`` that ``best`` weighed, if any."""
        return next((c for c in self.candidates if c.method == method), None)

    def replace(self, **changes) -> PlanInfo:
        """A copy with some fields changed."""
        return replace(self, **changes)

    def to_dict(self) -> dict:
        """The plan file's ``info`` object."""
        out = {} if self.details is None else self.details.to_dict()
        if self.chosen is not None:
            out["chosen"] = self.chosen
            out["candidates"] = {
                c.method: {
                    "mission_time": c.mission_time,
                    "total_energy": c.total_energy,
                }
                for c in self.candidates
            }
        if self.lower_bound is not None:
            out["lower_bound"] = self.lower_bound.to_dict()
        if self.gap is not None:
            out["gap"] = self.gap
        if self.compute_time is not None:
            out["compute_time"] = self.compute_time
        out.update(self.extra)
        return out

    @staticmethod
    def from_dict(d: dict | None) -> PlanInfo:
        """Read a plan file's ``info``; what it cannot type stays in
        ``extra``."""
        d = dict(d or {})
        details = _details_from(d)
        if details is None:
            rest = dict(d)
        else:
            rest = {k: v for k, v in d.items() if k not in _DETAIL_KEYS}
        work = dict(rest)
        try:
            chosen = work.pop("chosen", None)
            if not isinstance(chosen, (str, type(None))):
                raise TypeError("chosen is not a method name")
            candidates = tuple(
                Candidate(
                    str(m), float(c["mission_time"]), float(c["total_energy"])
                )
                for m, c in (work.pop("candidates", None) or {}).items()
            )
            bound = work.pop("lower_bound", None)
            lower = (
                None
                if bound is None
                else LowerBound(
                    float(bound["farthest"]),
                    float(bound.get("work", 0.0)),
                    float(bound["tour"]),
                    float(bound["bound"]),
                    float(bound.get("standing", 0.0)),
                    float(bound.get("reach", 0.0)),
                    float(bound.get("arms", 0.0)),
                    float(bound.get("subtree", 0.0)),
                )
            )
            gap = work.pop("gap", None)
            compute = work.pop("compute_time", None)
        except (KeyError, TypeError, ValueError, AttributeError):
            return PlanInfo(details=details, extra=rest)
        return PlanInfo(
            details=details,
            chosen=None if chosen is None else str(chosen),
            candidates=candidates,
            lower_bound=lower,
            gap=None if gap is None else float(gap),
            compute_time=None if compute is None else float(compute),
            extra=work,
        )


def _details_from(d: dict) -> Details | None:
    """The method's record in an ``info`` dict, or ``None``."""
    try:
        if "teams" in d:
            return FleetDetails.from_dict(d)
        if "subproblems" in d:
            return PaperDetails.from_dict(d)
        if "driven" in d:
            return RendezvousDetails.from_dict(d)
        if isinstance(d.get("tour"), dict):
            return UgvOnlyDetails.from_dict(d)
        if isinstance(d.get("tour"), list) and "stops" in d:
            return SplitDetails.from_dict(d)
    except (KeyError, TypeError, ValueError, AttributeError):
        return None
    return None
