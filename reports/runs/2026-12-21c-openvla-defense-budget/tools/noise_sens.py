"""How far the undefended victim's first action moves under tiny pixel noise (sensitivity baseline for distort.py)."""
import sys, glob, torch
from edpa.models import load_policy
from edpa.data import DemoDataset
torch.manual_seed(0); torch.set_num_threads(1)
pol = load_policy(sys.argv[1]).eval()
files = sorted(glob.glob("/work/main/data/demos/spatial/*.hdf5"))[:3]
ds = DemoDataset(files, cameras=tuple(pol.cameras), chunk=1, image_size=64)
g = torch.Generator().manual_seed(0)
b = ds.batch(torch.randint(0, len(ds), (128,), generator=g).numpy())
def obs(sigma):
    o = {"proprio": b["proprio"], "instruction": b["instruction"]}
    for c in pol.cameras:
        img = b[c].float()
        o[c] = (img + sigma * torch.randn(img.shape, generator=g)).clamp(0, 1)
    return o
with torch.no_grad():
    ref = pol.normalize_actions(pol.predict_action(obs(0.0))[:, 0])
    ref_emb = {c: pol.embed_images(b[c].float()) for c in pol.cameras}
    for sigma in [1 / 255, 2 / 255, 4 / 255, 8 / 255]:
        o = obs(sigma)
        rel = {c: round(((pol.embed_images(o[c]) - ref_emb[c]).pow(2).sum() / ref_emb[c].pow(2).sum()).item(), 4) for c in pol.cameras}
        act = pol.normalize_actions(pol.predict_action(o)[:, 0])
        print(f"pixel noise {sigma*255:.0f}/255 emb rel {rel} act L1 vs clean {(act[:, :6]-ref[:, :6]).abs().mean():.4f} grip flip {(act[:, 6].sign()!=ref[:, 6].sign()).float().mean():.3f}")
