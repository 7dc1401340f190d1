"""Leaned grasps: tilt a top-down hand about its finger axis to reach an object under an overhang.

An opened drawer can hang over the object that has to go into it (libero_goal "open the top drawer
and put the bowl inside": the drawer's bottom ~10 cm over a corner of the bowl). The ~21 cm long hand
then cannot come straight down anywhere on the rim, but leaned by ~25-30 deg away from the overhang
and moved along its own axis it reaches the rim and leaves again, bowl included, without touching.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from edpa.experts.grasping import (
    GraspPlan,
    _swept_gripper_hits,
    obstacle_points,
    object_geom_ids,
    sample_geom_points,
)
from edpa.experts.motion import down_orientation
from edpa.experts.skills import rotation_about

LEAN_ANGLES = (0.3, 0.45, 0.6)  # rad, tried in this order (both ways); the smallest clear one wins
LIFT_ANGLES = (0.45, 0.6, 0.75)  # rad from vertical of the lift out from under the overhang
OVERHANG_ABOVE_TOP = 0.02  # obstacles this far above the object's top count as overhead
SWEEP_MARGIN = 0.012  # gap kept between the lifted object and an overhang, seen along the lift
# Overhead points within the margin that an upright lift may still graze: a bowl deep in an opened
# top drawer (libero_spatial task 4) has 3 and comes out upright, while leaning it there costs the
# ~70 steps the episode lacks; under an overhang that needs the lean (libero_goal task 3) it is ~300.
GRAZE_POINTS = 10


def leaned_frame(yaw: float, angle: float) -> np.ndarray:
    """Top-down eef frame (finger axis at ``yaw``) turned by ``angle`` about the finger axis."""
    down = down_orientation(yaw)
    return rotation_about(down[:, 0], angle) @ down if angle else down


def hand_hits(points: np.ndarray, position: np.ndarray, frame: np.ndarray) -> int:
    """Points inside the open hand swept in along its own approach axis to ``position``."""
    if len(points) == 0:
        return 0
    local = (points - position) @ frame  # finger axis, across, approach (pointing down the fingers)
    return _swept_gripper_hits(np.column_stack([local[:, 0], local[:, 1], -local[:, 2]]), np.zeros(3), 0.0)[0]


def object_sweep_hits(own: np.ndarray, overhead: np.ndarray, frame: np.ndarray) -> int:
    """Overhead points the object would meet when lifted along the hand's axis."""
    if len(overhead) == 0:
        return 0
    up = -frame[:, 2]
    ahead = overhead[overhead @ up > (own @ up).min()]
    if len(ahead) == 0:
        return 0
    plane = frame[:, :2]
    distance, _ = cKDTree(own @ plane).query(ahead @ plane)
    return int((distance < SWEEP_MARGIN).sum())


def hanging_points(points: np.ndarray, top_z: float, bottom_z: float, radius: float = 0.012,
                   gap: float = 0.005) -> np.ndarray:
    """Those of ``points`` above ``top_z`` with free space under them: no other point within
    ``radius`` horizontally between ``bottom_z`` and ``gap`` below them (an opened drawer's bottom
    over a bowl, not the upper part of a tall carton standing beside it)."""
    high = points[points[:, 2] > top_z]
    if len(high) == 0:
        return high
    tree = cKDTree(points[:, :2])
    keep = np.zeros(len(high), dtype=bool)
    for i, (point, near) in enumerate(zip(high, tree.query_ball_point(high[:, :2], radius))):
        z = points[near, 2]
        keep[i] = not np.any((z > bottom_z) & (z < point[2] - gap))
    return high[keep]


def upright_is_clear(own: np.ndarray, overhead: np.ndarray, plan: GraspPlan) -> bool:
    """Whether the upright hand comes down to ``plan`` and lifts the object (points ``own``)
    straight up without meeting the ``overhead`` points (a few grazed ones allowed)."""
    upright = leaned_frame(plan.yaw, 0.0)
    return (hand_hits(overhead, plan.position, upright) == 0
            and object_sweep_hits(own, overhead, upright) <= GRAZE_POINTS)


def overhang_lean(scene, obj: str, plans: list[GraspPlan], max_plans: int = 12) -> tuple[GraspPlan, float, float] | None:
    """(plan, lean angle of the hand, of the lift) when the first plan's upright approach or lift
    meets an overhang.

    None when it does not (the upright grasp stays as it is) or when no lean of the first
    ``max_plans`` plans clears it. Leaned plans must not touch anything else either.
    """
    own = sample_geom_points(scene, object_geom_ids(scene, obj), spacing=0.01)
    others = obstacle_points(scene, exclude=(obj,))
    overhead = others[others[:, 2] > own[:, 2].max() + OVERHANG_ABOVE_TOP]
    # Only a real overhang calls for the lean: a tall neighbour standing beside the object (a milk
    # carton by a cream cheese box, libero_10 task 1) is met by the upright hand too, but leaning
    # away from it there stretched the arm to its elbow limit and it could not carry the box back
    # (the upright grasp, grazing the carton, works).
    hanging = hanging_points(others, own[:, 2].max() + OVERHANG_ABOVE_TOP, own[:, 2].min())
    if upright_is_clear(own, hanging, plans[0]):
        return None
    for angle in LEAN_ANGLES:
        for plan in plans[:max_plans]:
            for signed in (angle, -angle):
                if hand_hits(others, plan.position, leaned_frame(plan.yaw, signed)) > 0:
                    continue
                # The lift may lean further the same way (the hand then only moves further away).
                for lift in sorted({abs(signed), *LIFT_ANGLES}):
                    lift = float(np.copysign(lift, signed))
                    if abs(lift) >= abs(signed) and object_sweep_hits(own, overhead, leaned_frame(plan.yaw, lift)) == 0:
                        return plan, signed, lift
    return None


def exit_distance(scene, obj: str, eef: np.ndarray, yaw: float, lift_up: np.ndarray, longest: float) -> float:
    """How far along ``lift_up`` the hand holding ``obj`` has to go before both it (upright) and
    the object can rise straight up past the overhang; ``longest`` when never."""
    own = sample_geom_points(scene, object_geom_ids(scene, obj), spacing=0.01)
    others = obstacle_points(scene, exclude=(obj,))
    upright = leaned_frame(yaw, 0.0)
    for s in np.arange(0.0, longest, 0.02):
        shift = lift_up * s
        overhead = others[others[:, 2] > (own[:, 2] + shift[2]).max() + 0.005]
        if len(overhead) == 0:
            return float(s)
        gap, _ = cKDTree((own + shift)[:, :2]).query(overhead[:, :2])
        if gap.min() > SWEEP_MARGIN and hand_hits(overhead, eef + shift, upright) == 0:
            return float(s)
    return float(longest)
