"""Closed tours from a start node: the UGV's order of refuel stops (paper
Alg. 2, line 1) and the UGV-only baseline through every point.

``solve_tour(distances, ...) -> TourResult`` picks the solver: exact dynamic
programming (Held-Karp) up to ``exact_up_to`` nodes, proven optimal; above
that OR-Tools routing with guided local search under a time limit and a
solution limit (the solution limit, not the clock, normally ends the search,
so that the same input gives the same tour).
"""

from __future__ import annotations

import hashlib
import time
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
from ortools.constraint_solver import pywrapcp

from ..errors import InputError
from ..model.records import TourRecord
from .routing import search_parameters


@dataclass(frozen=True)
class TourResult:
    """A closed tour.

    Attributes
    ----------
    order
        Node indices in visiting order, starting with 0; the tour returns to
        0 after the last.
    length
        Length of the closed tour, in the units of the distance matrix.
    method
        ``"exact"`` or ``"routing"``.
    optimal
        Whether the tour is proven shortest.
    seconds
        Wall time.
    """

    order: tuple[int, ...]
    length: float
    method: str
    optimal: bool
    seconds: float

    def record(self) -> TourRecord:
        """What a plan records of this tour."""
        return TourRecord(self.method, bool(self.optimal), float(self.seconds))


def tour_length(distances: np.ndarray, order) -> float:
    """Length of the closed tour ``order`` (back to ``order[0]``)."""
    order = list(order)
    return float(
        sum(
            distances[a, b]
            for a, b in zip(order, order[1:] + order[:1], strict=True)
        )
    )


def _held_karp(d: np.ndarray) -> tuple[int, ...]:
    n = len(d)
    m = n - 1  # nodes 1..n-1 are bits 0..m-1
    full = 1 << m
    cost = np.full((full, m), np.inf)
    parent = np.full((full, m), -1, dtype=np.int64)
    for j in range(m):
        cost[1 << j, j] = d[0, j + 1]
    inner = d[1:, 1:]
    for mask in range(1, full):
        row = cost[mask]
        if not np.isfinite(row).any():
            continue
        # extend the path ending at j by node t not in mask
        ext = row[:, None] + inner  # (j, t)
        for t in range(m):
            bit = 1 << t
            if mask & bit:
                continue
            j = int(np.argmin(ext[:, t]))
            value = ext[j, t]
            if value < cost[mask | bit, t]:
                cost[mask | bit, t] = value
                parent[mask | bit, t] = j
    last = cost[full - 1] + d[1:, 0]
    j = int(np.argmin(last))
    order = []
    mask = full - 1
    while j >= 0:
        order.append(j + 1)
        j, mask = int(parent[mask, j]), mask & ~(1 << j)
    return (0, *reversed(order))


def _routing(
    d: np.ndarray, time_limit: float, solution_limit: int
) -> tuple[int, ...]:
    n = len(d)
    scale = 1000.0 / max(float(d.max()), 1e-9) * 1e6  # ~1e9 for the longest
    matrix = np.rint(d * scale).astype(np.int64).tolist()
    manager = pywrapcp.RoutingIndexManager(n, 1, 0)
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitMatrix(matrix)
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    params = search_parameters(time_limit, solution_limit)
    solution = routing.SolveWithParameters(params)
    if solution is None:  # pragma: no cover - a TSP always has a tour
        raise InputError("the tour solver found no tour: raise the time limit")
    order = []
    index = routing.Start(0)
    while not routing.IsEnd(index):
        order.append(manager.IndexToNode(index))
        index = solution.Value(routing.NextVar(index))
    return tuple(order)


#: Tours already solved, by matrix and solver limits: planners that ask for
#: the same tour twice in one plan (``best`` runs several) get it at once.
_CACHE: OrderedDict[tuple, TourResult] = OrderedDict()
_CACHE_SIZE = 128


def clear_tour_cache() -> None:
    """Forget every cached tour."""
    _CACHE.clear()


def solve_tour(
    distances: np.ndarray,
    *,
    time_limit: float = 10.0,
    solution_limit: int = 300,
    exact_up_to: int = 11,
) -> TourResult:
    """Shortest closed tour through every node, starting at node 0.

    Parameters
    ----------
    distances
        (n, n) finite, non-negative distance matrix (need not be symmetric).
    time_limit
        Wall-time cap of the routing solver, s. Default 10 s.
    solution_limit
        How many solutions guided local search may visit; this normally
        ends the search (about 4 s for 100 nodes here). Default 300.
    exact_up_to
        Largest n solved exactly by dynamic programming. Default 11.
    """
    start = time.perf_counter()
    d = np.asarray(distances, dtype=float)
    if d.ndim != 2 or d.shape[0] != d.shape[1] or len(d) == 0:
        raise InputError("the distance matrix must be square and non-empty")
    if not np.isfinite(d).all():
        raise InputError("the distance matrix has unreachable pairs")
    if not time_limit > 0:
        raise InputError(f"time limit must be positive, got {time_limit!r}")
    n = len(d)
    key = (
        hashlib.sha1(np.ascontiguousarray(d).tobytes()).hexdigest(),
        d.shape,
        solution_limit,
        exact_up_to,
    )
    if key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key]
    if n <= 2:
        order, method, optimal = tuple(range(n)), "exact", True
    elif n <= exact_up_to:
        order, method, optimal = _held_karp(d), "exact", True
    else:
        order = _routing(d, time_limit, solution_limit)
        method, optimal = "routing", False
    result = TourResult(
        order=order,
        length=tour_length(d, order),
        method=method,
        optimal=optimal,
        seconds=time.perf_counter() - start,
    )
    _CACHE[key] = result
    if len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return result
