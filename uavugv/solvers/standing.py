"""The standing bound: a lower bound on the mission time of one UAV and one
UGV that charges the UGV for the time it stands still while the UAV
recharges on it.

The tour bound of :mod:`uavugv.solvers.bounds` lets the UGV drive the whole
mission while the UAV flies, as if every recharge were free for the UGV.
It is not: the UAV recharges only on a UGV that stands still, or at the
depot. The depot is the catch (a UAV that recharges there costs the UGV
nothing), and this bound handles it by looking only at what lies outside a
disk around the depot, where depot energy cannot reach cheaply.

Notation: ``v_a``, ``P``, ``F`` the UAV's speed, power and usable energy,
``rho`` its fastest recharge (W), ``R = v_a F / P`` its range, ``v_g`` the
UGV's speed; ``D`` the closed disk of radius ``s <= R / 2`` around the
depot.

**The far tour.** Contract ``D`` to one node ``o``: the distance between
two places outside ``D`` becomes ``min(|pq|, (|p| - s) + (|q| - s))``
(``|p|`` the distance to the depot), the length of a path becomes the
length of its part outside ``D``. Let ``H`` be Held and Karp's bound on
the shortest closed tour through ``o`` and the points outside ``D`` in
this metric (:func:`contracted_tour_bound`). Take the UGV's closed walk
and the UAV's flights, both contracted. Every point outside ``D`` lies on
one of them (a point the UAV visits riding, the UGV visits). The UGV's
walk is closed; a flight runs from a take-off to a landing, each at the
depot (``o``) or on the UGV, so the odd-degree nodes are the flights'
ends, and the UAV's stays between consecutive flights (on the UGV: in
place, or riding; at the depot: in place) join them in pairs. Adding the
rides gives a connected graph with even degrees, hence a closed tour
through every far point no longer than its length::

    H <= g_out + f_out + r_out

with ``g_out`` the UGV's drive outside ``D``, ``f_out`` and ``r_out`` the
UAV's flight and ride outside ``D``.

**Time.** The UGV drives ``g = g_in + g_out`` and stands ``st``:
``g / v_g + st <= T``. The UAV recharges on the UGV for ``t_g``, only
while it stands (``t_g <= st``), at the depot for ``t_d``; it flies
``f_in + f_out`` at ``v_a`` and rides ``r_in + r_out`` at ``v_g``:
``(f_in + f_out) / v_a + (r_in + r_out) / v_g + t_g + t_d <= T``. Rides
are UGV drive: ``g_out >= r_out``, ``g_in >= r_in``.

**Crossings.** A UGV that leaves ``D`` drives at least ``s`` out to its
rim and ``s`` back: ``g_in >= 2 s`` (here and below ``s`` is counted a
metre short, the tolerance within which a place is the depot). Split the
UAV's trajectory at its recharges at the depot into excursions, each from
the depot to the depot; let ``n`` count those that leave ``D``. Each of
these travels at least ``2 s`` inside ``D``: ``f_in + r_in >= 2 s n``
(``f_in, r_in`` count the inside travel of these excursions only).

**Energy.** An excursion starts with at most ``F`` and takes no more than
that and its recharges on the UGV: ``P (f_in + f_out) / v_a <= n F + rho
t_g``. Over the whole mission the UAV draws no more than its first charge
and every recharge: ``P (f_in + f_out) / v_a <= F + rho (t_d + t_g)``.

Every feasible plan gives values that satisfy all of this, so its mission
time is at least the least ``T`` of the linear program "minimise ``T``
subject to the above and ``g_out + f_out + r_out >= H``", solved for each
case of which vehicles leave ``D`` (a vehicle that stays has nothing
outside and no crossing; a UAV that leaves has ``n >= 1``; with ``H > 0``
one of them leaves) and the least of the three taken. The crossings are
what depot energy costs: with ``2 s`` a good part of ``R``, an excursion
powered from the depot spends much of its charge getting out of ``D`` and
back, so the far tour must be flown with recharges on a standing UGV, or
ridden. The bound is
the best over a few radii ``s`` (:data:`RADII`, fractions of the coverage
radius ``R / 2``), each valid.

**What the UGV must drive and the UAV must fly.** Two more facts hold
for every plan. The UGV's way passes within the coverage radius of every
point, so it drives at least the reach bound's walk ``W``
(:mod:`uavugv.solvers.reach`): ``g_in + g_out >= W``. A point off the
road more than a metre outside ``D`` is visited in flight (within a metre
of it), by an excursion that leaves ``D``, and each of its two flight
segments is at least its distance to the road or to another off-road
point, less two metres: ``f_in + f_out >= D_off``, the off-road flight
of those points (:func:`~uavugv.solvers.bounds.off_road_flight`). With
both, the drive the UAV's reach forces on the UGV and the standing its
flights force on it are counted together, where the bounds apart take the
larger: on a road with long dead ends and targets beside it, both are
large.

**Fleets.** With ``k`` UAVs and ``m`` UGVs, at most ``c`` UAVs charging
and ``a`` riding on one UGV at once, write each quantity above per
vehicle and sum: every UGV's drive and standing fit in ``T``, so ``g /
v_g + st <= m T`` (``g``, ``st`` the UGVs' sums); every UAV's flight,
rides and recharges fit in ``T``, so their sums fit in ``k T``. A UAV
charges on a UGV only while that UGV stands and at most ``min(c, k)`` at
once, so ``t_g <= min(c, k) st``; at most ``min(a, k)`` ride at once, so
``r_out <= min(a, k) g_out`` and ``r_in <= min(a, k) g_in``. Every
vehicle's closed walk (a UAV's flights, rides and stays are one) passes
through the depot, so their union is connected and its degrees even: the
far tour is still ``H <= g_out + f_out + r_out``, now sums, and so are
the drive ``W`` and the flight ``D_off``. The
crossings hold for the sums (``n`` counts every UAV's excursions), and a
UGV that leaves still puts ``2 s`` in ``g_in``. The energy bounds sum to
``P f / v_a <= n F + rho t_g`` and ``P f / v_a <= k F + rho (t_d +
t_g)``. Different UAVs are bounded by the fleet's best: its fastest
speed, least energy per metre, most usable energy and fastest recharge;
different UGVs by the fastest. With one UAV and one UGV this is the
program above, coefficient for coefficient.

OR-Tools' GLOP solves the programs (each is tiny); the answer is lowered
by a millionth for the solver's tolerances, and a program it does not
solve to optimality gives no bound (0).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from ortools.linear_solver import pywraplp

from ..model.geometry import SAME_PLACE, distance_matrix
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV
from .held_karp import contracted_ascent

#: The disk radii tried, as fractions of the UAV's coverage radius (half
#: its range). Around a quarter, a depot-powered excursion loses as much to
#: its crossings as a ride would cost; the others cover scenarios whose
#: points crowd the depot or lie far from it.
RADII = (0.2, 0.25, 0.3, 0.35)

#: The share by which a program's answer is lowered (solver tolerances).
TOLERANCE = 1e-6


def contracted_tour_bound(scenario: Scenario, radius: float) -> float:
    """Held and Karp's bound on the shortest tour through the points farther
    than ``radius`` from the depot, with the disk of that radius around the
    depot contracted to one node (module docstring, "The far tour"), m."""
    rel = scenario.points - np.asarray(scenario.depot, dtype=float)
    reach = np.hypot(rel[:, 0], rel[:, 1])
    outside = reach > radius
    far, gap = scenario.points[outside], reach[outside] - radius
    return contracted_ascent(distance_matrix(far), gap)


def standing_time(
    far_tour: float,
    radius: float,
    uav: UAV,
    ugv: UGV,
    rate: float,
    time_limit: float = 5.0,
    fleet: Crew | None = None,
    walk: float = 0.0,
    flown: float = 0.0,
) -> float:
    """The least mission time of the linear program of the module docstring
    for a far tour bound ``far_tour`` (m) around a disk of ``radius`` (m),
    s; ``rate`` is the UAV's fastest recharge, W; ``fleet`` the numbers of
    a fleet's vehicles (default: one UAV and one UGV); ``walk`` and
    ``flown`` the least the UGVs drive and the UAVs fly outside the disk's
    excursions (``W`` and ``D_off``), m."""
    if far_tour <= 0 and walk <= 0 and flown <= 0:
        return 0.0
    crew = fleet or Crew()
    # Which vehicles leave the disk (UAV, UGV): with a far tour to cover,
    # one of them does.
    cases = ((True, True), (True, False), (False, True))
    if far_tour <= 0:
        cases += ((False, False),)
    if flown > 0:
        # An off-road point outside the disk is flown to: the UAV leaves.
        cases = tuple(c for c in cases if c[0])
    need = (far_tour, walk, flown)
    answers = [
        _least_time(need, radius, uav, ugv, rate, *leave, time_limit, crew)
        for leave in cases
    ]
    return max(0.0, min(answers)) * (1 - TOLERANCE)


@dataclass(frozen=True)
class Crew:
    """How many vehicles a fleet has (module docstring, "Fleets").

    Attributes
    ----------
    uavs, ugvs
        ``k`` and ``m``.
    chargers, carry
        The most UAVs one UGV charges, and carries, at once.
    """

    uavs: int = 1
    ugvs: int = 1
    chargers: int = 1
    carry: int = 1


def _least_time(
    need,
    radius,
    uav,
    ugv,
    rate,
    uav_leaves,
    ugv_leaves,
    time_limit,
    crew: Crew,
) -> float:
    far_tour, walk, flown = need
    solver = pywraplp.Solver.CreateSolver("GLOP")
    solver.SetTimeLimit(int(time_limit * 1000))
    inf = solver.infinity()

    def var(name, upper=inf, lower=0.0):
        return solver.NumVar(lower, upper, name)

    T, st, tg, td = var("T"), var("st"), var("tg"), var("td")
    g_in, g_out = var("g_in"), var("g_out", inf if ugv_leaves else 0.0)
    outside = inf if uav_leaves else 0.0
    f_in, f_out = var("f_in", outside), var("f_out", outside)
    r_in = var("r_in", outside)
    r_out = var("r_out", outside if ugv_leaves else 0.0)
    n = var("n", outside, 1.0 if uav_leaves else 0.0)
    va, vg, power, energy = uav.speed, ugv.speed, uav.power, uav.usable_energy
    k, m = crew.uavs, crew.ugvs
    charging = min(crew.chargers, k)
    riding = min(crew.carry, k)
    flight = (f_in + f_out) * (1 / va)
    # With one UAV and one UGV every factor below is 1 (the program of
    # the module docstring, the same coefficients).
    solver.Add((g_in + g_out) * (1 / vg) + st <= T * m)
    solver.Add(tg <= st * charging)
    solver.Add(flight + (r_in + r_out) * (1 / vg) + tg + td <= T * k)
    solver.Add(g_out * riding >= r_out)
    solver.Add(g_in * riding >= r_in)
    # "At the depot" is within SAME_PLACE of it: each crossing of the disk
    # is counted from that far out.
    crossing = 2 * max(0.0, radius - SAME_PLACE)
    if ugv_leaves:
        solver.Add(g_in >= crossing)
    solver.Add(f_in + r_in >= crossing * n)
    solver.Add(flight * power <= n * energy + rate * tg)
    solver.Add(flight * power <= energy * k + rate * (td + tg))
    solver.Add(g_out + f_out + r_out >= far_tour)
    if walk > 0:
        solver.Add(g_in + g_out >= walk)
    if flown > 0:
        solver.Add(f_in + f_out >= flown)
    solver.Minimize(T)
    if solver.Solve() != pywraplp.Solver.OPTIMAL:
        return 0.0
    return T.solution_value()


def standing_bound(
    scenario: Scenario,
    uav: UAV,
    ugv: UGV,
    rate: float,
    fleet: Crew | None = None,
    walk: float = 0.0,
    flown: Callable[[float], float] | None = None,
) -> float:
    """The standing bound (module docstring), s: the best over
    :data:`RADII`; 0 for a scenario without points. ``fleet``: the numbers
    of a fleet's vehicles, ``uav`` and ``ugv`` then its best ("Fleets");
    ``walk`` the least the UGVs drive (``W``, m); ``flown(s)`` the least the
    UAVs fly to the off-road points farther than ``s`` from the depot
    (``D_off``, m; default none)."""
    if scenario.n_points == 0:
        return 0.0
    best = 0.0
    for fraction in RADII:
        radius = fraction * uav.coverage_radius
        far = contracted_tour_bound(scenario, radius)
        least = standing_time(
            far,
            radius,
            uav,
            ugv,
            rate,
            fleet=fleet,
            walk=walk,
            flown=flown(radius) if flown else 0.0,
        )
        best = max(best, least)
    return best
