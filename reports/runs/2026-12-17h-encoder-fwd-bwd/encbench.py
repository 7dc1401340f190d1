import sys, torch, time
sys.path.insert(0, "/work/main/benchmarks"); sys.path.insert(0, "/work/main")
import attack_throughput as at
from edpa.attacks.patch import apply_patch, patch_side, random_top_left
torch.set_num_threads(1)
dev = torch.device("cpu")
for fam in sys.argv[1].split(","):
    model = at.build_victim(fam, {"image_size": 64}, dev)
    for p in model.parameters(): p.requires_grad_(False)
    g = torch.Generator().manual_seed(0)
    imgs = torch.rand(16, 3, 64, 64, generator=g)
    side = patch_side(64, 64)
    patch = torch.rand(3, side, side, generator=g)
    corners = random_top_left(16, imgs.shape[2:], patch.shape[1:], g)
    w = torch.randn_like(model.embed_images(imgs))
    def fb():
        d = patch.detach().requires_grad_(True)
        out = model.embed_images(apply_patch(imgs, d, corners, check=False))
        (gr,) = torch.autograd.grad((out * w).sum(), d)
    def enc_only():
        x = imgs.detach().requires_grad_(True)
        out = model.embed_images(x * 1.0)
        (gr,) = torch.autograd.grad((out * w).sum(), x)
    fl = at._counted(fb); fl2 = at._counted(enc_only)
    for _ in range(3): fb()
    res = []
    for r in range(3):
        pk = at.matmul_peak(1024, dev)
        t = at.best_seconds(fb, dev, 20); t2 = at.best_seconds(enc_only, dev, 20)
        res.append((pk, t, t2))
    pk = max(r[0][1] for r in res); t = min(r[1][1] for r in res); t2 = min(r[2][1] for r in res)
    print(fam, "GFLOP", fl/1e9, "peak", pk/1e9, "fb cpu s", t, "frac", fl/t/pk, "enc-only frac", fl2/t2/pk, "load", __import__('os').getloadavg()[0])
