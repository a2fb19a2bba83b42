"""The committed benchmark suites are what the seeded generator writes."""

import json
from pathlib import Path

import pytest

from uavugv.experiments.suites import SCALES, make_scenario, scenario_name
from uavugv.model.io import scenario_to_dict

DATA = Path(__file__).resolve().parents[1] / "data" / "scenarios"


@pytest.mark.parametrize("suite", ["free", "road", "grid"])
@pytest.mark.parametrize("scale", SCALES)
def test_committed_files_match_the_generator(suite, scale):
    """Each of the 10 files per scale equals a fresh generation."""
    for index in range(1, 11):
        path = DATA / suite / f"{scenario_name(scale, index)}.json"
        fresh = json.loads(
            json.dumps(scenario_to_dict(make_scenario(suite, scale, index)))
        )
        assert json.loads(path.read_text()) == fresh, path


def test_road_suite_mixes_types():
    """Odd road scenarios are type A (points on the road), even type B."""
    a = make_scenario("road", "small", 1)
    b = make_scenario("road", "small", 2)
    assert (a.point_nodes >= 0).all()
    assert (b.point_nodes < 0).any()


def test_grid_suite_points_are_off_the_streets():
    """Grid points lie 100 m to 1.5 km off the streets (none on them),
    on the map of the free suite (the same scale factor)."""
    from uavugv import UAV
    from uavugv.model.scenario import map_side
    from uavugv.solvers.bounds import distance_to_road as to_street

    for scale, n, factor in (("small", 30, 1.5), ("medium", 60, 3.0)):
        s = make_scenario("grid", scale, 3)
        assert s.n_points == n and (s.point_nodes < 0).all()
        d = to_street(s.points, s.road)
        assert d.min() >= 100.0 and d.max() <= 1500.0 + 1e-6
        side = map_side(factor, UAV().coverage_radius)
        assert s.extent == pytest.approx(side)
