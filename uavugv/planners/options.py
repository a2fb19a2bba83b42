"""The planners' parameters: budgets, solver limits and switches, grouped
by the step they steer, and loadable from a TOML file.

``PlannerOptions()`` holds every default. A TOML file sets any of them::

    time_limit = 60          # s, the whole planning
    allow_ride = true
    exact_up_to = 6          # best: exhaustive search up to 6 points
    workers = 1              # processes for teams and seeds; 0: a core each

    [cover]                  # set cover (paper-cp)
    time_limit = 60          # s, a cap
    work_limit = 20          # CP-SAT deterministic time: what ends it
    max_sets = 10

    [tour]                   # every tour solver call
    time_limit = 10
    solution_limit = 300

    [sortie]                 # each subproblem's E-VRPTW
    time_limit = 2
    solution_limit = 200

    [leapfrog]               # the split-tour search of best
    keep_labels = 12
    max_evals = 500
    neighbours = 8
    reach_fraction = 0.95

    [rendezvous]             # the meet-anywhere search of best
    split_spacing = 500
    max_sites = 600
    window = 60
    keep_labels = 8
    max_evals = 30000
    max_work = 15000000
    neighbours = 8
    granularity = 0.75       # moves lengthening the tour by at most 0.75 edge
    granular_from = 40       # points; smaller tours try every move
    free_meets = true
    restarts = 1             # more: a search per seed and random draw
    every_start = false      # true: from every start, not three

``PlannerOptions.from_file("planner.toml")`` reads it (``uavugv plan ...
--config planner.toml``); fields it leaves out keep their defaults.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

from ..errors import InputError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib


def _positive(group: str, name: str, value, zero: str = "") -> None:
    """A finite number above 0, or at least 0 where ``zero`` says what 0
    means (in the message)."""
    ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    ok = ok and math.isfinite(value) and (value >= 0 if zero else value > 0)
    if not ok:
        label = f"{group} {name}".strip().replace("_", " ")
        must = f"be a number >= 0 ({zero})" if zero else "be positive"
        raise InputError(f"{label} must {must}, got {value!r}")


def _whole(
    group: str, name: str, value, least: int = 1, note: str = ""
) -> None:
    """A whole number at least ``least``; ``note`` says what the least
    means, in the message."""
    ok = isinstance(value, int) and not isinstance(value, bool)
    if not (ok and value >= least):
        label = f"{group} {name}".strip().replace("_", " ")
        means = f" ({note})" if note else ""
        raise InputError(
            f"{label} must be a whole number >= {least}{means}, got {value!r}"
        )


@dataclass(frozen=True)
class CoverOptions:
    """Set cover (``paper-cp``).

    Parameters
    ----------
    time_limit
        Wall-time cap of CP-SAT, s. Default 60 s.
    work_limit
        CP-SAT's deterministic time for all solves of a cover, what
        normally ends a hard one, so that the stop sets do not depend on
        the machine's load (about 10 s here). Default 20.
    max_sets
        How many minimum stop sets are enumerated and planned at most.
        Default 10.
    """

    time_limit: float = 60.0
    work_limit: float = 20.0
    max_sets: int = 10

    def __post_init__(self) -> None:
        _positive("cover", "time_limit", self.time_limit)
        _positive("cover", "work_limit", self.work_limit)
        _whole("cover", "max_sets", self.max_sets)


@dataclass(frozen=True)
class TourOptions:
    """Every tour (TSP) solver call.

    Parameters
    ----------
    time_limit
        Wall-time cap, s. Default 10 s.
    solution_limit
        Solutions guided local search visits; what normally ends the
        search, so that tours are deterministic. Default 300.
    """

    time_limit: float = 10.0
    solution_limit: int = 300

    def __post_init__(self) -> None:
        _positive("tour", "time_limit", self.time_limit)
        _whole("tour", "solution_limit", self.solution_limit)


@dataclass(frozen=True)
class SortieOptions:
    """Each subproblem's E-VRPTW.

    Parameters
    ----------
    time_limit
        Wall-time cap, s. Default 2 s.
    solution_limit
        Solutions guided local search visits. Default 200.
    """

    time_limit: float = 2.0
    solution_limit: int = 200

    def __post_init__(self) -> None:
        _positive("sortie", "time_limit", self.time_limit)
        _whole("sortie", "solution_limit", self.solution_limit)


@dataclass(frozen=True)
class LeapfrogOptions:
    """The split-tour search inside ``best``
    (:mod:`uavugv.planners.leapfrog`).

    Parameters
    ----------
    keep_labels
        Non-dominated (time, fuel) labels the split keeps per rendezvous
        (exact when none is cut). Default 12.
    max_evals
        Split evaluations the Or-opt improvement may spend (a count, not a
        clock, so that plans are deterministic). Default 500.
    neighbours
        Nearest points next to which Or-opt tries to move a run. Default 8.
    reach_fraction
        Fraction of the UAV's range that an inserted off-road point's
        flight may use when the road-first tour is built. Default 0.95.
    """

    keep_labels: int = 12
    max_evals: int = 500
    neighbours: int = 8
    reach_fraction: float = 0.95

    def __post_init__(self) -> None:
        for name in ("keep_labels", "max_evals", "neighbours"):
            _whole("leapfrog", name, getattr(self, name))
        f = self.reach_fraction
        if not (isinstance(f, (int, float)) and 0 < f <= 1):
            raise InputError(
                f"leapfrog reach fraction must be in (0, 1], got {f!r}"
            )


@dataclass(frozen=True)
class RendezvousOptions:
    """The meet-anywhere search inside ``best``
    (:mod:`uavugv.planners.rendezvous`).

    Parameters
    ----------
    split_spacing
        Road edges longer than this are split into equal pieces, m, so
        that the UGV can stand between the scenario's nodes. Default 500 m.
    max_sites
        Most nodes the split road may have (the spacing widens to keep
        within it; shortest paths are all-pairs). Default 600.
    window
        Most entries one leg may span. Default 60.
    keep_labels
        Non-dominated labels kept per rendezvous. Default 8.
    max_evals
        Split evaluations one search may spend, local search and ruin and
        recreate together (a count, so plans are deterministic); the
        search runs from up to two seeds in free terrain and six on a road
        (``every_start``: up to ten),
        ``restarts`` times each, each run on this budget
        (:func:`~uavugv.planners.rendezvous.rendezvous`). Default 30 000.
    max_work
        A cap on the legs the split may weigh over one search (each
        evaluation counts the legs it tried, so the cap follows the
        compute, about a microsecond a leg, and stays a count): big
        scenarios get fewer evaluations, so that a plan stays within
        about a minute. Default 15 000 000.
    neighbours
        Nearest points next to which a run of points may move. Default 8.
    granularity
        The local search tries only the moves that lengthen the giant tour
        by at most this many times its mean edge
        (:mod:`uavugv.planners.moves`), on tours of ``granular_from``
        points or more; 0: every move. Default 0.75.
    granular_from
        Tours of fewer points try every move: a small tour's budget allows
        many sweeps of the whole neighbourhood. Default 40.
    free_meets
        In free terrain, also meet between points (on the UAV's way, near
        a smoothed tour), not only at points. Default on.
    polish_evals
        Splits the final polish of the meeting places may spend
        (:func:`~uavugv.planners.rendezvous.polish`: in free terrain they
        move in steps, on a road to nearby nodes); 0: none. Default 4 000.
    restarts
        Searches from each seed, each with a random draw of its own (draw
        ``r`` for the ``r``-th, the first the default's), each on its own
        budget; the shortest mission is kept, so more restarts never give
        a longer plan, for that many times the compute. Default 1. (The
        one-UAV search; a fleet's relay searches once.)
    every_start
        Search from every feasible start
        (:func:`~uavugv.planners.seeds.starts`, up to eight, and the warm
        tours), not only from the seeds (:func:`~uavugv.planners.seeds.seeds`):
        never a longer plan, for a search from each start. Default off.
        (The one-UAV search, as ``restarts``.)
    """

    split_spacing: float = 500.0
    max_sites: int = 600
    window: int = 60
    keep_labels: int = 8
    max_evals: int = 30_000
    max_work: int = 15_000_000
    neighbours: int = 8
    granularity: float = 0.75
    granular_from: int = 40
    free_meets: bool = True
    polish_evals: int = 4_000
    restarts: int = 1
    every_start: bool = False

    def __post_init__(self) -> None:
        _positive("rendezvous", "split_spacing", self.split_spacing)
        for name in (
            "max_sites",
            "window",
            "keep_labels",
            "max_evals",
            "neighbours",
            "restarts",
        ):
            _whole("rendezvous", name, getattr(self, name))
        _whole(
            "rendezvous", "polish_evals", self.polish_evals, 0, "0: no polish"
        )
        _whole("rendezvous", "granular_from", self.granular_from, 0)
        _positive(
            "rendezvous", "granularity", self.granularity, "0: every move"
        )
        for name in ("free_meets", "every_start"):
            if not isinstance(getattr(self, name), bool):
                raise InputError(
                    f"rendezvous {name} must be true or false, got "
                    f"{getattr(self, name)!r}"
                )


_GROUPS = {
    "cover": CoverOptions,
    "tour": TourOptions,
    "sortie": SortieOptions,
    "leapfrog": LeapfrogOptions,
    "rendezvous": RendezvousOptions,
}


@dataclass(frozen=True)
class PlannerOptions:
    """Budgets and switches of the planners.

    Parameters
    ----------
    time_limit
        Wall-time budget of the whole planning, s. ``paper-cp`` stops
        evaluating further stop sets when it is spent and returns the best
        mission so far; every solver call is capped by what is left.
        Default 120 s.
    allow_ride
        Whether the UAV may ride on the UGV. Default on.
    exact_up_to
        ``best`` also searches scenarios of at most this many points
        exhaustively (every visiting order and every split, flights
        spanning several UGV moves included), so that on tiny scenarios it
        is optimal in that plan space. 0 turns it off. Default 6 (about 2 s
        at 6 points).
    workers
        Processes that plan at once: a fleet's teams (the teams of several
        UGVs, and the one-pair plan ``best`` weighs against them), and
        ``best``'s meet-anywhere searches from their seeds (a team's own
        searches run in its process): 1, the default, plans them one after
        another; 0 starts one per core (as ``uavugv plan`` does). The plans
        are the same either way (each team's and each search's budgets are
        counts, not seconds). The processes are
        spawned, so a script that plans with ``workers != 1`` does so under
        ``if __name__ == "__main__":`` (notebooks need nothing); a
        daemonic process (a Dask worker) always plans its teams one after
        another.
    cover, tour, sortie, leapfrog, rendezvous
        The parameters of each step; see their classes.
    """

    time_limit: float = 120.0
    allow_ride: bool = True
    exact_up_to: int = 6
    workers: int = 1
    cover: CoverOptions = field(default_factory=CoverOptions)
    tour: TourOptions = field(default_factory=TourOptions)
    sortie: SortieOptions = field(default_factory=SortieOptions)
    leapfrog: LeapfrogOptions = field(default_factory=LeapfrogOptions)
    rendezvous: RendezvousOptions = field(default_factory=RendezvousOptions)

    def __post_init__(self) -> None:
        _positive("", "time_limit", self.time_limit)
        e = self.exact_up_to
        if not (isinstance(e, int) and not isinstance(e, bool) and e >= 0):
            raise InputError(
                f"exact_up_to must be a whole number >= 0, got {e!r}"
            )
        if e > 7:
            raise InputError(
                f"exact_up_to is at most 7 (the search is factorial), got {e}"
            )
        _whole("", "workers", self.workers, 0, "0: one per core")
        if not isinstance(self.allow_ride, bool):
            raise InputError(
                f"allow_ride must be true or false, got {self.allow_ride!r}"
            )
        for name, kind in _GROUPS.items():
            if not isinstance(getattr(self, name), kind):
                raise InputError(
                    f"options.{name} must be a {kind.__name__}, got "
                    f"{type(getattr(self, name)).__name__}"
                )

    def with_overrides(self, **overrides) -> PlannerOptions:
        """A copy with single fields replaced.

        Top-level fields by name (``time_limit=30``), grouped ones as
        ``group_field`` (``sortie_time_limit=0.5``, ``cover_max_sets=3``),
        or a whole group (``cover=CoverOptions(...)``).
        """
        top, groups = {}, {}
        for key, value in overrides.items():
            if key in _FIELDS:
                top[key] = value
                continue
            group, _, name = key.partition("_")
            kind = _GROUPS.get(group)
            if kind is None or name not in {f.name for f in fields(kind)}:
                raise InputError(
                    f"unknown planner option {key!r}: known are "
                    f"{', '.join(sorted(_FIELDS | _flat_names()))}"
                )
            groups.setdefault(group, {})[name] = value
        for group, changes in groups.items():
            top[group] = replace(
                top.get(group, getattr(self, group)), **changes
            )
        return replace(self, **top)

    def to_dict(self) -> dict:
        """Every option, grouped as in the TOML file."""
        return asdict(self)

    @staticmethod
    def from_dict(
        data: dict, where: str = "options", base: PlannerOptions | None = None
    ) -> PlannerOptions:
        """Options from a dict of the TOML file's shape; what it leaves out
        is ``base``'s (default: the defaults)."""
        top, groups = {}, {}
        for key, value in data.items():
            if key in _GROUPS:
                if not isinstance(value, dict):
                    raise InputError(f"{where}: [{key}] must be a table")
                known = {f.name for f in fields(_GROUPS[key])}
                for name in value:
                    if name not in known:
                        raise InputError(
                            f"{where}: unknown option {name!r} in [{key}]; "
                            f"known: {', '.join(sorted(known))}"
                        )
                groups[key] = _GROUPS[key](**value)
            elif key in _FIELDS - set(_GROUPS):
                top[key] = value
            else:
                raise InputError(
                    f"{where}: unknown option {key!r}; known: "
                    f"{', '.join(sorted(_FIELDS))}"
                )
        return replace(base or PlannerOptions(), **top, **groups)

    @staticmethod
    def from_file(path, base: PlannerOptions | None = None) -> PlannerOptions:
        """Options from a TOML file (module docstring); what it leaves out
        is ``base``'s (default: the defaults)."""
        path = Path(path)
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise InputError(f"{path}: no such file") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(f"{path}: cannot read ({exc})") from None
        except tomllib.TOMLDecodeError as exc:
            raise InputError(f"{path}: not valid TOML ({exc})") from None
        return PlannerOptions.from_dict(data, where=str(path), base=base)


_FIELDS = {f.name for f in fields(PlannerOptions)}


def _flat_names() -> set[str]:
    return {
        f"{group}_{f.name}"
        for group, kind in _GROUPS.items()
        for f in fields(kind)
    }


class Budget:
    """The wall-clock budget shared by every solver call of one plan."""

    def __init__(self, seconds: float) -> None:
        self.deadline = time.perf_counter() + seconds

    def left(self) -> float:
        """Seconds left (negative once spent)."""
        return self.deadline - time.perf_counter()

    def cap(self, seconds: float) -> float:
        """``seconds``, or what is left if less (at least 10 ms)."""
        return max(0.01, min(seconds, self.left()))
