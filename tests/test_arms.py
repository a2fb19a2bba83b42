"""The arm bound: exact on a straight road and a fork (plans reach it),
arms that are bent, short or close to other road left out, nothing on a
ring, and below exhaustive optima and ``best``'s plans."""

import numpy as np
import pytest
from helpers import assert_valid, line_road

from uavugv import UAV, UGV, RoadNetwork, Scenario, plan
from uavugv.experiments.suites import make_scenario
from uavugv.model.ground import Ground
from uavugv.planners.exhaustive import exhaustive
from uavugv.planners.options import RendezvousOptions
from uavugv.solvers.arms import arm_bound
from uavugv.solvers.bounds import mission_lower_bound, off_road_flight

UAV_, UGV_ = UAV(), UGV()
C = 1 / UGV_.speed - 1 / UAV_.speed
RHO = UAV_.recharge.power


def _bound(s: Scenario) -> float:
    return arm_bound(s, UAV_, UGV_, RHO, off_road_flight(s))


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


def test_a_fork_pays_the_second_arms_charge():
    """A 4 km stem and two 13 km arms: ``c R`` saved on each, less the
    recharge of the second flight (``F / rho``, the first charge spent)."""
    s, length = _arms(4000.0, [(13_000.0, 60.0), (13_000.0, -60.0)])
    saved = 2 * C * UAV_.range - UAV_.usable_energy / RHO
    assert _bound(s) == pytest.approx(2 * length / UGV_.speed - saved, abs=5)
    best = plan(s, "best", time_limit=20)
    assert_valid(best)
    assert _bound(s) <= best.mission_time
    assert mission_lower_bound(s, UAV_, UGV_).bound == _bound(s)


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
    saved = 2 * C * UAV_.range - UAV_.usable_energy / RHO
    expected = (2 * length - 2 * bend) / UGV_.speed - saved
    assert _bound(bent) == pytest.approx(expected, abs=5)


def test_no_arm_bound_on_a_ring_or_without_a_road():
    nodes = np.array([[0.0, 0.0], [15e3, 0.0], [15e3, 15e3], [0.0, 15e3]])
    ring = RoadNetwork(nodes, np.array([[0, 1], [1, 2], [2, 3], [3, 0]]))
    s = Scenario((0.0, 0.0), nodes[1:].copy(), ring)
    assert _bound(s) == 0.0
    free = Scenario((0.0, 0.0), np.array([[14e3, 0.0]]))
    assert _bound(free) == 0.0


def test_off_road_points_add_their_charge():
    """The 12 km line road of the helpers, two of its points off it: the
    arm bound counts the UAV's off-road flight too, and stays below the
    plan."""
    s = line_road()
    on = s.replace(points=s.points[[0, 2, 4]])
    assert _bound(on) > 0
    assert _bound(s) >= _bound(on)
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
    bound = _bound(s)
    assert bound > 0
    exact = exhaustive(Ground.of(s), UAV_, UGV_)
    assert_valid(exact)
    assert bound <= exact.mission_time
    best = plan(s, "best", time_limit=10)
    assert_valid(best)
    assert bound <= best.mission_time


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


@pytest.mark.parametrize("seed", [2, 3, 8])
def test_arm_bound_below_best_on_random_forks(seed):
    """Forks where the bound comes within a few minutes of ``best`` (the
    three seeds of the first thirty where it is tightest, 0.98-0.997 of
    the plan), points off the road among them: still below the plan."""
    s = _random_fork(seed)
    bound = _bound(s)
    best = plan(s, "best", time_limit=8)
    assert_valid(best)
    assert 0.9 * best.mission_time < bound <= best.mission_time
