"""Tables of benchmark results in the paper's layout (Markdown).

Rows are dicts as written to ``results.csv``. Improvements are over
``ugv-only`` on the same scenario: 100 * (1 - coop / ugv-only), positive
when the cooperative mission is shorter (or uses less energy).
"""

from __future__ import annotations

import statistics
from collections import defaultdict

PAPER_CP = {  # the paper's mean improvements of the CP method (Tables 3, 4)
    "small": (26.9, 49.5),
    "medium": (26.2, 46.5),
    "large": (-6.4, 19.9),
}


def _key(row):
    return (row["suite"], row["scale"], row["scenario"], row["recharge"])


def improvements(rows, metric: str) -> dict:
    """{(suite, scale, scenario, recharge, method): improvement %}."""
    base = {
        _key(r): float(r[metric])
        for r in rows
        if r["method"] == "ugv-only" and r["feasible"]
    }
    out = {}
    for r in rows:
        k = _key(r)
        if r["method"] != "ugv-only" and r["feasible"] and k in base:
            out[(*k, r["method"])] = 100 * (1 - float(r[metric]) / base[k])
    return out


def _names(rows, suite: str, scale: str, recharge: str) -> list[str]:
    """The scenarios of one suite, scale and recharge model, sorted."""
    return sorted(
        {
            r["scenario"]
            for r in rows
            if r["suite"] == suite
            and r["scale"] == scale
            and r["recharge"] == recharge
        }
    )


def _methods(rows):
    seen = []
    for r in rows:
        if r["method"] not in seen:
            seen.append(r["method"])
    order = ["ugv-only", "paper-greedy", "paper-cp", "best"]
    return sorted(seen, key=lambda m: (order.index(m) if m in order else 9, m))


def _fmt(x, digits=1):
    return "n/a" if x is None else f"{x:.{digits}f}"


def paper_tables(rows) -> str:
    """Route time and energy tables per suite and scale (paper Tables 3-4)."""
    methods = _methods(rows)
    coop = [m for m in methods if m != "ugv-only"]
    value = {(*_key(r), r["method"]): r for r in rows}
    parts = []
    groups = sorted({(r["suite"], r["recharge"]) for r in rows})
    for metric, label, col, digits in (
        ("mission_time_min", "Route time (min)", "time", 0),
        ("energy_mj", "Total energy (MJ)", "energy", 2),
    ):
        imp = improvements(rows, metric)
        for suite, recharge in groups:
            parts.append(
                f"### {label}: suite `{suite}`, recharge `{recharge}`\n"
            )
            head = ["scale", "scenario", *methods] + [
                f"{m} improvement %" for m in coop
            ]
            parts.append("| " + " | ".join(head) + " |")
            parts.append("|" + "---|" * len(head))
            for scale in ("small", "medium", "large"):
                names = _names(rows, suite, scale, recharge)
                for name in names:
                    cells = [scale, name]
                    for m in methods:
                        r = value.get((suite, scale, name, recharge, m))
                        ok = r is not None and r["feasible"]
                        cells.append(
                            _fmt(float(r[metric]), digits)
                            if ok
                            else "infeasible"
                            if r
                            else "-"
                        )
                    for m in coop:
                        cells.append(
                            _fmt(imp.get((suite, scale, name, recharge, m)))
                        )
                    parts.append("| " + " | ".join(cells) + " |")
                if names:
                    cells = [scale, "**mean**"]
                    for m in methods:
                        vals = [
                            float(
                                value[(suite, scale, n, recharge, m)][metric]
                            )
                            for n in names
                            if value.get(
                                (suite, scale, n, recharge, m), {}
                            ).get("feasible")
                        ]
                        cells.append(
                            _fmt(statistics.mean(vals), digits)
                            if vals
                            else "-"
                        )
                    for m in coop:
                        vals = [
                            imp[(suite, scale, n, recharge, m)]
                            for n in names
                            if (suite, scale, n, recharge, m) in imp
                        ]
                        cells.append(
                            _fmt(statistics.mean(vals)) if vals else "n/a"
                        )
                    parts.append("| " + " | ".join(cells) + " |")
            parts.append("")
        del col
    return "\n".join(parts)


def compute_table(rows) -> str:
    """Compute time per method and scale (paper Fig. 8): mean, max (s)."""
    methods = _methods(rows)
    stats = defaultdict(list)
    for r in rows:
        stats[(r["suite"], r["scale"], r["method"])].append(
            float(r["compute_s"])
        )
    lines = [
        "| suite | scale | "
        + " | ".join(f"{m} mean / max (s)" for m in methods)
        + " |",
        "|---|---|" + "---|" * len(methods),
    ]
    for suite in sorted({r["suite"] for r in rows}):
        for scale in ("small", "medium", "large"):
            cells = []
            for m in methods:
                v = stats.get((suite, scale, m))
                cells.append(
                    f"{statistics.mean(v):.1f} / {max(v):.1f}" if v else "-"
                )
            if any(c != "-" for c in cells):
                lines.append(
                    f"| {suite} | {scale} | " + " | ".join(cells) + " |"
                )
    return "\n".join(lines)


def headline(rows, method: str = "paper-cp", suite: str = "free") -> str:
    """Mean improvements per scale next to the paper's (CP method)."""
    t = improvements(rows, "mission_time_min")
    e = improvements(rows, "energy_mj")
    lines = [
        f"| scale | `{method}` time % | paper CP time % | `{method}` energy "
        "% | paper CP energy % |",
        "|---|---|---|---|---|",
    ]
    for scale in ("small", "medium", "large"):
        tv = [
            v
            for k, v in t.items()
            if k[0] == suite
            and k[1] == scale
            and k[4] == method
            and k[3] == "rate"
        ]
        ev = [
            v
            for k, v in e.items()
            if k[0] == suite
            and k[1] == scale
            and k[4] == method
            and k[3] == "rate"
        ]
        pt, pe = PAPER_CP[scale]
        lines.append(
            f"| {scale} | {_fmt(statistics.mean(tv)) if tv else 'n/a'} | "
            f"{pt} | {_fmt(statistics.mean(ev)) if ev else 'n/a'} | {pe} |"
        )
    return "\n".join(lines)


def best_table(rows, method: str = "best", versus: str = "paper-cp") -> str:
    """Per suite and scale: ``method`` against ``versus`` and ugv-only.

    Columns: mean mission time of both, the mean per-scenario reduction
    (100 * (1 - method / versus)), how many scenarios ``method`` is worse
    than either, mean energy, the ratio of mean compute times, and the mean
    gap to the lower bound.
    """
    by = {(*_key(r), r["method"]): r for r in rows if r["feasible"]}
    lines = [
        f"| suite | scale | recharge | n | {versus} min | {method} min | "
        f"reduction % | worse than {versus} | worse than ugv-only | "
        f"{versus} MJ | {method} MJ | compute ratio | {method} gap % |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    groups = sorted(
        {(r["suite"], r["scale"], r["recharge"]) for r in rows},
        key=lambda g: (g[0], ("small", "medium", "large").index(g[1]), g[2]),
    )
    for suite, scale, recharge in groups:
        names = _names(rows, suite, scale, recharge)
        pairs = [
            (
                by.get((suite, scale, n, recharge, versus)),
                by.get((suite, scale, n, recharge, method)),
                by.get((suite, scale, n, recharge, "ugv-only")),
            )
            for n in names
        ]
        pairs = [p for p in pairs if p[0] and p[1]]
        if not pairs:
            continue
        f = lambda r, k: float(r[k])  # noqa: E731
        red = [
            100 * (1 - f(b, "mission_time_min") / f(a, "mission_time_min"))
            for a, b, _ in pairs
        ]
        worse_cp = sum(
            f(b, "mission_time_min") > f(a, "mission_time_min") + 1e-6
            for a, b, _ in pairs
        )
        worse_u = sum(
            u is not None
            and f(b, "mission_time_min") > f(u, "mission_time_min") + 1e-6
            for _, b, u in pairs
        )
        ca = statistics.mean(f(a, "compute_s") for a, _, _ in pairs)
        cb = statistics.mean(f(b, "compute_s") for _, b, _ in pairs)
        gaps = [
            100 * f(b, "gap")
            for _, b, _ in pairs
            if b.get("gap") not in ("", None)
        ]
        ta = statistics.mean(f(a, "mission_time_min") for a, _, _ in pairs)
        tb = statistics.mean(f(b, "mission_time_min") for _, b, _ in pairs)
        lines.append(
            f"| {suite} | {scale} | {recharge} | {len(pairs)} | "
            f"{ta:.0f} | {tb:.0f} | "
            f"{statistics.mean(red):.1f} | {worse_cp} | {worse_u} | "
            f"{statistics.mean(f(a, 'energy_mj') for a, _, _ in pairs):.1f} | "
            f"{statistics.mean(f(b, 'energy_mj') for _, b, _ in pairs):.1f} | "
            f"{cb / ca if ca else float('nan'):.2f} | "
            f"{statistics.mean(gaps) if gaps else float('nan'):.1f} |"
        )
    return "\n".join(lines)


def plan_table(rows, baseline=None) -> str:
    """One line per plan: mission, energy, stops, flights, the time saved
    against ``baseline`` (the UGV alone) and the compute time."""
    head = (
        f"{'method':<14}{'mission min':>12}{'energy MJ':>11}{'stops':>7}"
        f"{'flights':>9}{'time vs ugv-only':>18}{'compute s':>11}"
    )
    lines = [head, "-" * len(head)]
    for p in rows:
        m = p.metrics
        if baseline is None or p is baseline:
            vs = "n/a" if baseline is None else "-"
        else:
            base = baseline.metrics.mission_time
            # An empty scenario: both missions take no time.
            gain = 1 - m.mission_time / base if base > 0 else 0.0
            vs = f"{100 * gain:+.1f} %"
        lines.append(
            f"{_label(p):<14}{m.mission_time / 60:>12.1f}"
            f"{m.total_energy / 1e6:>11.2f}{len(p.stops):>7}"
            f"{m.flights:>9}{vs:>18}{p.info.compute_time or 0:>11.1f}"
        )
    return "\n".join(lines)


def _label(p) -> str:
    """The method, with the fleet for a fleet plan (``best 2x1``)."""
    fleet = getattr(p, "fleet", None)
    return p.method if fleet is None else f"{p.method} {fleet.k}x{fleet.m}"


def bound_line(p) -> str:
    """The lower bound on any mission and how far this plan is from it."""
    if p.info.lower_bound is None:
        return "lower bound: none for this plan"
    bound = p.info.lower_bound.bound if p.info.lower_bound else 0.0
    gap = p.info.gap or 0.0
    return (
        f"lower bound on any mission: {bound / 60:.1f} min (gap "
        f"{100 * gap:.0f} %: no plan can be shorter than "
        f"{100 * (1 - gap):.0f} % of this {p.method} mission)"
    )


def fleet_of_label(label: str) -> tuple[int, int, int]:
    """(uavs, ugvs, chargers) of a ``{uavs}x{ugvs}c{chargers}`` label
    (:func:`~uavugv.experiments.runner.fleet_label`): ``2x1c2`` is
    (2, 1, 2); ``ValueError`` if it is not such a label."""
    uavs, rest = label.split("x")
    ugvs, chargers = rest.split("c")
    return int(uavs), int(ugvs), int(chargers)


def _fleet_order(label: str):
    """Sort ``{k}x{m}c{c}`` labels by UGVs, then UAVs, then chargers."""
    k, m, c = fleet_of_label(label)
    return m, k, c


def _column(by, group, names, fleet, key) -> list[float]:
    suite, scale, recharge, method = group
    return [
        float(by[(suite, scale, n, recharge, method, fleet)][key])
        for n in names
    ]


def _groups(rows) -> list[tuple[str, str, str, str]]:
    """The (suite, scale, recharge, method) groups of ``rows``, by suite,
    then scale from small up, then method."""
    return sorted(
        {(r["suite"], r["scale"], r["recharge"], r["method"]) for r in rows},
        key=lambda g: (g[0], ("small", "medium", "large").index(g[1]), g[3]),
    )


def fleet_table(rows, single: str = "1x1c1") -> str:
    """Per suite, scale and method: the mean mission of each fleet
    (``{uavs}x{ugvs}c{chargers}``) over the scenarios every fleet planned,
    its change against one UAV and one UGV, how many scenarios it is
    slower than that, how many plans verify, the most compute and the
    mean gap to the fleet's lower bound."""
    by = {
        (*_key(r), r["method"], r.get("fleet") or single): r
        for r in rows
        if r["feasible"]
    }
    # Scenarios without the one-UAV plan to compare with are left out.
    fleets = sorted(
        {single} | {r.get("fleet") or single for r in rows}, key=_fleet_order
    )
    lines = [
        "| suite | scale | method | fleet | n | mission min | vs 1x1c1 % | "
        "slower than 1x1c1 | valid | compute max s | gap % |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for suite, scale, recharge, method in _groups(rows):
        names = [
            n
            for n in _names(rows, suite, scale, recharge)
            if all(
                (suite, scale, n, recharge, method, f) in by for f in fleets
            )
        ]
        if not names:
            continue

        group = (suite, scale, recharge, method)
        values = lambda fleet, key, g=group, ns=names: _column(  # noqa: E731
            by, g, ns, fleet, key
        )
        base = values(single, "mission_time_min")
        for fleet in fleets:
            mine = values(fleet, "mission_time_min")
            got = [
                by[(suite, scale, n, recharge, method, fleet)] for n in names
            ]
            gaps = [100 * float(r["gap"]) for r in got if r["gap"] != ""]
            change = 100 * (statistics.mean(mine) / statistics.mean(base) - 1)
            slower = sum(a > b + 1e-6 for a, b in zip(mine, base))
            lines.append(
                f"| {suite} | {scale} | {method} | {fleet} | {len(names)} | "
                f"{statistics.mean(mine):.1f} | {change:+.1f} | {slower} | "
                f"{sum(bool(r['valid']) for r in got)} | "
                f"{max(values(fleet, 'compute_s')):.1f} | "
                f"{statistics.mean(gaps) if gaps else float('nan'):.1f} |"
            )
    return "\n".join(lines)


def fleet_scenario_table(rows, single: str = "1x1c1") -> str:
    """Per suite, scale and method: each scenario's mission (min) with
    each fleet, one column per fleet from one UAV and one UGV up
    (``infeasible`` where the fleet found no plan, ``-`` where it was not
    planned), and their means over the scenarios every fleet planned."""
    by = {(*_key(r), r["method"], r.get("fleet") or single): r for r in rows}
    fleets = sorted({r.get("fleet") or single for r in rows}, key=_fleet_order)
    lines = [
        "| suite | scale | method | scenario | " + " | ".join(fleets) + " |",
        "|---|---|---|---|" + "---|" * len(fleets),
    ]
    for suite, scale, recharge, method in _groups(rows):
        planned = {}
        for name in _names(rows, suite, scale, recharge):
            got = [
                by.get((suite, scale, name, recharge, method, f))
                for f in fleets
            ]
            if not any(got):
                continue
            cells = [
                "-"
                if r is None
                else f"{float(r['mission_time_min']):.1f}"
                if r["feasible"]
                else "infeasible"
                for r in got
            ]
            lines.append(
                f"| {suite} | {scale} | {method} | {name} | "
                + " | ".join(cells)
                + " |"
            )
            if all(r is not None and r["feasible"] for r in got):
                planned[name] = [float(r["mission_time_min"]) for r in got]
        if planned:
            means = [statistics.mean(c) for c in zip(*planned.values())]
            lines.append(
                f"| {suite} | {scale} | {method} | **mean** "
                f"({len(planned)}) | "
                + " | ".join(f"{m:.1f}" for m in means)
                + " |"
            )
    return "\n".join(lines)
