"""Fleets and fleet plans: ids, validation, the uavugv-plan/2 file, and a
one-UAV, one-UGV fleet written exactly as uavugv-plan/1."""

from __future__ import annotations

import json

import pytest
from helpers import assert_valid

from uavugv import UAV, InputError, free_scenario, load_plan, plan
from uavugv.model.fleet import FLEET_FORMAT, Fleet, FleetPlan
from uavugv.model.mission import FORMAT

FAST = {"time_limit": 20.0, "sortie_time_limit": 0.5}


@pytest.fixture(scope="module")
def scenario():
    return free_scenario("small", 10, seed=3)


@pytest.fixture(scope="module")
def two_by_two(scenario):
    return plan(scenario, "paper-cp", uavs=2, ugvs=2, **FAST)


def test_fleet_ids_and_defaults():
    f = Fleet.of(3, 2, chargers=2)
    assert f.uav_ids == ("uav1", "uav2", "uav3")
    assert f.ugv_ids == ("ugv1", "ugv2")
    assert f.chargers == (2, 2)
    assert f.carry == (3, 3)  # every UAV by default
    assert not f.is_single
    assert Fleet.of().is_single


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"uavs": 0}, "--uavs must be at least 1"),
        ({"ugvs": 0}, "--ugvs must be at least 1"),
        ({"chargers": 0}, "--chargers must be at least 1"),
        ({"uavs": 1.5}, "must be a whole number"),
    ],
)
def test_bad_fleets_are_one_line_errors(kwargs, message):
    with pytest.raises(InputError, match=message) as info:
        Fleet.of(**kwargs)
    assert "\n" not in str(info.value)


def test_chargers_need_one_value_per_ugv():
    with pytest.raises(InputError, match="one per UGV"):
        Fleet((UAV(),), Fleet.of(1, 2).ugvs, chargers=(1,))


def test_fleet_plan_is_plan_2_and_round_trips(two_by_two, tmp_path):
    assert isinstance(two_by_two, FleetPlan)
    d = two_by_two.to_dict()
    assert d["format"] == FLEET_FORMAT
    assert [u["id"] for u in d["uavs"]] == ["uav1", "uav2"]
    assert [g["id"] for g in d["ugvs"]] == ["ugv1", "ugv2"]
    assert set(d["legs"]) == {"uav1", "uav2", "ugv1", "ugv2"}
    assert {"chargers", "carry"} <= set(d["ugvs"][0])
    assert set(d["metrics"]["vehicles"]) == set(d["legs"])
    # UAV legs on a vehicle name it; UGV legs never carry the field.
    for vid, legs in d["legs"].items():
        for leg in legs:
            if vid.startswith("ugv") or leg["mode"] == "fly":
                assert "ugv" not in leg
            else:
                assert "ugv" in leg
    path = two_by_two.save(tmp_path / "fleet.json")
    back = load_plan(path)
    assert isinstance(back, FleetPlan)
    assert back.to_dict() == json.loads(path.read_text())
    assert_valid(back)


def test_one_by_one_fleet_writes_plan_1_byte_for_byte(scenario, tmp_path):
    single = plan(scenario, "paper-cp", **FAST)
    as_fleet = FleetPlan.from_plan(single)
    assert as_fleet.to_dict() == single.to_dict()
    assert as_fleet.to_dict()["format"] == FORMAT
    a = single.save(tmp_path / "a.json").read_bytes()
    b = as_fleet.save(tmp_path / "b.json").read_bytes()
    assert a == b
    # A fleet view names the UGV on the UAV's ride and recharge legs.
    on = [leg for leg in as_fleet.legs["uav1"] if leg.mode == "recharge"]
    assert on and all(
        leg.ugv == "ugv1" or leg.start == scenario.depot for leg in on
    )


def test_fleet_metrics_are_sums_and_the_last_vehicle_home(two_by_two):
    m = two_by_two.metrics
    per = two_by_two.vehicle_metrics()
    assert m.mission_time == max(v["end"] for v in per.values())
    uav_e = sum(per[v]["energy"] for v in ("uav1", "uav2"))
    ugv_e = sum(per[v]["energy"] for v in ("ugv1", "ugv2"))
    assert m.uav_energy == pytest.approx(uav_e)
    assert m.total_energy == pytest.approx(uav_e + ugv_e)


def test_a_broken_plan_2_file_is_a_one_line_error(tmp_path, two_by_two):
    d = two_by_two.to_dict()
    del d["legs"]["uav2"]
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    with pytest.raises(InputError, match="not a valid uavugv-plan/2 plan"):
        load_plan(path)
