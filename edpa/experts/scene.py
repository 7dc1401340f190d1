"""Privileged read-only queries on a LIBERO simulator: poses, real extents, joints, grasps.

Everything here reads ``env.env.sim`` directly (the expert is a demonstrator, not a policy). Object
extents come from the collision geoms (boxes in LIBERO's models), because the registry sizes are generic defaults (a black
bowl's registry radius is 0.025 m, its real rim ~0.047 m).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

_MJ_GEOM_PLANE = int(mujoco.mjtGeom.mjGEOM_PLANE)
_MJ_GEOM_SPHERE = int(mujoco.mjtGeom.mjGEOM_SPHERE)
_MJ_GEOM_CAPSULE = int(mujoco.mjtGeom.mjGEOM_CAPSULE)
_MJ_GEOM_CYLINDER = int(mujoco.mjtGeom.mjGEOM_CYLINDER)
_MJ_GEOM_MESH = int(mujoco.mjtGeom.mjGEOM_MESH)


@dataclass(frozen=True)
class Extent:
    """Axis-aligned world bounds of a set of collision geoms, plus their points."""

    lower: np.ndarray  # (3,)
    upper: np.ndarray  # (3,)
    points: np.ndarray  # (N, 3) world points (mesh vertices / primitive corners)

    @property
    def center(self) -> np.ndarray:
        return (self.lower + self.upper) / 2.0

    @property
    def size(self) -> np.ndarray:
        return self.upper - self.lower


class Scene:
    """Thin accessor around the robosuite env inside a LIBERO ``ControlEnv``.

    ``env`` may be the LIBERO wrapper (``ControlEnv``/``OffScreenRenderEnv``) or the inner
    robosuite problem env; both are accepted so tests can pass either.
    """

    def __init__(self, env):
        self.wrapper = env
        self.env = env.env if hasattr(env, "env") and hasattr(env.env, "sim") else env
        if not hasattr(self.env, "sim"):
            raise TypeError(f"expected a LIBERO env with .env.sim, got {type(env).__name__}")
        self._geom_ids_cache: dict[tuple, np.ndarray] = {}

    # ---- basic handles -------------------------------------------------------------------
    @property
    def sim(self):
        return self.env.sim

    @property
    def model(self):
        return self.env.sim.model

    @property
    def data(self):
        return self.env.sim.data

    @property
    def goal_state(self) -> list:
        return self.env.parsed_problem["goal_state"]

    def is_site(self, name: str) -> bool:
        return name in self.env.object_sites_dict

    def is_fixture(self, name: str) -> bool:
        return name in self.env.fixtures_dict

    def is_object(self, name: str) -> bool:
        return name in self.env.objects_dict

    def get_object(self, name: str):
        found = self.env.get_object(name)
        if found is None:
            raise KeyError(f"no object, fixture or region named {name!r} in this task")
        return found

    def site_parent(self, site_name: str) -> str | None:
        return self.env.object_sites_dict[site_name].parent_name

    # ---- poses ---------------------------------------------------------------------------
    def body_pos(self, name: str) -> np.ndarray:
        return np.array(self.data.body_xpos[self.env.obj_body_id[name]])

    def body_quat_wxyz(self, name: str) -> np.ndarray:
        return np.array(self.data.body_xquat[self.env.obj_body_id[name]])

    def body_mat(self, name: str) -> np.ndarray:
        return np.array(self.data.body_xmat[self.env.obj_body_id[name]]).reshape(3, 3)

    def site_pos(self, name: str) -> np.ndarray:
        return np.array(self.data.get_site_xpos(name))

    def site_mat(self, name: str) -> np.ndarray:
        return np.array(self.data.get_site_xmat(name)).reshape(3, 3)

    def eef_pos(self) -> np.ndarray:
        return np.array(self.data.site_xpos[self.env.robots[0].eef_site_id])

    def eef_mat(self) -> np.ndarray:
        return np.array(self.data.site_xmat[self.env.robots[0].eef_site_id]).reshape(3, 3)

    def gripper_opening(self) -> float:
        """Distance between the two finger joints (m): ~0.078 open, ~0 closed on nothing."""
        gripper = self.env.robots[0].gripper
        qpos = [self.data.qpos[self.model.get_joint_qpos_addr(j)] for j in gripper.joints]
        return float(abs(qpos[0] - qpos[1]))

    # ---- geometry --------------------------------------------------------------------------
    def _geom_ids(self, geom_names) -> np.ndarray:
        key = tuple(geom_names)
        if key not in self._geom_ids_cache:
            self._geom_ids_cache[key] = np.array(
                [self.model.geom_name2id(g) for g in geom_names], dtype=int
            )
        return self._geom_ids_cache[key]

    def geom_points(self, geom_ids) -> np.ndarray:
        """World points covering the given geoms (mesh vertices, primitive box corners)."""
        model, data = self.model, self.data
        chunks = []
        for gid in geom_ids:
            pos = data.geom_xpos[gid]
            mat = data.geom_xmat[gid].reshape(3, 3)
            gtype = model.geom_type[gid]
            if gtype == _MJ_GEOM_MESH:
                mesh_id = model.geom_dataid[gid]
                start = model.mesh_vertadr[mesh_id]
                local = model.mesh_vert[start : start + model.mesh_vertnum[mesh_id]]
            else:
                size = model.geom_size[gid]
                if gtype in (_MJ_GEOM_CYLINDER, _MJ_GEOM_CAPSULE):
                    half = np.array([size[0], size[0], size[1]])
                elif gtype == _MJ_GEOM_SPHERE:
                    half = np.full(3, size[0])
                elif gtype == _MJ_GEOM_PLANE:
                    continue  # infinite; never part of a movable object
                else:
                    half = np.array(size[:3])
                corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T
                local = corners * half
            chunks.append(pos + local @ mat.T)
        if not chunks:
            raise ValueError("no measurable collision geoms")
        return np.concatenate(chunks, axis=0)

    def object_extent(self, name: str) -> Extent:
        """World bounds of an object's (or fixture's) collision geoms."""
        geoms = self.get_object(name).contact_geoms
        points = self.geom_points(self._geom_ids(geoms))
        return Extent(points.min(axis=0), points.max(axis=0), points)

    def body_subtree_geom_ids(self, body_name: str, collision_only: bool = True) -> np.ndarray:
        """Collision geoms of a body and all its descendants (e.g. a drawer with its handle)."""
        model = self.model
        root = model.body_name2id(body_name)
        bodies = {root}
        for b in range(model.nbody):  # parents always precede children in MuJoCo
            if model.body_parentid[b] in bodies and b != 0:
                bodies.add(b)
        ids = [
            g
            for g in range(model.ngeom)
            if model.geom_bodyid[g] in bodies
            and (not collision_only or (model.geom_contype[g] or model.geom_conaffinity[g]))
        ]
        return np.array(ids, dtype=int)

    # ---- joints ------------------------------------------------------------------------------
    def joint_qpos(self, joint_name: str) -> float:
        return float(self.data.qpos[self.model.get_joint_qpos_addr(joint_name)])

    def joint_body(self, joint_name: str) -> str:
        return self.model.body_id2name(self.model.jnt_bodyid[self.model.joint_name2id(joint_name)])

    def joint_axis_world(self, joint_name: str) -> np.ndarray:
        jid = self.model.joint_name2id(joint_name)
        return np.array(self.data.xaxis[jid])

    def joint_anchor_world(self, joint_name: str) -> np.ndarray:
        jid = self.model.joint_name2id(joint_name)
        return np.array(self.data.xanchor[jid])

    # ---- contacts / predicates ------------------------------------------------------------
    def is_grasping(self, name: str) -> bool:
        """Each finger (pad or finger body) touches the object. Not robosuite's pads-only test: a rim
        pinched deep between the fingers touches one finger's body only, though lifted firmly."""
        gripper = self.env.robots[0].gripper
        groups = [gripper.important_geoms["left_finger"], gripper.important_geoms["right_finger"]]
        return bool(self.env._check_grasp(groups, self.get_object(name).contact_geoms))

    def touches_gripper(self, name: str) -> bool:
        gripper = self.env.robots[0].gripper
        return bool(self.env.check_contact(gripper, self.get_object(name).contact_geoms))

    def predicate_holds(self, state: list) -> bool:
        """LIBERO's own evaluation of one BDDL goal predicate."""
        return bool(self.env._eval_predicate(state))

    def all_goals_hold(self) -> bool:
        return bool(self.env._check_success())
