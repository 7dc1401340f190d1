import time, sys, torch
sys.path.insert(0, "benchmarks")
from train_throughput import synthetic_batch, synthetic_policy
torch.set_num_threads(2)
family = sys.argv[1]
for mode in ["eager", "compiled"]:
    torch.manual_seed(0)
    policy = synthetic_policy(family, 64)
    opt = torch.optim.AdamW(policy.parameters(), lr=1e-4)
    batch = synthetic_batch(policy, 32, 64, torch.Generator().manual_seed(0))
    policy.train()
    fn = policy.loss if mode == "eager" else torch.compile(policy.loss)
    t0 = time.perf_counter()
    steps, warm = 10, 3
    for s in range(warm + steps):
        if s == warm: t = time.perf_counter(); print("warm", t - t0, flush=True)
        loss = fn(batch, augment=True)
        opt.zero_grad(); loss.backward(); opt.step()
    print(family, mode, f"{32*steps/(time.perf_counter()-t):.1f} samples/s loss {loss.item():.3f}", flush=True)
