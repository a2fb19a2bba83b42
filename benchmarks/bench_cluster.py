"""Throughput of a 200-plan sweep: two local processes (``--jobs 2``)
against a 2-worker Dask cluster (``dask scheduler`` and two ``dask
worker`` processes on 127.0.0.1, started in a temporary directory).

Usage::

    python benchmarks/bench_cluster.py

The sweep: 10 small free scenarios x 20 capacities (200 to 390 kJ),
``paper-greedy``; each run writes its own folder, so both plan everything.
Prints the wall times and their ratio.
"""

from __future__ import annotations

import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import matplotlib

from uavugv.experiments.sweep import sweep

CAPACITIES = tuple(200.0 + 10 * k for k in range(20))


def _run(out: Path, scenarios: Path, **where) -> float:
    start = time.perf_counter()
    rows = sweep(
        suites=("free",),
        scales=("small",),
        count=10,
        methods=("paper-greedy",),
        capacities=CAPACITIES,
        out=out,
        scenarios=scenarios,
        time_limit=30,
        progress=False,
        figures=False,
        **where,
    )
    assert len(rows) == 200 and all(r["valid"] for r in rows)
    return time.perf_counter() - start


def _cluster(where: Path):
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    dask = str(Path(sys.executable).parent / "dask")
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    procs = [
        subprocess.Popen(
            [
                dask,
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                str(port),
                "--no-dashboard",
            ],
            cwd=where,
            **quiet,
        )
    ]
    time.sleep(2)
    address = f"tcp://127.0.0.1:{port}"
    procs += [
        subprocess.Popen(
            [
                dask,
                "worker",
                address,
                "--nworkers",
                "1",
                "--nthreads",
                "1",
                "--no-dashboard",
            ],
            cwd=where,
            **quiet,
        )
        for _ in range(2)
    ]
    from distributed import Client

    with Client(address, timeout=30) as client:
        client.wait_for_workers(2, timeout=60)
    return address, procs


def main() -> None:
    matplotlib.use("Agg")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        scenarios = tmp / "scenarios"
        local = _run(tmp / "local", scenarios, jobs=2)
        address, procs = _cluster(tmp)
        try:
            remote = _run(tmp / "cluster", scenarios, executor=address)
        finally:
            for p in procs:
                p.kill()
    print(
        f"200 plans: --jobs 2 {local:.1f} s, 2-worker cluster {remote:.1f} s,"
        f" cluster / local = {remote / local:.2f}"
    )


if __name__ == "__main__":
    main()
