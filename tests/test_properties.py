"""Property-based tests: random scenarios, every method, plan files."""

import json

import numpy as np
from helpers import assert_valid
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavugv import InfeasibleError, Plan, RoadNetwork, Scenario, plan

coordinate = st.floats(0, 20_000, allow_nan=False, allow_infinity=False)
point = st.tuples(coordinate, coordinate)
SETTINGS = settings(
    max_examples=12,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    derandomize=True,
)
# Small deterministic budgets (a tenth of the meet-anywhere search's
# evaluations): the properties tested hold for any budget.
FAST = {
    "time_limit": 20,
    "sortie_time_limit": 0.3,
    "cover_max_sets": 2,
    "rendezvous_max_evals": 3000,
}


@st.composite
def free_scenarios(draw):
    pts = draw(st.lists(point, min_size=0, max_size=8))
    depot = draw(point)
    return Scenario(depot, np.array(pts).reshape(-1, 2))


@st.composite
def road_scenarios(draw):
    """A random tree of road nodes; points on nodes or near them."""
    n = draw(st.integers(2, 9))
    nodes = [draw(point)]
    edges = []
    for k in range(1, n):
        parent = draw(st.integers(0, k - 1))
        px, py = nodes[parent]
        dx = draw(st.floats(-4000, 4000))
        dy = draw(st.floats(-4000, 4000))
        nodes.append((px + dx, py + dy))
        edges.append((parent, k))
    pts = []
    for _ in range(draw(st.integers(0, 7))):
        base = nodes[draw(st.integers(0, n - 1))]
        if draw(st.booleans()):
            pts.append(base)
        else:
            pts.append(
                (
                    base[0] + draw(st.floats(-9000, 9000)),
                    base[1] + draw(st.floats(-9000, 9000)),
                )
            )
    return Scenario(
        nodes[0],
        np.array(pts).reshape(-1, 2),
        RoadNetwork(np.array(nodes), np.array(edges)),
    )


def plan_or_refuse(scenario, method):
    """A verified plan, or one of the documented refusals."""
    try:
        p = plan(scenario, method, **FAST)
    except InfeasibleError as exc:
        text = str(exc)
        assert (
            "reach" in text
            or "nearest stop candidate" in text
            or "off the road" in text
        ), text
        return None
    assert_valid(p)
    return p


@SETTINGS
@given(free_scenarios())
def test_free_terrain_every_method(scenario):
    """On free terrain every method plans and verifies (nothing refused)."""
    for method in ("ugv-only", "paper-greedy", "best"):
        assert plan_or_refuse(scenario, method) is not None


@SETTINGS
@given(road_scenarios())
def test_road_networks_every_method(scenario):
    """On roads: a verified plan or a documented refusal, and best plans
    whenever paper-greedy can."""
    greedy = plan_or_refuse(scenario, "paper-greedy")
    best = plan_or_refuse(scenario, "best")
    assert (greedy is None) == (best is None)
    plan_or_refuse(scenario, "ugv-only")


@SETTINGS
@given(free_scenarios())
def test_plan_files_round_trip(scenario):
    """to_dict -> JSON -> from_dict -> to_dict is the identity."""
    p = plan(scenario, "paper-greedy", **FAST)
    data = json.loads(json.dumps(p.to_dict()))
    again = Plan.from_dict(data).to_dict()
    assert json.loads(json.dumps(again)) == data
