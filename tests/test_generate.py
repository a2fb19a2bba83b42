"""The generators follow the paper's Table 2 and the reference code."""

import numpy as np
import pytest

from uavugv import UAV, free_scenario, road_scenario
from uavugv.model.scenario import farthest_distance, map_side


@pytest.mark.parametrize(
    ("scale", "n", "side_km"),
    [("small", 30, 15.8), ("medium", 60, 22.4), ("large", 100, 38.7)],
)
def test_table_2_scenarios(scale, n, side_km):
    """Point counts, map sides and the far point outside the coverage."""
    s = free_scenario(scale, seed=1)
    assert s.n_points == n
    side = map_side(
        {"small": 1.5, "medium": 3, "large": 9}[scale], UAV().coverage_radius
    )
    assert side / 1000 == pytest.approx(side_km, abs=0.05)
    assert s.points.min() >= 0 and s.points.max() <= side
    assert farthest_distance(s) > UAV().coverage_radius


def test_seeded():
    """The same seed gives the same scenario, another seed another."""
    a, b, c = (free_scenario("small", seed=k) for k in (4, 4, 5))
    np.testing.assert_array_equal(a.points, b.points)
    assert not np.array_equal(a.points, c.points)


@pytest.mark.parametrize(
    ("scale", "per"), [("small", 12), ("medium", 20), ("large", 34)]
)
def test_road_scenarios(scale, per):
    """Three branches of ``per`` nodes sharing a hub; type B adds points."""
    a = road_scenario(scale, "A", seed=2)
    assert len(a.road.nodes) == 3 * per - 2
    assert len(a.road.edges) == len(a.road.nodes) - 1
    assert (a.point_nodes >= 0).all()
    b = road_scenario(scale, "B", seed=2)
    assert b.n_points > a.n_points
    assert (b.point_nodes < 0).sum() == b.n_points - len(b.road.nodes)
