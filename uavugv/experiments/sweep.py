"""Parameter sweeps: the paper's "impact of UAV fuel capacity" study, and
the same for UAV speed, recharge model and number of UAVs.

:func:`sweep` plans every scenario of the chosen suites for every
combination of the swept values and every method, on local processes or a
Dask cluster (the tasks and the client's writing are those of
:mod:`uavugv.experiments.runner`, so a sweep resumes where it stopped and
runs on workers that share nothing with the client). It writes
``{name}.csv`` (one column per swept parameter), ``{name}.md`` (median and
spread over the scenarios for each value) and a figure of mission time and
energy against each swept parameter.

The maps stay those of the suites: a capacity sweep flies more or less
fuel over the same scenarios (their scale factor, set at the default
capacity, changes with it).
"""

from __future__ import annotations

import csv
import statistics
from itertools import product
from pathlib import Path

from ..errors import InputError
from ..model.files import write_text
from ..model.vehicles import UAV
from .runner import check_processes, check_run, fleet_label, run_tasks
from .suites import suite_files

_DEFAULT = UAV()
#: The parameters a sweep can vary, as the CSV names them.
PARAMETERS = ("capacity_kj", "uav_speed", "recharge", "uavs")
#: The columns of ``sweep.csv``: the parameters, then the results.
COLUMNS = (
    "suite",
    "scale",
    "scenario",
    "method",
    *PARAMETERS,
    "mission_time_min",
    "energy_mj",
    "compute_s",
    "n_stops",
    "flights",
    "gap",
    "feasible",
    "valid",
    "reason",
    "plan",
)


def sweep_tasks(
    *,
    suites,
    scales,
    count: int,
    methods,
    capacities,
    speeds,
    recharges,
    uavs,
    out: Path,
    scenarios: Path,
    time_limit: float,
    workers: int = 1,
) -> list[dict]:
    """One task per scenario, swept combination and method, each planned
    in up to ``workers`` processes."""
    tasks = []
    grid = list(product(capacities, speeds, recharges, uavs, methods))
    for suite, scale in product(suites, scales):
        for path in suite_files(suite, scale, count, scenarios):
            for cap, speed, recharge, k, method in grid:
                tag = f"{method}-c{cap:g}-v{speed:g}-{recharge}-k{k}"
                rel = Path("plans") / suite / f"{path.stem}-{tag}.json"
                tasks.append(
                    {
                        "suite": suite,
                        "scale": scale,
                        "scenario": path.stem,
                        "method": method,
                        "recharge": recharge,
                        "fleet": fleet_label(k, 1, 1),
                        "vehicles": (k, 1, 1),
                        "capacity_kj": float(cap),
                        "uav_speed": float(speed),
                        "scenario_path": str(path),
                        "plan_path": str(out / rel),
                        "refused_path": str(
                            out / rel.with_suffix(".refused.json")
                        ),
                        "plan_rel": str(rel),
                        "time_limit": time_limit,
                        "workers": workers,
                    }
                )
    return tasks


def _check(values) -> None:
    for label, given in values.items():
        if not given:
            raise InputError(f"give at least one {label}")
        if label in ("capacities", "speeds", "uavs"):
            bad = [v for v in given if not v > 0]
            if bad:
                raise InputError(f"{label} must be positive, got {bad[0]}")


def sweep(
    *,
    suites=("free",),
    scales=("medium",),
    count: int = 10,
    methods=("paper-cp", "best"),
    capacities=(_DEFAULT.capacity / 1000,),
    speeds=(_DEFAULT.speed,),
    recharges=("rate",),
    uavs=(1,),
    jobs: int = 2,
    workers: int = 1,
    executor=None,
    out="data/results/sweep",
    scenarios="data/scenarios",
    name: str = "sweep",
    time_limit: float = 60.0,
    progress=True,
    figures: bool = True,
) -> list[dict]:
    """Plan the suites for every combination of the swept values.

    Parameters
    ----------
    suites, scales, count, methods
        What to plan (as :func:`~uavugv.experiments.reproduce.reproduce`).
    capacities, speeds, recharges, uavs
        The swept values: UAV capacity (kJ), speed (m/s), recharge model
        (``rate``, ``constant``) and number of UAVs on the UGV.
    jobs, workers, executor
        Local processes, the processes each plan may use (as
        :func:`~uavugv.experiments.reproduce.reproduce`'s ``workers``),
        or a ``concurrent.futures`` executor or Dask scheduler address
        (``tcp://HOST:PORT``).
    out, name
        Folder for ``plans/``, ``{name}.csv``, ``{name}.md`` and
        ``{name}.png``.
    time_limit
        Budget per plan, s.

    Returns
    -------
    list of dict
        One row per task, with the columns of :data:`COLUMNS`.
    """
    values = {
        "capacities": capacities,
        "speeds": speeds,
        "recharges": recharges,
        "uavs": uavs,
    }
    check_run(suites, scales, methods, count)
    _check(values)
    check_processes(jobs, workers)
    out = Path(out)
    tasks = sweep_tasks(
        suites=suites,
        scales=scales,
        count=count,
        methods=methods,
        out=out,
        scenarios=Path(scenarios),
        time_limit=time_limit,
        workers=workers,
        **values,
    )
    rows = run_tasks(tasks, jobs=jobs, executor=executor, progress=progress)
    for row, task in zip(rows, tasks):
        row["uavs"] = task["vehicles"][0]
        row.setdefault("capacity_kj", task["capacity_kj"])
        row.setdefault("uav_speed", task["uav_speed"])
    write_sweep(rows, out, name=name, figures=figures)
    return rows


def swept(rows) -> list[str]:
    """The parameters that take more than one value in ``rows``."""
    return [p for p in PARAMETERS if len({str(r[p]) for r in rows}) > 1]


def _quartiles(values):
    if len(values) == 1:
        return values[0], values[0], values[0]
    q = statistics.quantiles(values, n=4, method="inclusive")
    return q[0], statistics.median(values), q[2]


def summary(rows, parameter: str) -> list[dict]:
    """Per method and value of ``parameter``: median and quartiles of the
    mission time (min) and energy (MJ) over the planned scenarios."""
    out = []
    groups = sorted(
        {(r["method"], r[parameter]) for r in rows},
        key=lambda g: (g[0], g[1]),
    )
    for method, value in groups:
        mine = [
            r
            for r in rows
            if r["method"] == method
            and r[parameter] == value
            and r["feasible"]
        ]
        if not mine:
            continue
        t = _quartiles([float(r["mission_time_min"]) for r in mine])
        e = _quartiles([float(r["energy_mj"]) for r in mine])
        out.append(
            {
                "method": method,
                parameter: value,
                "n": len(mine),
                "valid": sum(bool(r["valid"]) for r in mine),
                "mission_q1": t[0],
                "mission_median": t[1],
                "mission_q3": t[2],
                "energy_q1": e[0],
                "energy_median": e[1],
                "energy_q3": e[2],
            }
        )
    return out


def write_sweep(rows, out, *, name: str = "sweep", figures: bool = True):
    """``{name}.csv``, ``{name}.md`` and ``{name}.png`` under ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / f".{name}.csv.tmp"
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    tmp.replace(out / f"{name}.csv")
    params = swept(rows) or ["capacity_kj"]
    text = [f"# Sweep ({len(rows)} plans)\n"]
    if figures:
        text.append(
            f"![mission time and energy against {', '.join(params)}: "
            f"median and quartiles over the scenarios]({name}.png)\n"
        )
    for p in params:
        text += [
            f"## Against {p}: median (quartiles) over the scenarios"
            + (" and the other swept values" if len(params) > 1 else "")
            + "\n",
            f"| method | {p} | n | valid | mission min | energy MJ |",
            "|---|---|---|---|---|---|",
        ]
        for s in summary(rows, p):
            text.append(
                f"| {s['method']} | {s[p]} | {s['n']} | {s['valid']} | "
                f"{s['mission_median']:.1f} ({s['mission_q1']:.1f}-"
                f"{s['mission_q3']:.1f}) | {s['energy_median']:.2f} "
                f"({s['energy_q1']:.2f}-{s['energy_q3']:.2f}) |"
            )
        text.append("")
    write_text(out / f"{name}.md", "\n".join(text) + "\n")
    if figures:
        from ..views.plotting.plot_sweep import write_sweep_figure

        write_sweep_figure(rows, params, out / f"{name}.png")
