"""Typed plan records: each method records its own kind of details."""

import pytest

from uavugv import METHODS, PlanInfo, free_scenario, plan
from uavugv.model.info import LowerBound
from uavugv.model.records import (
    PaperDetails,
    RendezvousDetails,
    SplitDetails,
    UgvOnlyDetails,
)


@pytest.fixture(scope="module")
def plans():
    s = free_scenario("small", 10, seed=2)
    return {m: plan(s, m, time_limit=30) for m in METHODS}


def test_each_method_records_its_kind(plans):
    """ugv-only, the paper's framework and best record typed details."""
    assert isinstance(plans["ugv-only"].info.details, UgvOnlyDetails)
    assert isinstance(plans["paper-cp"].info.details, PaperDetails)
    assert plans["paper-cp"].info.details.cover.method == "cp-sat"
    best = plans["best"].info
    assert best.chosen in {c.method for c in best.candidates}
    if best.chosen == "leapfrog":
        assert isinstance(best.details, SplitDetails)
    for p in plans.values():
        assert isinstance(p.info.lower_bound, LowerBound)
        assert p.info.compute_time > 0


def test_rendezvous_details_round_trip():
    """A meet-anywhere record writes and reads back the same."""
    d = RendezvousDetails(((1.0, 2.0),), (2, 0, 1), (0,), 3)
    assert RendezvousDetails.from_dict(d.to_dict()) == d
    assert PlanInfo.from_dict(d.to_dict()).details == d
