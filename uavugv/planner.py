"""The planners: the paper's framework (Alg. 3) and the UGV-only baseline.

``plan(scenario, method=...) -> Plan`` is the one entry point. Methods:

``paper-greedy``
    Greedy set cover (Alg. 1) for the stops, a shortest UGV tour over them,
    allocation, one E-VRPTW per subproblem, the UAV and UGV planners
    exchanging arrival and recharge times (Alg. 2 and 3).
``paper-cp``
    The same with CP-SAT set cover (Eq. 3-7): every minimum stop set found
    (up to ``max_cover_sets``) is planned and the shortest mission kept.
``ugv-only``
    The baseline: the UGV drives a shortest tour through every point, the
    UAV stays at the depot.
``best`` (the default of ``uavugv plan``)
    The shortest mission among ``ugv-only``, ``paper-cp`` and the leapfrog
    planner (:mod:`uavugv.leapfrog`): never worse than any of them.

Every plan carries a lower bound on the mission time
(:mod:`uavugv.bounds`) and its gap, in ``plan.info``.
"""

from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, replace

import numpy as np

from .allocation import allocate
from .bounds import mission_lower_bound
from .errors import InfeasibleError, InputError
from .ground import Ground
from .leapfrog import leapfrog
from .plan import Plan
from .scenario import SAME_PLACE, Scenario
from .setcover import coverage_matrix, cpsat_set_cover, greedy_set_cover
from .sorties import solve_sorties
from .timeline import MissionBuilder
from .tour import clear_tour_cache, solve_tour
from .vehicles import UAV, UGV

METHODS = ("ugv-only", "paper-greedy", "paper-cp", "best")


@dataclass(frozen=True)
class PlannerOptions:
    """Budgets and switches of the planners.

    Parameters
    ----------
    time_limit
        Wall-time budget of the whole planning, s. ``paper-cp`` stops
        evaluating further stop sets when it is spent and returns the best
        mission so far. Default 120 s.
    cover_time_limit
        CP-SAT budget for the set cover, s. Default 10 s.
    max_cover_sets
        How many minimum stop sets ``paper-cp`` evaluates at most.
        Default 10.
    tour_time_limit, tour_solution_limit
        Caps of the tour solver (wall time, s; solutions). Defaults 10 s,
        300.
    sortie_time_limit, sortie_solution_limit
        Caps of each subproblem's E-VRPTW. Defaults 2 s, 200.
    allow_ride
        Whether the UAV may ride on the UGV. Default on.
    """

    time_limit: float = 120.0
    cover_time_limit: float = 10.0
    max_cover_sets: int = 10
    tour_time_limit: float = 10.0
    tour_solution_limit: int = 300
    sortie_time_limit: float = 2.0
    sortie_solution_limit: int = 200
    allow_ride: bool = True

    def __post_init__(self) -> None:
        for name in (
            "time_limit",
            "cover_time_limit",
            "tour_time_limit",
            "sortie_time_limit",
        ):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and value > 0):
                raise InputError(
                    f"{name.replace('_', ' ')} must be positive, got {value!r}"
                )
        for name in (
            "max_cover_sets",
            "tour_solution_limit",
            "sortie_solution_limit",
        ):
            value = getattr(self, name)
            if not (isinstance(value, int) and value >= 1):
                raise InputError(
                    f"{name.replace('_', ' ')} must be a whole number >= 1, "
                    f"got {value!r}"
                )


class _Budget:
    """The wall-clock budget shared by every solver call of one plan."""

    def __init__(self, seconds: float) -> None:
        self.deadline = time.perf_counter() + seconds

    def left(self) -> float:
        return self.deadline - time.perf_counter()

    def cap(self, seconds: float) -> float:
        return max(0.01, min(seconds, self.left()))


def plan(
    scenario: Scenario,
    method: str = "paper-cp",
    *,
    uav: UAV | None = None,
    ugv: UGV | None = None,
    options: PlannerOptions | None = None,
    **overrides,
) -> Plan:
    """Plan a mission.

    Parameters
    ----------
    scenario
        What to visit.
    method
        One of :data:`METHODS`. Default ``"paper-cp"``.
    uav, ugv
        The vehicles. Default: MODEL.md's.
    options
        Budgets and switches; keyword ``overrides`` replace single fields
        (``plan(s, time_limit=30)``).

    Returns
    -------
    Plan
        A feasible plan, checked by :func:`uavugv.verify.verify` in tests.

    Raises
    ------
    InputError
        For an unknown method or bad options; :class:`InfeasibleError` if
        the scenario cannot be served.
    """
    if method not in METHODS:
        raise InputError(
            f"unknown method {method!r}: choose one of {', '.join(METHODS)}"
        )
    uav = uav or UAV()
    ugv = ugv or UGV()
    options = options or PlannerOptions()
    if overrides:
        try:
            options = replace(options, **overrides)
        except TypeError as exc:
            raise InputError(f"unknown planner option: {exc}") from None
    start = time.perf_counter()
    # Tours are shared within one plan (best asks for some twice), not
    # across plans, so that every plan's compute time is its own.
    clear_tour_cache()
    budget = _Budget(options.time_limit)
    ground = Ground.of(scenario)
    if method == "ugv-only":
        result = _ugv_only(ground, uav, ugv, options, budget)
    elif method == "best":
        result = _best(ground, uav, ugv, options, budget)
    else:
        result = _paper(ground, uav, ugv, options, budget, method)
    bound = mission_lower_bound(scenario, uav, ugv)
    result.info["lower_bound"] = bound
    result.info["gap"] = (
        1 - bound["bound"] / result.mission_time
        if result.mission_time > 0
        else 0.0
    )
    result.info["compute_time"] = time.perf_counter() - start
    return result


def _best(ground, uav, ugv, options, budget) -> Plan:
    """The shortest of ugv-only, paper-cp and leapfrog (ties: energy)."""
    candidates = []
    # Off-road points: the UGV alone cannot serve this scenario.
    with contextlib.suppress(InfeasibleError):
        candidates.append(_ugv_only(ground, uav, ugv, options, budget))
    try:
        candidates.append(
            _paper(ground, uav, ugv, options, budget, "paper-cp")
        )
    except InfeasibleError:
        if not candidates:
            raise
    frog = leapfrog(
        ground,
        uav,
        ugv,
        time_limit=budget.cap(options.tour_time_limit),
        solution_limit=options.tour_solution_limit,
    )
    if frog is not None:
        candidates.append(frog)
    if not candidates:
        raise InfeasibleError("no method found a plan for this scenario")
    chosen = min(
        candidates,
        key=lambda p: (p.metrics.mission_time, p.metrics.total_energy),
    )
    info = dict(chosen.info)
    info["chosen"] = chosen.method
    info["candidates"] = {
        p.method: {
            "mission_time": p.metrics.mission_time,
            "total_energy": p.metrics.total_energy,
        }
        for p in candidates
    }
    return Plan(
        chosen.scenario,
        uav,
        ugv,
        chosen.uav_legs,
        chosen.ugv_legs,
        "best",
        info=info,
    )


def _depot_points(scenario: Scenario) -> list[int]:
    if scenario.n_points == 0:
        return []
    d = np.hypot(*(scenario.points - np.asarray(scenario.depot)).T)
    return [int(i) for i in np.flatnonzero(d <= SAME_PLACE)]


def _ugv_only(ground, uav, ugv, options, budget) -> Plan:
    scenario = ground.scenario
    off_road = np.flatnonzero(ground.point_sites < 0)
    if off_road.size:
        i = int(off_road[0])
        raise InfeasibleError(
            f"ugv-only cannot visit point {i}: it is off the road network "
            f"({off_road.size} such points); use a cooperative method"
        )
    sites = sorted({0, *ground.point_sites.tolist()})
    tour = solve_tour(
        ground.distances[np.ix_(sites, sites)],
        time_limit=budget.cap(options.tour_time_limit),
        solution_limit=options.tour_solution_limit,
    )
    order = [sites[k] for k in tour.order]
    builder = MissionBuilder(scenario.depot, uav, ugv)
    depot_points = _depot_points(scenario)
    if depot_points:
        builder._ugv_visit_here(depot_points)
    for a, b in zip(order, [*order[1:], 0]):
        if a != b:
            builder.ugv_drive(*ground.drive(a, b))
    builder.uav_wait_until(builder.ugv_time)
    return builder.to_plan(
        scenario,
        "ugv-only",
        info={
            "stops": [],
            "tour": {
                "method": tour.method,
                "optimal": tour.optimal,
                "seconds": tour.seconds,
            },
        },
    )


def _paper(ground, uav, ugv, options, budget, method) -> Plan:
    cover = coverage_matrix(ground, uav.coverage_radius * (1 - 1e-8))
    if method == "paper-greedy":
        result = greedy_set_cover(cover)
    else:
        result = cpsat_set_cover(
            cover,
            time_limit=budget.cap(options.cover_time_limit),
            max_solutions=options.max_cover_sets,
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
            {
                "sites": list(stops),
                "mission_time": m.mission_time,
                "total_energy": m.total_energy,
            }
        )
        if best is None or (m.mission_time, m.total_energy) < (
            best.metrics.mission_time,
            best.metrics.total_energy,
        ):
            best = candidate
    assert best is not None
    best.info["cover"] = {
        "method": result.method,
        "size": result.size,
        "optimal": result.optimal,
        "complete": result.complete,
        "sets_found": len(result.alternatives),
        "seconds": result.seconds,
    }
    best.info["stop_sets_evaluated"] = evaluated
    return best


def paper_mission(
    ground: Ground,
    stops,
    cover: np.ndarray,
    uav: UAV,
    ugv: UGV,
    options: PlannerOptions,
    budget: _Budget,
    method: str = "paper-cp",
) -> Plan:
    """The paper's mission for one stop set (Alg. 2 and 3).

    The UGV tours the stops; at each it waits until the UAV has finished
    its subproblem (landed, round trips flown, recharged to full); then both
    go on, and after the last stop the UAV rides home on the UGV.
    """
    scenario = ground.scenario
    stops = list(stops)
    tour = solve_tour(
        ground.distances[np.ix_(stops, stops)],
        time_limit=budget.cap(options.tour_time_limit),
        solution_limit=options.tour_solution_limit,
    )
    order = [stops[k] for k in tour.order]
    legs = list(zip(order, [*order[1:], 0]))
    drives = {(a, b): ground.drive(a, b) for a, b in legs if a != b}
    ugv_visited = set(_depot_points(scenario))
    for _, visits in drives.values():
        ugv_visited.update(visits)
    subproblems = allocate(order, cover, sorted(ugv_visited))
    builder = MissionBuilder(scenario.depot, uav, ugv)
    if ugv_visited & set(_depot_points(scenario)):
        builder._ugv_visit_here(_depot_points(scenario))
    sites = ground.sites
    report = []
    for n, sp in enumerate(subproblems):
        o_xy, d_xy = tuple(sites[sp.origin]), tuple(sites[sp.destination])
        path, visits = drives.get(
            (sp.origin, sp.destination), ([o_xy, d_xy], [])
        )
        drive_time = ground.distances[sp.origin, sp.destination] / ugv.speed
        flights = solve_sorties(
            o_xy,
            d_xy,
            scenario.points[list(sp.points)],
            sp.points,
            drive_time=drive_time,
            uav=uav,
            allow_ride=options.allow_ride,
            origin_sorties=(n == 0 and sp.origin == 0),
            time_limit=budget.cap(options.sortie_time_limit),
            solution_limit=options.sortie_solution_limit,
        )
        last_at_depot = n == len(subproblems) - 1 and sp.destination == 0
        points = scenario.points
        for route in flights.origin_sorties:
            builder.uav_fly([o_xy, *(points[i] for i in route), o_xy], route)
            builder.uav_recharge()
        builder.ugv_wait_until(builder.uav_time)
        builder.uav_wait_until(builder.ugv_time)
        if sp.origin != sp.destination:
            t0, t1 = builder.ugv_drive(path, visits)
        else:
            t0 = t1 = builder.ugv_time
        rides = options.allow_ride and not flights.first and t1 > t0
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
        report.append(
            {
                "origin": list(o_xy),
                "destination": list(d_xy),
                "points": list(sp.points),
                "first": list(flights.first),
                "origin_sorties": [list(r) for r in flights.origin_sorties],
                "sorties": [list(r) for r in flights.sorties],
                "ride": bool(rides),
                "status": flights.status,
                "seconds": flights.seconds,
            }
        )
    last = order[-1]
    if last != 0:
        path, visits = drives[(last, 0)]
        t0, t1 = builder.ugv_drive(path, visits)
        if options.allow_ride:
            builder.uav_ride(t0, t1)
        else:
            if math.dist(sites[last], scenario.depot) > uav.range:
                raise InfeasibleError(
                    "with riding off the UAV cannot fly home from the last "
                    "stop: allow riding"
                )
            builder.uav_fly([tuple(sites[last]), scenario.depot])
    return builder.to_plan(
        scenario,
        method,
        info={
            "stops": [list(map(float, sites[s])) for s in order[1:]],
            "stop_sites": order,
            "ugv_points": sorted(ugv_visited),
            "tour": {
                "method": tour.method,
                "optimal": tour.optimal,
                "seconds": tour.seconds,
            },
            "subproblems": report,
        },
    )
