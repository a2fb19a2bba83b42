"""The meet-anywhere planner: an exact split (brute force), plans that
verify on every terrain, the UGV on its roads, meeting places on the
scenario's road, and at least as good as leapfrog from the same tour."""

import itertools
import math
import random

import numpy as np
import pytest
from helpers import assert_valid, line_road

from uavugv import UAV, UGV, RechargeModel, Scenario
from uavugv.experiments.suites import make_scenario
from uavugv.model.ground import Ground
from uavugv.planners.leapfrog import leapfrog
from uavugv.planners.meetings import (
    MEET,
    UAV_POINT,
    UGV_POINT,
    Context,
    Solution,
    evaluate,
    split,
)
from uavugv.planners.moves import moves_at
from uavugv.planners.options import RendezvousOptions, TourOptions
from uavugv.planners.rendezvous import (
    _REMEMBER,
    _Search,
    build,
    improve,
    polish,
    rendezvous,
)
from uavugv.planners.seeds import starts


def _cost_of(ctx, e, legs):
    """Mission time of explicit legs with lazy recharges, simulated apart
    from the programme: each leg the UAV flies its points while the UGV
    drives through its own, both meet at the leg's end."""
    uav, ugv, road = ctx.uav, ctx.ugv, ctx.ground.distances
    t, fuel = 0.0, uav.capacity
    for i, j in legs:
        inside = range(i + 1, j)
        air = [e.xy[i], *(e.xy[k] for k in inside if e.kind[k] == UAV_POINT)]
        air.append(e.xy[j])
        way = [e.site[i]]
        way += [e.site[k] for k in inside if e.kind[k] == UGV_POINT]
        way.append(e.site[j])
        drive = sum(road[a, b] for a, b in itertools.pairwise(way))
        drive /= ugv.speed
        if len(air) == 2 and all(e.kind[k] == MEET for k in inside):
            t += drive  # a ride
            continue
        if len(air) == 2:
            return math.inf  # a ride through UGV points: not a leg
        f = sum(math.dist(a, b) for a, b in itertools.pairwise(air))
        f /= uav.speed
        need = uav.power * f
        if need > uav.usable_energy:
            return math.inf
        short = need - (fuel - uav.reserve)
        if short > 0:
            t += uav.recharge.duration(short)
            rate = uav.recharge.model == "rate"
            fuel = fuel + short if rate else uav.capacity
        t += max(drive, f)
        fuel -= need
    return t


@pytest.mark.parametrize("model", ["rate", "constant"])
@pytest.mark.parametrize("driven", [(), (0,), (0, 2), (0, 2, 4)])
def test_split_is_optimal_by_brute_force(model, driven):
    """The programme's cut is the best of every set of rendezvous, and its
    cost is the built plan's mission time."""
    uav = UAV(capacity=150_000.0, recharge=RechargeModel(model))
    ctx = Context(line_road(), uav, UGV(), RendezvousOptions(1500.0))
    sol = Solution((0, 1, 2, 3, 4), frozenset(driven))
    e = ctx.entries(sol)
    cost, legs, _ = split(ctx, e)
    plan = build(ctx, sol, e, legs)
    assert_valid(plan)
    assert plan.mission_time == pytest.approx(cost)
    assert _cost_of(ctx, e, legs) == pytest.approx(cost)
    inner = [k for k in range(1, len(e.xy) - 1) if e.site[k] >= 0]
    best = math.inf
    for mask in itertools.product([0, 1], repeat=len(inner)):
        cut = [0, *(k for k, m in zip(inner, mask) if m), len(e.xy) - 1]
        best = min(best, _cost_of(ctx, e, list(itertools.pairwise(cut))))
    assert cost == pytest.approx(best)


def test_meeting_places_are_on_the_road_between_nodes():
    """With the road split every 500 m the UAV lands between the
    scenario's nodes, and every split edge lies on a scenario edge."""
    s = line_road()
    p = rendezvous(s, UAV(), UGV(), time_limit=20)
    assert_valid(p)
    split_road = p.scenario.road
    assert len(split_road.nodes) > len(s.road.nodes)
    assert split_road.length == pytest.approx(s.road.length)
    for a, b in split_road.nodes[split_road.edges]:
        assert abs(a[1]) < 1e-9 and abs(b[1]) < 1e-9  # on the x-axis road
    original = {tuple(n) for n in s.road.nodes.tolist()}
    drives = [leg for leg in p.ugv_legs if leg.mode == "drive"]
    assert (
        any(tuple(q) not in original for leg in drives for q in leg.path)
        or len(drives) == 0
    )


@pytest.mark.parametrize(
    ("suite", "scale", "index"),
    [
        ("road", "small", 2),
        ("road", "small", 1),
        ("grid", "small", 1),
        ("free", "small", 3),
    ],
)
def test_plans_verify_and_beat_leapfrog(suite, scale, index):
    """On road (both types), grid and free terrain the plan verifies, the
    UGV visits only points on its roads, and from leapfrog's tour the
    search is never worse than leapfrog (whatever its budget: it starts
    from that tour; a tenth of the default evaluations here)."""
    s = make_scenario(suite, scale, index)
    uav, ugv = UAV(), UGV()
    frog = leapfrog(Ground.of(s), uav, ugv, time_limit=10)
    warm = () if frog is None else (frog.info.details.order,)
    opts = RendezvousOptions(max_evals=3000)
    p = rendezvous(s, uav, ugv, time_limit=60, warm=warm, options=opts)
    assert_valid(p)
    if frog is not None:
        assert p.mission_time <= frog.mission_time + 1e-6
    driven = set(p.info.details.driven)
    assert all(p.scenario.point_nodes[i] >= 0 for i in driven) or (
        s.road is None
    )


def test_same_input_same_plan():
    """Two runs give the same legs (the search is a count, not a clock),
    and so does a run that searches from its seeds in two processes."""
    s = make_scenario("road", "small", 4)
    # Limits that never bind (``helpers.UNBOUND``): the counts decide.
    tour = TourOptions(time_limit=600.0)
    # A fifth of the default evaluations (``helpers.SHORT_SEARCH``): the
    # rounds of ruin and recreate that draw from the seed are among them.
    opts = RendezvousOptions(max_evals=6000)
    a = rendezvous(s, UAV(), UGV(), time_limit=3600, tour=tour, options=opts)
    b = rendezvous(s, UAV(), UGV(), time_limit=3600, tour=tour, options=opts)
    assert a.uav_legs == b.uav_legs and a.ugv_legs == b.ugv_legs
    # Searched from its seeds in two processes at once: the same plan.
    c = rendezvous(
        s, UAV(), UGV(), time_limit=3600, tour=tour, options=opts, workers=2
    )
    assert c.uav_legs == a.uav_legs and c.ugv_legs == a.ugv_legs
    assert c.info.details == a.info.details


def test_no_points_no_plan():
    """An empty scenario has nothing to split."""
    s = Scenario((0.0, 0.0), np.zeros((0, 2)))
    assert rendezvous(s, UAV(), UGV(), time_limit=5) is None
    assert evaluate is not None


@pytest.mark.parametrize(("suite", "index"), [("free", 2), ("road", 2)])
def test_ruin_and_recreate_keeps_every_point_and_never_loses(suite, index):
    """Each ruin and recreate round returns a tour with every point once,
    costed as a fresh split costs it (the reused labels are right), and
    the rounds after the local search never lengthen the mission."""
    s = make_scenario(suite, "small", index)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions(max_evals=3000))
    sol = next(starts(ctx, TourOptions(), 5))
    found = evaluate(ctx, sol)
    search = _Search(ctx, math.inf)
    search.evals_until = math.inf  # the rounds below are counted here
    local, local_found = search.descend(sol, found, sol.order)
    rng = random.Random(3)
    for _ in range(4):
        cand, cand_found, touched = search.recreate(local, local_found, rng)
        assert sorted(cand.order) == list(range(s.n_points))
        assert 3 <= len(touched) <= 8 and set(touched) <= set(cand.order)
        assert cand.driven <= set(np.flatnonzero(ctx.can_drive).tolist())
        assert cand_found[0] == pytest.approx(evaluate(ctx, cand)[0])
    best, best_found = improve(ctx, sol, found, deadline=math.inf, seed=0)
    first = _Search(ctx, math.inf)
    _, first_found = first.descend(sol, found, sol.order)
    assert best_found[0] <= first_found[0] + 1e-6
    plan = build(ctx, best, best_found[1], best_found[2])
    assert_valid(plan)
    assert plan.mission_time == pytest.approx(best_found[0])


@pytest.mark.parametrize(
    ("suite", "scale"),
    [("free", "medium"), ("road", "small"), ("grid", "small")],
)
def test_the_early_stop_costs_as_the_whole_split(suite, scale):
    """A split that stops once its labels are the base's shifted in time
    (``full`` off) gives the cost of the whole programme, for every local
    move around a tour, and it does stop early on some of them."""
    s = make_scenario(suite, scale, 1)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions())
    sol = next(starts(ctx, TourOptions(), 5))
    found = evaluate(ctx, sol)
    search = _Search(ctx, math.inf)
    stopped = 0
    for i in range(0, len(sol.order), 3):
        for cand in moves_at(sol, i, search.near, ctx.can_drive):
            whole = evaluate(ctx, cand, found)
            quick = evaluate(ctx, cand, found, full=False)
            assert (whole is None) == (quick is None)
            if whole is None:
                continue
            assert quick[0] == pytest.approx(whole[0], abs=1e-6)
            assert whole[0] == pytest.approx(evaluate(ctx, cand)[0], abs=1e-6)
            stopped += quick[3] is None
    assert stopped > 0


def test_the_work_budget_counts_the_legs_weighed():
    """``max_work`` caps the legs the split weighs over the search (a count
    kept on the context): with a cap of one leg the search stops after its
    first evaluation, and every evaluation adds to the count."""
    s = make_scenario("free", "small", 1)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions(max_work=1))
    sol = next(starts(ctx, TourOptions(), 5))
    found = evaluate(ctx, sol)
    before = ctx.work
    assert before > 0
    evaluations = ctx.evaluations
    search = _Search(ctx, math.inf)
    search.descend(sol, found, sol.order)
    assert ctx.evaluations == evaluations + 1 and ctx.work > before


def test_remembered_rejections_give_the_same_search(monkeypatch):
    """The search remembers the moves it found no shorter (``_improves``):
    with and without that memory it takes the same steps (same tour, same
    mission, the budget's evaluations and work run down alike), and with
    it the split runs fewer times."""
    import uavugv.planners.rendezvous as rv

    s = make_scenario("free", "small", 2)
    runs = []
    for remember in (0, _REMEMBER):
        monkeypatch.setattr(rv, "_REMEMBER", remember)
        ctx = Context(s, UAV(), UGV(), RendezvousOptions(max_evals=4000))
        sol = next(starts(ctx, TourOptions(), 5))
        found = evaluate(ctx, sol)
        splits = ctx.splits
        best, best_found = improve(ctx, sol, found, deadline=math.inf)
        counts = (ctx.evaluations, ctx.work, ctx.splits - splits)
        runs.append((best, best_found[0], *counts))
    (sol0, cost0, evals0, work0, splits0) = runs[0]
    (sol1, cost1, evals1, work1, splits1) = runs[1]
    assert sol0 == sol1 and cost0 == cost1
    assert evals0 == evals1 == 4000 and work0 == work1
    # Without the memory every evaluation runs the split (and a few more
    # complete an improvement's legs); with it, fewer than evaluations.
    assert splits0 >= evals0 > splits1


def test_a_warm_tour_that_repeats_a_point_is_taken_once():
    """Leapfrog's giant tour may pass a point twice (a round trip on the
    road); as the search's warm start it counts each point once. The case
    is the far team of road medium-08 with 4 UAVs on 2 UGVs, whose
    leapfrog tour passes five points twice: with the repeats kept, a ruin
    drew a centre past the last point and the plan failed."""
    full = make_scenario("road", "medium", 8)
    ids = [28, 29, 30, 31, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55]
    ids += [56, 57, 59, 62, 65, 72, 81]
    s = Scenario(full.depot, full.points[ids], road=full.road)
    twice = (3, 3, 19, 2, 1, 0, 6, 7, 8, 18, 8, 20, 8, 9, 11, 12, 22, 12)
    twice += (15, 16, 17, 21, 17, 14, 13, 10, 5, 4)
    p = rendezvous(s, UAV(), UGV(), time_limit=120, warm=(twice,))
    assert_valid(p)


@pytest.mark.parametrize(
    ("suite", "scale", "index"),
    [("free", "small", 1), ("free", "medium", 2), ("grid", "small", 3)],
)
def test_the_polish_only_shortens_and_costs_its_plan(suite, scale, index):
    """The polish of the meeting places never lengthens the mission; what
    it returns is what a fresh split of its entries costs, and the plan
    built from it verifies with exactly that mission time. It moves only
    meeting places (points stay put), on a road to road nodes; the same
    input gives the same entries."""
    s = make_scenario(suite, scale, index)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions(max_evals=400))
    sol = next(starts(ctx, TourOptions(), 5))
    sol, found = improve(ctx, sol, evaluate(ctx, sol), deadline=math.inf)
    done = polish(ctx, found, max_evals=2000, deadline=math.inf)
    again = polish(ctx, found, max_evals=2000, deadline=math.inf)
    assert done[0] <= found[0] + 1e-9
    assert np.array_equal(done[1].xy_array, again[1].xy_array)
    cost, e = done[0], done[1]
    assert split(ctx, e)[0] == pytest.approx(cost, abs=1e-6)
    before = found[1]
    fixed = e.kind_array != MEET
    assert np.array_equal(e.kind_array, before.kind_array)
    assert np.array_equal(e.xy_array[fixed], before.xy_array[fixed])
    if not ctx.free:
        stand = e.site_array >= 0
        where = ctx.ground.sites[e.site_array[stand]]
        assert np.allclose(e.xy_array[stand], where)
    plan = build(ctx, sol, e, done[2])
    assert_valid(plan)
    assert plan.mission_time == pytest.approx(cost)


def test_the_polish_moves_meetings_where_that_is_shorter():
    """On free medium-01 the search's own meeting places are not the best
    ones: the polish finds a shorter mission (the benchmark's free large
    scenarios gain about 2 %), and with a budget of no evaluation it
    changes nothing."""
    s = make_scenario("free", "medium", 1)
    ctx = Context(s, UAV(), UGV(), RendezvousOptions(max_evals=400))
    sol = next(starts(ctx, TourOptions(), 5))
    sol, found = improve(ctx, sol, evaluate(ctx, sol), deadline=math.inf)
    assert polish(ctx, found, max_evals=0, deadline=math.inf) == found
    assert polish(ctx, found, max_evals=2000, deadline=math.inf)[0] < (
        found[0] - 1.0
    )
