"""The solvers: one optimisation step each, OR-Tools kept inside.

- :mod:`~uavugv.solvers.setcover`: which refuel stops (greedy Alg. 1,
  CP-SAT Eq. 3-7).
- :mod:`~uavugv.solvers.tour`: in which order (Held-Karp, OR-Tools
  routing).
- :mod:`~uavugv.solvers.allocation`: which points each subproblem gets.
- :mod:`~uavugv.solvers.sorties`: one subproblem's E-VRPTW.
- :mod:`~uavugv.solvers.bounds`: a lower bound on any mission;
  :mod:`~uavugv.solvers.standing` its standing part (a linear programme),
  :mod:`~uavugv.solvers.reach` its reach part (how far the UGVs must
  drive), :mod:`~uavugv.solvers.arms` its arm part (what a UAV can save
  the UGV at the ends of a tree road's straight arms),
  :mod:`~uavugv.solvers.held_karp` the tour bound all use.
- :mod:`~uavugv.solvers.flown`: the least distance any plan must fly on
  a road, the UAV's range counted (set partitioning over the flights).
- :mod:`~uavugv.solvers.routing`: search parameters shared by the
  routing models.

May import: :mod:`uavugv.model`, :mod:`uavugv.errors`, numpy, scipy,
OR-Tools; never planners, views, experiments or the command line.
OR-Tools types never leave these modules: every solver returns a frozen
result object.
"""
