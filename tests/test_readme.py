"""The README runs as written, in a copy of the repository alone (its
tracked files, no ``../shared``, no virtual environment): the Quick
start's main job sets itself up and plans (every other block:
``test_readme_blocks.py``)."""

from __future__ import annotations

from readme_copy import (
    BLOCKS,
    ROOT,
    bash,
    commands,
    environment,
    verified,
)


def test_the_quick_start_is_two_commands_and_ci_runs_the_second():
    lang, block = BLOCKS[0]
    assert lang == "bash"
    main_job, tests = commands(block)
    assert main_job.startswith("python3 -m venv .venv") and "demo" in main_job
    assert tests.endswith(".venv/bin/python -m pytest -q")
    assert "-e '.[dev]'" in tests
    ci = (ROOT / ".ci" / "run").read_text()
    assert "-e '.[dev]'" in ci and ".venv/bin/python -m pytest -q" in ci


def test_the_quick_start_main_job_runs_on_a_fresh_copy(clone):
    """Set-up included: a new venv, the package installed from
    pyproject.toml, the demo's plans written and verified."""
    main_job = commands(BLOCKS[0][1])[0]
    code, out, err = bash(main_job, clone, environment(None), timeout=1500)
    assert code == 0, err[-3000:]
    from uavugv import METHODS

    out_dir = clone / "demo-out"
    for method in METHODS:  # the README says: every method, verified
        verified(out_dir / f"plan-{method}.json")
        assert method in out
    assert out.count(": valid") == len(METHODS)
    assert (out_dir / "scenario.json").exists()
    assert (out_dir / "mission.png").stat().st_size > 10_000
    assert "__VISER_EMBED_DATA__" in (out_dir / "mission.html").read_text()
