"""What a split takes from an earlier one: the first change, the shared
tail, the labels before the change, and the time shift of later labels."""

import random

import pytest
from helpers import assert_reuse_costs_as_fresh

from uavugv import UAV, UGV
from uavugv.experiments.suites import make_scenario
from uavugv.planners.meetings import Context, Solution, split
from uavugv.planners.options import RendezvousOptions, TourOptions
from uavugv.planners.reuse import (
    Tail,
    first_change,
    reuse,
    same_tail,
    settled,
    shifted,
)
from uavugv.planners.seeds import starts


def _moved(order, rng):
    """``order`` with one point moved elsewhere."""
    order = list(order)
    p = order.pop(rng.randrange(len(order)))
    order.insert(rng.randrange(len(order) + 1), p)
    return tuple(order)


def _rows(e):
    """Each entry as a comparable tuple (site, kind, x, y)."""
    return [
        (s, k, *xy)
        for s, k, xy in zip(e.site, e.kind, e.xy_array.tolist(), strict=True)
    ]


@pytest.mark.parametrize("suite", ["free", "road"])
def test_first_change_and_shared_tail_match_a_plain_comparison(suite):
    """Against entry-by-entry comparison of two solutions' entries, one
    a point moved from the other (20 random moves)."""
    s = make_scenario(suite, "small", 1)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    rng = random.Random(4)
    base = Solution(tuple(range(s.n_points)), frozenset())
    a = ctx.entries(base)
    for _ in range(20):
        b = ctx.entries(Solution(_moved(base.order, rng), frozenset()))
        ra, rb = _rows(a), _rows(b)
        m = next(
            (k for k, (x, y) in enumerate(zip(ra, rb)) if x != y),
            min(len(ra), len(rb)),
        )
        assert first_change(a, b) == m
        tail = 0
        while (
            tail < min(len(ra), len(rb)) - m and ra[-1 - tail] == rb[-1 - tail]
        ):
            tail += 1
        assert same_tail(a, b, m) == tail


def test_shifted_labels():
    """Labels with the same fuels, each later by one time: that time;
    other fuels, a time that is not one shift, or another count: None."""
    there = [(10.0, 5.0), (20.0, 7.0)]
    assert shifted([(13.5, 5.0), (23.5, 7.0)], there) == pytest.approx(3.5)
    assert shifted([(13.5, 5.0), (23.5, 8.0)], there) is None
    assert shifted([(13.5, 5.0), (24.5, 7.0)], there) is None
    assert shifted([(13.5, 5.0)], there) is None


def test_settled_answers_the_same_from_its_shifts():
    """Rendezvous 0-5, the shared tail from 2 on (the base one entry
    later), every label the base's 4 s later except at 4 in one case: the
    shift (or None) at each step, the tail's shifts filled as the steps
    ask, and the same answers read from them as weighed afresh."""
    rendezvous = list(range(6))
    chain = (list(range(8)), list(range(8)), list(range(8)))
    base = {i + 1: [(10.0 * i, 5.0)] for i in range(6)}
    for odd in (False, True):
        front = {i: [(10.0 * i + 4.0, 5.0)] for i in range(6)}
        if odd:
            front[4] = [(44.0, 6.0)]
        tail = Tail(2, 1, base, {})
        for jj in range(2, 5):
            # Legs span two rendezvous at most: the one after jj starts
            # from jj or jj - 1.
            plain = settled(
                jj, rendezvous, front, Tail(2, 1, base, {}), chain, 2, 1e9
            )
            args = (jj, rendezvous, front, tail, chain, 2, 1e9)
            assert settled(*args) == plain
            assert settled(*args) == plain
            wanted = None if jj == 2 or (odd and jj >= 4) else 4.0
            assert plain == (None if wanted is None else pytest.approx(4.0))
        assert set(tail.shifts) <= {2, 3, 4}


@pytest.mark.parametrize("suite", ["free", "road"])
def test_reused_labels_are_the_base_labels_and_cost_as_a_fresh_split(suite):
    """The labels before the first change are the base's, the programme
    starts at the first rendezvous at or after it, and the split that
    reuses them (whole, or stopped early for a cost) costs exactly what
    a fresh split does."""
    s = make_scenario(suite, "small", 2)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    rng = random.Random(9)
    base_sol = next(starts(ctx, TourOptions(), 5))
    e0 = ctx.entries(base_sol)
    _, _, fronts = split(ctx, e0)
    capacity = UAV().capacity
    fresh, _, tail = reuse(e0, None, [0], True, (0.0, capacity, None, None))
    assert fresh == {0: [(0.0, capacity, None, None)]}
    assert tail.start == len(e0.site)
    for _ in range(10):
        moved = Solution(_moved(base_sol.order, rng), base_sol.driven)
        e = ctx.entries(moved)
        rendezvous = [k for k in range(len(e.site)) if e.site[k] >= 0]
        front, first, _ = reuse(e, (e0, fronts), rendezvous, True, ())
        m = first_change(e0, e)
        assert front == {j: f for j, f in fronts.items() if j < m}
        # Labelled afresh from the first rendezvous at or after the change
        # (never the depot's, which holds the start).
        assert all(j < m for j in rendezvous[1:first])
        assert first == len(rendezvous) or rendezvous[first] >= m or first == 1
        assert_reuse_costs_as_fresh(split, ctx, e, (e0, fronts))
