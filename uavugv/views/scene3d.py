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
from .playback import is_uav, state_at, timelines

UAV_RGB = (31, 119, 180)
UGV_RGB = (255, 127, 14)
BOTH_RGB = (148, 103, 189)
STOP_RGB = (214, 39, 40)
ROAD_RGB = (160, 160, 160)
RECHARGE_RGB = (44, 160, 44)
POINT_RGB = (90, 90, 90)
#: Fleet plans: one colour per vehicle, in id order (UAVs blue to purple,
#: UGVs orange to brown), the first ones those of a one-UAV plan.
UAV_FLEET_RGB = (
    (31, 119, 180),
    (23, 190, 207),
    (148, 103, 189),
    (227, 119, 194),
    (188, 189, 34),
)
UGV_FLEET_RGB = ((255, 127, 14), (140, 86, 75), (127, 127, 127))


def vehicle_rgb(vid: str, k: int) -> tuple[int, int, int]:
    """The colour of vehicle ``vid``, the ``k``-th of its kind."""
    palette = UAV_FLEET_RGB if is_uav(vid) else UGV_FLEET_RGB
    return palette[k % len(palette)]


def _kinds(plan):
    """(vid, k-th of its kind, legs) of every vehicle."""
    seen = {True: 0, False: 0}
    for vid, legs in timelines(plan):
        kind = is_uav(vid)
        yield vid, seen[kind], legs
        seen[kind] += 1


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
    """Handles of a drawn plan; :meth:`set_time` moves the vehicles.

    ``markers`` holds one marker per vehicle id (``uav`` and ``ugv`` for a
    one-UAV plan, ``uav1`` ... ``ugvM`` for a fleet).
    """

    plan: Plan
    markers: dict
    altitude: float

    @property
    def uav_marker(self):
        return next(m for v, m in self.markers.items() if is_uav(v))

    @property
    def ugv_marker(self):
        return next(m for v, m in self.markers.items() if not is_uav(v))

    def set_time(self, t: float) -> dict:
        """Move every marker to time ``t`` (s); returns each vehicle's
        state by id."""
        states = {}
        for vid, legs in timelines(self.plan):
            state = state_at(legs, t)
            if is_uav(vid):
                z = self.altitude if state["mode"] == "fly" else 0.08
            else:
                z = 0.04
            x, y = state["xy"]
            self.markers[vid].position = (x / 1000, y / 1000, z)
            states[vid] = state
        return states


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
    markers = {}
    for vid, k, _ in _kinds(plan):
        if is_uav(vid):
            markers[vid] = scene.add_icosphere(
                f"/vehicles/{vid}", radius=0.3, color=vehicle_rgb(vid, k)
            )
        else:
            markers[vid] = scene.add_box(
                f"/vehicles/{vid}",
                color=vehicle_rgb(vid, k),
                dimensions=(0.6, 0.4, 0.08),
            )
        if len(markers) > 2 or getattr(plan, "legs", None) is not None:
            scene.add_label(
                f"/vehicles/{vid}/label", vid, position=(0, 0, 0.4)
            )
    handles = PlanScene(plan, markers, altitude)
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
    uav = plan.uav if hasattr(plan, "uav") else plan.fleet.uavs[0]
    radius = uav.coverage_radius / 1000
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
    """Each UGV's route on the ground, each UAV's flights in the air (with
    climbs and descents), in the vehicle's colour; recharge markers."""
    recharges = []
    for vid, k, legs in _kinds(plan):
        colour = vehicle_rgb(vid, k)
        if not is_uav(vid):
            drives = [leg for leg in legs if leg.mode == Mode.DRIVE]
            if drives:
                segs = np.concatenate(
                    [
                        _segments(np.asarray(leg.path) / 1000, 0.01)
                        for leg in drives
                    ]
                )
                scene.add_line_segments(
                    f"/routes/{vid}", segs, colour, thickness=0.12
                )
            continue
        flights = [leg for leg in legs if leg.mode == Mode.FLY]
        if flights:
            parts = []
            for leg in flights:
                path = np.asarray(leg.path) / 1000
                parts.append(_segments(path, altitude))
                for end in (path[0], path[-1]):  # take-off and landing
                    parts.append(np.array([[[*end, 0.0], [*end, altitude]]]))
            scene.add_line_segments(
                f"/flights/{vid}",
                np.concatenate(parts),
                colour,
                thickness=0.05,
            )
        recharges += [leg for leg in legs if leg.mode == Mode.RECHARGE]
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
        parts = []
        for vid, s in state.items():
            name = vid.upper() if vid in ("uav", "ugv") else vid
            if s["fuel"] is None:
                parts.append(f"{name} {s['mode']}")
            else:
                cap = (
                    self.plan.uav.capacity
                    if vid == "uav"
                    else self.plan.fleet.uav(vid).capacity
                )
                parts.append(
                    f"{name} {s['mode']}, fuel {s['fuel'] / 1000:.0f} kJ "
                    f"({100 * s['fuel'] / cap:.0f} %)"
                )
        self.readout.content = f"**t = {t / 60:.1f} min** — " + "; ".join(
            parts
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
