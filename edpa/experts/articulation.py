"""Drawers, doors and knobs: open / close an articulated fixture, turn a stove knob.

All of it is read from the model, not hard-coded per scene: the joint comes from the BDDL target
(a region site carries its drawer's joint, a fixture its own), the direction that opens it from
LIBERO's own ``is_open`` / ``turn_on`` test at the joint's limits, and the handle is the part of
the moving body that sticks out furthest in the opening direction.

- Drawer (slide joint): a horizontal gripper, pointing into the drawer, pinches the handle bar
  from above and below (a top-down finger does not fit the ~1.5 cm gap behind the bar), then pulls
  along the joint axis, or pushes to close.
- Knob (hinge about world z): a top-down pinch across the knob, then the wrist turns about the
  pivot, the hand following the arc.
- Door (hinge): the fingertips push the door's free edge along the arc around the hinge.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import mujoco
import numpy as np

from edpa.experts.goals import ExpertGaveUp, UnsupportedGoalError
from edpa.experts.grasping import FINGER_HALF_WIDTH, FINGER_INNER, FINGER_OUTER, FINGERTIP_BELOW_EEF, _min_width_direction, obstacle_points
from edpa.experts.motion import GRIPPER_CLOSE, GRIPPER_OPEN, down_orientation, rotation_error
from edpa.experts.primitives import MAX_EEF_Z_ABOVE_TABLE, table_height
from edpa.experts.skills import SkillContext, rotation_about

logger = logging.getLogger(__name__)

_SLIDE = int(mujoco.mjtJoint.mjJNT_SLIDE)
_HINGE = int(mujoco.mjtJoint.mjJNT_HINGE)

PULL_OVERSHOOT = 0.03  # pull past the joint limit: the limit stops the drawer, the stall ends the move
STANDOFF = 0.09  # eef distance in front of the handle before the straight approach
PUSH_LEAN = 0.5  # rad the fingertips lean toward the push when closing a drawer
GRIPPER_STEP = 0.25  # the Panda gripper command moves 0.01 per sim step, 25 sim steps per control step


@dataclass(frozen=True)
class Articulation:
    """One joint of an articulated fixture, as the expert needs it."""

    fixture: str  # the fixture object (``wooden_cabinet_1``)
    joint: str
    kind: int  # mujoco joint type (slide / hinge)
    axis: np.ndarray  # world joint axis
    anchor: np.ndarray  # world joint anchor
    open_sign: float  # +1 when qpos grows toward "open" / "on", else -1
    limit_open: float  # joint limit on the open side
    limit_closed: float  # joint limit on the closed side


def resolve(ctx: SkillContext, target: str, mode: str = "open") -> Articulation:
    """The joint a BDDL ``open``/``close``/``turnon``/``turnoff`` target refers to.

    ``mode`` is "open" (drawers, doors: LIBERO's ``is_open``) or "on" (knobs: ``turn_on``).
    """
    scene = ctx.scene
    env = scene.env
    if scene.is_site(target):
        site = env.object_sites_dict[target]
        joints, fixture = list(site.joints), site.parent_name
    else:
        fixture = target
        joints = [j for j in scene.get_object(target).joints if _joint_type(scene, j) in (_SLIDE, _HINGE)]
    if not joints:
        raise UnsupportedGoalError(f"{target!r} has no slide or hinge joint to operate")
    joint = joints[0]
    obj = scene.get_object(fixture)
    model = scene.model
    jid = model.joint_name2id(joint)
    low, high = (float(v) for v in model.jnt_range[jid])
    test = obj.is_open if mode == "open" else obj.turn_on
    if test(low) and not test(high):
        open_sign = -1.0
    elif test(high) and not test(low):
        open_sign = 1.0
    else:
        raise UnsupportedGoalError(f"cannot tell which way opens {target!r} (joint {joint}, range {low}..{high})")
    limit_open, limit_closed = (low, high) if open_sign < 0 else (high, low)
    return Articulation(
        fixture, joint, int(model.jnt_type[jid]), scene.joint_axis_world(joint), scene.joint_anchor_world(joint),
        open_sign, limit_open, limit_closed,
    )


def _joint_type(scene, joint: str) -> int:
    return int(scene.model.jnt_type[scene.model.joint_name2id(joint)])


def moving_geom_points(ctx: SkillContext, art: Articulation) -> tuple[np.ndarray, list[np.ndarray]]:
    """(all points, points per geom) of the collision geoms the joint moves."""
    scene = ctx.scene
    ids = scene.body_subtree_geom_ids(scene.joint_body(art.joint))
    per_geom = [scene.geom_points([g]) for g in ids]
    if not per_geom:
        raise ExpertGaveUp(f"joint {art.joint} moves no collision geoms")
    return np.concatenate(per_geom), per_geom


# ---- pure geometry (unit-tested without a simulator) -------------------------------------------

def handle_box(per_geom: list[np.ndarray], pull_dir: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(centre, size) of the geom that sticks out furthest along ``pull_dir``: the handle bar.

    Size is the axis-aligned extent of that geom in world coordinates.
    """
    pull_dir = np.asarray(pull_dir, dtype=float) / np.linalg.norm(pull_dir)
    reach = [float((points @ pull_dir).max()) for points in per_geom]
    best = per_geom[int(np.argmax(reach))]
    lower, upper = best.min(axis=0), best.max(axis=0)
    return (lower + upper) / 2.0, upper - lower


def frame_from_axes(finger_axis: np.ndarray, approach: np.ndarray) -> np.ndarray:
    """Eef rotation whose local x is the finger-opening axis and local z the approach direction."""
    z = np.asarray(approach, dtype=float) / np.linalg.norm(approach)
    x = np.asarray(finger_axis, dtype=float)
    x = x - (x @ z) * z  # make it exactly perpendicular
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def handle_grasp_frame(pull_dir: np.ndarray, handle_size: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Gripper pointing against ``pull_dir`` into the handle, fingers across its thinnest side.

    Of the two world axes perpendicular to the pull, the fingers close along the one the handle is
    thinner in (vertical for a horizontal bar); of the two equivalent signs, the one nearer
    ``current`` (less wrist travel).
    """
    pull_dir = np.asarray(pull_dir, dtype=float) / np.linalg.norm(pull_dir)
    candidates = [a for a in np.eye(3) if abs(a @ pull_dir) < 0.7]
    finger = min(candidates, key=lambda a: float(np.abs(handle_size) @ np.abs(a)))
    frames = [frame_from_axes(s * finger, -pull_dir) for s in (1.0, -1.0)]
    return min(frames, key=lambda f: float(np.linalg.norm(rotation_error(f, current))))


def arc_waypoint(pivot: np.ndarray, axis: np.ndarray, point: np.ndarray, angle: float) -> np.ndarray:
    """``point`` rotated by ``angle`` about the line through ``pivot`` along ``axis``."""
    pivot = np.asarray(pivot, dtype=float)
    return pivot + rotation_about(axis, angle) @ (np.asarray(point, dtype=float) - pivot)


def gripper_steps_for_opening(opening: float, full: float = 0.078) -> int:
    """Control steps of "open" from fully closed that leave roughly ``opening`` m between pads."""
    fraction = float(np.clip(opening / full, 0.0, 1.0))
    return int(np.ceil(fraction * 2.0 / GRIPPER_STEP))


# ---- primitives ------------------------------------------------------------------------------------

def _set_partial_opening(ctx: SkillContext, opening: float):
    """Close fully, then open for just enough steps; command 0 then holds that opening."""
    yield from ctx.set_gripper(GRIPPER_CLOSE, steps=9)
    yield from ctx.set_gripper(GRIPPER_OPEN, steps=gripper_steps_for_opening(opening))
    ctx.gripper = 0.0


def _travel_high_to(ctx: SkillContext, target: np.ndarray, frame: np.ndarray, margin: float = 0.08,
                     clearance: float = 0.08, final_yaw_tol: float = 0.06):
    """Rise clear of what lies around the way (``margin`` beyond its xy box), turn the hand to
    ``frame`` up there, then come down to ``target`` only over the last stretch."""
    here = ctx.eef_pos()
    points = obstacle_points(ctx.scene)
    lo, hi = np.minimum(here[:2], target[:2]) - margin, np.maximum(here[:2], target[:2]) + margin
    near = points[np.all((points[:, :2] > lo) & (points[:, :2] < hi), axis=1)] if len(points) else points
    top = float(near[:, 2].max()) + clearance if len(near) else target[2] + 0.1
    safe_z = min(max(here[2], target[2] + 0.05, top), table_height(ctx) + MAX_EEF_Z_ABOVE_TABLE)
    yield from ctx.move([here[0], here[1], safe_z], pos_tol=0.02, max_steps=30)
    yield from ctx.move([target[0], target[1], safe_z], orientation=frame, pos_tol=0.02, yaw_tol=0.1, max_steps=60)
    yield from ctx.move(target, orientation=frame, pos_tol=0.008, yaw_tol=final_yaw_tol, max_steps=50)


def push_drawer_closed(ctx: SkillContext, art: Articulation, attempt: int = 0):
    """Push the handle bar home with the closed fingertips of a top-down hand.

    Closing needs no grasp, and a horizontal hand (fingers closing vertically, ~0.2 m tall across
    them) cannot get down to a bottom drawer's handle ~5 cm above the table at all.
    """
    scene = ctx.scene
    pull_dir = art.axis * art.open_sign
    pull_dir = pull_dir / np.linalg.norm(pull_dir)
    _, per_geom = moving_geom_points(ctx, art)
    centre, _ = handle_box(per_geom, pull_dir)
    face = max(float((points @ pull_dir).max()) for points in per_geom)  # the handle's outer face
    # Fingertips level with the bar (the closed fingers' ~5 cm cover it), never on the table.
    eef_z = max(centre[2] + 0.004 * attempt, table_height(ctx) + FINGERTIP_BELOW_EEF + 0.012)
    start = centre + pull_dir * (face - centre @ pull_dir + FINGER_HALF_WIDTH + 0.02)
    start = ctx.jitter(start, 0.03)
    start[2] = eef_z
    yaw = float(np.arctan2(pull_dir[1], pull_dir[0])) + np.pi / 2  # fingers side by side along the bar
    # Fingertips leaning into the push: an upright hand at the bar has the forearm right above it,
    # which hits the cabinet's top edge ~5 cm before a bottom drawer is home.
    push_dir = -pull_dir * [1.0, 1.0, 0.0]
    lean = rotation_about(np.cross([0.0, 0.0, -1.0], push_dir / np.linalg.norm(push_dir)), PUSH_LEAN)
    frame = down_orientation(yaw, tilt=lean)
    logger.debug("step %d drawer %s: push closed from %s (handle %s)", ctx.steps, art.joint, np.round(start, 3), np.round(centre, 3))

    yield from ctx.close_gripper(min_steps=2, max_steps=4)
    ctx.gripper = GRIPPER_CLOSE
    yield from _travel_high_to(ctx, start, frame, margin=0.06, clearance=0.06, final_yaw_tol=0.08)
    q0 = scene.joint_qpos(art.joint)
    travel = abs(art.limit_closed - q0) + 0.02 + PULL_OVERSHOOT  # the 2 cm gap to the bar, then past home
    begin = ctx.eef_pos()
    legs = max(1, int(np.ceil(travel / 0.05)))
    for leg in range(1, legs + 1):
        target = begin - pull_dir * travel * leg / legs
        reached = yield from ctx.move(target, orientation=frame, pos_tol=0.01, yaw_tol=0.1, max_steps=25, speed=0.6, stall_steps=6)
        if not reached and leg < legs:
            break  # home against the limit (or blocked)
    logger.debug("step %d drawer %s: qpos %.3f -> %.3f", ctx.steps, art.joint, q0, scene.joint_qpos(art.joint))
    back = ctx.eef_pos() + pull_dir * 0.06
    yield from ctx.move(back, orientation=frame, pos_tol=0.02, max_steps=20)
    yield from ctx.move(ctx.eef_pos() + [0.0, 0.0, 0.08], pos_tol=0.02, max_steps=20)
    ctx.gripper = GRIPPER_OPEN


def operate_drawer(ctx: SkillContext, art: Articulation, open_it: bool, attempt: int = 0):
    """Grasp the handle bar with a horizontal gripper and pull it open; closing pushes instead."""
    if not open_it:
        yield from push_drawer_closed(ctx, art, attempt)
        return
    scene = ctx.scene
    pull_dir = art.axis * art.open_sign  # world direction the handle moves when opening
    pull_dir = pull_dir / np.linalg.norm(pull_dir)
    _, per_geom = moving_geom_points(ctx, art)
    centre, size = handle_box(per_geom, pull_dir)
    frame = handle_grasp_frame(pull_dir, size, scene.eef_mat())
    finger_axis = frame[:, 0]
    handle_thickness = float(np.abs(size) @ np.abs(finger_axis))
    depth = float(np.abs(size) @ np.abs(pull_dir))
    # The pads' centre on the bar's centre, a little deeper on retries (it slipped off before).
    grasp = centre - pull_dir * (0.002 * attempt)
    grasp = ctx.jitter(grasp, 0.03)
    # A low handle leaves no room under a wide-open lower finger: open only as far as needed.
    room = min(grasp[2] - table_height(ctx), 0.06) if abs(finger_axis[2]) > 0.7 else 0.06
    opening = float(np.clip(2 * (room - (FINGER_OUTER - FINGER_INNER)) - 0.01, handle_thickness + 0.012, 0.078))
    front = grasp + pull_dir * (STANDOFF + depth / 2)
    logger.debug("step %d drawer %s: handle %s size %s, open=%s", ctx.steps, art.joint, np.round(centre, 3), np.round(size, 3), open_it)

    yield from ctx.open_gripper(steps=4)
    if opening < 0.075:
        yield from _set_partial_opening(ctx, opening)
    yield from _travel_high_to(ctx, front, frame)
    yield from ctx.move(grasp, orientation=frame, pos_tol=0.005, yaw_tol=0.05, max_steps=40, speed=0.5)
    yield from ctx.close_gripper()
    q0 = scene.joint_qpos(art.joint)
    travel = abs((art.limit_open if open_it else art.limit_closed) - q0) + PULL_OVERSHOOT
    direction = pull_dir if open_it else -pull_dir
    # Pull in short legs so the servo re-aims along the axis as the bar slides.
    start = ctx.eef_pos()
    legs = max(1, int(np.ceil(travel / 0.05)))
    for leg in range(1, legs + 1):
        target = start + direction * travel * leg / legs
        reached = yield from ctx.move(target, orientation=frame, pos_tol=0.01, yaw_tol=0.1, max_steps=25, speed=0.5, stall_steps=6)
        if not reached and leg < legs:
            break  # blocked: at the limit, or the bar slipped out
    logger.debug("step %d drawer %s: qpos %.3f -> %.3f", ctx.steps, art.joint, q0, scene.joint_qpos(art.joint))
    yield from ctx.open_gripper(steps=5)
    back = ctx.eef_pos() + pull_dir * 0.08
    yield from ctx.move(back, orientation=frame, gripper=GRIPPER_OPEN, pos_tol=0.02, max_steps=25)
    up = ctx.eef_pos() + np.array([0.0, 0.0, 0.08])
    # Up and back to pointing down at once, clear of the handle: the next pick assumes a top-down hand.
    yield from ctx.move(up, orientation=down_orientation(np.arctan2(pull_dir[1], pull_dir[0]) + np.pi / 2),
                        pos_tol=0.02, yaw_tol=0.15, max_steps=25)


def door_push_point(points: np.ndarray, hinge: np.ndarray, axis: np.ndarray, swing: float,
                    radius_fraction: float = 0.7, standoff: float = 0.03) -> np.ndarray:
    """Where the fingertips start pushing a hinged door so that it swings by ``swing`` (sign) rad.

    The door's points (``points``), seen from the hinge, span a leaf; the push point sits at
    ``radius_fraction`` of its width from the hinge, at mid-height, ``standoff`` off the face that
    moves backwards under that swing (pushing that face turns the door the right way).
    """
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    rel = points - hinge
    radial_all = rel - np.outer(rel @ axis, axis)
    lengths = np.linalg.norm(radial_all, axis=1)
    leaf = radial_all[int(np.argmax(lengths))] / max(lengths.max(), 1e-9)  # hinge -> free edge
    width = float(lengths.max())
    tangent = np.sign(swing) * np.cross(axis, leaf)  # where the leaf goes when it swings by `swing`
    thickness = rel @ tangent
    face = float(thickness.min())  # the face on the trailing side
    mid_height = float(((points @ axis).max() + (points @ axis).min()) / 2)
    point = hinge + leaf * width * radius_fraction + tangent * (face - standoff)
    return point - axis * (point @ axis) + axis * mid_height


def operate_door(ctx: SkillContext, art: Articulation, open_it: bool, attempt: int = 0):
    """Swing a hinged door by pushing its face with the closed fingertips along the arc.

    Closing pushes the outside of the door; opening (not needed by LIBERO's goal/10 suites) would
    need a pull on the handle and is not scripted.
    """
    if open_it:
        raise UnsupportedGoalError(f"opening the hinged door of {art.fixture!r} is not scripted yet")
    scene = ctx.scene
    points, _ = moving_geom_points(ctx, art)
    q0 = scene.joint_qpos(art.joint)
    swing = (art.limit_closed - q0) + np.sign(art.limit_closed - q0) * 0.12  # a little past shut
    hinge = art.anchor
    axis = art.axis
    if abs(axis[2]) < 0.9:
        raise UnsupportedGoalError(f"door of {art.fixture!r} does not turn about a vertical axis")
    # The rotation of the leaf in the world is about `axis` by the change in qpos.
    start = door_push_point(points, hinge, axis, swing, radius_fraction=0.75 - 0.1 * attempt)
    start = ctx.jitter(start, 0.03)
    start[2] = max(start[2], table_height(ctx) + FINGERTIP_BELOW_EEF + 0.03)
    # Finger axis along the leaf, so the closed fingers make a wide paddle against the door.
    leaf_yaw = float(np.arctan2(*(start - hinge)[[1, 0]]))
    yield from ctx.close_gripper(min_steps=2, max_steps=4)
    ctx.gripper = GRIPPER_CLOSE
    here = ctx.eef_pos()
    above = np.array([start[0], start[1], max(here[2], float(points[:, 2].max()) + 0.05)])
    yield from ctx.move([here[0], here[1], above[2]], pos_tol=0.02, max_steps=30)
    yield from ctx.move(above, yaw=leaf_yaw, pos_tol=0.012, yaw_tol=0.1, max_steps=60)
    yield from ctx.move(start, yaw=leaf_yaw, pos_tol=0.008, yaw_tol=0.08, max_steps=40)
    sign = float(np.sign(swing)) * float(np.sign(axis[2]))
    steps = max(3, int(np.ceil(abs(swing) / 0.15)))
    base_mat = scene.eef_mat()
    for k in range(1, steps + 1):
        angle = sign * abs(swing) * k / steps
        target = arc_waypoint(hinge, [0, 0, 1], start, angle)
        orientation = rotation_about([0, 0, 1], angle) @ base_mat
        yield from ctx.move(target, orientation=orientation, pos_tol=0.01, yaw_tol=0.1, max_steps=12, speed=0.6, stall_steps=6)
    logger.debug("step %d door %s: qpos %.3f -> %.3f", ctx.steps, art.joint, q0, scene.joint_qpos(art.joint))
    # Back off the way we came (outward from the hinge's arc), then up.
    push_dir = np.cross([0.0, 0.0, sign], (ctx.eef_pos() - hinge) * [1, 1, 0])
    away = ctx.eef_pos() - 0.05 * push_dir / max(np.linalg.norm(push_dir), 1e-9)
    yield from ctx.move(away, pos_tol=0.02, max_steps=15)
    yield from ctx.move(ctx.eef_pos() + [0.0, 0.0, 0.08], pos_tol=0.02, max_steps=20)


def operate_articulated(ctx: SkillContext, target: str, open_it: bool, attempt: int = 0):
    art = resolve(ctx, target, mode="open")
    if art.kind == _SLIDE:
        yield from operate_drawer(ctx, art, open_it, attempt)
    else:
        yield from operate_door(ctx, art, open_it, attempt)


def turn_knob(ctx: SkillContext, target: str, turn_on: bool, attempt: int = 0):
    """Pinch the knob top-down at its pivot and turn the wrist (and hand, along the arc)."""
    scene = ctx.scene
    art = resolve(ctx, target, mode="on")
    if art.kind != _HINGE or abs(art.axis[2]) < 0.9:
        raise UnsupportedGoalError(f"knob {target!r} does not turn about a vertical axis")
    points, _ = moving_geom_points(ctx, art)
    top = float(points[:, 2].max())
    # The knob is a lever: pinch across its narrow side, next to the pivot.
    yaw, _, _ = _min_width_direction(points[:, :2])
    grasp = ctx.jitter(np.array([art.anchor[0], art.anchor[1], 0.0]), 0.03)
    grasp[2] = top - 0.014  # never jittered down into the stove
    hover = grasp + [0.0, 0.0, 0.08]
    ctx.gripper = GRIPPER_OPEN
    here = ctx.eef_pos()
    if here[2] < hover[2]:
        yield from ctx.move([here[0], here[1], hover[2]], pos_tol=0.015, max_steps=30)
    yield from ctx.move(hover, yaw=yaw, pos_tol=0.01, yaw_tol=0.06, max_steps=60)
    yield from ctx.move(grasp, yaw=yaw, pos_tol=0.004, yaw_tol=0.05, max_steps=40, speed=0.5)
    yield from ctx.close_gripper()
    q0 = scene.joint_qpos(art.joint)
    # Turn well past the threshold (on: LIBERO needs >= 0.5 rad; off: < 0), never past the limits.
    sign = art.open_sign * (1.0 if turn_on else -1.0) * float(np.sign(art.axis[2]))
    turn = (min(1.0, abs(art.limit_open - q0) - 0.05) if turn_on else abs(q0 - art.limit_closed) + 0.15)
    start_pos, start_mat = ctx.eef_pos(), scene.eef_mat()
    steps = max(2, int(np.ceil(turn / 0.2)))
    for k in range(1, steps + 1):
        angle = sign * turn * k / steps
        target = arc_waypoint(art.anchor, [0, 0, 1], start_pos, angle)
        orientation = rotation_about([0, 0, 1], angle) @ start_mat
        yield from ctx.move(target, orientation=orientation, pos_tol=0.006, yaw_tol=0.06, max_steps=12, speed=0.5, stall_steps=5)
    logger.debug("step %d knob %s: qpos %.3f -> %.3f", ctx.steps, art.joint, q0, scene.joint_qpos(art.joint))
    yield from ctx.open_gripper(steps=5)
    up = ctx.eef_pos() + np.array([0.0, 0.0, 0.08])
    yield from ctx.move(up, gripper=GRIPPER_OPEN, pos_tol=0.02, max_steps=20)
