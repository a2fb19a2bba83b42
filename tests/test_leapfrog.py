"""The leapfrog planner: exact split, verified plans, lazy recharges."""

import itertools
import time

import numpy as np
import pytest
from helpers import assert_valid, record_time_limits

from uavugv import UAV, UGV, RechargeModel, free_scenario, road_scenario
from uavugv.experiments.suites import make_scenario
from uavugv.model.ground import Ground
from uavugv.planners.leapfrog import build_leapfrog, leapfrog, split_tour
from uavugv.solvers.tour import tour_length


def split_cost(ground, order, legs, uav, ugv):
    """Mission time of explicit legs with lazy recharges, simulated
    independently of the DP."""
    s = ground.scenario
    xy = np.vstack([s.depot, s.points[list(order)], s.depot])
    sites = [0, *(int(ground.point_sites[p]) for p in order), 0]
    t, fuel = 0.0, uav.capacity
    for i, j in legs:
        drive = ground.distances[sites[i], sites[j]] / ugv.speed
        if j == i + 1:
            t += drive
            continue
        f = np.hypot(*np.diff(xy[i : j + 1], axis=0).T).sum() / uav.speed
        need = uav.power * f
        if need > uav.usable_energy:
            return np.inf
        short = need - (fuel - uav.reserve)
        if short > 0:
            t += uav.recharge.duration(short)
            fuel = (
                fuel + short
                if uav.recharge.model == "rate"
                else (uav.capacity)
            )
        t += max(drive, f)
        fuel -= need
    return t


@pytest.mark.parametrize("seed", range(4))
def test_split_is_optimal_by_brute_force(seed):
    """The DP's split equals the best of all 2^n rendezvous subsets, and
    its cost is the built plan's mission time."""
    uav, ugv = UAV(), UGV()
    s = free_scenario("small", 9, seed=seed)
    g = Ground.of(s)
    order = list(range(9))
    cost, legs = split_tour(g, order, uav, ugv)
    built = build_leapfrog(g, order, legs, uav, ugv)
    assert built.mission_time == pytest.approx(cost)
    assert split_cost(g, order, legs, uav, ugv) == pytest.approx(cost)
    best = np.inf
    for mask in itertools.product([0, 1], repeat=9):
        stops = [0] + [k + 1 for k in range(9) if mask[k]] + [10]
        legs_ = list(itertools.pairwise(stops))
        best = min(best, split_cost(g, order, legs_, uav, ugv))
    assert cost == pytest.approx(best)


@pytest.mark.parametrize(
    "scenario",
    [
        free_scenario("small", seed=3),
        road_scenario("small", "A", seed=4),
        road_scenario("small", "B", seed=5),
        make_scenario("road", "medium", 2),
    ],
    ids=["free", "roadA", "roadB", "roadB-medium"],
)
def test_leapfrog_plans_verify(scenario):
    """Leapfrog plans of every terrain kind pass the verifier."""
    p = leapfrog(Ground.of(scenario), UAV(), UGV(), time_limit=10)
    assert p is not None
    assert_valid(p)


def test_never_longer_than_the_ugv_driving_the_same_tour():
    """The split is at most the UGV alone on the same giant tour."""
    s = free_scenario("small", 20, seed=8)
    g = Ground.of(s)
    order = list(range(20))
    cost, _ = split_tour(g, order, UAV(), UGV())
    xy = np.vstack([s.depot, s.points])
    d = np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1))
    alone = tour_length(d, [0, *(p + 1 for p in order)]) / UGV().speed
    assert cost <= alone + 1e-6


@pytest.mark.parametrize("model", ["rate", "constant"])
def test_recharges_are_partial_and_lazy(model):
    """Recharges put back at most what the next flight uses."""
    uav = UAV(recharge=RechargeModel(model))
    p = leapfrog(
        Ground.of(free_scenario("small", seed=6, uav=uav)),
        uav,
        UGV(),
        time_limit=10,
    )
    assert_valid(p)
    legs = p.uav_legs
    for k, leg in enumerate(legs):
        if leg.mode != "recharge":
            continue
        nxt = next(x for x in legs[k + 1 :] if x.mode == "fly")
        used = nxt.fuel0 - nxt.fuel1
        if model == "rate":
            assert leg.fuel1 - leg.fuel0 <= used + 1e-3
        assert leg.fuel0 < used  # charged only because it had to


def test_every_tour_call_gets_at_most_the_time_left(monkeypatch):
    """The deadline caps each tour call, not only the Or-opt search: with
    three tour calls (a road scenario) and 10 s per call, a search due in
    2 s gives no call more than 2 s, and the later calls less than the
    first (the old code gave each of them the full 10 s)."""
    limits = record_time_limits(
        monkeypatch, "solve_tour", "uavugv.planners.leapfrog"
    )
    s = road_scenario("small", "B", seed=5)
    deadline = time.perf_counter() + 2.0
    p = leapfrog(Ground.of(s), UAV(), UGV(), time_limit=10, deadline=deadline)
    assert p is not None
    assert_valid(p)
    assert len(limits) == 3
    assert all(0 < limit <= 2.0 for limit in limits)
    assert limits[-1] < limits[0]
