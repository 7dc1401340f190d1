"""Task primitives as skill generators: pick-and-place, articulated open/close, stove knob.

Each primitive ends when its motion is done; whether the BDDL predicate now holds is checked by
the caller (:mod:`edpa.experts.expert`) with LIBERO's own predicate, which also decides retries.
"""

from __future__ import annotations

import logging

import numpy as np

from edpa.experts.grasping import (
    FINGERTIP_BELOW_EEF,
    GraspPlan,
    obstacle_points,
    plan_grasps,
    sample_geom_points,
    object_geom_ids,
)
from edpa.experts.motion import GRIPPER_OPEN
from edpa.experts.skills import SkillContext

logger = logging.getLogger(__name__)

MAX_EEF_Z_ABOVE_TABLE = 0.42  # the Panda reaches this comfortably over the LIBERO tables
CARRY_MARGIN = 0.04  # clearance under a carried object


def robot_base_xy(ctx: SkillContext) -> np.ndarray:
    return ctx.robot_base_pos()[:2]


def table_height(ctx: SkillContext) -> float:
    """Height of the working surface (table top or floor): the median object's bottom. Not the lowest: in some
    libero_10 init states a box lies on the floor beside the table, which capped the carry height below the
    basket's walls (the carried can then pushed the basket away)."""
    bottoms = [ctx.scene.object_extent(n).lower[2] for n in ctx.scene.env.objects_dict]
    return float(np.median(bottoms)) if bottoms else float(ctx.robot_base_pos()[2])


def _points_near_segment(points: np.ndarray, start_xy, end_xy, radius: float) -> np.ndarray:
    if len(points) == 0:
        return points
    start_xy, end_xy = np.asarray(start_xy), np.asarray(end_xy)
    seg = end_xy - start_xy
    length_sq = float(seg @ seg)
    rel = points[:, :2] - start_xy
    t = np.clip(rel @ seg / length_sq, 0.0, 1.0) if length_sq > 1e-12 else np.zeros(len(points))
    closest = start_xy + t[:, None] * seg
    return points[np.linalg.norm(points[:, :2] - closest, axis=1) < radius]


def clear_height(ctx: SkillContext, start_xy, end_xy, exclude: tuple[str, ...], radius: float = 0.09) -> float:
    """Top of everything (but ``exclude``) within ``radius`` of the straight xy path."""
    near = _points_near_segment(obstacle_points(ctx.scene, exclude=exclude), start_xy, end_xy, radius)
    return float(near[:, 2].max()) if len(near) else table_height(ctx)


def pick(ctx: SkillContext, obj: str, attempt: int = 0, support_z: float | None = None):
    """Top-down grasp of ``obj`` and a short lift; returns True when it is held."""
    scene = ctx.scene
    plans = plan_grasps(scene, obj, ctx.eef_yaw(), robot_base_xy(ctx), support_z=support_z)
    # The first retry tries the runner-up (the best one just failed); later ones the best again.
    plan: GraspPlan = plans[1] if attempt == 1 and len(plans) > 1 else plans[0]
    logger.debug("step %d pick %s attempt %d: %s grasp at %s yaw %.2f (collisions %d, clearance %.3f)",
                 ctx.steps, obj, attempt, plan.kind, np.round(plan.position, 3), plan.yaw, plan.collisions, plan.clearance)
    grasp = ctx.jitter(plan.position, 0.05)

    # Hover so the open fingertips clear everything around the grasp, then go straight down.
    local_top = clear_height(ctx, grasp[:2], grasp[:2], exclude=(), radius=0.07)
    hover = grasp.copy()
    hover[2] = max(grasp[2] + 0.06, local_top + FINGERTIP_BELOW_EEF + 0.03)
    yield from _rise_if_low(ctx, hover, exclude=())
    yield from ctx.move(hover, yaw=plan.yaw, gripper=GRIPPER_OPEN, pos_tol=0.012, yaw_tol=0.1, max_steps=70)
    # Re-plan from up here: objects may still have been settling (a bowl on a ramekin sinks
    # ~1.5 cm after the warm-up) or been nudged on the way.
    replanned = plan_grasps(scene, obj, ctx.eef_yaw(), robot_base_xy(ctx), support_z=support_z)
    same_kind = [p for p in replanned if p.kind == plan.kind and abs(np.cos(p.yaw - plan.yaw)) > 0.9]
    plan = same_kind[0] if same_kind and same_kind[0].collisions <= replanned[0].collisions else replanned[0]
    grasp = plan.position + ctx.jitter(np.zeros(3), 0.05) * [1.0, 1.0, 0.0]  # never jitter into the support
    logger.debug("step %d re-planned: %s grasp at %s yaw %.2f (collisions %d, clearance %.3f)",
                 ctx.steps, plan.kind, np.round(plan.position, 3), plan.yaw, plan.collisions, plan.clearance)
    hover_xy = np.array([grasp[0], grasp[1], ctx.eef_pos()[2]])
    yield from ctx.move(hover_xy, yaw=plan.yaw, pos_tol=0.008, yaw_tol=0.08, max_steps=30)
    yield from ctx.move(grasp, yaw=plan.yaw, pos_tol=0.004, yaw_tol=0.06, max_steps=45, speed=0.6)
    yield from ctx.close_gripper()
    start_z = scene.body_pos(obj)[2]
    lift = ctx.eef_pos() + np.array([0.0, 0.0, 0.07])
    yield from ctx.move(lift, pos_tol=0.015, max_steps=20, speed=0.7)
    held = scene.is_grasping(obj) and scene.body_pos(obj)[2] > start_z + 0.02
    logger.debug("step %d pick %s: held=%s (opening %.3f)", ctx.steps, obj, held, scene.gripper_opening())
    if not held:
        yield from ctx.open_gripper(steps=5)
    return held


def _rise_if_low(ctx: SkillContext, next_waypoint: np.ndarray, exclude: tuple[str, ...], hanging: float = 0.0):
    """Before travelling sideways, go up to clear what lies between here and the next waypoint."""
    here = ctx.eef_pos()
    if np.linalg.norm(next_waypoint[:2] - here[:2]) < 0.03:
        return
    top = clear_height(ctx, here[:2], next_waypoint[:2], exclude=exclude, radius=0.06)
    needed = max(top + FINGERTIP_BELOW_EEF + 0.02 + hanging, next_waypoint[2])
    if here[2] < needed - 0.01:
        yield from ctx.move([here[0], here[1], needed], pos_tol=0.015, max_steps=30)
    if next_waypoint[2] < needed - 0.01:
        # A straight line down to a lower waypoint cuts through what lies in between (leaving a basket,
        # open fingers hooked its wall and dragged it along): cross over at the safe height first.
        yield from ctx.move([next_waypoint[0], next_waypoint[1], max(needed, ctx.eef_pos()[2])],
                            pos_tol=0.015, max_steps=60)


def carry_and_release(
    ctx: SkillContext,
    obj: str,
    target_xy: np.ndarray,
    release_bottom_z: float,
    exclude_from_path: tuple[str, ...] = (),
):
    """Carry the held ``obj`` so its body lands over ``target_xy``, lower it, open, back off.

    ``release_bottom_z``: height of the object's lowest point when the gripper opens.
    """
    scene = ctx.scene
    own_ids = object_geom_ids(scene, obj)
    eef = ctx.eef_pos()
    body_offset = scene.body_pos(obj) - eef
    hanging = eef[2] - sample_geom_points(scene, own_ids)[:, 2].min()
    target_xy = ctx.jitter(np.append(target_xy, 0.0), 0.04)[:2]
    goal_eef_xy = target_xy - body_offset[:2]

    path_top = clear_height(ctx, eef[:2], goal_eef_xy, exclude=(obj,) + exclude_from_path, radius=0.09)
    carry_z = max(path_top, release_bottom_z) + hanging + CARRY_MARGIN
    carry_z = min(carry_z, table_height(ctx) + MAX_EEF_Z_ABOVE_TABLE)
    yield from ctx.move([eef[0], eef[1], carry_z], pos_tol=0.015, max_steps=40)
    yield from ctx.move([goal_eef_xy[0], goal_eef_xy[1], carry_z], pos_tol=0.012, max_steps=90)
    # Re-aim with the offset measured now (the object may have slipped while carrying).
    body_offset = scene.body_pos(obj) - ctx.eef_pos()
    goal_eef_xy = target_xy - body_offset[:2]
    yield from ctx.move([goal_eef_xy[0], goal_eef_xy[1], carry_z], pos_tol=0.006, max_steps=30, speed=0.6)
    # Lower in two stages, re-aiming each time: a rim-held bowl swings and lags behind the hand.
    for stage_height in (0.03, 0.0):
        body_offset = scene.body_pos(obj) - ctx.eef_pos()
        goal_eef_xy = target_xy - body_offset[:2]
        hanging = ctx.eef_pos()[2] - sample_geom_points(scene, own_ids)[:, 2].min()
        release_z = release_bottom_z + hanging + stage_height
        yield from ctx.move([goal_eef_xy[0], goal_eef_xy[1], release_z], pos_tol=0.005, max_steps=40, speed=0.5)
    logger.debug("step %d release %s at %s (target xy %s)", ctx.steps, obj, np.round(scene.body_pos(obj), 3), np.round(target_xy, 3))
    yield from ctx.open_gripper(steps=6)
    retreat = ctx.eef_pos() + np.array([0.0, 0.0, 0.08])
    yield from ctx.move(retreat, gripper=GRIPPER_OPEN, pos_tol=0.02, max_steps=20, speed=0.6)


def placement_target(ctx: SkillContext, target: str, inside: bool) -> tuple[np.ndarray, float, tuple[str, ...]]:
    """(target xy for the object's body, release height of its bottom, names to ignore on the path).

    ``target`` is an object (place on top of it) or a region site (on / in it).
    """
    scene = ctx.scene
    if scene.is_site(target):
        centre = scene.site_pos(target)
        half = np.abs(scene.site_mat(target) @ np.asarray(scene.env.object_sites_dict[target].size))
        if inside:
            release = centre[2] - half[2] + 0.03
        else:
            release = centre[2] + half[2] + 0.012
        parent = scene.site_parent(target)
        return centre[:2], float(release), ((parent,) if parent else ())
    extent = scene.object_extent(target)
    return scene.body_pos(target)[:2], float(extent.upper[2] + 0.012), ()


def pick_and_place(ctx: SkillContext, obj: str, target: str, inside: bool, attempt: int = 0):
    """Pick ``obj`` and put it on / in ``target``. Returns False when the grasp failed."""
    held = yield from pick(ctx, obj, attempt=attempt)
    if not held:
        return False
    target_xy, release_z, ignore = placement_target(ctx, target, inside)
    yield from carry_and_release(ctx, obj, target_xy, release_z, exclude_from_path=())
    return True
