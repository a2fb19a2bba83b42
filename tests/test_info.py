"""PlanInfo: every method's record round-trips through the plan file's
``info``; what the project does not know is kept."""

import pytest

from uavugv import METHODS, PlanInfo, free_scenario, plan
from uavugv.model.records import SplitDetails


@pytest.fixture(scope="module")
def plans():
    s = free_scenario("small", 10, seed=2)
    return {m: plan(s, m, time_limit=30) for m in METHODS}


@pytest.mark.parametrize("method", METHODS)
def test_info_round_trips(plans, method):
    """from_dict(to_dict(info)) gives the same record and the same dict."""
    info = plans[method].info
    again = PlanInfo.from_dict(info.to_dict())
    assert again == info
    assert again.to_dict() == info.to_dict()


def test_unknown_fields_are_kept():
    """A file's own info fields survive a round trip in ``extra``."""
    d = {"stops": [], "tour": [2, 0, 1], "solver": "mine", "gap": 0.5}
    info = PlanInfo.from_dict(d)
    assert isinstance(info.details, SplitDetails)
    assert info.details.order == (2, 0, 1)
    assert info.extra == {"solver": "mine"} and info.gap == 0.5
    assert info.to_dict() == d


def test_garbage_info_is_not_an_error():
    """An info object of the wrong shape is kept whole, untyped."""
    d = {"subproblems": "many", "chosen": ["x"]}
    info = PlanInfo.from_dict(d)
    assert info.details is None
    assert info.to_dict() == d
