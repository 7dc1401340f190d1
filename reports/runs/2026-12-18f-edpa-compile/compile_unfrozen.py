"""EDPA at 64 px, batch 16, 1 thread: eager embed_images vs torch.compile of it, interleaved rounds (see README)."""
import time, torch, sys
sys.path.insert(0, "benchmarks")  # run from the repository root
from attack_throughput import build_victim, frame_pool
torch.set_num_threads(1)
fam = sys.argv[1]
model = build_victim(fam, {"image_size": 64}, torch.device("cpu"))
pool = frame_pool(model, 64, 0)
def run(embed, n=30):
    from edpa.attacks.edpa import EDPA
    a = EDPA(embed, model.embed_text, iterations=n, batch_size=16, progress=False)
    pool.stamps.clear()
    r = a.generate(pool, tuple(model.cameras), clean_cache="prefill")
    st = pool.stamps[5:]
    return (len(st)-1)/(st[-1][0]-st[0][0]), r
eager, r1 = run(model.embed_images)
t0=time.time()
compiled = torch.compile(model.embed_images, dynamic=False)
c, r2 = run(compiled, 10); print("compile+first", time.time()-t0)
for _ in range(2):
    e,_ = run(model.embed_images); c, r2 = run(compiled)
    print(fam, "eager it/s", round(e,1), "compiled", round(c,1))
for cam in r1.patches: print(cam, (r1.patches[cam]-r2.patches[cam]).abs().max().item())
