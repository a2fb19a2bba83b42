"""The documentation stands on its own: the model reference's examples
parse and verify, and no prose points outside the repository."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

from uavugv import verify
from uavugv.model.io import scenario_from_dict

ROOT = Path(__file__).resolve().parents[1]


def _json_blocks(path: Path) -> list[dict]:
    text = path.read_text()
    return [
        json.loads(b) for b in re.findall(r"```json\n(.*?)```", text, re.S)
    ]


def test_the_model_references_examples_are_real():
    scenario, plan = _json_blocks(ROOT / "docs" / "model.md")
    s = scenario_from_dict(scenario)
    assert s.n_points == 2 and len(s.road.nodes) == 3
    report = verify(plan)
    assert report.ok, str(report)


def test_nothing_points_outside_the_repository():
    """README, docstrings, CLI help, notebooks and docs name no path
    outside the repository (the authors' scenarios come from an
    environment variable)."""
    found = subprocess.run(
        ["grep", "-rn", "shared/\\|MODEL.md", "README.md", "uavugv",
         "notebooks", "docs", "environment.md", "data/README.md",
         "--include=*.md", "--include=*.py", "--include=*.ipynb"],
        cwd=ROOT, capture_output=True, text=True,
    )  # fmt: skip
    assert found.stdout == "", found.stdout


def test_every_docstring_reference_to_the_model_exists():
    mentions = subprocess.run(
        ["grep", "-rln", "docs/model.md", "uavugv", "README.md"],
        cwd=ROOT, capture_output=True, text=True,
    ).stdout.split()  # fmt: skip
    assert mentions, "nothing points to the model reference"
    assert (ROOT / "docs" / "model.md").exists()
    headings = {
        re.sub(r"[^a-z0-9 -]", "", h.lower()).replace(" ", "-")
        for h in re.findall(
            r"^#+ (.*)$", (ROOT / "docs/model.md").read_text(), re.M
        )
    }
    anchors = re.findall(
        r"docs/model\.md#([a-z0-9-]+)", (ROOT / "README.md").read_text()
    )
    assert anchors and set(anchors) <= headings, set(anchors) - headings


#: A Sphinx cross-reference whose target (or a part of it) is private: the
#: API reference documents public names only, so the site build refuses it.
PRIVATE_REFERENCE = re.compile(
    r":(?:meth|func|class|attr|mod|data|obj):`~?(?:[\w.]*\.)?_[A-Za-z]\w*"
)


def test_no_docstring_refers_to_a_private_name():
    """Private helpers are named as plain literals, never as references
    (found here in a second, rather than by the site build)."""
    assert PRIVATE_REFERENCE.search("(:meth:`_Search.descend`)")
    pairs = "uavugv.planners.pairs"
    assert PRIVATE_REFERENCE.search(f":class:`~{pairs}._Replay`")
    assert not PRIVATE_REFERENCE.search(f":func:`~{pairs}.replay`")
    assert not PRIVATE_REFERENCE.search(":func:`plan_fleet`")
    found = [
        f"{path.relative_to(ROOT)}:{n}: {line.strip()}"
        for path in sorted((ROOT / "uavugv").rglob("*.py"))
        for n, line in enumerate(path.read_text().splitlines(), 1)
        if PRIVATE_REFERENCE.search(line)
    ]
    assert not found, "\n".join(found)
