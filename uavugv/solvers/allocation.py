"""Division of the mission into subproblems (paper section 4.2.1).

With the stops in the UGV's order m_0 (the depot), m_1, ..., m_k, subproblem
i runs from m_{i-1} to m_i and gets the points covered by m_i that no earlier
subproblem has; subproblem 1 also gets the depot's points. Points the UGV
passes through on its way are the UGV's and are left out. With no stop but
the depot, the one subproblem runs from the depot to the depot.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Subproblem:
    """One leg of the UGV between refuel stops and the UAV's points.

    Attributes
    ----------
    origin, destination
        Site indices of the stops O = m_{i-1} and D = m_i.
    points
        Ids of the points the UAV must visit in this subproblem.
    """

    origin: int
    destination: int
    points: tuple[int, ...]


def allocate(
    stop_order, cover: np.ndarray, ugv_visited=()
) -> tuple[Subproblem, ...]:
    """Split the points among the subproblems of ``stop_order``.

    Parameters
    ----------
    stop_order
        Site indices of the stops in the UGV's order, the depot (0) first.
    cover
        (n, K) coverage matrix
        (:func:`uavugv.solvers.setcover.coverage_matrix`).
    ugv_visited
        Ids of the points the UGV visits.

    Raises
    ------
    ValueError
        If a point is covered by no stop (the stops are no set cover).
    """
    order = [int(s) for s in stop_order]
    left = np.ones(len(cover), dtype=bool)
    left[list(ugv_visited)] = False
    if len(order) == 1:
        everything = tuple(int(p) for p in np.flatnonzero(left))
        return (Subproblem(order[0], order[0], everything),)
    out = []
    for i in range(1, len(order)):
        mine = left & cover[:, order[i]]
        if i == 1:
            mine |= left & cover[:, order[0]]
        left &= ~mine
        out.append(
            Subproblem(
                order[i - 1],
                order[i],
                tuple(int(p) for p in np.flatnonzero(mine)),
            )
        )
    if left.any():
        raise ValueError(
            f"point {int(np.flatnonzero(left)[0])} is covered by no stop"
        )
    return tuple(out)
