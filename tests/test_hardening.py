"""Hardening: wrong types, atomic files, determinism, tiny budgets."""

import json

import numpy as np
import pytest
from helpers import SHORT_SEARCH, UNBOUND, assert_valid, without_timings

from uavugv import InputError, Scenario, plan
from uavugv.cli import main
from uavugv.experiments.generate import free_scenario
from uavugv.model.io import read_scenario


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ({"depot": [0, 0], "targets": "many"}, "targets"),
        ({"depot": [0, 0], "targets": [[1, "a"]]}, "numbers"),
        ({"depot": [0, 0], "targets": [[1, 2, 3]]}, r"\[x, y\]"),
        ({"depot": [0], "targets": []}, "depot"),
        (
            {
                "depot": [0, 0],
                "targets": [],
                "road_nodes": [[0, 0]],
                "road_edges": [[0, 0.5]],
            },
            "integer",
        ),
        (
            {"depot": [0, 0], "targets": [], "road_edges": [[0, 1]]},
            "no road_nodes",
        ),
        ({"depot": [0, 0], "targets": [], "units": 5}, "units"),
    ],
)
def test_wrong_types_are_one_line_errors(tmp_path, content, message):
    """Wrong types in a scenario file raise a one-line InputError."""
    path = tmp_path / "s.json"
    path.write_text(json.dumps(content))
    with pytest.raises(InputError, match=message) as info:
        read_scenario(path)
    assert "\n" not in str(info.value)


def test_best_is_deterministic():
    """The same scenario and parameters give the same best plan."""
    s = free_scenario("small", 15, seed=9)
    options = {**UNBOUND, **SHORT_SEARCH}
    a = without_timings(plan(s, "best", **options).to_dict())
    b = without_timings(plan(s, "best", **options).to_dict())
    assert a == b


def test_cli_plan_files_are_identical(tmp_path):
    """Two CLI runs with the same seed write the same legs and metrics."""
    files = []
    for k in range(2):
        out = tmp_path / f"p{k}.json"
        assert (
            main(
                [
                    "plan",
                    "small",
                    "--seed",
                    "4",
                    "--method",
                    "paper-greedy",
                    "--out",
                    str(out),
                ]
            )
            == 0
        )
        files.append(without_timings(json.loads(out.read_text())))
    assert files[0] == files[1]


def test_tiny_budget_still_gives_a_valid_plan():
    """With a 1 s budget every method still returns a verified plan."""
    s = free_scenario("medium", seed=2)
    for method in ("paper-cp", "best"):
        p = plan(s, method, time_limit=1.0)
        assert_valid(p)


def test_time_limit_must_be_positive():
    """A non-positive time limit is refused, in the API and the CLI."""
    s = Scenario((0.0, 0.0), np.array([[1.0, 1.0]]))
    with pytest.raises(InputError, match="time limit"):
        plan(s, "best", time_limit=-1)
    with pytest.raises(SystemExit) as info:
        main(["plan", "small", "--time-limit", "0"])
    assert info.value.code == 2
