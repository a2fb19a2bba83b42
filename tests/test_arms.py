"""The arm bound: exact on a straight road (plans reach it) and a fork,
below a hand-made plan that recharges at the depot, arms that are bent,
short or close to other road left out, nothing on a ring, and below
exhaustive optima and ``best``'s plans."""

import numpy as np
import pytest
from helpers import assert_below_optimum_and_best, assert_valid, line_road

from uavugv import UAV, UGV, RoadNetwork, Scenario, plan
from uavugv.experiments.suites import make_scenario
from uavugv.model.geometry import polyline_length
from uavugv.model.legs import Leg, Mode
from uavugv.model.mission import Plan
from uavugv.planners.options import RendezvousOptions
from uavugv.solvers.arms import arm_bound
from uavugv.solvers.bounds import mission_lower_bound

UAV_, UGV_ = UAV(), UGV()
C = 1 / UGV_.speed - 1 / UAV_.speed
RHO = UAV_.recharge.power


def _bound(s: Scenario) -> float:
    return arm_bound(s, UAV_, UGV_)


def _arms(stem, arms, spacing=1000.0):
    """A road from the depot ``stem`` m along -x to a hub, then straight
    arms of (length m, angle in degrees) from it, nodes every ``spacing``
    m at most; every node a point. Returns the scenario (depot first
    node) and the road's length."""
    nodes, edges = [np.array([-stem, 0.0])], []

    def run(start, end, first):
        count = max(1, int(np.ceil(np.hypot(*(end - start)) / spacing)))
        prev = first
        for t in np.linspace(0, 1, count + 1)[1:]:
            nodes.append(start + t * (end - start))
            edges.append((prev, len(nodes) - 1))
            prev = len(nodes) - 1
        return prev

    hub = run(nodes[0], np.array([0.0, 0.0]), 0) if stem > 0 else 0
    for length, angle in arms:
        a = np.radians(angle)
        run(nodes[hub], length * np.array([np.cos(a), np.sin(a)]), hub)
    xy = np.array(nodes)
    road = RoadNetwork(xy, np.array(edges))
    total = stem + sum(length for length, _ in arms)
    return Scenario(tuple(xy[0]), xy[1:].copy(), road), total


def test_a_straight_road_saves_one_flight_of_the_first_charge():
    """Depot at one end of a 13 km road: the UAV flies the far end on its
    first charge and saves the UGV ``c R``; ``best`` reaches the bound to
    within a drive there and back of the road's split spacing (where the
    UGV can turn)."""
    s, length = _arms(0.0, [(13_000.0, 0.0)])
    expected = 2 * length / UGV_.speed - C * UAV_.range
    assert _bound(s) == pytest.approx(expected, abs=3)
    best = plan(s, "best", time_limit=10)
    assert_valid(best)
    turn = 2 * RendezvousOptions().split_spacing / UGV_.speed
    assert _bound(s) <= best.mission_time <= _bound(s) + turn


def test_a_fork_saves_c_r_on_each_arm():
    """A 4 km stem and two 13 km arms: ``c R`` saved on each, the second
    flight's recharge not counted (it may be taken at the depot)."""
    s, length = _arms(4000.0, [(13_000.0, 60.0), (13_000.0, -60.0)])
    expected = 2 * length / UGV_.speed - 2 * C * UAV_.range
    assert _bound(s) == pytest.approx(expected, abs=5)
    best = plan(s, "best", time_limit=20)
    assert_valid(best)
    assert _bound(s) <= best.mission_time
    assert mission_lower_bound(s, UAV_, UGV_).bound == _bound(s)


def test_leaves_within_range_of_each_other_both_count():
    """Two 13 km arms 60 degrees apart: the leaves lie 13 km apart, within
    the range, but each farther than 10.6 km from the other arm, so no
    trip serves both cheaply: both arms count, and ``best`` stays above."""
    s, length = _arms(4000.0, [(13_000.0, 30.0), (13_000.0, -30.0)])
    leaves = s.road.nodes[np.bincount(s.road.edges.ravel()) == 1][1:]
    assert np.hypot(*(leaves[0] - leaves[1])) < UAV_.range
    expected = 2 * length / UGV_.speed - 2 * C * UAV_.range
    assert _bound(s) == pytest.approx(expected, abs=5)
    best = plan(s, "best", time_limit=20)
    assert_valid(best)
    assert _bound(s) <= best.mission_time


def _three_arms_and_a_depot_charge(length):
    """Three arms of ``length`` m from the depot, 120 degrees apart, with
    nodes where the UGV turns and where the UAV lands (their leaves the
    points), and a plan that charges the UAV at the depot while the UGV
    drives the second arm alone: on the first and the third the UAV
    flies its whole range from the turning place to the leaf and back,
    landing on the UGV that drives home meanwhile."""
    k = UGV_.speed / UAV_.speed
    flown = 0.999 * UAV_.range
    turn = length - flown * (1 - k) / 2
    land = length - flown * (1 + k) / 2
    nodes, edges = [np.zeros(2)], []
    for angle in np.radians([0.0, 120.0, 240.0]):
        way = np.array([np.cos(angle), np.sin(angle)])
        first = len(nodes)
        nodes += [land * way, turn * way, length * way]
        edges += [(0, first), (first, first + 1), (first + 1, first + 2)]
    nodes = np.array(nodes)
    s = Scenario(
        (0.0, 0.0),
        nodes[[3, 6, 9]].copy(),
        RoadNetwork(nodes, np.array(edges)),
    )
    at = [tuple(map(float, xy)) for xy in nodes]
    uav, ugv, clock, fuel = [], [], [0.0], [UAV_.capacity]

    def drive(*nodes_, visits=()):
        path = tuple(at[i] for i in nodes_)
        end = clock[0] + polyline_length(path) / UGV_.speed
        ugv.append(Leg(Mode.DRIVE, clock[0], end, path, visits))
        clock[0] = end
        return ugv[-1]

    def ride(leg):
        uav.append(
            Leg(Mode.RIDE, leg.t0, leg.t1, leg.path, (), fuel[0], fuel[0])
        )

    def flown_arm(arm):
        first = 1 + 3 * arm
        ride(drive(0, first, first + 1))
        path = (at[first + 1], at[first + 2], at[first])
        end = clock[0] + polyline_length(path) / UAV_.speed
        left = fuel[0] - UAV_.power * (end - clock[0])
        uav.append(Leg(Mode.FLY, clock[0], end, path, (arm,), fuel[0], left))
        fuel[0] = left
        drive(first + 1, first)  # meets the UAV as it lands
        ride(drive(first, 0))

    flown_arm(0)
    charged = clock[0] + (UAV_.capacity - fuel[0]) / RHO
    uav.append(
        Leg(
            Mode.RECHARGE,
            clock[0],
            charged,
            (at[0],),
            (),
            fuel[0],
            UAV_.capacity,
        )
    )
    fuel[0] = UAV_.capacity
    drive(0, 4, 5, 6, visits=(1,))
    drive(6, 5, 4, 0)
    uav.append(
        Leg(Mode.WAIT, charged, clock[0], (at[0],), (), fuel[0], fuel[0])
    )
    flown_arm(2)
    return s, Plan(s, UAV_, UGV_, tuple(uav), tuple(ugv), "hand")


@pytest.mark.parametrize("length", [11_000.0, 12_000.0, 14_000.0])
def test_a_recharge_at_the_depot_costs_the_ugv_nothing(length):
    """Three arms from the depot: a verified plan flies the first and the
    third arm's ends on two full charges, the second taken at the depot
    while the UGV drives the second arm alone. It saves ``c R`` twice and
    stands for no recharge, below what charging the UGV for the second
    and third flights' recharges would claim (the first draft of the
    bound); the bound stays below it."""
    s, hand = _three_arms_and_a_depot_charge(length)
    assert_valid(hand)
    whole = 2 * 3 * length / UGV_.speed
    # c R saved twice (flights of 0.999 R): nothing paid for the charge.
    assert hand.mission_time == pytest.approx(
        whole - 2 * C * UAV_.range, abs=5
    )
    charged = whole - 3 * C * UAV_.range + 2 * UAV_.usable_energy / RHO
    assert hand.mission_time < charged
    assert _bound(s) <= hand.mission_time
    assert _bound(s) == pytest.approx(whole - 3 * C * UAV_.range, abs=10)


def test_arms_that_are_bent_short_or_near_other_road_are_left_out():
    """Each such arm may be skipped whole (its drive out and back counted
    as saved), and the stem that leads only to it no longer counts."""
    straight = (13_000.0, 60.0)
    s, length = _arms(4000.0, [straight, (5000.0, -60.0)])
    short = 2 * (length - 5000.0) / UGV_.speed - C * UAV_.range
    assert _bound(s) == pytest.approx(short, abs=5)
    # Two arms 20 degrees apart: each leaf within 10.6 km of the other arm.
    s, _ = _arms(4000.0, [(13_000.0, 10.0), (13_000.0, -10.0)])
    assert _bound(s) == 0.0
    # A bend: the second arm's last node moved 800 m off its line. The arm
    # still counts, its saving taken twice its bend's drive longer.
    s, _ = _arms(4000.0, [straight, (13_000.0, -60.0)])
    nodes = s.road.nodes.copy()
    nodes[-1] += (0.0, -800.0)
    points = s.points.copy()
    points[-1] = nodes[-1]
    bent = Scenario(s.depot, points, RoadNetwork(nodes, s.road.edges))
    edges = nodes[bent.road.edges]
    length = np.hypot(*(edges[:, 0] - edges[:, 1]).T).sum()
    arm = nodes[[-1, *range(len(nodes) - 2, len(nodes) - 14, -1), 0]]
    arm[-1] = (0.0, 0.0)  # the hub
    along = np.concatenate(
        ([0.0], np.cumsum(np.hypot(*np.diff(arm, axis=0).T)))
    )
    bend = np.max(along - np.hypot(*(arm - arm[0]).T))
    assert 0 < bend < 800
    saved = 2 * C * UAV_.range
    expected = (2 * length - 2 * bend) / UGV_.speed - saved
    assert _bound(bent) == pytest.approx(expected, abs=5)


def test_no_arm_bound_on_a_ring_or_without_a_road():
    nodes = np.array([[0.0, 0.0], [15e3, 0.0], [15e3, 15e3], [0.0, 15e3]])
    ring = RoadNetwork(nodes, np.array([[0, 1], [1, 2], [2, 3], [3, 0]]))
    s = Scenario((0.0, 0.0), nodes[1:].copy(), ring)
    assert _bound(s) == 0.0
    free = Scenario((0.0, 0.0), np.array([[14e3, 0.0]]))
    assert _bound(free) == 0.0


def test_off_road_points_leave_the_bound_as_it_is():
    """The 12 km line road of the helpers, two of its points off it: the
    arm bound charges no recharge, so the off-road points, whose flights
    may be powered at the depot, do not change it; it stays below the
    plan."""
    s = line_road()
    on = s.replace(points=s.points[[0, 2, 4]])
    assert _bound(on) > 0
    assert _bound(s) == _bound(on)
    best = plan(s, "best", time_limit=10)
    assert_valid(best)
    assert _bound(s) <= best.mission_time


@pytest.mark.parametrize("seed", range(3))
def test_arm_bound_below_the_exhaustive_optimum(seed):
    """Forks of random arms (11-14 km, at random angles), six points: the
    two leaves, the hub and three more nodes; the bound is below the
    exhaustive search's optimum and below ``best``."""
    rng = np.random.default_rng(seed)
    arms = [
        (rng.uniform(11e3, 14e3), rng.uniform(40, 80)),
        (rng.uniform(11e3, 14e3), -rng.uniform(40, 80)),
    ]
    s, _ = _arms(rng.uniform(0, 3000), arms, spacing=rng.uniform(2e3, 5e3))
    degree = np.bincount(s.road.edges.ravel())[1:]  # nodes 1.. are points
    leaves = np.flatnonzero(degree == 1)
    others = np.setdiff1d(np.arange(len(s.points)), leaves)
    extra = rng.choice(others, 6 - len(leaves), replace=False)
    s = s.replace(points=s.points[np.sort(np.concatenate([leaves, extra]))])
    assert_below_optimum_and_best(s, _bound(s), time_limit=10)


def test_arm_bound_is_the_bound_on_the_large_road_suite_tree():
    """Road large-01 (type A: the points are the road's nodes): its two
    far arms are good, and the arm bound is the bound, tighter than the
    reach bound by more than a third of what that leaves below ``2 L /
    v_g``."""
    s = make_scenario("road", "large", 1)
    bound = mission_lower_bound(s, UAV_, UGV_)
    total = float(
        np.hypot(*np.diff(s.road.nodes[s.road.edges], axis=1)[:, 0].T).sum()
    )
    whole = 2 * total / UGV_.speed
    assert bound.bound == bound.arms
    assert whole - bound.arms < 0.6 * (whole - bound.reach)


def _random_fork(seed):
    """One to three arms of 10.5-16 km at random angles from a hub up to
    6 km from the depot, nodes every 0.8-3 km, up to four points scattered
    off the road near random nodes; at most 40 points."""
    rng = np.random.default_rng(seed)
    count = rng.integers(1, 4)
    arms = [
        (rng.uniform(10.5e3, 16e3), a) for a in rng.uniform(-180, 180, count)
    ]
    s, _ = _arms(rng.uniform(0, 6000), arms, spacing=rng.uniform(800, 3000))
    points = s.points
    off = rng.integers(0, 5)
    if off:
        near = points[rng.integers(0, len(points), off)]
        points = np.vstack([points, near + rng.normal(0, 2500, (off, 2))])
    if len(points) > 40:
        points = points[np.sort(rng.choice(len(points), 40, replace=False))]
    return s.replace(points=points)


@pytest.mark.parametrize("seed", [11, 23, 24])
def test_arm_bound_below_best_on_random_forks(seed):
    """Forks where the bound comes nearest ``best`` (the three seeds of the
    first thirty where it is tightest, 0.89-0.98 of the plan; none of the
    29 planned above its plan), points off the road among them: still
    below the plan."""
    s = _random_fork(seed)
    bound = _bound(s)
    best = plan(s, "best", time_limit=8)
    assert_valid(best)
    assert 0.85 * best.mission_time < bound <= best.mission_time
