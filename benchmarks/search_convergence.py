"""Whether ``best`` is near the end of what its meet-anywhere search can
find: the shipped plan against the same search given more compute in
three ways (more random draws, every start, a larger budget).

Usage::

    python benchmarks/search_convergence.py [--peer-scenarios FOLDER]
        [--jobs 2] [--large] [--out data/results/search-convergence.md]

For each scenario (road type A small, road type B small and medium: the
odd and the even road scenarios 01-10, and the authors' medium scenario
with ``--peer-scenarios``) ``best`` plans it as shipped, and again with
``rendezvous_restarts = 5`` (each seed searched with five random draws),
``rendezvous_every_start`` (from every start, not three) and five times
the search's evaluation and work budgets. Each variant only adds
searches or budget to the shipped one, so none is longer; the time limit
is raised so that the budgets, which are counts, end each search, and
every plan is verified. If the extra compute buys little, the search has
converged in its plan space: a much shorter plan needs a plan the space
does not hold, not more search. With ``--large``, road type B large
instead, as shipped and with every start on five times the budget
(written to ``search-convergence-large.md``).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from uavugv.experiments.suites import PEER_VARIABLE, load, make_scenario
from uavugv.planners.api import plan
from uavugv.planners.options import RendezvousOptions
from uavugv.verify import verify

ROOT = Path(__file__).resolve().parents[1]

_DEFAULT = RendezvousOptions()

#: The variants: a name and the planner overrides over the shipped ones.
VARIANTS = {
    "shipped": {},
    "5 draws": {"rendezvous_restarts": 5},
    "every start": {"rendezvous_every_start": True},
    "5x budget": {
        "rendezvous_max_evals": 5 * _DEFAULT.max_evals,
        "rendezvous_max_work": 5 * _DEFAULT.max_work,
    },
}

#: The variants of ``--large``: every start on five times the budget.
LARGE_VARIANTS = {
    "shipped": {},
    "every start, 5x budget": {
        **VARIANTS["5x budget"],
        **VARIANTS["every start"],
    },
}

#: Seconds a variant may take: enough for the counts to end every search.
TIME_LIMIT = 3600.0

#: The groups of scenarios: a label, the suite, the scale, the indices.
GROUPS = (
    ("road type A, small", "road", "small", (1, 3, 5, 7, 9)),
    ("road type B, small", "road", "small", (2, 4, 6, 8, 10)),
    ("road type B, medium", "road", "medium", (2, 4, 6, 8, 10)),
)
LARGE_GROUPS = (("road type B, large", "road", "large", (2, 4, 6, 8, 10)),)


def _scenario(task):
    suite, scale, index, folder, _ = task
    if suite == "peer":
        return load(Path(folder) / f"{scale}.json")
    return make_scenario(suite, scale, index)


def run(task) -> dict:
    """One scenario under every variant: mission (min) and compute (s)."""
    s = _scenario(task)
    row = {"scenario": s.name if task[0] != "peer" else f"authors' {s.name}"}
    for name, overrides in task[4].items():
        limit = {} if not overrides else {"time_limit": TIME_LIMIT}
        start = time.perf_counter()
        p = plan(s, "best", **overrides, **limit)
        seconds = time.perf_counter() - start
        report = verify(p)
        if not report.ok:
            raise SystemExit(f"{s.name} {name}: plan fails the verifier")
        row[name] = (p.metrics.mission_time / 60, seconds)
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--peer-scenarios", type=Path, default=None)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--large", action="store_true")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    variants = LARGE_VARIANTS if args.large else VARIANTS
    name = "search-convergence" + ("-large" if args.large else "")
    out = args.out or ROOT / f"data/results/{name}.md"
    groups = [
        (g, [(su, sc, i, None, variants) for i in ix])
        for g, su, sc, ix in (LARGE_GROUPS if args.large else GROUPS)
    ]
    folder = args.peer_scenarios or os.environ.get(PEER_VARIABLE)
    if folder and not args.large:
        peer = ("peer", "medium", 0, folder, variants)
        groups.append(("authors' medium", [peer]))
    tasks = [t for _, ts in groups for t in ts]
    with ProcessPoolExecutor(args.jobs) as pool:
        rows = iter(list(pool.map(run, tasks)))
    names = list(variants)
    more = (
        "every start on five times the evaluation and work budgets "
        "(`rendezvous_every_start`, `rendezvous_max_evals`, "
        "`rendezvous_max_work`)."
        if args.large
        else "five random draws per seed (`rendezvous_restarts = 5`), every "
        "start (`rendezvous_every_start`), five times the evaluation and "
        "work budgets."
    )
    lines = [
        "# Has the meet-anywhere search converged?"
        + (" Road type B, large" if args.large else ""),
        "",
        f"Written by `python benchmarks/search_convergence.py"
        f"{' --large' if args.large else ''}`. `best` as shipped against the "
        f"same search with more compute: {more}",
        "Mission in minutes, every plan verified; compute in",
        "seconds on the machine that wrote this (two plans at a time).",
        "Least %: how much shorter the shortest of the variants is than",
        "the shipped plan; small where the search has converged.",
        "",
        "| scenario | "
        + " | ".join(names)
        + " | least % | compute s, each variant |",
        "|---|" + "---|" * (len(names) + 2),
    ]
    summary = []
    for label, ts in groups:
        got = [next(rows) for _ in ts]
        for r in got:
            least = min(r[n][0] for n in names)
            cut = 100 * (1 - least / r["shipped"][0])
            spent = " / ".join(f"{r[n][1]:.0f}" for n in names)
            lines.append(
                f"| {r['scenario']} | "
                + " | ".join(f"{r[n][0]:.1f}" for n in names)
                + f" | {cut:.2f} | {spent} |"
            )
        means = [statistics.mean(r[n][0] for r in got) for n in names]
        least = statistics.mean(min(r[n][0] for n in names) for r in got)
        summary.append((label, len(got), means, least))
    lines += [
        "",
        "Mean mission per group, and the mean of each scenario's least:",
        "",
        "| group | n | " + " | ".join(names) + " | least | least % |",
        "|---|---|" + "---|" * (len(names) + 2),
    ]
    for label, n, means, least in summary:
        cut = 100 * (1 - least / means[0])
        lines.append(
            f"| {label} | {n} | "
            + " | ".join(f"{m:.1f}" for m in means)
            + f" | {least:.1f} | {cut:.2f} |"
        )
    lines.append("")
    out.write_text("\n".join(lines), encoding="utf-8")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
