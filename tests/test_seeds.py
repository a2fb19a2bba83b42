"""Where the meet-anywhere search starts: the starts share their time
limit, the seeds are the shortest start, the shortest flown tour and on a road
the road-first tours, and the search keeps the shortest of what each seed
gives."""

from __future__ import annotations

import math

import pytest
from helpers import assert_valid, record_time_limits

from uavugv import UAV, UGV, free_scenario
from uavugv.experiments.suites import make_scenario
from uavugv.planners.meetings import Context, evaluate
from uavugv.planners.options import RendezvousOptions, TourOptions
from uavugv.planners.rendezvous import improve, polish, rendezvous
from uavugv.planners.seeds import (
    FLOWN,
    FLOWN_ROAD,
    ROAD_FIRST,
    ROAD_FIRST_SORTIES,
    ROAD_SEEDS,
    kinds_of_starts,
    seeds,
    starts,
)


def test_the_starts_share_their_time_limit(monkeypatch):
    """The starts' tour calls (a road scenario has three) share one time
    limit, each given what is left of it, no longer the whole limit each."""
    limits = record_time_limits(
        monkeypatch,
        "solve_tour",
        "uavugv.planners.seeds",
        "uavugv.planners.leapfrog",
    )
    s = make_scenario("road", "small", 2)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    found = list(starts(ctx, TourOptions(time_limit=10.0), time_limit=2.0))
    assert len(found) == 8  # four tours, each both ways
    assert len(limits) == 3
    assert all(0 < limit <= 2.0 for limit in limits)
    assert limits[-1] < limits[0]


@pytest.mark.parametrize(("suite", "index"), [("road", 2), ("free", 1)])
def test_the_seeds_are_the_shortest_start_and_the_picked_tours(suite, index):
    """The first seed is the shortest of the starts and the warm tour (the
    first of them where two tie); the others are the shortest flown tour
    (forwards; on a road with the UGV on its points) and on a road the four
    road-first tours (both ways, without and with round trips), those that
    are not the first, each feasible and once; a warm tour that repeats a
    point is taken once."""
    s = make_scenario(suite, "small", index)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    tour = TourOptions(time_limit=600.0)
    kinds = kinds_of_starts(ctx, tour, 600.0)
    found = [sol for _, sol in kinds]
    assert found == list(starts(ctx, tour, 600.0))
    warm = tuple(reversed(found[0].order))
    picked = seeds(ctx, (warm + warm[:1],), tour, 600.0)
    costs = [f[0] for f in (evaluate(ctx, sol) for sol in found) if f]
    first, *others = picked
    assert first[1][0] <= min(costs) + 1e-9
    assert len(first[0].order) == s.n_points
    want = [kinds[0][1] if suite == "free" else kinds[2][1]]
    if suite == "free":
        assert [k for k, _ in kinds] == [FLOWN, FLOWN]
    else:
        assert [k for k, _ in kinds] == [
            k
            for k in (FLOWN, FLOWN_ROAD, ROAD_FIRST, ROAD_FIRST_SORTIES)
            for _ in (0, 1)
        ]
        road_first = (ROAD_FIRST, ROAD_FIRST_SORTIES)
        assert road_first == ROAD_SEEDS
        want += [sol for k, sol in kinds if k in road_first]
        assert len(want) == 5
    feasible = [sol for sol in want if evaluate(ctx, sol) is not None]
    assert [sol for sol, _ in others] == [
        sol for sol in dict.fromkeys(feasible) if sol != first[0]
    ]
    assert others
    assert all(f is not None for _, f in others)
    assert len({sol for sol, _ in picked}) == len(picked)


@pytest.mark.parametrize(
    ("suite", "index"), [("road", 10), ("free", 1), ("grid", 2)]
)
def test_the_search_keeps_the_shortest_of_its_seeds(suite, index):
    """The search runs from each seed on a budget of its own and keeps the
    shortest: its mission is the least of what each seed gives alone, so
    never longer than the search from the shortest start alone, and on
    these three scenarios (small road 10, free 1, grid 2) shorter: there
    another seed's search ends below the shortest start's."""
    s = make_scenario(suite, "small", index)
    opts = RendezvousOptions(max_evals=3000)
    tour = TourOptions(time_limit=600.0)
    p = rendezvous(s, UAV(), UGV(), time_limit=3600, tour=tour, options=opts)
    assert_valid(p)
    ctx = Context(s, UAV(), UGV(), opts)
    ends = []
    for sol, found in seeds(ctx, (), tour, 600.0):
        _, done = improve(ctx, sol, found, deadline=math.inf)
        done = polish(
            ctx, done, max_evals=opts.polish_evals, deadline=math.inf
        )
        ends.append(done[0])
    assert len(ends) >= 2
    assert p.mission_time == pytest.approx(min(ends), abs=1e-6)
    assert p.mission_time < ends[0] - 1.0


def test_every_start_holds_the_seeds_and_every_other_start():
    """With ``every``, the seeds are the default's first, then every other
    feasible start and warm tour, each once: the default's among them."""
    s = make_scenario("road", "small", 2)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    tour = TourOptions(time_limit=600.0)
    found = list(starts(ctx, tour, 600.0))
    warm = (tuple(reversed(found[0].order)),)
    some = seeds(ctx, warm, tour, 600.0)
    every = seeds(ctx, warm, tour, 600.0, every=True)
    assert every[0][0] == some[0][0]
    assert {sol for sol, _ in some} < {sol for sol, _ in every}
    feasible = {sol for sol in found if evaluate(ctx, sol) is not None}
    assert feasible <= {sol for sol, _ in every}
    assert len({sol for sol, _ in every}) == len(every)


@pytest.mark.parametrize("every", [False, True], ids=["seeds", "every-start"])
def test_restarts_keep_the_shortest_of_every_seed_and_draw(every):
    """With two restarts (and with every start) the search runs from each
    seed once with each random draw, the first draw the default's, and
    keeps the shortest: its mission is the least of those searches run
    one by one, so never longer than with one draw; the draws end apart
    (the second is a search of its own), and the plan is feasible and
    the same twice (counted budgets, seeded draws). Twelve free points,
    so that the budget leaves rounds of ruin and recreate, which draw."""
    s = free_scenario("small", 12, seed=2)
    tour = TourOptions(time_limit=600.0)
    opts = RendezvousOptions(
        max_evals=2000, polish_evals=200, restarts=2, every_start=every
    )
    runs = [
        rendezvous(s, UAV(), UGV(), time_limit=3600, tour=tour, options=opts)
        for _ in range(2)
    ]
    assert_valid(runs[0])
    assert runs[0].mission_time == runs[1].mission_time
    ctx = Context(s, UAV(), UGV(), opts)
    ends = {}
    picked = seeds(ctx, (), tour, 600.0, every=every)
    for k, (sol, found) in enumerate(picked):
        for draw in (0, 1):
            _, done = improve(ctx, sol, found, deadline=math.inf, seed=draw)
            done = polish(
                ctx, done, max_evals=opts.polish_evals, deadline=math.inf
            )
            ends[k, draw] = done[0]
    least = min(ends.values())
    assert runs[0].mission_time == pytest.approx(least, abs=1e-6)
    assert any(ends[k, 0] != ends[k, 1] for k, _ in ends)
