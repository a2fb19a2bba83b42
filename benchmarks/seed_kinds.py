"""Which starts the meet-anywhere search should run from: the search from
every start alone, and what each rule of picking seeds would have given.

Usage::

    python benchmarks/seed_kinds.py [--peer-scenarios FOLDER] [--jobs 2]
        [--out data/results/seed-kinds.md]

For each road scenario (01-10 at each scale; type A odd, type B even),
and the authors' medium scenario with ``--peer-scenarios``, the search
(:func:`~uavugv.planners.rendezvous.improve` then
:func:`~uavugv.planners.rendezvous.polish`, default budgets, one draw)
runs from each start of :func:`~uavugv.planners.seeds.kinds_of_starts`
and from leapfrog's tour, each alone; every end is built into a plan and
verified. A rule is a set of seeds besides the shortest start (which
every rule searches); its mission is the least end among its seeds, as
:func:`~uavugv.planners.rendezvous.rendezvous` keeps it. The table gives
each rule's mean mission per group and the searches it runs (its
compute, each search costing about the same counted budget).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from uavugv import UAV, UGV
from uavugv.experiments.suites import PEER_VARIABLE, load, make_scenario
from uavugv.model.ground import Ground
from uavugv.planners.leapfrog import leapfrog
from uavugv.planners.meetings import Context, Solution
from uavugv.planners.options import RendezvousOptions, TourOptions
from uavugv.planners.rendezvous import build, improve, polish
from uavugv.planners.seeds import (
    FLOWN,
    FLOWN_ROAD,
    ROAD_FIRST,
    ROAD_FIRST_SORTIES,
    ROAD_SEEDS,
    evaluated,
    kinds_of_starts,
    shortest,
)
from uavugv.verify import verify

ROOT = Path(__file__).resolve().parents[1]

#: Seconds each tour call may take: the tour solver's solution limit ends
#: it first, so the starts are those ``best`` finds.
TOUR_LIMIT = 600.0

#: Each start's label: its kind and direction.
WAYS = ("forwards", "backwards")

#: The rules: a name and the labels of the seeds besides the shortest
#: start. "shipped" is the rule of :func:`~uavugv.planners.seeds.seeds`
#: on a road; "previous" the rule before the road-first seeds.
ROAD_FIRST_LABELS = tuple(
    f"{kind}, {way}" for kind in ROAD_SEEDS for way in WAYS
)
RULES = {
    "shipped": (f"{FLOWN_ROAD}, forwards", *ROAD_FIRST_LABELS),
    "previous": (f"{FLOWN}, forwards", f"{FLOWN_ROAD}, forwards"),
    "road first forwards": (
        f"{FLOWN_ROAD}, forwards",
        f"{ROAD_FIRST}, forwards",
        f"{ROAD_FIRST_SORTIES}, forwards",
    ),
    "without round trips": (
        f"{FLOWN_ROAD}, forwards",
        f"{ROAD_FIRST}, forwards",
        f"{ROAD_FIRST}, backwards",
    ),
    "with round trips": (
        f"{FLOWN_ROAD}, forwards",
        f"{ROAD_FIRST_SORTIES}, forwards",
        f"{ROAD_FIRST_SORTIES}, backwards",
    ),
    "road first only": ROAD_FIRST_LABELS,
    "every start": None,
}

#: The groups: a label, the suite, the scale, the indices.
GROUPS = tuple(
    (f"road type {t}, {scale}", "road", scale, ix)
    for scale in ("small", "medium", "large")
    for t, ix in (("A", (1, 3, 5, 7, 9)), ("B", (2, 4, 6, 8, 10)))
)


def run(task) -> dict:
    """One scenario: each distinct feasible start's labels, its search's
    end (min) and whether it is the shortest start."""
    suite, scale, index, folder = task
    if suite == "peer":
        s = load(Path(folder) / f"{scale}.json")
    else:
        s = make_scenario(suite, scale, index)
    uav, ugv, tour = UAV(), UGV(), TourOptions(time_limit=TOUR_LIMIT)
    frog = leapfrog(Ground.of(s), uav, ugv, time_limit=TOUR_LIMIT, tour=tour)
    ctx = Context(s, uav, ugv, RendezvousOptions())
    labelled = {}
    if frog is not None:
        order = tuple(dict.fromkeys(frog.info.details.order))
        labelled[Solution(order, frozenset())] = ["leapfrog"]
    kinds = kinds_of_starts(ctx, tour, TOUR_LIMIT)
    for k, (kind, sol) in enumerate(kinds):
        labelled.setdefault(sol, []).append(f"{kind}, {WAYS[k % 2]}")
    feasible = evaluated(ctx, labelled)
    first = shortest(feasible)[0]
    ends = {}
    for seed, found in feasible:
        sol, found = improve(ctx, seed, found, deadline=math.inf)
        found = polish(
            ctx, found, max_evals=ctx.options.polish_evals, deadline=math.inf
        )
        p = build(ctx, sol, found[1], found[2])
        if not verify(p).ok:
            raise SystemExit(f"{s.name}: a search's plan fails the verifier")
        ends[seed] = p.metrics.mission_time / 60
    name = s.name if suite != "peer" else f"authors' {s.name}"
    return {
        "scenario": name,
        "ends": [
            (labelled[sol], end, sol == first) for sol, end in ends.items()
        ],
    }


def rule_end(row: dict, labels) -> tuple[float, int]:
    """A rule's mission (the least end of the shortest start and of the
    feasible seeds it names; ``labels`` ``None``: every start) and how
    many searches it runs."""
    picked = [
        end
        for names, end, first in row["ends"]
        if first or labels is None or any(n in labels for n in names)
    ]
    return min(picked), len(picked)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--peer-scenarios", type=Path, default=None)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    out = args.out or ROOT / "data/results/seed-kinds.md"
    groups = [(g, [(su, sc, i, None) for i in ix]) for g, su, sc, ix in GROUPS]
    folder = args.peer_scenarios or os.environ.get(PEER_VARIABLE)
    if folder:
        groups.append(("authors' medium", [("peer", "medium", 0, folder)]))
    tasks = [t for _, ts in groups for t in ts]
    with ProcessPoolExecutor(args.jobs) as pool:
        rows = iter(list(pool.map(run, tasks)))
    names = list(RULES)
    lines = [
        "# Which starts the meet-anywhere search runs from",
        "",
        "Written by `python benchmarks/seed_kinds.py`. The search runs "
        "from every start alone (default budgets, one draw; every end "
        "built and verified); each rule's mission is the least end of the "
        "shortest start and of the seeds it names (*shipped*: the flown "
        "tour with the UGV on its points and the four road-first tours; "
        "*previous*: the two flown tours). Mean mission, min, per group; "
        "in brackets the mean number of searches, the rule's compute.",
        "",
        "| group | n | " + " | ".join(names) + " |",
        "|---|---|" + "---|" * len(names),
    ]
    detail = [
        "",
        "Each start's end, min (the kinds of "
        "`uavugv.planners.seeds.kinds_of_starts`; a start of several kinds "
        "once):",
        "",
    ]
    for label, ts in groups:
        got = [next(rows) for _ in ts]
        cells = []
        for name in names:
            ends = [rule_end(r, RULES[name]) for r in got]
            mission = statistics.mean(e for e, _ in ends)
            searches = statistics.mean(n for _, n in ends)
            cells.append(f"{mission:.2f} ({searches:.1f})")
        lines.append(f"| {label} | {len(got)} | " + " | ".join(cells) + " |")
        for r in got:
            ends = "; ".join(
                f"{' = '.join(n)}{' (shortest)' if f else ''} {end:.1f}"
                for n, end, f in r["ends"]
            )
            detail.append(f"- {r['scenario']}: {ends}")
    text = "\n".join(lines + detail) + "\n"
    out.write_text(text, encoding="utf-8")
    print(text)


if __name__ == "__main__":
    main()
