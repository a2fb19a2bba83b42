"""The verifier catches each kind of broken plan with the right message."""

import copy

import pytest

from uavugv import plan, verify
from uavugv.experiments.generate import free_scenario
from uavugv.verify import RULES, PlanRecord, parse
from uavugv.verify.rules import drives_rule


@pytest.fixture(scope="module")
def good():
    """A verified paper-cp plan of a small scenario, as file contents."""
    p = plan(free_scenario("small", 12, seed=2), "paper-cp", time_limit=20)
    data = p.to_dict()
    assert verify(data).ok
    return data


def first(legs, mode, depot=None):
    """Index of the first leg of ``mode`` after the first, away from depot."""
    return next(
        k
        for k, leg in enumerate(legs)
        if k > 0 and leg["mode"] == mode and leg["path"][0] != depot
    )


def corrupt(data, how):
    d = copy.deepcopy(data)
    uav, ugv = d["uav_legs"], d["ugv_legs"]
    if how == "teleport":
        k = first(uav, "fly")
        uav[k]["path"][0] = [uav[k]["path"][0][0] + 500, 0.0]
    elif how == "below-reserve":
        d["uav"]["reserve"] = 0.9 * d["uav"]["capacity"]
    elif how == "recharge-alone":
        k = first(uav, "recharge", d["depot"])
        for leg in ugv:
            if leg["mode"] == "wait" and leg["t0"] <= uav[k]["t0"] < leg["t1"]:
                leg["mode"] = "drive"
    elif how == "missing-visit":
        for leg in (*uav, *ugv):
            leg["visits"] = [i for i in leg["visits"] if i != 0]
    elif how == "ride-off-path":
        k = first(uav, "ride")
        uav[k]["path"][-1] = [
            uav[k]["path"][-1][0] + 50.0,
            uav[k]["path"][-1][1],
        ]
        uav[k + 1]["path"][0] = uav[k]["path"][-1]
    elif how == "wrong-metrics":
        d["metrics"]["total_energy"] *= 1.01
    elif how == "too-fast":
        k = first(uav, "fly")
        uav[k]["t1"] = uav[k]["t0"] + 0.5 * (uav[k]["t1"] - uav[k]["t0"])
    elif how == "overfull":
        k = first(uav, "recharge")
        uav[k]["fuel1"] = uav[k]["fuel1"] + 1000.0
    return d


@pytest.mark.parametrize(
    ("how", "message"),
    [
        ("teleport", "teleport"),
        ("below-reserve", "below the reserve"),
        ("recharge-alone", "no UGV standing there"),
        ("missing-visit", "never visited: 0"),
        ("ride-off-path", "does not follow the UGV"),
        ("wrong-metrics", "metrics.total_energy"),
        ("too-fast", "not at 10.0584 m/s"),
        ("overfull", "above the capacity"),
    ],
)
def test_corruption_is_caught(good, how, message):
    """Each seeded corruption of a good plan is reported by name."""
    report = verify(corrupt(good, how))
    assert not report.ok
    assert any(message in v for v in report.violations), report.violations


def test_not_a_plan():
    """A file of another format is refused."""
    assert not verify({"format": "something"}).ok


def test_garbage_never_raises(good):
    """Structurally broken plan files give a report, not an exception."""
    import random

    rng = random.Random(0)
    keys = ["uav_legs", "ugv_legs", "road", "uav", "ugv", "points", "depot"]
    junk = [None, "x", 3, [], {}, [[1]], [["a", "b"]], {"nodes": 1}]
    for _ in range(200):
        d = copy.deepcopy(good)
        key = rng.choice(keys)
        if key.endswith("legs") and d[key] and rng.random() < 0.5:
            leg = rng.choice(d[key])
            leg[rng.choice(list(leg))] = rng.choice(junk)
        else:
            d[key] = rng.choice(junk)
        report = verify(d)
        assert isinstance(report.violations, tuple)


#: The rule that must catch each corruption (and, alone, say why).
RULE_OF = {
    "teleport": "timelines_rule",
    "below-reserve": "fuel_rule",
    "recharge-alone": "recharges_rule",
    "missing-visit": "visits_rule",
    "ride-off-path": "rides_rule",
    "wrong-metrics": "metrics_rule",
    "too-fast": "flights_rule",
    "overfull": "fuel_rule",
}


def test_every_rule_passes_a_good_plan(good):
    """Each rule alone finds nothing wrong in a verified plan."""
    record = parse(good)
    assert isinstance(record, PlanRecord)
    for rule in RULES:
        assert rule(record) == [], rule.__name__


@pytest.mark.parametrize("how", sorted(RULE_OF))
def test_each_corruption_is_one_rules_finding(good, how):
    """The rule in charge catches the corruption on its own, and the
    verifier's report holds exactly what the rules say."""
    record = parse(corrupt(good, how))
    by_rule = {rule.__name__: rule(record) for rule in RULES}
    assert by_rule[RULE_OF[how]], (how, by_rule)
    found = [v for rule in RULES for v in by_rule[rule.__name__]]
    assert list(verify(corrupt(good, how)).violations) == found


def test_drives_off_the_road_are_caught():
    """On a road network a drive through a place that is no node, or
    between nodes no edge joins, is named."""
    from uavugv import RoadNetwork, Scenario

    nodes = [[0, 0], [1000, 0], [1000, 1000]]
    road = RoadNetwork(nodes, [[0, 1], [1, 2]])
    s = Scenario((0.0, 0.0), [[1000.0, 1000.0]], road)
    d = plan(s, "ugv-only").to_dict()
    assert verify(d).ok
    shortcut = copy.deepcopy(d)
    shortcut["road"]["edges"] = [[0, 1]]
    assert any(
        "which no edge joins" in v for v in drives_rule(parse(shortcut))
    )
    off = copy.deepcopy(d)
    off["road"]["nodes"][1] = [900.0, 0.0]
    assert any("no road node" in v for v in drives_rule(parse(off)))


def test_unreadable_file_is_named_by_the_parser():
    """parse() says why a file cannot be read instead of raising."""
    assert parse({"format": "uavugv-plan/1"}).startswith("unreadable plan")
    assert "not 'uavugv-plan/1'" in parse([1, 2])
