"""Every README block but the Quick start runs in a copy of the
repository alone and leaves verified plans (a file of its own, so that it
runs beside the Quick start's on another worker)."""

from __future__ import annotations

import sys
from pathlib import Path

from readme_copy import (
    BLOCKS,
    bash,
    environment,
    verified,
)


def test_every_other_block_runs_in_the_copy(clone):
    """The command-line, Python, reproduce (locally and on a Dask
    cluster), map and sweep blocks, in the order the README gives them,
    with the test environment's ``uavugv`` (all extras) on the PATH."""
    env = environment(Path(sys.executable).parent)
    for lang, block in BLOCKS[1:]:
        if lang == "bash":
            code, _, err = bash(block, clone, env, timeout=900)
        else:
            code, _, err = bash(
                f"{sys.executable} - <<'EOF'\n{block}EOF\n", clone, env, 600
            )
        assert code == 0, f"{block}\n{err[-3000:]}"
    for name in ("plan.json", "fleet.json"):
        verified(clone / name)
    for run in ("repro", "repro-cluster"):
        rows = (clone / run / "results.csv").read_text().splitlines()
        assert len(rows) == 1 + 4, rows
    local = sorted(p.name for p in (clone / "repro").rglob("*.json"))
    cluster = sorted(p.name for p in (clone / "repro-cluster").rglob("*.json"))
    assert local == cluster and local
    assert (clone / "mission.geojson").exists()
    sweep = (clone / "sweep-out" / "sweep.csv").read_text().splitlines()
    assert len(sweep) == 1 + 2 * 2, sweep  # 2 capacities, 2 methods
