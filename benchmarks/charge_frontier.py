"""How much faster several UAVs on one UGV can be where charging is what
the UGV stands for: one UAV that charges ``c`` times as fast, an
estimate, not a bound.

Usage::

    python benchmarks/charge_frontier.py [--count 10] [--jobs 2]
        [--time-limit 120] [--out data/results/charge-frontier.md]

A UAV charges only on a standing UGV (or at the depot), so a UGV with
``c`` chargers puts back at most ``c`` times the energy one charger does
in the same stand. However many UAVs share it, their flights' energy less
what they start with is put back while the UGV stands: the mission is the
UGV's drive plus at least that energy over ``c rho``. A UAV that charges
``c`` times as fast, planned alone with ``best``, pays exactly that for
its own flights; what it cannot do is fly while another charges, which
saves only the UGV's waits for a landing (the relay,
:mod:`uavugv.planners.relay`). So its mission, less its UGV's waits for
landings, estimates the best ``c`` chargers can do on one UGV; with the
charge instant (``c`` very large) it is the UGV's drive and the waits
alone, what no number of UAVs on that UGV can beat by charging.

The script plans ``best`` on the free suite's large scenarios with the
default UAV charging 2 and 1000 times as fast, and sets them beside the
committed one-UAV and two-UAV plans (``data/results/fleets-free-large.csv``).
"""

from __future__ import annotations

import argparse
import csv
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

from uavugv import plan
from uavugv.experiments.suites import load
from uavugv.model.legs import Mode
from uavugv.model.vehicles import UAV

ROOT = Path(__file__).resolve().parents[1]
#: Charge-rate multiples planned: two chargers, and a charge that is instant.
MULTIPLES = (2.0, 1000.0)
#: The committed fleets set beside them, and the columns of a plan.
FLEETS = ("1x1c1", "2x1c1", "2x1c2")
COLUMNS = ("mission", "drive", "stand", "charge")


def faster_charging(times: float) -> UAV:
    """The default UAV, charging ``times`` as fast (same model)."""
    uav = UAV()
    power = uav.recharge.power * times
    return replace(uav, recharge=replace(uav.recharge, power=power))


def planned(job) -> dict:
    """``best`` on one scenario with one charge multiple: minutes."""
    name, times, time_limit = job
    s = load(ROOT / f"data/scenarios/free/{name}.json")
    p = plan(s, "best", uav=faster_charging(times), time_limit=time_limit)

    def total(legs, mode) -> float:
        return sum(leg.t1 - leg.t0 for leg in legs if leg.mode == mode) / 60

    return {
        "scenario": name,
        "times": times,
        "mission": p.mission_time / 60,
        "drive": total(p.ugv_legs, Mode.DRIVE),
        "stand": total(p.ugv_legs, Mode.WAIT),
        "charge": total(p.uav_legs, Mode.RECHARGE),
    }


def committed() -> dict:
    """The committed ``best`` missions, min, by (scenario, fleet)."""
    path = ROOT / "data/results/fleets-free-large.csv"
    with open(path, newline="") as f:
        return {
            (r["scenario"], r["fleet"]): float(r["mission_time_min"])
            for r in csv.DictReader(f)
            if r["method"] == "best" and r["mission_time_min"]
        }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--time-limit", type=float, default=120.0)
    parser.add_argument(
        "--out", type=Path, default=ROOT / "data/results/charge-frontier.md"
    )
    args = parser.parse_args()
    names = [f"large-{k:02d}" for k in range(1, args.count + 1)]
    jobs = [(n, t, args.time_limit) for n in names for t in MULTIPLES]
    with ProcessPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(planned, jobs))
    by = {(r["scenario"], r["times"]): r for r in rows}
    have = committed()
    lines = [
        "# Free large: one UAV charging faster, against two UAVs",
        "",
        "Written by `benchmarks/charge_frontier.py` (its docstring says "
        "why); `best`, minutes; ``x2``, ``x1000``: the default UAV "
        "charging 2 and 1000 times as fast, alone on the UGV; `1x1c1`, "
        "`2x1c1`, `2x1c2`: the committed fleet benchmark. Stand: the "
        "UGV's standing time, charge: the UAV's charging time in it.",
        "",
        "| scenario | 1x1c1 | 2x1c1 | 2x1c2 | x2 mission | x2 drive "
        "| x2 stand | x2 charge | x1000 mission | x1000 drive "
        "| x1000 stand |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    sums = []
    for n in names:
        fleets = [have.get((n, f), float("nan")) for f in FLEETS]
        two, inst = by[(n, 2.0)], by[(n, 1000.0)]
        cells = [*fleets, *(two[k] for k in COLUMNS), inst["mission"]]
        cells += [inst["drive"], inst["stand"]]
        sums.append(cells)
        lines.append(
            f"| {n} | " + " | ".join(f"{c:.1f}" for c in cells) + " |"
        )
    mean = [sum(col) / len(col) for col in zip(*sums)]
    lines.append("| **mean** | " + " | ".join(f"{c:.1f}" for c in mean) + " |")
    one = mean[0]
    lines += [
        "",
        f"Against one UAV ({one:.1f} min): two UAVs "
        f"{100 * (mean[1] / one - 1):+.1f} % with one charger, "
        f"{100 * (mean[2] / one - 1):+.1f} % with two; one UAV charging "
        f"twice as fast {100 * (mean[3] / one - 1):+.1f} %, and with an "
        f"instant charge {100 * (mean[7] / one - 1):+.1f} %.",
    ]
    args.out.write_text("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
