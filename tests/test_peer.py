"""The paper authors' own three scenarios (read from ../shared)."""

import pytest
from helpers import PEER, assert_valid

from uavugv import plan
from uavugv.model.io import read_scenario


@pytest.mark.parametrize("name", ["small", "medium", "large"])
def test_peer_scenario_paper_cp(name):
    """paper-cp plans each authors' scenario and the plan verifies."""
    path = PEER / f"{name}.json"
    if not path.exists():
        pytest.skip(
            f"{path} is absent: set UAVUGV_PEER_SCENARIOS to the folder of "
            "the authors' scenarios"
        )
    s = read_scenario(path)
    p = plan(s, "paper-cp", time_limit=60)
    assert_valid(p)
