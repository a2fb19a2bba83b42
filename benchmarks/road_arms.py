"""How far the committed ``best`` plans on type A road scenarios are from
what one flight to each arm's tip can save: an estimate, not a bound.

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
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from uavugv.experiments.suites import load
from uavugv.model.vehicles import UAV, UGV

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
    mission = {
        (r["scale"], r["scenario"], r["method"]): 60
        * float(r["mission_time_min"])
        for r in rows
        if r["suite"] == "road"
        and r["fleet"] == "1x1c1"
        and r["recharge"] == "rate"
        and r["mission_time_min"]  # type B: no UGV-alone mission
    }
    lines = [
        "# Type A roads: `best` against one flight to each arm's tip",
        "",
        "Written by `benchmarks/road_arms.py` from the committed benchmark"
        " (rate model); the estimate is the script's docstring's, minutes.",
        "",
        "| scenario | arms (km) | tips apart (km) | ugv-only | estimate "
        "| best | best - estimate |",
        "|---|---|---|---|---|---|---|",
    ]
    kept = []
    for scale in ("small", "medium", "large"):
        for k in (1, 3, 5, 7, 9):
            name = f"{scale}-{k:02d}"
            s = load(ROOT / f"data/scenarios/road/{name}.json")
            alone = mission[(scale, name, "ugv-only")]
            best = mission[(scale, name, "best")]
            guess = one_flight_an_arm(alone, uav, ugv)
            lengths, apart = arms(s)
            kept.append((apart, best, guess))
            both = " / ".join(f"{a / 1000:.1f}" for a in lengths)
            lines.append(
                f"| road {name} | {both} | {apart / 1000:.1f} | "
                f"{alone / 60:.1f} | "
                f"{guess / 60:.1f} | {best / 60:.1f} | "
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
    args.out.write_text("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
