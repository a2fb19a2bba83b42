"""Views: everything a person looks at, apart from the model.

- :mod:`~uavugv.views.plotting`: 2D matplotlib figures, one function per
  file, each ``plot_x(..., ax=None)``.
- :mod:`~uavugv.views.playback`: where each vehicle is at a time (pure
  numpy, shared by the 3D view and the plots).
- :mod:`~uavugv.views.scene3d`: viser 3D views, live and standalone.
- :mod:`~uavugv.views.widgets`: ipywidgets sliders that re-plan.

May import: :mod:`uavugv.model`, :mod:`uavugv.planners` (the widgets
re-plan), :mod:`uavugv.experiments.generate`, :mod:`uavugv.errors`, and
matplotlib, viser, ipywidgets. Nothing outside this package imports these
modules at import time: ``import uavugv`` loads none of matplotlib, viser
or ipywidgets.
"""
