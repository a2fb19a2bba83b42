"""The standing bound: its far tour below the exact contracted tour, its
program's answer where it has a closed form, valid below exhaustive optima,
and tighter than the tour bound where the UGV's standing time counts."""

import itertools

import numpy as np
import pytest
from helpers import assert_valid

from uavugv import UAV, UGV, Scenario, free_scenario, road_scenario
from uavugv.experiments.suites import make_scenario
from uavugv.model.geometry import SAME_PLACE, distance_matrix
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive
from uavugv.solvers.bounds import (
    _least_covering_time,
    fleet_lower_bound,
    mission_lower_bound,
)
from uavugv.solvers.standing import (
    Crew,
    contracted_tour_bound,
    standing_bound,
    standing_time,
)
from uavugv.solvers.tour import tour_length


def _contracted_exact(scenario, radius):
    """The shortest closed tour through the depot disk (one node) and the
    points outside it, by brute force over every order."""
    rel = scenario.points - np.asarray(scenario.depot)
    reach = np.hypot(rel[:, 0], rel[:, 1])
    far, gap = scenario.points[reach > radius], reach[reach > radius] - radius
    n = len(far)
    d = np.zeros((n + 1, n + 1))
    d[1:, 1:] = np.minimum(distance_matrix(far), gap[:, None] + gap[None, :])
    d[0, 1:] = d[1:, 0] = gap
    return min(
        tour_length(d, (0, *q))
        for q in itertools.permutations(range(1, n + 1))
    )


@pytest.mark.parametrize("seed", range(4))
def test_far_tour_below_the_exact_contracted_tour(seed):
    """Held-Karp on the contracted metric stays below the exact tour there,
    and that tour is never longer than the plain one (contracting a disk
    only shortens)."""
    rng = np.random.default_rng(seed)
    points = rng.random((7, 2)) * 8000 - 4000
    s = Scenario((0.0, 0.0), points)
    radius = 1500.0
    exact = _contracted_exact(s, radius)
    assert contracted_tour_bound(s, radius) <= exact + 1e-6
    plain = _contracted_exact(s, 0.0)
    assert exact <= plain + 1e-6


def test_far_tour_of_one_far_point_is_its_round_trip_to_the_disk():
    s = Scenario((0.0, 0.0), np.array([[500.0, 0.0], [0.0, 5000.0]]))
    assert contracted_tour_bound(s, 1000.0) == pytest.approx(8000.0)
    assert contracted_tour_bound(s, 6000.0) == 0.0


def test_program_with_energy_to_spare_shares_the_far_tour():
    """A UAV that never runs short: both vehicles cross the disk once out and
    once back and share the far tour, ``T = (H + 4 s) / (v_a + v_g)``, with
    ``s`` short of the radius by the metre within which a place is the
    depot."""
    uav, ugv = UAV(capacity=1e12), UGV()
    far, radius = 50_000.0, 1000.0
    s = radius - SAME_PLACE
    expected = (far + 4 * s) / (uav.speed + ugv.speed)
    got = standing_time(far, radius, uav, ugv, rate=311.0)
    assert got == pytest.approx(expected, rel=1e-5)
    assert got <= expected


def test_program_counts_the_standing_time_of_recharges():
    """With the default UAV the far tour needs recharges on a standing UGV:
    the program's answer lies above what both vehicles would cover driving
    and flying without pause, and grows with the far tour."""
    uav, ugv = UAV(), UGV()
    small = standing_time(100_000.0, 1800.0, uav, ugv, rate=311.0)
    large = standing_time(200_000.0, 1800.0, uav, ugv, rate=311.0)
    assert small > 100_000.0 / (uav.speed + ugv.speed)
    assert large > small


@pytest.mark.parametrize(
    ("scale", "seed"), [(1.0, 0), (1.0, 3), (2.0, 1), (4.0, 2)]
)
def test_standing_bound_below_the_exhaustive_optimum(scale, seed):
    """On 5 points at several scales the bound stays below the exhaustive
    search's optimum."""
    uav, ugv = UAV(), UGV()
    s = free_scenario(scale, 5, seed=seed)
    exact = exhaustive(Ground.of(s), uav, ugv)
    bound = mission_lower_bound(s, uav, ugv)
    assert 0 < bound.standing <= exact.mission_time
    assert bound.bound <= exact.mission_time


def test_the_program_drives_at_least_the_walk():
    """With a walk ``W`` to drive and the far tour within it, the program
    answers at least ``W / v_g``; an off-road flight beyond the UAV's first
    charge adds the UGV's standing for its recharge."""
    uav, ugv = UAV(), UGV()
    walk = 60_000.0
    driven = standing_time(1000.0, 2000.0, uav, ugv, 311.0, walk=walk)
    assert driven >= walk / ugv.speed * (1 - 1e-5)
    flown = 3 * uav.range
    both = standing_time(
        1000.0, 2000.0, uav, ugv, 311.0, walk=walk, flown=flown
    )
    assert both > driven
    # Without the walk, the flight alone: less than with both.
    alone = standing_time(1000.0, 2000.0, uav, ugv, 311.0, flown=flown)
    assert alone < both


@pytest.mark.parametrize("seed", range(3))
def test_bound_below_the_exhaustive_optimum_with_points_off_the_road(seed):
    """On 5 points of a type B road (off it too), every part of the bound,
    the walk and the off-road flight counted together in the standing
    program, stays below the exhaustive search's optimum."""
    uav, ugv = UAV(), UGV()
    s = road_scenario("small", "B", seed=seed)
    rng = np.random.default_rng(seed)
    s = s.replace(points=s.points[np.sort(rng.choice(s.n_points, 5, False))])
    exact = exhaustive(Ground.of(s), uav, ugv)
    assert_valid(exact)
    bound = mission_lower_bound(s, uav, ugv)
    assert 0 < bound.bound <= exact.mission_time


def test_standing_bound_is_tighter_than_the_tour_bound_on_the_free_suite():
    """On a medium free scenario the standing bound is the largest part."""
    s = make_scenario("free", "medium", 1)
    bound = mission_lower_bound(s, UAV(), UGV())
    assert bound.standing > bound.tour > 0
    assert bound.bound == bound.standing
    assert standing_bound(s, UAV(), UGV(), 311.0) == bound.standing


def test_covering_time_of_a_uav_slower_than_riding():
    """A UAV slower than the UGV covers most riding it the whole mission
    (the tour bound counts the UAV's rides): ``T = length / (2 v_g)``, less
    than the flying-only formula would claim."""
    slow = UAV(speed=3.0)
    ugvs = (UGV(),)
    length = 80_000.0
    t = _least_covering_time(length, (slow,), ugvs)
    assert t == pytest.approx(length / (2 * ugvs[0].speed), abs=1e-3)
    share = 1 + slow.power / 311.0
    reach = slow.speed * slow.usable_energy / (311.0 * share)
    flying_only = (length - reach) / (ugvs[0].speed + slow.speed / share)
    assert t < flying_only


def test_the_fleet_program_with_one_of_each_is_the_one_pair_program():
    """Crew(1, 1, 1, 1) gives the one-pair program's answer exactly (the
    plans' recorded bounds rest on it)."""
    s = make_scenario("free", "medium", 1)
    one = standing_bound(s, UAV(), UGV(), 311.0)
    assert standing_bound(s, UAV(), UGV(), 311.0, fleet=Crew()) == one


def test_the_fleet_standing_bound_falls_with_more_uavs_and_chargers():
    """Every fleet plan of fewer vehicles is one of more (those at home),
    so the bound can only fall as UAVs, UGVs or chargers are added; with
    two chargers it counts the UGV's standing half."""
    s = make_scenario("free", "medium", 1)
    uav, ugv = UAV(), UGV()

    def standing(k, m, c):
        bound = fleet_lower_bound(s, (uav,) * k, (ugv,) * m, chargers=c)
        return bound.standing

    one = standing(1, 1, 1)
    assert one == mission_lower_bound(s, uav, ugv).standing
    assert one >= standing(2, 1, 1) >= standing(2, 1, 2) > 0
    assert standing(2, 1, 1) >= standing(4, 1, 1) >= standing(4, 2, 1) > 0
    assert standing(2, 1, 2) >= standing(4, 1, 2) > 0


@pytest.mark.parametrize(
    ("uavs", "chargers", "seed"), [(2, 1, 0), (2, 2, 1), (3, 2, 2), (4, 1, 3)]
)
def test_the_fleet_bound_is_below_every_fleet_plan(uavs, chargers, seed):
    """On small scenarios the fleet bound, standing part included, stays
    below the verified plans of the fleet (and of the UAVs it may leave
    at home: the one-pair exhaustive optimum)."""
    import uavugv

    s = free_scenario(2.0, 5 + seed, seed=seed)
    uav, ugv = UAV(), UGV()
    p = uavugv.plan(
        s, "best", uavs=uavs, chargers=chargers, time_limit=30,
        rendezvous_max_evals=2000,
    )  # fmt: skip
    assert uavugv.verify(p).ok, str(uavugv.verify(p))
    bound = fleet_lower_bound(
        s, (uav,) * uavs, (ugv,), chargers=chargers, carry=uavs
    )
    assert 0 < bound.standing <= bound.bound <= p.mission_time
    assert bound.bound == pytest.approx(p.info.lower_bound.bound)
    if s.n_points <= 6:
        exact = exhaustive(Ground.of(s), uav, ugv)
        assert bound.bound <= exact.mission_time


@pytest.mark.parametrize(("uavs", "ugvs", "seed"), [(2, 1, 0), (2, 2, 1)])
def test_the_fleet_bound_is_below_fleet_plans_on_a_road(uavs, ugvs, seed):
    """On 6 points of a type B road (dead ends, points off the road), the
    fleet bound, dead ends and off-road flight included, stays below the
    verified plan of 2 UAVs with 2 chargers on one UGV, and of 2 UAVs on 2
    UGVs (the walk shared between them)."""
    import uavugv

    s = road_scenario("small", "B", seed=seed)
    rng = np.random.default_rng(seed)
    s = s.replace(points=s.points[np.sort(rng.choice(s.n_points, 6, False))])
    p = uavugv.plan(
        s, "best", uavs=uavs, ugvs=ugvs, chargers=2, time_limit=30,
        rendezvous_max_evals=2000,
    )  # fmt: skip
    assert uavugv.verify(p).ok, str(uavugv.verify(p))
    bound = fleet_lower_bound(
        s, (UAV(),) * uavs, (UGV(),) * ugvs, chargers=2, carry=uavs
    )
    assert 0 < bound.bound <= p.mission_time
    assert bound.bound == pytest.approx(p.info.lower_bound.bound)


def test_different_uavs_are_bounded_by_the_fleet_best():
    """A fleet of a fast UAV and a big one is bounded by one with the best
    of each, never above the bound of either UAV's fleet of two alike."""
    s = make_scenario("free", "medium", 1)
    fast = UAV(speed=14.0)
    big = UAV(capacity=400_000.0)
    mixed = fleet_lower_bound(s, (fast, big), (UGV(),), chargers=1)
    for alike in (fast, big):
        same = fleet_lower_bound(s, (alike, alike), (UGV(),), chargers=1)
        assert 0 < mixed.standing <= same.standing
