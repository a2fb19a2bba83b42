"""Routing search parameters: both limits set, guided local search."""

from ortools.constraint_solver import routing_enums_pb2

from uavugv.solvers.routing import search_parameters


def test_both_limits_are_set():
    """The solution limit ends searches; the time limit caps them."""
    p = search_parameters(2.5, 123)
    assert p.solution_limit == 123
    assert p.time_limit.ToMilliseconds() == 2500
    assert (
        p.local_search_metaheuristic
        == routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    assert search_parameters(0.0001, 1).time_limit.ToMilliseconds() == 1
