"""Minimum set cover: which refuel stops cover every point.

Two interchangeable solvers with one call shape, ``f(cover, ...) ->
CoverResult``:

- :func:`greedy_set_cover` is the paper's Alg. 1. Instant, not always
  minimal.
- :func:`cpsat_set_cover` is the paper's Eq. 3-7 solved with OR-Tools CP-SAT.
  It proves the minimum and can enumerate every minimum stop set (up to a
  cap), which the ``paper-cp`` planner evaluates one by one.

``cover`` is the (n points, K sites) boolean matrix from
:func:`coverage_matrix`; site 0 is the depot and is always a stop.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
from ortools.sat.python import cp_model

from ..errors import InfeasibleError, InputError
from ..model.geometry import distance_matrix
from ..model.ground import Ground


@dataclass(frozen=True)
class CoverResult:
    """Refuel stops chosen by a set cover solver.

    Attributes
    ----------
    stops
        Site indices of the chosen stops, ascending, the depot (0) first.
    alternatives
        Every stop set of the same (minimum) size found, ``stops`` first.
    method
        ``"greedy"`` or ``"cp-sat"``.
    optimal
        Whether the size is proven minimal.
    complete
        Whether ``alternatives`` holds every minimum set (not cut by the
        cap or the time limit).
    seconds
        Wall time of the solver.
    """

    stops: tuple[int, ...]
    alternatives: tuple[tuple[int, ...], ...]
    method: str
    optimal: bool
    complete: bool
    seconds: float

    @property
    def size(self) -> int:
        """Number of stops, the depot included."""
        return len(self.stops)


def coverage_matrix(ground: Ground, radius: float) -> np.ndarray:
    """(n, K) bool: point i lies within ``radius`` of site k.

    Raises
    ------
    InfeasibleError
        If a point is out of reach of every site: no UAV sortie from any
        stop candidate can visit it and fly back, and the UGV cannot drive
        to it.
    """
    points = ground.scenario.points
    dist = distance_matrix(points, ground.sites)
    cover = dist <= radius
    for i in range(len(points)):
        if ground.point_sites[i] >= 0:
            cover[i, ground.point_sites[i]] = True
    lost = np.flatnonzero(~cover.any(axis=1))
    if lost.size:
        i = int(lost[0])
        k = int(np.argmin(dist[i]))
        raise InfeasibleError(
            f"point {i} at ({points[i][0]:.0f}, {points[i][1]:.0f}) m is "
            f"{dist[i, k] / 1000:.2f} km from the nearest stop candidate, "
            f"but the UAV can go at most {radius / 1000:.2f} km from a stop "
            f"and back (range {2 * radius / 1000:.2f} km)"
            + (
                f"; {lost.size - 1} more points likewise"
                if lost.size > 1
                else ""
            )
            + ": move the point, add a road node near it or raise the UAV "
            "capacity"
        )
    return cover


def greedy_set_cover(cover: np.ndarray) -> CoverResult:
    """The paper's Alg. 1: the depot, then the site covering most.

    Ties go to the lowest site index, so the result is deterministic.
    """
    start = time.perf_counter()
    cover = np.asarray(cover, dtype=bool)
    left = ~cover[:, 0]
    stops = [0]
    while left.any():
        gains = cover[left].sum(axis=0)
        gains[stops] = -1
        best = int(np.argmax(gains))
        stops.append(best)
        left &= ~cover[:, best]
    chosen = tuple(sorted(stops))
    return CoverResult(
        stops=chosen,
        alternatives=(chosen,),
        method="greedy",
        optimal=False,
        complete=False,
        seconds=time.perf_counter() - start,
    )


def cpsat_set_cover(
    cover: np.ndarray,
    *,
    time_limit: float = 60.0,
    work_limit: float = 20.0,
    max_solutions: int = 10,
) -> CoverResult:
    """The paper's Eq. 3-7 with CP-SAT, listing minimum stop sets.

    x_j says site j is a stop (x_0 = 1, the depot), y_ij that point i is
    assigned to stop j: min sum x_j s.t. sum_j y_ij >= 1, y_ij <= x_j, and
    y_ij exists only where site j covers point i (Eq. 6).

    After the minimum is proven, further minimum sets are found one at a
    time by adding a cut that forbids each set already found; this gives
    distinct stop sets (not distinct y assignments) and stays deterministic
    on one worker.

    Parameters
    ----------
    cover
        (n, K) coverage matrix.
    time_limit
        Wall-time cap for all solves together, s. Default 60 s.
    work_limit
        CP-SAT's deterministic time for all solves together (its own
        unit, about half a second of this machine's wall time each).
        Default 20. This, not the wall time, is what normally ends a
        hard cover, so that the sets found do not depend on the load.
        Where either limit stops CP-SAT before it finds any cover, the
        result is the greedy cover (:func:`greedy_set_cover`, its
        ``method`` ``"greedy"``).
    max_solutions
        How many minimum sets to list at most. Default 10.
    """
    if not time_limit > 0:
        raise InputError(f"time limit must be positive, got {time_limit!r}")
    if not work_limit > 0:
        raise InputError(f"work limit must be positive, got {work_limit!r}")
    if max_solutions < 1:
        raise InputError("max_solutions must be at least 1")
    start = time.perf_counter()
    cover = np.asarray(cover, dtype=bool)
    n, k = cover.shape
    model = cp_model.CpModel()
    x = [model.NewBoolVar(f"x{j}") for j in range(k)]
    model.Add(x[0] == 1)
    for i in range(n):
        ys = []
        for j in np.flatnonzero(cover[i]).tolist():
            y = model.NewBoolVar(f"y{i}_{j}")
            model.AddImplication(y, x[j])  # Eq. 5
            ys.append(y)
        model.AddBoolOr(ys)  # Eq. 4
    model.Minimize(sum(x))

    spent = 0.0  # deterministic time so far

    def solve() -> tuple[int, tuple[int, ...] | None]:
        nonlocal spent
        solver = cp_model.CpSolver()
        solver.parameters.num_workers = 1
        solver.parameters.random_seed = 0
        left = time_limit - (time.perf_counter() - start)
        solver.parameters.max_time_in_seconds = max(left, 0.01)
        solver.parameters.max_deterministic_time = max(
            work_limit - spent, 1e-3
        )
        status = solver.Solve(model)
        spent += solver.deterministic_time
        if status in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            chosen = tuple(j for j in range(k) if solver.Value(x[j]))
            return status, chosen
        return status, None

    status, best = solve()
    if best is None:
        # A valid cover matrix always has a cover (every point has a
        # covering site), but a limit can stop the solver before its
        # first: the greedy cover stands in, as it says (method, not
        # optimal), rather than no plan at all.
        greedy = greedy_set_cover(cover)
        return replace(greedy, seconds=time.perf_counter() - start)
    optimal = status == cp_model.OPTIMAL
    found = [best]
    complete = False
    if optimal:
        model.ClearObjective()
        model.Add(sum(x) == len(best))
        while len(found) < max_solutions:
            model.AddBoolOr([x[j].Not() for j in found[-1]])
            status, other = solve()
            if other is None:
                complete = status == cp_model.INFEASIBLE
                break
            found.append(other)
    found_sorted = tuple(sorted(found))
    return CoverResult(
        stops=found_sorted[0],
        alternatives=found_sorted,
        method="cp-sat",
        optimal=optimal,
        complete=complete,
        seconds=time.perf_counter() - start,
    )
