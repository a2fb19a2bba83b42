"""Allocation of points to subproblems (paper section 4.2.1)."""

import itertools

import numpy as np
import pytest

from uavugv.solvers.allocation import allocate


def _brute_force(order, cover, ugv_visited):
    """Each point goes to the first subproblem whose destination covers it
    (subproblem 1 also takes the depot's), written out directly."""
    owner = {}
    for p in range(len(cover)):
        if p in ugv_visited:
            continue
        if len(order) == 1:
            owner[p] = 0
            continue
        for i in range(1, len(order)):
            if cover[p, order[i]] or (i == 1 and cover[p, order[0]]):
                owner[p] = i - 1
                break
    return owner


@pytest.mark.parametrize("seed", range(6))
def test_allocation_equals_the_rule_written_out(seed):
    """On random covers every point the UGV does not visit lands in
    exactly one subproblem, the one the rule names."""
    rng = np.random.default_rng(seed)
    n, k = 9, 5
    cover = rng.random((n, k)) < 0.35
    cover[:, 0] |= ~cover.any(axis=1)  # make it a cover
    order = [0, *rng.permutation(np.arange(1, k)).tolist()]
    ugv_visited = {int(rng.integers(n))}
    subproblems = allocate(order, cover, sorted(ugv_visited))
    assert [(sp.origin, sp.destination) for sp in subproblems] == list(
        itertools.pairwise(order)
    )
    got = {p: i for i, sp in enumerate(subproblems) for p in sp.points}
    assert got == _brute_force(order, cover, ugv_visited)


def test_depot_only_is_one_round_subproblem():
    """With the depot the only stop, one subproblem from it to it."""
    cover = np.ones((3, 1), dtype=bool)
    (sp,) = allocate([0], cover)
    assert (sp.origin, sp.destination, sp.points) == (0, 0, (0, 1, 2))


def test_uncovered_point_is_an_error():
    """A point no stop covers means the stops are no cover."""
    cover = np.array([[True, False], [False, False]])
    with pytest.raises(ValueError, match="point 1"):
        allocate([0, 1], cover)
