import time, sys, torch
sys.path.insert(0, "benchmarks")
from train_throughput import synthetic_batch, synthetic_policy
torch.set_num_threads(2)
for family in ["openvla", "openvla_oft", "pi0"]:
    for mode in ["fp32", "bf16", "fp32", "bf16"]:
        torch.manual_seed(0)
        policy = synthetic_policy(family, 64)
        opt = torch.optim.AdamW(policy.parameters(), lr=1e-4)
        batch = synthetic_batch(policy, 32, 64, torch.Generator().manual_seed(0))
        policy.train()
        steps, warm = 8, 2
        for s in range(warm + steps):
            if s == warm: t = time.perf_counter()
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=(mode == "bf16")):
                loss = policy.loss(batch, augment=True)
            opt.zero_grad(); loss.backward(); opt.step()
        print(family, mode, f"{32*steps/(time.perf_counter()-t):.1f} samples/s loss {loss.item():.3f}", flush=True)
