"""The points of a fleet divided among its UGVs: each UGV, with its UAVs,
a team with a sector of the points.

The points are cut into ``m`` sectors around the depot, of about equal
counts (both vehicles of every team start and end there, so a sector keeps
each team's tour short); of several rotations of the cuts
(:data:`ROTATIONS`), the one whose largest team lower bound
(:func:`~uavugv.solvers.bounds.fleet_lower_bound` of the team, without
the standing and reach bounds) is least is kept. UAV ``i`` joins team
``i mod m``. :mod:`uavugv.planners.teams` plans each team's mission.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import pairwise

import numpy as np

from ..model.fleet import Fleet
from ..model.legs import Leg
from ..model.scenario import Scenario
from ..solvers.bounds import fleet_lower_bound

#: Rotations of the sector cuts tried when dividing the points.
ROTATIONS = 8


@dataclass(frozen=True)
class Team:
    """One UGV, its UAVs (indices into the fleet) and its points (ids)."""

    ugv: int
    uavs: tuple[int, ...]
    points: tuple[int, ...]


def divide(scenario: Scenario, fleet: Fleet, teams: int) -> tuple[Team, ...]:
    """Cut the points into ``teams`` sectors around the depot (module
    docstring); UAV ``i`` joins team ``i mod teams``."""
    n = scenario.n_points
    uavs = [
        tuple(i for i in range(fleet.k) if i % teams == t)
        for t in range(teams)
    ]
    if teams == 1 or n == 0:
        return (Team(0, tuple(range(fleet.k)), tuple(range(n))),)
    rel = scenario.points - np.asarray(scenario.depot)
    angle = np.arctan2(rel[:, 1], rel[:, 0])
    order = [int(i) for i in np.argsort(angle, kind="stable")]
    best, best_score = None, math.inf
    for r in range(ROTATIONS):
        shift = (r * n) // (ROTATIONS * teams)
        rotated = order[shift:] + order[:shift]
        cuts = [round(t * n / teams) for t in range(teams + 1)]
        groups = [tuple(sorted(rotated[a:b])) for a, b in pairwise(cuts)]
        candidate = tuple(Team(t, uavs[t], g) for t, g in enumerate(groups))
        score = max(_team_bound(scenario, fleet, team) for team in candidate)
        if score < best_score - 1e-9:
            best, best_score = candidate, score
    assert best is not None
    return best


def _team_bound(scenario, fleet, team: Team) -> float:
    if not team.points:
        return 0.0
    sub = sub_scenario(scenario, team.points)
    uav = fleet.uavs[team.uavs[0]] if team.uavs else fleet.uavs[0]
    # Without the standing and reach bounds: their programs and road
    # searches cost up to a second a team, and the division scores many
    # candidate teams.
    ugv = fleet.ugvs[team.ugv]
    return fleet_lower_bound(
        sub, (uav,), (ugv,), standing=False, reach=False
    ).bound


def sub_scenario(scenario: Scenario, ids) -> Scenario:
    """The scenario of the points ``ids`` only (the same depot and road);
    a team's point ``i`` is the scenario's ``ids[i]``."""
    return Scenario(
        depot=scenario.depot,
        points=scenario.points[list(ids)].reshape(-1, 2),
        road=scenario.road,
        name=scenario.name,
        crs=scenario.crs,
    )


def to_fleet_ids(legs, ids) -> tuple[Leg, ...]:
    """Legs of a sub-scenario with visits as the fleet scenario's ids."""
    return tuple(
        replace(leg, visits=tuple(int(ids[i]) for i in leg.visits))
        for leg in legs
    )
