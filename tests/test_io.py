"""Scenario files: the exchange format, round trips, one-line errors."""

import json

import numpy as np
import pytest

from uavugv import InputError
from uavugv.model.io import read_scenario, write_scenario


def write(tmp_path, data, name="s.json"):
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data))
    return path


def test_exchange_format_in_miles(tmp_path):
    """Miles are converted to metres; the road is read."""
    path = write(
        tmp_path,
        {
            "units": "mile (1 mile = 1609.344 m)",
            "depot": [0, 0],
            "targets": [[1, 0], [0, 2]],
            "road_nodes": [[0, 0], [1, 0]],
            "road_edges": [[0, 1]],
            "extra": "ignored",
        },
    )
    s = read_scenario(path)
    assert s.points[0, 0] == pytest.approx(1609.344)
    assert s.road is not None and len(s.road.edges) == 1
    assert s.point_nodes.tolist() == [1, -1]


def test_round_trip(tmp_path, line_road):
    """A written scenario reads back the same."""
    path = write_scenario(line_road, tmp_path / "road.json")
    back = read_scenario(path)
    np.testing.assert_allclose(back.points, line_road.points)
    np.testing.assert_array_equal(back.road.edges, line_road.road.edges)
    assert back.depot == line_road.depot


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("", "empty"),
        ('{"units": "m", "depot": [0, 0], "targ', "truncated"),
        ('{"depot": [0, 0], "targets": [[NaN, 1]]}', "not a number"),
        ('{"depot": [0, 0], "targets": [[1e999, 1]]}', "not finite"),
        (
            '{"units": "furlong", "depot": [0, 0], "targets": []}',
            "unknown units",
        ),
        (
            '{"depot": [0, 0], "targets": [[1, 1]], "road_nodes": [[0, 0]],'
            ' "road_edges": [[0, 5]]}',
            "names node 5",
        ),
        (
            '{"depot": [50, 50], "targets": [[1, 1]], "road_nodes": [[0, 0],'
            ' [1, 0]], "road_edges": [[0, 1]]}',
            "off the road",
        ),
        ('{"depot": [0, 0]}', "no 'targets'"),
        ('{"depot": "here", "targets": []}', "depot"),
        ("[1, 2]", "JSON object"),
    ],
)
def test_bad_files_give_one_line_errors(tmp_path, content, message):
    """Each malformed file raises an InputError naming the problem."""
    with pytest.raises(InputError, match=message) as info:
        read_scenario(write(tmp_path, content))
    assert "\n" not in str(info.value)


def test_missing_file(tmp_path):
    """A missing file is named."""
    with pytest.raises(InputError, match="no such file"):
        read_scenario(tmp_path / "nope.json")
