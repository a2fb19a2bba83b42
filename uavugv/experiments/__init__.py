"""Experiments: scenario generators, the benchmark suites, ``reproduce``
and its reports.

- :mod:`~uavugv.experiments.generate`: seeded free-terrain and road
  scenarios (paper Table 2, the authors' reference code).
- :mod:`~uavugv.experiments.suites`: the committed benchmark suites.
- :mod:`~uavugv.experiments.reproduce`: plan every suite with every
  method, locally or on Dask, resumably.
- :mod:`~uavugv.experiments.report`: the paper's tables in Markdown.

May import: :mod:`uavugv.model`, :mod:`uavugv.planners`,
:mod:`uavugv.solvers`, :mod:`uavugv.verify`, :mod:`uavugv.errors`, and
:mod:`uavugv.views` only inside functions (figures), so that the
generators stay light.
"""
