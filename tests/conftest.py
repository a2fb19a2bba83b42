"""Tiny named scenarios that are easy to reason about."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from uavugv import RoadNetwork, Scenario

# The tests import their shared helpers as ``from helpers import ...``.
sys.path.insert(0, str(Path(__file__).parent))

#: The files that take longest (minutes: a fresh install, the site built
#: with its notebooks, the README's blocks), started first so that the
#: workers (``-n auto --dist loadfile``, without xdist's reordering by test
#: count, which would start these few-test files last) end together; the
#: others follow in their usual order.
SLOW_FIRST = (
    "tests/test_api.py",
    "tests/test_readme_blocks.py",
    "tests/test_site.py",
    "tests/test_pairs.py",
    "tests/test_reference_plans.py",
    "tests/test_rendezvous.py",
    "tests/test_readme.py",
    "tests/test_cli.py",
    "tests/test_properties.py",
    "tests/test_browser.py",
    "tests/test_teams.py",
    "notebooks/09_fleets.ipynb",
)


def pytest_collection_modifyitems(config, items):
    rank = {name: k for k, name in enumerate(SLOW_FIRST)}
    order = {id(item): k for k, item in enumerate(items)}

    def key(item):
        name = item.nodeid.split("::", 1)[0]
        return (rank.get(name, len(rank)), order[id(item)])

    items.sort(key=key)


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


@pytest.fixture(scope="module")
def clone(tmp_path_factory) -> Path:
    """A copy of the repository's tracked files, as a fresh clone holds
    them (one per test module: the README tests run in it)."""
    from readme_copy import copy_of_the_repository

    return copy_of_the_repository(tmp_path_factory)
