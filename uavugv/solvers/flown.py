"""The least distance a UAV must fly on a road network, its range counted.

On a road network the UAV takes off and lands only where the UGV can
stand (on the road) or at the depot, so each flight is a path from the
road to the road through the off-road points it visits, no longer than a
battery's range ``R = F_u / P * v_a``. The points on the road need no
flight (the UGV can visit them). :func:`least_flown` finds the least total
length of flights that visit every off-road point:

- A flight through the points ``s_1 .. s_k`` in that order is at least
  ``d(s_1) + |s_1 s_2| + ... + |s_(k-1) s_k| + d(s_k)`` long, ``d`` the
  distance to the road (it may take off and land anywhere on it, the UAV
  riding or the UGV driving in between). The cost ``c(S)`` of a set is the
  least of these over its orders (Held and Karp's recursion over the
  subsets), and the set is a possible flight if ``c(S) <= R``.
- Dropping a point from a flight never lengthens it (the triangle
  inequality, and ``d`` changes by at most the distance moved), so every
  subset of a possible flight is one: the sets are grown one point at a
  time from possible sets only (as Apriori does), and none is missed.
- For the same reason a plan's flights, whose points may repeat, can be
  made a partition of the off-road points no longer in all: the least
  total is the optimum of the set partitioning programme over the
  possible flights, solved with CP-SAT (lengths rounded down to metres);
  its best bound is a valid lower bound even where the time limit stops it
  short of the proof.
- A visit counts within a metre of a point, so a flight may pass up to
  two metres short of each point it visits: the total is taken two metres
  short per point.

So every feasible plan flies at least ``LeastFlown.distance``; with
the UAV's recharges (it starts full) its own time is at least
``LeastFlown.uav_time``. Without the range, the least flight is a tour
through the off-road points with the road contracted to one node
(:func:`~uavugv.solvers.held_karp.contracted_ascent` bounds that), so the
difference between the two is what the range alone forces the UAV to fly.

It is no term of :func:`~uavugv.solvers.bounds.mission_lower_bound`
(which every plan computes within its time limit): on the road suite's
medium and large scenarios there are up to 156 135 possible flights, and
listing them and proving the partition takes seconds to a minute.
``benchmarks/road_flown.py`` weighs it against the committed plans.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ortools.sat.python import cp_model

from ..errors import InputError
from ..model.geometry import SAME_PLACE, distance_matrix
from ..model.scenario import Scenario
from ..model.vehicles import UAV
from .bounds import distance_to_road, recharge_rate


@dataclass(frozen=True)
class LeastFlown:
    """The least total flight of any plan (module docstring).

    Attributes
    ----------
    distance
        Lower bound on the flown distance, m.
    proven
        Whether CP-SAT proved the partition optimal (the bound is then the
        least flight itself, to the rounding).
    flights
        How many possible flights (sets of points) the programme had.
    points
        The off-road points, as indices into ``scenario.points``.
    uav_time
        Lower bound on the UAV's time flying and recharging, s.
    """

    distance: float
    proven: bool
    flights: int
    points: tuple[int, ...]
    uav_time: float


def least_flown(
    scenario: Scenario,
    uav: UAV,
    *,
    time_limit: float = 30.0,
    max_flights: int = 200_000,
) -> LeastFlown:
    """The least total flight visiting every off-road point (module
    docstring).

    Parameters
    ----------
    scenario
        A scenario with a road network.
    uav
        The UAV (its range, power and recharge rate).
    time_limit
        CP-SAT's limit, s.
    max_flights
        At most this many possible flights are listed.

    Raises
    ------
    InputError
        If the scenario has no road, a point lies beyond a round trip from
        the road, or there are more possible flights than ``max_flights``.
    """
    road = scenario.road
    if road is None:
        raise InputError(
            "least_flown needs a road network: in free terrain the UGV can "
            "stand anywhere"
        )
    idx = np.flatnonzero(scenario.point_nodes < 0)
    if not len(idx):
        return LeastFlown(0.0, True, 0, (), 0.0)
    pts = scenario.points[idx]
    to_road = distance_to_road(pts, road).tolist()
    apart = distance_matrix(pts).tolist()
    costs = possible_flights(to_road, apart, uav.range, max_flights)
    total, proven = _partition(len(idx), costs, time_limit)
    distance = max(0.0, total - 2 * SAME_PLACE * len(idx))
    return LeastFlown(
        distance,
        proven,
        len(costs),
        tuple(int(i) for i in idx),
        flying_time(uav, distance),
    )


def flying_time(uav: UAV, distance: float) -> float:
    """The least time a UAV that starts full spends flying ``distance`` m
    and recharging what it lacks for it, s."""
    tau = distance / uav.speed
    return tau + max(0.0, uav.power * tau - uav.usable_energy) / recharge_rate(
        uav
    )


def possible_flights(to_road, apart, reach: float, max_flights: int):
    """``{bitmask of points: c(S)}`` for every set of points one flight of
    at most ``reach`` can visit (module docstring); ``to_road[i]`` is
    point ``i``'s distance to the road and ``apart[i][j]`` the distance
    between two points."""
    n = len(to_road)
    far = [i for i in range(n) if 2 * to_road[i] > reach]
    if far:
        raise InputError(
            f"an off-road point lies {to_road[far[0]]:.0f} m from the road, "
            f"beyond half the UAV's range ({reach:.0f} m): no flight from "
            "the road reaches it"
        )
    # ends[S][j]: the shortest path from the road through S ending at j.
    level = {1 << j: {j: to_road[j]} for j in range(n)}
    costs = {1 << j: 2 * to_road[j] for j in range(n)}
    while level:
        grown = {}
        for mask, ends in level.items():
            for q in range(mask.bit_length(), n):
                both = mask | (1 << q)
                members = [*ends, q]
                if any(both ^ (1 << j) not in level for j in members):
                    continue  # a subset is no flight: neither is this
                path = {}
                for j in members:
                    sub = level[both ^ (1 << j)]
                    path[j] = min(c + apart[i][j] for i, c in sub.items())
                cost = min(c + to_road[j] for j, c in path.items())
                if cost <= reach:
                    grown[both] = path
                    costs[both] = cost
                    if len(costs) > max_flights:
                        raise InputError(
                            f"more than {max_flights} possible flights: "
                            "raise max_flights, or the scenario is too "
                            "large for the exact partition"
                        )
        level = grown
    return costs


def _partition(n: int, costs: dict, time_limit: float) -> tuple[float, bool]:
    """(a lower bound on the least total cost of flights that visit each
    of ``n`` points once, whether it is proven optimal)."""
    model = cp_model.CpModel()
    masks = list(costs)
    pick = [model.new_bool_var(f"f{k}") for k in range(len(masks))]
    for p in range(n):
        model.add_exactly_one(
            x for x, m in zip(pick, masks, strict=True) if m >> p & 1
        )
    model.minimize(
        sum(int(costs[m]) * x for x, m in zip(pick, masks, strict=True))
    )
    solver = cp_model.CpSolver()
    solver.parameters.max_time_in_seconds = time_limit
    solver.parameters.num_workers = 1
    status = solver.solve(model)
    if status == cp_model.OPTIMAL:
        return float(solver.objective_value), True
    return float(solver.best_objective_bound), False
