"""Meeting places: the entries of a solution."""

import numpy as np
import pytest
from helpers import line_road

from uavugv import UAV, UGV, Scenario
from uavugv.planners.meetings import (
    MEET,
    UAV_POINT,
    UGV_POINT,
    Context,
    Solution,
)
from uavugv.planners.options import RendezvousOptions


def test_entries_put_a_meeting_place_next_to_uav_points():
    """Between two UAV points the meeting place is the road site that
    costs the UAV the least detour; none between two UGV points."""
    ctx = Context(line_road(), UAV(), UGV(), RendezvousOptions(500.0))
    e = ctx.entries(Solution((1, 3), frozenset()))
    kinds = e.kind
    assert kinds[0] == kinds[-1] == MEET
    assert UAV_POINT in kinds and MEET in kinds[1:-1]
    k = kinds.index(MEET, 1)
    assert e.site[k] >= 0
    e2 = ctx.entries(Solution((0, 2, 4), frozenset({0, 2, 4})))
    assert e2.kind.count(MEET) == 2  # only the depot, twice
    assert all(k == UGV_POINT for k in e2.kind[1:-1])


def test_free_terrain_meets_lie_on_the_uav_flight():
    """In free terrain, with free meets on, a meeting place between two
    UAV points lies on the straight flight between them."""
    rng = np.random.default_rng(3)
    s = Scenario((0.0, 0.0), rng.uniform(0, 10000, (8, 2)))
    ctx = Context(s, UAV(), UGV(), RendezvousOptions(free_meets=True))
    e = ctx.entries(Solution(tuple(range(8)), frozenset()))
    for k in range(1, len(e.xy) - 1):
        if e.kind[k] != MEET:
            continue
        a, m, b = (
            np.array(e.xy[k - 1]),
            np.array(e.xy[k]),
            np.array(e.xy[k + 1]),
        )
        along = np.hypot(*(m - a)) + np.hypot(*(b - m))
        assert along == pytest.approx(np.hypot(*(b - a)))
    off = Context(s, UAV(), UGV(), RendezvousOptions(free_meets=False))
    assert MEET not in off.entries(Solution((0, 1), frozenset())).kind[1:-1]
