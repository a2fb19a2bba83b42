"""GeoJSON maps in, missions out: projection, joined streets, the
depot's component, bad input, and plans on the map."""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import assert_valid

from uavugv import UAV, InputError, plan, read_scenario, write_scenario
from uavugv.model.geojson import (
    mission_geojson,
    scenario_from_geojson,
    scenario_to_geojson,
)
from uavugv.model.io import read_map

LON, LAT, STEP = 24.94, 60.17, 0.004  # Helsinki; STEP about 220-440 m


def _line(*coords):
    return {
        "type": "Feature",
        "geometry": {
            "type": "LineString",
            "coordinates": [list(c) for c in coords],
        },
        "properties": {"highway": "residential"},
    }


def _point(lon, lat, **props):
    return {
        "type": "Feature",
        "geometry": {"type": "Point", "coordinates": [lon, lat]},
        "properties": props,
    }


def street_grid(extra=()):
    """A 4 x 4 street grid (each street one LineString through its
    crossings), 9 targets beside the streets, the depot at a corner, and
    ``extra`` features."""
    feats = []
    for i in range(4):
        feats.append(
            _line(*[(LON + i * STEP, LAT + j * STEP / 2) for j in range(4)])
        )
        feats.append(
            _line(*[(LON + j * STEP, LAT + i * STEP / 2) for j in range(4)])
        )
    rng = np.random.default_rng(1)
    for _ in range(9):
        feats.append(
            _point(
                LON + rng.uniform(0, 3 * STEP),
                LAT + rng.uniform(0, 1.5 * STEP),
            )
        )
    feats.append(_point(LON + 0.00002, LAT + 0.00001, role="depot"))
    return {"type": "FeatureCollection", "features": [*feats, *extra]}


def test_a_street_grid_becomes_a_connected_road_network():
    found = scenario_from_geojson(street_grid())
    s = found.scenario
    assert s.crs == "EPSG:32635"
    assert len(s.road.nodes) == 16  # crossings shared by two streets
    assert len(s.road.edges) == 24
    assert s.n_points == 9
    assert np.isfinite(s.road.distances).all()  # one component
    assert found.notes == ("depot moved 1.6 m onto the nearest street",)


def test_streets_apart_from_the_depot_are_left_out_and_reported():
    far = _line((LON + 0.5, LAT), (LON + 0.51, LAT), (LON + 0.52, LAT))
    found = scenario_from_geojson(street_grid([far]))
    assert len(found.scenario.road.nodes) == 16
    assert any(
        "3 road nodes and 2 edges not connected" in n for n in found.notes
    )


def test_ends_within_a_metre_join():
    a = (LON, LAT)
    b = (LON + STEP, LAT)
    b_again = (LON + STEP + 0.000005, LAT)  # about 0.3 m away
    c = (LON + STEP, LAT + STEP)
    data = {
        "type": "FeatureCollection",
        "features": [_line(a, b), _line(b_again, c), _point(*a, role="depot")],
    }
    road = scenario_from_geojson(data).scenario.road
    assert len(road.nodes) == 3 and len(road.edges) == 2


@pytest.mark.parametrize(
    "data, message",
    [
        ({"type": "Feature"}, "must be a GeoJSON FeatureCollection"),
        ([1, 2], "must be a GeoJSON FeatureCollection"),
        (
            {
                "type": "FeatureCollection",
                "features": [_point(LON, LAT, role="depot")],
            },
            "the map has no roads",
        ),
        (
            {
                "type": "FeatureCollection",
                "features": [_line((LON, LAT), (LON + STEP, LAT))],
            },
            'exactly one Point with "role": "depot", found 0',
        ),
        (
            street_grid([_point(LON, LAT, role="depot")]),
            'exactly one Point with "role": "depot", found 2',
        ),
        (street_grid([_point(LON, 95.0)]), "is not a longitude/latitude"),
        (
            {
                "type": "FeatureCollection",
                "features": [
                    _line((LON, LAT), (LON + STEP, LAT)),
                    _point(LON, LAT + 0.01, role="depot"),
                ],
            },
            "the depot is 1114 m from the nearest street",
        ),
        (
            street_grid([_line(("a", "b"), (1, 2))]),
            "coordinates are not numbers",
        ),
    ],
)
def test_bad_maps_are_one_line_errors(data, message):
    with pytest.raises(InputError) as info:
        scenario_from_geojson(data)
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_read_scenario_takes_a_geojson_file(tmp_path):
    path = tmp_path / "area.geojson"
    path.write_text(json.dumps(street_grid()))
    s = read_scenario(path)
    assert s.name == "area" and s.crs == "EPSG:32635"
    assert read_map(path).notes
    # Written back with its crs, as metres or as a map.
    write_scenario(s, tmp_path / "s.json")
    again = read_scenario(tmp_path / "s.json")
    assert again.crs == s.crs
    assert np.allclose(again.points, s.points)
    write_scenario(s, tmp_path / "s.geojson")
    mapped = read_scenario(tmp_path / "s.geojson")
    assert np.abs(mapped.points - s.points).max() < 0.01
    assert len(mapped.road.nodes) == len(s.road.nodes)


@pytest.fixture(scope="module")
def on_the_map():
    s = scenario_from_geojson(street_grid()).scenario
    uav = UAV(capacity=25_000.0)  # about 1.3 km of range: several stops
    return s, uav


@pytest.mark.parametrize("method", ["paper-greedy", "paper-cp", "best"])
def test_a_map_plans_and_its_mission_is_geojson_in_bounds(on_the_map, method):
    s, uav = on_the_map
    p = plan(s, method, uav=uav, time_limit=20, sortie_time_limit=0.5)
    assert_valid(p)
    out = json.loads(json.dumps(p.to_geojson()))  # plain JSON
    assert out["type"] == "FeatureCollection"
    lonlat = []
    kinds = set()
    for f in out["features"]:
        g = f["geometry"]
        kinds.add(f["properties"].get("kind") or f["properties"]["role"])
        coords = np.asarray(g["coordinates"], dtype=float).reshape(-1, 2)
        lonlat.append(coords)
        if g["type"] == "LineString":
            assert f["properties"]["stroke"].startswith("#")
    lonlat = np.vstack(lonlat)
    pad = 1e-6
    assert (
        lonlat[:, 0].min() >= LON - pad
        and lonlat[:, 0].max() <= LON + 3 * STEP + pad
    )
    assert (
        lonlat[:, 1].min() >= LAT - pad
        and lonlat[:, 1].max() <= LAT + 1.5 * STEP + pad
    )
    assert {"drive", "depot", "target"} <= kinds
    targets = [
        f for f in out["features"] if f["properties"]["role"] == "target"
    ]
    assert len(targets) == s.n_points
    assert all(f["properties"]["visited_by"] for f in targets)


def test_a_fleet_mission_names_every_vehicle(on_the_map):
    s, uav = on_the_map
    p = plan(
        s,
        "paper-cp",
        uav=uav,
        uavs=2,
        ugvs=2,
        time_limit=20,
        sortie_time_limit=0.5,
    )
    assert_valid(p)
    vehicles = {
        f["properties"].get("vehicle") for f in mission_geojson(p)["features"]
    }
    moving = {
        v for v, legs in p.legs.items() if any(leg.length > 0 for leg in legs)
    }
    assert moving <= vehicles


def test_a_synthetic_scenario_has_no_map():
    from uavugv import free_scenario

    p = plan(free_scenario("small", 5, seed=1), "paper-greedy")
    with pytest.raises(InputError, match='has no "crs"'):
        p.to_geojson()
    with pytest.raises(InputError, match='has no "crs"'):
        scenario_to_geojson(p.scenario)
