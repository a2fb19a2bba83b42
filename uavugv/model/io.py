"""Reading and writing scenario files.

One reader for both forms (docs/model.md, "Scenario files"):
``{"units": "m" | "mile", "depot": [x, y], "targets": [[x, y], ...],
"road_nodes": [...], "road_edges": [[i, j], ...]}``; the road fields are
optional and other fields are ignored. The project's own files are the same
form in metres, with ``"format": "uavugv-scenario/1"`` and a ``"name"``.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..errors import InputError
from .files import read_json, write_json
from .geojson import scenario_from_geojson, scenario_to_geojson
from .scenario import RoadNetwork, Scenario

SCENARIO_FORMAT = "uavugv-scenario/1"
UNITS = {"m": 1.0, "mile": 1609.344, "miles": 1609.344}


def _unit_factor(units) -> float:
    if units is None:
        return 1.0
    if not isinstance(units, str):
        raise InputError(f"units must be 'm' or 'mile', got {units!r}")
    # The peer files say "mile (1 mile = 1609.344 m)": the unit is the
    # first word, the rest a comment.
    word = re.split(r"[\s(]", units.strip().lower(), maxsplit=1)[0]
    if word not in UNITS:
        raise InputError(f"unknown units {units!r}: use 'm' or 'mile'")
    return UNITS[word]


def scenario_from_dict(data: dict, name: str = "") -> Scenario:
    """A scenario from the exchange form (see the module docstring)."""
    factor = _unit_factor(data.get("units"))
    for key in ("depot", "targets"):
        if key not in data:
            raise InputError(f"the scenario has no {key!r} field")

    def scaled(key, value):
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise InputError(
                f"{key} must hold numbers, got {str(value)[:60]}"
            ) from None
        return arr * factor

    depot = scaled("depot", data["depot"])
    if depot.shape != (2,):
        raise InputError(f"depot must be [x, y], got {data['depot']!r}")
    targets = scaled("targets", data["targets"])
    if targets.size and (targets.ndim != 2 or targets.shape[1] != 2):
        raise InputError("targets must be a list of [x, y] pairs")
    road = None
    nodes = data.get("road_nodes") or []
    edges = data.get("road_edges") or []
    if len(nodes):
        road = RoadNetwork(scaled("road_nodes", nodes), edges)
    elif len(edges):
        raise InputError("road_edges given but no road_nodes")
    crs = data.get("crs")
    if crs is not None and not isinstance(crs, str):
        raise InputError(
            f"crs must be a string like 'EPSG:32635', got {crs!r}"
        )
    return Scenario(
        tuple(depot),
        targets,
        road,
        name=str(data.get("name") or name),
        crs=crs,
    )


def scenario_to_dict(scenario: Scenario) -> dict:
    """The project's scenario file form (metres)."""
    out = {
        "format": SCENARIO_FORMAT,
        "name": scenario.name,
        "units": "m",
        "depot": list(scenario.depot),
        "targets": scenario.points.tolist(),
    }
    if scenario.road is not None:
        out["road_nodes"] = scenario.road.nodes.tolist()
        out["road_edges"] = scenario.road.edges.tolist()
    if scenario.crs:
        out["crs"] = scenario.crs
    return out


def read_scenario(path) -> Scenario:
    """Read a scenario file: the project's or the exchange format, or a
    GeoJSON map (``.geojson``, :mod:`uavugv.model.geojson`; what the
    reading leaves out is in :func:`read_map`'s notes)."""
    path = Path(path)
    if path.suffix.lower() == ".geojson":
        return read_map(path).scenario
    data = read_json(path)
    try:
        return scenario_from_dict(data, name=path.stem)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None


def read_map(path):
    """A GeoJSON map and the notes of its reading
    (:class:`~uavugv.model.geojson.MapImport`)."""
    path = Path(path)
    data = read_json(path)
    try:
        return scenario_from_geojson(data, name=path.stem)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None


def write_scenario(scenario: Scenario, path) -> Path:
    """Write a scenario file atomically (``.geojson``: as a map, for a
    scenario with a ``crs``)."""
    if Path(path).suffix.lower() == ".geojson":
        return write_json(path, scenario_to_geojson(scenario))
    return write_json(path, scenario_to_dict(scenario))
