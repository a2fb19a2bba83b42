"""Held and Karp's ascent on any symmetric metric: below the exact tour
(brute force), at least the plain 1-tree, exact on a tour-shaped instance."""

import itertools

import numpy as np
import pytest

from uavugv.solvers.held_karp import held_karp_ascent
from uavugv.solvers.tour import tour_length


def _shortest_paths(w: np.ndarray) -> np.ndarray:
    """The metric closure of a weighted complete graph (Floyd-Warshall)."""
    d = w.copy()
    for k in range(len(d)):
        d = np.minimum(d, d[:, k : k + 1] + d[k : k + 1, :])
    return d


@pytest.mark.parametrize("seed", range(4))
def test_ascent_below_the_exact_tour_on_a_non_euclidean_metric(seed):
    rng = np.random.default_rng(seed)
    w = rng.random((8, 8)) * 1000 + 1
    d = _shortest_paths(np.minimum(w, w.T))
    np.fill_diagonal(d, 0.0)
    exact = min(
        tour_length(d, (0, *q)) for q in itertools.permutations(range(1, 8))
    )
    bound = held_karp_ascent(d, 150)
    assert bound <= exact + 1e-6
    assert bound >= held_karp_ascent(d, 1) - 1e-9


def test_ascent_is_exact_on_points_around_a_circle():
    """Points on a circle: the shortest tour is the polygon, and the 1-tree
    bound reaches it."""
    angle = np.linspace(0, 2 * np.pi, 9)[:-1]
    xy = np.column_stack([np.cos(angle), np.sin(angle)]) * 1000
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    polygon = tour_length(d, tuple(range(8)))
    assert held_karp_ascent(d, 150) == pytest.approx(polygon, rel=1e-6)
