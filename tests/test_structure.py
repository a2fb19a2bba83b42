"""The package's shape: layers that import only downwards, short
functions and modules, a light ``import uavugv``, a test module for every
module."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "uavugv"
TESTS = Path(__file__).resolve().parent

#: What each layer may import from uavugv (besides itself).
ALLOWED = {
    "errors": set(),
    "model": {"errors"},
    "solvers": {"errors", "model"},
    "planners": {"errors", "model", "solvers"},
    "verify": {"errors", "model"},
    "experiments": {
        "errors",
        "model",
        "solvers",
        "planners",
        "verify",
        "views",
    },
    "views": {"errors", "model", "planners", "experiments"},
    "cli": {
        "cli_args",
        "cli_files",
        "cli_runs",
        "errors",
        "model",
        "solvers",
        "planners",
        "verify",
        "experiments",
        "views",
    },
    "cli_files": {"errors", "model", "experiments", "views"},
    "cli_runs": {"cli_args", "errors", "model", "experiments"},
    "cli_args": set(),
    "__init__": {
        "errors",
        "model",
        "planners",
        "verify",
        "experiments",
    },
    "__main__": {"cli"},
}
#: Layers that may import views (which load matplotlib, viser,
#: ipywidgets) only inside functions, never at import time.
LAZY_VIEWS = {"experiments", "cli", "cli_files", "cli_runs"}


def _modules():
    return sorted(p for p in PACKAGE.rglob("*.py"))


def _layer(path: Path) -> str:
    rel = path.relative_to(PACKAGE)
    return rel.parts[0].removesuffix(".py")


def _uavugv_imports(path: Path):
    """(layer imported, at module level?) for every uavugv import."""
    tree = ast.parse(path.read_text())
    rel = path.relative_to(PACKAGE)
    package = list(rel.parts[:-1])
    top_level = set(map(id, tree.body))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                target = [*base, *(node.module or "").split(".")]
            elif (node.module or "").startswith("uavugv"):
                target = node.module.split(".")[1:]
            else:
                continue
            target = [t for t in target if t]
            names = [a.name for a in node.names]
            layer = target[0] if target else names[0]
            yield layer, id(node) in top_level
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("uavugv."):
                    yield alias.name.split(".")[1], id(node) in top_level


@pytest.mark.parametrize(
    "path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE))
)
def test_layers_import_only_downwards(path):
    """Each module imports only the layers below its own."""
    layer = _layer(path)
    for target, top in _uavugv_imports(path):
        if target == layer:
            continue
        assert target in ALLOWED[layer], f"{layer} imports {target}"
        if target == "views" and layer in LAZY_VIEWS:
            assert not top, f"{path.name} imports views at import time"


def _code_lines(lines, node) -> int:
    body = node.body
    doc = set()
    if (
        body
        and isinstance(body[0], ast.Expr)
        and isinstance(body[0].value, ast.Constant)
        and isinstance(body[0].value.value, str)
    ):
        doc = set(range(body[0].lineno, body[0].end_lineno + 1))
    return sum(
        1
        for i in range(node.lineno, node.end_lineno + 1)
        if i not in doc
        and lines[i - 1].strip()
        and not lines[i - 1].strip().startswith("#")
    )


def test_functions_and_modules_are_short():
    """No function over 100 lines of code, no module over 500 lines."""
    long = []
    for path in _modules():
        text = path.read_text()
        lines = text.splitlines()
        if len(lines) > 500:
            long.append(f"{path.name}: {len(lines)} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = _code_lines(lines, node)
                if n > 100:
                    long.append(f"{path.name}:{node.name}: {n} lines")
    assert not long, long


def test_import_is_light():
    """``import uavugv`` loads none of matplotlib, viser, ipywidgets."""
    code = (
        "import sys, uavugv; "
        "print([m for m in ('matplotlib', 'viser', 'ipywidgets') "
        "if m in sys.modules])"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == "[]"


#: Modules whose tests live in their package's test module.
_FOLDED = {"verify": "verify", "plotting": "plotting"}


def test_every_module_has_a_test_module():
    """tests/ mirrors the package: test_<module>.py for each module."""
    missing = []
    for path in _modules():
        if path.name in ("__init__.py", "__main__.py"):
            continue
        folder = path.parent.name
        name = _FOLDED.get(folder, path.stem)
        if not (TESTS / f"test_{name}.py").exists():
            missing.append(str(path.relative_to(PACKAGE)))
    assert not missing, missing


def test_lint_is_clean():
    """ruff (with SLF: no private member used across modules) passes."""
    pytest.importorskip("ruff")
    root = PACKAGE.parent
    out = subprocess.run(
        [sys.executable, "-m", "ruff", "check", "uavugv", "tests"],
        cwd=root,
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
