"""Drawers, doors and knobs: open / close an articulated fixture, turn a stove knob."""

from __future__ import annotations

from edpa.experts.goals import UnsupportedGoalError
from edpa.experts.skills import SkillContext


def operate_articulated(ctx: SkillContext, target: str, open_it: bool, attempt: int = 0):
    raise UnsupportedGoalError(f"opening/closing {target!r} is not scripted yet")
    yield  # pragma: no cover


def turn_knob(ctx: SkillContext, target: str, turn_on: bool, attempt: int = 0):
    raise UnsupportedGoalError(f"turning {target!r} is not scripted yet")
    yield  # pragma: no cover
