"""A fleet's plan on one road network: the teams' plans may cut long
edges into collinear pieces (the meet-anywhere search does), and the
fleet plan takes the finest of their networks."""

from __future__ import annotations

from dataclasses import replace
from itertools import pairwise

import numpy as np

from ..model.legs import Mode


def on_the_finest_road(scenario, legs, roads):
    """The fleet on one road network: the finest the teams drove on (the
    meet-anywhere search cuts long edges into collinear pieces, the same
    cuts for every team), every drive and ride path given the cut nodes
    it passes through, so that each segment is an edge of that network."""
    finer = [r for r in roads if r is not None]
    if scenario.road is None or not finer:
        return scenario, legs
    road = max(finer, key=lambda r: len(r.nodes))
    if len(road.nodes) == len(scenario.road.nodes):
        return scenario, legs
    cuts = road.nodes[len(scenario.road.nodes) :]
    refined = {
        vid: tuple(
            replace(leg, path=through(leg.path, cuts))
            if leg.mode in (Mode.DRIVE, Mode.RIDE) and len(leg.path) > 1
            else leg
            for leg in timeline
        )
        for vid, timeline in legs.items()
    }
    return scenario.replace(road=road), refined


def through(path, cuts: np.ndarray) -> tuple:
    """``path`` with every cut node that lies on one of its segments."""
    out = [path[0]]
    for a, b in pairwise(path):
        a_, b_ = np.asarray(a), np.asarray(b)
        ab = b_ - a_
        length2 = float(ab @ ab)
        if length2 > 0:
            t = (cuts - a_) @ ab / length2
            foot = a_ + t[:, None] * ab
            off = np.hypot(*(cuts - foot).T)
            on = np.flatnonzero((off <= 1e-6) & (t > 1e-12) & (t < 1 - 1e-12))
            for k in on[np.argsort(t[on], kind="stable")]:
                out.append((float(cuts[k][0]), float(cuts[k][1])))
        out.append(b)
    return tuple(out)
