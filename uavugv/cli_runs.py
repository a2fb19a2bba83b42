"""The command line's sweeps: ``uavugv sweep`` over capacities, UAV
speeds, recharge models, numbers of UAVs, methods and scenarios."""

from __future__ import annotations

from .cli_args import run_args
from .model.vehicles import UAV


def cmd_sweep(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from .experiments.sweep import sweep

    rows = sweep(
        suites=args.suites,
        scales=args.scales,
        count=args.count,
        methods=args.methods,
        capacities=args.capacities,
        speeds=args.speeds,
        recharges=args.recharge,
        uavs=args.uavs,
        jobs=args.jobs,
        workers=args.workers,
        executor=args.executor,
        out=args.out,
        scenarios=args.scenarios,
        name=args.name,
        time_limit=args.time_limit,
    )
    bad = [r for r in rows if r["feasible"] and not r["valid"]]
    refused = sum(not r["feasible"] for r in rows)
    print(
        f"{len(rows)} plans: {len(rows) - refused} planned ({len(bad)} "
        f"failing verification), {refused} refused; results in "
        f"{args.out}/{args.name}.csv, .md and .png"
    )
    return 1 if bad else 0


def add_sweep(sub, methods, positive) -> None:
    """The ``sweep`` sub-command."""
    p = sub.add_parser(
        "sweep",
        help="plan suites over swept capacities, UAV speeds, recharge "
        "models and numbers of UAVs; write a table and a figure",
    )
    p.add_argument(
        "--suites",
        nargs="+",
        default=["free"],
        choices=("free", "road", "grid"),
    )
    p.add_argument(
        "--scales",
        nargs="+",
        default=["medium"],
        choices=("small", "medium", "large"),
    )
    p.add_argument("--count", type=int, default=10, help="scenarios per scale")
    p.add_argument(
        "--methods",
        nargs="+",
        default=["paper-cp", "best"],
        choices=methods,
        help="default paper-cp best",
    )
    p.add_argument(
        "--capacities",
        nargs="+",
        type=positive(float),
        default=[UAV().capacity / 1000],
        metavar="KJ",
        help="UAV capacities, kJ (default 287.7)",
    )
    p.add_argument(
        "--speeds",
        nargs="+",
        type=positive(float),
        default=[UAV().speed],
        metavar="M/S",
        help="UAV speeds (default 10.0584)",
    )
    p.add_argument(
        "--recharge",
        nargs="+",
        default=["rate"],
        choices=("rate", "constant"),
        help="recharge models (default rate)",
    )
    p.add_argument(
        "--uavs",
        nargs="+",
        type=positive(int),
        default=[1],
        metavar="K",
        help="UAVs on the UGV (default 1)",
    )
    run_args(p)
    p.add_argument(
        "--out",
        default="data/results/sweep",
        metavar="DIR",
        help="where plans, the table and the figure go "
        "(default data/results/sweep)",
    )
    p.add_argument(
        "--scenarios",
        default="data/scenarios",
        metavar="DIR",
        help="folder of the generated suites",
    )
    p.add_argument(
        "--name", default="sweep", help="base name of the files (sweep)"
    )
    p.add_argument(
        "--time-limit",
        type=positive(float),
        default=60.0,
        metavar="S",
        help="budget per plan, s (default 60)",
    )
    p.set_defaults(run=cmd_sweep)
