"""Sliders that re-plan: fuel capacity and scale factor (ipywidgets).

:class:`PlannerWidget` shows sliders for the UAV's capacity and the map's
scale factor, with controls for the number of points, the number of UAVs,
the seed and the method (every method, ``best`` included).

- **Capacity keeps the map**: dragging it re-plans the same scenario with
  more or less fuel (fewer or more stops, longer or shorter flights); the
  scale factor that follows from the new capacity is shown beside it.
- **Scale factor changes the map**: a new scenario whose side follows from
  the scale factor at the capacity set now (paper Eq. 20).

A plan is made only when a control is released (``continuous_update=False``)
and every plan is cached by its settings, so going back is instant. While
a plan is made the status line says so; then the 2D mission figure, the
metrics table and, if one is attached, the 3D view follow.
"""

from __future__ import annotations

import math
import time

import ipywidgets as w
import matplotlib.pyplot as plt

from ..errors import InfeasibleError, InputError
from ..experiments.generate import free_scenario
from ..model.mission import Plan
from ..model.vehicles import UAV
from ..planners.api import plan as make_plan
from .plotting import plot_mission


class PlannerWidget:
    """Interactive re-planning in a notebook.

    Parameters
    ----------
    capacity_kj, scale_factor, n_points, seed, method, uavs
        Initial values. Defaults: 287.7 kJ, 1.5, 20 points, seed 0,
        ``paper-greedy``, one UAV (the slider goes to 4 UAVs on the UGV,
        which has one charger).
    time_limit
        Planning budget of each re-plan, s. Default 20 s.
    viewer
        A :class:`uavugv.views.scene3d.PlanViewer` to refresh too, or ``None``.
    """

    def __init__(
        self,
        *,
        capacity_kj: float = 287.7,
        scale_factor: float = 1.5,
        n_points: int = 20,
        seed: int = 0,
        method: str = "paper-greedy",
        time_limit: float = 20.0,
        viewer=None,
        uavs: int = 1,
    ) -> None:
        style = {"description_width": "110px"}
        layout = w.Layout(width="420px")
        self.capacity = w.FloatSlider(
            value=capacity_kj,
            min=100.0,
            max=600.0,
            step=10.0,
            description="capacity (kJ)",
            continuous_update=False,
            style=style,
            layout=layout,
        )
        self.scale = w.FloatSlider(
            value=scale_factor,
            min=0.5,
            max=9.0,
            step=0.5,
            description="scale factor",
            continuous_update=False,
            style=style,
            layout=layout,
        )
        self.points = w.IntSlider(
            value=n_points,
            min=2,
            max=100,
            description="points",
            continuous_update=False,
            style=style,
            layout=layout,
        )
        self.uavs = w.IntSlider(
            value=uavs,
            min=1,
            max=4,
            description="UAVs",
            continuous_update=False,
            style=style,
            layout=layout,
        )
        self.seed = w.BoundedIntText(
            value=seed, min=0, max=10**6, description="seed", style=style
        )
        self.method = w.Dropdown(
            options=["paper-greedy", "paper-cp", "best", "ugv-only"],
            value=method,
            description="method",
            style=style,
        )
        self.metrics = w.HTML()
        self.status = w.HTML()
        self.scale_note = w.HTML()
        self.figure = w.Output(layout=w.Layout(width="520px"))
        self.time_limit = time_limit
        self.viewer = viewer
        self.cache: dict[tuple, Plan] = {}
        # The map is made at the capacity set when the scale factor (or
        # points, seed) last changed; capacity alone keeps it.
        self.map_capacity = capacity_kj
        self.scenarios: dict[tuple, object] = {}
        self.last_seconds = 0.0
        self.plan = None  # a Plan, or a FleetPlan with several UAVs
        for control in (
            self.capacity,
            self.scale,
            self.points,
            self.uavs,
            self.seed,
            self.method,
        ):
            control.observe(self._changed, names="value")
        self.box = w.HBox(
            [
                w.VBox(
                    [
                        self.capacity,
                        self.scale,
                        self.points,
                        self.uavs,
                        self.seed,
                        self.method,
                        self.scale_note,
                        self.status,
                        self.metrics,
                    ]
                ),
                self.figure,
            ]
        )
        self.replan()

    def key(self) -> tuple:
        return (
            round(self.capacity.value, 3),
            self.map_key(),
            self.method.value,
            int(self.uavs.value),
        )

    def map_key(self) -> tuple:
        """What the map depends on: scale factor, points, seed and the
        capacity it was made at."""
        return (
            round(self.scale.value, 3),
            int(self.points.value),
            int(self.seed.value),
            round(self.map_capacity, 3),
        )

    def _changed(self, change) -> None:
        if change.owner in (self.scale, self.points, self.seed):
            # A new map, made at the capacity set now.
            self.map_capacity = self.capacity.value
        self.replan()

    @property
    def map_side(self) -> float:
        """Side of the map, m (paper Eq. 20 at the map's capacity)."""
        uav = UAV(capacity=self.map_capacity * 1000.0)
        return math.sqrt(self.scale.value * math.pi) * uav.coverage_radius

    @property
    def effective_scale(self) -> float:
        """The map's scale factor for the capacity set now: map area over
        the coverage area of one charge."""
        uav = UAV(capacity=self.capacity.value * 1000.0)
        return self.map_side**2 / (math.pi * uav.coverage_radius**2)

    def scenario(self):
        """The map of the current settings (cached)."""
        key = self.map_key()
        if key not in self.scenarios:
            scale, n, seed, capacity = key
            uav = UAV(capacity=capacity * 1000.0)
            self.scenarios[key] = free_scenario(scale, n, seed=seed, uav=uav)
        return self.scenarios[key]

    def replan(self) -> Plan | None:
        """Plan for the current settings (cached) and refresh the views."""
        key = self.key()
        start = time.perf_counter()
        try:
            if key not in self.cache:
                capacity, _, method, uavs = key
                self.status.value = (
                    f"<i>re-planning with {method} "
                    f"(up to {self.time_limit:.0f} s) ...</i>"
                )
                uav = UAV(capacity=capacity * 1000.0)
                scenario = self.scenario()
                self.cache[key] = make_plan(
                    scenario,
                    method,
                    uav=uav,
                    time_limit=self.time_limit,
                    sortie_time_limit=0.5,
                    cover_max_sets=3,
                    uavs=uavs,
                )
        except (InputError, InfeasibleError) as exc:
            self.status.value = ""
            self.metrics.value = f"<b>cannot plan:</b> {exc}"
            return None
        self.status.value = ""
        self.last_seconds = time.perf_counter() - start
        self.plan = self.cache[key]
        self._refresh()
        return self.plan

    def _refresh(self) -> None:
        p = self.plan
        m = p.metrics
        self.scale_note.value = (
            f"map {self.map_side / 1000:.1f} km: scale factor "
            f"{self.effective_scale:.2f} at {self.capacity.value:.0f} kJ"
        )
        self.metrics.value = (
            "<table>"
            f"<tr><td>mission</td><td>{m.mission_time / 60:.1f} min</td></tr>"
            f"<tr><td>energy</td><td>{m.total_energy / 1e6:.2f} MJ</td></tr>"
            f"<tr><td>refuel stops</td><td>{len(p.stops)}</td></tr>"
            f"<tr><td>UAV flights</td><td>{m.flights}</td></tr>"
            f"<tr><td>UGV waiting</td><td>{m.ugv_wait_time / 60:.1f} min"
            "</td></tr>"
            f"<tr><td>re-plan</td><td>{self.last_seconds:.2f} s</td></tr>"
            "</table>"
        )
        self.figure.clear_output(wait=True)
        with self.figure:
            fig, ax = plt.subplots(figsize=(5.5, 5.5))
            plot_mission(p, ax=ax)
            plt.show()
            plt.close(fig)
        if self.viewer is not None:
            self.viewer.show_plan(p)

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.box)
