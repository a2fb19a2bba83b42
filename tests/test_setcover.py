"""Set cover: greedy covers, CP-SAT is minimal and lists every optimum."""

import itertools

import numpy as np
import pytest

from uavugv.solvers.setcover import cpsat_set_cover, greedy_set_cover


def brute_force(cover):
    """Minimum size and every minimum stop set (the depot always in)."""
    k = cover.shape[1]
    for size in range(0, k):
        found = [
            (0, *rest)
            for rest in itertools.combinations(range(1, k), size)
            if cover[:, [0, *rest]].any(axis=1).all()
        ]
        if found:
            return size + 1, sorted(found)
    raise AssertionError("no cover")


def random_cover(seed, n=9, radius=0.35):
    rng = np.random.default_rng(seed)
    pts = rng.random((n, 2))
    sites = np.vstack([rng.random((1, 2)), pts])
    d = np.hypot(*(pts[:, None] - sites[None]).transpose(2, 0, 1))
    return d <= radius


@pytest.mark.parametrize("seed", range(12))
def test_cpsat_matches_brute_force(seed):
    """CP-SAT's size and its list of optimal sets equal brute force's."""
    cover = random_cover(seed)
    size, sets = brute_force(cover)
    result = cpsat_set_cover(cover, max_solutions=1000)
    assert result.optimal and result.complete
    assert result.size == size
    assert sorted(result.alternatives) == sets


@pytest.mark.parametrize("seed", range(12))
def test_greedy_is_a_cover_no_smaller_than_optimum(seed):
    """Greedy covers every point, includes the depot, is >= the minimum."""
    cover = random_cover(seed)
    result = greedy_set_cover(cover)
    assert result.stops[0] == 0
    assert cover[:, list(result.stops)].any(axis=1).all()
    assert result.size >= brute_force(cover)[0]


def test_cap_on_enumeration():
    """With a cap of 2 only two sets are listed and completeness is off."""
    cover = np.ones((3, 4), dtype=bool)
    cover[:, 0] = False
    result = cpsat_set_cover(cover, max_solutions=2)
    assert result.size == 2 and len(result.alternatives) == 2
    assert not result.complete


def test_a_hard_cover_ends_on_its_work_not_the_clock():
    """A cover too hard for its work limit stops at the same stop sets
    whatever the wall-time cap and however long the solve took, and says
    it is not proven (the sets would otherwise depend on the load)."""
    cover = random_cover(3, n=120, radius=0.15)
    runs = [
        cpsat_set_cover(cover, time_limit=t, work_limit=0.05)
        for t in (30.0, 60.0, 30.0)
    ]
    assert not runs[0].optimal
    assert all(r.alternatives == runs[0].alternatives for r in runs)
    assert cover[:, list(runs[0].stops)].any(axis=1).all()


def test_a_cover_stopped_before_its_first_set_is_the_greedy_one(
    monkeypatch,
):
    """CP-SAT stopped by its limits before any cover (as a slow machine
    with a budget of a second saw): the greedy cover stands in, named as
    such, and still covers every point (it once ended the plan with an
    error)."""
    from ortools.sat.python import cp_model

    class Stopped(cp_model.CpSolver):
        """A solver whose limits end it before its first solution."""

        def Solve(self, model, *args, **kwargs):
            return cp_model.UNKNOWN

        @property
        def deterministic_time(self) -> float:
            return 0.0

    monkeypatch.setattr(cp_model, "CpSolver", Stopped)
    cover = random_cover(3, n=120, radius=0.15)
    result = cpsat_set_cover(cover)
    greedy = greedy_set_cover(cover)
    assert result.method == "greedy" and not result.optimal
    assert result.stops == greedy.stops
    assert cover[:, list(result.stops)].any(axis=1).all()
