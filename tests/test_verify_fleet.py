"""The verifier on uavugv-plan/2: good fleet plans pass, and each seeded
corruption is caught with the message of the rule in charge."""

from __future__ import annotations

import copy

import pytest

from uavugv import free_scenario, plan, verify
from uavugv.verify.fleet_rules import most_at_once

FAST = {"time_limit": 20.0, "sortie_time_limit": 0.5}


@pytest.fixture(scope="module")
def scenario():
    return free_scenario("small", 12, seed=5)


@pytest.fixture(scope="module")
def squad(scenario):
    """Three UAVs on one UGV with two chargers (paper-cp as a squad)."""
    return plan(scenario, "paper-cp", uavs=3, chargers=2, **FAST).to_dict()


@pytest.fixture(scope="module")
def teams(scenario):
    """Two UAVs and two UGVs: two teams."""
    return plan(scenario, "paper-cp", uavs=2, ugvs=2, **FAST).to_dict()


def _spans(d, mode, ugv="ugv1"):
    return [
        (leg["t0"], leg["t1"])
        for vid, legs in d["legs"].items()
        if vid.startswith("uav")
        for leg in legs
        if leg["mode"] == mode and leg.get("ugv") == ugv
    ]


def test_good_fleet_plans_pass(squad, teams):
    for d in (squad, teams):
        report = verify(d)
        assert report.ok, str(report)
        assert report.metrics.mission_time == pytest.approx(
            d["metrics"]["mission_time"]
        )


def test_two_uavs_charging_on_a_one_charger_ugv(squad):
    # The squad used both chargers at once somewhere; with one it may not.
    most, _, _ = most_at_once(_spans(squad, "recharge"))
    assert most == 2
    bad = copy.deepcopy(squad)
    bad["ugvs"][0]["chargers"] = 1
    report = verify(bad)
    assert not report.ok
    assert any(
        "ugv1: 2 UAVs recharge on it at once" in v and "1 charger" in v
        for v in report.violations
    ), report.violations


def test_more_riders_than_the_ugv_carries(squad):
    most, _, _ = most_at_once(_spans(squad, "ride"))
    assert most >= 2
    bad = copy.deepcopy(squad)
    bad["ugvs"][0]["carry"] = 1
    report = verify(bad)
    assert any(
        f"ugv1: {most} UAVs ride on it at once" in v for v in report.violations
    ), report.violations


def test_a_ride_on_the_wrong_ugv(teams):
    bad = copy.deepcopy(teams)
    for vid in ("uav1", "uav2"):
        rides = [
            k
            for k, leg in enumerate(bad["legs"][vid])
            if leg["mode"] == "ride"
        ]
        if rides:
            leg = bad["legs"][vid][rides[0]]
            leg["ugv"] = "ugv2" if leg["ugv"] == "ugv1" else "ugv1"
            where = f"legs.{vid}[{rides[0]}]"
            break
    else:
        pytest.fail("no ride in the two-team plan")
    report = verify(bad)
    assert any(
        v.startswith(where) and "does not follow the UGV" in v
        for v in report.violations
    ), report.violations


def test_a_point_visited_by_nobody(teams):
    bad = copy.deepcopy(teams)
    gone = None
    for legs in bad["legs"].values():
        for leg in legs:
            if leg["visits"]:
                gone = leg["visits"].pop(0)
                break
        if gone is not None:
            break
    report = verify(bad)
    assert any(
        v.startswith("points never visited") and str(gone) in v
        for v in report.violations
    ), report.violations


@pytest.mark.parametrize(
    "value, message",
    [
        ("ugv9", "names UGV 'ugv9', not in the fleet"),
        (None, "names no UGV"),
    ],
)
def test_a_recharge_must_name_a_ugv_of_the_fleet(squad, value, message):
    bad = copy.deepcopy(squad)
    depot = bad["depot"]
    k = next(
        k
        for k, leg in enumerate(bad["legs"]["uav1"])
        if leg["mode"] == "recharge" and leg["path"][0] != depot
    )
    bad["legs"]["uav1"][k]["ugv"] = value
    report = verify(bad)
    assert any(
        v.startswith(f"legs.uav1[{k}]") and message in v
        for v in report.violations
    ), report.violations


def test_a_ride_naming_no_ugv(squad):
    bad = copy.deepcopy(squad)
    k = next(
        k for k, leg in enumerate(bad["legs"]["uav2"]) if leg["mode"] == "ride"
    )
    bad["legs"]["uav2"][k]["ugv"] = None
    report = verify(bad)
    assert f'legs.uav2[{k}]: a ride must name its UGV ("ugv")' in (
        report.violations
    )


def test_wrong_fleet_metrics(teams):
    bad = copy.deepcopy(teams)
    bad["metrics"]["total_energy"] *= 0.9
    report = verify(bad)
    assert any(v.startswith("metrics.total_energy") for v in report.violations)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d: d["legs"].pop("uav2"), "no legs for uav2"),
        (lambda d: d["uavs"].append(dict(d["uavs"][0])), "ids repeat"),
        (lambda d: d.pop("ugvs"), "unreadable plan"),
    ],
)
def test_unreadable_fleet_plans(teams, change, message):
    bad = copy.deepcopy(teams)
    change(bad)
    report = verify(bad)
    assert not report.ok and message in report.violations[0]


def testmost_at_once_counts_overlaps_not_touching_ends():
    assert most_at_once([(0, 10), (10, 20)])[0] == 1
    assert most_at_once([(0, 10), (5, 20), (6, 7)])[0] == 3
    assert most_at_once([(0, 0), (0, 0)])[0] == 0
