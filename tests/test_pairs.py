"""Several UAVs flying one UAV's mission: the cut of a flight is optimal
(brute force), the replays verify, lose nothing with one UAV, and `best`
for fleets uses them without ever being slower than one UAV."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from helpers import UNBOUND, shared_fleet_plan

import uavugv
from uavugv import UAV
from uavugv.model.geometry import polyline_length
from uavugv.planners.blocks import fly_in_blocks, fly_in_turn
from uavugv.planners.pairs import cut_flight, fly_together

SHARES = {
    "together": fly_together,
    "turns": fly_in_turn,
    "blocks": fly_in_blocks,
    "blocks-of-all": lambda *a: fly_in_blocks(*a, block=len(a[4])),
}


def _brute_cut(start, end, coords, uavs, fuel, drive):
    """Every way to cut M points into k contiguous (maybe empty) runs."""
    m, k = len(coords), len(uavs)
    best = (float("inf"), None)
    for bounds in itertools.combinations_with_replacement(range(m + 1), k - 1):
        edges = (0, *bounds, m)
        worst = 0.0
        for i, (a, b) in enumerate(itertools.pairwise(edges)):
            if a == b:
                continue
            u = uavs[i]
            path = (start, *map(tuple, coords[a:b]), end)
            energy = u.power * polyline_length(path) / u.speed
            if energy > u.usable_energy * (1 - 1e-9):
                worst = float("inf")
                break
            need = max(0.0, energy + u.reserve - fuel[i])
            fly = polyline_length(path) / u.speed
            worst = max(worst, u.recharge.duration(need) + max(drive, fly))
        best = min(best, (worst, edges), key=lambda x: x[0])
    return best[0]


@pytest.mark.parametrize("seed", range(6))
def test_the_cut_of_a_flight_is_the_brute_force_optimum(seed):
    rng = np.random.default_rng(seed)
    k, m = 2 + seed % 2, 3 + seed % 4
    coords = rng.uniform(0, 5000, (m, 2))
    uavs = [UAV(capacity=c) for c in rng.uniform(150e3, 300e3, k)]
    fuel = [float(f) for f in rng.uniform(0, 150e3, k)]
    start, end = (0.0, 0.0), (4000.0, 1000.0)
    drive = float(rng.uniform(0, 900))
    runs = cut_flight(start, end, coords, uavs, fuel, drive)
    optimum = _brute_cut(start, end, coords, uavs, fuel, drive)
    if runs is None:
        assert optimum == float("inf")
        return
    assert [a for a, _ in runs[1:]] == [b for _, b in runs[:-1]]
    assert runs[0][0] == 0 and runs[-1][1] == m
    worst = 0.0
    for i, (a, b) in enumerate(runs):
        if a == b:
            continue
        u = uavs[i]
        path = (start, *map(tuple, coords[a:b]), end)
        energy = u.power * polyline_length(path) / u.speed
        need = max(0.0, energy + u.reserve - fuel[i])
        fly = polyline_length(path) / u.speed
        worst = max(worst, u.recharge.duration(need) + max(drive, fly))
    assert worst == pytest.approx(optimum, rel=1e-9)


SCENARIOS = {
    "free": lambda: uavugv.free_scenario("small", 14, seed=2),
    "road-B": lambda: uavugv.road_scenario("small", "B", seed=4),
    "grid": lambda: uavugv.grid_scenario("small", 12, seed=1),
}


@pytest.fixture(scope="module", params=sorted(SCENARIOS))
def one(request):
    """A one-UAV `best` mission to share (a tenth of the meet-anywhere
    search's evaluations: any mission will do)."""
    return uavugv.plan(
        SCENARIOS[request.param](), "best", rendezvous_max_evals=3000
    )


@pytest.mark.parametrize("how", ["together", "blocks"])
def test_one_uav_replayed_is_the_same_mission(one, how):
    """With one UAV, the replay is the one-UAV mission again: valid, and
    no longer (charging only what each flight needs loses nothing)."""
    shared = shared_fleet_plan(one, SHARES[how], 1, 1)
    assert shared is not None
    assert uavugv.verify(shared).ok, str(uavugv.verify(shared))
    assert shared.mission_time <= one.mission_time + 1e-6


@pytest.mark.parametrize("how", sorted(SHARES))
@pytest.mark.parametrize("k, chargers", [(2, 1), (2, 2), (3, 2), (4, 1)])
def test_shared_missions_verify_and_visit_every_point(one, how, k, chargers):
    shared = shared_fleet_plan(one, SHARES[how], k, chargers)
    if shared is None:
        pytest.skip("this mission's flights cannot be shared this way")
    report = uavugv.verify(shared)
    assert report.ok, str(report)
    visits = {v for legs in shared.legs.values() for g in legs
              for v in g.visits}  # fmt: skip
    assert visits == set(range(one.scenario.n_points))


def test_best_for_two_uavs_is_at_least_as_fast_as_their_shared_mission():
    """`best` for 2 UAVs and 2 chargers is valid and no slower than one
    UAV or than that UAV's mission flown together, which is faster here
    (a time limit that does not bind, so the fleet's one-UAV plan is the
    same plan; a tenth of the meet-anywhere search's evaluations)."""
    scenario = uavugv.free_scenario("small", 20, seed=5)
    budget = {**UNBOUND, "rendezvous_max_evals": 3000}
    single = uavugv.plan(scenario, "best", **budget)
    together = shared_fleet_plan(single, fly_together, 2, 2)
    pair = uavugv.plan(scenario, "best", uavs=2, chargers=2, **budget)
    assert uavugv.verify(pair).ok, str(uavugv.verify(pair))
    assert together.mission_time < single.mission_time - 1.0
    assert pair.mission_time <= together.mission_time + 1e-6
