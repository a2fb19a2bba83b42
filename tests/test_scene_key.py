"""The 3D scene's key: one colour per vehicle, the colour key, stop
times."""

from __future__ import annotations

import pytest

from uavugv import free_scenario, plan
from uavugv.views.scene_key import (
    UAV_FLEET_RGB,
    UGV_FLEET_RGB,
    legend_html,
    stop_times,
    vehicle_rgb,
)


def test_each_vehicle_its_own_colour():
    assert vehicle_rgb("uav1", 0) != vehicle_rgb("uav2", 1)
    assert vehicle_rgb("ugv1", 0) == UGV_FLEET_RGB[0]
    assert vehicle_rgb("uav", 0) == UAV_FLEET_RGB[0]


@pytest.fixture(scope="module")
def paper():
    return plan(free_scenario("small", 12, seed=4), "paper-greedy")


def test_stop_times_are_the_ugv_stands(paper):
    times = stop_times(paper)
    assert len(times) == len(paper.stops) > 0
    for (t0, t1), stop in zip(times, paper.stops):
        stands = [
            leg
            for leg in paper.ugv_legs
            if leg.mode == "wait" and leg.start == stop
        ]
        assert stands and (stands[0].t0, stands[0].t1) == (t0, t1)
        assert t1 > t0


def test_the_key_names_every_vehicle():
    fleet = plan(
        free_scenario("small", 10, seed=4),
        "paper-cp",
        uavs=2,
        ugvs=2,
        time_limit=20,
        sortie_time_limit=0.5,
    )
    html = legend_html(fleet)
    for vid in fleet.legs:
        assert vid in html
    assert "refuel stop" in html
