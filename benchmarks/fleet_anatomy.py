"""Where a fleet's mission time goes: the UGV's drive and standing, the
UAVs' flight and recharges, in the fleet benchmark's plans on one UGV.

Usage::

    python benchmarks/fleet_anatomy.py [--out data/results/fleet-anatomy.md]

A UAV recharges only on a standing UGV, so on one UGV the mission is the
UGV's drive plus its standing, and with ``c`` chargers the UGV stands at
least the UAVs' recharge time over ``c``. This reads the plan of each row
of the fleet benchmark's CSVs (``data/results/fleets*.csv``, method
``best``, one UGV) whose file is on disk (plan files are not committed:
each is the latest run's of its cell, as ``bench_fleets.py`` writes them),
and writes, per suite, scale and fleet, the means of each part next to
one UAV's on the same scenarios.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path
from statistics import mean

from uavugv.model.fleet import FleetPlan
from uavugv.model.legs import Mode
from uavugv.model.mission import load_plan

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "data" / "results"
PARTS = ("mission", "drive", "standing", "flight", "recharge")


def parts(path: Path) -> dict[str, float]:
    """A one-UGV plan's mission time and its parts, min: the UGV's drive
    and standing, the UAVs' flight (the plan's metrics, summed over its
    UAVs) and recharges."""
    plan = load_plan(path)
    if isinstance(plan, FleetPlan):
        if plan.fleet.m != 1:
            raise ValueError(f"{path.name}: one UGV expected")
        uavs = [plan.legs[vid] for vid in plan.fleet.uav_ids]
    else:
        uavs = [plan.uav_legs]
    m = plan.metrics
    recharge = sum(
        leg.duration for t in uavs for leg in t if leg.mode == Mode.RECHARGE
    )
    return {
        "mission": m.mission_time / 60,
        "drive": m.ugv_drive_time / 60,
        "standing": m.ugv_wait_time / 60,
        "flight": m.uav_flight_time / 60,
        "recharge": recharge / 60,
    }


def cells(files) -> dict[tuple[str, str, str], dict[str, dict]]:
    """``{(suite, scale, fleet): {scenario: parts}}`` of every ``best``
    row on one UGV whose plan file exists (each file read once)."""
    out: dict[tuple[str, str, str], dict[str, dict]] = {}
    for csv_path in files:
        with open(csv_path, newline="") as f:
            for row in csv.DictReader(f):
                fleet = row["fleet"]
                path = RESULTS / row["plan"] if row["plan"] else None
                if (
                    row["method"] != "best"
                    or "x1c" not in fleet
                    or row["valid"] != "True"
                    or path is None
                    or not path.is_file()
                ):
                    continue
                key = (row["suite"], row["scale"], fleet)
                out.setdefault(key, {})[row["scenario"]] = parts(path)
    return out


def table(found) -> list[str]:
    """The markdown rows: each fleet's means next to one UAV's on the
    same scenarios."""
    lines = [
        "| suite | scale | fleet | plans | mission | UGV drive "
        "| UGV standing | UAV flight | recharges | one UAV: mission "
        "| drive | standing |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for (suite, scale, fleet), plans in sorted(found.items()):
        one = found.get((suite, scale, "1x1c1"), {})
        common = sorted(set(plans) & set(one))
        if fleet == "1x1c1" or not common:
            continue
        ours = [mean(plans[s][p] for s in common) for p in PARTS]
        alone = [mean(one[s][p] for s in common) for p in PARTS[:3]]
        cells_ = [f"{x:.1f}" for x in (*ours, *alone)]
        lines.append(
            f"| {suite} | {scale} | {fleet} | {len(common)} | "
            + " | ".join(cells_)
            + " |"
        )
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(RESULTS / "fleet-anatomy.md"))
    args = parser.parse_args()
    files = sorted(RESULTS.glob("fleets*.csv"))
    found = cells(files)
    text = [
        "# Where a fleet's mission time goes (one UGV)",
        "",
        "Written by `benchmarks/fleet_anatomy.py` from the plans of the "
        "fleet benchmark's rows (`best`, one UGV) whose files were on disk "
        "(each the latest run of its cell). Means over the scenarios "
        "planned with both the fleet and one UAV, min; flight and "
        "recharges are summed over the UAVs. A fleet `KxMcC` is K UAVs, "
        "M UGVs, C chargers per UGV.",
        "",
        *table(found),
        "",
        "A UAV recharges only on a standing UGV, so on one UGV the mission "
        "is the UGV's drive plus its standing (the last vehicle home is "
        "the UGV), and with C chargers the UGV stands at least the "
        "recharges over C.",
        "",
    ]
    Path(args.out).write_text("\n".join(text))


if __name__ == "__main__":
    main()
