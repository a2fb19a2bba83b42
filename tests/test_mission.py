"""Plans and their file: round trips, replace, the format check."""

import json

import pytest

from uavugv import InputError, Plan, load_plan


def test_plan_file_round_trip(tmp_path, four_points):
    """A saved plan loads back with the same legs and metrics."""
    from uavugv import plan

    p = plan(four_points, "paper-greedy")
    back = load_plan(p.save(tmp_path / "p.json"))
    assert back.uav_legs == p.uav_legs and back.ugv_legs == p.ugv_legs
    assert back.mission_time == pytest.approx(p.mission_time)
    assert back.total_energy == pytest.approx(p.total_energy)


def test_replace_keeps_the_rest(four_points):
    """Plan.replace changes one field and recomputes the metrics."""
    from uavugv import plan

    p = plan(four_points, "ugv-only")
    q = p.replace(method="renamed")
    assert q.method == "renamed" and p.method == "ugv-only"
    assert q.uav_legs == p.uav_legs and q.metrics == p.metrics


def test_wrong_format_is_refused(tmp_path):
    """A file of another format is a one-line InputError."""
    path = tmp_path / "x.json"
    path.write_text(json.dumps({"format": "something/9"}))
    with pytest.raises(
        InputError, match="not a uavugv-plan/1 or uavugv-plan/2 file"
    ):
        load_plan(path)
    with pytest.raises(InputError, match="not a valid"):
        Plan.from_dict({"format": "uavugv-plan/1", "depot": [0, 0]})
