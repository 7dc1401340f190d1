"""A few seeded training steps of each family on a synthetic batch: hash of the weights and the time per step."""
import hashlib, sys, time
sys.path.insert(0, "benchmarks")
import numpy as np, torch
from train_throughput import synthetic_batch
from edpa.models import make_model
from edpa.models.normalization import ActionStats
torch.set_num_threads(2)
out = []
for family in ("openvla", "openvla_oft", "pi0"):
    torch.manual_seed(0)
    policy = make_model(family, {"image_size": 64})
    rng = np.random.default_rng(0)
    policy.set_action_stats(ActionStats.from_array(rng.uniform(-1, 1, (512, 7)).astype(np.float32)),
                            ActionStats.from_array(rng.normal(size=(512, 8)).astype(np.float32), raw_dims=()))
    opt = torch.optim.AdamW(policy.parameters(), lr=1e-4)
    batch = synthetic_batch(policy, 32, 64, torch.Generator().manual_seed(0))
    policy.train()
    t0 = time.perf_counter()
    for step in range(4):
        torch.manual_seed(step)
        loss = policy.loss(batch, augment=True); opt.zero_grad(); loss.backward(); opt.step()
    dt = (time.perf_counter() - t0) / 4
    h = hashlib.md5(b"".join(p.detach().numpy().tobytes() for p in policy.parameters())).hexdigest()[:12]
    out.append(f"{family} {h} loss {loss.item():.6f} {dt*1000:.0f} ms/step")
print(" | ".join(out))
