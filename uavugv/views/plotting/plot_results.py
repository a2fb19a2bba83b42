"""Figures of benchmark results (paper Fig. 6-8, and cooperative against
UGV-only)."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ._style import axes

METHOD_COLOURS = {
    "ugv-only": "tab:orange",
    "paper-greedy": "tab:green",
    "paper-cp": "tab:blue",
    "best": "tab:purple",
}


def _methods(rows):
    seen = []
    for r in rows:
        if r["method"] not in seen:
            seen.append(r["method"])
    return seen


def plot_per_scenario(
    rows, suite: str, scale: str, metric: str, ax=None
) -> None:
    """Grouped bars of ``metric`` per scenario and method (paper Fig. 6/7)."""
    ax = axes(ax)
    sel = [
        r
        for r in rows
        if r["suite"] == suite
        and r["scale"] == scale
        and r["recharge"] == "rate"
    ]
    names = sorted({r["scenario"] for r in sel})
    methods = _methods(sel)
    width = 0.8 / max(len(methods), 1)
    for j, m in enumerate(methods):
        vals = []
        for n in names:
            r = next(
                (r for r in sel if r["scenario"] == n and r["method"] == m),
                None,
            )
            ok = r is not None and r["feasible"]
            vals.append(float(r[metric]) if ok else np.nan)
        ax.bar(
            np.arange(len(names)) + j * width,
            vals,
            width,
            label=m,
            color=METHOD_COLOURS.get(m),
        )
    ax.set_xticks(
        np.arange(len(names)) + 0.4 - width / 2,
        [n.split("-")[-1] for n in names],
    )
    ax.set_xlabel(f"{suite} {scale} scenario")
    ax.set_ylabel(
        {
            "mission_time_min": "mission time (min)",
            "energy_mj": "energy (MJ)",
        }.get(metric, metric)
    )
    ax.legend(fontsize="x-small")


def plot_compute_times(rows, ax=None) -> None:
    """Mean compute time per method and scale, log scale (paper Fig. 8)."""
    ax = axes(ax)
    methods = _methods(rows)
    scales = ["small", "medium", "large"]
    stats = defaultdict(list)
    for r in rows:
        stats[(r["scale"], r["method"])].append(float(r["compute_s"]))
    width = 0.8 / max(len(methods), 1)
    for j, m in enumerate(methods):
        means = [
            np.mean(stats[(s, m)]) if stats[(s, m)] else np.nan for s in scales
        ]
        ax.bar(
            np.arange(3) + j * width,
            means,
            width,
            label=m,
            color=METHOD_COLOURS.get(m),
        )
    ax.set_xticks(np.arange(3) + 0.4 - width / 2, scales)
    ax.set_yscale("log")
    ax.set_ylabel("mean compute time (s)")
    ax.legend(fontsize="x-small")


def plot_cooperative_vs_ugv(rows, ax=None) -> None:
    """Each cooperative mission time against its scenario's UGV-only time."""
    ax = axes(ax)
    base = {
        (r["suite"], r["scenario"], r["recharge"]): float(
            r["mission_time_min"]
        )
        for r in rows
        if r["method"] == "ugv-only" and r["feasible"]
    }
    for m in _methods(rows):
        if m == "ugv-only":
            continue
        pts = [
            (base[k], float(r["mission_time_min"]))
            for r in rows
            if r["method"] == m
            and r["feasible"]
            and (k := (r["suite"], r["scenario"], r["recharge"])) in base
        ]
        if pts:
            ax.scatter(
                *np.asarray(pts).T, s=14, label=m, color=METHOD_COLOURS.get(m)
            )
    tops = [float(r["mission_time_min"]) for r in rows if r["feasible"]]
    lim = max([*tops, 1.0]) * 1.05
    ax.plot(
        [0, lim],
        [0, lim],
        color="0.5",
        ls=":",
        lw=1,
        label="equal to UGV-only",
    )
    ax.set_xlabel("UGV-only mission (min)")
    ax.set_ylabel("cooperative mission (min)")
    ax.set_aspect("equal")
    ax.legend(fontsize="x-small")


def write_figures(rows, folder) -> list[Path]:
    """All result figures as PNG files in ``folder``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    suites = sorted({r["suite"] for r in rows})
    for metric in ("mission_time_min", "energy_mj"):
        for suite in suites:
            scales = [
                s
                for s in ("small", "medium", "large")
                if any(r["suite"] == suite and r["scale"] == s for r in rows)
            ]
            if not scales:
                continue
            fig, axs = plt.subplots(
                1, len(scales), figsize=(5 * len(scales), 3.6), squeeze=False
            )
            for ax, scale in zip(axs[0], scales):
                plot_per_scenario(rows, suite, scale, metric, ax=ax)
            fig.tight_layout()
            path = folder / f"{suite}-{metric.split('_')[0]}.png"
            fig.savefig(path, dpi=90)
            plt.close(fig)
            written.append(path)
    for name, draw in (
        ("compute-time", plot_compute_times),
        ("cooperative-vs-ugv", plot_cooperative_vs_ugv),
    ):
        fig, ax = plt.subplots(
            figsize=(6, 4.5 if name == "compute-time" else 6)
        )
        draw(rows, ax=ax)
        fig.tight_layout()
        path = folder / f"{name}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)
    return written
