from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt

from ...experiments.sweep import summary

_LABELS = {
    "capacity_kj": "UAV capacity (kJ)",
    "uav_speed": "UAV speed (m/s)",
    "recharge": "recharge model",
    "uavs": "UAVs on the UGV",
}


def plot_sweep(rows, parameter: str, axes=None) -> None:
    """Mission time and energy against ``parameter``: the median over the
    scenarios per method, the quartiles shaded."""
    if axes is None:
        _, axes = plt.subplots(1, 2, figsize=(10, 3.5))
    groups = summary(rows, parameter)
    methods = sorted({g["method"] for g in groups})
    values = sorted({g[parameter] for g in groups}, key=str)
    numeric = all(isinstance(v, (int, float)) for v in values)
    for method in methods:
        mine = [g for g in groups if g["method"] == method]
        mine.sort(key=lambda g: g[parameter] if numeric else str(g[parameter]))
        x = [
            g[parameter] if numeric else values.index(g[parameter])
            for g in mine
        ]
        for ax, key, unit in (
            (axes[0], "mission", "mission (min)"),
            (axes[1], "energy", "energy (MJ)"),
        ):
            (line,) = ax.plot(
                x, [g[f"{key}_median"] for g in mine], "o-", label=method
            )
            ax.fill_between(
                x,
                [g[f"{key}_q1"] for g in mine],
                [g[f"{key}_q3"] for g in mine],
                color=line.get_color(),
                alpha=0.2,
            )
            ax.set_ylabel(unit)
    for ax in axes:
        ax.set_xlabel(_LABELS.get(parameter, parameter))
        if not numeric:
            ax.set_xticks(range(len(values)), [str(v) for v in values])
        ax.legend(fontsize="x-small")
    axes[0].set_title("median and quartiles over the scenarios", fontsize=9)


def write_sweep_figure(rows, parameters, path) -> Path:
    """One row of two panels (mission, energy) per swept parameter."""
    fig, grid = plt.subplots(
        len(parameters), 2, figsize=(10, 3.3 * len(parameters)), squeeze=False
    )
    for axes, parameter in zip(grid, parameters):
        plot_sweep(rows, parameter, axes=axes)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
