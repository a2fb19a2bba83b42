"""The local search's moves and their granular filter: each move's
lengthening, known from the edges it changes, is the tour's length after
it less before it; the filter keeps exactly the moves within its limit,
in the same order; the search filters on tours of ``granular_from``
points or more only, and its plans verify."""

from __future__ import annotations

import itertools
import math
import random

import numpy as np
import pytest
from helpers import assert_valid, without_timings

from uavugv import UAV, UGV, free_scenario
from uavugv.experiments.suites import make_scenario
from uavugv.planners.meetings import Context, Solution
from uavugv.planners.moves import moves_at, tour_length
from uavugv.planners.options import RendezvousOptions
from uavugv.planners.rendezvous import _Search, rendezvous


def _setting(suite: str, scale: str, index: int, seed: int):
    s = make_scenario(suite, scale, index)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    order = list(range(s.n_points))
    random.Random(seed).shuffle(order)
    drives = np.flatnonzero(ctx.can_drive).tolist()
    sol = Solution(tuple(order), frozenset(drives[::2]))
    return ctx, sol, _Search(ctx, math.inf).near


def test_tour_length_is_the_sum_of_its_legs():
    """Depot, the points in order, depot: the flown length."""
    s = free_scenario(1.5, 5, seed=2)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    order = (3, 0, 4, 1, 2)
    stops = [s.depot, *(s.points[p] for p in order), s.depot]
    legs = sum(math.dist(a, b) for a, b in itertools.pairwise(stops))
    assert tour_length(ctx.flown, order) == pytest.approx(legs)


@pytest.mark.parametrize(
    ("suite", "scale", "index", "seed"),
    [
        ("free", "small", 1, 0),
        ("road", "small", 2, 1),
        ("grid", "small", 3, 2),
    ],
)
def test_the_filter_keeps_the_moves_within_its_limit(
    suite, scale, index, seed
):
    """At every position of a random tour, the filtered moves are the
    unfiltered ones (same order) whose tour grows by at most the limit,
    every hand-over among them; with an infinite limit, all of them."""
    ctx, sol, near = _setting(suite, scale, index, seed)
    before = tour_length(ctx.flown, sol.order)
    kept_some = dropped_some = False
    for i in range(len(sol.order)):
        every = list(moves_at(sol, i, near, ctx.can_drive))
        assert every == list(
            moves_at(sol, i, near, ctx.can_drive, ctx.flown, math.inf)
        )
        grows = [tour_length(ctx.flown, c.order) - before for c in every]
        # A limit halfway between two distinct lengthenings (of those
        # that lengthen the tour, as the search's limit is positive).
        steps = sorted({round(g, 3) for g in grows if g > 0} | {0.0})
        half = len(steps) // 2
        limit = (steps[half - 1] + steps[half]) / 2 if half else 1.0
        kept = list(moves_at(sol, i, near, ctx.can_drive, ctx.flown, limit))
        expected = [
            c
            for c, g in zip(every, grows)
            if g <= limit or c.driven != sol.driven
        ]
        assert kept == expected
        assert all(c in kept for c in every if c.driven != sol.driven)
        kept_some |= len(kept) > 0
        dropped_some |= len(kept) < len(every)
    assert kept_some and dropped_some


def test_the_search_filters_from_granular_from_points():
    """The filter's bound is ``granularity`` mean edges on a tour of
    ``granular_from`` points or more, and off below that or at 0."""
    ctx, sol, _ = _setting("road", "small", 2, 3)
    n = len(sol.order)
    mean_edge = tour_length(ctx.flown, sol.order) / (n + 1)
    for options, factor in (
        (RendezvousOptions(granularity=0.5, granular_from=n), 0.5),
        (RendezvousOptions(granularity=0.5, granular_from=n + 1), None),
        (RendezvousOptions(granularity=0.0, granular_from=0), None),
    ):
        ctx.options = options
        flown, limit = _Search(ctx, math.inf).granular_limit(sol)
        if factor is None:
            assert (flown, limit) == (None, math.inf)
        else:
            assert limit == pytest.approx(factor * mean_edge)


@pytest.mark.parametrize("granularity", [0.25, 2.0])
def test_granular_plans_verify_and_repeat(granularity):
    """A granular search (on whatever the tour's size) plans a mission
    that verifies, and the same one twice."""
    s = make_scenario("road", "small", 2)
    options = RendezvousOptions(
        max_evals=1500,
        polish_evals=100,
        granularity=granularity,
        granular_from=0,
    )
    plans = [
        rendezvous(s, UAV(), UGV(), time_limit=120.0, options=options)
        for _ in range(2)
    ]
    assert plans[0] is not None
    assert_valid(plans[0])
    first, second = (without_timings(p.to_dict()) for p in plans)
    assert first == second
