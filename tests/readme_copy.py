"""The README's code blocks and a copy of the repository to run them in,
as a user who has just cloned it has (``test_readme*.py``)."""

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

from uavugv import verify

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
BLOCKS = re.findall(r"```(bash|python)\n(.*?)```", README, re.S)


def commands(block: str) -> list[str]:
    """A bash block's commands, continuation lines joined."""
    joined = block.replace("\\\n", " ")
    return [line for line in joined.splitlines() if line.strip()]


def copy_of_the_repository(tmp_path_factory) -> Path:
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


def environment(path_first: Path | None) -> dict:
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


def bash(script: str, cwd: Path, env: dict, timeout: float):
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


def verified(path: Path) -> None:
    report = verify(json.loads(path.read_text()))
    assert report.ok, f"{path.name}: {report}"
