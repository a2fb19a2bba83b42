"""The verifier catches each kind of broken plan with the right message."""

import copy

import pytest

from uavugv import plan, verify
from uavugv.experiments.generate import free_scenario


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
