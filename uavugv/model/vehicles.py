"""The two vehicles and the UAV's recharge model, in SI units.

Defaults are those of the model reference (docs/model.md): the paper's
power curves (Eq. 1 and 2) and the speeds and battery of the authors'
reference code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Literal

from ..errors import InputError

#: The paper's UAV power curve, Eq. 1: P(v) = a v^3 + b v^2 + c v + d (W).
UAV_POWER_COEFFICIENTS = (0.0461, -0.5834, -1.8761, 229.6)
#: The paper's UGV power curve, Eq. 2: P(v) = a v + b (W).
UGV_POWER_COEFFICIENTS = (464.8, 356.3)


def _check_positive(name: str, value: float, hint: str) -> None:
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{name} must be a finite number, got {value!r}")
    if value <= 0:
        raise InputError(f"{name} must be positive, got {value:g}: {hint}")


def _polynomial(coefficients: tuple[float, ...], x: float) -> float:
    value = 0.0
    for c in coefficients:
        value = value * x + c
    return value


@dataclass(frozen=True)
class RechargeModel:
    """How long the UAV takes to recharge on the UGV.

    Parameters
    ----------
    model
        ``"rate"`` (default): the time is the energy put back divided by
        ``power``. ``"constant"``: every recharge takes ``time`` seconds and
        fills the battery.
    power
        Charging power of the rate model, W. Default 311 W (a full charge of
        the default battery takes 925 s).
    time
        Duration of one recharge under the constant model, s. Default 900 s.
    """

    model: Literal["rate", "constant"] = "rate"
    power: float = 311.0
    time: float = 900.0

    def __post_init__(self) -> None:
        if self.model not in ("rate", "constant"):
            raise InputError(
                f"unknown recharge model {self.model!r}: use 'rate' or "
                "'constant'"
            )
        _check_positive("recharge power", self.power, "use e.g. 311 W")
        _check_positive("recharge time", self.time, "use e.g. 900 s")

    def duration(self, energy: float) -> float:
        """Seconds needed to put ``energy`` joules back (0 J takes 0 s)."""
        if energy <= 0:
            return 0.0
        if self.model == "rate":
            return energy / self.power
        return self.time

    def to_dict(self) -> dict:
        if self.model == "rate":
            return {"model": "rate", "power": self.power}
        return {"model": "constant", "time": self.time}


@dataclass(frozen=True)
class UAV:
    """The fuel-limited aerial vehicle.

    Parameters
    ----------
    speed
        Cruise speed, m/s. Default 10.0584 m/s (33 ft/s).
    capacity
        Battery capacity, J. Default 287.7 kJ.
    reserve_fraction
        Fraction of ``capacity`` never to be used. Default 0.
    recharge
        The recharge model. Default: 311 W rate model.
    power_coefficients
        Coefficients of the cubic power curve P(v), W. Default: paper Eq. 1.
    """

    speed: float = 10.0584
    capacity: float = 287_700.0
    reserve_fraction: float = 0.0
    recharge: RechargeModel = field(default_factory=RechargeModel)
    power_coefficients: tuple[float, ...] = UAV_POWER_COEFFICIENTS

    def __post_init__(self) -> None:
        _check_positive("UAV speed", self.speed, "use e.g. 10.0584 m/s")
        _check_positive(
            "UAV capacity", self.capacity, "use e.g. 287700 J (287.7 kJ)"
        )
        r = self.reserve_fraction
        if not isinstance(r, (int, float)) or not 0 <= r < 1:
            raise InputError(
                f"UAV reserve fraction must be in [0, 1), got {r!r}"
            )
        if not self.power > 0:
            raise InputError(
                f"the UAV power curve gives {self.power:g} W at "
                f"{self.speed:g} m/s: choose a speed where it is positive"
            )

    @property
    def power(self) -> float:
        """Power drawn in flight at ``speed``, W."""
        return _polynomial(self.power_coefficients, self.speed)

    @property
    def reserve(self) -> float:
        """Energy never to be used, J."""
        return self.reserve_fraction * self.capacity

    @property
    def usable_energy(self) -> float:
        """Energy available for flight on a full battery, J."""
        return self.capacity - self.reserve

    @property
    def endurance(self) -> float:
        """Flight time on a full battery, s."""
        return self.usable_energy / self.power

    @property
    def range(self) -> float:
        """Flight distance on a full battery, m (14.57 km by default)."""
        return self.endurance * self.speed

    @property
    def coverage_radius(self) -> float:
        """MSC coverage radius: half the range, m (paper Alg. 1).

        A point within this distance of a stop can be reached from the stop
        and flown back from on one charge.
        """
        return 0.5 * self.range

    def replace(self, **changes) -> UAV:
        """A copy with some fields changed."""
        return replace(self, **changes)

    def to_dict(self) -> dict:
        return {
            "speed": self.speed,
            "power": self.power,
            "capacity": self.capacity,
            "reserve": self.reserve,
            "recharge": self.recharge.to_dict(),
        }


@dataclass(frozen=True)
class UGV:
    """The slow ground vehicle with unlimited fuel.

    Parameters
    ----------
    speed
        Driving speed, m/s. Default 4.572 m/s (15 ft/s).
    power_coefficients
        Coefficients of the linear power curve P(v), W. Default: paper Eq. 2.
    idle_power
        Power drawn while standing still (waiting, recharging the UAV), W.
        Default 0 W, which matches the paper's UGV-only energies.
    """

    speed: float = 4.572
    power_coefficients: tuple[float, ...] = UGV_POWER_COEFFICIENTS
    idle_power: float = 0.0

    def __post_init__(self) -> None:
        _check_positive("UGV speed", self.speed, "use e.g. 4.572 m/s")
        if not (math.isfinite(self.idle_power) and self.idle_power >= 0):
            raise InputError(
                f"UGV idle power must be >= 0 W, got {self.idle_power!r}"
            )
        if not self.power > 0:
            raise InputError(
                f"the UGV power curve gives {self.power:g} W at "
                f"{self.speed:g} m/s: choose a speed where it is positive"
            )

    @property
    def power(self) -> float:
        """Power drawn while driving at ``speed``, W."""
        return _polynomial(self.power_coefficients, self.speed)

    def replace(self, **changes) -> UGV:
        """A copy with some fields changed."""
        return replace(self, **changes)

    def to_dict(self) -> dict:
        return {
            "speed": self.speed,
            "power": self.power,
            "idle_power": self.idle_power,
        }
