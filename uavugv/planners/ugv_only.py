"""The baseline: the UGV drives a shortest tour through every point while
the UAV stays at the depot."""

from __future__ import annotations

import numpy as np

from ..errors import InfeasibleError
from ..model.geometry import points_at
from ..model.ground import Ground
from ..model.mission import Plan
from ..model.records import UgvOnlyDetails
from ..model.vehicles import UAV, UGV
from ..solvers.tour import solve_tour
from .options import Budget, PlannerOptions
from .timeline import MissionBuilder


def ugv_only(
    ground: Ground,
    uav: UAV,
    ugv: UGV,
    options: PlannerOptions,
    budget: Budget,
) -> Plan:
    """The UGV-only mission.

    Raises
    ------
    InfeasibleError
        If a point is off the road network (only the UAV could visit it).
    """
    scenario = ground.scenario
    off_road = np.flatnonzero(ground.point_sites < 0)
    if off_road.size:
        i = int(off_road[0])
        raise InfeasibleError(
            f"ugv-only cannot visit point {i}: it is off the road network "
            f"({off_road.size} such points); use a cooperative method"
        )
    sites = sorted({0, *ground.point_sites.tolist()})
    tour = solve_tour(
        ground.distances[np.ix_(sites, sites)],
        time_limit=budget.cap(options.tour.time_limit),
        solution_limit=options.tour.solution_limit,
    )
    order = [sites[k] for k in tour.order]
    builder = MissionBuilder(scenario.depot, uav, ugv)
    depot_points = points_at(scenario.points, scenario.depot)
    if depot_points:
        builder.ugv_visit_here(depot_points)
    for a, b in zip(order, [*order[1:], 0]):
        if a != b:
            builder.ugv_drive(*ground.drive(a, b))
    builder.uav_wait_until(builder.ugv_time)
    return builder.to_plan(scenario, "ugv-only", UgvOnlyDetails(tour.record()))
