"""Motion building blocks shared by the primitives, written as generators.

A skill is a generator that yields one 7-d action per control step and receives the next
observation through ``send``; ``result = yield from skill(...)`` composes them. This keeps each
primitive a readable straight-line script (hover, descend, close, lift, ...) with retries as loops.
"""

from __future__ import annotations

from typing import Generator

import numpy as np

from edpa.experts.motion import (
    GRIPPER_CLOSE,
    GRIPPER_OPEN,
    PoseServo,
    down_orientation,
    finger_axis_yaw,
    nearest_equivalent_yaw,
    rotation_error,
)
from edpa.experts.scene import Scene

Skill = Generator[np.ndarray, dict, "object"]

TILT_START_REACH = 0.72  # m from the robot base (horizontal) where tilting starts
TILT_PER_METRE = 3.0  # rad of tilt per metre beyond that
MAX_TILT = 0.45  # rad


def rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues: rotation matrix about a (not necessarily unit) axis."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    skew = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * skew + (1 - np.cos(angle)) * skew @ skew


class SkillContext:
    """State shared by the skills of one episode: the scene, the servo, the gripper, the noise."""

    def __init__(self, scene: Scene, rng: np.random.Generator, noise_scale: float = 0.0):
        if not isinstance(rng, np.random.Generator):
            raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
        if noise_scale < 0:
            raise ValueError(f"noise_scale must be >= 0, got {noise_scale}")
        self.scene = scene
        self.rng = rng
        self.noise_scale = float(noise_scale)
        self.servo = PoseServo()
        self.gripper = GRIPPER_OPEN
        self.steps = 0
        self._base_pos: np.ndarray | None = None
        # Slowly varying per-episode bias on translation actions: demos differ in style, not only
        # in white noise (which the arm low-pass filters away).
        self._action_bias = self.rng.normal(0.0, noise_scale * 0.5, size=3)

    # ---- reach -----------------------------------------------------------------------------------
    def robot_base_pos(self) -> np.ndarray:
        if self._base_pos is None:
            root = self.scene.env.robots[0].robot_model.root_body
            self._base_pos = np.array(self.scene.data.body_xpos[self.scene.model.body_name2id(root)])
        return self._base_pos

    def reach_tilt(self, target_pos: np.ndarray) -> np.ndarray | None:
        """Tilt the fingertips away from the robot near the edge of the workspace.

        A vertical Panda gripper stops ~0.8 m out (the arm then fights its orientation and never
        gets there); pitching the tip outward by up to ~25 deg buys the last centimetres.
        """
        radial = np.asarray(target_pos[:2]) - self.robot_base_pos()[:2]
        reach = float(np.linalg.norm(radial))
        angle = float(np.clip((reach - TILT_START_REACH) * TILT_PER_METRE, 0.0, MAX_TILT))
        if angle <= 0.0:
            return None
        outward = np.append(radial / reach, 0.0)
        axis = np.cross([0.0, 0.0, -1.0], outward)
        return rotation_about(axis, angle)

    # ---- noise ---------------------------------------------------------------------------------
    def jitter(self, point: np.ndarray, scale_m: float = 0.06) -> np.ndarray:
        """A waypoint moved by a few mm (``noise_scale * scale_m`` std, clipped at 2.5 std)."""
        if self.noise_scale == 0.0:
            return np.asarray(point, dtype=float)
        std = self.noise_scale * scale_m
        offset = np.clip(self.rng.normal(0.0, std, size=3), -2.5 * std, 2.5 * std)
        return np.asarray(point, dtype=float) + offset

    def _noisy(self, action: np.ndarray) -> np.ndarray:
        if self.noise_scale > 0.0:
            action = action.copy()
            action[:3] += self._action_bias + self.rng.normal(0.0, self.noise_scale, size=3)
        return np.clip(action, -1.0, 1.0)

    # ---- current pose ----------------------------------------------------------------------------
    def eef_pos(self) -> np.ndarray:
        return self.scene.eef_pos()

    def eef_yaw(self) -> float:
        return finger_axis_yaw(self.scene.eef_mat())

    def yaw_toward(self, desired: float) -> float:
        return nearest_equivalent_yaw(desired, self.eef_yaw())

    # ---- skills ------------------------------------------------------------------------------------
    def step(self, action: np.ndarray):
        """Yield one action (noise added) and return the observation that follows it."""
        self.steps += 1
        obs = yield self._noisy(np.asarray(action, dtype=float))
        return obs

    def move(
        self,
        target_pos,
        yaw: float | None = None,
        gripper: float | None = None,
        pos_tol: float = 0.008,
        yaw_tol: float = 0.08,
        max_steps: int = 60,
        speed: float = 1.0,
        orientation: np.ndarray | None = None,
        stall_steps: int = 8,
    ):
        """Servo the gripper to a pose; returns True once within tolerance, False on timeout.

        ``yaw=None`` keeps the current finger yaw; ``orientation`` (a full rotation matrix)
        overrides ``yaw`` for tilted approaches.
        """
        if gripper is not None:
            self.gripper = gripper
        target_pos = np.asarray(target_pos, dtype=float)
        if orientation is None:
            target_yaw = self.eef_yaw() if yaw is None else self.yaw_toward(yaw)
            orientation = down_orientation(target_yaw, tilt=self.reach_tilt(target_pos))
        recent: list[np.ndarray] = []  # (x, y, z, angle error) per step
        for _ in range(max_steps):
            pos, mat = self.scene.eef_pos(), self.scene.eef_mat()
            pos_err = np.linalg.norm(target_pos - pos)
            ang_err = np.linalg.norm(rotation_error(orientation, mat))
            if pos_err < pos_tol and ang_err < yaw_tol:
                return True
            # Blocked (resting on something): stop pushing, let the caller decide.
            recent.append(np.append(pos, ang_err))
            if len(recent) > stall_steps:
                moved = recent[-1] - recent[-1 - stall_steps]
                if np.linalg.norm(moved[:3]) < 0.0015 and abs(moved[3]) < 0.01:
                    return False
            action = self.servo.action(pos, mat, target_pos, orientation, self.gripper, max_translation=speed)
            yield from self.step(action)
        return False

    def set_gripper(self, command: float, steps: int = 8):
        """Hold the pose and open/close the gripper for ``steps`` control steps."""
        self.gripper = command
        hold_pos, hold_mat = self.scene.eef_pos(), self.scene.eef_mat()
        for _ in range(steps):
            action = self.servo.action(self.scene.eef_pos(), self.scene.eef_mat(), hold_pos, hold_mat, command)
            yield from self.step(action)

    def close_gripper(self, min_steps: int = 6, max_steps: int = 18):
        """Close and hold the pose until the fingers stop moving (on the object or fully shut).

        The fingers need ~10 steps to close; lifting earlier lets the object slip out.
        """
        self.gripper = GRIPPER_CLOSE
        hold_pos, hold_mat = self.scene.eef_pos(), self.scene.eef_mat()
        openings = [self.scene.gripper_opening()]
        for step in range(max_steps):
            action = self.servo.action(self.scene.eef_pos(), self.scene.eef_mat(), hold_pos, hold_mat, GRIPPER_CLOSE)
            yield from self.step(action)
            openings.append(self.scene.gripper_opening())
            if step + 1 >= min_steps and abs(openings[-1] - openings[-3]) < 0.0008:
                return

    def open_gripper(self, steps: int = 6):
        yield from self.set_gripper(GRIPPER_OPEN, steps)

    def idle(self, steps: int):
        """No-op steps that keep the gripper as it is (used when nothing is left to do)."""
        for _ in range(steps):
            yield from self.step(np.array([0, 0, 0, 0, 0, 0, self.gripper], dtype=float))
