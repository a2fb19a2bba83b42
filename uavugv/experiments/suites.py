"""The benchmark suites: three suites of three scales x ten scenarios.

- ``free``: the paper's Table 2 (scale factors 1.5 / 3 / 9, i.e. 16 / 22 /
  39 km maps, with 30 / 60 / 100 points), free terrain.
- ``road``: road networks like the authors' reference code (12 / 20 / 34
  nodes per branch in 10 / 15 / 24 mile squares); scenarios with an odd
  number are type A (the points are the road nodes), even ones type B (plus
  points scattered off the road, which only the UAV can visit).
- ``grid``: a Manhattan street grid (streets every 3 km) on the free
  suite's maps (scale factors 1.5 / 3 / 9, 30 / 60 / 100 points), every
  point scattered off the streets, up to 1.5 km away: only the UAV can
  visit them, and the UGV can stop anywhere on a street.
- ``peer``: the authors' own three scenarios, read from the folder that
  ``UAVUGV_PEER_SCENARIOS`` (or ``uavugv reproduce --peer-scenarios``)
  names: they carry no licence, so the project ships none.

Seeds are fixed: scenario k (1..10) of scale s uses seed 100 * s_index + k,
so :func:`write_suites` always writes the same files.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import InputError
from ..model.io import read_scenario, write_scenario
from ..model.scenario import Scenario
from .generate import free_scenario, grid_scenario, road_scenario

SUITES = ("free", "road", "grid", "peer")
#: The suites the generator writes.
GENERATED = ("free", "road", "grid")
SCALES = ("small", "medium", "large")
COUNT = 10


def suite_seed(scale: str, index: int) -> int:
    """The seed of scenario ``index`` (1-based) of ``scale``."""
    return 100 * SCALES.index(scale) + index


def scenario_name(scale: str, index: int) -> str:
    return f"{scale}-{index:02d}"


def make_scenario(suite: str, scale: str, index: int) -> Scenario:
    """Scenario ``index`` (1..10) of a generated suite."""
    if scale not in SCALES:
        raise InputError(f"unknown scale {scale!r}: use {', '.join(SCALES)}")
    seed = suite_seed(scale, index)
    name = f"{suite}-{scenario_name(scale, index)}"
    if suite == "free":
        return free_scenario(scale, seed=seed, name=name)
    if suite == "road":
        kind = "A" if index % 2 else "B"
        return road_scenario(scale, kind, seed=seed, name=name)
    if suite == "grid":
        return grid_scenario(scale, seed=seed, name=name)
    raise InputError(
        f"suite {suite!r} is not generated: use {', '.join(GENERATED)}"
    )


def write_suites(folder, count: int = COUNT) -> list[Path]:
    """Write the generated suites under ``folder``/{suite}/."""
    out = []
    for suite in GENERATED:
        for scale in SCALES:
            for index in range(1, count + 1):
                name = f"{scenario_name(scale, index)}.json"
                path = Path(folder) / suite / name
                out.append(
                    write_scenario(make_scenario(suite, scale, index), path)
                )
    return out


#: Where the paper authors' three scenarios are looked for (they carry no
#: licence, so the project ships none): a folder with small.json,
#: medium.json and large.json.
PEER_VARIABLE = "UAVUGV_PEER_SCENARIOS"


def peer_folder() -> Path | None:
    """The folder of the authors' scenarios, from the environment variable
    ``UAVUGV_PEER_SCENARIOS`` (``uavugv reproduce --peer-scenarios`` sets
    it); ``None`` when it is not set."""
    value = os.environ.get(PEER_VARIABLE)
    return Path(value) if value else None


def suite_files(suite: str, scale: str, count: int, folder) -> list[Path]:
    """The scenario files of a suite and scale (peer: one file a scale)."""
    if suite == "peer":
        folder = peer_folder()
        path = None if folder is None else folder / f"{scale}.json"
        if path is None or not path.exists():
            where = (
                "not set" if folder is None else f"{folder}, no {scale}.json"
            )
            raise InputError(
                f"the authors' scenarios are not found ({PEER_VARIABLE} "
                f"{where}): point --peer-scenarios at the folder of their "
                "small.json, medium.json and large.json, or leave out "
                "--suites peer"
            )
        return [path]
    if suite not in SUITES:
        raise InputError(f"unknown suite {suite!r}: use {', '.join(SUITES)}")
    files = [
        Path(folder) / suite / f"{scenario_name(scale, i)}.json"
        for i in range(1, count + 1)
    ]
    missing = [f for f in files if not f.exists()]
    if missing:
        # A suite folder that lacks files is written on the fly, so that a
        # fresh checkout with data/ removed still reproduces.
        for f in missing:
            index = int(f.stem.split("-")[1])
            write_scenario(make_scenario(suite, scale, index), f)
    return files


def load(path) -> Scenario:
    return read_scenario(path)
