"""What the planners record about how a plan was made, as typed values.

A :class:`PlanInfo` rides on every :class:`~uavugv.model.mission.Plan`:
the method's own record (:class:`PaperDetails`, :class:`UgvOnlyDetails`
or :class:`SplitDetails`), the candidates ``best`` weighed, the lower
bound and the compute time. Views and reports read these attributes; the
plan file's ``info`` object is written and read here and nowhere else
(:meth:`PlanInfo.to_dict`, :meth:`PlanInfo.from_dict`), so its layout
lives in one place.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

Point = tuple[float, float]
Route = tuple[int, ...]


def _ints(values) -> tuple[int, ...]:
    return tuple(int(v) for v in values)


def _point(value) -> Point:
    x, y = value
    return (float(x), float(y))


@dataclass(frozen=True)
class TourRecord:
    """How a tour was solved: ``method`` (``held-karp`` or ``routing``),
    whether it is proven ``optimal``, and the wall time, s."""

    method: str
    optimal: bool
    seconds: float

    def to_dict(self) -> dict:
        return {
            "method": self.method,
            "optimal": self.optimal,
            "seconds": self.seconds,
        }

    @staticmethod
    def from_dict(d: dict) -> TourRecord:
        return TourRecord(
            str(d["method"]), bool(d["optimal"]), float(d["seconds"])
        )


@dataclass(frozen=True)
class CoverRecord:
    """How the refuel stops were chosen (set cover).

    Attributes
    ----------
    method
        ``greedy`` or ``cp-sat``.
    size
        Stops in a cover, the depot included.
    optimal, complete
        Whether the size is proven minimum; whether every minimum set was
        enumerated.
    sets_found
        How many stop sets were found (and planned).
    seconds
        Wall time.
    """

    method: str
    size: int
    optimal: bool
    complete: bool
    sets_found: int
    seconds: float

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}

    @staticmethod
    def from_dict(d: dict) -> CoverRecord:
        return CoverRecord(
            str(d["method"]),
            int(d["size"]),
            bool(d["optimal"]),
            bool(d["complete"]),
            int(d["sets_found"]),
            float(d["seconds"]),
        )


@dataclass(frozen=True)
class StopSetRecord:
    """One stop set the paper's framework planned: its ``sites`` and the
    mission it gave (s, J)."""

    sites: tuple[int, ...]
    mission_time: float
    total_energy: float

    def to_dict(self) -> dict:
        return {
            "sites": list(self.sites),
            "mission_time": self.mission_time,
            "total_energy": self.total_energy,
        }

    @staticmethod
    def from_dict(d: dict) -> StopSetRecord:
        return StopSetRecord(
            _ints(d["sites"]),
            float(d["mission_time"]),
            float(d["total_energy"]),
        )


@dataclass(frozen=True)
class SubproblemRecord:
    """One subproblem of the paper's framework, as solved.

    Attributes
    ----------
    origin, destination
        The stops O and D, (x, y) m.
    points
        The points allocated to the UAV.
    first
        Points flown on the way from O to D (empty: a ride).
    origin_sorties, sorties
        Round trips out of O (the depot only) and out of D.
    ride
        Whether the UAV rode on the UGV from O to D.
    status, seconds
        The E-VRPTW solver's status and wall time.
    """

    origin: Point
    destination: Point
    points: Route
    first: Route
    origin_sorties: tuple[Route, ...]
    sorties: tuple[Route, ...]
    ride: bool
    status: str
    seconds: float

    @property
    def flights(self) -> int:
        """Flights in this subproblem (the first counted if it visits)."""
        return bool(self.first) + len(self.origin_sorties) + len(self.sorties)

    def to_dict(self) -> dict:
        return {
            "origin": list(self.origin),
            "destination": list(self.destination),
            "points": list(self.points),
            "first": list(self.first),
            "origin_sorties": [list(r) for r in self.origin_sorties],
            "sorties": [list(r) for r in self.sorties],
            "ride": self.ride,
            "status": self.status,
            "seconds": self.seconds,
        }

    @staticmethod
    def from_dict(d: dict) -> SubproblemRecord:
        return SubproblemRecord(
            origin=_point(d["origin"]),
            destination=_point(d["destination"]),
            points=_ints(d["points"]),
            first=_ints(d["first"]),
            origin_sorties=tuple(_ints(r) for r in d["origin_sorties"]),
            sorties=tuple(_ints(r) for r in d["sorties"]),
            ride=bool(d["ride"]),
            status=str(d["status"]),
            seconds=float(d["seconds"]),
        )


@dataclass(frozen=True)
class PaperDetails:
    """The paper's framework (``paper-greedy``, ``paper-cp``): the stop
    set kept, its tour and subproblems, and every stop set weighed.

    Attributes
    ----------
    stops
        Refuel stops in the UGV's order, the depot excluded.
    stop_sites
        Their site indices, the depot (0) first.
    ugv_points
        Points the UGV visits on its way (left out of the subproblems).
    tour, subproblems, cover, stop_sets_evaluated
        See :class:`TourRecord`, :class:`SubproblemRecord`,
        :class:`CoverRecord`, :class:`StopSetRecord`.
    """

    stops: tuple[Point, ...]
    stop_sites: tuple[int, ...]
    ugv_points: tuple[int, ...]
    tour: TourRecord
    subproblems: tuple[SubproblemRecord, ...]
    cover: CoverRecord | None = None
    stop_sets_evaluated: tuple[StopSetRecord, ...] = ()

    def to_dict(self) -> dict:
        out = {
            "stops": [list(p) for p in self.stops],
            "stop_sites": list(self.stop_sites),
            "ugv_points": list(self.ugv_points),
            "tour": self.tour.to_dict(),
            "subproblems": [sp.to_dict() for sp in self.subproblems],
        }
        if self.cover is not None:
            out["cover"] = self.cover.to_dict()
            out["stop_sets_evaluated"] = [
                e.to_dict() for e in self.stop_sets_evaluated
            ]
        return out

    @staticmethod
    def from_dict(d: dict) -> PaperDetails:
        cover = d.get("cover")
        return PaperDetails(
            stops=tuple(_point(p) for p in d["stops"]),
            stop_sites=_ints(d["stop_sites"]),
            ugv_points=_ints(d["ugv_points"]),
            tour=TourRecord.from_dict(d["tour"]),
            subproblems=tuple(
                SubproblemRecord.from_dict(x) for x in d["subproblems"]
            ),
            cover=None if cover is None else CoverRecord.from_dict(cover),
            stop_sets_evaluated=tuple(
                StopSetRecord.from_dict(x)
                for x in d.get("stop_sets_evaluated", [])
            ),
        )


@dataclass(frozen=True)
class UgvOnlyDetails:
    """The UGV-only baseline: its tour (no stops)."""

    tour: TourRecord
    stops: tuple[Point, ...] = ()

    def to_dict(self) -> dict:
        return {"stops": [], "tour": self.tour.to_dict()}

    @staticmethod
    def from_dict(d: dict) -> UgvOnlyDetails:
        return UgvOnlyDetails(TourRecord.from_dict(d["tour"]))


@dataclass(frozen=True)
class SplitDetails:
    """A split giant tour (leapfrog, exhaustive search).

    Attributes
    ----------
    stops
        Rendezvous where a flight ends, in order, the depot excluded.
    order
        The giant tour: point ids in visiting order.
    legs
        The split: (i, j) positions in ``[depot, *order, depot]``; the UGV
        drives from i to j while the UAV flies the points between (or
        rides). ``None`` where the search does not record it.
    flights_planned
        Flights the split asked for.
    """

    stops: tuple[Point, ...]
    order: tuple[int, ...]
    legs: tuple[tuple[int, int], ...] | None = None
    flights_planned: int | None = None

    def to_dict(self) -> dict:
        out = {
            "stops": [list(p) for p in self.stops],
            "tour": list(self.order),
        }
        if self.legs is not None:
            out["legs"] = [[i, j] for i, j in self.legs]
        if self.flights_planned is not None:
            out["flights_planned"] = self.flights_planned
        return out

    @staticmethod
    def from_dict(d: dict) -> SplitDetails:
        legs = d.get("legs")
        flights = d.get("flights_planned")
        return SplitDetails(
            stops=tuple(_point(p) for p in d["stops"]),
            order=_ints(d["tour"]),
            legs=None if legs is None else tuple(_ints(x) for x in legs),
            flights_planned=None if flights is None else int(flights),
        )


@dataclass(frozen=True)
class RendezvousDetails:
    """A meet-anywhere mission (:mod:`uavugv.planners.rendezvous`).

    Attributes
    ----------
    stops
        Where the UAV landed on the UGV after each flight, in order, the
        depot excluded: road nodes (of the split road) or places.
    order
        The giant tour: point ids in visiting order.
    driven
        The points the UGV visited itself; the UAV flew the others.
    flights_planned
        Flights the split asked for.
    """

    stops: tuple[Point, ...]
    order: tuple[int, ...]
    driven: tuple[int, ...]
    flights_planned: int

    def to_dict(self) -> dict:
        return {
            "stops": [list(p) for p in self.stops],
            "tour": list(self.order),
            "driven": list(self.driven),
            "flights_planned": self.flights_planned,
        }

    @staticmethod
    def from_dict(d: dict) -> RendezvousDetails:
        return RendezvousDetails(
            stops=tuple(_point(p) for p in d["stops"]),
            order=_ints(d["tour"]),
            driven=_ints(d["driven"]),
            flights_planned=int(d["flights_planned"]),
        )


Details = PaperDetails | UgvOnlyDetails | SplitDetails | RendezvousDetails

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
    tour bound, and their maximum ``bound``."""

    farthest: float
    tour: float
    bound: float

    def to_dict(self) -> dict:
        return {
            "farthest": self.farthest,
            "tour": self.tour,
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
                    float(bound["tour"]),
                    float(bound["bound"]),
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
