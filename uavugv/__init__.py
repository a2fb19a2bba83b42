"""uavugv: cooperative routing of a fuel-limited UAV and a recharging UGV.

The framework of Mondal et al. (minimum set cover for refuel stops, a UGV
tour, subproblems solved as E-VRPTWs) as a library, with a plan verifier.
"""

from .errors import InfeasibleError as InfeasibleError
from .errors import InputError as InputError
from .plan import Leg as Leg
from .plan import Metrics as Metrics
from .plan import Plan as Plan
from .plan import load_plan as load_plan
from .planner import METHODS as METHODS
from .planner import PlannerOptions as PlannerOptions
from .planner import plan as plan
from .scenario import RoadNetwork as RoadNetwork
from .scenario import Scenario as Scenario
from .vehicles import UAV as UAV
from .vehicles import UGV as UGV
from .vehicles import RechargeModel as RechargeModel
from .verify import Report as Report
from .verify import verify as verify

__version__ = "0.1.0"
