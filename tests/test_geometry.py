"""Plane geometry: polyline lengths, distance matrices, same place."""

import math

import numpy as np
import pytest

from uavugv.model.geometry import (
    SAME_PLACE,
    distance_matrix,
    points_at,
    polyline_length,
)


def test_polyline_length_sums_the_segments():
    """A 3-4-5 right angle path is 7 long; one point has length 0."""
    assert polyline_length([(0, 0), (3, 0), (3, 4)]) == 7.0
    assert polyline_length([(1, 1)]) == 0.0
    assert polyline_length([]) == 0.0


def test_distance_matrix_against_math_dist():
    """Every entry is math.dist of its pair; one set gives a symmetric
    matrix with a zero diagonal."""
    rng = np.random.default_rng(0)
    a, b = rng.random((5, 2)) * 100, rng.random((3, 2)) * 100
    d = distance_matrix(a, b)
    assert d.shape == (5, 3)
    for i in range(5):
        for j in range(3):
            assert d[i, j] == pytest.approx(math.dist(a[i], b[j]))
    square = distance_matrix(a)
    assert np.allclose(square, square.T) and not np.diag(square).any()


def test_points_at_uses_the_one_metre_tolerance():
    """Points within 1 m of a place are at it; farther ones are not."""
    pts = [(0, 0), (SAME_PLACE, 0), (SAME_PLACE + 0.01, 0), (5, 5)]
    assert points_at(pts, (0, 0)) == [0, 1]
    assert points_at(np.zeros((0, 2)), (0, 0)) == []
