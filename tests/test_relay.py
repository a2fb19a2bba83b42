"""Two UAVs in relay on one UGV: the split's cost is the mission the
timelines fly, every plan verifies, the programme equals every cut of a
tiny tour tried one by one, and fleets take the relay where it is
shorter."""

from __future__ import annotations

import itertools
import math
import random

import pytest
from helpers import UNBOUND, assert_reuse_costs_as_fresh, assert_valid

from uavugv import free_scenario, plan, road_scenario
from uavugv.experiments.suites import make_scenario
from uavugv.model.fleet import Fleet, FleetPlan
from uavugv.model.legs import Mode
from uavugv.model.vehicles import UAV, UGV, RechargeModel
from uavugv.planners.meetings import Solution
from uavugv.planners.options import RendezvousOptions, TourOptions
from uavugv.planners.relay import (
    RelayContext,
    build_relay,
    prune_relay,
    relay_mission,
    relay_split,
    warm_from,
)
from uavugv.planners.seeds import starts

SHORT = RendezvousOptions(max_evals=400, polish_evals=100)


def _fleet_plan(ctx, e, legs, chargers):
    uav_legs, ugv_legs = build_relay(ctx, e, legs, "ugv1")
    fleet = Fleet(
        uavs=(ctx.uav, ctx.uav), ugvs=(ctx.ugv,), chargers=(chargers,)
    )
    timelines = {"uav1": uav_legs[0], "uav2": uav_legs[1], "ugv1": ugv_legs}
    return FleetPlan(ctx.scenario, fleet, timelines, "best")


CASES = [
    ("free", 1, "rate"),
    ("free", 2, "rate"),
    ("road", 1, "rate"),
    ("road", 2, "rate"),
    ("free", 1, "constant"),
    ("road", 2, "constant"),
]


@pytest.mark.parametrize(("ground", "chargers", "model"), CASES)
def test_relay_plans_verify_and_cost_what_the_split_says(
    ground, chargers, model
):
    s = (
        free_scenario("small", 14, seed=3)
        if ground == "free"
        else road_scenario("small", "B", seed=2)
    )
    uav = UAV()
    if model == "constant":
        uav = uav.replace(recharge=RechargeModel(model="constant"))
    found = relay_mission(
        s, uav, UGV(), chargers, time_limit=600.0, options=SHORT
    )
    ctx, e, legs, cost = found
    p = _fleet_plan(ctx, e, legs, chargers)
    assert_valid(p)
    assert p.mission_time == pytest.approx(cost, rel=1e-9, abs=1e-6)
    # Both UAVs fly: a relay, not one UAV with a passenger.
    flew = [
        any(leg.mode == Mode.FLY for leg in p.legs[v])
        for v in ("uav1", "uav2")
    ]
    assert all(flew)
    if chargers == 1:
        charging = sorted(
            (leg.t0, leg.t1)
            for v in ("uav1", "uav2")
            for leg in p.legs[v]
            if leg.mode == Mode.RECHARGE and leg.ugv == "ugv1"
        )
        assert all(
            a[1] <= b[0] + 1e-6 for a, b in itertools.pairwise(charging)
        )


def _every_cut(ctx, e):
    """The shortest mission over every cut of the entries into legs (and
    every choice of who flies after each ride), each flown by the
    timeline builder: legs that leave fuel below the reserve are out."""
    n = len(e.site)
    stands = [k for k in range(1, n - 1) if e.site[k] >= 0]
    best = math.inf
    for r in range(len(stands) + 1):
        for cut in itertools.combinations(stands, r):
            ends = (0, *cut, n - 1)
            pairs = list(itertools.pairwise(ends))
            rides = [
                k
                for k, (i, j) in enumerate(pairs)
                if all(e.kind[q] != 0 for q in range(i + 1, j))
            ]
            for swaps in itertools.product((False, True), repeat=len(rides)):
                flags = dict(zip(rides, swaps))
                legs = [
                    (i, j, flags.get(k, False))
                    for k, (i, j) in enumerate(pairs)
                ]
                uav_legs, ugv_legs = build_relay(ctx, e, legs, "ugv1")
                fuels = [
                    leg.fuel1
                    for own in uav_legs
                    for leg in own
                    if leg.fuel1 is not None
                ]
                if min(fuels) < ctx.uav.reserve - 1e-6:
                    continue
                end = max(own[-1].t1 for own in (*uav_legs, ugv_legs))
                best = min(best, end)
    return best


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_relay_split_equals_every_cut_on_a_tiny_tour(seed):
    # Five points spread wide enough that the UAVs must charge on the way.
    s = free_scenario(6.0, 5, seed=seed)
    ctx = RelayContext(
        s, UAV(), UGV(), RendezvousOptions(free_meets=False), chargers=1
    )
    sol = next(starts(ctx, TourOptions(), 5))
    for driven in (frozenset(), frozenset(sol.order[::2])):
        e = ctx.entries(Solution(sol.order, driven))
        found = relay_split(ctx, e)
        brute = _every_cut(ctx, e)
        if found is None:
            assert brute == math.inf
        else:
            assert found[0] == pytest.approx(brute, rel=1e-9)


def test_relay_search_ends_no_longer_than_any_warm_start():
    """The team hands the relay the one-UAV plans (the lead's, and with
    two chargers one charging twice as fast): the search keeps the
    shortest of them and only improves on it (a budget of one
    evaluation: the flown tours it starts from on its own are longer
    here, so a warm start ignored fails)."""
    s = free_scenario("small", 20, seed=3)
    fast = {**UNBOUND, "rendezvous_max_evals": 600}
    uav = UAV()
    twice = uav.replace(recharge=RechargeModel(power=2 * uav.recharge.power))
    plans = [plan(s, "best", uav=u, **fast) for u in (uav, twice)]
    for p in plans:
        assert_valid(p)
    warm = tuple(sol for p in plans for sol in warm_from(p))
    assert len(warm) == 2
    brief = RendezvousOptions(max_evals=1, polish_evals=0)
    ctx = RelayContext(s, uav, UGV(), brief, chargers=2)
    found = relay_mission(
        s, uav, UGV(), 2, time_limit=600.0, options=brief, warm=warm
    )
    assert found is not None
    for sol in warm:
        start = relay_split(ctx, ctx.entries(sol))
        assert start is not None
        assert found[3] <= start[0] + 1e-6


def test_two_uavs_take_the_relay_where_it_is_shorter():
    s = free_scenario("small", 14, seed=3)
    fast = {**UNBOUND, "rendezvous_max_evals": 1500}
    one = plan(s, "best", **fast)
    two = plan(s, "best", uavs=2, **fast)
    assert_valid(two)
    methods = [t.method for t in two.info.details.teams]
    assert two.mission_time <= one.mission_time + 1e-6
    # The relay is among the candidates and, here, the shortest.
    assert methods == ["relay"]
    assert two.mission_time < 0.95 * one.mission_time


def test_unlike_uavs_or_one_seat_fly_no_relay():
    s = free_scenario("small", 10, seed=4)
    fast = {**UNBOUND, "rendezvous_max_evals": 800}
    slow = UAV().replace(speed=UAV().speed * 0.8)
    fleet = Fleet(uavs=(UAV(), slow), ugvs=(UGV(),))
    seated = Fleet(uavs=(UAV(), UAV()), ugvs=(UGV(),), carry=(1,))
    for f in (fleet, seated):
        p = plan(s, "best", fleet=f, **fast)
        assert_valid(p)
        assert all(t.method != "relay" for t in p.info.details.teams)


@pytest.mark.parametrize(("suite", "chargers"), [("free", 1), ("road", 2)])
def test_relay_split_reusing_a_base_costs_as_a_fresh_one(suite, chargers):
    """Labels taken from an earlier split, and the early stop on a shared
    tail shifted in time, give the fresh split's cost (and, run whole,
    its legs)."""
    s = make_scenario(suite, "small", 2)
    ctx = RelayContext(s, UAV(), UGV(), RendezvousOptions(), chargers)
    rng = random.Random(4)
    base = next(starts(ctx, TourOptions(), 5))
    e0 = ctx.entries(base)
    _, _, fronts = relay_split(ctx, e0)
    for _ in range(8):
        order = list(base.order)
        p = order.pop(rng.randrange(len(order)))
        order.insert(rng.randrange(len(order) + 1), p)
        e = ctx.entries(Solution(tuple(order), base.driven))
        assert_reuse_costs_as_fresh(relay_split, ctx, e, (e0, fronts))


def test_prune_relay_keeps_exactly_the_labels_no_earlier_one_dominates():
    """Against every pair compared one by one: in landing order, a label
    is kept if no label kept before it is no later in either time and
    holds no less of either fuel; at most ``keep``, ties in landing
    included (random labels on a coarse grid, so ties are common)."""
    rng = random.Random(7)
    for keep in (1, 3, 16):
        for _ in range(200):
            labels = [
                (
                    float(rng.randint(0, 6)),
                    float(rng.randint(0, 6)),
                    float(rng.randint(0, 4)),
                    float(rng.randint(0, 4)),
                    k,
                )
                for k in range(rng.randint(1, 12))
            ]
            brute: list = []
            for lab in sorted(labels, key=lambda x: x[1]):
                if len(brute) < keep and not any(
                    k[0] <= lab[0]
                    and k[1] <= lab[1]
                    and k[2] >= lab[2]
                    and k[3] >= lab[3]
                    for k in brute
                ):
                    brute.append(lab)
            assert prune_relay(list(labels), keep) == brute
