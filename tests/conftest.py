"""Tiny named scenarios that are easy to reason about."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from uavugv import RoadNetwork, Scenario

# The tests import their shared helpers as ``from helpers import ...``.
sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture
def four_points() -> Scenario:
    """Depot at the origin, four points 5-12 km away: one needs a stop."""
    return Scenario(
        (0.0, 0.0),
        np.array([[5000, 0], [9000, 3000], [12000, 0], [3000, -4000]]),
        name="four",
    )


@pytest.fixture
def line_road() -> Scenario:
    """A straight 20 km road of 11 nodes; points on it and beside it."""
    nodes = np.c_[np.linspace(0, 20000, 11), np.zeros(11)]
    edges = np.c_[np.arange(10), np.arange(1, 11)]
    points = np.vstack([nodes[[3, 7, 10]], [[6000, 3000], [15000, -5000]]])
    return Scenario((0.0, 0.0), points, RoadNetwork(nodes, edges), name="line")


@pytest.fixture
def tiny_free(request) -> Scenario:
    """Seven random points on a 16 km map (seeded)."""
    rng = np.random.default_rng(7)
    return Scenario(
        (8000.0, 8000.0), rng.uniform(0, 16000, (7, 2)), name="tiny"
    )
