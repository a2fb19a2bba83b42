"""Planner options: grouped defaults, overrides, TOML files, errors."""

import pytest

from uavugv import (
    CoverOptions,
    InputError,
    LeapfrogOptions,
    PlannerOptions,
    free_scenario,
    plan,
)
from uavugv.cli import main

TOML = """
time_limit = 45
allow_ride = false

[cover]
max_sets = 1

[leapfrog]
max_evals = 50
"""


def test_defaults_are_grouped():
    """Every step's parameters sit in its group, with documented values."""
    o = PlannerOptions()
    assert (o.time_limit, o.allow_ride) == (120.0, True)
    assert (o.cover.time_limit, o.cover.max_sets) == (60.0, 10)
    assert o.cover.work_limit == 20.0
    assert (o.tour.time_limit, o.tour.solution_limit) == (10.0, 300)
    assert (o.sortie.time_limit, o.sortie.solution_limit) == (2.0, 200)
    assert o.leapfrog == LeapfrogOptions(12, 500, 8, 0.95)
    # One search from each seed (up to six), as every plan was made.
    assert (o.rendezvous.restarts, o.rendezvous.every_start) == (1, False)
    # The granular local search, on tours of 40 points or more.
    assert (o.rendezvous.granularity, o.rendezvous.granular_from) == (0.75, 40)


def test_overrides_by_group_and_field():
    """``sortie_time_limit=0.5`` changes one field of one group."""
    o = PlannerOptions().with_overrides(
        time_limit=5, sortie_time_limit=0.5, cover=CoverOptions(max_sets=2)
    )
    assert o.time_limit == 5 and o.sortie.time_limit == 0.5
    assert o.sortie.solution_limit == 200 and o.cover.max_sets == 2
    with pytest.raises(InputError, match="unknown planner option 'colour'"):
        PlannerOptions().with_overrides(colour="red")
    with pytest.raises(InputError, match="must be positive"):
        PlannerOptions().with_overrides(tour_time_limit=0)


def test_toml_file(tmp_path):
    """A TOML file sets what it names; the rest keeps its default."""
    path = tmp_path / "planner.toml"
    path.write_text(TOML)
    o = PlannerOptions.from_file(path)
    assert o.time_limit == 45 and o.allow_ride is False
    assert o.cover.max_sets == 1 and o.cover.time_limit == 60.0
    assert o.leapfrog.max_evals == 50 and o.leapfrog.neighbours == 8
    assert PlannerOptions.from_dict(o.to_dict()) == o
    assert o.workers == 1  # the Python API plans a fleet's teams in turn
    on_cores = PlannerOptions.from_file(path, base=PlannerOptions(workers=0))
    assert on_cores.workers == 0 and on_cores.cover.max_sets == 1


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("time_limit = ", "not valid TOML"),
        ("colour = 1", "unknown option 'colour'"),
        ("[cover]\nmax_set = 2", r"unknown option 'max_set' in \[cover\]"),
        ("[tour]\nsolution_limit = 0.5", "whole number"),
        ("cover = 3", r"\[cover\] must be a table"),
        ("allow_ride = 'yes'", "true or false"),
        ("workers = -1", "whole number >= 0"),
        ("[rendezvous]\nrestarts = 0", "rendezvous restarts must be a whole"),
        ("[rendezvous]\nevery_start = 1", "every_start must be true or false"),
        ("[rendezvous]\ngranularity = -1", "granularity must be a number"),
        ("[rendezvous]\ngranular_from = -2", "granular from must be a whole"),
    ],
)
def test_bad_toml_is_one_line(tmp_path, text, message):
    """Bad files name what is wrong, in one line."""
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as err:
        PlannerOptions.from_file(path)
    assert "\n" not in str(err.value)


def test_config_steers_the_plan(tmp_path, capsys):
    """``--config`` with one stop set: paper-cp plans only that one; a
    flag given on the command line overrides the file."""
    path = tmp_path / "planner.toml"
    path.write_text("[cover]\nmax_sets = 1\n")
    out = tmp_path / "p.json"
    args = ["plan", "small", "--method", "paper-cp", "--config", str(path)]
    assert main([*args, "--out", str(out)]) == 0
    from uavugv import load_plan

    assert len(load_plan(out).info.details.stop_sets_evaluated) == 1
    s = free_scenario("small", seed=0)
    again = plan(s, "paper-cp", options=PlannerOptions.from_file(path))
    assert again.mission_time == pytest.approx(load_plan(out).mission_time)
    assert main(["plan", "small", "--config", str(tmp_path / "no")]) == 2
    assert "no such file" in capsys.readouterr().err
