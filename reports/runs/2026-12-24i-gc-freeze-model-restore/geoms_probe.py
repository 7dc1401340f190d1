import numpy as np, collections, mujoco
from edpa.envs.libero_env import LiberoEnv
env = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview",))
env.reset(init_state_index=0)
m = env.raw.env.sim.model._model
faces = collections.Counter(); count = collections.Counter()
for g in range(m.ngeom):
    grp = int(m.geom_group[g]); alpha = float(m.geom_rgba[g][3]); mat = m.geom_matid[g]
    if mat >= 0 and alpha == 1: alpha = float(m.mat_rgba[mat][3])  # geom rgba default (0.5,0.5,0.5,1) defers to material
    mesh = m.geom_dataid[g] if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH else -1
    f = int(m.mesh_facenum[mesh]) if mesh >= 0 else 0
    key = (grp, "alpha0" if alpha == 0 else "visible")
    faces[key] += f; count[key] += 1
print("total faces", m.nmeshface)
for k in sorted(faces): print(k, "geoms", count[k], "mesh faces", faces[k])
ctx = env.raw.env.sim._render_context_offscreen
print("vopt geomgroup", list(ctx.vopt.geomgroup))
