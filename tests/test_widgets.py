"""The sliders re-plan on release, cache plans and refresh the views."""

import matplotlib

matplotlib.use("Agg")

from helpers import assert_valid

from uavugv.views.widgets import PlannerWidget


def test_sliders_replan_and_cache():
    """A new capacity re-plans; going back is served from the cache."""
    widget = PlannerWidget(n_points=10, seed=2)
    assert not widget.capacity.continuous_update
    assert not widget.scale.continuous_update
    first = widget.plan
    assert_valid(first)
    widget.capacity.value = 400.0
    assert widget.plan is not first
    assert widget.plan.uav.capacity == 400_000
    assert_valid(widget.plan)
    widget.capacity.value = 287.7
    assert widget.plan is first  # cached
    assert len(widget.cache) == 2
    assert "mission" in widget.metrics.value


def test_scale_factor_grows_the_map():
    """A larger scale factor gives a larger map."""
    widget = PlannerWidget(n_points=10, seed=2)
    small = widget.plan.scenario.extent
    widget.scale.value = 4.0
    assert widget.plan.scenario.extent > small
    assert_valid(widget.plan)


def test_best_method_in_the_widget():
    """The method control offers best, which plans and verifies."""
    widget = PlannerWidget(n_points=8, seed=1)
    assert "best" in widget.method.options
    widget.method.value = "best"
    assert widget.plan.method == "best"
    assert_valid(widget.plan)


def test_uav_slider_plans_a_fleet():
    """More UAVs on the slider: a verified fleet plan of the same map, no
    slower with the paper's framework."""
    widget = PlannerWidget(n_points=10, seed=2, method="paper-cp")
    one = widget.plan
    widget.uavs.value = 3
    three = widget.plan
    assert three.fleet.k == 3
    assert_valid(three)
    assert three.scenario.extent == one.scenario.extent
    assert three.mission_time <= one.mission_time + 1e-6
    assert not widget.uavs.continuous_update


def test_capacity_keeps_the_map_and_changes_the_plan():
    """More fuel: the same points, fewer stops; the scale factor that
    follows from the capacity is shown; the status line is cleared."""
    import numpy as np

    widget = PlannerWidget(
        capacity_kj=287.7, scale_factor=3.0, n_points=15, seed=0
    )
    before = widget.plan
    widget.capacity.value = 550.0
    after = widget.plan
    assert np.array_equal(after.scenario.points, before.scenario.points)
    assert len(after.stops) < len(before.stops)
    assert after.uav.capacity == 550_000
    assert "scale factor 0.82 at 550 kJ" in widget.scale_note.value
    assert widget.status.value == ""
    assert_valid(after)
    # The scale factor makes a new map, at the capacity set now.
    widget.scale.value = 1.5
    assert not np.array_equal(
        widget.plan.scenario.points, after.scenario.points
    )
    assert "scale factor 1.50 at 550 kJ" in widget.scale_note.value
