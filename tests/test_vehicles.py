"""Vehicle defaults are those of MODEL.md."""

import pytest

from uavugv import UAV, UGV, InputError, RechargeModel


def test_uav_defaults_match_model():
    """Power at cruise speed, range and MSC radius are MODEL.md's."""
    uav = UAV()
    assert uav.power == pytest.approx(198.62, abs=0.01)
    assert uav.range == pytest.approx(14_570, abs=5)
    assert uav.coverage_radius == pytest.approx(7_285, abs=3)
    assert uav.recharge.duration(uav.capacity) == pytest.approx(925, abs=1)


def test_ugv_power_matches_model():
    """The UGV draws 2481.37 W at 4.572 m/s."""
    assert UGV().power == pytest.approx(2481.37, abs=0.01)


def test_reserve_shrinks_range():
    """A 20 % reserve leaves 80 % of the range."""
    full, kept = UAV(), UAV(reserve_fraction=0.2)
    assert kept.range == pytest.approx(0.8 * full.range)
    assert kept.reserve == pytest.approx(0.2 * full.capacity)


def test_constant_recharge_model():
    """The constant model takes its time for any non-zero energy."""
    model = RechargeModel("constant")
    assert model.duration(1.0) == 900
    assert model.duration(0.0) == 0


@pytest.mark.parametrize(
    "make",
    [
        lambda: UAV(capacity=0),
        lambda: UAV(speed=-1),
        lambda: UAV(capacity=float("nan")),
        lambda: UAV(reserve_fraction=1.0),
        lambda: UGV(speed=0),
        lambda: RechargeModel("fast"),
    ],
)
def test_bad_parameters_are_refused(make):
    """Non-positive or unknown parameters raise InputError."""
    with pytest.raises(InputError):
        make()
