"""The least flight on a road (uavugv.solvers.flown): equal to every
partition and order tried one by one on tiny cases, no shorter than the
contracted tour, below what verified plans fly, and one-line errors."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from helpers import assert_valid

from uavugv import UAV, InputError, RoadNetwork, Scenario, plan, road_scenario
from uavugv.model.geometry import distance_matrix
from uavugv.model.legs import Mode
from uavugv.solvers.bounds import distance_to_road
from uavugv.solvers.flown import flying_time, least_flown, possible_flights
from uavugv.solvers.held_karp import contracted_ascent

#: A UAV whose range (about 9.1 km) makes the partition matter.
SMALL = UAV(capacity=180e3)


def _scenario(seed: int, count: int) -> Scenario:
    """A 12 km straight road and ``count`` points 1-4 km off it."""
    rng = np.random.default_rng(seed)
    nodes = np.c_[np.linspace(0, 12e3, 13), np.zeros(13)]
    edges = np.c_[np.arange(12), np.arange(1, 13)]
    xy = np.c_[rng.uniform(0, 12e3, count), rng.uniform(1e3, 4e3, count)]
    xy[::2, 1] *= -1  # on both sides of the road
    return Scenario((0.0, 0.0), xy, RoadNetwork(nodes, edges))


def _partitions(items):
    """Every partition of ``items`` into blocks."""
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for part in _partitions(rest):
        yield [[first], *part]
        for k in range(len(part)):
            yield [*part[:k], [first, *part[k]], *part[k + 1 :]]


def _path(points, order) -> float:
    return sum(
        math.dist(points[a], points[b]) for a, b in itertools.pairwise(order)
    )


def _every_partition(s: Scenario, uav: UAV) -> float:
    """The least total flight over every partition of the points into
    flights and every order within each, flights longer than the range
    left out."""
    d = distance_to_road(s.points, s.road)
    reach = uav.usable_energy / uav.power * uav.speed

    def flight(block):
        return min(
            d[o[0]] + _path(s.points, o) + d[o[-1]]
            for o in itertools.permutations(block)
        )

    best = math.inf
    for part in _partitions(list(range(s.n_points))):
        lengths = [flight(b) for b in part]
        if max(lengths) <= reach:
            best = min(best, sum(lengths))
    return best


@pytest.mark.parametrize("seed", range(4))
def test_equal_to_every_partition_on_tiny_cases(seed):
    s = _scenario(seed, 6)
    found = least_flown(s, SMALL)
    brute = _every_partition(s, SMALL)
    assert found.proven and found.points == tuple(range(6))
    # Two metres short per point; each flight's length rounded down.
    short = 2 * 6 + len(found.points)
    assert brute - short - 1e-6 <= found.distance <= brute - 12 + 1e-6


@pytest.mark.parametrize("seed", range(3))
def test_no_shorter_than_the_contracted_tour(seed):
    """Without the range the least flight is a tour with the road
    contracted to a node: with it, no shorter (and a small range makes it
    longer)."""
    s = _scenario(seed, 9)
    d = distance_to_road(s.points, s.road)
    between = distance_matrix(s.points)
    tour = contracted_ascent(between, d) - 2 * 2 * 9
    wide, narrow = least_flown(s, UAV()), least_flown(s, SMALL)
    assert tour - 1e-6 <= wide.distance <= narrow.distance
    assert narrow.uav_time >= flying_time(SMALL, narrow.distance) - 1e-9


def _flown(p) -> float:
    return sum(
        math.dist(a, b)
        for leg in p.uav_legs
        if leg.mode == Mode.FLY
        for a, b in itertools.pairwise(leg.path)
    )


@pytest.mark.parametrize("method", ["paper-cp", "best"])
def test_below_what_verified_plans_fly(method):
    s = road_scenario("small", "B", seed=2)
    p = plan(s, method, time_limit=10, rendezvous_max_evals=500)
    assert_valid(p)
    least = least_flown(s, p.uav)
    assert least.proven and len(least.points) > 0
    assert least.distance <= _flown(p)
    uav_busy = sum(
        leg.t1 - leg.t0
        for leg in p.uav_legs
        if leg.mode in (Mode.FLY, Mode.RECHARGE)
    )
    assert least.uav_time <= uav_busy + 1e-6


def test_points_on_the_road_need_no_flight():
    s = road_scenario("small", "A", seed=1)
    assert (s.point_nodes >= 0).all()
    assert least_flown(s, UAV()).distance == 0.0


def test_bad_input_is_one_line():
    s = _scenario(0, 5)
    with pytest.raises(InputError, match="needs a road network"):
        least_flown(s.replace(road=None), UAV())
    far = s.replace(points=np.array([[6e3, 6e3]]))
    with pytest.raises(InputError, match="beyond half the UAV's range"):
        least_flown(far, UAV(capacity=100e3))
    with pytest.raises(InputError, match="more than 3 possible flights"):
        possible_flights([1.0, 1.0, 1.0], [[0, 1, 1]] * 3, 1e3, 3)
