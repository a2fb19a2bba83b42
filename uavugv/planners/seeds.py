"""Where the meet-anywhere search starts
(:mod:`uavugv.planners.rendezvous`).

:func:`starts` gives the initial solutions: the shortest flown tour with
the UAV flying everything and with the UGV on its own points, and on a
road the UGV's road tour with the UAV's points inserted, each in both
directions. :func:`seeds` picks those the search runs from. Where a search
ends depends more on where it starts than on how short the start is (on
the authors' medium scenario, searched from each start alone, the best end
came from the longest start, and the shortest start ended 16.7 min above
it), so besides the shortest start (leapfrog's tour among them) the search
also runs from the shortest flown tour with each set of driven points.
"""

from __future__ import annotations

import numpy as np

from ..solvers.tour import solve_tour
from .leapfrog import road_first_tour
from .meetings import Context, Solution, evaluate
from .options import Budget, LeapfrogOptions, TourOptions


def _each_once(order) -> tuple[int, ...]:
    """``order`` with each point at its first place only: the search's
    orders hold every point once."""
    return tuple(dict.fromkeys(order))


def starts(
    ctx: Context,
    tour: TourOptions,
    time_limit: float,
    reach_fraction: float = LeapfrogOptions.reach_fraction,
):
    """Initial solutions: the shortest flown tour with the UAV flying
    everything and with the UGV on its own points, and on a road the UGV's
    road tour with the UAV's points inserted (as in leapfrog, within
    ``reach_fraction`` of the UAV's range); each in both directions.
    ``time_limit`` caps the tour calls together: each gets what is left."""
    s, g = ctx.scenario, ctx.ground
    clock = Budget(time_limit)
    flown = solve_tour(
        ctx.flown,
        time_limit=clock.cap(time_limit),
        solution_limit=tour.solution_limit,
    )
    on_road = frozenset(int(p) for p in np.flatnonzero(ctx.can_drive))
    tours = [([k - 1 for k in flown.order[1:]], frozenset())]
    if s.road is not None:
        tours.append((tours[0][0], on_road))
        reach = reach_fraction * ctx.uav.range
        for sorties in (False, True):
            limit = clock.cap(time_limit)
            order = road_first_tour(
                g, ctx.flown, limit, tour.solution_limit, reach, sorties
            )
            tours.append((order, on_road))
    for order, driven in tours:
        for way in (order, order[::-1]):
            # A point the road-first tour repeats (a round trip) once.
            yield Solution(_each_once(way), driven)


def seeds(
    ctx: Context,
    warm: tuple[tuple[int, ...], ...],
    tour: TourOptions,
    time_limit: float,
    reach_fraction: float = LeapfrogOptions.reach_fraction,
    every: bool = False,
) -> list:
    """The solutions the search runs from, each with its split
    (:func:`~uavugv.planners.meetings.evaluate`): the shortest of the
    ``warm`` giant tours (leapfrog's, each point once) and the
    :func:`starts`, first; then the starts with the first start's order
    (the shortest flown tour with each set of driven points) that are not
    that one, or with ``every``, every other warm tour and start, in that
    order. Infeasible ones are left out, and each solution comes once;
    none at all where no start is feasible. ``time_limit`` caps the
    starts' tour calls together."""
    # Leapfrog's giant tour may repeat a point (a round trip on the road).
    warm_starts = [Solution(_each_once(o), frozenset()) for o in warm]
    found_starts = list(starts(ctx, tour, time_limit, reach_fraction))
    feasible = evaluated(ctx, (*warm_starts, *found_starts))
    if not feasible:
        return []
    first = shortest(feasible)
    flown = found_starts[0].order
    return [first] + [
        seed
        for seed in feasible
        if (every or seed[0].order == flown) and seed[0] != first[0]
    ]


def evaluated(ctx: Context, solutions) -> list:
    """Each of ``solutions`` once (at its first place), with its split
    (:func:`~uavugv.planners.meetings.evaluate`, on ``ctx``'s splitter),
    the infeasible ones left out."""
    found = {}
    for sol in solutions:
        if sol not in found:
            found[sol] = evaluate(ctx, sol)
    return [(sol, f) for sol, f in found.items() if f is not None]


def shortest(feasible: list):
    """The evaluated solution of least mission time (the first of those
    that tie)."""
    return min(feasible, key=_cost)


def _cost(seed) -> float:
    """The mission time of an evaluated solution, s."""
    return seed[1][0]
