"""The ``uavugv`` command line: plan, generate, verify, demo.

Units at this edge: capacity in kJ, speeds in m/s, tables in minutes and MJ.
Every user error prints one line ``uavugv: error: ...`` and exits 2.
"""

from __future__ import annotations

import argparse
import sys
from itertools import product
from pathlib import Path

from .cli_args import fleet_args, positive, run_args, time_limit
from .cli_files import (
    PlanProgress,
    add_from_osm,
    read_scenario_noted,
    write_geojson,
    write_views,
)
from .cli_runs import add_sweep
from .errors import InfeasibleError, InputError
from .experiments.generate import (
    FREE_PRESETS,
    free_scenario,
    grid_scenario,
    road_scenario,
)
from .experiments.report import bound_line, plan_table
from .model.files import read_json
from .model.io import write_scenario
from .model.mission import Plan
from .model.scenario import Scenario
from .model.vehicles import UAV, UGV, RechargeModel
from .planners.api import METHODS, plan
from .planners.options import PlannerOptions
from .verify import verify


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as for every user error
        self.exit(2, f"uavugv: error: {message} (see uavugv -h)\n")


def _vehicle_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--capacity",
        type=positive(float),
        default=287.7,
        metavar="KJ",
        help="UAV battery, kJ (default 287.7)",
    )
    p.add_argument(
        "--uav-speed",
        type=positive(float),
        default=10.0584,
        metavar="M/S",
        help="UAV speed (default 10.0584)",
    )
    p.add_argument(
        "--ugv-speed",
        type=positive(float),
        default=4.572,
        metavar="M/S",
        help="UGV speed (default 4.572)",
    )
    p.add_argument(
        "--recharge",
        choices=("rate", "constant"),
        default="rate",
        help="recharge model (default rate: 311 W; constant: 900 s)",
    )
    p.add_argument(
        "--reserve",
        type=float,
        default=0.0,
        metavar="FRACTION",
        help="fraction of the battery never used (default 0)",
    )


def _vehicles(args) -> tuple[UAV, UGV]:
    uav = UAV(
        speed=args.uav_speed,
        capacity=args.capacity * 1000.0,
        reserve_fraction=args.reserve,
        recharge=RechargeModel(args.recharge),
    )
    return uav, UGV(speed=args.ugv_speed)


def _scenario(args, uav: UAV) -> Scenario:
    name = args.scenario
    if name in FREE_PRESETS and not Path(name).exists():
        if args.road:
            return road_scenario(name, args.road, seed=args.seed)
        return free_scenario(name, seed=args.seed, uav=uav)
    return read_scenario_noted(name)


def _try_baseline(scenario, uav, ugv, options) -> Plan | None:
    try:
        return plan(scenario, "ugv-only", uav=uav, ugv=ugv, options=options)
    except InfeasibleError:
        return None


def cmd_plan(args) -> int:
    uav, ugv = _vehicles(args)
    scenario = _scenario(args, uav)
    if args.geojson and not scenario.crs:
        raise InputError(
            f'{args.scenario} has no "crs": --geojson needs a scenario '
            "read from a map (GeoJSON or uavugv from-osm)"
        )
    options = _options(args)
    with PlanProgress(options.time_limit) as shown:
        result = plan(
            scenario,
            args.method,
            uav=uav,
            ugv=ugv,
            options=options,
            uavs=args.uavs,
            ugvs=args.ugvs,
            chargers=args.chargers,
            progress=shown.found,
        )
    report = verify(result)
    baseline = (
        result
        if args.method == "ugv-only"
        else _try_baseline(scenario, uav, ugv, options)
    )
    print(scenario.describe())
    rows = [result] if baseline in (None, result) else [result, baseline]
    print(plan_table(rows, baseline))
    print(bound_line(result))
    if args.out:
        result.save(args.out)
        print(f"plan written to {args.out}")
    write_views(result, args.html, args.plot)
    write_geojson(result, args.geojson)
    if not report.ok:
        print(f"the plan FAILS verification: {report}", file=sys.stderr)
        return 1
    return 0


def cmd_generate(args) -> int:
    scale = args.scale if args.scale_factor is None else args.scale_factor
    if args.road:
        scenario = road_scenario(args.scale, args.road, seed=args.seed)
    elif args.grid:
        scenario = grid_scenario(scale, args.points, seed=args.seed)
    else:
        scenario = free_scenario(scale, args.points, seed=args.seed)
    write_scenario(scenario, args.out)
    print(f"{scenario.describe()}: written to {args.out}")
    return 0


def cmd_verify(args) -> int:
    failed = 0
    for path in args.plans:
        report = verify(read_json(path))
        print(f"{path}: {report}")
        failed += not report.ok
    return 1 if failed else 0


def cmd_demo(args) -> int:
    out = Path(args.out)
    uav, ugv = UAV(), UGV()
    scenario = free_scenario("medium", seed=args.seed, uav=uav)
    options = PlannerOptions(time_limit=args.time_limit)
    print(f"demo: {scenario.describe()}")
    plans = []
    for method in METHODS:
        print(f"  planning with {method} ...", flush=True)
        plans.append(plan(scenario, method, uav=uav, ugv=ugv, options=options))
    print(plan_table(plans, plans[0]))
    print(bound_line(plans[-1]))
    write_scenario(scenario, out / "scenario.json")
    bad = 0
    for p in plans:
        path = p.save(out / f"plan-{p.method}.json")
        report = verify(read_json(path))
        print(f"{path}: {report}")
        bad += not report.ok
    write_views(plans[-1], str(out / "mission.html"), str(out / "mission.png"))
    return 1 if bad else 0


def cmd_suites(args) -> int:
    from .experiments.suites import write_suites

    files = write_suites(args.out, count=args.count)
    print(f"{len(files)} scenario files written under {args.out}")
    return 0


def cmd_reproduce(args) -> int:
    import os

    import matplotlib

    if args.peer_scenarios:
        os.environ["UAVUGV_PEER_SCENARIOS"] = args.peer_scenarios

    matplotlib.use("Agg")
    from .experiments.reproduce import default_suites, reproduce
    from .experiments.suites import SCALES

    rows = reproduce(
        suites=args.suites or default_suites(),
        scales=args.scales or SCALES,
        count=args.count,
        methods=args.methods or METHODS,
        recharges=args.recharge,
        jobs=args.jobs,
        workers=args.workers,
        executor=args.executor,
        out=args.out,
        scenarios=args.scenarios,
        name=args.name,
        time_limit=args.time_limit,
        # One UAV needs one charger: no 1xMc2 fleets.
        fleets=[
            f
            for f in product(args.uavs, args.ugvs, args.chargers)
            if f[0] > 1 or f[2] == 1
        ],
    )
    bad = [r for r in rows if r["feasible"] and not r["valid"]]
    refused = sum(not r["feasible"] for r in rows)
    print(
        f"{len(rows)} plans: {len(rows) - refused} planned "
        f"({len(bad)} failing verification), {refused} refused "
        f"(e.g. ugv-only off the road); results in {args.out}/"
        f"{args.name}.csv and {args.name}.md"
    )
    return 1 if bad else 0


def _options(args) -> PlannerOptions:
    """The planner options: the defaults of the command line (a fleet's
    teams on every core: the entry point guards its main, as spawned
    processes need), then the ``--config`` file, then the flags given."""
    options = PlannerOptions(workers=0)
    if args.config:
        options = PlannerOptions.from_file(args.config, base=options)
    changes = {}
    if args.time_limit is not None:
        changes["time_limit"] = args.time_limit
    if args.no_ride:
        changes["allow_ride"] = False
    if args.workers is not None:
        changes["workers"] = args.workers
    return options.with_overrides(**changes)


def _seed(p, help="seed of a generated scenario (default 0)") -> None:
    p.add_argument("--seed", type=int, default=0, help=help)


def _road(p, help) -> None:
    p.add_argument("--road", choices=("A", "B"), help=help)


def _plan_parser(sub) -> None:
    p = sub.add_parser("plan", help="plan a mission for a scenario")
    p.add_argument(
        "scenario",
        help="a scenario file, or small, medium or large for a generated one",
    )
    _seed(p)
    _road(p, "generate a road scenario of this type instead")
    p.add_argument(
        "--method",
        choices=METHODS,
        default="best",
        help="planning method (default best)",
    )
    time_limit(
        p, None, "planning budget, s (default 120, or the --config file's)"
    )
    p.add_argument(
        "--config",
        metavar="PLANNER.toml",
        help="planner options from a TOML file (budgets, solver limits, "
        "search parameters); flags given override it",
    )
    p.add_argument(
        "--no-ride",
        action="store_true",
        help="forbid the UAV to ride on the UGV",
    )
    p.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="processes that plan a fleet's teams, or best's searches, at "
        "once (default 0: one per core; 1: one after another; the same "
        "plan either way)",
    )
    p.add_argument("--out", metavar="PLAN.json", help="write the plan")
    p.add_argument(
        "--html",
        metavar="SCENE.html",
        help="write a standalone 3D view of the plan",
    )
    p.add_argument(
        "--plot", metavar="FIG.png", help="write the 2D mission figure"
    )
    p.add_argument(
        "--geojson",
        metavar="MISSION.geojson",
        help="write the mission in lon/lat (a scenario read from a map)",
    )
    _vehicle_args(p)
    fleet_args(p)
    p.set_defaults(run=cmd_plan)


def _generate_parser(sub) -> None:
    g = sub.add_parser("generate", help="write a generated scenario")
    g.add_argument(
        "scale", nargs="?", default="small", choices=sorted(FREE_PRESETS)
    )
    g.add_argument(
        "--scale-factor",
        type=positive(float),
        help="free terrain with this scale factor instead",
    )
    g.add_argument(
        "--points", type=positive(int), help="number of points (free terrain)"
    )
    _road(g, "a road scenario of this type")
    g.add_argument(
        "--grid",
        action="store_true",
        help="a street grid (streets every 3 km, every point off them)",
    )
    _seed(g, "random seed (default 0)")
    g.add_argument("--out", required=True, metavar="SCENARIO.json")
    g.set_defaults(run=cmd_generate)


def _reproduce_parser(sub) -> None:
    r = sub.add_parser(
        "reproduce",
        help="plan the benchmark suites with "
        "every method; write results.csv, tables, figures",
    )
    r.add_argument(
        "--suites",
        nargs="+",
        choices=("free", "road", "grid", "peer"),
        help="default: free road grid, and peer where the authors' "
        "scenarios are found",
    )
    r.add_argument(
        "--scales",
        nargs="+",
        choices=("small", "medium", "large"),
        help="default: all three",
    )
    r.add_argument(
        "--count",
        type=int,
        default=10,
        help="scenarios per scale, 1-10 (default 10)",
    )
    r.add_argument(
        "--methods", nargs="+", choices=METHODS, help="default: all four"
    )
    r.add_argument(
        "--recharge",
        nargs="+",
        choices=("rate", "constant"),
        default=["rate"],
        help="recharge models (the peer suite always gets both)",
    )
    run_args(r)
    r.add_argument(
        "--out",
        default="data/results",
        metavar="DIR",
        help="where plans, tables and figures go (default data/results)",
    )
    r.add_argument(
        "--scenarios",
        default="data/scenarios",
        metavar="DIR",
        help="folder of the generated suites",
    )
    r.add_argument(
        "--name",
        default="results",
        help="base name of the CSV and Markdown files",
    )
    r.add_argument(
        "--peer-scenarios",
        metavar="DIR",
        help="folder of the paper authors' small.json, medium.json and "
        "large.json (default: $UAVUGV_PEER_SCENARIOS); the suite peer is "
        "planned when they are found",
    )
    time_limit(r, 120.0, "budget per plan, s (default 120)")
    fleet_args(r, many=True)
    r.set_defaults(run=cmd_reproduce)


def build_parser() -> argparse.ArgumentParser:
    """The ``uavugv`` argument parser, one sub-command per job."""
    parser = _Parser(
        prog="uavugv",
        description="Plan cooperative UAV-UGV missions (Mondal et al.'s "
        "MSC / E-VRPTW framework) and verify plans.",
    )
    sub = parser.add_subparsers(
        dest="command", required=True, parser_class=_Parser
    )
    _plan_parser(sub)
    _generate_parser(sub)
    add_from_osm(sub)
    v = sub.add_parser(
        "verify", help="check plan files against every rule of a mission"
    )
    v.add_argument("plans", nargs="+", metavar="PLAN.json")
    v.set_defaults(run=cmd_verify)
    d = sub.add_parser(
        "demo",
        help="the main job: plan a generated medium "
        "scenario with every method and write the plans",
    )
    d.add_argument(
        "--out", default="demo-out", metavar="DIR", help="default demo-out"
    )
    _seed(d)
    time_limit(d, 120.0, "planning budget per method, s (default 120)")
    d.set_defaults(run=cmd_demo)
    _reproduce_parser(sub)
    add_sweep(sub, METHODS, positive)
    w = sub.add_parser(
        "suites",
        help="write the generated benchmark "
        "suites (free, road and grid, 3 scales x 10)",
    )
    w.add_argument(
        "--out",
        default="data/scenarios",
        metavar="DIR",
        help="default data/scenarios",
    )
    w.add_argument(
        "--count", type=int, default=10, help="scenarios per scale (10)"
    )
    w.set_defaults(run=cmd_suites)
    return parser


def main(argv=None) -> int:
    """Run the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except InputError as exc:
        print(f"uavugv: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"uavugv: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("uavugv: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
