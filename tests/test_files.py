"""JSON and text files: atomic writes, one-line read errors."""

import json

import pytest

from uavugv import InputError
from uavugv.model.files import read_json, write_json, write_text


def test_failed_write_leaves_no_file(tmp_path):
    """A write that fails half-way leaves neither the file nor a temp."""
    target = tmp_path / "plan.json"
    with pytest.raises(TypeError):
        write_json(target, {"ok": 1, "bad": object()})
    assert list(tmp_path.iterdir()) == []


def test_write_replaces_atomically(tmp_path):
    """An existing file is replaced whole; no temporary file remains."""
    target = tmp_path / "plan.json"
    write_json(target, {"v": 1})
    write_json(target, {"v": 2})
    assert json.loads(target.read_text()) == {"v": 2}
    assert [p.name for p in tmp_path.iterdir()] == ["plan.json"]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty"),
        ("[1, 2]", "JSON object"),
        ('{"a": 1', "truncated"),
        ('{"a": NaN}', "not a number"),
    ],
)
def test_bad_json_is_one_line(tmp_path, text, message):
    """Empty, non-object, truncated or NaN files: one-line InputErrors."""
    path = tmp_path / "f.json"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as err:
        read_json(path)
    assert "\n" not in str(err.value)


def test_text_round_trip(tmp_path):
    """write_text makes missing folders and writes the text whole."""
    path = write_text(tmp_path / "a" / "b.txt", "hello\n")
    assert path.read_text() == "hello\n"
    assert json.loads(json.dumps({"p": str(path)}))["p"].endswith("b.txt")
