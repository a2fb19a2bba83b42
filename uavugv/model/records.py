"""What the planners record about how a plan was made, as typed values.

Each method records how it made its plan: :class:`PaperDetails`,
:class:`UgvOnlyDetails`, :class:`SplitDetails` (leapfrog, exhaustive
search) or :class:`RendezvousDetails`. They ride on every plan inside its
:class:`~uavugv.model.info.PlanInfo`; views and reports read their
attributes.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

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


@dataclass(frozen=True)
class TeamRecord:
    """One team of a fleet plan: a UGV, its UAVs and their points.

    Attributes
    ----------
    ugv
        The UGV's id.
    uavs
        The ids of the UAVs that flew with it (those left at home
        excluded).
    points
        The point ids the team served.
    method
        How the team's mission was made (``squad``: the paper's mission
        flown by several UAVs; ``best+depot``: helpers on the points near
        the depot; ``best+together``, ``best+turns``, ``best+blocks``: the
        one-UAV mission flown by all, :mod:`uavugv.planners.pairs`;
        ``fast-charged+...``: the same with the mission of a UAV that
        charges ``min(k, c)`` times as fast; ``relay``: two like UAVs
        taking the legs of a meet-anywhere split in turn, one charging
        while the other flies, :mod:`uavugv.planners.relay`;
        ``relay+depot``: two like UAVs in relay on the far points, the
        others helping from the depot, :mod:`uavugv.planners.depot_help`;
        otherwise a one-UAV method).
    mission_time
        When the team was back at the depot, s.
    """

    ugv: str
    uavs: tuple[str, ...]
    points: tuple[int, ...]
    method: str
    mission_time: float

    def to_dict(self) -> dict:
        return {
            "ugv": self.ugv,
            "uavs": list(self.uavs),
            "points": list(self.points),
            "method": self.method,
            "mission_time": self.mission_time,
        }

    @staticmethod
    def from_dict(d: dict) -> TeamRecord:
        return TeamRecord(
            ugv=str(d["ugv"]),
            uavs=tuple(str(u) for u in d["uavs"]),
            points=_ints(d["points"]),
            method=str(d["method"]),
            mission_time=float(d["mission_time"]),
        )


@dataclass(frozen=True)
class FleetDetails:
    """A fleet mission: its teams (:mod:`uavugv.planners.teams`).

    ``stops`` are every team's refuel stops, team by team.
    """

    teams: tuple[TeamRecord, ...]
    stops: tuple[Point, ...] = ()

    def to_dict(self) -> dict:
        return {
            "stops": [list(p) for p in self.stops],
            "teams": [t.to_dict() for t in self.teams],
        }

    @staticmethod
    def from_dict(d: dict) -> FleetDetails:
        return FleetDetails(
            teams=tuple(TeamRecord.from_dict(t) for t in d["teams"]),
            stops=tuple(_point(p) for p in d["stops"]),
        )


Details = (
    PaperDetails
    | UgvOnlyDetails
    | SplitDetails
    | RendezvousDetails
    | FleetDetails
)
