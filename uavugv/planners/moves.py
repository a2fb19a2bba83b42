"""The meet-anywhere local search's moves
(:mod:`uavugv.planners.rendezvous`) and their granular filter.

:func:`moves_at` gives the neighbours of a solution that change it at one
tour position: hand the point to the other vehicle, move a run of 1-3
points next to a near point (Or-opt), or reverse a stretch (2-opt). Each
move's *lengthening*, what it adds to the giant tour's flown length
(depot to depot), is known in constant time from the few edges it
changes, and a finite ``limit`` keeps only the moves that lengthen the
tour by at most that much: the granular neighbourhood of Toth and Vigo's
granular tabu search, here for a search whose every move costs a split.
Most moves that shorten the mission change the tour little (on a medium
road scenario, 82 % of the improving moves lengthen the tour by at most
its mean edge, against 27 % of all moves tried), so the filter spends
the evaluations it saves on more rounds of ruin and recreate.
"""

from __future__ import annotations

import math

import numpy as np

from ..solvers.tour import tour_length as closed_tour_length
from .meetings import Solution


def tour_length(flown: np.ndarray, order) -> float:
    """The flown length of the giant tour ``order`` from the depot back to
    it, m (``flown``: row 0 the depot, row ``p + 1`` point ``p``): the
    tour solver's closed tour through those rows."""
    return closed_tour_length(flown, [0, *(p + 1 for p in order)])


def moves_at(
    sol: Solution,
    i: int,
    near,
    can_drive,
    flown: np.ndarray | None = None,
    limit: float = math.inf,
):
    """Neighbours that change the tour at position ``i``: hand its point
    to the other vehicle, move a run of 1-3 points starting there next to
    a near point (``near[p]``: the points near ``p``; either way round),
    or reverse the stretch between it and a near point (2-opt).

    With ``flown`` (the flown distances, as :func:`tour_length`) and a
    finite ``limit``, m, only the moves that lengthen the tour by at most
    ``limit``; a hand-over keeps the tour and always stays. The order of
    the moves is the same either way."""
    order = list(sol.order)
    p = order[i]
    if can_drive[p]:
        yield Solution(sol.order, sol.driven ^ {p})
    filtered = flown is not None and math.isfinite(limit)
    if filtered:
        rows = [0, *(q + 1 for q in order), 0]

        def d(a: int, b: int) -> float:
            return flown[a, b]

    for size in (1, 2, 3):
        if i + size > len(order):
            break
        seg = order[i : i + size]
        rest = order[:i] + order[i + size :]
        where = {q: k for k, q in enumerate(rest)}
        if filtered:
            # rows[k + 1] is order[k]'s row; rows[0] and rows[-1] the depot.
            before, after = rows[i], rows[i + size + 1]
            first, last = seg[0] + 1, seg[-1] + 1
            cut = d(before, after) - d(before, first) - d(last, after)
            rest_rows = [0, *(q + 1 for q in rest), 0]
        for q in near[seg[0]]:
            k = where.get(q)
            if k is None:
                continue
            runs = (seg, seg[::-1]) if size > 1 else (seg,)
            for at in (k, k + 1):
                for run in runs:
                    if filtered:
                        x, y = rest_rows[at], rest_rows[at + 1]
                        a, b = run[0] + 1, run[-1] + 1
                        put = d(x, a) + d(b, y) - d(x, y)
                        if cut + put > limit:
                            continue
                    yield Solution(
                        tuple(rest[:at] + run + rest[at:]), sol.driven
                    )
    where = {q: k for k, q in enumerate(order)}
    for q in near[p]:
        k = where[q]
        a, b = sorted((i, k))
        if b - a > 1:
            if filtered:
                # Edges (a, a + 1) and (b, b + 1) become (a, b) and
                # (a + 1, b + 1): rows shifted by the depot's.
                ra, ra1 = rows[a + 1], rows[a + 2]
                rb, rb1 = rows[b + 1], rows[b + 2]
                if d(ra, rb) + d(ra1, rb1) - d(ra, ra1) - d(rb, rb1) > limit:
                    continue
            yield Solution(
                tuple(
                    order[: a + 1]
                    + order[a + 1 : b + 1][::-1]
                    + order[b + 1 :]
                ),
                sol.driven,
            )
