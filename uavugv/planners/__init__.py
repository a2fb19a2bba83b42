"""The planners: they compose the solvers into missions.

- :mod:`~uavugv.planners.api`: :func:`~uavugv.planners.api.plan` and
  :data:`~uavugv.planners.api.METHODS`, ``best``.
- :mod:`~uavugv.planners.options`:
  :class:`~uavugv.planners.options.PlannerOptions` and its groups (cover, tour,
  sortie, leapfrog), loadable from TOML; the time budget.
- :mod:`~uavugv.planners.timeline`:
  :class:`~uavugv.planners.timeline.MissionBuilder`, which turns "drive",
  "fly", "recharge" into contiguous legs.
- :mod:`~uavugv.planners.paper`: the paper's framework (Alg. 1-3).
- :mod:`~uavugv.planners.ugv_only`: the UGV-alone baseline.
- :mod:`~uavugv.planners.leapfrog`: the split giant tour of ``best``.
- :mod:`~uavugv.planners.rendezvous`: the meet-anywhere search of
  ``best`` (meeting places on split roads, flights spanning several UGV
  moves); :mod:`~uavugv.planners.meetings`: its exact split.
- :mod:`~uavugv.planners.exhaustive`: exhaustive search on tiny scenarios,
  to test the others against.

May import: :mod:`uavugv.model`, :mod:`uavugv.solvers`,
:mod:`uavugv.errors`; never views, experiments or the command line.
"""

from .api import METHODS as METHODS
from .api import plan as plan
from .options import CoverOptions as CoverOptions
from .options import LeapfrogOptions as LeapfrogOptions
from .options import PlannerOptions as PlannerOptions
from .options import RendezvousOptions as RendezvousOptions
from .options import SortieOptions as SortieOptions
from .options import TourOptions as TourOptions
