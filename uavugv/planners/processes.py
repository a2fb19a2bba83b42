"""Planning work spread over processes, one task each, on every core.

:func:`in_processes` runs independent planning tasks (the teams of a fleet,
:mod:`uavugv.planners.teams`) in fresh processes and returns their results
in the order given. Each task is deterministic (its budgets are counts, not
seconds), so the results are those of running the tasks one after another
as long as no time limit binds.

The processes are *spawned*, not forked: this process's OR-Tools solvers
may hold threads, and a forked copy of a thread's lock can deadlock. A
spawned process imports the main script again, so a script that plans with
``workers != 1`` must do so under ``if __name__ == "__main__":``
(notebooks, ``python -m`` and the ``uavugv`` command need nothing); an
unguarded script gets a one-line :class:`~uavugv.errors.InputError` that
says so.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from ..errors import InputError

#: Why the tasks could not run in processes, and the two ways out.
UNGUARDED = (
    "planning in spawned processes (workers != 1) imports the main script "
    "again: put the script's planning under "
    '`if __name__ == "__main__":`, or plan with workers=1'
)


def process_count(requested: int, tasks: int) -> int:
    """How many processes run ``tasks`` tasks at once.

    ``requested`` 0 means one per core; there is no point in more
    processes than tasks; and a daemonic process (a Dask worker, a process
    pool's worker) may not start any, so it runs its tasks one after
    another (1).
    """
    if tasks < 2 or multiprocessing.current_process().daemon:
        return 1
    cores = os.cpu_count() or 1
    return max(1, min(requested or cores, tasks))


def wall_clock(deadline: float) -> float:
    """A ``time.perf_counter`` deadline as a ``time.time`` value, to hand
    to another process: process clocks differ, wall time does not."""
    return time.time() + (deadline - time.perf_counter())


def in_processes(
    function: Callable, tasks: Sequence[tuple], workers: int
) -> list:
    """``[function(*task) for task in tasks]``, in ``workers`` spawned
    processes.

    ``function`` must be importable by name (a module's function), and the
    tasks and results picklable; an exception raised by a task is raised
    here.

    Raises
    ------
    InputError
        If a process ended before its task did (the usual cause: a script
        that plans at import time, module docstring).
    """
    if getattr(multiprocessing.current_process(), "_inheriting", False):
        # A spawned process re-running an unguarded script: say why once
        # and end it, rather than have it start processes of its own.
        raise SystemExit(f"uavugv: error: {UNGUARDED}")
    context = multiprocessing.get_context("spawn")
    try:
        with ProcessPoolExecutor(workers, mp_context=context) as pool:
            futures = [pool.submit(function, *task) for task in tasks]
            return [f.result() for f in futures]
    except BrokenProcessPool:
        raise InputError(UNGUARDED) from None
