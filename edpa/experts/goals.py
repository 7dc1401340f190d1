"""Typed subgoals from a LIBERO BDDL goal, and the order in which the expert pursues them.

A BDDL goal (``env.env.parsed_problem["goal_state"]``) is a conjunction of ground predicates such as
``['on', 'akita_black_bowl_1', 'plate_1']`` or ``['turnon', 'flat_stove_1']``. Each supported
predicate becomes one :class:`Subgoal`; anything else raises :class:`UnsupportedGoalError`, which is
how libero_90 coverage is decided.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence


class ExpertGaveUp(RuntimeError):
    """The scripted expert cannot (or can no longer) reach the task's goal."""


class UnsupportedGoalError(ExpertGaveUp, ValueError):
    """A BDDL goal predicate has no scripted primitive."""


@dataclass(frozen=True)
class Subgoal:
    """One ground BDDL predicate; ``predicate`` keeps LIBERO's own form for its success check."""

    predicate: tuple[str, ...]

    @property
    def bddl(self) -> list[str]:
        return list(self.predicate)


@dataclass(frozen=True)
class PlaceOn(Subgoal):
    """``(On obj target)``: ``target`` is an object (plate, bowl) or a named region/site."""

    obj: str = ""
    target: str = ""


@dataclass(frozen=True)
class PlaceIn(Subgoal):
    """``(In obj region)``: ``region`` is a containment site (basket, drawer, microwave, caddy)."""

    obj: str = ""
    region: str = ""


@dataclass(frozen=True)
class OpenArticulated(Subgoal):
    """``(Open x)``: ``x`` is a drawer region site or an articulated fixture (microwave)."""

    target: str = ""


@dataclass(frozen=True)
class CloseArticulated(Subgoal):
    """``(Close x)``: as :class:`OpenArticulated`, closing."""

    target: str = ""


@dataclass(frozen=True)
class TurnOn(Subgoal):
    """``(TurnOn stove)``: rotate the stove knob past LIBERO's on-threshold."""

    target: str = ""


@dataclass(frozen=True)
class TurnOff(Subgoal):
    """``(TurnOff stove)``: rotate the knob back to zero."""

    target: str = ""


_BINARY = {"on": PlaceOn, "in": PlaceIn}
_UNARY = {"open": OpenArticulated, "close": CloseArticulated, "turnon": TurnOn, "turnoff": TurnOff}
SUPPORTED_PREDICATES = tuple(sorted(_BINARY) + sorted(_UNARY))


def parse_goal(goal_state: Sequence[Sequence[str]]) -> list[Subgoal]:
    """Turn a BDDL goal (list of ground predicates) into typed subgoals, in the BDDL's order.

    Raises:
        UnsupportedGoalError: a predicate is not one of :data:`SUPPORTED_PREDICATES`, or has the
            wrong number of arguments.
    """
    if isinstance(goal_state, (str, bytes)) or not len(goal_state):
        raise UnsupportedGoalError(f"expected a non-empty list of predicates, got {goal_state!r}")
    subgoals: list[Subgoal] = []
    for state in goal_state:
        if isinstance(state, (str, bytes)) or not len(state):
            raise UnsupportedGoalError(f"malformed goal predicate {state!r}")
        name = str(state[0]).lower()
        args = tuple(str(a) for a in state[1:])
        predicate = (name, *args)
        if name in _BINARY:
            if len(args) != 2:
                raise UnsupportedGoalError(f"predicate {name!r} takes 2 arguments, got {list(args)}")
            if name == "on":
                subgoals.append(PlaceOn(predicate, obj=args[0], target=args[1]))
            else:
                subgoals.append(PlaceIn(predicate, obj=args[0], region=args[1]))
        elif name in _UNARY:
            if len(args) != 1:
                raise UnsupportedGoalError(f"predicate {name!r} takes 1 argument, got {list(args)}")
            subgoals.append(_UNARY[name](predicate, target=args[0]))
        else:
            raise UnsupportedGoalError(
                f"goal predicate {name!r} in {list(state)} has no scripted primitive "
                f"(supported: {', '.join(SUPPORTED_PREDICATES)})"
            )
    return subgoals


def _container_of(region: str) -> str:
    """The articulated fixture a region belongs to, by LIBERO's naming (`<fixture>_<region>`)."""
    for suffix in ("_top_region", "_middle_region", "_bottom_region", "_heating_region"):
        if region.endswith(suffix):
            return region[: -len(suffix)]
    return region


def order_subgoals(subgoals: Sequence[Subgoal]) -> list[Subgoal]:
    """Order for execution: open things, then knobs, then placements, then closing.

    A close goes last only when something has to be put into that same container first
    ("put the bowl in the drawer and close it"); otherwise it goes first so the arm later works
    around a closed drawer ("close the drawer and put the bowl on top of it").
    """
    containers_filled = {_container_of(s.region) for s in subgoals if isinstance(s, PlaceIn)}
    containers_filled |= {s.region for s in subgoals if isinstance(s, PlaceIn)}

    def rank(s: Subgoal) -> int:
        if isinstance(s, CloseArticulated):
            filled = s.target in containers_filled or _container_of(s.target) in containers_filled
            return 4 if filled else 0
        if isinstance(s, OpenArticulated):
            return 1
        if isinstance(s, (TurnOn, TurnOff)):
            return 2
        return 3

    return sorted(subgoals, key=rank)  # stable: placements keep the BDDL's order
