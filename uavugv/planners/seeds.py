"""Where the meet-anywhere search starts
(:mod:`uavugv.planners.rendezvous`).

:func:`starts` gives the initial solutions: the shortest flown tour with
the UAV flying everything and with the UGV on its own points, and on a
road the UGV's road tour with the UAV's points inserted (with and without
round trips from the road), each in both directions. :func:`seeds` picks
those the search runs from. Where a search ends depends more on where it
starts than on how short the start is (on the authors' medium scenario,
searched from each start alone, the best end came from the longest start,
and the shortest start ended 16.7 min above it), so besides the shortest
start (leapfrog's tour among them) the search also runs from the shortest
flown tour (on a road with the UGV on its points) and, on a road, from the
road-first tours. Searched from every start, on the road suite the
road-first tours' searches ended lowest on 25 of the 30 scenarios (the
flown tours' up to 12 % above the best on large type B roads, targets off
the road); on the street grid, where no target is on a street, the
road-first tours are mostly infeasible and the flown tour is the seed.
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
    ``reach_fraction`` of the UAV's range; without and with round trips
    from the road), each in both directions. ``time_limit`` caps the tour
    calls together: each gets what is left."""
    for _kind, sol in kinds_of_starts(ctx, tour, time_limit, reach_fraction):
        yield sol


#: The kinds of start :func:`kinds_of_starts` names, in its order.
FLOWN, FLOWN_ROAD, ROAD_FIRST, ROAD_FIRST_SORTIES = (
    "flown",
    "flown, the UGV on the road",
    "road first",
    "road first, with round trips",
)


def kinds_of_starts(
    ctx: Context,
    tour: TourOptions,
    time_limit: float,
    reach_fraction: float = LeapfrogOptions.reach_fraction,
) -> list[tuple[str, Solution]]:
    """The :func:`starts`, each with its kind (:data:`FLOWN`,
    :data:`FLOWN_ROAD`, :data:`ROAD_FIRST`, :data:`ROAD_FIRST_SORTIES`),
    each tour forwards then backwards."""
    s, g = ctx.scenario, ctx.ground
    clock = Budget(time_limit)
    flown = solve_tour(
        ctx.flown,
        time_limit=clock.cap(time_limit),
        solution_limit=tour.solution_limit,
    )
    on_road = frozenset(int(p) for p in np.flatnonzero(ctx.can_drive))
    tours = [(FLOWN, [k - 1 for k in flown.order[1:]], frozenset())]
    if s.road is not None:
        tours.append((FLOWN_ROAD, tours[0][1], on_road))
        reach = reach_fraction * ctx.uav.range
        for kind, sorties in ((ROAD_FIRST, False), (ROAD_FIRST_SORTIES, True)):
            limit = clock.cap(time_limit)
            order = road_first_tour(
                g, ctx.flown, limit, tour.solution_limit, reach, sorties
            )
            tours.append((kind, order, on_road))
    # A point the road-first tour repeats (a round trip) once.
    return [
        (kind, Solution(_each_once(way), driven))
        for kind, order, driven in tours
        for way in (order, order[::-1])
    ]


#: The kinds of start :func:`seeds` searches from on a road (both ways),
#: besides the shortest start and the flown tour with the UGV on its
#: points (forwards).
ROAD_SEEDS = (ROAD_FIRST, ROAD_FIRST_SORTIES)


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
    :func:`starts`, first; then the shortest flown tour (forwards; on a
    road with the UGV on its points) and on a road the road-first tours
    (both ways, without and with round trips), those that are not the
    first; with ``every``, every other warm tour and
    start, in that order. Infeasible ones are left out,
    and each solution comes once; none at all where no start is feasible.
    ``time_limit`` caps the starts' tour calls together."""
    # Leapfrog's giant tour may repeat a point (a round trip on the road).
    warm_starts = [Solution(_each_once(o), frozenset()) for o in warm]
    kinds = kinds_of_starts(ctx, tour, time_limit, reach_fraction)
    feasible = evaluated(ctx, (*warm_starts, *(sol for _, sol in kinds)))
    if not feasible:
        return []
    first = shortest(feasible)
    # The shortest flown tour forwards (on a road with the UGV on its
    # points: next to the road-first tours, the flown tour without them
    # shortened none of the 63 road, grid and authors' scenarios searched
    # from every start), and the road-first tours.
    # Leapfrog's tour is not a seed of its own on a road: searched from
    # every start it ended lowest on road type B medium-08 and -06 only
    # (-1.2 min on that group's mean), and as a seed it took about a
    # quarter more compute, so that road large-06 hit the 120 s limit
    # (386.4 against 382.4 min) on one core.
    flown = FLOWN if ctx.scenario.road is None else FLOWN_ROAD
    picked = {sol for kind, sol in kinds[::2] if kind == flown} | {
        sol for kind, sol in kinds if kind in ROAD_SEEDS
    }
    return [first] + [
        seed
        for seed in feasible
        if (every or seed[0] in picked) and seed[0] != first[0]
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
