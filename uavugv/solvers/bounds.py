"""A valid lower bound on the mission time of any feasible plan.

``mission_lower_bound(scenario, uav, ugv)`` is the largest of three bounds,
each valid for every feasible plan (both vehicles start and end at the
depot, every point is visited, the UAV flies straight at ``v_a`` drawing
``P``, recharges only landed, at most at rate ``rho``).

Notation: ``F_u`` the UAV's usable energy, ``rho`` the recharge rate (the
rate model's power; for the constant model capacity / time, since a
recharge of at least that time puts back at most a full battery).

**Farthest point.** Every point is visited by the UAV or by the UGV. The
UAV needs at least ``2 d / v_a`` to reach a point at distance ``d`` from
the depot and come back; the UGV at least ``2 d_g / v_g`` (``d_g`` its
shortest driving distance; infinite off the road). So T >= max over
points of min(2 d / v_a, 2 d_g / v_g).

**UAV work.** If the UAV flies for ``tau_f`` in all, it recharges for at
least ``tau_r >= (P tau_f - F_u) / rho`` (it starts full) and cannot fly
while recharging, so ``T >= tau_f + max(0, (P tau_f - F_u) / rho)``. On a
road network the points off the road only the UAV can visit: each lies on
a stretch of the UAV's path that leaves the road and comes back, so two
edges of that path meet at the point. Give each point its two edge ends:
an edge to the road (or to a place on it: the UGV stands only there) is
the point's alone and at least its distance to the road; an edge between
two off-road points is shared, half of it to each, and each half at
least half their distance. So each point's two cheapest ends (its
distance to the road, twice, or half its distance to another off-road
point), summed over the off-road points, are at most the UAV's flown
distance (:func:`off_road_flight`; a visit counts within a metre of the
point, so every distance is taken two metres short).

**Tour.** The UAV's trajectory (its flights and its rides on the UGV) and
the UGV's are closed walks from the depot, so their union is a connected
Eulerian multigraph through the depot and every point: it contains a
closed tour through all of them, of length at most L_f + L_r + L_g (flown,
ridden, driven), hence L_f + L_r + L_g >= TSP* >= B, Held and Karp's
bound (:func:`held_karp_bound`: minimum 1-trees, a spanning tree of all
nodes but the depot plus the depot's two shortest edges, under node
penalties raised by subgradient ascent; any penalties give a valid bound;
Euclidean lengths, which road paths can only exceed). The UGV drives at
most ``v_g T``; the UAV flies ``tau_f``, rides ``tau_c`` at the UGV's
speed and recharges ``tau_r``, with ``tau_f + tau_c + tau_r <= T`` and
``P tau_f <= F_u + rho tau_r``. A second of flight with its recharge
covers ``v_a / (1 + P / rho)``, a second of riding ``v_g``; where flying
covers more (6.1 against 4.6 m/s by default), the UAV's share is at most
``v_a (T + F_u / rho) / (1 + P / rho)`` (all its time flying or
recharging; within its first charge, ``T <= F_u / P``, it is ``v_a T``,
no more than that), so

    B <= v_g T + v_a (T + F_u / rho) / (1 + P / rho),

which solved for T gives the bound. (A UAV that covers less flying than
riding, possible in a fleet of unlike vehicles, is counted at the best of
its ways to spend the mission: riding it all, its first charge flown and
then riding, or flying and recharging.)

**Standing.** For one UAV and one UGV, the larger of these and the
standing bound (:mod:`uavugv.solvers.standing`), which charges the UGV
for the time it stands while the UAV recharges on it, also counting the
drive the reach bound's walk forces on the UGV and the off-road flight.

**Reach.** And the reach bound (:mod:`uavugv.solvers.reach`): every point
lies within half a UAV's range of a UGV's way, which on a road network
with far-flung points makes the UGVs drive far.

**Arms.** For one UAV and one UGV on a tree-shaped road, also the arm
bound (:mod:`uavugv.solvers.arms`): the UGV drives the tree twice but for
the far ends of its straight arms, and a flight of ``l`` saves it at most
``l (1 / v_g - 1 / v_a)`` there.

**Subtree.** For one UAV and one UGV on a tree-shaped road, also the
subtree bound (:mod:`uavugv.solvers.subtree`): the UGV drives the part of
the road it uses at least twice, and the UAV flies, with its recharges,
at least a tour through every point off that part, the part contracted
to one node; the least over every part the UGV could use.
"""

from __future__ import annotations

import numpy as np

from ..model.geometry import SAME_PLACE, distance_matrix, distance_to_segments
from ..model.ground import Ground
from ..model.info import LowerBound
from ..model.scenario import Scenario
from ..model.vehicles import UAV, UGV, RechargeModel
from .arms import arm_bound
from .held_karp import ascent_steps, held_karp_ascent
from .reach import reach_walk, walk_time
from .standing import Crew, standing_bound
from .subtree import subtree_bound


def held_karp_bound(xy: np.ndarray, iterations: int = 150) -> float:
    """Held and Karp's bound on the shortest closed tour through ``xy``,
    m (:func:`~uavugv.solvers.held_karp.held_karp_ascent` on the Euclidean
    distances, the depot ``xy[0]`` the special node)."""
    n = len(xy)
    if n <= 2:
        return 0.0 if n < 2 else 2 * float(distance_matrix(xy)[0, 1])
    return held_karp_ascent(distance_matrix(xy), iterations)


def distance_to_road(points: np.ndarray, road) -> np.ndarray:
    """(n,) distance from each point to the nearest road edge, m."""
    if not len(road.edges):
        return distance_matrix(points, road.nodes).min(axis=1)
    a = road.nodes[road.edges[:, 0]]
    b = road.nodes[road.edges[:, 1]]
    return distance_to_segments(points, a, b)


def off_road_flight(scenario: Scenario, beyond: float = 0.0) -> float:
    """A lower bound on the UAV's flown distance, m: the points off the
    road network need it (module docstring, "UAV work"); only the points
    farther than ``beyond`` from the depot count, their flight segments
    still ending at any off-road point; 0 on free terrain."""
    road = scenario.road
    if road is None or scenario.n_points == 0:
        return 0.0
    off = scenario.points[scenario.point_nodes < 0]
    far = np.hypot(*(off - np.asarray(scenario.depot)).T) > beyond
    if not far.any():
        return 0.0
    to_road = distance_to_road(off[far], road)
    near = distance_matrix(off[far], off)
    # A point's own column: its distance to itself is no segment.
    near[np.arange(len(to_road)), np.flatnonzero(far)] = np.inf
    # A segment ends within SAME_PLACE of each point it visits; one
    # between two points is shared, half to each (module docstring).
    ends = np.column_stack([to_road, to_road, near / 2]) - 2 * SAME_PLACE
    two = np.sort(np.maximum(ends, 0.0), axis=1)[:, :2]
    return float(two.sum())


def mission_lower_bound(scenario: Scenario, uav: UAV, ugv: UGV) -> LowerBound:
    """Lower bounds on the mission time, s (module docstring).

    Returns
    -------
    LowerBound
        ``farthest``, ``work``, ``tour``, ``standing``, ``reach``, ``arms``,
        ``subtree`` and ``bound`` (their maximum).
    """
    return fleet_lower_bound(scenario, (uav,), (ugv,))


def recharge_rate(uav: UAV) -> float:
    """The most energy a recharge puts back per second, W: the rate
    model's power; for the constant model capacity / time (a recharge of
    at least that time puts back at most a full battery)."""
    if uav.recharge.model == "rate":
        return uav.recharge.power
    return uav.capacity / uav.recharge.time


def fleet_lower_bound(
    scenario: Scenario,
    uavs,
    ugvs,
    standing: bool = True,
    reach: bool = True,
    chargers: int | None = None,
    carry: int | None = None,
) -> LowerBound:
    """The bounds of :func:`mission_lower_bound` for ``k`` UAVs and ``m``
    UGVs, each valid for every feasible fleet plan.

    **Farthest point**: the fastest vehicle of either kind there and back.
    **UAV work**: the off-road flight ``D`` is shared, so some UAV flies at
    least ``D / k``; with the best speed ``v*``, least energy per metre
    ``e*``, most usable energy ``F*`` and fastest recharge ``rho*`` of the
    fleet, that UAV needs ``D / (k v*) + max(0, (e* D / k - F*) / rho*)``.
    **Tour**: the union of every vehicle's closed walk still holds a tour
    through every point, so the sum of what each can cover in ``T`` (the
    UGVs ``v_g T``, each UAV ``v_u (T + F_u / rho_u) / (1 + P_u / rho_u)``)
    is at least Held and Karp's bound ``B``; solved for ``T``.
    **Standing** (only if ``standing``: it solves a few small programs,
    which the fleet planner's division of the points, scoring many
    candidate teams, does without): the standing bound for the fleet
    (:mod:`uavugv.solvers.standing`, "Fleets"), with at most ``chargers``
    UAVs charging and ``carry`` riding on one UGV at once (default: every
    UAV), with the reach bound's walk if ``reach``; 0 otherwise.
    **Reach** (only if ``reach``: it searches the road from every point):
    the reach bound (:mod:`uavugv.solvers.reach`), for any fleet; 0
    otherwise. **Arms** (only if ``reach``, and for one UAV and one UGV:
    its argument follows one UAV's flights): the arm bound
    (:mod:`uavugv.solvers.arms`); 0 otherwise.
    With one UAV and one UGV these are the module docstring's bounds.
    """
    if scenario.n_points == 0:
        return LowerBound(0.0, 0.0, 0.0, 0.0)
    ground = Ground.of(scenario)
    d = np.hypot(*(scenario.points - np.asarray(scenario.depot)).T)
    v_air = max(u.speed for u in uavs)
    v_ground = max(g.speed for g in ugvs)
    by_air = 2 * d / v_air
    by_road = np.full(len(d), np.inf)
    ok = ground.point_sites >= 0
    by_road[ok] = 2 * ground.distances[0, ground.point_sites[ok]] / v_ground
    farthest = float(np.max(np.minimum(by_air, by_road)))
    xy = np.vstack([scenario.depot, scenario.points])
    length = held_karp_bound(xy, iterations=ascent_steps(len(xy)))
    tour = _least_covering_time(length, uavs, ugvs)
    k = len(uavs)
    flight = off_road_flight(scenario) / k / v_air
    per_metre = min(u.power / u.speed for u in uavs)
    most = max(u.usable_energy for u in uavs)
    rho = max(recharge_rate(u) for u in uavs)
    work = flight + max(0.0, (per_metre * flight * v_air - most) / rho)
    walks = reach_walk(scenario, uavs) if reach else (0.0, 0.0)
    stand = 0.0
    if standing:
        crew = Crew(k, len(ugvs), chargers or k, carry or k)
        uav, ugv = _best_of(uavs), _best_of(ugvs)
        stand = standing_bound(
            scenario,
            uav,
            ugv,
            rho,
            fleet=crew,
            walk=walks[0],
            # A point more than SAME_PLACE outside the disk is visited
            # from outside it: by an excursion that leaves the disk.
            flown=lambda radius: off_road_flight(
                scenario, radius + SAME_PLACE
            ),
        )
    drive = walk_time(walks, ugvs)
    arms = subtree = 0.0
    if reach and k == 1 and len(ugvs) == 1:
        arms = arm_bound(scenario, uavs[0], ugvs[0])
        subtree = subtree_bound(scenario, uavs[0], ugvs[0], rho)
    return LowerBound(
        farthest,
        work,
        tour,
        max(farthest, work, tour, stand, drive, arms, subtree),
        stand,
        drive,
        arms,
        subtree,
    )


def _best_of(vehicles):
    """The vehicle itself if they are all alike, else one with the
    fleet's best of each (UAVs: fastest speed, least energy per metre,
    most usable energy, fastest recharge; UGVs: fastest speed), which
    bounds each of them (:mod:`uavugv.solvers.standing`, "Fleets")."""
    first = vehicles[0]
    if all(v == first for v in vehicles):
        return first
    speed = max(v.speed for v in vehicles)
    if isinstance(first, UGV):
        return first.replace(speed=speed)
    per_metre = min(v.power / v.speed for v in vehicles)
    energy = max(v.usable_energy for v in vehicles)
    rate = max(recharge_rate(v) for v in vehicles)
    return UAV(
        speed=speed,
        capacity=energy,
        recharge=RechargeModel("rate", power=rate),
        power_coefficients=(per_metre * speed,),
    )


def _least_covering_time(length: float, uavs, ugvs) -> float:
    """The least ``T`` in which the vehicles can cover a tour of ``length``
    (module docstring, "Tour"), s."""
    driving = sum(g.speed for g in ugvs)
    reach, covered = 0.0, driving
    ride = max(g.speed for g in ugvs)
    unlike = False
    for u in uavs:
        share = 1 + u.power / recharge_rate(u)
        reach += u.speed * u.usable_energy / (recharge_rate(u) * share)
        covered += u.speed / share
        unlike = unlike or u.speed / share < ride
    closed = float(max((length - reach) / covered, 0.0))
    if not unlike:
        return closed

    def cover(t: float) -> float:
        # Each UAV's most: the best vertex of its time split (all riding;
        # its first charge flown, then riding; flying and recharging).
        total = t * driving
        for u in uavs:
            first = min(t, u.endurance)
            share = 1 + u.power / recharge_rate(u)
            most = max(ride * t, u.speed * first + ride * (t - first))
            if t >= u.endurance:
                most = max(
                    most,
                    u.speed * (t + u.usable_energy / recharge_rate(u)) / share,
                )
            total += most
        return total

    # The covered length grows with T: halve the interval (from 0 to the
    # UGVs alone driving the tour) down to a millimetre's worth.
    low, high = 0.0, length / driving
    while high - low > 1e-4:
        mid = (low + high) / 2
        if cover(mid) >= length:
            high = mid
        else:
            low = mid
    return low
