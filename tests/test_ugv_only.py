"""The UGV-only baseline: a shortest tour through every point, the UAV at
home; refused when a point is off the road."""

import itertools

import numpy as np
import pytest
from helpers import assert_valid

from uavugv import InfeasibleError, Scenario, plan
from uavugv.model.geometry import distance_matrix
from uavugv.solvers.tour import tour_length


def test_ugv_only_refuses_off_road_points(line_road):
    """ugv-only names an off-road point instead of skipping it."""
    with pytest.raises(InfeasibleError, match="point 3"):
        plan(line_road, "ugv-only")


def test_ugv_only_drives_the_shortest_tour():
    """On 6 points the UGV's tour is the brute-force shortest, and the UAV
    never leaves the depot."""
    rng = np.random.default_rng(4)
    s = Scenario((0.0, 0.0), rng.uniform(-5000, 5000, (6, 2)))
    p = plan(s, "ugv-only")
    assert_valid(p)
    d = distance_matrix(np.vstack([s.depot, s.points]))
    best = min(
        tour_length(d, (0, *q)) for q in itertools.permutations(range(1, 7))
    )
    driven = sum(leg.length for leg in p.ugv_legs)
    assert driven == pytest.approx(best)
    assert all(leg.mode == "wait" for leg in p.uav_legs)
    assert p.metrics.uav_energy == 0
