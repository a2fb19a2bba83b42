"""Maps in and missions out: GeoJSON in WGS84 longitude/latitude.

**In** (:func:`scenario_from_geojson`): a FeatureCollection whose
LineString and MultiLineString features are roads, whose Point features
are targets, and one Point with property ``"role": "depot"`` the depot.
Coordinates are projected to the UTM zone of their centroid
(:class:`~uavugv.model.crs.LocalFrame`); every line vertex becomes a road
node, vertices within 1 m of each other are one node (so lines sharing an
end point join), and only the connected part of the roads that holds the
depot is kept. The depot must lie within ``depot_snap`` (50 m) of that
part: it is moved onto its nearest node. What was left out or moved is
reported, never silently dropped.

**Out** (:func:`mission_geojson`): a plan as a FeatureCollection in
longitude/latitude: each UGV's route and each UAV flight (LineStrings),
the stops with their arrival and departure times, every target with the
vehicle and time of its visit, and the depot, styled with the
simplestyle-spec properties (``stroke``, ``stroke-width``,
``marker-color``, ``marker-symbol``) that QGIS, kepler.gl and geojson.io
show.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from ..errors import InputError
from .crs import LocalFrame, check_lonlat
from .legs import Mode
from .scenario import RoadNetwork, Scenario

#: Vertices closer than this are one road node, m.
JOIN = 1.0
#: How far the depot may be from the roads kept, m.
DEPOT_SNAP = 50.0
_UAV_COLOURS = ("#1f77b4", "#17becf", "#9467bd", "#e377c2", "#bcbd22")
_UGV_COLOURS = ("#ff7f0e", "#8c564b", "#7f7f7f")


@dataclass(frozen=True)
class MapImport:
    """A scenario read from a map, and what the reading changed.

    Attributes
    ----------
    scenario
        The scenario, in metres of ``scenario.crs``.
    notes
        One line per thing left out or moved (roads not connected to the
        depot's, the depot snapped onto a street).
    """

    scenario: Scenario
    notes: tuple[str, ...]


def _lines(geometry) -> list[list]:
    kind = geometry.get("type")
    coords = geometry.get("coordinates")
    if kind == "LineString":
        return [coords]
    if kind == "MultiLineString":
        return list(coords)
    return []


def _features(data) -> list[dict]:
    if not isinstance(data, dict) or data.get("type") != "FeatureCollection":
        kind = data.get("type") if isinstance(data, dict) else type(data)
        raise InputError(
            f"a map must be a GeoJSON FeatureCollection, got {kind!r}: wrap "
            'the roads and points in {"type": "FeatureCollection", '
            '"features": [...]}'
        )
    features = data.get("features")
    if not isinstance(features, list):
        raise InputError("the FeatureCollection has no list of features")
    return [f for f in features if isinstance(f, dict)]


def _split(features):
    """(road lines, target lon/lat, depot lon/lat) of the features."""
    lines, targets, depots = [], [], []
    for k, f in enumerate(features):
        geometry = f.get("geometry") or {}
        props = f.get("properties") or {}
        kind = geometry.get("type")
        try:
            if kind in ("LineString", "MultiLineString"):
                for line in _lines(geometry):
                    pts = np.asarray(line, dtype=float).reshape(-1, 2)
                    if len(pts) >= 2:
                        lines.append(pts)
            elif kind == "Point":
                xy = np.asarray(geometry["coordinates"], dtype=float)[:2]
                (depots if props.get("role") == "depot" else targets).append(
                    xy
                )
        except (TypeError, ValueError, KeyError, IndexError):
            raise InputError(
                f"feature {k}: its {kind} coordinates are not numbers"
            ) from None
    if not lines:
        raise InputError(
            "the map has no roads: add LineString features for the streets"
        )
    if len(depots) != 1:
        raise InputError(
            f'the map needs exactly one Point with "role": "depot", '
            f"found {len(depots)}"
        )
    return lines, np.asarray(targets).reshape(-1, 2), depots[0]


def _join(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Node index of each vertex (vertices within :data:`JOIN` merged)
    and the nodes."""
    cell = np.floor(vertices / JOIN).astype(np.int64)
    index = np.full(len(vertices), -1, dtype=np.int64)
    seen: dict[tuple[int, int], list[int]] = {}
    reps: list[int] = []
    for v, (cx, cy) in enumerate(cell.tolist()):
        found = -1
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for node in seen.get((cx + dx, cy + dy), ()):
                    rep = vertices[reps[node]]
                    if np.hypot(*(vertices[v] - rep)) <= JOIN:
                        found = node
                        break
                if found >= 0:
                    break
            if found >= 0:
                break
        if found < 0:
            found = len(reps)
            reps.append(v)
            seen.setdefault((cx, cy), []).append(found)
        index[v] = found
    return index, vertices[reps]


def _component(n: int, edges: np.ndarray, start: int) -> np.ndarray:
    """Mask of the nodes connected to ``start``."""
    neighbours: list[list[int]] = [[] for _ in range(n)]
    for i, j in edges.tolist():
        neighbours[i].append(j)
        neighbours[j].append(i)
    keep = np.zeros(n, dtype=bool)
    keep[start] = True
    stack = [start]
    while stack:
        for j in neighbours[stack.pop()]:
            if not keep[j]:
                keep[j] = True
                stack.append(j)
    return keep


def scenario_from_geojson(data, name: str = "") -> MapImport:
    """A scenario from a GeoJSON map (module docstring)."""
    lines, targets, depot = _split(_features(data))
    every = np.vstack([*lines, targets, depot[None]])
    check_lonlat(every)
    frame = LocalFrame.around(*every.mean(axis=0))
    xy_lines = [frame.to_metres(line) for line in lines]
    vertices = np.vstack(xy_lines)
    node_of, nodes = _join(vertices)
    edges, start = [], 0
    for line in xy_lines:
        ids = node_of[start : start + len(line)]
        start += len(line)
        edges += [(a, b) for a, b in pairwise(ids.tolist()) if a != b]
    edges = np.unique(
        np.sort(np.asarray(edges).reshape(-1, 2), axis=1), axis=0
    )
    depot_xy = frame.to_metres(depot)[0]
    gap = np.hypot(*(nodes - depot_xy).T)
    first = int(np.argmin(gap))
    keep = _component(len(nodes), edges, first)
    gap = np.where(keep, np.hypot(*(nodes - depot_xy).T), np.inf)
    home = int(np.argmin(gap))
    if gap[home] > DEPOT_SNAP:
        raise InputError(
            f"the depot is {gap[home]:.0f} m from the nearest street: put it "
            f"within {DEPOT_SNAP:.0f} m of a road"
        )
    notes = []
    if gap[home] > JOIN:
        notes.append(f"depot moved {gap[home]:.1f} m onto the nearest street")
    dropped = int((~keep).sum())
    if dropped:
        left = int((~keep[edges[:, 0]]).sum())
        notes.append(
            f"{dropped} road nodes and {left} edges not connected to the "
            "depot's streets were left out"
        )
    renumber = np.cumsum(keep) - 1
    kept_edges = renumber[edges[keep[edges[:, 0]]]]
    road = RoadNetwork(nodes[keep], kept_edges.reshape(-1, 2))
    scenario = Scenario(
        tuple(nodes[home]),
        frame.to_metres(targets) if len(targets) else np.zeros((0, 2)),
        road,
        name=name,
        crs=frame.crs,
    )
    return MapImport(scenario, tuple(notes))


def scenario_to_geojson(scenario: Scenario) -> dict:
    """A scenario with a ``crs`` as a GeoJSON map (roads, targets, depot),
    which :func:`scenario_from_geojson` reads back."""
    frame = _frame_of(scenario)
    features = []
    if scenario.road is not None:
        lonlat = frame.to_lonlat(scenario.road.nodes)
        for i, j in scenario.road.edges.tolist():
            features.append(
                _feature(
                    "LineString", [lonlat[i], lonlat[j]], {"role": "road"}
                )
            )
    for k, p in enumerate(frame.to_lonlat(scenario.points)):
        features.append(_feature("Point", p, {"role": "target", "id": k}))
    features.append(
        _feature(
            "Point", frame.to_lonlat(scenario.depot)[0], {"role": "depot"}
        )
    )
    return {"type": "FeatureCollection", "features": features}


def _frame_of(scenario: Scenario) -> LocalFrame:
    if not scenario.crs:
        raise InputError(
            'this scenario has no "crs": only scenarios read from a map '
            "(GeoJSON, OpenStreetMap) can be put back on one"
        )
    return LocalFrame(scenario.crs)


def _feature(kind: str, coords, props: dict) -> dict:
    coords = np.asarray(coords, dtype=float)
    return {
        "type": "Feature",
        "geometry": {"type": kind, "coordinates": coords.tolist()},
        "properties": props,
    }


def _vehicles(plan):
    """(id, kind, legs, colour) of every vehicle of a plan or fleet plan."""
    legs = getattr(plan, "legs", None)
    items = (
        [("uav", plan.uav_legs), ("ugv", plan.ugv_legs)]
        if legs is None
        else list(legs.items())
    )
    seen = {"uav": 0, "ugv": 0}
    for vid, timeline in items:
        kind = "uav" if vid.startswith("uav") else "ugv"
        palette = _UAV_COLOURS if kind == "uav" else _UGV_COLOURS
        yield vid, kind, timeline, palette[seen[kind] % len(palette)]
        seen[kind] += 1


def mission_geojson(plan) -> dict:
    """A plan (one UAV or a fleet) as GeoJSON in longitude/latitude
    (module docstring)."""
    frame = _frame_of(plan.scenario)
    features, visits = [], {}
    for vid, kind, legs, colour in _vehicles(plan):
        mode = Mode.FLY if kind == "uav" else Mode.DRIVE
        for k, leg in enumerate(legs):
            for i in leg.visits:
                visits.setdefault(
                    i, (vid, leg.t1 if kind == "uav" else leg.t0)
                )
            if leg.mode != mode or len(leg.path) < 2:
                continue
            props = {
                "vehicle": vid,
                "role": "route",
                "kind": "flight" if kind == "uav" else "drive",
                "leg": k,
                "start_s": leg.t0,
                "end_s": leg.t1,
                "visits": list(leg.visits),
                "stroke": colour,
                "stroke-width": 2 if kind == "uav" else 4,
                "stroke-opacity": 0.9,
            }
            if kind == "uav":
                props["fuel_start_j"] = leg.fuel0
                props["fuel_end_j"] = leg.fuel1
            features.append(
                _feature("LineString", frame.to_lonlat(leg.path), props)
            )
    features += _stop_features(plan, frame)
    lonlat = frame.to_lonlat(plan.scenario.points)
    for i, p in enumerate(lonlat):
        vid, t = visits.get(i, (None, None))
        features.append(
            _feature(
                "Point",
                p,
                {
                    "role": "target",
                    "id": i,
                    "visited_by": vid,
                    "visit_time_s": t,
                    "marker-color": "#555555",
                    "marker-size": "small",
                },
            )
        )
    depot = frame.to_lonlat(plan.scenario.depot)[0]
    features.append(
        _feature(
            "Point",
            depot,
            {
                "role": "depot",
                "marker-color": "#000000",
                "marker-symbol": "warehouse",
                "mission_time_s": plan.metrics.mission_time,
                "total_energy_j": plan.metrics.total_energy,
            },
        )
    )
    return {
        "type": "FeatureCollection",
        "properties": {"method": plan.method, "crs": plan.scenario.crs},
        "features": features,
    }


def _stop_features(plan, frame) -> list[dict]:
    """Each UGV stand where a UAV landed: arrival and departure times."""
    out = []
    for vid, kind, legs, _ in _vehicles(plan):
        if kind != "ugv":
            continue
        for k, leg in enumerate(legs):
            if leg.mode != Mode.WAIT or leg.t1 <= leg.t0:
                continue
            out.append(
                _feature(
                    "Point",
                    frame.to_lonlat(leg.start)[0],
                    {
                        "role": "stop",
                        "vehicle": vid,
                        "leg": k,
                        "arrival_s": leg.t0,
                        "departure_s": leg.t1,
                        "marker-color": "#d62728",
                        "marker-symbol": "fuel",
                    },
                )
            )
    return out
