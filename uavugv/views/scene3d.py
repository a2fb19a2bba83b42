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
(``altitude``, default a 20th of the map) so that flights stand out; markers
and lines scale with the map (:func:`scene_unit`), the camera frames the
whole scenario, stops are labelled with their arrival and departure, and
the viewer's panel holds the time control, a read-out and a colour key.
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
from .scene_key import (
    BOTH_RGB,
    POINT_RGB,
    RECHARGE_RGB,
    ROAD_RGB,
    STOP_RGB,
    UAV_RGB,
    UGV_RGB,
    kinds,
    legend_html,
    stop_times,
    vehicle_rgb,
)


def _segments(path_km: np.ndarray, z: float) -> np.ndarray:
    """(N-1, 2, 3) segments of a polyline at height z."""
    p = np.c_[path_km, np.full(len(path_km), z)]
    return np.stack([p[:-1], p[1:]], axis=1)


def _circle(center_km, radius_km: float, n: int = 360) -> np.ndarray:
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
    unit: float = 0.25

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
                z = (
                    self.altitude
                    if state["mode"] == "fly"
                    else 0.3 * self.unit
                )
            else:
                z = 0.15 * self.unit
            x, y = state["xy"]
            self.markers[vid].position = (x / 1000, y / 1000, z)
            states[vid] = state
        return states


def scene_unit(scenario) -> float:
    """The size unit of a scene, km: markers and lines scale with the map
    (an 80th of its extent), so that a 2 km street map and a 40 km field
    look alike."""
    return max(scenario.extent / 1000, 0.2) / 80


def draw_plan(
    server, plan: Plan, *, altitude: float | None = None
) -> PlanScene:
    """Draw ``plan`` into a viser server's scene and frame the camera.

    Parameters
    ----------
    server
        A ``viser.ViserServer``.
    plan
        The plan.
    altitude
        Height at which flights are drawn, km. Default a 20th of the map's
        extent.
    """
    scene = server.scene
    scene.set_up_direction("+z")
    u = scene_unit(plan.scenario)
    if altitude is None:
        altitude = 4 * u
    box = frame_scene(server, plan.scenario)
    _draw_roads(scene, plan.scenario, u)
    _draw_points(scene, plan, u)
    _draw_stops(scene, plan, u, box)
    _draw_routes(scene, plan, altitude, u)
    markers = {}
    for vid, k, _ in kinds(plan):
        if is_uav(vid):
            markers[vid] = scene.add_icosphere(
                f"/vehicles/{vid}", radius=1.1 * u, color=vehicle_rgb(vid, k)
            )
        else:
            markers[vid] = scene.add_box(
                f"/vehicles/{vid}",
                color=vehicle_rgb(vid, k),
                dimensions=(2.2 * u, 1.5 * u, 0.3 * u),
            )
        if len(markers) > 2 or getattr(plan, "legs", None) is not None:
            scene.add_label(
                f"/vehicles/{vid}/label", vid, position=(0, 0, 1.6 * u)
            )
    handles = PlanScene(plan, markers, altitude, u)
    handles.set_time(0.0)
    return handles


def frame_scene(server, s) -> tuple[np.ndarray, np.ndarray]:
    """The ground grid under the whole scenario (roads included), and the
    camera framing it from the south, above."""
    parts = [s.points / 1000, (np.asarray(s.depot) / 1000)[None]]
    if s.road is not None:
        parts.append(s.road.nodes / 1000)
    allxy = np.vstack(parts)
    lo, hi = allxy.min(axis=0), allxy.max(axis=0)
    center = (lo + hi) / 2
    size = max(float(max(hi - lo)) * 1.15, 0.2)
    cell = 10 ** np.floor(np.log10(size / 4))  # 1 km cells on a 20 km map
    camera = server.initial_camera
    camera.look_at = (*center, 0.0)
    camera.position = (center[0], center[1] - 0.8 * size, 0.6 * size)
    camera.near = size / 1000
    camera.far = 20 * size
    server.scene.add_grid(
        "/ground",
        width=size,
        height=size,
        cell_size=float(cell),
        section_size=float(5 * cell),
        position=(*center, 0.0),
    )
    return center - size / 2, center + size / 2


def _draw_roads(scene, s, u: float) -> None:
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
    scene.add_line_segments("/roads", segs, ROAD_RGB, thickness=0.3 * u)


def _draw_points(scene, plan: Plan, u: float) -> None:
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
            np.c_[pts, np.full(len(pts), 0.1 * u)],
            colours,
            point_size=1.0 * u,
            point_shape="circle",
            # float16 would round map coordinates (UTM: thousands of km).
            precision="float32",
        )
    scene.add_box(
        "/depot",
        color=(20, 20, 20),
        dimensions=(1.8 * u, 1.8 * u, 1.1 * u),
        position=(*(np.asarray(s.depot) / 1000), 0.55 * u),
    )
    scene.add_label("/depot/label", "depot", position=(0, 0, 1.8 * u))


def _draw_stops(scene, plan: Plan, u: float, box) -> None:
    """Refuel stops with their coverage circles (the part over the framed
    ground: on a small map a circle can be far larger than the map) and
    labels (arrival and departure, min)."""
    uav = plan.uav if hasattr(plan, "uav") else plan.fleet.uavs[0]
    radius = uav.coverage_radius / 1000
    times = stop_times(plan)
    for k, stop in enumerate(
        np.asarray(plan.stops).reshape(-1, 2) / 1000, start=1
    ):
        scene.add_icosphere(
            f"/stops/{k}",
            radius=0.9 * u,
            color=STOP_RGB,
            position=(*stop, 0.4 * u),
        )
        ring = _circle((0, 0), radius)
        inside = (
            (ring[..., :2] + stop >= box[0]) & (ring[..., :2] + stop <= box[1])
        ).all(axis=(1, 2))
        if inside.any():
            scene.add_line_segments(
                f"/stops/{k}/coverage",
                ring[inside],
                STOP_RGB,
                thickness=0.15 * u,
            )
        when = times[k - 1]
        text = f"stop {k}"
        if when is not None:
            text += f": {when[0] / 60:.0f}-{when[1] / 60:.0f} min"
        scene.add_label(f"/stops/{k}/label", text, position=(0, 0, 2.2 * u))


def _draw_routes(scene, plan: Plan, altitude: float, u: float) -> None:
    """Each UGV's route on the ground, each UAV's flights in the air (with
    climbs and descents), in the vehicle's colour; recharge markers."""
    recharges = []
    for vid, k, legs in kinds(plan):
        colour = vehicle_rgb(vid, k)
        if not is_uav(vid):
            drives = [leg for leg in legs if leg.mode == Mode.DRIVE]
            if drives:
                segs = np.concatenate(
                    [
                        _segments(np.asarray(leg.path) / 1000, 0.05 * u)
                        for leg in drives
                    ]
                )
                scene.add_line_segments(
                    f"/routes/{vid}", segs, colour, thickness=0.45 * u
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
                thickness=0.18 * u,
            )
        recharges += [leg for leg in legs if leg.mode == Mode.RECHARGE]
    for k, leg in enumerate(recharges, start=1):
        x, y = np.asarray(leg.start) / 1000
        scene.add_icosphere(
            f"/recharges/{k}",
            radius=0.55 * u,
            color=RECHARGE_RGB,
            position=(x, y, (1.3 + 0.08 * k) * u),
        )


def local_server(port: int | None):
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
        self,
        plan: Plan,
        *,
        port: int | None = None,
        altitude: float | None = None,
    ) -> None:
        self.server = local_server(port)
        self.altitude = altitude
        self.slider = None
        # The time control and read-out first, then the colour key: the
        # inline notebook view shows the panel's top.
        self.readout = self.server.gui.add_markdown("", order=1.0)
        self.legend = self.server.gui.add_html("", order=3.0)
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
            order=0.0,
        )
        self.legend.content = legend_html(plan)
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
    altitude: float | None = None,
) -> Path:
    """Write a standalone HTML page replaying the mission in 3D.

    The page is viser's offline client with the scene embedded; the vehicles
    move along their timelines in ``seconds`` of playback, in ``frames``
    steps. No network is needed to open it.
    """
    server = local_server(None)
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
