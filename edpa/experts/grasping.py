"""Top-down grasp planning from collision geometry.

Two grasp kinds, both with the fingers pointing down:

- ``across``: the fingers close across the object's narrowest horizontal width (cans, boxes,
  bottles, books) at a height below its top;
- ``rim``: for objects wider than the open gripper (bowls, mugs, ramekins) the fingers pinch the
  wall, one finger inside, one outside, the finger axis radial.

Candidates are scored against a crude model of the open gripper swept straight down from above
(two finger columns and the hand): points of any geom (other objects, fixtures, and the object
itself) inside those volumes count as collisions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edpa.experts.goals import ExpertGaveUp
from edpa.experts.scene import Scene

# Panda gripper, relative to the eef site (the pads' centre), finger axis = local x.
FINGER_INNER = 0.037  # eef site to the inner face of an open finger's pad (opening ~0.078 m)
FINGER_OUTER = 0.053  # ... to the finger's outer face
FINGER_HALF_WIDTH = 0.012  # across the finger axis
FINGERTIP_BELOW_EEF = 0.011
HAND_BOTTOM_ABOVE_EEF = 0.047
HAND_HALF_LENGTH = 0.105  # along the finger axis
HAND_HALF_WIDTH = 0.035
MAX_ACROSS_WIDTH = 0.068  # leaves ~5 mm each side inside the ~0.078 m opening


@dataclass(frozen=True)
class GraspPlan:
    position: np.ndarray  # eef site target at the grasp
    yaw: float  # finger-axis yaw
    kind: str  # "across" or "rim"
    collisions: int  # obstacle points inside the swept gripper
    clearance: float  # smallest distance (m) of an obstacle point to the swept fingers


def sample_geom_points(scene: Scene, geom_ids, spacing: float = 0.01, max_per_axis: int = 40) -> np.ndarray:
    """Points filling each collision geom's box at ~``spacing`` (LIBERO objects are all boxes;
    spheres, capsules and cylinders use their bounding box, meshes their vertices)."""
    model, data = scene.model, scene.data
    chunks = []
    for gid in geom_ids:
        gtype = model.geom_type[gid]
        if gtype == 0:  # plane (floor): handled as the support height instead
            continue
        if gtype == 7:  # mesh: its vertices
            chunks.append(scene.geom_points([gid]))
            continue
        half = model.geom_size[gid][:3].copy()
        if gtype in (2, 3, 5):  # sphere, capsule, cylinder
            half = np.array([half[0], half[0], half[0] if gtype == 2 else half[1]])
        counts = np.clip(np.ceil(2 * half / spacing).astype(int) + 1, 2, max_per_axis)
        axes = [np.linspace(-h, h, n) for h, n in zip(half, counts)]
        local = np.array(np.meshgrid(*axes, indexing="ij")).reshape(3, -1).T
        mat = data.geom_xmat[gid].reshape(3, 3)
        chunks.append(data.geom_xpos[gid] + local @ mat.T)
    return np.concatenate(chunks, axis=0) if chunks else np.zeros((0, 3))


def object_geom_ids(scene: Scene, name: str) -> np.ndarray:
    return scene._geom_ids(scene.get_object(name).contact_geoms)


def obstacle_points(scene: Scene, exclude: tuple[str, ...] = ()) -> np.ndarray:
    """Points of every object and fixture except ``exclude`` (the robot is never included)."""
    chunks = []
    for name in list(scene.env.objects_dict) + list(scene.env.fixtures_dict):
        if name in exclude:
            continue
        ids = object_geom_ids(scene, name)
        if len(ids):
            chunks.append(sample_geom_points(scene, ids))
    return np.concatenate(chunks, axis=0) if chunks else np.zeros((0, 3))


def _swept_gripper_hits(points: np.ndarray, position: np.ndarray, yaw: float) -> tuple[int, float]:
    """(points inside, min distance to) the open gripper swept down from above to ``position``."""
    if len(points) == 0:
        return 0, 1.0
    axis = np.array([np.cos(yaw), np.sin(yaw)])
    perp = np.array([-axis[1], axis[0]])
    rel = points[:, :2] - position[:2]
    along = rel @ axis
    across = rel @ perp
    height = points[:, 2] - position[2]
    finger_centre = (FINGER_INNER + FINGER_OUTER) / 2
    finger_half_thickness = (FINGER_OUTER - FINGER_INNER) / 2
    collisions = 0
    clearance = np.inf
    for side in (-1.0, 1.0):
        d_along = np.abs(along - side * finger_centre) - finger_half_thickness
        d_across = np.abs(across) - FINGER_HALF_WIDTH
        below = -FINGERTIP_BELOW_EEF - height  # > 0 when the point is under the fingertip
        inside = (d_along < 0) & (d_across < 0) & (below < 0)
        collisions += int(inside.sum())
        outside = np.sqrt(np.maximum(d_along, 0) ** 2 + np.maximum(d_across, 0) ** 2 + np.maximum(below, 0) ** 2)
        clearance = min(clearance, float(outside.min()))
    hand = (
        (np.abs(along) < HAND_HALF_LENGTH)
        & (np.abs(across) < HAND_HALF_WIDTH)
        & (height > HAND_BOTTOM_ABOVE_EEF)
    )
    collisions += int(hand.sum())
    return collisions, clearance


def _min_width_direction(points_xy: np.ndarray, n_angles: int = 90) -> tuple[float, float, np.ndarray]:
    """(yaw, width, centre) of the narrowest horizontal projection of a point set."""
    best = (0.0, np.inf, points_xy.mean(axis=0))
    for yaw in np.linspace(0.0, np.pi, n_angles, endpoint=False):
        axis = np.array([np.cos(yaw), np.sin(yaw)])
        proj = points_xy @ axis
        width = proj.max() - proj.min()
        if width < best[1]:
            perp = np.array([-axis[1], axis[0]])
            perp_proj = points_xy @ perp
            centre = axis * (proj.max() + proj.min()) / 2 + perp * (perp_proj.max() + perp_proj.min()) / 2
            best = (float(yaw), float(width), centre)
    return best


OFF_CENTRE_STEP = 0.01  # m between off-centre across grasps along the object's long side
OFF_CENTRE_KEEP = 0.02  # fingers' centre kept this far inside the long side's ends
OFF_CENTRE_PENALTY = 0.5  # score units (one is a collision point): only wins when it removes collisions


def along_offsets(points_xy: np.ndarray, centre: np.ndarray, yaw: float) -> list[float]:
    """Offsets (m, nonzero, nearest first) of across grasps at ``yaw`` from ``centre`` along the
    long side (perpendicular to the finger axis) that keep the fingers on the object."""
    along = np.array([-np.sin(yaw), np.cos(yaw)])
    proj = (points_xy - centre) @ along
    low, high = float(proj.min()) + OFF_CENTRE_KEEP, float(proj.max()) - OFF_CENTRE_KEEP
    steps = np.arange(OFF_CENTRE_STEP, max(abs(low), abs(high)) + 1e-9, OFF_CENTRE_STEP)
    offsets = [s for step in steps for s in (step, -step) if low - 1e-9 <= s <= high + 1e-9]
    return offsets


# Edge pinch of a flat object (a plate). Its brim rises ~19 deg from the floor's edge to a 5 mm
# high end face 1.3-1.8 cm above the table: the outer finger comes down just outside the edge, the
# inner one on the floor (a finger over the brim would land on it); closing, the outer pad presses
# the end face (its friction then holds the load up) and the inner finger wedges against the brim's
# foot. Measured on libero_goal task 5: the 11.5 g plate lifts, hanging from the pinch.
FLAT_MAX_HEIGHT = 0.025  # objects this low (and too wide for an across grasp) get edge pinches
EDGE_GAP = 0.006  # outer pad's inner face this far outside the object's edge when open
# Eef above the object's bottom: the finger meshes reach ~9.5 mm below the eef, the pads ~4.5 mm,
# so the fingertips pass ~6 mm above the support (over a plate's 4.4 mm floor) and the outer pad's
# lower edge is below the plate's end face (~1.3 cm up).
EDGE_EEF_ABOVE_BOTTOM = 0.0155
# The inner finger comes down onto the plate's floor (its top ~8 mm up, a little above the modelled
# fingertips): own points this far above the fingertips are the floor it rests on, not a collision.
EDGE_FLOOR_ALLOWANCE = 0.006


def edge_grasp_xy(points_xy: np.ndarray, centre_xy: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Eef xy for an edge pinch on the side ``direction`` (unit, outward) of a flat object: the open
    outer finger's pad face ``EDGE_GAP`` beyond the object's farthest point that way, the finger
    axis along ``direction`` (so the inner finger lands ~``2 * FINGER_INNER`` further in)."""
    reach = float(np.max((points_xy - centre_xy) @ direction))
    return centre_xy + direction * (reach + EDGE_GAP - FINGER_INNER)


COMFORTABLE_REACH = 0.72  # m from the robot base (horizontal); beyond it grasps are penalised ...
REACH_PENALTY_PER_M = 4.0  # ... by this much per metre (a score unit is one collision)


def plan_grasps(
    scene: Scene,
    name: str,
    current_yaw: float,
    robot_base_xy: np.ndarray,
    support_z: float | None = None,
    parts: bool = False,
) -> list[GraspPlan]:
    """Grasp candidates for object ``name``, best first (fewest collisions, then preferences).

    ``parts``: also offer pinches of single narrow parts (a mug's handle) next to the whole-object
    grasps, for a caller that needs the hand away from the object's body (into a microwave).
    """
    own = sample_geom_points(scene, object_geom_ids(scene, name), spacing=0.006)
    others = obstacle_points(scene, exclude=(name,))
    bottom, top = own[:, 2].min(), own[:, 2].max()
    floor = bottom if support_z is None else support_z
    centre_xy = (own[:, :2].min(axis=0) + own[:, :2].max(axis=0)) / 2
    candidates: list[tuple[float, GraspPlan]] = []

    def consider(position, yaw, kind, preference, own_below=0.0):
        """``own_below``: the object's own points up to this far above the fingertips do not count (the
        floor an edge pinch's inner finger rests on)."""
        position = np.array(position, dtype=float)
        if position[2] - FINGERTIP_BELOW_EEF < floor + 0.001:
            position[2] = floor + FINGERTIP_BELOW_EEF + 0.001
        hits_other, clear_other = _swept_gripper_hits(others, position, yaw)
        # The object itself must not be under a finger either (that would be a missed approach).
        hits_own, clear_own = _swept_gripper_hits(own, position + [0.0, 0.0, own_below], yaw)
        collisions = hits_other + hits_own
        # An edge pinch's fingers are next to the object by design: only the gap to others counts.
        clearance = clear_other if own_below else min(clear_other, clear_own)
        plan = GraspPlan(position, float(yaw), kind, collisions, clearance)
        # Near the edge of the workspace the arm stalls centimetres short of the grasp (libero_spatial
        # task 6: the far rim of a bowl 0.8 m out, closed 3 cm too high): prefer what it reaches.
        reach = float(np.linalg.norm(position[:2] - robot_base_xy))
        preference += REACH_PENALTY_PER_M * max(reach - COMFORTABLE_REACH, 0.0)
        # Lower score is better: collisions dominate, then clearance (capped), then preferences.
        score = collisions * 1.0 - min(clearance, 0.03) * 10.0 + preference
        candidates.append((score, plan))

    # Across grasps at a few heights, sliced through the object's own cross-section there; only
    # for objects narrow enough as a whole (a tilted bowl's top slice looks narrow, but is not).
    _, full_width, _ = _min_width_direction(own[:, :2], n_angles=36)
    depths = (0.04, 0.03, 0.02, 0.012) if full_width <= MAX_ACROSS_WIDTH + 0.006 else ()
    for depth in depths:
        pad_z = max(top - depth, bottom + 0.011)
        slab = own[own[:, 2] >= pad_z - 0.008]
        yaw, width, centre = _min_width_direction(slab[:, :2])
        if width <= MAX_ACROSS_WIDTH:
            turn = abs(((yaw - current_yaw) + np.pi / 2) % np.pi - np.pi / 2)
            # Prefer grasping low enough to hold firmly, and little wrist rotation.
            preference = 0.05 * turn + 2.0 * abs(depth - 0.03)
            consider([centre[0], centre[1], pad_z], yaw, "across", preference)
            for offset in along_offsets(slab[:, :2], centre, yaw):
                # Off-centre along the object's long side, only when that hits less than the centred
                # hand (the penalty outweighs any clearance gain): a cream cheese box beside a tall
                # milk carton (libero_10 task 1), grasped centred, has the hand's end in the carton.
                along = np.array([-np.sin(yaw), np.cos(yaw)]) * offset
                consider([centre[0] + along[0], centre[1] + along[1], pad_z], yaw, "across",
                         preference + OFF_CENTRE_PENALTY + 5.0 * abs(offset))

    # Rim pinches around the wall of wide (hollow) objects, found in the object's own frame so a
    # bowl that rests tilted (half on a ramekin) still gets its real, tilted rim.
    body_pos, body_mat = scene.body_pos(name), scene.body_mat(name)
    local = (own - body_pos) @ body_mat  # world -> body frame (z up for LIBERO's models)
    local_top = local[:, 2].max()
    local_height = local_top - local[:, 2].min()
    ring = local[local[:, 2] >= local_top - 0.012]
    local_centre = (local[:, :2].min(axis=0) + local[:, :2].max(axis=0)) / 2
    radii = np.linalg.norm(ring[:, :2] - local_centre, axis=1)
    rim_radius = float(np.percentile(radii, 90)) if len(radii) else 0.0
    if local_height > 0.025 and rim_radius > 0.03 and not depths:
        toward_robot = robot_base_xy - centre_xy
        toward_robot /= max(np.linalg.norm(toward_robot), 1e-6)
        for angle in np.linspace(-np.pi, np.pi, 24, endpoint=False):
            u = np.array([np.cos(angle), np.sin(angle)])
            # Pinch just inside the outer rim so the wall sits between the pads.
            grasp_local = np.array([*(local_centre + u * (rim_radius - 0.006)), local_top - 0.022])
            grasp_world = body_pos + body_mat @ grasp_local
            radial = grasp_world[:2] - (body_pos + body_mat @ np.array([*local_centre, local_top]))[:2]
            yaw = float(np.arctan2(radial[1], radial[0]))
            # Prefer the near side (shorter reach, hand not over the object) and high rim points.
            preference = 0.2 + 0.1 * (1.0 - float(u @ toward_robot)) - 5.0 * (grasp_world[2] - top)
            consider(grasp_world, yaw, "rim", preference)

    if not depths and local_height <= FLAT_MAX_HEIGHT:
        # A flat object too wide for an across grasp and too low for a rim pinch (a plate: a 2 mm
        # floor and a ring of slanted brim boxes 1.9 cm high): pinch its edge, see `edge_grasp_xy`.
        toward_robot = robot_base_xy - centre_xy
        toward_robot /= max(np.linalg.norm(toward_robot), 1e-6)
        for angle in np.linspace(-np.pi, np.pi, 24, endpoint=False):
            u = np.array([np.cos(angle), np.sin(angle)])
            xy = edge_grasp_xy(own[:, :2], centre_xy, u)
            # Prefer the near side (shorter reach); collisions (a neighbour beside the edge) decide first.
            consider([xy[0], xy[1], bottom + EDGE_EEF_ABOVE_BOTTOM], angle, "edge",
                     0.2 + 0.1 * (1.0 - float(u @ toward_robot)), own_below=EDGE_FLOOR_ALLOWANCE)

    if not candidates or parts:
        # Nothing fits the whole object (a moka pot: body wider than the open gripper, no rim):
        # pinch one narrow part of it instead, such as a handle, if the fingers clear the rest.
        whole = candidates
        candidates = []
        for gid in object_geom_ids(scene, name):
            part = scene.geom_points([gid])
            if part[:, 2].max() - part[:, 2].min() < 0.02:
                continue
            yaw, width, centre = _min_width_direction(part[:, :2])
            if width > MAX_ACROSS_WIDTH:
                continue
            pad_z = max(part[:, 2].max() - 0.015, part[:, 2].min() + 0.011)
            turn = abs(((yaw - current_yaw) + np.pi / 2) % np.pi - np.pi / 2)
            consider([centre[0], centre[1], pad_z], yaw, "part", 0.5 + 0.05 * turn)
            if parts:
                # Also across the part's other side: the fingers then straddle a mug's handle bar
                # side by side instead of one of them landing between the bar and the mug.
                other = yaw + np.pi / 2
                proj = part[:, :2] @ np.array([np.cos(other), np.sin(other)])
                if proj.max() - proj.min() <= MAX_ACROSS_WIDTH:
                    consider([centre[0], centre[1], pad_z], other, "part", 0.7 + 0.05 * (np.pi / 2 - turn))
        candidates = whole + [c for c in candidates if c[1].collisions == 0]
    if not candidates:
        # An ExpertGaveUp, so the episode ends with a reason instead of crashing a batch.
        raise ExpertGaveUp(f"no grasp candidate for {name!r} (too wide for an across grasp, too flat for a rim pinch)")
    candidates.sort(key=lambda item: item[0])
    return [plan for _, plan in candidates]
