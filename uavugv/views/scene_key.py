"""What the 3D scene's colours and labels say: the palette (one colour
per vehicle), the colour key of the viewer's panel, and the stops'
arrival and departure times."""

from __future__ import annotations

import numpy as np

from ..model.legs import Mode
from .playback import is_uav, timelines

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


def kinds(plan):
    """(vid, k-th of its kind, legs) of every vehicle."""
    seen = {True: 0, False: 0}
    for vid, legs in timelines(plan):
        kind = is_uav(vid)
        yield vid, seen[kind], legs
        seen[kind] += 1


def stop_times(plan) -> list[tuple[float, float] | None]:
    """Per refuel stop of ``plan.stops``: (arrival, departure) of the
    first UGV stand there, s, or ``None``."""
    stands = [
        leg
        for vid, legs in timelines(plan)
        if not is_uav(vid)
        for leg in legs
        if leg.mode == Mode.WAIT
    ]
    out = []
    for stop in plan.stops:
        here = [
            leg
            for leg in stands
            if np.hypot(leg.start[0] - stop[0], leg.start[1] - stop[1]) <= 1.0
        ]
        out.append((here[0].t0, here[0].t1) if here else None)
    return out


def legend_html(plan) -> str:
    """The scene's colour key: each vehicle, points, stops, recharges."""

    def swatch(rgb, text):
        r, g, b = rgb
        return (
            f'<span style="display:inline-block;width:0.8em;height:0.8em;'
            f'background:rgb({r},{g},{b});margin-right:0.3em"></span>{text}'
        )

    rows = []
    for vid, k, _ in kinds(plan):
        name = vid.upper() if vid in ("uav", "ugv") else vid
        what = (
            "flights (in the air)" if is_uav(vid) else "route (on the ground)"
        )
        rows.append(swatch(vehicle_rgb(vid, k), f"{name} {what}"))
    rows += [
        swatch(BOTH_RGB, "point visited by both"),
        swatch(STOP_RGB, "refuel stop, coverage circle"),
        swatch(RECHARGE_RGB, "recharge"),
        swatch(ROAD_RGB, "road"),
    ]
    return (
        '<div style="font-size:0.8em;line-height:1.5">'
        + "<br>".join(rows)
        + "</div>"
    )
