"""The subproblem E-VRPTW against exhaustive search on tiny cases."""

import itertools
import math

import numpy as np
import pytest

from uavugv import UAV, InfeasibleError, RechargeModel
from uavugv.solvers.sorties import route_time, solve_sorties, sortie_cost


def partitions(items):
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for part in partitions(rest):
        for k in range(len(part)):
            yield [*part[:k], [first, *part[k]], *part[k + 1 :]]
        yield [[first], *part]


def brute_force(origin, dest, coords, drive, uav, origin_sorties):
    """Minimum of the subproblem objective over every set of flights."""
    endurance = uav.endurance
    v = uav.speed

    def best_route(block, start, end):
        best = None
        for perm in itertools.permutations(block):
            f = route_time(start, perm, end, coords, v)
            if f <= endurance and (best is None or f < best[0]):
                best = (f, perm)
        return best

    def cost_of(first, o_list, d_list):
        return sortie_cost(
            first,
            o_list,
            d_list,
            origin=origin,
            destination=dest,
            points=coords,
            drive_time=drive,
            uav=uav,
        )

    best = math.inf
    for part in partitions(list(coords)):
        for first_k in [None, *range(len(part))]:
            first = ()
            if first_k is not None:
                r = best_route(part[first_k], origin, dest)
                if r is None:
                    continue
                first = r[1]
            total = cost_of(first, (), ())
            ok = True
            for k, block in enumerate(part):
                if k == first_k:
                    continue
                options = []
                for base, is_o in ((dest, False), (origin, True)):
                    if is_o and not origin_sorties:
                        continue
                    r = best_route(block, base, base)
                    if r is not None:
                        o = (r[1],) if is_o else ()
                        d = () if is_o else (r[1],)
                        options.append(cost_of((), o, d))
                if not options:
                    ok = False
                    break
                total += min(options)
            if ok:
                best = min(best, total)
    return best


CASES = [
    # (seed, model, origin_sorties, drive_time_s)
    (0, "rate", False, 1200.0),
    (1, "rate", True, 600.0),
    (2, "constant", False, 2000.0),
    (3, "constant", True, 300.0),
    (4, "rate", False, 0.0),
    (5, "rate", True, 3000.0),
]


@pytest.mark.parametrize(("seed", "model", "origin_sorties", "drive"), CASES)
def test_sorties_match_exhaustive_search(seed, model, origin_sorties, drive):
    """OR-Tools finds the exhaustive optimum of the objective on 5 points."""
    rng = np.random.default_rng(seed)
    uav = UAV(recharge=RechargeModel(model))
    origin, dest = (0.0, 0.0), (6000.0, 0.0)
    # Points within reach of D (some also of O), 2-6.5 km from D.
    ang = rng.uniform(0, 2 * np.pi, 5)
    rad = rng.uniform(2000, 6500, 5)
    pts = np.c_[dest[0] + rad * np.cos(ang), rad * np.sin(ang)]
    ids = list(range(10, 15))
    coords = {i: tuple(p) for i, p in zip(ids, pts)}
    result = solve_sorties(
        origin,
        dest,
        pts,
        ids,
        drive_time=drive,
        uav=uav,
        origin_sorties=origin_sorties,
    )
    flown = [
        *result.first,
        *sum(result.origin_sorties, ()),
        *sum(result.sorties, ()),
    ]
    assert sorted(flown) == ids  # every point once, none dropped
    expected = brute_force(origin, dest, coords, drive, uav, origin_sorties)
    assert result.cost == pytest.approx(expected, rel=1e-6)


def test_no_points_is_a_ride():
    """With nothing to visit the UAV rides, costing nothing."""
    result = solve_sorties(
        (0, 0), (20000, 0), np.zeros((0, 2)), [], drive_time=4000, uav=UAV()
    )
    assert result.first == () and result.cost == 0 and result.flights == 0


def test_unreachable_point_is_refused():
    """A point beyond the reach of both stops raises InfeasibleError."""
    with pytest.raises(InfeasibleError, match="point 3"):
        solve_sorties(
            (0, 0),
            (1000, 0),
            np.array([[30000.0, 0]]),
            [3],
            drive_time=200,
            uav=UAV(),
        )


def test_riding_off_refuses_a_long_leg():
    """With riding off, stops farther apart than the range are refused."""
    with pytest.raises(InfeasibleError, match="riding"):
        solve_sorties(
            (0, 0),
            (20000, 0),
            np.zeros((0, 2)),
            [],
            drive_time=4000,
            uav=UAV(),
            allow_ride=False,
        )
