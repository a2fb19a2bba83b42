"""best is never worse than ugv-only or paper-cp, and carries its gap."""

import pytest
from conftest import assert_valid

from uavugv import InfeasibleError, plan
from uavugv.experiments.suites import make_scenario


@pytest.mark.parametrize(
    ("suite", "scale", "index"),
    [
        ("free", "small", 1),
        ("free", "small", 2),
        ("road", "small", 1),
        ("road", "small", 2),
        ("free", "medium", 3),
    ],
)
def test_best_is_never_worse(suite, scale, index):
    """best <= ugv-only (where feasible) and <= paper-cp; plans verify."""
    s = make_scenario(suite, scale, index)
    best = plan(s, "best")
    assert_valid(best)
    cp = plan(s, "paper-cp")
    assert best.mission_time <= cp.mission_time + 1e-6
    try:
        alone = plan(s, "ugv-only")
    except InfeasibleError:
        alone = None
    if alone is not None:
        assert best.mission_time <= alone.mission_time + 1e-6
    bound = best.info.lower_bound.bound
    assert 0 < bound <= best.mission_time
    assert best.info.gap == pytest.approx(1 - bound / best.mission_time)
    assert best.info.candidate(best.info.chosen) is not None


def test_every_method_reports_a_bound_below_its_mission(four_points):
    """The lower bound holds under every method's plan."""
    for method in ("ugv-only", "paper-greedy", "paper-cp", "best"):
        p = plan(four_points, method)
        assert p.info.lower_bound.bound <= p.mission_time + 1e-9
