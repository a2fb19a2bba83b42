"""3D views of plans with viser.

:func:`draw_plan` puts a plan into any viser scene: the ground and roads,
points coloured by the vehicle that visits them, refuel stops with their
coverage circles, the UGV's route on the ground, the UAV's flights in the
air (with their climbs and descents), recharge markers and labels, and two
vehicle markers that :meth:`PlanScene.set_time` moves along the timelines.

:class:`PlanViewer` serves that scene on 127.0.0.1 with a time slider and a
fuel read-out; :func:`export_html` writes a standalone page (viser's own
offline client) that replays the mission.

Scene units are kilometres, z up; the UAV's altitude is drawn exaggerated
(``altitude``, default 1 km) so that flights stand out from the ground.
"""

from __future__ import annotations

import contextlib
import io
import socket
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..model.files import write_text
from ..model.legs import Mode
from ..model.mission import Plan
from .playback import state_at

UAV_RGB = (31, 119, 180)
UGV_RGB = (255, 127, 14)
BOTH_RGB = (148, 103, 189)
STOP_RGB = (214, 39, 40)
ROAD_RGB = (160, 160, 160)
RECHARGE_RGB = (44, 160, 44)
POINT_RGB = (90, 90, 90)


def _segments(path_km: np.ndarray, z: float) -> np.ndarray:
    """(N-1, 2, 3) segments of a polyline at height z."""
    p = np.c_[path_km, np.full(len(path_km), z)]
    return np.stack([p[:-1], p[1:]], axis=1)


def _circle(center_km, radius_km: float, n: int = 72) -> np.ndarray:
    a = np.linspace(0, 2 * np.pi, n + 1)
    ring = np.c_[
        center_km[0] + radius_km * np.cos(a),
        center_km[1] + radius_km * np.sin(a),
    ]
    return _segments(ring, 0.005)


@dataclass
class PlanScene:
    """Handles of a drawn plan; :meth:`set_time` moves the vehicles."""

    plan: Plan
    uav_marker: object
    ugv_marker: object
    altitude: float

    def set_time(self, t: float) -> dict:
        """Move both markers to time ``t`` (s); returns both states."""
        uav = state_at(self.plan.uav_legs, t)
        ugv = state_at(self.plan.ugv_legs, t)
        z = self.altitude if uav["mode"] == "fly" else 0.08
        self.uav_marker.position = (
            uav["xy"][0] / 1000,
            uav["xy"][1] / 1000,
            z,
        )
        self.ugv_marker.position = (
            ugv["xy"][0] / 1000,
            ugv["xy"][1] / 1000,
            0.04,
        )
        return {"uav": uav, "ugv": ugv}


def draw_plan(server, plan: Plan, *, altitude: float = 1.0) -> PlanScene:
    """Draw ``plan`` into a viser server's scene and frame the camera.

    Parameters
    ----------
    server
        A ``viser.ViserServer``.
    plan
        The plan.
    altitude
        Height at which flights are drawn, km. Default 1.
    """
    scene = server.scene
    scene.set_up_direction("+z")
    _frame(server, plan.scenario)
    _draw_roads(scene, plan.scenario)
    _draw_points(scene, plan)
    _draw_stops(scene, plan)
    _draw_routes(scene, plan, altitude)
    uav_marker = scene.add_icosphere(
        "/vehicles/uav", radius=0.3, color=UAV_RGB
    )
    ugv_marker = scene.add_box(
        "/vehicles/ugv", color=UGV_RGB, dimensions=(0.6, 0.4, 0.08)
    )
    handles = PlanScene(plan, uav_marker, ugv_marker, altitude)
    handles.set_time(0.0)
    return handles


def _frame(server, s) -> None:
    """The ground grid under the scenario, and the camera on it."""
    pts = s.points / 1000
    depot = np.asarray(s.depot) / 1000
    allxy = np.vstack([pts, depot[None]]) if len(pts) else depot[None]
    lo, hi = allxy.min(axis=0), allxy.max(axis=0)
    center = (lo + hi) / 2
    size = float(max(hi - lo)) + 4
    camera = server.initial_camera
    camera.look_at = (*center, 0.0)
    camera.position = (center[0], center[1] - 0.75 * size, 0.55 * size)
    camera.far = 20 * size
    server.scene.add_grid(
        "/ground",
        width=size,
        height=size,
        cell_size=1.0,
        section_size=5.0,
        position=(*center, 0.0),
    )


def _draw_roads(scene, s) -> None:
    if s.road is None or not len(s.road.edges):
        return
    nodes = s.road.nodes / 1000
    ground = np.zeros(len(s.road.edges))
    segs = np.stack(
        [
            np.c_[nodes[s.road.edges[:, 0]], ground],
            np.c_[nodes[s.road.edges[:, 1]], ground],
        ],
        axis=1,
    )
    scene.add_line_segments("/roads", segs, ROAD_RGB, thickness=0.08)


def _draw_points(scene, plan: Plan) -> None:
    """The points, coloured by the vehicle that visits them, and the
    depot."""
    s = plan.scenario
    pts = s.points / 1000
    if len(pts):
        palette = {0: POINT_RGB, 1: UAV_RGB, 2: UGV_RGB, 3: BOTH_RGB}
        colours = np.array(
            [palette[int(b)] for b in plan.visited_by()], dtype=np.uint8
        )
        scene.add_point_cloud(
            "/points",
            np.c_[pts, np.full(len(pts), 0.02)],
            colours,
            point_size=0.25,
            point_shape="circle",
        )
    scene.add_box(
        "/depot",
        color=(20, 20, 20),
        dimensions=(0.5, 0.5, 0.3),
        position=(*(np.asarray(s.depot) / 1000), 0.15),
    )
    scene.add_label("/depot/label", "depot", position=(0, 0, 0.5))


def _draw_stops(scene, plan: Plan) -> None:
    """Refuel stops with their coverage circles and labels."""
    radius = plan.uav.coverage_radius / 1000
    for k, stop in enumerate(
        np.asarray(plan.stops).reshape(-1, 2) / 1000, start=1
    ):
        scene.add_icosphere(
            f"/stops/{k}", radius=0.25, color=STOP_RGB, position=(*stop, 0.1)
        )
        scene.add_line_segments(
            f"/stops/{k}/coverage",
            _circle((0, 0), radius),
            STOP_RGB,
            thickness=0.04,
        )
        scene.add_label(f"/stops/{k}/label", f"stop {k}", position=(0, 0, 0.6))


def _draw_routes(scene, plan: Plan, altitude: float) -> None:
    """The UGV's route on the ground, the UAV's flights in the air (with
    climbs and descents) and the recharge markers."""
    drives = [leg for leg in plan.ugv_legs if leg.mode == Mode.DRIVE]
    if drives:
        segs = np.concatenate(
            [_segments(np.asarray(leg.path) / 1000, 0.01) for leg in drives]
        )
        scene.add_line_segments("/ugv_route", segs, UGV_RGB, thickness=0.12)
    flights = [leg for leg in plan.uav_legs if leg.mode == Mode.FLY]
    if flights:
        parts = []
        for leg in flights:
            path = np.asarray(leg.path) / 1000
            parts.append(_segments(path, altitude))
            for end in (path[0], path[-1]):  # take-off and landing
                parts.append(np.array([[[*end, 0.0], [*end, altitude]]]))
        scene.add_line_segments(
            "/uav_flights", np.concatenate(parts), UAV_RGB, thickness=0.05
        )
    recharges = [leg for leg in plan.uav_legs if leg.mode == Mode.RECHARGE]
    for k, leg in enumerate(recharges, start=1):
        x, y = np.asarray(leg.start) / 1000
        scene.add_icosphere(
            f"/recharges/{k}",
            radius=0.15,
            color=RECHARGE_RGB,
            position=(x, y, 0.35 + 0.02 * k),
        )


def _server(port: int | None):
    """A viser server on 127.0.0.1, its start-up banner swallowed."""
    import viser

    with contextlib.redirect_stdout(io.StringIO()):
        return viser.ViserServer(
            host="127.0.0.1", port=port or free_port(), verbose=False
        )


def free_port() -> int:
    """A TCP port free on 127.0.0.1 right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class PlanViewer:
    """A viser server showing a plan, with a time slider.

    Binds 127.0.0.1 on a free port; use as a context manager or call
    :meth:`stop`. In a notebook, :meth:`show` embeds the scene inline.

    Parameters
    ----------
    plan
        The plan to show.
    port
        Port to serve on. Default: a free one.
    """

    def __init__(
        self, plan: Plan, *, port: int | None = None, altitude: float = 1.0
    ) -> None:
        self.server = _server(port)
        self.altitude = altitude
        self.slider = None
        self.readout = self.server.gui.add_markdown("")
        self.show_plan(plan)

    def show_plan(self, plan: Plan) -> None:
        """Replace the plan on display (the time control follows)."""
        self.plan = plan
        self.server.scene.reset()
        self.scene = draw_plan(self.server, plan, altitude=self.altitude)
        if self.slider is not None:
            self.slider.remove()
        total = max(plan.mission_time / 60, 1e-6)
        self.slider = self.server.gui.add_slider(
            "time (min)",
            min=0.0,
            max=total,
            step=total / 500,
            initial_value=0.0,
        )
        self.slider.on_update(lambda _: self.set_time(self.slider.value * 60))
        self.set_time(0.0)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.server.get_port()}"

    def set_time(self, t: float) -> dict:
        """Move the vehicles to time ``t`` (s) and update the read-out."""
        state = self.scene.set_time(t)
        fuel = state["uav"]["fuel"]
        share = 100 * fuel / self.plan.uav.capacity if fuel is not None else 0
        self.readout.content = (
            f"**t = {t / 60:.1f} min** — UAV {state['uav']['mode']}, "
            f"fuel {fuel / 1000:.0f} kJ ({share:.0f} %); "
            f"UGV {state['ugv']['mode']}"
        )
        return state

    def show(self, height: int = 500) -> None:
        """Embed the scene in a notebook cell."""
        self.server.scene.show(height=height)

    def stop(self) -> None:
        """Stop the server (its port is free again)."""
        with contextlib.redirect_stdout(io.StringIO()):
            self.server.stop()

    def __enter__(self) -> PlanViewer:
        return self

    def __exit__(self, *exc) -> None:
        self.stop()


def export_html(
    plan: Plan,
    path,
    *,
    frames: int = 120,
    seconds: float = 20.0,
    altitude: float = 1.0,
) -> Path:
    """Write a standalone HTML page replaying the mission in 3D.

    The page is viser's offline client with the scene embedded; the vehicles
    move along their timelines in ``seconds`` of playback, in ``frames``
    steps. No network is needed to open it.
    """
    server = _server(None)
    try:
        handles = draw_plan(server, plan, altitude=altitude)
        serializer = server.get_scene_serializer()
        total = plan.mission_time
        for k in range(frames + 1):
            handles.set_time(total * k / frames)
            serializer.insert_sleep(seconds / frames)
        html = serializer.as_html()
    finally:
        with contextlib.redirect_stdout(io.StringIO()):
            server.stop()
    return write_text(path, html)
