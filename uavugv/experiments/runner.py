"""Running benchmark tasks: what a worker gets and returns, the local or
Dask executor, progress, and the client writing results as they arrive.

A task (:func:`uavugv.experiments.reproduce.build_tasks`) names its
scenario file and where its plan goes; :func:`work_of` turns it into what
a worker needs (the scenario itself, the vehicles, the method, the
budget), :func:`run_task` plans it on the worker and returns the plan or
the refusal, and :func:`keep_result` writes that on the client. So
workers need the package and nothing else.
"""

from __future__ import annotations

import sys
import time
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from ..errors import InfeasibleError, InputError
from ..model.files import read_json, write_json
from ..model.io import scenario_from_dict, scenario_to_dict
from ..model.mission import load_plan
from ..model.vehicles import UAV, RechargeModel
from ..planners.api import METHODS, plan
from ..solvers.bounds import fleet_lower_bound, mission_lower_bound
from ..verify import verify
from .suites import SCALES, SUITES, load

#: The fleet label of one UAV, one UGV and one charger.
SINGLE = "1x1c1"


def fleet_label(uavs: int, ugvs: int, chargers: int) -> str:
    """``{uavs}x{ugvs}c{chargers}``: ``2x1c1`` is two UAVs on one UGV with
    one charger."""
    return f"{uavs}x{ugvs}c{chargers}"


def _row(task: dict, p=None, reason: str = "", bound=None) -> dict:
    """The results row of a task: its plan's (``bound``, s, defaults to the
    one the plan records), or its refusal's ``reason``."""
    row = {
        k: task[k]
        for k in ("suite", "scale", "scenario", "method", "recharge")
    }
    row["fleet"] = task.get("fleet", SINGLE)
    for key in ("capacity_kj", "uav_speed"):
        if key in task:
            row[key] = task[key]
    if p is None:
        row.update(
            mission_time_min="",
            energy_mj="",
            uav_energy_mj="",
            ugv_energy_mj="",
            compute_s=task.get("compute_s", 0.0),
            n_stops="",
            flights="",
            lower_bound_min="",
            gap="",
            feasible=False,
            valid=False,
            reason=reason,
            plan="",
        )
        return row
    m = p.metrics
    if bound is None:
        bound = p.info.lower_bound.bound  # plan() records it
    row.update(
        mission_time_min=round(m.mission_time / 60, 4),
        energy_mj=round(m.total_energy / 1e6, 5),
        uav_energy_mj=round(m.uav_energy / 1e6, 5),
        ugv_energy_mj=round(m.ugv_energy / 1e6, 5),
        compute_s=round(float(p.info.compute_time or 0.0), 3),
        n_stops=len(p.stops),
        flights=m.flights,
        lower_bound_min=round(bound / 60, 4),
        gap=round(1 - bound / m.mission_time, 4) if m.mission_time else 0.0,
        feasible=True,
        valid=verify(p).ok,
        reason="",
        plan=task["plan_rel"],
    )
    return row


def work_of(task: dict) -> dict:
    """What a worker needs of a task: the scenario itself (not its path),
    the vehicles, the method and the budget, and the labels of its row.
    Nothing in it names a file, so any worker on any machine can run it."""
    keep = ("suite", "scale", "scenario", "method", "recharge", "fleet")
    work = {k: task[k] for k in keep if k in task}
    work["scenario_data"] = scenario_to_dict(load(task["scenario_path"]))
    work["vehicles"] = tuple(task.get("vehicles", (1, 1, 1)))
    work["time_limit"] = task["time_limit"]
    work["plan_rel"] = task["plan_rel"]
    for key in ("capacity_kj", "uav_speed", "workers"):
        if key in task:
            work[key] = task[key]
    return work


def run_task(work: dict) -> dict:
    """Plan one task (runs in a worker; writes nothing).

    Returns
    -------
    dict
        ``row`` (the results row), and ``plan`` (the plan file's contents)
        or ``refused`` (why no plan: ``{"reason", "compute_s"}``).
    """
    if "scenario_data" not in work:  # a task of build_tasks, run here
        work = work_of(work)
    scenario = scenario_from_dict(work["scenario_data"])
    uav = UAV(
        recharge=RechargeModel(work["recharge"]),
        capacity=1000.0 * work.get("capacity_kj", UAV().capacity / 1000),
        speed=work.get("uav_speed", UAV().speed),
    )
    start = time.perf_counter()
    k, m, c = work["vehicles"]
    try:
        p = plan(
            scenario,
            work["method"],
            uav=uav,
            time_limit=work["time_limit"],
            # The runner's jobs use the cores: by default each task plans
            # in one process, so its compute time is one core's; a task
            # may ask for more (one job planning on every core, as
            # ``uavugv plan`` does).
            workers=work.get("workers", 1),
            uavs=k,
            ugvs=m,
            chargers=c,
        )
    except InfeasibleError as exc:
        seconds = round(time.perf_counter() - start, 3)
        refused = {"reason": str(exc), "compute_s": seconds}
        row = _row({**work, "compute_s": seconds}, reason=str(exc))
        return {"row": row, "refused": refused}
    return {"row": _row(work, p), "plan": p.to_dict()}


def keep_result(task: dict, result: dict) -> dict:
    """Write a worker's result where the task says (on the client, file
    by file, atomically) and return its row."""
    if "plan" in result:
        write_json(task["plan_path"], result["plan"])
    else:
        write_json(task["refused_path"], result["refused"])
    return result["row"]


def _failed_row(task: dict, exc: BaseException) -> dict:
    """The row of a task that kept failing (a crash, not a refusal): its
    reason is in the results and the run goes on."""
    reason = f"failed: {type(exc).__name__}: {exc}".replace("\n", " ")
    return _row(task, reason=reason[:300])


def _current_bound(task: dict, p) -> float:
    """The bound of this release on a plan read from a file, s: the one the
    file records may come from an older release (a resumed run reads plans
    written before). It is the bound on the task's scenario, not on the
    plan's: a meet-anywhere plan records its road split into pieces, and
    the subtree bound depends on how the road is cut into edges (road
    medium-02: 192.06 min on the scenario, 192.20 on its plan's road)."""
    scenario = load(task["scenario_path"])
    if hasattr(p, "fleet"):
        return fleet_lower_bound(
            scenario,
            p.fleet.uavs,
            p.fleet.ugvs,
            chargers=max(p.fleet.chargers),
            carry=max(p.fleet.carry),
        ).bound
    return mission_lower_bound(scenario, p.uav, p.ugv).bound


def _done_row(task: dict) -> dict | None:
    """The row of a task whose result is already on disk."""
    if Path(task["plan_path"]).exists():
        p = load_plan(task["plan_path"])
        return _row(task, p, bound=_current_bound(task, p))
    if Path(task["refused_path"]).exists():
        refused = read_json(task["refused_path"])
        return _row(
            {**task, "compute_s": refused.get("compute_s", 0.0)},
            reason=refused.get("reason", ""),
        )
    return None


class Progress:
    """A one-line progress bar with an estimate of the time left."""

    def __init__(self, total: int, stream=None, width: int = 30) -> None:
        self.total, self.done, self.width = total, 0, width
        self.stream = stream or sys.stderr
        self.start = time.perf_counter()
        self.tty = getattr(self.stream, "isatty", lambda: False)()
        self._last_line = -1

    @staticmethod
    def _clock(seconds: float) -> str:
        m, s = divmod(round(seconds), 60)
        return f"{m}:{s:02d}"

    def line(self) -> str:
        frac = self.done / self.total if self.total else 1.0
        bar = "#" * int(frac * self.width)
        elapsed = time.perf_counter() - self.start
        left = (
            elapsed / self.done * (self.total - self.done)
            if self.done
            else float("nan")
        )
        eta = self._clock(left) if self.done else "?"
        return (
            f"[{bar:<{self.width}}] {self.done}/{self.total} plans, "
            f"{self._clock(elapsed)} elapsed, ~{eta} left"
        )

    def advance(self, n: int = 1) -> None:
        self.done += n
        if self.tty:
            end = "\n" if self.done >= self.total else ""
            print("\r" + self.line(), end=end, file=self.stream, flush=True)
        else:  # a log: a line every tenth of the way
            tenth = int(10 * self.done / max(self.total, 1))
            if tenth != self._last_line or self.done >= self.total:
                self._last_line = tenth
                print(self.line(), file=self.stream, flush=True)


def _executor(executor, jobs: int):
    """(executor, owned) from an address, an executor or a job count."""
    if isinstance(executor, Executor):
        return executor, False
    if isinstance(executor, str):
        try:
            from distributed import Client
        except ImportError:
            raise InputError(
                "--executor needs Dask's distributed: pip install "
                "'uavugv[dask]'"
            ) from None
        try:
            client = Client(executor, timeout=10)
        except (OSError, TimeoutError) as exc:
            raise InputError(
                f"cannot reach the Dask scheduler at {executor}: {exc}"
            ) from None
        # A task that raises is tried twice more; one whose worker dies is
        # moved to another by the scheduler (distributed's allowed-failures).
        return client.get_executor(retries=2, pure=False), client
    if jobs > 1:
        return ProcessPoolExecutor(max_workers=jobs), True
    return None, False


def _cost(task: dict) -> float:
    """A rough relative cost, to start the longest tasks first."""
    scale = {"small": 1, "medium": 4, "large": 9}[task["scale"]]
    scale *= sum(task.get("vehicles", (1, 1, 1))[:2]) / 2
    method = {"ugv-only": 1, "paper-greedy": 1, "best": 9}.get(
        task["method"], 6
    )
    return scale * method


def run_tasks(tasks, *, jobs: int = 2, executor=None, progress=True):
    """Rows of ``tasks``: read back where their files exist, planned (on
    ``executor``, or ``jobs`` local processes) where not, longest first;
    each result written by the client as it arrives."""
    rows: dict[int, dict] = {}
    todo = []
    for k, task in enumerate(tasks):
        done = _done_row(task)
        if done is None:
            todo.append(k)
        else:
            rows[k] = done
    bar = Progress(len(tasks), stream=None if progress is True else progress)
    if progress:
        bar.advance(len(rows))
    todo.sort(key=lambda k: -_cost(tasks[k]))
    pool, owned = _executor(executor, jobs)
    try:
        if pool is None:
            for k in todo:
                rows[k] = keep_result(tasks[k], run_task(work_of(tasks[k])))
                if progress:
                    bar.advance()
        else:
            renew = (
                (lambda: _executor(None, jobs)[0]) if owned is True else None
            )
            pool = _run_pooled(
                pool,
                renew,
                tasks,
                todo,
                rows,
                bar.advance if progress else None,
            )
    finally:
        if owned is True:
            pool.shutdown()
        elif owned:
            owned.close()
    return [rows[k] for k in range(len(tasks))]


#: How often a task is started on local processes whose worker died
#: before it is reported as failed.
LOCAL_TRIES = 3


def _run_pooled(pool, renew, tasks, todo, rows, advance):
    """Run ``todo`` on ``pool``, each result kept as it arrives; returns
    the pool in use at the end.

    A task that raises is reported in the results and the run goes on (on
    Dask after its retries). A local process that dies breaks the whole
    pool: ``renew`` then starts a new one and the unfinished tasks are
    started again, up to :data:`LOCAL_TRIES` times each.
    """
    tries = dict.fromkeys(todo, 0)
    while todo:
        futures = {pool.submit(run_task, work_of(tasks[k])): k for k in todo}
        for k in todo:
            tries[k] += 1
        broken = []
        for future in as_completed(futures):
            k = futures[future]
            try:
                rows[k] = keep_result(tasks[k], future.result())
            except BrokenProcessPool as exc:
                if renew is not None and tries[k] < LOCAL_TRIES:
                    broken.append(k)
                    continue
                rows[k] = _failed_row(tasks[k], exc)
            except Exception as exc:
                rows[k] = _failed_row(tasks[k], exc)
            if advance:
                advance()
        todo = broken
        if todo:
            pool.shutdown(wait=False)
            pool = renew()
    return pool


def check_run(suites, scales, methods, count: int) -> None:
    """One-line errors for suites, scales, methods or a count a run
    (``reproduce``, ``sweep``) does not know."""
    for label, given, allowed in (
        ("suite", suites, SUITES),
        ("scale", scales, SCALES),
        ("method", methods, METHODS),
    ):
        for v in given:
            if v not in allowed:
                raise InputError(
                    f"unknown {label} {v!r}: use {', '.join(allowed)}"
                )
    if not 1 <= count <= 10:
        raise InputError(f"count must be 1 to 10, got {count}")


def check_processes(jobs: int, workers: int) -> None:
    """One-line errors for a run's ``jobs`` or ``workers`` other than a
    whole number of at least 1."""
    for label, value in (("jobs", jobs), ("workers", workers)):
        whole = isinstance(value, int) and not isinstance(value, bool)
        if not whole or value < 1:
            raise InputError(
                f"{label} must be a whole number of at least 1, got {value!r}"
            )
