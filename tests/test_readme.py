"""The README runs as written, in a copy of the repository alone (its
tracked files, no ``../shared``, no virtual environment): the Quick
start's main job sets itself up and plans, and every other command and
code block runs and leaves verified plans."""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from uavugv import verify

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
BLOCKS = re.findall(r"```(bash|python)\n(.*?)```", README, re.S)


def _commands(block: str) -> list[str]:
    """A bash block's commands, continuation lines joined."""
    joined = block.replace("\\\n", " ")
    return [line for line in joined.splitlines() if line.strip()]


@pytest.fixture(scope="module")
def clone(tmp_path_factory) -> Path:
    """The repository's tracked files, as a fresh clone holds them."""
    where = tmp_path_factory.mktemp("readme") / "uavugv"
    files = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
        check=True,
    ).stdout.decode().split("\0")  # fmt: skip
    for name in filter(None, files):
        source = ROOT / name
        if source.is_file():
            (where / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, where / name)
    return where


def _environment(path_first: Path | None) -> dict:
    """The user's environment: no virtual environment active (this test
    environment's is taken off the PATH) unless ``path_first`` puts one
    first; no authors' scenarios."""
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in ("VIRTUAL_ENV", "UAVUGV_PEER_SCENARIOS", "PYTHONPATH")
    }
    here = Path(sys.prefix).resolve()
    path = [
        p for p in env.get("PATH", "").split(os.pathsep)
        if p and here not in Path(p).resolve().parents
    ]  # fmt: skip
    if path_first is not None:
        path.insert(0, str(path_first))
    env["PATH"] = os.pathsep.join(path)
    env["MPLBACKEND"] = "Agg"
    return env


def _bash(script: str, cwd: Path, env: dict, timeout: float):
    """Run a README block as one bash script in its own process group, so
    whatever it starts in the background is stopped with it."""
    proc = subprocess.Popen(
        ["bash", "-e", "-c", script], cwd=cwd, env=env, text=True,
        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        start_new_session=True,
    )  # fmt: skip
    try:
        out, err = proc.communicate(timeout=timeout)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
    return proc.returncode, out, err


def _verified(path: Path) -> None:
    report = verify(json.loads(path.read_text()))
    assert report.ok, f"{path.name}: {report}"


def test_the_quick_start_is_two_commands_and_ci_runs_the_second():
    lang, block = BLOCKS[0]
    assert lang == "bash"
    main_job, tests = _commands(block)
    assert main_job.startswith("python3 -m venv .venv") and "demo" in main_job
    assert tests.endswith(".venv/bin/python -m pytest -q")
    assert "-e '.[dev]'" in tests
    ci = (ROOT / ".ci" / "run").read_text()
    assert "-e '.[dev]'" in ci and ".venv/bin/python -m pytest -q" in ci


def test_the_quick_start_main_job_runs_on_a_fresh_copy(clone):
    """Set-up included: a new venv, the package installed from
    pyproject.toml, the demo's plans written and verified."""
    main_job = _commands(BLOCKS[0][1])[0]
    code, out, err = _bash(main_job, clone, _environment(None), timeout=1500)
    assert code == 0, err[-3000:]
    from uavugv import METHODS

    out_dir = clone / "demo-out"
    for method in METHODS:  # the README says: every method, verified
        _verified(out_dir / f"plan-{method}.json")
        assert method in out
    for name in ("scenario.json", "mission.png", "mission.html"):
        assert (out_dir / name).exists(), name


def test_every_other_block_runs_in_the_copy(clone):
    """The command-line, Python, reproduce (locally and on a Dask
    cluster), map and sweep blocks, in the order the README gives them,
    with the test environment's ``uavugv`` (all extras) on the PATH."""
    env = _environment(Path(sys.executable).parent)
    for lang, block in BLOCKS[1:]:
        if lang == "bash":
            code, _, err = _bash(block, clone, env, timeout=900)
        else:
            code, _, err = _bash(
                f"{sys.executable} - <<'EOF'\n{block}EOF\n", clone, env, 600
            )
        assert code == 0, f"{block}\n{err[-3000:]}"
    for name in ("plan.json", "fleet.json"):
        _verified(clone / name)
    for run in ("repro", "repro-cluster"):
        rows = (clone / run / "results.csv").read_text().splitlines()
        assert len(rows) == 1 + 4, rows
    local = sorted(p.name for p in (clone / "repro").rglob("*.json"))
    cluster = sorted(p.name for p in (clone / "repro-cluster").rglob("*.json"))
    assert local == cluster and local
    assert (clone / "mission.geojson").exists()
    assert (clone / "sweep-out" / "sweep.csv").exists()
