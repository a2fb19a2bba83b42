"""The paper's framework (Alg. 1-3): set cover for the refuel stops, a UGV
tour over them, allocation into subproblems, one E-VRPTW per subproblem,
the two planners exchanging arrival and recharge times.

``paper(ground, ..., method)`` runs it for every stop set the cover
returns (``paper-greedy``: one; ``paper-cp``: every minimum set found)
and keeps the shortest mission; :func:`paper_mission` plans one stop set.
Inside :func:`shared_paper_plans` a mission asked for twice (a fleet's
``best`` asks for the same team's paper mission once inside the one-UAV
``best`` and once for its squad) is planned once.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, replace

import numpy as np

from ..errors import InfeasibleError
from ..model.geometry import points_at
from ..model.ground import Ground
from ..model.mission import Plan
from ..model.records import (
    CoverRecord,
    PaperDetails,
    StopSetRecord,
    SubproblemRecord,
)
from ..model.vehicles import UAV, UGV
from ..solvers.allocation import Subproblem, allocate
from ..solvers.setcover import (
    coverage_matrix,
    cpsat_set_cover,
    greedy_set_cover,
)
from ..solvers.sorties import SortiePlan, solve_sorties
from ..solvers.tour import TourResult, solve_tour
from .options import Budget, PlannerOptions
from .timeline import MissionBuilder

#: The plans of the innermost :func:`shared_paper_plans` block, or None.
_SHARED: ContextVar[dict | None] = ContextVar("shared_paper", default=None)


@contextmanager
def shared_paper_plans() -> Iterator[None]:
    """Within this block, :func:`paper` plans each mission once: the same
    scenario object, vehicles, options and method give the plan made the
    first time (the framework is deterministic, so it is the plan a second
    run would make). A context variable, so concurrent threads each have
    their own."""
    token = _SHARED.set({})
    try:
        yield
    finally:
        _SHARED.reset(token)


def paper(
    ground: Ground,
    uav: UAV,
    ugv: UGV,
    options: PlannerOptions,
    budget: Budget,
    method: str,
) -> Plan:
    """The shortest paper-framework mission over the cover's stop sets
    (planned once per :func:`shared_paper_plans` block)."""
    shared = _SHARED.get()
    if shared is None:
        return _paper(ground, uav, ugv, options, budget, method)
    # Keyed by the scenario's id: the scenario is kept beside its plan, so
    # that no other scenario can take that id within the block.
    key = (id(ground.scenario), uav, ugv, options, method)
    if key not in shared:
        plan = _paper(ground, uav, ugv, options, budget, method)
        shared[key] = (ground.scenario, plan)
    return shared[key][1]


def _paper(ground, uav, ugv, options, budget, method) -> Plan:
    cover = coverage_matrix(ground, uav.coverage_radius * (1 - 1e-8))
    if method == "paper-greedy":
        result = greedy_set_cover(cover)
    else:
        result = cpsat_set_cover(
            cover,
            time_limit=budget.cap(options.cover.time_limit),
            work_limit=options.cover.work_limit,
            max_solutions=options.cover.max_sets,
        )
    best: Plan | None = None
    evaluated = []
    for stops in result.alternatives:
        if best is not None and budget.left() <= 0:
            break
        candidate = paper_mission(
            ground, stops, cover, uav, ugv, options, budget, method
        )
        m = candidate.metrics
        evaluated.append(
            StopSetRecord(
                tuple(int(s) for s in stops), m.mission_time, m.total_energy
            )
        )
        if best is None or (m.mission_time, m.total_energy) < (
            best.metrics.mission_time,
            best.metrics.total_energy,
        ):
            best = candidate
    assert best is not None
    record = CoverRecord(
        method=result.method,
        size=int(result.size),
        optimal=bool(result.optimal),
        complete=bool(result.complete),
        sets_found=len(result.alternatives),
        seconds=float(result.seconds),
    )
    details = replace(
        best.info.details, cover=record, stop_sets_evaluated=tuple(evaluated)
    )
    return best.replace(info=best.info.replace(details=details))


@dataclass(frozen=True)
class _UgvPlan:
    """The UGV's side of one stop set: the tour, its drives, the points
    it passes over, and the subproblems left for the UAV."""

    order: list[int]
    drives: dict
    ugv_visited: set[int]
    subproblems: tuple[Subproblem, ...]
    tour: TourResult


def _ugv_plan(ground, stops, cover, options, budget) -> _UgvPlan:
    stops = list(stops)
    tour = solve_tour(
        ground.distances[np.ix_(stops, stops)],
        time_limit=budget.cap(options.tour.time_limit),
        solution_limit=options.tour.solution_limit,
    )
    order = [stops[k] for k in tour.order]
    legs = list(zip(order, [*order[1:], 0]))
    drives = {(a, b): ground.drive(a, b) for a, b in legs if a != b}
    scenario = ground.scenario
    ugv_visited = set(points_at(scenario.points, scenario.depot))
    for _, visits in drives.values():
        ugv_visited.update(visits)
    subproblems = allocate(order, cover, sorted(ugv_visited))
    return _UgvPlan(order, drives, ugv_visited, subproblems, tour)


def paper_mission(
    ground: Ground,
    stops,
    cover: np.ndarray,
    uav: UAV,
    ugv: UGV,
    options: PlannerOptions,
    budget: Budget,
    method: str = "paper-cp",
) -> Plan:
    """The paper's mission for one stop set (Alg. 2 and 3).

    The UGV tours the stops; at each it waits until the UAV has finished
    its subproblem (landed, round trips flown, recharged to full); then both
    go on, and after the last stop the UAV rides home on the UGV.
    """
    scenario = ground.scenario
    ugv_plan = _ugv_plan(ground, stops, cover, options, budget)
    builder = MissionBuilder(scenario.depot, uav, ugv)
    at_depot = points_at(scenario.points, scenario.depot)
    if ugv_plan.ugv_visited & set(at_depot):
        builder.ugv_visit_here(at_depot)
    report = []
    subproblems = ugv_plan.subproblems
    for n, sp in enumerate(subproblems):
        flights = _solve_subproblem(
            ground, sp, n == 0, uav, ugv, options, budget
        )
        last_at_depot = n == len(subproblems) - 1 and sp.destination == 0
        report.append(
            _fly_subproblem(
                builder,
                ground,
                sp,
                flights,
                ugv_plan.drives,
                last_at_depot,
                options.allow_ride,
            )
        )
    _return_home(builder, ground, ugv_plan, uav, options.allow_ride)
    order = ugv_plan.order
    details = PaperDetails(
        stops=tuple(
            (float(ground.sites[s][0]), float(ground.sites[s][1]))
            for s in order[1:]
        ),
        stop_sites=tuple(int(s) for s in order),
        ugv_points=tuple(sorted(int(i) for i in ugv_plan.ugv_visited)),
        tour=ugv_plan.tour.record(),
        subproblems=tuple(report),
    )
    return builder.to_plan(scenario, method, details)


def _solve_subproblem(ground, sp, first, uav, ugv, options, budget):
    """The E-VRPTW of one subproblem (:func:`solve_sorties`)."""
    sites = ground.sites
    return solve_sorties(
        tuple(sites[sp.origin]),
        tuple(sites[sp.destination]),
        ground.scenario.points[list(sp.points)],
        sp.points,
        drive_time=ground.distances[sp.origin, sp.destination] / ugv.speed,
        uav=uav,
        allow_ride=options.allow_ride,
        origin_sorties=(first and sp.origin == 0),
        time_limit=budget.cap(options.sortie.time_limit),
        solution_limit=options.sortie.solution_limit,
    )


def _fly_subproblem(
    builder: MissionBuilder,
    ground: Ground,
    sp: Subproblem,
    flights: SortiePlan,
    drives: dict,
    last_at_depot: bool,
    allow_ride: bool,
) -> SubproblemRecord:
    """Append one subproblem's legs (Alg. 3); returns its record."""
    points = ground.scenario.points
    o_xy = tuple(ground.sites[sp.origin])
    d_xy = tuple(ground.sites[sp.destination])
    path, visits = drives.get((sp.origin, sp.destination), ([o_xy, d_xy], []))
    for route in flights.origin_sorties:
        builder.uav_fly([o_xy, *(points[i] for i in route), o_xy], route)
        builder.uav_recharge()
    builder.ugv_wait_until(builder.uav_time)
    builder.uav_wait_until(builder.ugv_time)
    if sp.origin != sp.destination:
        t0, t1 = builder.ugv_drive(path, visits)
    else:
        t0 = t1 = builder.ugv_time
    rides = allow_ride and not flights.first and t1 > t0
    if rides:
        builder.uav_ride(t0, t1)
    elif sp.origin != sp.destination or flights.first:
        route = flights.first
        builder.uav_fly([o_xy, *(points[i] for i in route), d_xy], route)
        builder.uav_wait_until(t1)
        if not (last_at_depot and not flights.sorties):
            builder.uav_recharge()
    for k, route in enumerate(flights.sorties):
        builder.uav_fly([d_xy, *(points[i] for i in route), d_xy], route)
        if not (last_at_depot and k == len(flights.sorties) - 1):
            builder.uav_recharge()
    builder.ugv_wait_until(builder.uav_time)
    return SubproblemRecord(
        origin=(float(o_xy[0]), float(o_xy[1])),
        destination=(float(d_xy[0]), float(d_xy[1])),
        points=tuple(int(i) for i in sp.points),
        first=tuple(flights.first),
        origin_sorties=tuple(tuple(r) for r in flights.origin_sorties),
        sorties=tuple(tuple(r) for r in flights.sorties),
        ride=bool(rides),
        status=flights.status,
        seconds=float(flights.seconds),
    )


def _return_home(builder, ground, ugv_plan, uav, allow_ride) -> None:
    """After the last stop: the UGV drives home, the UAV rides (or flies)."""
    last = ugv_plan.order[-1]
    if last == 0:
        return
    path, visits = ugv_plan.drives[(last, 0)]
    t0, t1 = builder.ugv_drive(path, visits)
    if allow_ride:
        builder.uav_ride(t0, t1)
        return
    depot = ground.scenario.depot
    if math.dist(ground.sites[last], depot) > uav.range:
        raise InfeasibleError(
            "with riding off the UAV cannot fly home from the last "
            "stop: allow riding"
        )
    builder.uav_fly([tuple(ground.sites[last]), depot])
