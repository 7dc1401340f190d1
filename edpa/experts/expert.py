"""The scripted expert: BDDL goal -> ordered subgoals -> primitives, one action per ``act`` call."""

from __future__ import annotations

import numpy as np

from edpa.experts import primitives
from edpa.experts.articulation import operate_articulated, turn_knob
from edpa.experts.goals import (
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
from edpa.experts.scene import Scene
from edpa.experts.skills import SkillContext

SETTLE_STEPS = 10  # after a primitive, how long to wait for the predicate to become true
MAX_SETTLE_WAIT = 40  # steps to wait at the start for falling objects to land


class ScriptedExpert:
    """Solves a LIBERO task from privileged simulator state with OSC_POSE delta actions.

    Create it after ``reset``/``set_init_state`` and the warm-up steps; call :meth:`act` with every
    observation. ``gave_up`` turns True (and ``failure_reason`` says why) when the goal has an
    unsupported predicate or a subgoal failed ``max_attempts`` times; ``act`` then holds still.
    """

    def __init__(self, env, rng: np.random.Generator, noise_scale: float = 0.0, max_attempts: int = 3):
        self.scene = Scene(env)
        self.ctx = SkillContext(self.scene, rng, noise_scale)
        self.max_attempts = int(max_attempts)
        self.gave_up = False
        self.failure_reason: str | None = None
        self.finished = False  # every subgoal was reached once (LIBERO's `done` is the judge)
        self.current_subgoal: Subgoal | None = None
        try:
            self.subgoals = order_subgoals(parse_goal(self.scene.goal_state))
        except UnsupportedGoalError as error:
            self.subgoals = []
            self._give_up(str(error))
        self._program = self._run()
        self._started = False

    # ---- public -------------------------------------------------------------------------------
    def act(self, obs: dict | None = None) -> np.ndarray:
        """The next action (7,) in [-1, 1]: dx, dy, dz, droll, dpitch, dyaw, gripper."""
        if self.gave_up:
            return self._hold_action()
        try:
            action = next(self._program) if not self._started else self._program.send(obs)
            self._started = True
        except ExpertGaveUp as error:
            self._give_up(str(error))
            return self._hold_action()
        except StopIteration:
            return self._hold_action()
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (7,) or not np.all(np.isfinite(action)):
            raise RuntimeError(f"expert produced an invalid action {action!r}")
        return np.clip(action, -1.0, 1.0)

    # ---- internals ----------------------------------------------------------------------------
    def _give_up(self, reason: str) -> None:
        self.gave_up = True
        self.failure_reason = reason

    def _hold_action(self) -> np.ndarray:
        return np.array([0, 0, 0, 0, 0, 0, self.ctx.gripper], dtype=np.float64)

    def _wait_until_still(self):
        """Idle while objects still fall: some init states (libero_10 task 1) drop boxes from ~0.4 m,
        still in the air after the warm-up; planning around them there misses the real scene."""
        names = list(self.scene.env.objects_dict)
        before = np.array([self.scene.body_pos(n) for n in names])
        for _ in range(MAX_SETTLE_WAIT):
            yield from self.ctx.idle(1)
            now = np.array([self.scene.body_pos(n) for n in names])
            if np.abs(now - before).max() < 0.001:
                return
            before = now

    def _run(self):
        yield from self._wait_until_still()
        for subgoal in self.subgoals:
            self.current_subgoal = subgoal
            yield from self._achieve(subgoal)
        self.current_subgoal = None
        self.finished = True
        while True:  # nothing left to do: keep still until the episode ends
            yield from self.ctx.idle(1)

    def _achieve(self, subgoal: Subgoal):
        holds = self.scene.predicate_holds
        for attempt in range(self.max_attempts):
            if holds(subgoal.bddl):
                return
            yield from self._attempt(subgoal, attempt)
            for _ in range(SETTLE_STEPS):
                if holds(subgoal.bddl):
                    return
                yield from self.ctx.idle(1)
        if not holds(subgoal.bddl):
            raise ExpertGaveUp(f"subgoal {subgoal.bddl} not reached after {self.max_attempts} attempts")

    def _attempt(self, subgoal: Subgoal, attempt: int):
        ctx = self.ctx
        if isinstance(subgoal, PlaceIn):
            yield from self._open_container_if_closed(subgoal.region)
            yield from primitives.pick_and_place(ctx, subgoal.obj, subgoal.region, inside=True, attempt=attempt)
        elif isinstance(subgoal, PlaceOn):
            # Objects still to go onto the same target: the first one must leave them room.
            pending = tuple(s.obj for s in self.subgoals if isinstance(s, PlaceOn) and s.target == subgoal.target
                            and s.obj != subgoal.obj and not self.scene.predicate_holds(s.bddl))
            yield from primitives.pick_and_place(ctx, subgoal.obj, subgoal.target, inside=False, attempt=attempt,
                                                 pending=pending)
        elif isinstance(subgoal, OpenArticulated):
            yield from operate_articulated(ctx, subgoal.target, open_it=True, attempt=attempt)
        elif isinstance(subgoal, CloseArticulated):
            yield from operate_articulated(ctx, subgoal.target, open_it=False, attempt=attempt)
        elif isinstance(subgoal, TurnOn):
            yield from turn_knob(ctx, subgoal.target, turn_on=True, attempt=attempt)
        elif isinstance(subgoal, TurnOff):
            yield from turn_knob(ctx, subgoal.target, turn_on=False, attempt=attempt)
        else:  # parse_goal only builds the types above
            raise UnsupportedGoalError(f"no primitive for subgoal {subgoal!r}")

    def _open_container_if_closed(self, region: str):
        """A drawer has to be open before something can go into it."""
        scene = self.scene
        if not scene.is_site(region) or not scene.env.object_sites_dict[region].joints:
            return
        if not scene.predicate_holds(["open", region]):
            yield from operate_articulated(self.ctx, region, open_it=True, attempt=0)


def make_expert(env, rng: np.random.Generator, noise_scale: float = 0.0) -> ScriptedExpert:
    """Scripted expert for the task loaded in ``env`` (a LIBERO ControlEnv / OffScreenRenderEnv).

    Call after ``reset``/``set_init_state`` and the warm-up steps. ``noise_scale`` (0 = none;
    ~0.05 for demos) is the std of gaussian noise on translation actions; waypoints move by
    ``noise_scale * 6 cm`` std (3 mm at 0.05). All randomness comes from ``rng``.
    """
    return ScriptedExpert(env, rng=rng, noise_scale=noise_scale)
