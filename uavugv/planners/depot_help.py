"""Depot helpers: some of a team's UAVs fly the points near the depot by
round trips out of it, where they recharge without the UGV
(:func:`~uavugv.planners.squad.depot_sorties`), while the UGV and the
rest of the team take the far points.

On the far points fly either the lead UAV alone (its one-UAV ``best``
plan) or, where the team has three UAVs or more, the lead and a UAV like
it in relay (:func:`~uavugv.planners.relay.relay_team`, its search
started from the lead's far plan), the helpers then one fewer.

Every step keeps to the team's deadline: each plan is given the time
left when it starts (:func:`within`), the relay half of it (the second,
smaller share of near points and the team's own relay still to come),
so the helpers end by the deadline unless a step overruns its own limit.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from ..model.fleet import FleetPlan
from ..model.mission import Plan
from ..model.records import TeamRecord
from .relay import like_mate, relay_team
from .sectors import Team, sub_scenario, to_fleet_ids
from .squad import depot_sorties

#: The share of the time left that the relay on the far points may take.
RELAY_SHARE = 0.5


def time_left(deadline: float) -> float:
    """Seconds until ``deadline`` (a ``time.perf_counter`` value)."""
    return deadline - time.perf_counter()


def within(plan_args: dict, left: float) -> dict:
    """``plan_args`` with the time limit capped at the ``left`` seconds
    of the fleet's budget."""
    options = plan_args["options"]
    limit = max(0.01, min(options.time_limit, left))
    return {**plan_args, "options": options.with_overrides(time_limit=limit)}


def one_uav_option(one: Plan, fleet, team: Team, lead, ids, how: str):
    """A one-UAV plan as the team's option under fleet ids (``lead``
    flew, the team's other UAVs at home): its legs, record, stops and
    road."""
    ugv_id = fleet.ugv_ids[team.ugv]
    as_fleet = FleetPlan.from_plan(one)
    legs = {ugv_id: to_fleet_ids(as_fleet.legs["ugv1"], ids)}
    used: tuple[str, ...] = ()
    if lead is not None:
        uav_legs = tuple(
            replace(leg, ugv=ugv_id) if leg.ugv else leg
            for leg in as_fleet.legs["uav1"]
        )
        legs[fleet.uav_ids[lead]] = to_fleet_ids(uav_legs, ids)
        used = (fleet.uav_ids[lead],)
    record = TeamRecord(ugv_id, used, tuple(ids), how, one.mission_time)
    return legs, record, list(one.stops), one.scenario.road


def with_depot_helpers(
    sub, fleet, team, lead, plan_one, plan_args, ids, deadline
):
    """The team's options with depot helpers (module docstring).

    Tries every point within the helpers' round-trip reach, then the
    nearer half of them if the helpers would come home last; stops where
    the deadline has passed.

    Parameters
    ----------
    sub
        The team's scenario (its points only).
    fleet
        The whole fleet.
    team
        The team: its UGV, its UAVs (indices into ``fleet.uavs``), its
        points.
    lead
        The UAV that flies the far points with the UGV.
    plan_one
        The one-UAV planner, called as ``plan_one(scenario, "best",
        uav=..., ugv=..., options=...)``.
    plan_args
        Keyword arguments for ``plan_one``; ``options`` holds the
        :class:`~uavugv.planners.options.PlannerOptions`.
    ids
        The fleet's point ids of ``sub``'s points.
    deadline
        A ``time.perf_counter`` value; no step starts after it, and each
        is given only the time left when it starts.

    Returns
    -------
    list
        One option per share of near points and way of flying the far
        ones (``best+depot``, ``relay+depot``): its legs by vehicle id,
        its :class:`~uavugv.model.records.TeamRecord`, the UGV's stops
        and its road.
    """
    helpers = [i for i in team.uavs if i != lead]
    reach = min(fleet.uavs[i].range for i in helpers) / 2 * (1 - 1e-6)
    d = np.hypot(*(sub.points - np.asarray(sub.depot)).T)
    near = [int(j) for j in np.argsort(d, kind="stable") if d[j] <= reach]
    out = []
    for share in (near, near[: len(near) // 2]):
        if not share or len(share) == sub.n_points:
            continue
        if out and time_left(deadline) <= 0:
            break
        found = _helped_once(
            sub,
            fleet,
            team,
            lead,
            helpers,
            share,
            plan_one,
            plan_args,
            ids,
            deadline,
        )
        out += found
        alone = found[0]
        helper_end = max(
            (
                alone[0][fleet.uav_ids[i]][-1].t1
                for i in helpers
                if alone[0].get(fleet.uav_ids[i])
            ),
            default=0.0,
        )
        if helper_end <= alone[1].mission_time - 1e-9 or len(share) < 2:
            break
    return out


def _helped_once(
    sub, fleet, team, lead, helpers, share, plan_one, plan_args, ids, deadline
):
    """The lead alone on the points not in ``share``, the ``helpers``
    flying ``share`` from the depot; and where a like UAV is left to
    spare, the lead and it in relay there, with one helper fewer."""
    taken = set(share)
    rest = [j for j in range(sub.n_points) if j not in taken]
    far = sub_scenario(sub, rest)
    far_ids = [ids[j] for j in rest]
    ugv = fleet.ugvs[team.ugv]
    args = within(plan_args, time_left(deadline))
    one = plan_one(far, "best", uav=fleet.uavs[lead], ugv=ugv, **args)
    alone = one_uav_option(one, fleet, team, lead, far_ids, "best+depot")
    limit = plan_args["options"].sortie.time_limit
    out = [_with_helpers(alone, sub, fleet, helpers, share, ids, limit)]
    mate = like_mate(fleet, helpers, lead)
    if mate is None or len(helpers) < 2 or time_left(deadline) <= 0:
        return out
    pair = Team(team.ugv, (lead, mate), tuple(far_ids))
    args = within(plan_args, time_left(deadline) * RELAY_SHARE)
    relayed = relay_team((one,), far, fleet, pair, lead, args, far_ids)
    others = [i for i in helpers if i != mate]
    for legs, record, stops, road in relayed:
        option = (legs, replace(record, method="relay+depot"), stops, road)
        out.append(
            _with_helpers(option, sub, fleet, others, share, ids, limit)
        )
    return out


def _with_helpers(option, sub, fleet, helpers, share, ids, limit):
    """The far points' ``option`` with ``helpers`` flying ``share`` in
    round trips from the depot; its record's UAVs and mission time those
    of the whole team. The trips' search keeps to its own ``limit`` (a
    few seconds; cut to nothing it would find no trips)."""
    legs, record, stops, road = option
    legs = dict(legs)
    flown = depot_sorties(
        sub, share, [fleet.uavs[i] for i in helpers], time_limit=limit
    )
    # A helper with no trip (fewer trips than helpers) stays at home.
    flew = [(i, own) for i, own in zip(helpers, flown) if own]
    for i, own in flew:
        legs[fleet.uav_ids[i]] = to_fleet_ids(tuple(own), ids)
    end = max(leg[-1].t1 for leg in legs.values() if leg)
    uavs = record.uavs + tuple(fleet.uav_ids[i] for i, _ in flew)
    record = TeamRecord(record.ugv, uavs, tuple(ids), record.method, end)
    return legs, record, stops, road
