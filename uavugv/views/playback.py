"""Where each vehicle is at a given time: sampling a plan's timelines.

Pure numpy, used by the 3D view's time control and by plots; no drawing
here.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np

from ..model.legs import Leg


def _along(path, fraction: float) -> tuple[float, float]:
    """The point at ``fraction`` of a polyline's length."""
    if len(path) == 1:
        return path[0]
    seg = [math.dist(a, b) for a, b in pairwise(path)]
    total = sum(seg)
    if total == 0:
        return path[-1]
    goal = fraction * total
    for (a, b), s in zip(pairwise(path), seg):
        if goal <= s and s > 0:
            f = goal / s
            return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
        goal -= s
    return path[-1]


def state_at(legs: tuple[Leg, ...], t: float) -> dict:
    """A vehicle's state at time ``t``.

    Returns
    -------
    dict
        ``xy`` (position, m), ``mode`` (the leg's mode, or ``"done"`` after
        the last leg), ``fuel`` (UAV legs: energy, J, linear within a leg;
        ``None`` for the UGV) and ``leg`` (index).
    """
    if not legs:
        return {"xy": (0.0, 0.0), "mode": "done", "fuel": None, "leg": -1}
    for k, leg in enumerate(legs):
        if t <= leg.t1 or k == len(legs) - 1:
            span = leg.t1 - leg.t0
            f = 0.0 if span <= 0 else min(max((t - leg.t0) / span, 0.0), 1.0)
            fuel = None
            if leg.fuel0 is not None:
                fuel = leg.fuel0 + f * (leg.fuel1 - leg.fuel0)
            mode = leg.mode if t <= leg.t1 else "done"
            return {
                "xy": _along(leg.path, f),
                "mode": mode,
                "fuel": fuel,
                "leg": k,
            }
    raise AssertionError("unreachable")


def fuel_curve(legs: tuple[Leg, ...]) -> tuple[np.ndarray, np.ndarray]:
    """(times, fuel) breakpoints of the UAV's energy over the mission."""
    times, fuel = [], []
    for leg in legs:
        if leg.fuel0 is None:
            continue
        times += [leg.t0, leg.t1]
        fuel += [leg.fuel0, leg.fuel1]
    return np.asarray(times), np.asarray(fuel)


def timelines(plan) -> list[tuple[str, tuple[Leg, ...]]]:
    """Every vehicle's ``(id, legs)``, UAVs first: ``uav`` and ``ugv`` for
    a one-UAV plan, ``uav1`` ... ``ugvM`` for a fleet plan."""
    legs = getattr(plan, "legs", None)
    if legs is None:
        return [("uav", plan.uav_legs), ("ugv", plan.ugv_legs)]
    return list(legs.items())


def is_uav(vid: str) -> bool:
    return vid.startswith("uav")


def charging_on(plan, ugv: str) -> tuple[np.ndarray, np.ndarray]:
    """(times, count) steps: how many UAVs recharge on UGV ``ugv`` over
    the mission (a fleet plan; the count holds from each time on)."""
    events = []
    for vid, legs in timelines(plan):
        if not is_uav(vid):
            continue
        for leg in legs:
            if leg.mode == "recharge" and leg.ugv == ugv and leg.t1 > leg.t0:
                events += [(leg.t0, 1), (leg.t1, -1)]
    events.sort()
    times, counts, now = [0.0], [0], 0
    for t, step in events:
        now += step
        times.append(t)
        counts.append(now)
    return np.asarray(times), np.asarray(counts)
