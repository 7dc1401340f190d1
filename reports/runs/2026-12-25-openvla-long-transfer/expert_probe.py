"""Spatial task 0, attempt 0: states / actions / frames under this process's settings vs a saved reference run."""
import os, sys
import numpy as np
from edpa.config import load_params
from edpa.data.collection import EnvSpec, ExpertJob, run_expert_job
p = load_params("params.yaml"); c = p.collect
job = ExpertJob(EnvSpec("spatial", 0, p.env.render_size, ("agentview", "wrist"), p.env.render), (c.seed, 0, 0, 1),
                c.noise_scale, placement_seed=1_000_000 * (c.seed + 1) + 0, joint_noise=c.joint_noise)
ep = run_expert_job(job).episode
ref = "/tmp/s52/ref.npz"
if sys.argv[1:] == ["save"]:
    np.savez(ref, states=ep.states, actions=ep.actions, agentview=ep.frames["agentview"], wrist=ep.frames["wrist"])
    print("saved", len(ep.states)); sys.exit()
r = np.load(ref)
same = lambda a, b: a.shape == b.shape and np.array_equal(a, b)
diff = lambda a, b: int(np.abs(a.astype(int) - b.astype(int)).max()) if a.shape == b.shape else "shape"
print("states", same(ep.states, r["states"]), "actions", same(ep.actions, r["actions"]),
      "agentview", same(ep.frames["agentview"], r["agentview"]), diff(ep.frames["agentview"], r["agentview"]),
      "wrist", same(ep.frames["wrist"], r["wrist"]), diff(ep.frames["wrist"], r["wrist"]))
