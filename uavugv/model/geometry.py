"""Plane geometry used everywhere: polyline lengths, distance matrices, the
distance to segments, and the one tolerance that makes two places the
same place.

Lengths are metres.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np

#: Two places closer than this are the same place ("within 1 m").
SAME_PLACE = 1.0


def polyline_length(path) -> float:
    """Length of a polyline given as a sequence of (x, y), m.

    Summed segment by segment in order, so that every caller (timelines,
    the verifier) gets the same floating-point value for the same path.
    """
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(path))


def distance_matrix(a, b=None) -> np.ndarray:
    """(len(a), len(b)) Euclidean distances between two point sets, m.

    ``b`` defaults to ``a`` (the square matrix of one set).
    """
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = a if b is None else np.asarray(b, dtype=float).reshape(-1, 2)
    diff = a[:, None, :] - b[None, :, :]
    return np.hypot(diff[..., 0], diff[..., 1])


def distance_to_segments(points, a, b) -> np.ndarray:
    """(len(points),) distance from each point to the nearest of the
    segments ``a[k]``-``b[k]``, m (at least one segment)."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    ab = b - a
    length2 = np.maximum((ab * ab).sum(axis=1), 1e-12)
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip((rel * ab[None]).sum(axis=2) / length2, 0.0, 1.0)
    foot = a[None] + t[..., None] * ab[None]
    gap = np.hypot(*(points[:, None, :] - foot).transpose(2, 0, 1))
    return gap.min(axis=1)


def points_at(points, place) -> list[int]:
    """Indices of the points at ``place`` (within :data:`SAME_PLACE`)."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(points) == 0:
        return []
    d = np.hypot(*(points - np.asarray(place, dtype=float)).T)
    return [int(i) for i in np.flatnonzero(d <= SAME_PLACE)]
