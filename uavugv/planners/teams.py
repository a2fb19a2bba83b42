"""Fleet missions: the points divided among the UGVs, each UGV with its
UAVs as a team.

``plan_fleet(scenario, fleet, method, plan_one)`` works in three steps:

1. **Teams.** With ``m`` UGVs the points are cut into ``m`` sectors around
   the depot, of about equal counts, UAV ``i`` joining team ``i mod m``
   (:func:`~uavugv.planners.sectors.divide`).
2. **Each team's mission.** A team of one UAV is planned as today
   (``plan_one``, the one-UAV methods). A team of several UAVs flies the
   paper's mission as a squad (:func:`~uavugv.planners.squad.paper_squad`);
   with ``best`` the team keeps the shortest of the squad's mission, the
   best one-UAV mission with the other UAVs left at home, that mission
   flown by all the UAVs (:mod:`~uavugv.planners.pairs`: together, in
   turn, in blocks), with ``c >= 2`` chargers the same ways of flying the
   one-UAV ``best`` mission of a UAV that charges ``min(k, c)`` times as
   fast (its recharges stand for a block's side-by-side charges), the
   lead UAV's mission on the far points (with three UAVs or more, also
   the lead and a like UAV in relay there) with the others flying round
   trips out of the depot (:mod:`~uavugv.planners.depot_help`), and two
   like UAVs in relay on a meet-anywhere
   split of their own (one charges while the other flies,
   :mod:`~uavugv.planners.relay`, its search started from the one-UAV
   plans too: the lead's, and with ``c >= 2`` the fast-charged one's).
   The relay's search is the costliest: it runs last, on the time the
   others leave; with two chargers the depot helpers before it take half
   the time left at most (the relay wins most large plans there, the
   helpers medium ones, where more points lie within their reach). A
   way that seats more UAVs at once than the UGV's ``carry`` is dropped. The
   squad's paper mission is the one the one-UAV ``best`` already planned
   (:func:`~uavugv.planners.paper.shared_paper_plans`), not planned again.
3. **The fleet plan.** The teams' timelines under the fleet's ids; a UAV
   or UGV no team uses stays at the depot. ``best`` is never slower than
   one UAV with one UGV: with one UGV the one-UAV plan is a candidate of
   the team; with several, the sector teams are weighed against that
   plan (the UAV of most range on the first UGV, every other vehicle at
   home), which costs one more one-UAV plan of the whole scenario unless
   that pair's lower bound already exceeds the sectors' mission (so where
   the time limit cuts that plan short, below, this can fail).

With ``options.workers != 1`` the teams of several UGVs, and that one-pair
plan (speculatively: it is kept only where it is shorter, which its bound
would not have ruled out), are planned at once, a spawned process each
(:mod:`uavugv.planners.processes`): the same plan as one after another,
unless the time limit cuts a team short. One after another (the default),
each team gets an equal share of the time left, the one-pair plan counted
as a team still to come (it gets what the sectors left, and is skipped
when less than half an equal share is left); at once, a team queued
behind the others gets what is left (the one-pair plan, skipped as
above). However late a sector's team starts, it gets
half an equal share at least (a plan cut to nothing finds no tour), so
the fleet's plan keeps to ``options.time_limit`` unless a team overruns
its own.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

from ..errors import InfeasibleError, InputError
from ..model.fleet import Fleet, FleetPlan
from ..model.ground import Ground
from ..model.info import PlanInfo
from ..model.legs import Leg, Mode, most_at_once
from ..model.mission import Plan
from ..model.records import FleetDetails, PaperDetails, TeamRecord
from ..model.scenario import Scenario
from ..solvers.bounds import mission_lower_bound
from .blocks import fly_in_blocks, fly_in_turn
from .depot_help import one_uav_option, time_left, with_depot_helpers, within
from .pairs import fly_together
from .paper import shared_paper_plans
from .processes import in_processes, process_count, wall_clock
from .relay import relay_team
from .roads import on_the_finest_road
from .sectors import Team, divide, sub_scenario, to_fleet_ids
from .squad import paper_squad, planning_uav

PlanOne = Callable[..., Plan]

#: With two chargers or more, the share of the time left that the depot
#: helpers may take before the relay (which gets the rest).
HELPERS_SHARE = 0.5


def plan_fleet(
    scenario: Scenario,
    fleet: Fleet,
    method: str,
    plan_one: PlanOne,
    **plan_args,
) -> FleetPlan:
    """Plan a fleet mission (module docstring).

    Parameters
    ----------
    scenario, fleet
        What to visit, with which vehicles.
    method
        A method of :data:`uavugv.planners.api.METHODS`.
    plan_one
        The one-UAV planner, called as ``plan_one(sub_scenario, method,
        uav=..., ugv=..., **plan_args)``, and for a mission to share as
        ``plan_one(..., searches_only=True)`` (``best`` weighing only its
        leapfrog and meet-anywhere searches).
    """
    # The squad asks for the paper mission the one-UAV best already made.
    with shared_paper_plans():
        return _plan_fleet(scenario, fleet, method, plan_one, plan_args)


def _plan_fleet(scenario, fleet, method, plan_one, plan_args) -> FleetPlan:
    limit = plan_args["options"].time_limit
    deadline = time.perf_counter() + limit
    sectors = divide(scenario, fleet, fleet.m)
    whole = None
    if method == "best" and fleet.m > 1 and scenario.n_points > 0:
        lead = max(range(fleet.k), key=lambda i: (fleet.uavs[i].range, -i))
        whole = Team(0, (lead,), tuple(range(scenario.n_points)))
    teams = sectors + ((whole,) if whole is not None else ())
    # However late a team starts, its one-UAV plan gets this long: a plan
    # cut to nothing finds no tour.
    floor = limit / (2 * len(teams))
    workers = process_count(plan_args["options"].workers, len(teams))
    if workers > 1:
        # Every team at once, the whole-scenario pair too (speculatively:
        # below, it is kept only where it is shorter, which its lower
        # bound would have ruled out as the serial path does). The
        # deadline travels as a wall-clock time: process clocks differ,
        # and a team queued behind others starts late.
        until = wall_clock(deadline)
        job = (scenario, fleet, method, plan_one, plan_args, until, floor)
        tasks = [(team, team is whole, *job) for team in teams]
        planned = in_processes(_team_job, tasks, workers)
    else:
        planned, job = [], (method, plan_one, plan_args)
        for k, team in enumerate(sectors):
            # One after another: each team an equal share of what is left
            # (the one-pair plan a team still to come), within the limit.
            share = max(time_left(deadline) / (len(teams) - k), floor)
            until = time.perf_counter() + share
            planned.append(_plan_team(scenario, fleet, team, *job, until))
    plan = _teams_plan(scenario, fleet, method, planned[: len(sectors)])
    if whole is None:
        return plan
    if workers <= 1:
        bound = mission_lower_bound(
            scenario, fleet.uavs[whole.uavs[0]], fleet.ugvs[0]
        )
        if bound.bound >= plan.mission_time or time_left(deadline) < floor:
            # No plan of that one pair can be faster, or too little time
            # is left to plan it (as in ``best``: with the budget spent,
            # the candidates so far are the answer).
            return plan
        planned.append(_whole_pair(scenario, fleet, whole, *job, deadline))
    if planned[-1] is None:
        return plan  # the one-pair plan found no mission in its time
    one = _teams_plan(scenario, fleet, method, planned[len(sectors) :])
    return one if one.mission_time < plan.mission_time - 1e-9 else plan


def _team_job(team, whole, scenario, fleet, method, plan_one, *rest):
    """One team's plan in a process of its own, its paper missions shared
    within it: ``rest`` is (plan_args, until, floor), the plan due by
    ``until`` (a ``time.time`` value) but given ``floor`` seconds at least;
    the ``whole``-scenario pair's is speculative (``_whole_pair``), and
    skipped (``None``) if it starts with less than ``floor`` left."""
    plan_args, until, floor = rest
    # The teams hold the cores: each plans its searches in its process.
    options = replace(plan_args["options"], workers=1)
    plan_args = {**plan_args, "options": options}
    left = until - time.time()
    if whole and left < floor:
        return None  # queued too long: skipped, as one after another
    deadline = time.perf_counter() + max(left, floor)
    plan_team = _whole_pair if whole else _plan_team
    with shared_paper_plans():
        return plan_team(
            scenario, fleet, team, method, plan_one, plan_args, deadline
        )


def _whole_pair(scenario, fleet, team, method, plan_one, plan_args, deadline):
    """The whole-scenario pair's team plan (``_plan_team``), or ``None``
    where its time ran out before a tour was found: that plan is only
    weighed against the sectors', which stand."""
    try:
        return _plan_team(
            scenario, fleet, team, method, plan_one, plan_args, deadline
        )
    except (InfeasibleError, InputError):
        return None


def _teams_plan(scenario, fleet, method, planned) -> FleetPlan:
    """The fleet plan of the ``planned`` teams (``_plan_team``'s results),
    every other vehicle at home."""
    legs: dict[str, tuple[Leg, ...]] = {}
    records, stops, roads = [], [], []
    for team_legs, record, team_stops, road in planned:
        legs.update(team_legs)
        records.append(record)
        stops += team_stops
        roads.append(road)
    scenario, legs = on_the_finest_road(scenario, legs, roads)
    depot = (float(scenario.depot[0]), float(scenario.depot[1]))
    for vid in fleet.ids:
        if vid not in legs:
            legs[vid] = (_at_home(depot, fleet, vid),)
    details = FleetDetails(teams=tuple(records), stops=tuple(stops))
    return FleetPlan(scenario, fleet, legs, method, PlanInfo(details=details))


def _at_home(depot, fleet: Fleet, vid: str) -> Leg:
    """A vehicle that stays at the depot: one instant there."""
    if vid.startswith("uav"):
        full = fleet.uav(vid).capacity
        return Leg(Mode.WAIT, 0.0, 0.0, (depot,), (), full, full)
    return Leg(Mode.WAIT, 0.0, 0.0, (depot,))


def _plan_team(
    scenario, fleet, team: Team, method, plan_one, plan_args, deadline
):
    """The team's legs under fleet ids, its record and its stops.

    The one-UAV plan always runs; the squad and the depot helpers only
    while the budget lasts (as ``best`` itself: with the budget spent, the
    candidates so far are the answer).
    """
    ugv_id = fleet.ugv_ids[team.ugv]
    if not team.points:
        return {}, TeamRecord(ugv_id, (), (), "idle", 0.0), [], None
    # Every plan of the team within its deadline; one capped copy of the
    # options for all, so that the squad finds the lead's paper mission.
    plan_args = within(plan_args, time_left(deadline))
    ids = team.points
    sub = sub_scenario(scenario, ids)
    ugv = fleet.ugvs[team.ugv]
    if not team.uavs:
        one = plan_one(
            sub, "ugv-only", uav=fleet.uavs[0], ugv=ugv, **plan_args
        )
        return one_uav_option(one, fleet, team, None, ids, "ugv-only")
    # The UAV of most range flies with the UGV; the others help.
    lead = max(team.uavs, key=lambda i: (fleet.uavs[i].range, -i))
    options = []
    if len(team.uavs) == 1 or method in ("best", "ugv-only"):
        one = plan_one(sub, method, uav=fleet.uavs[lead], ugv=ugv, **plan_args)
        options.append(
            one_uav_option(
                one, fleet, team, lead, ids, one.info.chosen or method
            )
        )
    several = len(team.uavs) > 1
    searching = several and method == "best"
    if searching and options:
        options += _shared(one, fleet, team, ids)
    chargers = fleet.chargers[team.ugv]
    fast = None
    if searching and chargers > 1 and time_left(deadline) > 0:
        left = time_left(deadline)
        shared, fast = _fast_charged(
            sub, fleet, team, lead, plan_one, plan_args, ids, left
        )
        options += shared
    if (
        several
        and method != "ugv-only"
        and (not options or time_left(deadline) > 0)
    ):
        try:
            options.append(
                _squad(sub, fleet, team, method, plan_one, plan_args, ids)
            )
        except InfeasibleError:
            # The squad needs every UAV on board; with fewer seats the
            # one-UAV plan (the others at home) still stands.
            if not options:
                raise

    def helpers():
        ceiling = min(o[1].mission_time for o in options)
        # With two chargers the relay still to come wins most large plans:
        # it keeps half the time left at least.
        share = 1.0 if fast is None else HELPERS_SHARE
        until = time.perf_counter() + time_left(deadline) * share
        helped = with_depot_helpers(
            sub, fleet, team, lead, plan_one, plan_args, ids, until
        )
        return [h for h in helped if h[1].mission_time < ceiling]

    def relay():
        capped = within(plan_args, time_left(deadline))
        warm = (one,) if fast is None else (one, fast)
        return relay_team(warm, sub, fleet, team, lead, capped, ids)

    for way in (helpers, relay):
        if searching and options and time_left(deadline) > 0:
            options += way()
    # Sharing ways that seat more UAVs at once than the UGV carries are
    # dropped; the one-UAV plan (one rider) always fits.
    carry = fleet.carry[team.ugv]
    seated = [o for o in options if _riders(o[0], ugv_id) <= carry]
    return min(seated or options, key=lambda o: o[1].mission_time)


def _riders(legs: dict, ugv_id: str) -> int:
    """The most UAVs riding on ``ugv_id`` at once in a team's legs."""
    spans = [
        (leg.t0, leg.t1)
        for own in legs.values()
        for leg in own
        if leg.mode == Mode.RIDE and leg.ugv == ugv_id
    ]
    return most_at_once(spans)[0]


def _squad(sub, fleet, team, method, plan_one, plan_args, ids):
    """The paper's mission of the team's least-range UAV, flown by all."""
    uavs = [fleet.uavs[i] for i in team.uavs]
    ugv = fleet.ugvs[team.ugv]
    paper_method = "paper-cp" if method == "best" else method
    one = plan_one(
        sub, paper_method, uav=planning_uav(uavs), ugv=ugv, **plan_args
    )
    details = one.info.details
    if not isinstance(details, PaperDetails):
        raise InfeasibleError("the paper's framework found no plan to share")
    ugv_id = fleet.ugv_ids[team.ugv]
    uav_legs, ugv_legs = paper_squad(
        Ground.of(sub),
        details,
        uavs,
        ugv,
        fleet.chargers[team.ugv],
        fleet.carry[team.ugv],
        ugv_id,
        allow_ride=plan_args.get("allow_ride", True),
    )
    legs = {ugv_id: to_fleet_ids(ugv_legs, ids)}
    for i, own in zip(team.uavs, uav_legs):
        legs[fleet.uav_ids[i]] = to_fleet_ids(own, ids)
    end = max(leg[-1].t1 for leg in legs.values() if leg)
    record = TeamRecord(
        ugv_id,
        tuple(fleet.uav_ids[i] for i in team.uavs),
        tuple(ids),
        "squad",
        end,
    )
    return legs, record, list(details.stops), None


def _shared(one: Plan, fleet, team: Team, ids, tag: str = "best") -> list:
    """The one-UAV plan flown by all the team's UAVs: together (each
    flight cut between them, charged side by side), in turn (each flight
    by the next UAV, landing where it is next needed) and in blocks (as
    many flights at once as there are chargers, or UAVs): the ways of
    :mod:`uavugv.planners.pairs` that fit, named ``{tag}+{way}``."""
    ugv_id = fleet.ugv_ids[team.ugv]
    depot = (float(one.scenario.depot[0]), float(one.scenario.depot[1]))
    uavs = tuple(fleet.uav_ids[i] for i in team.uavs)
    k, chargers = len(team.uavs), fleet.chargers[team.ugv]
    ways = [("together", fly_together), ("turns", fly_in_turn)]
    for size in sorted({min(k, chargers), k} - {1}):
        ways.append(
            ("blocks", lambda *a, size=size: fly_in_blocks(*a, block=size))
        )
    out = []
    for how, share in ways:
        shared = share(
            one.scenario.points,
            depot,
            one.uav_legs,
            one.ugv_legs,
            [fleet.uavs[i] for i in team.uavs],
            chargers,
            ugv_id,
        )
        if shared is None:
            continue
        uav_legs, ugv_legs = shared
        legs = {ugv_id: to_fleet_ids(ugv_legs, ids)}
        for i, own in zip(team.uavs, uav_legs):
            legs[fleet.uav_ids[i]] = to_fleet_ids(own, ids)
        end = max(leg[-1].t1 for leg in legs.values() if leg)
        record = TeamRecord(ugv_id, uavs, tuple(ids), f"{tag}+{how}", end)
        out.append((legs, record, list(one.stops), one.scenario.road))
    return out


def _fast_charged(sub, fleet, team, lead, plan_one, plan_args, ids, left):
    """The one-UAV plan (leapfrog or meet-anywhere) of a UAV that charges
    ``min(k, c)`` times as fast (``k`` UAVs, ``c`` chargers), shared by
    the team: its
    recharges stand for the side-by-side charges of a block of flights
    (:func:`~uavugv.planners.blocks.fly_in_blocks`), so the UGV's route
    and the flights are made for the team's charging, not one UAV's.
    Within the ``left`` seconds of the fleet's budget. Returns the shared
    ways and that plan (``[]`` and ``None`` if no search found one)."""
    times = min(len(team.uavs), fleet.chargers[team.ugv])
    uav = fleet.uavs[lead]
    recharge = uav.recharge
    faster = uav.replace(
        recharge=replace(
            recharge, power=recharge.power * times, time=recharge.time / times
        )
    )
    try:
        one = plan_one(
            sub,
            "best",
            uav=faster,
            ugv=fleet.ugvs[team.ugv],
            **within(plan_args, left),
            searches_only=True,
        )
    except InfeasibleError:
        return [], None  # neither search found a mission to share
    return _shared(one, fleet, team, ids, tag="fast-charged"), one
