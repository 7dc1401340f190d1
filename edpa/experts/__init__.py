"""Scripted demonstrators for LIBERO tasks, driven by the task's BDDL goal.

    from edpa.experts import make_expert, parse_goal, ExpertGaveUp
    expert = make_expert(env, rng=np.random.default_rng(seed), noise_scale=0.0)
    action = expert.act(obs)
"""

from edpa.experts.expert import ScriptedExpert, make_expert
from edpa.experts.goals import (
    SUPPORTED_PREDICATES,
    CloseArticulated,
    ExpertGaveUp,
    OpenArticulated,
    PlaceIn,
    PlaceOn,
    Subgoal,
    TurnOff,
    TurnOn,
    UnsupportedGoalError,
    order_subgoals,
    parse_goal,
)

__all__ = [
    "SUPPORTED_PREDICATES",
    "CloseArticulated",
    "ExpertGaveUp",
    "OpenArticulated",
    "PlaceIn",
    "PlaceOn",
    "ScriptedExpert",
    "Subgoal",
    "TurnOff",
    "TurnOn",
    "UnsupportedGoalError",
    "make_expert",
    "order_subgoals",
    "parse_goal",
]
