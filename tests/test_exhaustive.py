"""The exhaustive search on tiny scenarios: verified, and no worse than
the planners it is the yardstick of."""

import pytest
from helpers import assert_valid

from uavugv import UAV, UGV, free_scenario, plan
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive, exhaustive_leapfrog
from uavugv.solvers.bounds import mission_lower_bound


@pytest.mark.parametrize("seed", range(3))
def test_tiny_best_against_exhaustive_search(seed):
    """On 6 points: bound <= exhaustive optimum <= leapfrog's split."""
    uav, ugv = UAV(), UGV()
    s = free_scenario(1.0, 6, seed=seed)
    g = Ground.of(s)
    exact = exhaustive(g, uav, ugv)
    assert_valid(exact)
    assert exact.mission_time <= exhaustive_leapfrog(g, uav, ugv).mission_time
    best = plan(s, "best")
    assert_valid(best)
    frog = best.info.candidate("leapfrog").mission_time
    assert exact.mission_time <= frog + 1e-6
    bound = mission_lower_bound(s, uav, ugv).bound
    assert bound <= exact.mission_time and bound <= best.mission_time


def test_spanning_search_refuses_more_than_six_points():
    """The spanning search is for at most 6 points: more is an error."""
    from uavugv import InputError
    from uavugv.planners.exhaustive import exhaustive_with_spans

    s = free_scenario(1.0, 7, seed=1)
    with pytest.raises(InputError, match="<= 6 points"):
        exhaustive_with_spans(Ground.of(s), UAV(), UGV())
