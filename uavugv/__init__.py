"""uavugv: cooperative routing of a fuel-limited UAV and a recharging UGV.

The framework of Mondal et al. (minimum set cover for refuel stops, a UGV
tour, subproblems solved as E-VRPTWs) as a library, with a plan verifier
and a better planner (``best``).

The package is layered; each layer imports only those above it:

1. :mod:`uavugv.model` (vehicles, scenarios, legs, plans and their files)
2. :mod:`uavugv.solvers` (set cover, tours, E-VRPTW sorties, bounds)
3. :mod:`uavugv.planners` (``plan()``, the paper's framework, ``best``)
4. :mod:`uavugv.verify` (the plan checker; it reads only the model)
5. :mod:`uavugv.experiments` (generators, suites, ``reproduce``) and
   :mod:`uavugv.views` (plots, 3D, widgets; loaded only when used)
6. ``uavugv.cli`` (the :doc:`command line </docs/cli>`)

The names a user needs are re-exported here.
"""

from .errors import InfeasibleError as InfeasibleError
from .errors import InputError as InputError
from .experiments.generate import free_scenario as free_scenario
from .experiments.generate import grid_scenario as grid_scenario
from .experiments.generate import road_scenario as road_scenario
from .model.fleet import Fleet as Fleet
from .model.fleet import FleetPlan as FleetPlan
from .model.ground import Ground as Ground
from .model.info import PlanInfo as PlanInfo
from .model.io import read_scenario as read_scenario
from .model.io import write_scenario as write_scenario
from .model.legs import Leg as Leg
from .model.legs import Metrics as Metrics
from .model.legs import Mode as Mode
from .model.mission import Plan as Plan
from .model.mission import load_plan as load_plan
from .model.scenario import RoadNetwork as RoadNetwork
from .model.scenario import Scenario as Scenario
from .model.vehicles import UAV as UAV
from .model.vehicles import UGV as UGV
from .model.vehicles import RechargeModel as RechargeModel
from .planners.api import METHODS as METHODS
from .planners.api import plan as plan
from .planners.options import CoverOptions as CoverOptions
from .planners.options import LeapfrogOptions as LeapfrogOptions
from .planners.options import PlannerOptions as PlannerOptions
from .planners.options import RendezvousOptions as RendezvousOptions
from .planners.options import SortieOptions as SortieOptions
from .planners.options import TourOptions as TourOptions
from .verify import Report as Report
from .verify import verify as verify

__version__ = "0.10.0"
