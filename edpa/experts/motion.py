"""Pose servoing for the OSC_POSE delta controller (robosuite 1.4 defaults).

An action's first six entries are scaled by the controller's output range (±0.05 m, ±0.5 rad) and
applied as a *delta* on the current end-effector pose, rotation in the world frame. A proportional
loop on top of it, re-aimed every step from the measured pose, converges in ~10 steps per 10 cm.
"""

from __future__ import annotations

import numpy as np
import robosuite.utils.transform_utils as transform_utils

POS_ACTION_SCALE = 0.05  # m per unit action (controller output_max)
ROT_ACTION_SCALE = 0.5  # rad per unit action
GRIPPER_OPEN = -1.0
GRIPPER_CLOSE = 1.0

# Gripper pointing straight down with the finger-opening axis (the eef site's local x) along world
# +x: columns are the eef frame's axes in world coordinates.
_DOWN_FINGERS_ALONG_X = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])


def finger_axis_yaw(eef_mat: np.ndarray) -> float:
    """Yaw (rad) of the finger-opening axis projected on the table plane."""
    axis = eef_mat[:, 0]
    return float(np.arctan2(axis[1], axis[0]))


def wrap_angle(angle: float) -> float:
    return float((angle + np.pi) % (2 * np.pi) - np.pi)


def nearest_equivalent_yaw(desired: float, current: float) -> float:
    """A parallel gripper is symmetric under a half turn: pick desired or desired+pi, nearest."""
    best = desired
    for candidate in (desired, desired + np.pi, desired - np.pi):
        if abs(wrap_angle(candidate - current)) < abs(wrap_angle(best - current)):
            best = candidate
    return current + wrap_angle(best - current)


def down_orientation(yaw: float, tilt: np.ndarray | None = None) -> np.ndarray:
    """Rotation matrix of a top-down gripper whose finger axis has the given yaw."""
    c, s = np.cos(yaw), np.sin(yaw)
    rot_z = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    orientation = rot_z @ _DOWN_FINGERS_ALONG_X
    if tilt is not None:
        orientation = tilt @ orientation
    return orientation


def rotation_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """World-frame axis-angle taking ``current`` to ``target``."""
    delta = target @ current.T
    return transform_utils.quat2axisangle(transform_utils.mat2quat(delta))


class PoseServo:
    """Turns a target pose into one OSC_POSE delta action.

    Args:
        pos_gain: fraction of the remaining translation error commanded per step, in units of the
            controller range (2 saturates beyond 2.5 cm; higher overshoots).
        rot_gain: same for rotation.
        max_translation: cap on the commanded translation action's norm (slows careful phases).
    """

    def __init__(self, pos_gain: float = 2.0, rot_gain: float = 1.5, max_translation: float = 1.0):
        self.pos_gain = pos_gain
        self.rot_gain = rot_gain
        self.max_translation = max_translation

    def action(
        self,
        eef_pos: np.ndarray,
        eef_mat: np.ndarray,
        target_pos: np.ndarray,
        target_mat: np.ndarray,
        gripper: float,
        max_translation: float | None = None,
    ) -> np.ndarray:
        cap = self.max_translation if max_translation is None else max_translation
        translation = self.pos_gain * (np.asarray(target_pos) - eef_pos) / POS_ACTION_SCALE
        norm = np.linalg.norm(translation)
        if norm > cap:
            translation *= cap / norm
        rotation = self.rot_gain * rotation_error(target_mat, eef_mat) / ROT_ACTION_SCALE
        action = np.concatenate([translation, rotation, [gripper]])
        return np.clip(action, -1.0, 1.0)
