"""Benchmark tables: improvements over ugv-only, the paper's layout."""

import pytest

from uavugv.experiments.report import (
    best_table,
    compute_table,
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
