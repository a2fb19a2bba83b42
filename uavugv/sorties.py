"""The UAV's part of one subproblem: an E-VRPTW solved with OR-Tools routing.

Subproblem i runs from refuel stop O = m_{i-1} to stop D = m_i (paper
section 4.2). The UAV leaves O full when the UGV does, visits its allocated
points and lands at D; it recharges on the UGV only once the UGV is there
(the time window of Eq. 11). Where one flight cannot cover every point, it
makes further round trips out of D, recharging on the UGV between them (the
reference code copies the stop node 6 times for this; here every sortie is
a routing vehicle). When O is the depot, round trips out of the depot are
allowed too, recharging at the depot before the UGV leaves.

A flight from O to D with no points is a *ride*: the UAV lands on the UGV and
is carried (MODEL.md), which is how a leg longer than the range is crossed.

The objective is what the subproblem adds to the mission: the time from the
UGV's departure from O until it may leave D, beyond its own drive,

    max(0, f_0 - drive) + R(f_0) + sum_j (f_j + R(f_j)),

f_0 the first flight, f_j the round trips, R the recharge time of the
recharge model. Eq. 8's "refuel to full at D" holds: every flight is
followed by a full recharge. Every point is mandatory (no dropped visits).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from itertools import pairwise

import numpy as np
from ortools.constraint_solver import pywrapcp

from ._routing import search_parameters
from .errors import InfeasibleError, InputError
from .vehicles import UAV

#: Integer time unit of the routing model: microseconds. Arc times are
#: rounded up and the endurance down, so an integer-feasible flight is
#: feasible in real numbers.
_US = 1_000_000
#: Integer cost units per microsecond, so that the recharge weights survive
#: rounding.
_COST_SCALE = 100
#: Weight of flight time in the first flight's cost beyond its recharge: a
#: tie-breaker that keeps flights short when waiting for the UGV is free.
_TIE = 0.01

Route = tuple[int, ...]


@dataclass(frozen=True)
class SortiePlan:
    """The UAV's flights in one subproblem.

    Attributes
    ----------
    first
        Point ids flown on the way from O to D, in order; empty for a ride
        (or, with riding off, a direct flight).
    origin_sorties
        Round trips from O (only when O is the depot), each a tuple of point
        ids in flying order, flown before the UGV leaves.
    sorties
        Round trips from D, flown after the first flight.
    cost
        The objective above, s.
    status
        The routing solver's status, or ``"trivial"`` with no points.
    seconds
        Wall time.
    """

    first: Route
    origin_sorties: tuple[Route, ...]
    sorties: tuple[Route, ...]
    cost: float
    status: str
    seconds: float

    @property
    def flights(self) -> int:
        """Number of flights (the first one counted if it visits points)."""
        return bool(self.first) + len(self.origin_sorties) + len(self.sorties)


def _flight_time(a, b, speed: float) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1]) / speed


def route_time(start, route: Route, end, points: dict, speed: float) -> float:
    """Flight time of start -> points of ``route`` -> end, s."""
    stops = [start, *(points[i] for i in route), end]
    return sum(_flight_time(a, b, speed) for a, b in pairwise(stops))


def sortie_cost(
    plan_first: Route,
    origin_sorties,
    sorties,
    *,
    origin,
    destination,
    points: dict,
    drive_time: float,
    uav: UAV,
    allow_ride: bool = True,
) -> float:
    """The subproblem objective of the flights given, s (module docstring)."""
    v = uav.speed
    recharge = uav.recharge.duration
    if plan_first or not allow_ride:
        f0 = route_time(origin, plan_first, destination, points, v)
        cost = max(0.0, f0 - drive_time) + recharge(uav.power * f0)
    else:
        cost = 0.0
    for base, group in ((origin, origin_sorties), (destination, sorties)):
        for route in group:
            f = route_time(base, route, base, points, v)
            cost += f + recharge(uav.power * f)
    return cost


def _greedy_routes(
    members: list[int], base: int, t: np.ndarray, cap: int
) -> list[list[int]]:
    """Round trips from node ``base`` by cheapest insertion (a start)."""
    left = sorted(members, key=lambda p: (-t[base, p], p))
    routes: list[list[int]] = []
    while left:
        route = [left.pop(0)]
        used = t[base, route[0]] + t[route[0], base]
        grown = True
        while grown and left:
            grown = False
            best = None
            for p in left:
                seq = [base, *route, base]
                for k in range(1, len(seq)):
                    delta = (
                        t[seq[k - 1], p] + t[p, seq[k]] - t[seq[k - 1], seq[k]]
                    )
                    if used + delta <= cap and (
                        best is None or delta < best[0]
                    ):
                        best = (delta, p, k - 1)
            if best is not None:
                delta, p, k = best
                route.insert(k, p)
                used += delta
                left.remove(p)
                grown = True
        routes.append(route)
    return routes


def solve_sorties(
    origin,
    destination,
    points: np.ndarray,
    ids,
    *,
    drive_time: float,
    uav: UAV,
    allow_ride: bool = True,
    origin_sorties: bool = False,
    time_limit: float = 1.0,
    solution_limit: int = 200,
) -> SortiePlan:
    """Plan the UAV's flights of one subproblem (module docstring).

    Parameters
    ----------
    origin, destination
        (x, y) of the stops O and D, m.
    points
        (m, 2) allocated points.
    ids
        Their point ids.
    drive_time
        The UGV's driving time from O to D, s.
    uav
        The UAV.
    allow_ride
        Whether the UAV may ride on the UGV from O to D. Default on.
    origin_sorties
        Whether round trips from O are allowed (O is the depot).
    time_limit
        Wall-time cap of the routing search, s. Default 1 s.
    solution_limit
        Solutions guided local search may visit; normally what ends the
        search, so the result is deterministic. Default 200.

    Raises
    ------
    InfeasibleError
        If a point cannot be flown to from O or D and back, or, with riding
        off, D is beyond the range from O.
    """
    start_clock = time.perf_counter()
    if not time_limit > 0:
        raise InputError(f"time limit must be positive, got {time_limit!r}")
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    ids = [int(i) for i in ids]
    coords = {i: tuple(map(float, p)) for i, p in zip(ids, pts, strict=True)}
    origin = tuple(map(float, origin))
    destination = tuple(map(float, destination))
    v = uav.speed
    cap = math.floor(uav.endurance * _US)
    same_place = origin == destination

    nodes = [origin, destination, *(coords[i] for i in ids)]
    xy = np.asarray(nodes)
    dist = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    t = np.ceil(dist / v * _US).astype(np.int64)
    if not allow_ride and t[0, 1] > cap:
        raise InfeasibleError(
            f"with riding off the UAV must fly from stop {list(origin)} to "
            f"{list(destination)}, {dist[0, 1] / 1000:.2f} km, beyond its "
            f"range of {uav.range / 1000:.2f} km: allow riding or add stops"
        )
    if allow_ride and not same_place:
        t[0, 1] = 0  # vehicle 0 with no points rides on the UGV
    m = len(ids)

    def pack(first, o_routes, d_routes, status):
        first_ids = tuple(ids[p - 2] for p in first)
        o_ids = tuple(tuple(ids[p - 2] for p in r) for r in o_routes if r)
        d_ids = tuple(tuple(ids[p - 2] for p in r) for r in d_routes if r)
        cost = sortie_cost(
            first_ids,
            o_ids,
            d_ids,
            origin=origin,
            destination=destination,
            points=coords,
            drive_time=drive_time,
            uav=uav,
            allow_ride=allow_ride and not same_place,
        )
        return SortiePlan(
            first=first_ids,
            origin_sorties=o_ids,
            sorties=d_ids,
            cost=cost,
            status=status,
            seconds=time.perf_counter() - start_clock,
        )

    if m == 0:
        return pack((), (), (), "trivial")

    # Which base can serve each point by a round trip.
    from_d, from_o = [], []
    for p in range(2, m + 2):
        if t[1, p] + t[p, 1] <= cap:
            from_d.append(p)
        elif origin_sorties and t[0, p] + t[p, 0] <= cap:
            from_o.append(p)
        else:
            i = ids[p - 2]
            raise InfeasibleError(
                f"point {i} is {dist[1, p] / 1000:.2f} km from its refuel "
                f"stop, beyond the UAV's reach of "
                f"{uav.coverage_radius / 1000:.2f} km"
            )
    d_init = _greedy_routes(from_d, 1, t, cap)
    o_init = _greedy_routes(from_o, 0, t, cap)
    n_o = (len(o_init) + 1) if origin_sorties and not same_place else 0
    n_d = len(d_init) + 1
    n_vehicles = 1 + n_o + n_d
    starts = [0] + [0] * n_o + [1] * n_d
    ends = [1] + [0] * n_o + [1] * n_d
    manager = pywrapcp.RoutingIndexManager(
        len(nodes), n_vehicles, starts, ends
    )
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitMatrix(t.tolist())
    rate = uav.recharge.model == "rate"
    ratio = uav.power / uav.recharge.power if rate else 0.0
    w_first = (ratio + _TIE) * _COST_SCALE
    w_round = (1.0 + ratio) * _COST_SCALE
    cost_first = routing.RegisterTransitMatrix(
        np.rint(t * w_first).astype(np.int64).tolist()
    )
    cost_round = routing.RegisterTransitMatrix(
        np.rint(t * w_round).astype(np.int64).tolist()
    )
    routing.SetArcCostEvaluatorOfVehicle(cost_first, 0)
    for k in range(1, n_vehicles):
        routing.SetArcCostEvaluatorOfVehicle(cost_round, k)
    if not rate:
        fixed = int(uav.recharge.time * _US * _COST_SCALE)
        for k in range(n_vehicles):
            routing.SetFixedCostOfVehicle(fixed, k)
    routing.AddDimension(transit, 0, cap, True, "flight")
    flight = routing.GetDimensionOrDie("flight")
    flight.SetCumulVarSoftUpperBound(
        routing.End(0), math.floor(drive_time * _US), _COST_SCALE
    )

    params = search_parameters(time_limit, solution_limit)
    routing.CloseModelWithParameters(params)
    init = [[]] + [[] for _ in range(n_o)] + [[] for _ in range(n_d)]
    for k, r in enumerate(o_init):
        init[1 + k] = r
    for k, r in enumerate(d_init):
        init[1 + n_o + k] = r
    initial = routing.ReadAssignmentFromRoutes(
        [[manager.NodeToIndex(p) for p in r] for r in init], True
    )
    if initial is None:  # pragma: no cover - the start is feasible
        raise InfeasibleError("internal: the initial sorties are infeasible")
    solution = routing.SolveFromAssignmentWithParameters(initial, params)
    if solution is None:
        solution = initial
    routes = []
    for k in range(n_vehicles):
        index = routing.Start(k)
        route = []
        index = solution.Value(routing.NextVar(index))
        while not routing.IsEnd(index):
            route.append(manager.IndexToNode(index))
            index = solution.Value(routing.NextVar(index))
        routes.append(route)
    status = {
        0: "not-solved",
        1: "success",
        2: "fail",
        3: "timeout",
        4: "invalid",
        5: "infeasible",
        6: "optimal",
    }.get(routing.status(), str(routing.status()))
    found = pack(routes[0], routes[1 : 1 + n_o], routes[1 + n_o :], status)
    # Guided local search is a heuristic: never return worse than the start.
    start = pack([], o_init, d_init, "initial")
    if start.cost < found.cost:
        return SortiePlan(
            start.first,
            start.origin_sorties,
            start.sorties,
            start.cost,
            status,
            found.seconds,
        )
    return found
