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
is carried (docs/model.md), which is how a leg longer than the range is
crossed.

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

from ..errors import InfeasibleError, InputError
from ..model.geometry import distance_matrix
from ..model.vehicles import UAV
from .routing import search_parameters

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
    sub = _Subproblem.of(
        origin, destination, points, ids, uav, allow_ride, drive_time
    )
    if not sub.ids:
        return sub.pack((), (), (), "trivial", start_clock)
    from_d, from_o = sub.bases(origin_sorties)
    d_init = _greedy_routes(from_d, 1, sub.t, sub.cap)
    o_init = _greedy_routes(from_o, 0, sub.t, sub.cap)
    n_o = (len(o_init) + 1) if origin_sorties and not sub.same_place else 0
    n_d = len(d_init) + 1
    model = _RoutingModel(sub, uav, n_o, n_d, drive_time)
    params = search_parameters(time_limit, solution_limit)
    # One empty spare vehicle per base beyond the greedy start's routes.
    initial_routes = [[], *o_init, *[[]] * (n_o - len(o_init))]
    initial_routes += [*d_init, *[[]] * (n_d - len(d_init))]
    routes, status = model.solve(params, initial_routes)
    found = sub.pack(
        routes[0], routes[1 : 1 + n_o], routes[1 + n_o :], status, start_clock
    )
    # Guided local search is a heuristic: never return worse than the start.
    initial = sub.pack([], o_init, d_init, "initial", start_clock)
    if initial.cost < found.cost:
        return SortiePlan(
            initial.first,
            initial.origin_sorties,
            initial.sorties,
            initial.cost,
            status,
            found.seconds,
        )
    return found


@dataclass(frozen=True)
class _Subproblem:
    """One subproblem in the routing model's integer units.

    Node 0 is O, node 1 is D, node 2 + k the k-th point; ``t`` holds the
    arc times in microseconds (rounded up) and ``cap`` the endurance
    (rounded down).
    """

    origin: tuple[float, float]
    destination: tuple[float, float]
    ids: list[int]
    coords: dict[int, tuple[float, float]]
    dist: np.ndarray
    t: np.ndarray
    cap: int
    uav: UAV
    allow_ride: bool
    drive_time: float

    @property
    def same_place(self) -> bool:
        return self.origin == self.destination

    @staticmethod
    def of(origin, destination, points, ids, uav, allow_ride, drive_time):
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        ids = [int(i) for i in ids]
        coords = {
            i: tuple(map(float, p)) for i, p in zip(ids, pts, strict=True)
        }
        origin = tuple(map(float, origin))
        destination = tuple(map(float, destination))
        cap = math.floor(uav.endurance * _US)
        dist = distance_matrix([origin, destination, *coords.values()])
        t = np.ceil(dist / uav.speed * _US).astype(np.int64)
        if not allow_ride and t[0, 1] > cap:
            raise InfeasibleError(
                f"with riding off the UAV must fly from stop {list(origin)} "
                f"to {list(destination)}, {dist[0, 1] / 1000:.2f} km, beyond "
                f"its range of {uav.range / 1000:.2f} km: allow riding or "
                "add stops"
            )
        if allow_ride and origin != destination:
            t[0, 1] = 0  # vehicle 0 with no points rides on the UGV
        return _Subproblem(
            origin,
            destination,
            ids,
            coords,
            dist,
            t,
            cap,
            uav,
            allow_ride,
            drive_time,
        )

    def bases(self, origin_sorties: bool) -> tuple[list[int], list[int]]:
        """The nodes served by round trips from D, and those only from O.

        Raises :class:`InfeasibleError` for a point neither can serve.
        """
        t, cap = self.t, self.cap
        from_d, from_o = [], []
        for p in range(2, len(self.ids) + 2):
            if t[1, p] + t[p, 1] <= cap:
                from_d.append(p)
            elif origin_sorties and t[0, p] + t[p, 0] <= cap:
                from_o.append(p)
            else:
                raise InfeasibleError(
                    f"point {self.ids[p - 2]} is {self.dist[1, p] / 1000:.2f}"
                    f" km from its refuel stop, beyond the UAV's reach of "
                    f"{self.uav.coverage_radius / 1000:.2f} km"
                )
        return from_d, from_o

    def pack(self, first, o_routes, d_routes, status, start_clock):
        """A :class:`SortiePlan` from routes given as node indices."""
        ids = self.ids
        first_ids = tuple(ids[p - 2] for p in first)
        o_ids = tuple(tuple(ids[p - 2] for p in r) for r in o_routes if r)
        d_ids = tuple(tuple(ids[p - 2] for p in r) for r in d_routes if r)
        cost = sortie_cost(
            first_ids,
            o_ids,
            d_ids,
            origin=self.origin,
            destination=self.destination,
            points=self.coords,
            drive_time=self.drive_time,
            uav=self.uav,
            allow_ride=self.allow_ride and not self.same_place,
        )
        return SortiePlan(
            first=first_ids,
            origin_sorties=o_ids,
            sorties=d_ids,
            cost=cost,
            status=status,
            seconds=time.perf_counter() - start_clock,
        )


#: OR-Tools routing statuses by number.
_STATUS = {
    0: "not-solved",
    1: "success",
    2: "fail",
    3: "timeout",
    4: "invalid",
    5: "infeasible",
    6: "optimal",
}


class _RoutingModel:
    """The OR-Tools routing model of a subproblem: vehicle 0 flies O -> D,
    ``n_o`` vehicles make round trips from O, ``n_d`` from D."""

    def __init__(self, sub: _Subproblem, uav: UAV, n_o, n_d, drive_time):
        n_vehicles = 1 + n_o + n_d
        self.n_vehicles = n_vehicles
        starts = [0] + [0] * n_o + [1] * n_d
        ends = [1] + [0] * n_o + [1] * n_d
        t = sub.t
        self.manager = pywrapcp.RoutingIndexManager(
            len(t), n_vehicles, starts, ends
        )
        routing = pywrapcp.RoutingModel(self.manager)
        self.routing = routing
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
        routing.AddDimension(transit, 0, sub.cap, True, "flight")
        flight = routing.GetDimensionOrDie("flight")
        flight.SetCumulVarSoftUpperBound(
            routing.End(0), math.floor(drive_time * _US), _COST_SCALE
        )

    def solve(self, params, initial_routes) -> tuple[list[list[int]], str]:
        """Routes (node indices per vehicle) from a search that starts at
        ``initial_routes``, and the solver's status."""
        routing, manager = self.routing, self.manager
        routing.CloseModelWithParameters(params)
        initial = routing.ReadAssignmentFromRoutes(
            [[manager.NodeToIndex(p) for p in r] for r in initial_routes],
            True,
        )
        if initial is None:  # pragma: no cover - the start is feasible
            raise InfeasibleError(
                "internal: the initial sorties are infeasible"
            )
        solution = routing.SolveFromAssignmentWithParameters(initial, params)
        if solution is None:
            solution = initial
        routes = []
        for k in range(self.n_vehicles):
            index = solution.Value(routing.NextVar(routing.Start(k)))
            route = []
            while not routing.IsEnd(index):
                route.append(manager.IndexToNode(index))
                index = solution.Value(routing.NextVar(index))
            routes.append(route)
        status = _STATUS.get(routing.status(), str(routing.status()))
        return routes, status
