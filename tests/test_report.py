"""Benchmark tables: improvements over ugv-only, the paper's layout."""

import pytest

from uavugv.experiments.report import (
    best_table,
    compute_table,
    fleet_scenario_table,
    headline,
    improvements,
    paper_tables,
)


def _row(scenario, method, time, energy, feasible=True):
    return {
        "suite": "free",
        "scale": "small",
        "scenario": scenario,
        "method": method,
        "recharge": "rate",
        "mission_time_min": time,
        "energy_mj": energy,
        "compute_s": 1.0,
        "gap": 0.5,
        "feasible": feasible,
    }


ROWS = [
    _row("a", "ugv-only", 100.0, 10.0),
    _row("a", "paper-cp", 150.0, 5.0),
    _row("a", "best", 80.0, 8.0),
    _row("b", "ugv-only", 200.0, 20.0),
    _row("b", "paper-cp", 100.0, 10.0),
    _row("b", "best", 100.0, 10.0),
]


def test_improvements_are_over_ugv_only():
    """100 * (1 - method / ugv-only), per scenario."""
    imp = improvements(ROWS, "mission_time_min")
    assert imp[("free", "small", "a", "rate", "paper-cp")] == pytest.approx(
        -50.0
    )
    assert imp[("free", "small", "b", "rate", "best")] == pytest.approx(50.0)
    assert not any(k[-1] == "ugv-only" for k in imp)


def test_tables_name_every_scenario_and_the_mean():
    """The paper's tables hold each scenario and a mean row; the headline
    holds the mean improvement (0 % for paper-cp's time here)."""
    text = paper_tables(ROWS)
    assert "| small | a |" in text and "**mean**" in text
    assert "0.0" in headline(ROWS)
    assert "small" in best_table(ROWS)
    assert "small" in compute_table(ROWS)


def test_the_fleet_scenario_table_shows_each_fleet_and_its_mean():
    """One column per fleet, one UAV first; a scenario a fleet found no
    plan for says so, one it did not plan shows ``-``, and the mean is
    over the scenarios every fleet planned."""
    rows = [
        {**_row("a", "best", 100.0, 1.0), "fleet": "1x1c1"},
        {**_row("a", "best", 80.0, 1.0), "fleet": "2x1c2"},
        {**_row("b", "best", 200.0, 1.0), "fleet": "1x1c1"},
        {**_row("b", "best", 150.0, 1.0), "fleet": "2x1c2"},
        {**_row("c", "best", 300.0, 1.0), "fleet": "1x1c1"},
        {**_row("c", "best", 0.0, 1.0, feasible=False), "fleet": "2x1c2"},
        {**_row("d", "best", 50.0, 1.0), "fleet": "2x1c2"},
    ]
    text = fleet_scenario_table(rows)
    assert "| scenario | 1x1c1 | 2x1c2 |" in text
    assert "| free | small | best | a | 100.0 | 80.0 |" in text
    assert "| free | small | best | c | 300.0 | infeasible |" in text
    assert "| free | small | best | d | - | 50.0 |" in text
    assert "| free | small | best | **mean** (2) | 150.0 | 115.0 |" in text
