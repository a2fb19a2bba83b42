"""Search parameters shared by the OR-Tools routing models (tours and
sorties), so that both stop the same way: guided local search from a
cheapest-arc start, ended by a solution limit, capped by a time limit."""

from __future__ import annotations

from ortools.constraint_solver import pywrapcp, routing_enums_pb2


def search_parameters(time_limit: float, solution_limit: int):
    """Routing search parameters with both limits set."""
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = (
        routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    )
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    params.time_limit.FromMilliseconds(max(1, int(time_limit * 1000)))
    params.solution_limit = solution_limit
    return params
