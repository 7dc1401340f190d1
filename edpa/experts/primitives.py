"""Task primitives as skill generators: pick-and-place, articulated open/close, stove knob.

Each primitive ends when its motion is done; whether the BDDL predicate now holds is checked by
the caller (:mod:`edpa.experts.expert`) with LIBERO's own predicate, which also decides retries.
"""

from __future__ import annotations

import logging

import numpy as np

from edpa.experts.grasping import (
    FINGER_INNER,
    FINGER_OUTER,
    FINGERTIP_BELOW_EEF,
    HAND_BOTTOM_ABOVE_EEF,
    HAND_HALF_LENGTH,
    HAND_HALF_WIDTH,
    GraspPlan,
    obstacle_points,
    plan_grasps,
    sample_geom_points,
    object_geom_ids,
)
from edpa.experts.motion import GRIPPER_OPEN, down_orientation
from edpa.experts.leaning import exit_distance, leaned_frame, overhang_lean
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


def pick(ctx: SkillContext, obj: str, attempt: int = 0, support_z: float | None = None, choose=None):
    """Top-down grasp of ``obj`` and a short lift; returns True when it is held.

    ``choose``: re-orders (and filters) the grasp plans, part pinches included, for a placement
    that constrains where the hand may be (see :func:`place_through_opening`).
    """
    scene = ctx.scene
    plans = plan_grasps(scene, obj, ctx.eef_yaw(), robot_base_xy(ctx), support_z=support_z, parts=choose is not None)
    if choose is not None:
        plans = choose(plans) or plans
    # The first retry tries the runner-up (the best one just failed); later ones the best again.
    plan: GraspPlan = plans[1] if attempt == 1 and len(plans) > 1 else plans[0]
    logger.debug("step %d pick %s attempt %d: %s grasp at %s yaw %.2f (collisions %d, clearance %.3f)",
                 ctx.steps, obj, attempt, plan.kind, np.round(plan.position, 3), plan.yaw, plan.collisions, plan.clearance)
    # Something overhead (an opened drawer) in the way of the upright hand or of the lift: lean.
    # Not for an edge pinch: its inner finger has to come down flat on the object's floor.
    lean = (overhang_lean(scene, obj, [plan] + [p for p in plans if p is not plan])
            if choose is None and plan.kind != "edge" else None)
    if lean is not None:
        held = yield from _leaned_pick(ctx, obj, *lean)
        return held
    grasp = ctx.jitter(plan.position, 0.05)

    # Hover so the open fingertips clear everything around the grasp, then go straight down.
    # An edge pinch goes down to the table beside the object, often by a fixture; the wrist turning on
    # the way down there swept the open fingers onto a cabinet 7 cm off (libero_goal task 5): hover
    # above everything within the hand's half-length instead, turn there, then go straight down.
    local_top = clear_height(ctx, grasp[:2], grasp[:2], exclude=(), radius=HAND_HALF_LENGTH if plan.kind == "edge" else 0.07)
    hover = grasp.copy()
    hover[2] = max(grasp[2] + 0.06, local_top + FINGERTIP_BELOW_EEF + 0.03)
    yield from _rise_if_low(ctx, hover, exclude=())
    yield from ctx.move(hover, yaw=plan.yaw, gripper=GRIPPER_OPEN, pos_tol=0.012, yaw_tol=0.1, max_steps=70)
    # Re-plan from up here: objects may still have been settling (a bowl on a ramekin sinks
    # ~1.5 cm after the warm-up) or been nudged on the way.
    replanned = plan_grasps(scene, obj, ctx.eef_yaw(), robot_base_xy(ctx), support_z=support_z, parts=choose is not None)
    same_kind = [p for p in replanned if p.kind == plan.kind and abs(np.cos(p.yaw - plan.yaw)) > 0.9]
    if choose is not None:
        # Keep the chosen grasp (nearest of the same kind): the chooser's ranking is about the release.
        same_kind = sorted(same_kind, key=lambda p: float(np.linalg.norm(p.position - plan.position)))
        plan = same_kind[0] if same_kind else plan
    else:
        plan = same_kind[0] if same_kind and same_kind[0].collisions <= replanned[0].collisions else replanned[0]
    grasp = plan.position + ctx.jitter(np.zeros(3), 0.05) * [1.0, 1.0, 0.0]  # never jitter into the support
    logger.debug("step %d re-planned: %s grasp at %s yaw %.2f (collisions %d, clearance %.3f)",
                 ctx.steps, plan.kind, np.round(plan.position, 3), plan.yaw, plan.collisions, plan.clearance)
    hover_xy = np.array([grasp[0], grasp[1], ctx.eef_pos()[2]])
    yield from ctx.move(hover_xy, yaw=plan.yaw, pos_tol=0.008, yaw_tol=0.08, max_steps=30)
    yield from ctx.move(grasp, yaw=plan.yaw, pos_tol=0.004, yaw_tol=0.06, max_steps=45, speed=0.6)
    # An edge pinch's inner finger travels ~3.5 cm to the brim and slows as it squeezes: lifted after
    # the usual 18 steps, it had not closed yet and the plate stayed behind.
    yield from ctx.close_gripper(max_steps=30 if plan.kind == "edge" else 18)
    start_z = scene.body_pos(obj)[2]
    lift = ctx.eef_pos() + np.array([0.0, 0.0, 0.07])
    yield from ctx.move(lift, pos_tol=0.015, max_steps=20, speed=0.7)
    held = scene.is_grasping(obj) and scene.body_pos(obj)[2] > start_z + 0.02
    logger.debug("step %d pick %s: held=%s (opening %.3f)", ctx.steps, obj, held, scene.gripper_opening())
    if not held:
        yield from ctx.open_gripper(steps=5)
    return held


def _leaned_pick(ctx: SkillContext, obj: str, plan: GraspPlan, angle: float, lift_angle: float):
    """Grasp with the hand leaned by ``angle`` about its finger axis, in along its own axis, out
    along one leaned by ``lift_angle``."""
    scene = ctx.scene
    yaw = ctx.yaw_toward(plan.yaw)  # the fingers' half-turn twin nearest the wrist's current yaw...
    if np.cos(yaw - plan.yaw) < 0:  # ...leans the other way about its reversed finger axis
        angle, lift_angle = -angle, -lift_angle
    frame = leaned_frame(yaw, angle)
    up = -frame[:, 2]
    grasp = plan.position + ctx.jitter(np.zeros(3), 0.05) * [1.0, 1.0, 0.0]
    local_top = clear_height(ctx, grasp[:2], grasp[:2], exclude=(), radius=0.1)
    top_z = max(grasp[2] + 0.06, local_top + FINGERTIP_BELOW_EEF + 0.03)
    entry = grasp + up * (top_z - grasp[2]) / up[2]  # on the approach axis, above everything near
    logger.debug("step %d leaned pick %s: %s grasp at %s yaw %.2f lean %.2f", ctx.steps, obj, plan.kind,
                 np.round(grasp, 3), plan.yaw, angle)
    yield from _rise_if_low(ctx, entry, exclude=())
    yield from ctx.move(entry, orientation=frame, gripper=GRIPPER_OPEN, pos_tol=0.015, yaw_tol=0.1, max_steps=60)
    yield from ctx.move(grasp + up * 0.03, orientation=frame, pos_tol=0.01, yaw_tol=0.08, max_steps=40)
    yield from ctx.move(grasp, orientation=frame, pos_tol=0.005, yaw_tol=0.06, max_steps=30, speed=0.8)
    yield from ctx.close_gripper()
    start_z = scene.body_pos(obj)[2]
    lift_up = -leaned_frame(yaw, lift_angle)[:, 2]
    # Only as far out as it takes for the object and the upright hand to rise clear (the carry rises next).
    longest = (top_z - ctx.eef_pos()[2]) / lift_up[2]
    out = exit_distance(scene, obj, ctx.eef_pos(), yaw, lift_up, longest)
    exit_point = ctx.eef_pos() + lift_up * min(longest, out + 0.03)
    # Turn upright on the way out (the exit point leaves the upright hand clear): un-leaning later,
    # while rising with the load, swings the arm wide and costs ~30 steps.
    yield from ctx.move(exit_point, yaw=yaw, pos_tol=0.015, yaw_tol=0.15, max_steps=40)
    held = scene.is_grasping(obj) and scene.body_pos(obj)[2] > start_z + 0.02
    logger.debug("step %d leaned pick %s: held=%s (opening %.3f)", ctx.steps, obj, held, scene.gripper_opening())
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


def _region_box(ctx: SkillContext, target: str) -> tuple[np.ndarray, np.ndarray]:
    """(centre, world-axis half extents) of region site ``target``."""
    scene = ctx.scene
    centre = scene.site_pos(target)
    return centre, np.abs(scene.site_mat(target) @ np.asarray(scene.env.object_sites_dict[target].size))


def placement_target(ctx: SkillContext, target: str, inside: bool) -> tuple[np.ndarray, float, tuple[str, ...]]:
    """(target xy for the object's body, release height of its bottom, names to ignore on the path).

    ``target`` is an object (place on top of it) or a region site (on / in it).
    """
    scene = ctx.scene
    if scene.is_site(target):
        centre, half = _region_box(ctx, target)
        if inside:
            release = centre[2] - half[2] + 0.03
        else:
            release = centre[2] + half[2] + 0.012
        parent = scene.site_parent(target)
        return centre[:2], float(release), ((parent,) if parent else ())
    extent = scene.object_extent(target)
    return scene.body_pos(target)[:2], float(extent.upper[2] + 0.012), ()


SPOT_STEP = 0.01  # grid step of the free-spot search on a region
SPOT_MARGIN = 0.015  # body centre kept this far inside the region's bounds
SPOT_CLEARANCE = 0.02  # gap to other objects that counts as fully free


def _footprint_xy(ctx: SkillContext, name: str) -> np.ndarray:
    """xy points of an object relative to its body position (its shadow, wherever it goes)."""
    points = sample_geom_points(ctx.scene, object_geom_ids(ctx.scene, name), spacing=0.01)
    return points[:, :2] - ctx.scene.body_pos(name)[:2]


def free_spot(ctx: SkillContext, obj: str, target: str, pending: tuple[str, ...] = ()) -> np.ndarray:
    """Body xy for ``obj`` on region site ``target``, clear of what already stands there.

    The region centre is used when it is free. Otherwise (or when ``pending`` objects have to go on
    the same region later, e.g. two moka pots on one stove) a grid over the region is scored by the
    gap to other objects, by the room left for each pending object, then by nearness to the centre:
    releasing the second pot onto the first one knocked it off the stove.
    """
    from scipy.spatial import cKDTree

    scene = ctx.scene
    centre, half = _region_box(ctx, target)
    parent = scene.site_parent(target)
    # Obstacles: what sticks up above the support surface inside the region (the stove's own top is not one).
    lo, hi = centre[:2] - half[:2], centre[:2] + half[:2]
    support_top = centre[2] + half[2]
    if parent:
        surface = sample_geom_points(scene, object_geom_ids(scene, parent))
        inside = surface[np.all((surface[:, :2] >= lo) & (surface[:, :2] <= hi), axis=1)]
        if len(inside):
            support_top = max(support_top, float(inside[:, 2].max()))
    others = obstacle_points(scene, exclude=(obj,) + tuple(pending))
    others = others[others[:, 2] > support_top + 0.005][:, :2]
    own = _footprint_xy(ctx, obj)
    if len(others) == 0:
        return centre[:2]
    tree = cKDTree(others)
    if not pending and tree.query(own + centre[:2])[0].min() >= SPOT_CLEARANCE:
        return centre[:2]
    span = np.maximum(half[:2] - SPOT_MARGIN, 0.0)
    counts = np.floor(span / SPOT_STEP).astype(int)
    index = np.array(np.meshgrid(*[np.arange(-n, n + 1) for n in counts], indexing="ij")).reshape(2, -1).T
    offsets = index * SPOT_STEP
    grid = centre[:2] + offsets
    own_clear = np.array([tree.query(own + c)[0].min() for c in grid])
    value = np.minimum(own_clear, SPOT_CLEARANCE) - 0.05 * np.linalg.norm(offsets, axis=1)
    own_tree = cKDTree(own)
    for name in pending:
        theirs = _footprint_xy(ctx, name)
        their_clear = np.minimum(np.array([tree.query(theirs + c)[0].min() for c in grid]), SPOT_CLEARANCE)
        # The gap between obj at grid[i] and the pending one at grid[j] depends only on j - i.
        shifts = np.array(np.meshgrid(*[np.arange(-2 * n, 2 * n + 1) for n in counts], indexing="ij")).reshape(2, -1).T
        gap = {tuple(k): own_tree.query(theirs + k * SPOT_STEP)[0].min() for k in shifts}
        rooms = [max(min(their_clear[j], gap[tuple(index[j] - index[i])]) for j in range(len(grid)))
                 for i in range(len(grid))]
        value = value + np.minimum(np.array(rooms), SPOT_CLEARANCE)
    best = grid[int(np.argmax(value))]
    logger.debug("free spot for %s on %s: %s (centre %s)", obj, target, np.round(best, 3), np.round(centre[:2], 3))
    return best


def covered_opening(ctx: SkillContext, obj: str, target: str):
    """(outward xy unit vector of the opening, support height) when region ``target`` is roofed
    over by its parent (a microwave), else None.

    Roofed: the parent has points above the region, lower than the carried object would have to
    pass when lowered from above. The opening is the side a ray from the region centre, as wide as
    the object, leaves through without meeting the parent's walls.
    """
    scene = ctx.scene
    parent = scene.site_parent(target)
    if not parent or scene.env.object_sites_dict[target].joints:
        return None  # a drawer's region slides out from under the cabinet: released from above
    centre, half = _region_box(ctx, target)
    points = sample_geom_points(scene, object_geom_ids(scene, parent), spacing=0.01)
    inside_xy = np.all(np.abs(points[:, :2] - centre[:2]) <= half[:2], axis=1)
    # Per 2 cm cell of the region: the floor under it and the lowest thing over it. Medians, so
    # walls reaching into the region's box do not count as floor or roof.
    cells = np.floor((points[inside_xy, :2] - centre[:2]) / 0.02).astype(int)
    column = points[inside_xy]
    floors, roofs = [], []
    for cell in np.unique(cells, axis=0):
        z = column[np.all(cells == cell, axis=1), 2]
        if (z < centre[2]).any():
            floors.append(float(z[z < centre[2]].max()))
    if not floors:
        return None
    support = float(np.median(floors))
    own = sample_geom_points(scene, object_geom_ids(scene, obj), spacing=0.01)
    height = float(own[:, 2].max() - own[:, 2].min())
    for cell in np.unique(cells, axis=0):
        z = column[np.all(cells == cell, axis=1), 2]
        roofs.append(float(z[z > support + 0.01].min()) if (z > support + 0.01).any() else np.inf)
    if float(np.median(roofs)) > support + height + 0.06:
        return None  # open from above (a basket, a drawer): the usual top-down release works
    walls = points[(points[:, 2] > support + 0.01) & (points[:, 2] < support + height)]
    footprint = _footprint_xy(ctx, obj)
    radius = float(np.max(np.linalg.norm(footprint - footprint.mean(axis=0), axis=1)))
    radius = min(radius, 0.05)
    open_dirs = []
    for angle in np.linspace(-np.pi, np.pi, 32, endpoint=False):
        u = np.array([np.cos(angle), np.sin(angle)])
        if len(_points_near_segment(walls, centre[:2], centre[:2] + 0.35 * u, radius)) == 0:
            open_dirs.append(u)
    if not open_dirs:
        return None
    out = np.mean(open_dirs, axis=0)
    return out / max(np.linalg.norm(out), 1e-9), support


def _insertion_spot(ctx: SkillContext, obj: str, target: str, support: float, grasp_rel: np.ndarray, yaw: float,
                    out: np.ndarray | None = None):
    """(body xy, score) for releasing ``obj`` in roofed region ``target`` held at ``grasp_rel``
    (eef minus body position), or None: the hand (swept up to the sky) must clear the container
    and every other thing, the object its walls; the score is the margin inside the region."""
    from scipy.spatial import cKDTree

    from edpa.experts.grasping import _swept_gripper_hits

    scene = ctx.scene
    centre, half = _region_box(ctx, target)
    own = sample_geom_points(scene, object_geom_ids(scene, obj), spacing=0.01)
    body = scene.body_pos(obj)
    bottom_rel = float(own[:, 2].min() - body[2])
    own_rel = own - body
    lift = support + 0.01 - bottom_rel  # body z when the object is released
    others = obstacle_points(scene, exclude=(obj,))
    near = np.all(np.abs(others[:, :2] - centre[:2]) <= half[:2] + 0.25, axis=1)
    others = others[near]
    walls = others[others[:, 2] > support + 0.004]
    tree = cKDTree(walls) if len(walls) else None
    steps = [np.arange(-h, h + 1e-9, 0.01) for h in half[:2]]
    offsets = np.array(np.meshgrid(*steps, indexing="ij")).reshape(2, -1).T
    margins = np.min(half[:2] - np.abs(offsets), axis=1)
    eef_z = lift + grasp_rel[2]
    # Quick reject on a 1 cm height map (the exact test below is slow): sample the hand's and the
    # fingers' footprints, shrunk by a cell so only surely blocked spots go, each against the
    # height above which a point would be inside them.
    axis, perp = np.array([np.cos(yaw), np.sin(yaw)]), np.array([-np.sin(yaw), np.cos(yaw)])
    hand = [(a * axis + b * perp, eef_z + HAND_BOTTOM_ABOVE_EEF)
            for a in np.linspace(-HAND_HALF_LENGTH + 0.012, HAND_HALF_LENGTH - 0.012, 20)
            for b in np.linspace(-HAND_HALF_WIDTH + 0.012, HAND_HALF_WIDTH - 0.012, 5)]
    fingers = [(sign * (FINGER_INNER + FINGER_OUTER) / 2 * axis, eef_z - FINGERTIP_BELOW_EEF) for sign in (-1.0, 1.0)]
    samples = np.array([xy for xy, _ in hand + fingers])
    limits = np.array([z for _, z in hand + fingers])
    if len(others):
        origin = others[:, :2].min(axis=0)
        cell = np.floor((others[:, :2] - origin) / 0.01).astype(int)
        height = np.full(cell.max(axis=0) + 1, -np.inf)
        np.maximum.at(height, (cell[:, 0], cell[:, 1]), others[:, 2])
        where = (centre[:2] + offsets + grasp_rel[:2])[:, None, :] + samples[None]
        idx = np.floor((where - origin) / 0.01).astype(int)
        valid = np.all((idx >= 0) & (idx < height.shape), axis=2)
        idx = np.clip(idx, 0, np.array(height.shape) - 1)
        tops = np.where(valid, height[idx[..., 0], idx[..., 1]], -np.inf)
        blocked = np.any(tops > limits[None], axis=1)
    else:
        blocked = np.zeros(len(offsets), dtype=bool)
    for k in np.argsort(-margins, kind="stable"):  # deepest inside the region first
        if margins[k] < 0.004:
            break  # on the region's edge: not reliably inside
        if blocked[k]:
            continue
        body_at = np.array([*(centre[:2] + offsets[k]), lift])
        eef = body_at + grasp_rel
        local = others[np.all(np.abs(others[:, :2] - eef[:2]) < 0.14, axis=1)]
        hits, clear = _swept_gripper_hits(local, eef, yaw)
        if hits or clear < 0.005:
            continue
        if tree is not None and tree.query(own_rel + body_at)[0].min() < 0.008:
            continue
        # The way in, too: a door opened less than square leans into it.
        path_ok = True
        for back in (0.04, 0.08, 0.12) if out is not None else ():
            shift = np.append(out * back, 0.018)
            hits, clear = _swept_gripper_hits(others, eef + shift, yaw)
            if hits or clear < 0.005 or (tree is not None and tree.query(own_rel + body_at + shift)[0].min() < 0.008):
                path_ok = False
                break
        if path_ok:
            return centre[:2] + offsets[k], float(margins[k])
    return None


def place_through_opening(ctx: SkillContext, obj: str, target: str, opening, attempt: int = 0):
    """Put ``obj`` into a roofed region (a microwave): the hand cannot go under the roof, so the
    grasp is chosen for a release spot with the hand still outside (a mug by its handle, handle
    toward the opening), and the object goes in sideways at floor height, not down from above."""
    scene = ctx.scene
    out, support = opening

    centre, half = _region_box(ctx, target)
    body = scene.body_pos(obj)
    bottom = float(sample_geom_points(scene, object_geom_ids(scene, obj))[:, 2].min())
    if attempt and abs(bottom - support) < 0.02 and np.all(np.abs(body[:2] - centre[:2]) <= half[:2] + 0.06):
        # Already on the container's floor, just short of the region (a slip at the release):
        # push it the rest of the way instead of picking it out from under the roof.
        yield from push_deeper(ctx, obj, target, out)
        return True

    def choose(plans):
        body = scene.body_pos(obj)
        scored = []
        for plan in plans:
            if plan.collisions:
                continue
            spot = _insertion_spot(ctx, obj, target, support, plan.position - body, plan.yaw, out)
            if spot is not None:
                scored.append((-spot[1], plan))
        scored.sort(key=lambda item: item[0])
        return [plan for _, plan in scored]

    held = yield from pick(ctx, obj, attempt=attempt, choose=choose)
    if not held:
        return False

    def aim(previous=None):
        """(final eef, entry eef, backing distance, hanging) for the object as it hangs in the hand now."""
        grasp_rel = ctx.eef_pos() - scene.body_pos(obj)
        spot = _insertion_spot(ctx, obj, target, support, grasp_rel, ctx.eef_yaw(), out)
        if spot is None:
            logger.debug("step %d no release spot in %s for %s as held", ctx.steps, target, obj)
            if previous is not None:
                return previous  # swung a little off every spot: the first aim beats the centre
            spot = (_region_box(ctx, target)[0][:2], 0.0)
        own = sample_geom_points(scene, object_geom_ids(scene, obj))
        hanging = ctx.eef_pos()[2] - own[:, 2].min()
        final = np.array([*(spot[0] + grasp_rel[:2]), support + 0.008 + hanging])
        # Start outside: back along the opening by the part of the container in front of the
        # spot, plus the object's reach and a margin.
        own_reach = float(np.max((own[:, :2] - scene.body_pos(obj)[:2]) @ -out))
        parent_pts = sample_geom_points(scene, object_geom_ids(scene, scene.site_parent(target)), spacing=0.01)
        # Only the container's own front (its lip), not a door swung open far out to the side.
        centre, half = _region_box(ctx, target)
        parent_pts = parent_pts[np.all(np.abs(parent_pts[:, :2] - centre[:2]) <= half[:2] + 0.03, axis=1)]
        corridor = _points_near_segment(parent_pts, spot[0], spot[0] + 0.4 * out, max(own_reach, 0.03) + 0.01)
        ahead = float(np.max((corridor[:, :2] - spot[0]) @ out)) if len(corridor) else 0.0
        back = max(ahead, 0.0) + max(own_reach, 0.0) + 0.03
        logger.debug("step %d insert %s into %s: spot %s, final %s, out %s, back %.3f", ctx.steps, obj, target,
                     np.round(spot[0], 3), np.round(final, 3), np.round(out, 2), back)
        return final, final + np.append(out * back, 0.018), back, hanging

    final, entry, back, hanging = aim()
    yield from _rise_if_low(ctx, entry, exclude=(obj,), hanging=hanging)
    yield from ctx.move(entry, pos_tol=0.008, max_steps=90, speed=0.7)
    # A pinched handle lets the object swing and turn on the way: let it settle, then re-aim.
    yield from ctx.idle(6)
    final, _, back, _ = aim(previous=(final, entry, back, hanging))
    final = ctx.jitter(final, 0.02)
    yield from ctx.move(final + [0.0, 0.0, 0.018], pos_tol=0.006, max_steps=70, speed=0.35)
    yield from ctx.move(final, pos_tol=0.005, max_steps=25, speed=0.4)
    logger.debug("step %d release %s at %s", ctx.steps, obj, np.round(scene.body_pos(obj), 3))
    yield from ctx.open_gripper(steps=6)
    leave = ctx.eef_pos() + np.append(out * back, 0.0)
    yield from ctx.move(leave, gripper=GRIPPER_OPEN, pos_tol=0.015, max_steps=40, speed=0.6)
    if not scene.predicate_holds(["in", obj, target]):
        yield from push_deeper(ctx, obj, target, out)  # only when needed: pushing can tip it
    yield from ctx.move(ctx.eef_pos() + [0.0, 0.0, 0.08], pos_tol=0.02, max_steps=20, speed=0.6)
    return True


PUSH_DEPTH = 0.035  # how far inside the region's open side a pushed object's body should end


def push_deeper(ctx: SkillContext, obj: str, target: str, out: np.ndarray):
    """Push ``obj`` further into a roofed region, against ``out``, with the fingertips of a
    horizontal, closed gripper (a vertical hand cannot go under the roof; a horizontal one fits).

    Released with the hand outside, the body sits only ~1 cm inside the region's open side (a
    mug held by its handle), where a small slip leaves it outside or tilted on the floor's edge.
    """
    from edpa.experts.articulation import frame_from_axes  # articulation imports this module

    scene = ctx.scene
    centre, half = _region_box(ctx, target)
    body = scene.body_pos(obj)
    depth = float(np.abs(out) @ half[:2] - (body[:2] - centre[:2]) @ out)  # inside the open side
    push = min(PUSH_DEPTH - depth, 0.05)
    if push < 0.005:
        return
    own = sample_geom_points(scene, object_geom_ids(scene, obj))
    near_end = float(np.max((own[:, :2] - body[:2]) @ out))  # the object's face toward the opening
    contact = np.array([*(body[:2] + out * near_end), own[:, 2].min() + 0.5 * (own[:, 2].max() - own[:, 2].min())])
    inward = np.append(-out, 0.0)
    frame = frame_from_axes(np.array([-out[1], out[0], 0.0]), inward)
    start = contact - inward * (FINGERTIP_BELOW_EEF + 0.02)
    end = contact + inward * (push - FINGERTIP_BELOW_EEF)
    logger.debug("step %d push %s in by %.3f (depth %.3f) from %s", ctx.steps, obj, push, depth, np.round(start, 3))
    yield from ctx.close_gripper(min_steps=2, max_steps=4)
    yield from ctx.move(start - inward * 0.05, orientation=frame, pos_tol=0.012, yaw_tol=0.1, max_steps=50)
    yield from ctx.move(start, orientation=frame, pos_tol=0.006, yaw_tol=0.06, max_steps=30, speed=0.5)
    yield from ctx.move(end, orientation=frame, pos_tol=0.005, yaw_tol=0.08, max_steps=40, speed=0.3, stall_steps=6)
    logger.debug("step %d pushed %s to %s", ctx.steps, obj, np.round(scene.body_pos(obj), 3))
    yield from ctx.move(start - inward * 0.05, orientation=frame, pos_tol=0.015, max_steps=30)
    here = ctx.eef_pos() + [0.0, 0.0, 0.04]
    yield from ctx.move(here, orientation=down_orientation(float(np.arctan2(out[1], out[0])) + np.pi / 2),
                        gripper=GRIPPER_OPEN, pos_tol=0.02, yaw_tol=0.15, max_steps=25)


def pick_and_place(ctx: SkillContext, obj: str, target: str, inside: bool, attempt: int = 0,
                   pending: tuple[str, ...] = ()):
    """Pick ``obj`` and put it on / in ``target``. Returns False when the grasp failed.

    ``pending``: objects that later subgoals put on the same ``target`` (room is left for them).
    """
    opening = covered_opening(ctx, obj, target) if inside and ctx.scene.is_site(target) else None
    if opening is not None:
        return (yield from place_through_opening(ctx, obj, target, opening, attempt))
    held = yield from pick(ctx, obj, attempt=attempt)
    if not held:
        return False
    target_xy, release_z, ignore = placement_target(ctx, target, inside)
    if not inside and ctx.scene.is_site(target):
        target_xy = free_spot(ctx, obj, target, pending)
    yield from carry_and_release(ctx, obj, target_xy, release_z, exclude_from_path=())
    return True
