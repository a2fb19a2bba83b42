"""The documentation site builds with warnings as errors: every page, the
API reference from the docstrings, the command line from the parser and
the tutorials executed (but for those that plan for long, which nbval
runs), and a broken cross-reference fails the build."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))


def _sphinx(src: Path, conf: Path, out: Path, *options: str, env=None):
    return subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q",
         "-c", str(conf), "-d", str(out / ".doctrees"), *options,
         str(src), str(out)],
        cwd=src, capture_output=True, text=True,
        env=None if env is None else {**os.environ, **env},
    )  # fmt: skip


#: The tutorials that plan for tens of seconds. The suite runs every cell
#: of every notebook already (nbval), so the site test does not run these a
#: second time; the others are executed at build time, as the real build
#: executes all (their outputs are the same kinds: text, figures, widgets
#: and 3D views in their text form).
PLANNING = (
    "01_quickstart",
    "09_fleets",
    "10_real_map",
    "11_best",
    "12_sweeps",
)
EXECUTED = [n for n in NOTEBOOKS if n not in PLANNING]


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The site built as CI builds it, the notebooks executed afresh (no
    cache from an earlier build) but for :data:`PLANNING`."""
    out = tmp_path_factory.mktemp("site")
    done = _sphinx(
        ROOT, ROOT / "docs", out, "-D", "nb_execution_mode=force",
        env={"UAVUGV_DOCS_NOT_EXECUTED": ",".join(PLANNING)},
    )  # fmt: skip
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-6000:]
    return out


def test_every_page_is_built(site):
    """Front page, getting started, the model, CLI, API, every tutorial
    and every results page."""
    pages = ["docs/index", "docs/getting-started", "docs/tutorials",
             "docs/model", "docs/cli", "docs/api", "docs/results",
             "data/results/benchmark", "data/results/fleets",
             "data/results/sweep/sweep"]  # fmt: skip
    pages += [f"notebooks/{n}" for n in NOTEBOOKS]
    missing = [p for p in pages if not (site / f"{p}.html").exists()]
    assert not missing
    assert "docs/index.html" in (site / "index.html").read_text()


def test_the_api_reference_documents_the_public_names(site):
    """Every name ``uavugv`` re-exports has its entry in the API page."""
    import uavugv

    html = (site / "docs" / "api.html").read_text()
    anchors = set(re.findall(r'id="(uavugv\.[\w.]+)"', html))
    public = [n for n in dir(uavugv) if not n.startswith("_")]
    undocumented = []
    for name in public:
        obj = getattr(uavugv, name)
        module = getattr(obj, "__module__", None)
        if module is None or not module.startswith("uavugv"):
            continue  # a constant such as METHODS is checked below
        if f"{module}.{name}" not in anchors:
            undocumented.append(f"{module}.{name}")
    assert not undocumented
    assert "uavugv.planners.api.METHODS" in anchors


def test_the_command_line_page_lists_every_sub_command(site):
    from uavugv.cli import build_parser

    html = (site / "docs" / "cli.html").read_text()
    sub = next(
        a
        for a in build_parser()._actions  # noqa: SLF001 (argparse's)
        if a.dest == "command"
    )
    for name in sub.choices:
        assert f'href="#uavugv-{name}"' in html, name
    assert "--capacity" in html and "--peer-scenarios" in html


def test_the_tutorials_carry_their_outputs(site):
    """Executed at build time: each tutorial page shows printed output,
    and the ones that plot show their figures; a tutorial left out of the
    execution is still a page, without outputs."""
    assert set(PLANNING) < set(NOTEBOOKS) and len(EXECUTED) >= 6
    for name in EXECUTED:
        html = (site / "notebooks" / f"{name}.html").read_text()
        assert "cell_output" in html, name
    plotted = [
        n
        for n in EXECUTED
        if "<img" in (site / "notebooks" / f"{n}.html").read_text()
    ]
    assert len(plotted) >= 5, plotted
    for name in PLANNING:
        html = (site / "notebooks" / f"{name}.html").read_text()
        assert "cell_output" not in html, name


def test_a_broken_cross_reference_fails_the_build(tmp_path):
    """The site's own settings (nitpicky, -W) turn a reference to an
    object that does not exist into a failed build; the same page with
    a real reference builds."""
    src = tmp_path / "src"
    src.mkdir()
    conf = (ROOT / "docs" / "conf.py").read_text()
    for site_only, here in [
        ('root_doc = "docs/index"', 'root_doc = "index"'),
        ("include_patterns = [", "include_patterns = ['*.md',"),
        ('html_extra_path = ["_root"]', "html_extra_path = []"),
    ]:
        assert site_only in conf
        conf = conf.replace(site_only, here)
    (src / "conf.py").write_text(conf)
    page = (
        "# Page\n\n```{{eval-rst}}\n.. py:function:: uavugv.example()\n\n"
        "See :func:`uavugv.{}`.\n```\n"
    )
    (src / "index.md").write_text(page.format("example"))
    good = _sphinx(src, src, tmp_path / "good")
    assert good.returncode == 0, good.stderr[-3000:]
    (src / "index.md").write_text(page.format("no_such"))
    bad = _sphinx(src, src, tmp_path / "bad")
    assert bad.returncode != 0
    assert "uavugv.no_such" in bad.stderr


def test_every_module_has_its_place_in_the_api_reference():
    """A new module cannot be left out of the API page (the command-line
    modules are documented by the command-line page instead)."""
    import pkgutil

    import uavugv

    listed = set(
        re.findall(
            r"automodule:: ([\w.]+)", (ROOT / "docs" / "api.md").read_text()
        )
    )
    modules = {"uavugv"} | {
        m.name
        for m in pkgutil.walk_packages(uavugv.__path__, "uavugv.")
        if not m.name.rsplit(".", 1)[-1].startswith("_")
        and not m.name.startswith("uavugv.cli")
    }
    assert modules - listed == set()
    assert listed - modules == set()
