"""How far the committed ``best`` plans on type A road scenarios are from
what one flight to each arm's tip can save, and from the arm bound
(:mod:`uavugv.solvers.arms`), which proves that estimate a lower bound
wherever its conditions hold; with the road suite's gaps to the lower
bound before and with the arm bound.

Usage::

    python benchmarks/road_arms.py [--out data/results/road-arms.md]

The road suite's roads are a Y: a trunk from the depot to a hub and two
straight arms from the hub; on type A the points are the road nodes
(:func:`uavugv.experiments.generate.road_scenario`). The UGV alone drives
the whole Y down and back (``ugv-only``). With the UAV, the UGV turns
back a distance ``D`` short of an arm's tip, at ``T``, and a flight visits
the tip: it takes off and lands on the UGV, ``x1`` and ``x2`` back from
``T``, so it flies ``2 D + x1 + x2 <= R`` (the range), while the UGV
drives ``x1 + x2`` (down to ``T`` and back) and waits for the rest.

- The UGV drives ``2 D`` less: ``2 D / v_g`` saved.
- It waits for nothing when ``x1 + x2 >= 2 D v_g / (v_a - v_g)``, which
  the range allows up to ``D* = R / (2 + 2 v_g / (v_a - v_g))`` (3.97 km
  with the default vehicles). Beyond ``D*`` every metre more saves
  ``2 / v_g`` of drive and costs as much waiting: nothing more to gain.
  A second flight on the same arm does not help either: the tip's flight
  already passes over everything beyond where it takes off.
- Energy: each arm's flight is then a full charge (``3.67 D* = R``). The
  first is the charge the UAV starts with; the second is put back on a
  standing UGV, ``F / rho`` (15.4 min).

So the estimate is ``ugv-only - 2 (2 D* / v_g) + F / rho`` when both arms
reach farther than ``D*`` beyond where the UGV must go anyway. It assumes
arms so far apart that no flight serves two of them, and the depot too
far for a recharge there mid-mission: true of the large scenarios (arms
13-25 km, trunk 5-19 km), not of every smaller one, where ``best`` beats
the estimate by flying from one arm to the other.

The arm bound (:mod:`uavugv.solvers.arms`) proves the drive part of this
for any plan: wherever an arm is longer than ``R (1 + v_g / v_a) / 2``
(10.6 km) and the rest of the road, the depot with it, lies that far from
its tip, the UGV drives the whole road twice but for ``c R = 2 D* /
v_g`` at most on each such arm (it is 0 where no arm qualifies). It
does not charge the UGV for the second flight's recharge, which a plan
may take at the depot while the UGV drives elsewhere, so where both arms
qualify it lies ``F / rho`` below the estimate. The last table weighs
every road plan of the committed benchmark against its bound then
(``lower_bound_min``) and against the bound of today's code, the arm
bound included.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from uavugv.experiments.suites import load
from uavugv.model.vehicles import UAV, UGV
from uavugv.solvers.bounds import mission_lower_bound

ROOT = Path(__file__).resolve().parents[1]


def arms(scenario) -> tuple[list[float], float]:
    """The two arms' lengths and the distance between their tips, m: the
    road's nodes are the trunk's, then each arm's (``road_scenario``),
    the hub the trunk's last node."""
    nodes = scenario.road.nodes
    per = (len(nodes) + 2) // 3
    hub = nodes[per - 1]
    tips = (nodes[2 * per - 2], nodes[-1])
    lengths = [float(np.hypot(*(tip - hub))) for tip in tips]
    return lengths, float(np.hypot(*(tips[0] - tips[1])))


def one_flight_an_arm(ugv_only: float, uav: UAV, ugv: UGV) -> float:
    """The estimate of the module docstring, s, from the UGV-alone
    mission ``ugv_only``, s."""
    v_a, v_g = uav.speed, ugv.speed
    turn = uav.range / (2 + 2 * v_g / (v_a - v_g))  # D*
    recharge = uav.usable_energy / uav.recharge.power
    return ugv_only - 2 * (2 * turn / v_g) + recharge


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--out", type=Path, default=ROOT / "data/results/road-arms.md"
    )
    args = parser.parse_args()
    uav, ugv = UAV(), UGV()
    table = (ROOT / "data/results/benchmark.csv").read_text()
    rows = list(csv.DictReader(table.splitlines()))
    road = [
        r
        for r in rows
        if r["suite"] == "road"
        and r["fleet"] == "1x1c1"
        and r["recharge"] == "rate"
        and r["mission_time_min"]  # type B: no UGV-alone mission
    ]
    mission = {
        (r["scale"], r["scenario"], r["method"]): 60
        * float(r["mission_time_min"])
        for r in road
    }
    then = {
        (r["scale"], r["scenario"]): 60 * float(r["lower_bound_min"])
        for r in road
        if r["method"] == "best"
    }
    scenarios = {
        key: load(ROOT / f"data/scenarios/road/{key[1]}.json") for key in then
    }
    now = {
        key: mission_lower_bound(s, uav, ugv) for key, s in scenarios.items()
    }
    lines = [
        "# Type A roads: `best` against one flight to each arm's tip",
        "",
        "Written by `benchmarks/road_arms.py` from the committed benchmark"
        " (rate model); the estimate is the script's docstring's, the arm"
        " bound `uavugv.solvers.arms`'s (n/a where no arm qualifies),"
        " minutes.",
        "",
        "| scenario | arms (km) | tips apart (km) | ugv-only | estimate "
        "| arm bound | best | best - estimate |",
        "|---|---|---|---|---|---|---|---|",
    ]
    kept = []
    for scale in ("small", "medium", "large"):
        for k in (1, 3, 5, 7, 9):
            name = f"{scale}-{k:02d}"
            s = scenarios[(scale, name)]
            alone = mission[(scale, name, "ugv-only")]
            best = mission[(scale, name, "best")]
            guess = one_flight_an_arm(alone, uav, ugv)
            lengths, apart = arms(s)
            kept.append((apart, best, guess))
            both = " / ".join(f"{a / 1000:.1f}" for a in lengths)
            proved = now[(scale, name)].arms
            bound = f"{proved / 60:.1f}" if proved > 0 else "n/a"
            lines.append(
                f"| road {name} | {both} | {apart / 1000:.1f} | "
                f"{alone / 60:.1f} | "
                f"{guess / 60:.1f} | {bound} | {best / 60:.1f} | "
                f"{(best - guess) / 60:+.1f} |"
            )
    apart_far = [
        (best, guess) for apart, best, guess in kept if apart > uav.range
    ]
    if apart_far:
        mean = np.mean(apart_far, axis=0) / 60
        lines += [
            "",
            f"Where the tips lie farther apart than the UAV's range "
            f"({uav.range / 1000:.2f} km; {len(apart_far)} scenarios), "
            f"`best` is {max(b - g for b, g in apart_far) / 60:+.1f} min "
            f"at most from the estimate; means: `best` {mean[0]:.1f}, "
            f"estimate {mean[1]:.1f} min.",
        ]
    lines += ["", *_gaps(mission, then, now)]
    args.out.write_text("\n".join(lines) + "\n")
    print(args.out)


def _gaps(mission, then, now) -> list[str]:
    """The mean gap of ``best`` to the lower bound per scale and road type:
    the committed benchmark's bound (``then``) and today's (``now``)."""
    out = [
        "## Gap of `best` to the lower bound, road suite",
        "",
        "Mean over the five scenarios of each type (A: 01, 03, ...; B: 02,"
        " 04, ...), %: the committed benchmark's bound, and the bound"
        " today (the arm bound included); the largest gap in brackets.",
        "",
        "| scale | type | benchmark's bound | today's bound |",
        "|---|---|---|---|",
    ]
    for scale in ("small", "medium", "large"):
        for kind, first in (("A", 1), ("B", 2)):
            keys = [(scale, f"{scale}-{k:02d}") for k in range(first, 11, 2)]
            cells = []
            for bound in (
                lambda key: then[key],
                lambda key: now[key].bound,
            ):
                gaps = [
                    100 * (1 - bound(key) / mission[(*key, "best")])
                    for key in keys
                ]
                cells.append(f"{np.mean(gaps):.1f} ({max(gaps):.1f})")
            out.append(f"| {scale} | {kind} | {cells[0]} | {cells[1]} |")
    return out


if __name__ == "__main__":
    main()
