"""The fleet on the finest road network: a path gains exactly the cut
nodes that lie on its segments, in order, and a plan on the coarse
network is left as it is."""

from __future__ import annotations

import numpy as np
import pytest

from uavugv.planners.roads import through


def test_a_path_gains_the_cut_nodes_on_its_segments_in_order():
    cuts = np.array([[3.0, 0.0], [1.0, 0.0], [5.0, 5.0], [10.0, 2.0]])
    path = ((0.0, 0.0), (10.0, 0.0), (10.0, 4.0))
    out = through(path, cuts)
    assert out == (
        (0.0, 0.0), (1.0, 0.0), (3.0, 0.0), (10.0, 0.0), (10.0, 2.0),
        (10.0, 4.0),
    )  # fmt: skip


@pytest.mark.parametrize("seed", range(4))
def test_nodes_off_the_path_or_at_its_ends_are_not_added(seed):
    rng = np.random.default_rng(seed)
    path = tuple(map(tuple, rng.uniform(0, 100, (4, 2))))
    off = rng.uniform(200, 300, (5, 2))
    ends = np.array(path[:1] + path[-1:])
    assert through(path, np.vstack([off, ends])) == path
