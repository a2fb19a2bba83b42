"""3D views: servers on 127.0.0.1, scenes drawn, standalone pages."""

import base64
import socket

import pytest
from helpers import assert_valid

from uavugv import plan
from uavugv.experiments.generate import free_scenario
from uavugv.views.playback import state_at
from uavugv.views.scene3d import PlanViewer, export_html


@pytest.fixture(scope="module")
def small_plan():
    """A verified paper-greedy plan of a 12-point scenario."""
    p = plan(free_scenario("small", 12, seed=4), "paper-greedy")
    assert_valid(p)
    return p


def port_is_free(port: int) -> bool:
    with socket.socket() as sock:
        try:
            sock.bind(("127.0.0.1", port))
        except OSError:
            return False
        return True


def test_viewer_binds_loopback_and_stops_cleanly(small_plan):
    """The viewer serves on 127.0.0.1 and frees its port when stopped."""
    with PlanViewer(small_plan) as viewer:
        assert viewer.server.get_host() == "127.0.0.1"
        port = viewer.server.get_port()
        assert not port_is_free(port)
        assert viewer.url == f"http://127.0.0.1:{port}"
    assert port_is_free(port)


def test_time_control_moves_the_vehicles(small_plan):
    """set_time puts the markers where the timelines say, fuel shown."""
    with PlanViewer(small_plan) as viewer:
        fly = next(leg for leg in small_plan.uav_legs if leg.mode == "fly")
        t = 0.5 * (fly.t0 + fly.t1)
        state = viewer.set_time(t)
        assert state["uav"]["mode"] == "fly"
        x, y, z = viewer.scene.uav_marker.position
        xy = state_at(small_plan.uav_legs, t)["xy"]
        assert (x, y) == pytest.approx((xy[0] / 1000, xy[1] / 1000))
        assert z == pytest.approx(viewer.scene.altitude)
        assert "fuel" in viewer.readout.content


def test_exported_page_is_standalone(small_plan, tmp_path):
    """The page embeds the scene and names no server or remote asset."""
    page = export_html(small_plan, tmp_path / "m.html", frames=10)
    html = page.read_text()
    assert "__VISER_EMBED_DATA__" in html
    marker = '__VISER_EMBED_DATA__="'
    start = html.index(marker) + len(marker)
    data = base64.b64decode(html[start : html.index('"', start)])
    assert len(data) > 1000
    assert "ws://" not in html and "https://" not in html


@pytest.fixture(scope="module")
def fleet_plan():
    """Three UAVs on one UGV and a second UGV with its own UAV."""
    p = plan(
        free_scenario("small", 12, seed=4),
        "paper-cp",
        uavs=3,
        ugvs=2,
        time_limit=20,
        sortie_time_limit=0.5,
    )
    assert_valid(p)
    return p


def test_every_vehicle_of_a_fleet_moves(fleet_plan):
    """One marker per vehicle, each where its own timeline says."""
    with PlanViewer(fleet_plan) as viewer:
        assert set(viewer.scene.markers) == set(fleet_plan.legs)
        t = 0.4 * fleet_plan.mission_time
        state = viewer.set_time(t)
        assert set(state) == set(fleet_plan.legs)
        for vid, legs in fleet_plan.legs.items():
            x, y, _ = viewer.scene.markers[vid].position
            xy = state_at(legs, t)["xy"]
            assert (x, y) == pytest.approx((xy[0] / 1000, xy[1] / 1000))
        assert "uav3" in viewer.readout.content
        assert "ugv2" in viewer.readout.content


def test_a_fleet_page_exports(fleet_plan, tmp_path):
    page = export_html(fleet_plan, tmp_path / "fleet.html", frames=5)
    assert "__VISER_EMBED_DATA__" in page.read_text()
