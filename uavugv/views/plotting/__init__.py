"""2D figures of scenarios and plans (matplotlib).

Every function is ``plot_x(..., ax=None)``: it draws on the axes given (or on
new ones) and returns nothing. Nothing in the model or the solvers imports
this package.
"""

from .plot_coverage import plot_coverage as plot_coverage
from .plot_fleet import plot_fleet_mission as plot_fleet_mission
from .plot_fleet import plot_fleet_timeline as plot_fleet_timeline
from .plot_fuel import plot_fuel as plot_fuel
from .plot_mission import plot_mission as plot_mission
from .plot_scenario import plot_scenario as plot_scenario
from .plot_subproblem import plot_subproblem as plot_subproblem
from .plot_subproblem import plot_subproblems as plot_subproblems
from .plot_timeline import plot_timeline as plot_timeline
