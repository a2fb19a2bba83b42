"""The division of a fleet's points among its UGVs' teams."""

from __future__ import annotations

import pytest

from uavugv import free_scenario, road_scenario
from uavugv.model.fleet import Fleet
from uavugv.planners.sectors import divide, sub_scenario


@pytest.fixture(scope="module")
def scenario():
    return free_scenario("small", 12, seed=7)


@pytest.mark.parametrize("k, m", [(1, 2), (2, 2), (4, 2), (3, 3)])
def test_divide_gives_every_point_to_one_team(scenario, k, m):
    teams = divide(scenario, Fleet.of(k, m), m)
    assert len(teams) == m
    ids = sorted(i for t in teams for i in t.points)
    assert ids == list(range(scenario.n_points))
    sizes = [len(t.points) for t in teams]
    assert max(sizes) - min(sizes) <= 1
    for t in teams:
        assert t.uavs == tuple(i for i in range(k) if i % m == t.ugv)
    assert divide(scenario, Fleet.of(k, m), m) == teams  # deterministic


def test_a_team_scenario_keeps_the_depot_road_and_points():
    s = road_scenario("small", "B", seed=2)
    ids = (4, 0, 7)
    sub = sub_scenario(s, ids)
    assert sub.depot == s.depot and sub.road is s.road
    assert sub.points.tolist() == s.points[list(ids)].tolist()
