"""Plans stay the same: each method, both recharge models, free and road
scenarios, planned now and compared with the committed reference files.

The references were written by the flat layout before the restructuring
into subpackages; a change that alters any plan (a leg, a time, a visit,
what the plan records) fails here. Wall times are left out of the
comparison. Regenerate, only on purpose, with
``python tests/test_reference_plans.py``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest
from helpers import UNBOUND, differences, without_timings

import uavugv
from uavugv import UAV, InfeasibleError, RechargeModel, read_scenario

HERE = Path(__file__).parent / "reference"
SCENARIOS = ("free", "roadA", "roadB")
RECHARGES = ("rate", "constant")


def _plan(scenario_name: str, recharge: str, method: str):
    scenario = read_scenario(HERE / f"scenario-{scenario_name}.json")
    uav = UAV(recharge=RechargeModel(recharge))
    # Limits that never bind: the references hold what the counted
    # budgets give, on any machine.
    return uavugv.plan(scenario, method, uav=uav, **UNBOUND)


CASES = [
    (s, r, m) for s in SCENARIOS for r in RECHARGES for m in uavugv.METHODS
]


@pytest.mark.parametrize(("scenario", "recharge", "method"), CASES)
def test_plan_equals_reference(scenario, recharge, method):
    """The plan file equals the committed reference (timings aside), or
    the refusal is the same."""
    stem = f"plan-{scenario}-{recharge}-{method}"
    refused = HERE / f"{stem}.refused"
    if refused.exists():
        with pytest.raises(InfeasibleError) as err:
            _plan(scenario, recharge, method)
        assert str(err.value) == refused.read_text().strip()
        return
    plan = _plan(scenario, recharge, method)
    assert uavugv.verify(plan).ok
    mine = without_timings(json.loads(json.dumps(plan.to_dict())))
    stored = json.loads((HERE / f"{stem}.json").read_text())
    reference = without_timings(stored)
    diff = differences(mine, reference)
    assert not diff, "\n".join(diff[:20])


def _regenerate() -> None:  # pragma: no cover - run by hand only
    for scenario, recharge, method in CASES:
        stem = f"plan-{scenario}-{recharge}-{method}"
        try:
            _plan(scenario, recharge, method).save(HERE / f"{stem}.json")
        except InfeasibleError as exc:
            (HERE / f"{stem}.refused").write_text(f"{exc}\n")
        print(stem)


if __name__ == "__main__":
    sys.exit(_regenerate())
