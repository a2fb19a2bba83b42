"""The plan checker: every rule of a feasible mission, from the plan file
alone.

``verify(data)`` takes the contents of a ``uavugv-plan/1`` file (a dict, or
a :class:`~uavugv.model.mission.Plan`) and returns a
:class:`~uavugv.verify.check.Report` naming each violation. It works in two
steps: :func:`~uavugv.verify.record.parse` (:mod:`~uavugv.verify.record`) reads
the file into a :class:`~uavugv.verify.record.PlanRecord` (or says why it
cannot), then each rule of :data:`~uavugv.verify.rules.RULES`
(:mod:`~uavugv.verify.rules`, a plain function ``rule(record) -> list[str]``)
checks one thing and returns its violations. It shares no code with the
planners beyond the metric formulas and the leg type, so a planner bug shows up
here rather than being repeated.

May import: :mod:`uavugv.model` and :mod:`uavugv.errors` only.
"""

from .check import Report as Report
from .check import verify as verify
from .record import PlanRecord as PlanRecord
from .record import parse as parse
from .rules import RULES as RULES
