"""Same-machine A/B: expert demos from seeded new placements with the compiled-model cache on and off."""
import numpy as np
from edpa.data.collection import EnvSpec, ExpertJob, run_expert_job
import edpa.data.collection as collection
from edpa.envs import RenderSettings
from edpa.envs.libero_env import _COMPILED_MODELS


def episodes(capacity):
    _COMPILED_MODELS.capacity = capacity
    _COMPILED_MODELS.clear()
    if collection._worker_env is not None:
        collection._worker_env[1].close()
        collection._worker_env = None
    out = []
    for suite, task in (("spatial", 4), ("goal", 1)):
        spec = EnvSpec(suite, task, 64, ("agentview", "wrist"), RenderSettings())
        for seed in (11, 12):
            out.append(run_expert_job(ExpertJob(spec, (0, task, seed), 0.05, placement_seed=seed)))
    return out


on = episodes(4)
print("cache on: hits", _COMPILED_MODELS.hits, "misses", _COMPILED_MODELS.misses, flush=True)
off = episodes(0)
for a, b in zip(on, off):
    same = a.success == b.success and a.steps == b.steps
    if a.episode is not None and b.episode is not None:
        for name in ("actions", "ee_states", "gripper_states", "joint_states", "states"):
            same &= np.array_equal(getattr(a.episode, name), getattr(b.episode, name))
        for camera in a.episode.frames:
            same &= np.array_equal(a.episode.frames[camera], b.episode.frames[camera])
    print(f"success {a.success} steps {a.steps} / {b.steps}: identical {same}", flush=True)
