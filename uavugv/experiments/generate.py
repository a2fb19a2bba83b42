"""Seeded scenario generators.

- :func:`free_scenario`: the paper's Table 2 instances: ``n`` points uniform
  in a square whose side follows from the scale factor (Eq. 20), the depot
  uniform in the same square, redrawn until the farthest point lies outside
  the UAV's coverage radius from the depot (paper, Design of experiments).
- :func:`grid_scenario`: a Manhattan street grid (streets every
  ``block`` metres, 3 km by default) on the map of the same scale factor,
  the points scattered in the blocks, none on a street (at least 100 m
  off, so at most half a block, 1.5 km, away).
- :func:`road_scenario`: like the authors' reference code: three straight
  road branches p1-p2, p2-p3, p2-p4 with evenly spaced nodes, the depot at
  p1; type ``"A"``: the points are the road nodes; type ``"B"``: the road
  nodes plus points scattered 0.5-4 miles around random road nodes.

The same arguments and seed always give the same scenario.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from ..model.scenario import (
    RoadNetwork,
    Scenario,
    farthest_distance,
    map_side,
)
from ..model.vehicles import UAV

MILE = 1609.344

#: The paper's Table 2: scale factor and number of points.
FREE_PRESETS = {
    "small": (1.5, 30),
    "medium": (3.0, 60),
    "large": (9.0, 100),
}

#: The reference code's road scenarios: nodes per branch, map side (miles).
ROAD_PRESETS = {
    "small": (12, 10.0),
    "medium": (20, 15.0),
    "large": (34, 24.0),
}


def free_scenario(
    scale: str | float = "small",
    n_points: int | None = None,
    *,
    seed: int = 0,
    uav: UAV | None = None,
    name: str | None = None,
) -> Scenario:
    """A free-terrain scenario (paper Table 2).

    Parameters
    ----------
    scale
        ``"small"``, ``"medium"``, ``"large"`` (scale factors 1.5, 3, 9) or a
        scale factor.
    n_points
        Number of points. Default: the preset's (30, 60, 100), or 30.
    seed
        Random seed.
    uav
        The UAV whose coverage radius sets the map size. Default UAV().
    """
    uav = uav or UAV()
    side, n, label = _map(scale, n_points, uav)
    rng = np.random.default_rng(seed)
    for _ in range(10_000):
        points = rng.uniform(0.0, side, size=(n, 2))
        depot = tuple(rng.uniform(0.0, side, size=2))
        s = Scenario(depot, points, name=name or f"free-{label}-{seed}")
        if farthest_distance(s) > uav.coverage_radius:
            return s
    raise InputError(
        f"could not place {n} points so that one lies outside the UAV's "
        "coverage from the depot: use more points or a larger scale factor"
    )


def _map(scale, n_points, uav: UAV) -> tuple[float, int, str]:
    """(map side, m; number of points; label) of a preset or a scale
    factor (paper Eq. 20)."""
    if isinstance(scale, str):
        if scale not in FREE_PRESETS:
            raise InputError(
                f"unknown scale {scale!r}: use small, medium, large or a "
                "scale factor"
            )
        factor, default_n = FREE_PRESETS[scale]
        label = scale
    else:
        factor, default_n, label = float(scale), 30, f"sf{scale:g}"
    n = default_n if n_points is None else n_points
    if not isinstance(n, (int, np.integer)) or n < 1:
        raise InputError(f"number of points must be >= 1, got {n!r}")
    side = map_side(factor, uav.coverage_radius)
    if side <= uav.coverage_radius / math.sqrt(2):
        raise InputError(
            f"scale factor {factor:g} gives a {side / 1000:.1f} km map that "
            "one stop covers whole: use a scale factor of at least 0.2"
        )
    return side, n, label


def _branch(a, b, count: int) -> np.ndarray:
    t = np.linspace(0.0, 1.0, count)
    return np.asarray(a) + t[:, None] * (np.asarray(b) - np.asarray(a))


def road_scenario(
    scale: str = "small",
    kind: str = "A",
    *,
    seed: int = 0,
    nodes_per_branch: int | None = None,
    side_miles: float | None = None,
    name: str | None = None,
) -> Scenario:
    """A road-network scenario like the authors' reference code.

    Parameters
    ----------
    scale
        ``"small"``, ``"medium"`` or ``"large"``: 12, 20 or 34 nodes per
        branch in a 10, 15 or 24 mile square.
    kind
        ``"A"``: points are the road nodes. ``"B"``: also points scattered
        0.5-4 miles from random road nodes (half as many as road nodes).
    seed
        Random seed.
    nodes_per_branch, side_miles
        Override the preset.
    """
    if scale not in ROAD_PRESETS:
        raise InputError(
            f"unknown scale {scale!r}: use small, medium or large"
        )
    kind = kind.upper()
    if kind not in ("A", "B"):
        raise InputError(f"unknown road scenario type {kind!r}: use A or B")
    per, side = ROAD_PRESETS[scale]
    per = nodes_per_branch or per
    side = (side_miles or side) * MILE
    rng = np.random.default_rng(seed)
    # p1 (the depot) near one edge, p2 inside, p3 and p4 spread apart: the
    # reference code's branches reach across most of the map.
    p1 = np.array([rng.uniform(0.05, 0.35), rng.uniform(0.05, 0.95)]) * side
    p2 = np.array([rng.uniform(0.4, 0.6), rng.uniform(0.3, 0.7)]) * side
    p3 = np.array([rng.uniform(0.75, 0.95), rng.uniform(0.6, 0.95)]) * side
    p4 = np.array([rng.uniform(0.6, 0.95), rng.uniform(0.05, 0.4)]) * side
    b1 = _branch(p1, p2, per)
    b2 = _branch(p2, p3, per)[1:]
    b3 = _branch(p2, p4, per)[1:]
    nodes = np.vstack([b1, b2, b3])
    edges = [(i, i + 1) for i in range(per - 1)]
    hub = per - 1
    for start in (per, per + len(b2)):
        edges.append((hub, start))
        edges += [(i, i + 1) for i in range(start, start + per - 2)]
    road = RoadNetwork(nodes, np.asarray(edges))
    points = nodes.copy()
    if kind == "B":
        extra = len(nodes) // 2
        base = nodes[rng.integers(0, len(nodes), size=extra)]
        r = rng.uniform(0.5, 4.0, size=extra) * MILE
        a = rng.uniform(0, 2 * np.pi, size=extra)
        scattered = base + np.c_[r * np.cos(a), r * np.sin(a)]
        points = np.vstack([points, np.clip(scattered, 0.0, side)])
    return Scenario(
        tuple(p1),
        points,
        road,
        name=name or f"road{kind}-{scale}-{seed}",
    )


def grid_scenario(
    scale: str | float = "small",
    n_points: int | None = None,
    *,
    seed: int = 0,
    block: float = 3000.0,
    uav: UAV | None = None,
    name: str | None = None,
) -> Scenario:
    """A street-grid scenario: the UGV drives a Manhattan grid, every
    point lies off the streets.

    Parameters
    ----------
    scale
        ``"small"``, ``"medium"``, ``"large"`` (scale factors 1.5, 3, 9,
        with 30, 60, 100 points) or a scale factor.
    n_points
        Number of points. Default: the preset's, or 30.
    seed
        Random seed.
    block
        Street spacing, m (the map side is divided into whole blocks of
        about this size). Default 3 km: no point is more than 1.5 km from
        a street.
    uav
        The UAV whose coverage radius sets the map size. Default UAV().
    """
    uav = uav or UAV()
    side, n, label = _map(scale, n_points, uav)
    if not block > 0:
        raise InputError(f"block must be positive, got {block!r}")
    count = max(1, round(side / block))
    step = side / count
    lines = np.arange(count + 1) * step
    gx, gy = np.meshgrid(lines, lines, indexing="ij")
    nodes = np.c_[gx.ravel(), gy.ravel()]
    index = np.arange(len(nodes)).reshape(count + 1, count + 1)
    edges = np.vstack(
        [
            np.c_[index[:-1, :].ravel(), index[1:, :].ravel()],
            np.c_[index[:, :-1].ravel(), index[:, 1:].ravel()],
        ]
    )
    rng = np.random.default_rng(seed)
    depot = nodes[int(rng.integers(len(nodes)))]
    points = rng.uniform(0.0, side, size=(n, 2))
    for _ in range(10_000):
        # Keep every point at least 100 m off the nearest street.
        off = np.minimum(
            np.abs((points[:, 0] + step / 2) % step - step / 2),
            np.abs((points[:, 1] + step / 2) % step - step / 2),
        )
        bad = off < 100.0
        far = np.hypot(*(points - depot).T).max() > uav.coverage_radius
        if not bad.any() and far:
            break
        points[bad] = rng.uniform(0.0, side, size=(int(bad.sum()), 2))
        if not far:
            depot = nodes[int(rng.integers(len(nodes)))]
    return Scenario(
        tuple(map(float, depot)),
        points,
        RoadNetwork(nodes, edges),
        name=name or f"grid-{label}-{seed}",
    )
