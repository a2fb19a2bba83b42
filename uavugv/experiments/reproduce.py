"""Reproduce the paper's experiments: plan every suite with every method.

:func:`reproduce` builds one task per (scenario, method, recharge model,
fleet) and runs them on any ``concurrent.futures`` executor (local
processes by default; ``tcp://HOST:PORT`` for a Dask distributed
scheduler). A task carries what it needs (the scenario itself, the
vehicles, the method, the budget; :func:`~uavugv.experiments.runner.work_of`)
and its worker returns the plan, or the refusal, to the client
(:func:`~uavugv.experiments.runner.run_task`): workers need the package
installed and nothing else, no shared disk or working directory. The client
alone writes files, atomically, as results arrive, and skips plans already
written, so that an interrupted run resumes. A task that keeps failing is
reported with its reason in the results and the run goes on. Then it writes
``results.csv``, the paper's tables in Markdown and the figures.
"""

from __future__ import annotations

import csv
from itertools import product
from pathlib import Path

from ..model.files import write_text
from ..planners.api import METHODS
from .report import (
    best_table,
    compute_table,
    fleet_scenario_table,
    fleet_table,
    headline,
    improvements,
    paper_tables,
)
from .runner import (
    SINGLE,
    check_processes,
    check_run,
    fleet_label,
    run_tasks,
)
from .suites import (
    GENERATED,
    SCALES,
    peer_folder,
    suite_files,
)

#: The columns of ``results.csv``, in order.
COLUMNS = (
    "suite",
    "scale",
    "scenario",
    "method",
    "recharge",
    "fleet",
    "mission_time_min",
    "energy_mj",
    "uav_energy_mj",
    "ugv_energy_mj",
    "compute_s",
    "n_stops",
    "flights",
    "lower_bound_min",
    "gap",
    "feasible",
    "valid",
    "reason",
    "plan",
)


def build_tasks(
    suites,
    scales,
    count,
    methods,
    recharges,
    out: Path,
    scenarios: Path,
    time_limit: float,
    fleets=((1, 1, 1),),
    workers: int = 1,
) -> list[dict]:
    """One task per scenario, recharge model, fleet and method, each
    planned with ``workers`` processes."""
    tasks = []
    for suite in suites:
        models = ("rate", "constant") if suite == "peer" else recharges
        for scale in scales:
            for path in suite_files(suite, scale, count, scenarios):
                name = path.stem
                for recharge, (k, m, c), method in product(
                    models, fleets, methods
                ):
                    label = fleet_label(k, m, c)
                    tail = "" if label == SINGLE else f"-{label}"
                    rel = (
                        Path("plans")
                        / suite
                        / recharge
                        / f"{name}-{method}{tail}.json"
                    )
                    tasks.append(
                        {
                            "suite": suite,
                            "scale": scale,
                            "scenario": name,
                            "method": method,
                            "recharge": recharge,
                            "scenario_path": str(path),
                            "plan_path": str(out / rel),
                            "refused_path": str(
                                out / rel.with_suffix(".refused.json")
                            ),
                            "plan_rel": str(rel),
                            "time_limit": time_limit,
                            "fleet": label,
                            "vehicles": (k, m, c),
                            "workers": workers,
                        }
                    )
    return tasks


def reproduce(
    *,
    suites=("free", "road", "grid"),
    scales=SCALES,
    count: int = 10,
    methods=METHODS,
    recharges=("rate",),
    jobs: int = 2,
    workers: int = 1,
    executor=None,
    out="data/results",
    scenarios="data/scenarios",
    name: str = "results",
    time_limit: float = 120.0,
    fleets=((1, 1, 1),),
    progress=True,
    figures: bool = True,
) -> list[dict]:
    """Plan every scenario of the suites with every method; write reports.

    Parameters
    ----------
    suites, scales, count, methods, recharges
        What to plan: suites among ``free``, ``road``, ``peer`` (the peer
        suite is always planned with both recharge models), scales, how
        many scenarios per scale (1-10), methods, recharge models.
    jobs
        Local worker processes when no executor is given. Default 2.
    workers
        Processes each plan may use (``workers`` of
        :class:`~uavugv.planners.options.PlannerOptions`). Default 1: the
        jobs use the cores. ``jobs=1, workers=2`` plans one task at a
        time on two cores, as ``uavugv plan`` does on this machine.
    executor
        A ``concurrent.futures.Executor`` or a Dask scheduler address
        (``tcp://HOST:PORT``). Default: local processes.
    out
        Folder for ``plans/``, ``{name}.csv``, ``{name}.md`` and
        ``figures/``.
    scenarios
        Folder of the generated suites (written there if missing).
    time_limit
        Planning budget per plan, s.
    fleets
        ``(uavs, ugvs, chargers)`` per fleet to plan with. Default one UAV,
        one UGV, one charger; other fleets' plan files end in
        ``-{uavs}x{ugvs}c{chargers}``.

    Returns
    -------
    list of dict
        One row per task, with the columns of :data:`COLUMNS`.
    """
    check_run(suites, scales, methods, count)
    check_processes(jobs, workers)
    out = Path(out)
    tasks = build_tasks(
        suites,
        scales,
        count,
        methods,
        recharges,
        out,
        Path(scenarios),
        time_limit,
        tuple(fleets),
        workers,
    )
    result = run_tasks(tasks, jobs=jobs, executor=executor, progress=progress)
    write_reports(result, out, name=name, figures=figures)
    return result


def write_reports(
    rows, out, *, name: str = "results", figures: bool = True
) -> None:
    """``{name}.csv``, ``{name}.md`` and ``figures/`` under ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / f".{name}.csv.tmp"
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    tmp.replace(out / f"{name}.csv")
    fleet_rows = [r for r in rows if r.get("fleet", SINGLE) != SINGLE]
    rows = [r for r in rows if r.get("fleet", SINGLE) == SINGLE]
    text = [f"# Benchmark results ({len(rows) + len(fleet_rows)} plans)\n"]
    if fleet_rows:
        text += _fleet_sections(rows, fleet_rows)
    else:
        text += [
            "Written by `uavugv reproduce`. Improvement % is over "
            "`ugv-only` on the same scenario (positive: shorter, or less "
            "energy).\n",
            "## Mean improvements, free suite, next to the paper's (CP)\n",
            headline(rows),
            "",
            "## `best` against `paper-cp` (time, energy, compute, gap)\n",
            best_table(rows),
            "",
            "## Computational time (s)\n",
            compute_table(rows),
            "",
            paper_tables(rows),
        ]
    if figures:
        from ..views.plotting.plot_results import write_figures

        text += ["", "## Figures\n"]
        for path in write_figures(rows, out / "figures"):
            text.append(f"![{_caption(path.stem)}](figures/{path.name})\n")
    write_text(out / f"{name}.md", "\n".join(text) + "\n")


def _fleet_sections(rows, fleet_rows) -> list[str]:
    """A fleet run's report: the fleets first (means, then each
    scenario), then those of the one-pair tables that have rows (a fleet
    run seldom plans ``ugv-only``, which the paper's tables are over)."""
    text = [
        "Written by `uavugv reproduce`. A fleet `KxMcC` is K UAVs and M "
        "UGVs with C chargers each; `1x1c1` is one UAV and one UGV, which "
        "every fleet is weighed against on the same scenarios.\n",
        "## Fleets: mean mission against the number of vehicles\n",
        fleet_table(rows + fleet_rows),
        "",
        "## Fleets: mission per scenario (min)\n",
        fleet_scenario_table(rows + fleet_rows),
    ]
    improved = improvements(rows, "mission_time_min")
    if any(k[0] == "free" and k[3:] == ("rate", "paper-cp") for k in improved):
        text += [
            "",
            "## One UAV and one UGV: mean improvements over `ugv-only`, "
            "free suite, next to the paper's (CP)\n",
            headline(rows),
        ]
    for title, table in (
        ("`best` against `paper-cp`", best_table(rows)),
        ("computational time (s)", compute_table(rows)),
    ):
        if len(table.splitlines()) > 2:  # more than the header
            text += ["", f"## One UAV and one UGV: {title}\n", table]
    if improved:  # the paper's tables, over ugv-only
        text += ["", paper_tables(rows)]
    return text


def _caption(stem: str) -> str:
    """What a figure of :func:`write_reports` shows, from its file name."""
    named = {
        "compute-time": "computational time per method and scale",
        "cooperative-vs-ugv": "cooperative mission time against the UGV's "
        "alone, per scenario",
    }
    if stem in named:
        return named[stem]
    suite, metric = stem.rsplit("-", 1)
    what = "mission time" if metric == "mission" else "energy"
    return f"{suite} suite: {what} per scenario and method"


def read_results(path) -> list[dict]:
    """Rows of a ``results.csv``, numbers and booleans parsed."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            r["feasible"] = r["feasible"] == "True"
            r["valid"] = r["valid"] == "True"
            r["fleet"] = r.get("fleet") or SINGLE
            rows.append(r)
    return rows


def default_suites() -> tuple[str, ...]:
    """The generated suites, and peer where the authors' scenarios are."""
    return (
        (*GENERATED, "peer")
        if peer_folder() is not None
        and (peer_folder() / "small.json").exists()
        else GENERATED
    )
