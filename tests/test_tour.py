"""Tours: exact on small cases, good on larger ones."""

import itertools

import numpy as np
import pytest

from uavugv.solvers.tour import solve_tour, tour_length


def matrix(seed, n):
    rng = np.random.default_rng(seed)
    p = rng.random((n, 2))
    return np.hypot(*(p[:, None] - p[None]).transpose(2, 0, 1))


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8])
def test_exact_tour_is_optimal(n):
    """Held-Karp equals brute force over all permutations."""
    d = matrix(n, n)
    best = min(
        tour_length(d, (0, *p)) for p in itertools.permutations(range(1, n))
    )
    result = solve_tour(d)
    assert result.optimal
    assert sorted(result.order) == list(range(n)) and result.order[0] == 0
    assert result.length == pytest.approx(best)


def test_routing_tour_close_to_optimum():
    """On 11 nodes the routing solver is within 2 % of the exact tour."""
    d = matrix(3, 11)
    exact = solve_tour(d).length
    heuristic = solve_tour(d, exact_up_to=0)
    assert heuristic.method == "routing"
    assert sorted(heuristic.order) == list(range(11))
    assert heuristic.length <= 1.02 * exact


def test_same_input_same_tour():
    """The routing tour is deterministic."""
    d = matrix(5, 40)
    assert solve_tour(d).order == solve_tour(d).order
