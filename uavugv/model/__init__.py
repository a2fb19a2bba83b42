"""The data model: what a mission is made of, with no solver in it.

- :mod:`~uavugv.model.vehicles`: the UAV, the UGV and the recharge model.
- :mod:`~uavugv.model.scenario`: depot, points, road network.
- :mod:`~uavugv.model.ground`: where the UGV can stop and what it drives.
- :mod:`~uavugv.model.geometry`: polyline lengths, distance matrices, the
  "same place" tolerance.
- :mod:`~uavugv.model.legs`: legs, leg modes and metrics.
- :mod:`~uavugv.model.records`: what each planner records, as typed
  values; :mod:`~uavugv.model.info`: :class:`~uavugv.model.info.PlanInfo`,
  which carries them with the bound and the candidates of ``best``, and the
  file's ``info``.
- :mod:`~uavugv.model.mission`: :class:`~uavugv.model.mission.Plan` and the
  plan file.
- :mod:`~uavugv.model.io`, :mod:`~uavugv.model.files`: scenario files,
  JSON and atomic writes.

May import: numpy, the standard library and :mod:`uavugv.errors`; nothing
else of uavugv (every other layer builds on this one).
"""
