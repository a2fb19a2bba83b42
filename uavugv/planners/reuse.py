"""What a split takes from an earlier one (its *base*): the labels of
every rendezvous before the first entry that differs, and, for a cost
alone, an early stop once the later labels are the base's, all later by
one time shift (:func:`~uavugv.planners.meetings.split` says why both
give the programme's exact answer)."""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from .meetings import Entries


def differ(a: Entries, b: Entries, ka, kb) -> np.ndarray:
    """Where entries ``ka`` of ``a`` and ``kb`` of ``b`` differ."""
    return (
        (a.site_array[ka] != b.site_array[kb])
        | (a.kind_array[ka] != b.kind_array[kb])
        | (a.xy_array[ka] != b.xy_array[kb]).any(axis=1)
    )


def first_change(a: Entries, b: Entries) -> int:
    """The first entry position where ``a`` and ``b`` differ."""
    n = min(len(a.site_array), len(b.site_array))
    k = np.arange(n)
    d = differ(a, b, k, k)
    return int(np.argmax(d)) if d.any() else n


def same_tail(a: Entries, b: Entries, head: int) -> int:
    """How many entries ``a`` and ``b`` share at their ends, counting
    only entries after the first ``head`` of each."""
    na, nb = len(a.site_array), len(b.site_array)
    n = min(na, nb) - head
    if n <= 0:
        return 0
    back = np.arange(1, n + 1)
    d = differ(a, b, na - back, nb - back)
    return int(np.argmax(d)) if d.any() else n


def shifted(here, there, tol=1e-6, times=1):
    """The time by which the labels ``here`` trail the labels ``there``
    if both hold the same fuels in the same order (``None`` if not).

    A label of the one-UAV split is (time, fuel, ...), ``times`` 1; of
    the relay's (:mod:`uavugv.planners.relay`) (time, time, fuel, fuel,
    ...), ``times`` 2."""
    if len(here) != len(there):
        return None
    shift = here[0][0] - there[0][0]
    for a, b in zip(here, there):
        if abs(a[times] - b[times]) > tol or abs(a[0] - b[0] - shift) > tol:
            return None
        if times == 2 and (
            abs(a[3] - b[3]) > tol or abs(a[1] - b[1] - shift) > tol
        ):
            return None
    return shift


class Tail(NamedTuple):
    """The stretch of entries a move left as the base's end: entries from
    ``start`` on are the base's ``offset`` places later, whose fronts are
    ``fronts`` (``None``, ``start`` past the end: no stretch to stop on).
    ``shifts`` holds, for the one split the tail is made for, each
    rendezvous's shift against the base once :func:`settled` has weighed
    it: its labels are final once labelled, and the split asks again for
    most of them at the next rendezvous."""

    start: int
    offset: int = 0
    fronts: dict | None = None
    shifts: dict | None = None


def reuse(e: Entries, base, rendezvous, full: bool, start: tuple):
    """Where the programme starts: (front, first rendezvous to label,
    tail), the fronts before the first change taken from ``base``
    (``split``; ``start`` the depot's label when there is none), and the
    stretch ``e`` shares with the base's end."""
    n = len(e.site)
    if base is None:
        return {0: [start]}, 1, Tail(n)
    m = first_change(base[0], e)
    front = {j: f for j, f in base[1].items() if j < m}
    first = next(
        (jj for jj, j in enumerate(rendezvous) if j >= m), len(rendezvous)
    )
    if full:
        return front, max(first, 1), Tail(n)
    start = n - same_tail(base[0], e, m)
    offset = len(base[0].site) - n
    return front, max(first, 1), Tail(start, offset, base[1], {})


def settled(
    jj, rendezvous, front, tail: Tail, chain_a, window, reach, times=1
):
    """The shift if every rendezvous that the one after ``jj`` can start a
    leg from (``split``'s own ``window`` and ``reach``) lies in the
    stretch ``tail`` shared with the base and holds the base's labels
    there, all later by one shift; else ``None`` (labels with ``times``
    times: :func:`shifted`; each rendezvous weighed once, in
    ``tail.shifts``).
    """
    cum_a, next_a, prev_a = chain_a
    jn = rendezvous[jj + 1]
    la, shift = prev_a[jn - 1], None
    for ii in range(jj, -1, -1):
        i = rendezvous[ii]
        if jn - i > window:
            break
        fa = next_a[i + 1]
        if fa < jn and cum_a[la] - cum_a[fa] > reach:
            break
        if i < tail.start:
            return None
        if i not in tail.shifts:
            tail.shifts[i] = _shift_at(i, front, tail, times)
        moved = tail.shifts[i]
        if moved is _UNLABELLED:
            continue
        if moved is None or (shift is not None and abs(moved - shift) > 1e-6):
            return None
        shift = moved
    return shift


#: A rendezvous unlabelled both here and in the base (no leg starts there).
_UNLABELLED = object()


def _shift_at(i, front, tail: Tail, times):
    """Rendezvous ``i``'s labels against the base's: their shift, ``None``
    if they are not the base's shifted, or the marker for a rendezvous
    unlabelled in both."""
    here, there = front.get(i), tail.fronts.get(i + tail.offset)
    if here is None or there is None:
        return _UNLABELLED if here is there else None
    return shifted(here, there, times=times)
