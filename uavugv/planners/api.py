"""``plan(scenario, method=...) -> Plan``: the one entry point.

Methods:

``paper-greedy``
    Greedy set cover (Alg. 1) for the stops, a shortest UGV tour over them,
    allocation, one E-VRPTW per subproblem, the UAV and UGV planners
    exchanging arrival and recharge times (Alg. 2 and 3).
``paper-cp``
    The same with CP-SAT set cover (Eq. 3-7): every minimum stop set found
    (up to ``cover.max_sets``) is planned and the shortest mission kept.
``ugv-only``
    The baseline: the UGV drives a shortest tour through every point, the
    UAV stays at the depot.
``best`` (the default of ``uavugv plan``)
    The shortest mission among ``ugv-only``, ``paper-cp``, the leapfrog
    planner (:mod:`uavugv.planners.leapfrog`) and the meet-anywhere search
    (:mod:`uavugv.planners.rendezvous`), and on scenarios of at most
    ``exact_up_to`` points (6) the exhaustive search
    (:mod:`uavugv.planners.exhaustive`): never worse than any of them.

Every plan carries a lower bound on the mission time
(:mod:`uavugv.solvers.bounds`) and its gap, in ``plan.info``.
"""

from __future__ import annotations

import contextlib
import time

from ..errors import InfeasibleError, InputError
from ..model.fleet import Fleet, FleetPlan
from ..model.ground import Ground
from ..model.info import Candidate
from ..model.legs import Mode
from ..model.mission import Plan
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from ..solvers.bounds import fleet_lower_bound, mission_lower_bound
from ..solvers.tour import clear_tour_cache
from .exhaustive import exhaustive
from .leapfrog import leapfrog
from .options import Budget, PlannerOptions
from .paper import paper
from .rendezvous import rendezvous
from .teams import plan_fleet
from .ugv_only import ugv_only

#: The planning methods, as ``plan()`` and ``--method`` name them.
METHODS = ("ugv-only", "paper-greedy", "paper-cp", "best")


def plan(
    scenario: Scenario,
    method: str = "paper-cp",
    *,
    uav: UAV | None = None,
    ugv: UGV | None = None,
    options: PlannerOptions | None = None,
    uavs: int = 1,
    ugvs: int = 1,
    chargers: int = 1,
    fleet: Fleet | None = None,
    progress=None,
    **overrides,
) -> Plan | FleetPlan:
    """Plan a mission.

    Parameters
    ----------
    scenario
        What to visit.
    method
        One of :data:`METHODS`. Default ``"paper-cp"``.
    uav, ugv
        The vehicles. Default ``UAV()``, ``UGV()`` (the paper's).
    options
        Budgets and switches
        (:class:`~uavugv.planners.options.PlannerOptions`); keyword
        ``overrides`` replace single fields: ``plan(s, time_limit=30)``,
        ``plan(s, sortie_time_limit=0.5)``
        (:meth:`~uavugv.planners.options.PlannerOptions.with_overrides`).
    uavs, ugvs, chargers
        A fleet of ``uavs`` copies of ``uav`` and ``ugvs`` of ``ugv``, each
        UGV with ``chargers`` chargers (:mod:`uavugv.planners.teams`).
        Default 1, 1, 1: one UAV and one UGV.
    fleet
        A :class:`~uavugv.model.fleet.Fleet` instead (different UAVs, say);
        it overrides ``uav``, ``ugv``, ``uavs``, ``ugvs``, ``chargers``.
    progress
        Called as ``progress(method, mission_time)`` (s) each time a
        candidate plan is found (``best`` weighs several), for progress
        displays. Default none.

    Returns
    -------
    Plan or FleetPlan
        A feasible plan, checked by :func:`uavugv.verify` in tests: a
        :class:`~uavugv.model.mission.Plan` for one UAV and one UGV, else a
        :class:`~uavugv.model.fleet.FleetPlan`.

    Raises
    ------
    InputError
        For an unknown method or bad options;
        :class:`~uavugv.errors.InfeasibleError` if the scenario cannot be
        served.
    """
    if method not in METHODS:
        raise InputError(
            f"unknown method {method!r}: choose one of {', '.join(METHODS)}"
        )
    uav = uav or UAV()
    ugv = ugv or UGV()
    options = (options or PlannerOptions()).with_overrides(**overrides)
    fleet = fleet or Fleet.of(uavs, ugvs, chargers, uav, ugv)
    if not fleet.is_single:
        result = _fleet(scenario, fleet, method, options)
        if progress:
            progress(method, result.mission_time)
        return result
    return _single(
        scenario, method, fleet.uavs[0], fleet.ugvs[0], options, progress
    )


def _single(
    scenario,
    method,
    uav,
    ugv,
    options,
    progress=None,
    bound: bool = True,
    searches_only: bool = False,
) -> Plan:
    """One UAV and one UGV: the plan, with its lower bound unless
    ``bound`` is off (a fleet's team, whose bound the fleet replaces)."""
    # The bound first, inside the time limit, so that ``time_limit``
    # bounds the whole call (the planning gets what the bound left); the
    # compute time is the planning's.
    whole = Budget(options.time_limit)
    lower = mission_lower_bound(scenario, uav, ugv) if bound else None
    planning = time.perf_counter()
    # Tours are shared within one plan (best asks for some twice), not
    # across plans, so that every plan's compute time is its own.
    clear_tour_cache()
    budget = Budget(whole.cap(options.time_limit))
    ground = Ground.of(scenario)
    if method == "ugv-only":
        result = ugv_only(ground, uav, ugv, options, budget)
    elif method == "best":
        result = _best(
            ground, uav, ugv, options, budget, progress, searches_only
        )
    else:
        result = paper(ground, uav, ugv, options, budget, method)
    if progress and method != "best":
        progress(method, result.mission_time)
    compute = time.perf_counter() - planning
    gap = None
    if lower is not None:
        gap = (
            1 - lower.bound / result.mission_time
            if result.mission_time > 0
            else 0.0
        )
    info = result.info.replace(
        lower_bound=lower, gap=gap, compute_time=compute
    )
    return result.replace(info=info)


def _team_plan(
    scenario, method, *, uav, ugv, options, searches_only: bool = False
) -> Plan:
    """A fleet team's one-UAV plan: without the lower bound, which the
    fleet's bound replaces; with ``searches_only``, ``best`` weighs only
    the leapfrog and meet-anywhere searches (a mission for the team's
    UAVs to share: ``ugv-only`` has no flights to share, and the squad
    already flies the paper's)."""
    return _single(
        scenario,
        method,
        uav,
        ugv,
        options,
        bound=False,
        searches_only=searches_only,
    )


def _fleet(scenario, fleet, method, options) -> FleetPlan:
    """A fleet mission: teams, each planned as one UAV and one UGV."""
    whole = Budget(options.time_limit)
    bound = fleet_lower_bound(
        scenario,
        fleet.uavs,
        fleet.ugvs,
        chargers=max(fleet.chargers),
        carry=max(fleet.carry),
    )
    planning = time.perf_counter()
    within = options.with_overrides(time_limit=whole.cap(options.time_limit))
    result = plan_fleet(scenario, fleet, method, _team_plan, options=within)
    compute = time.perf_counter() - planning
    mission = result.mission_time
    info = result.info.replace(
        lower_bound=bound,
        gap=1 - bound.bound / mission if mission > 0 else 0.0,
        compute_time=compute,
    )
    return result.replace(info=info)


class _Candidates(list):
    """The candidates so far, reported to ``progress`` as they come."""

    def __init__(self, progress) -> None:
        super().__init__()
        self.progress = progress

    def append(self, p) -> None:
        super().append(p)
        if self.progress:
            self.progress(p.method, p.mission_time)


def _best(
    ground, uav, ugv, options, budget, progress=None, searches_only=False
) -> Plan:
    """The shortest of ugv-only, paper-cp, leapfrog and the meet-anywhere
    search (ties: energy); of the last two only if ``searches_only``."""
    candidates = _Candidates(progress)
    if not searches_only:
        # Off-road points: the UGV alone cannot serve this scenario.
        with contextlib.suppress(InfeasibleError):
            candidates.append(ugv_only(ground, uav, ugv, options, budget))
        try:
            candidates.append(
                paper(ground, uav, ugv, options, budget, "paper-cp")
            )
        except InfeasibleError:
            if not candidates:
                raise
    # With the budget spent and a plan in hand, the candidates so far are
    # the answer (leapfrog's tours and splits would run past the limit);
    # with none yet (a fleet's shared mission weighs only the searches),
    # leapfrog still runs, its tour calls cut to what is left.
    frog = (
        None
        if budget.left() <= 0 and candidates
        else leapfrog(
            ground,
            uav,
            ugv,
            time_limit=budget.cap(options.tour.time_limit),
            tour=options.tour,
            options=options.leapfrog,
            deadline=budget.deadline,
        )
    )
    if frog is not None:
        candidates.append(frog)
    # With the budget spent, the candidates so far are the answer.
    meet = (
        None
        if budget.left() <= 0
        else rendezvous(
            ground.scenario,
            uav,
            ugv,
            time_limit=budget.cap(options.time_limit),
            tour=options.tour,
            options=options.rendezvous,
            warm=() if frog is None else (frog.info.details.order,),
            leapfrog=options.leapfrog,
            workers=options.workers,
        )
    )
    if meet is not None:
        candidates.append(meet)
    n = ground.scenario.n_points
    if 1 <= n <= options.exact_up_to:
        exact = exhaustive(ground, uav, ugv)
        if exact is not None:
            candidates.append(exact)
    if not options.allow_ride:
        # The split-tour searches carry the UAV where a leg has nothing to
        # fly; with riding off only plans without rides count.
        candidates = [
            p
            for p in candidates
            if all(leg.mode != Mode.RIDE for leg in p.uav_legs)
        ]
    if not candidates:
        raise InfeasibleError("no method found a plan for this scenario")
    chosen = min(
        candidates,
        key=lambda p: (p.metrics.mission_time, p.metrics.total_energy),
    )
    info = chosen.info.replace(
        chosen=chosen.method,
        candidates=tuple(
            Candidate(p.method, p.metrics.mission_time, p.metrics.total_energy)
            for p in candidates
        ),
    )
    return chosen.replace(method="best", info=info)
