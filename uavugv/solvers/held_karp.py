"""Held and Karp's lower bound on the shortest closed tour: minimum
1-trees under node penalties raised by subgradient ascent."""

from __future__ import annotations

import numpy as np


def _one_tree(c: np.ndarray) -> tuple[float, np.ndarray]:
    """Length and node degrees of the minimum 1-tree of cost matrix ``c``
    (node 0 special: a spanning tree of the others plus node 0's two
    cheapest edges). Costs may be negative."""
    n = len(c)
    deg = np.zeros(n, dtype=np.int64)
    in_tree = np.zeros(n, dtype=bool)
    in_tree[0] = True  # node 0 is left out of the tree
    in_tree[1] = True
    best = c[1].copy()
    parent = np.ones(n, dtype=np.int64)
    total = 0.0
    for _ in range(n - 2):
        masked = np.where(in_tree, np.inf, best)
        k = int(np.argmin(masked))
        total += float(masked[k])
        deg[k] += 1
        deg[parent[k]] += 1
        in_tree[k] = True
        closer = c[k] < best
        best = np.where(closer, c[k], best)
        parent = np.where(closer, k, parent)
    two = np.argsort(c[0, 1:], kind="stable")[:2] + 1
    total += float(c[0, two].sum())
    deg[0] = 2
    deg[two] += 1
    return total, deg


def ascent_steps(nodes: int) -> int:
    """How many ascent steps a bound on ``nodes`` nodes gets: fewer on big
    instances (each step is a spanning tree, quadratic in the nodes)."""
    return max(20, min(150, 15_000 // nodes))


def held_karp_ascent(d: np.ndarray, iterations: int) -> float:
    """Held and Karp's bound on the shortest closed tour through every node
    of the symmetric cost matrix ``d`` (at least 3 nodes): the 1-tree bound
    maximised over node penalties by subgradient ascent.

    For any penalties pi, the minimum 1-tree under costs c_ij + pi_i +
    pi_j, less 2 sum(pi), is at most the shortest tour (a tour is a
    1-tree, and every node of a tour has degree 2), so every iterate is a
    valid bound and the best is returned; with pi = 0 it is the plain
    1-tree bound with node 0 as the special node.
    """
    n = len(d)
    # An upper bound on the tour (nearest neighbour) steers the steps.
    left, at, upper = set(range(1, n)), 0, 0.0
    while left:
        nxt = min(left, key=lambda k: d[at, k])
        upper += d[at, nxt]
        left.remove(nxt)
        at = nxt
    upper += d[at, 0]
    pi = np.zeros(n)
    best, scale, stale = 0.0, 2.0, 0
    for _ in range(iterations):
        length, deg = _one_tree(d + pi[:, None] + pi[None, :])
        bound = length - 2 * float(pi.sum())
        if bound > best + 1e-9:
            best, stale = bound, 0
        else:
            stale += 1
            if stale >= 10:
                scale, stale = scale / 2, 0
        g = (deg - 2).astype(float)
        norm = float(g @ g)
        if norm == 0:  # the 1-tree is a tour: the bound is exact
            break
        pi += scale * max(upper - bound, 1e-9) / norm * g
    return best


def contracted_ascent(between: np.ndarray, gap: np.ndarray) -> float:
    """Held and Karp's bound on the shortest closed tour through one node
    ``o`` (a region contracted to a point) and points ``1..k``, each point
    ``gap`` from ``o`` and the points ``between`` apart (``(k, k)``): a
    path between two points may run through the region, so their distance
    is ``min(between, gap_p + gap_q)``. With at most one point, the tour
    is the round trip to it."""
    if len(gap) <= 1:
        return 2 * float(gap.sum())
    d = np.zeros((len(gap) + 1, len(gap) + 1))
    d[1:, 1:] = np.minimum(between, gap[:, None] + gap[None, :])
    d[0, 1:] = d[1:, 0] = gap
    return held_karp_ascent(d, ascent_steps(len(d)))
