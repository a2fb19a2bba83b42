"""Sphinx configuration of the uavugv documentation site.

Build it (``pip install -e '.[docs]'``) from the repository's root, which
is the source directory so that the tutorials are the notebooks in
``notebooks/`` and the benchmark pages the tables in ``data/results/``,
as they are, not copies::

    python -m sphinx -W --keep-going -c docs . docs/_build/html

``-W`` turns every warning (a broken cross-reference, a docstring numpydoc
cannot parse, a notebook cell that raises) into an error; the test suite
runs this build (``tests/test_site.py``).
"""

from __future__ import annotations

import os

import uavugv

project = "uavugv"
author = "the uavugv developers"
copyright = "2026, the uavugv developers"
release = uavugv.__version__
version = release

root_doc = "docs/index"
# The source directory is the repository: read only the pages of the site.
include_patterns = [
    "docs/*.md",
    "notebooks/*.ipynb",
    "data/results/*.md",
    "data/results/sweep/sweep.md",
]
exclude_patterns = ["docs/_build/**", "**/.ipynb_checkpoints/**"]

extensions = [
    "myst_nb",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinxarg.ext",
]

# Markdown pages: headings get anchors, so `model.md#vehicles` resolves.
myst_heading_anchors = 3
myst_enable_extensions = ["colon_fence", "dollarmath"]

# The tutorials are executed when the site is built, so their outputs are
# those of this version (the notebooks are committed without outputs).
# A cell that raises fails the build.
nb_execution_mode = "cache"
nb_execution_cache_path = "docs/_build/.jupyter_cache"
# A cell that takes longer fails; 90 s is 3x the slowest cell under load.
# (nbclient sometimes waits out the timeout on a widget cell that has
# long finished, jupyter/nbclient#312, so it must not be huge.)
nb_execution_timeout = 300
nb_execution_raise_on_error = True
# Tutorials not executed (their names, comma-separated, in the environment
# variable UAVUGV_DOCS_NOT_EXECUTED): the test suite runs every notebook
# already (nbval), and its site build skips the ones that plan for long.
nb_execution_excludepatterns = [
    f"notebooks/{name}.ipynb"
    for name in os.environ.get("UAVUGV_DOCS_NOT_EXECUTED", "").split(",")
    if name
]
nb_execution_show_tb = True
# The 3D view and the widgets render live only with a kernel: the site
# shows their text form.
nb_render_markdown_format = "myst"

# API reference from the numpydoc docstrings.
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "signature"
autosummary_generate = False
numpydoc_show_class_members = False
numpydoc_xref_param_type = False
numpydoc_class_members_toctree = False

# A reference to one of uavugv's own objects that does not resolve is an
# error. Objects of other packages are not linked (the build is offline:
# no intersphinx inventories), so their names are not checked.
nitpicky = True
nitpick_ignore_regex = [
    (
        "py:.*",
        r"(numpy|np|ortools|matplotlib|viser|ipywidgets|pathlib"
        r"|collections|typing|argparse|concurrent|distributed|os"
        r"|datetime|enum|dataclasses)(\..*)?",
    ),
    (
        "py:.*",
        r"(int|float|str|bool|bytes|dict|list|tuple|set|None"
        r"|object|type|callable|Callable|Iterable|Iterator|Sequence"
        r"|Mapping|Any|Path|ndarray|array_like|optional)",
    ),
    # Fragments of generic annotations (``tuple[float, ...]``) that
    # autodoc cannot split into names.
    ("py:class", r".*[\[\]].*"),
]

html_theme = "furo"
html_title = f"uavugv {release}"
html_static_path: list[str] = []
# The site's front page is docs/index.html; the root's index.html sends a
# browser there.
html_extra_path = ["_root"]  # relative to this folder
