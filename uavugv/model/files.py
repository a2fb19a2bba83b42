"""JSON and text files: atomic writes and reads with one-line errors.

Every file the project writes (plans, scenarios, results, pages) goes
through :func:`write_text`: a temporary file renamed into place, so that an
interrupted run leaves no partial file.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import numpy as np

from ..errors import InputError


def _json_default(value):
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"cannot write {type(value).__name__} to JSON")


def write_json(path, data: dict) -> Path:
    """Write JSON atomically (see :func:`write_text`)."""
    text = json.dumps(data, default=_json_default, allow_nan=False)
    return write_text(path, text + "\n")


def write_text(path, text: str) -> Path:
    """Write a text file atomically: a temporary file renamed into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(
        dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"
    )
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def read_json(path) -> dict:
    """Read a JSON object from a file, with a one-line error if it fails."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory, not a file") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text (JSON) file") from None
    if not text.strip():
        raise InputError(f"{path}: the file is empty")
    try:
        data = json.loads(text, parse_constant=_reject_constant)
    except json.JSONDecodeError as exc:
        raise InputError(
            f"{path}: not valid JSON ({exc.msg} at line {exc.lineno}, "
            f"column {exc.colno}); is the file truncated?"
        ) from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a JSON object at the top level")
    return data


def _reject_constant(name: str):
    raise InputError(
        f"the file holds {name}, which is not a number: give finite values"
    )
