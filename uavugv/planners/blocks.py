"""A one-UAV mission flown by several UAVs in turn or in blocks (two of
the ways of :mod:`uavugv.planners.pairs`, replayed the same way): in turn,
each flight by the next UAV, landing where it is next needed; in blocks,
as many consecutive flights at once as there are chargers (or UAVs),
launched and landing together where their batteries allow, so that they
fly and charge side by side."""

from __future__ import annotations

import numpy as np

from ..model.geometry import polyline_length
from ..model.legs import Leg, Point
from ..model.vehicles import UAV
from .pairs import Flight, Sortie, share


def fly_in_blocks(
    points: np.ndarray,
    depot: Point,
    uav_legs,
    ugv_legs,
    uavs: list[UAV],
    chargers: int,
    ugv_id: str,
    block: int | None = None,
) -> tuple[list[tuple[Leg, ...]], tuple[Leg, ...]] | None:
    """The flights of a one-UAV mission flown in blocks: ``block``
    consecutive flights (default ``min(k, chargers)``) at once, flight
    ``i`` of block ``j`` by UAV ``(j * block + i) mod k``.

    Each flight of a block is launched where the block's first one was
    and lands where its last one did, if its UAV's battery reaches that
    far; else it keeps its own launch, or its own landing place, or both
    (in that order). The UAVs of a block then fly side by side while the
    UGV drives the block's moves without standing between them, and land
    together, to charge side by side: with ``block`` chargers a block
    costs the UGV about one flight's charge where the one-UAV mission
    stood for ``block``, which is the mission of a UAV that charges
    ``block`` times as fast.

    Returns
    -------
    tuple or None
        Each UAV's legs and the UGV's legs; ``None`` where the mission's
        flights are not anchored to the UGV's stands, a flight does not
        fit its UAV's battery or a UAV is wanted while still in the air.
    """
    k = len(uavs)
    size = max(1, min(k, chargers) if block is None else min(block, k))

    def who_flies(stands, _drives, flights):
        placed: list[tuple[Flight, Sortie]] = []
        for j in range(0, len(flights), size):
            group = flights[j : j + size]
            first, final = group[0].launch, group[-1].land
            for i, f in enumerate(group):
                who = (j + i) % k
                coords = _coords(points, f.visits)
                for launch, land in (
                    (first, final),
                    (f.launch, final),
                    (first, f.land),
                    (f.launch, f.land),
                ):
                    path = (stands[launch].at, *coords, stands[land].at)
                    if _fits(uavs[who], path):
                        placed.append(
                            (
                                Flight(launch, land, f.visits),
                                Sortie(who, land, f.visits, path),
                            )
                        )
                        break
                else:
                    return None
        # The replay takes the flights in the order the UGV reaches their
        # launches (a block's later flights now leave with its first).
        placed.sort(key=lambda fs: fs[0].launch)
        sorties = [s for _, s in placed]
        return [f for f, _ in placed], lambda _f, n, _r: [sorties[n]]

    return share(who_flies, uav_legs, ugv_legs, uavs, chargers, ugv_id, depot)


def fly_in_turn(
    points: np.ndarray,
    depot: Point,
    uav_legs,
    ugv_legs,
    uavs: list[UAV],
    chargers: int,
    ugv_id: str,
) -> tuple[list[tuple[Leg, ...]], tuple[Leg, ...]] | None:
    """The flights of a one-UAV mission flown by ``uavs`` in turn: flight
    ``n`` by UAV ``n mod k``, which lands, not where the one UAV landed,
    but where it is next needed (where flight ``n + k`` is launched) if
    its battery reaches that far, else as far along the UGV's route as it
    does. Each UAV then has ``k`` of the UGV's moves for each flight: the
    mission to share is one planned for a UAV ``k`` times as fast.
    """

    def who_flies(stands, _drives, flights):
        return flights, lambda f, n, _r: _next_uav(
            points, uavs, stands, flights, f, n
        )

    return share(who_flies, uav_legs, ugv_legs, uavs, chargers, ugv_id, depot)


def _next_uav(points, uavs, stands, flights, f: Flight, n: int):
    """The sortie of flight ``n`` flown in turn, by UAV ``n mod k``."""
    k = len(uavs)
    here = stands[f.launch].at
    coords = _coords(points, f.visits)
    nxt = flights[n + k].launch if n + k < len(flights) else f.land
    for land in range(max(nxt, f.land), f.land - 1, -1):
        path = (here, *coords, stands[land].at)
        if _fits(uavs[n % k], path):
            return [Sortie(n % k, land, f.visits, path)]
    return None


def _coords(points: np.ndarray, visits) -> list[Point]:
    """The places of a flight's ``visits``, in order."""
    return [tuple(map(float, p)) for p in points[list(visits)]]


def _fits(uav: UAV, path) -> bool:
    """Whether ``uav`` flies ``path`` on its usable battery (a part in a
    billion spare, for rounding)."""
    energy = uav.power * polyline_length(path) / uav.speed
    return energy <= uav.usable_energy * (1 - 1e-9)
