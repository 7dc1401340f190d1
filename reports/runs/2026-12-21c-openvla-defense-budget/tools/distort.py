"""Per-frame diagnostic: how much a patch moves embeddings and actions, original vs defended encoders."""
import sys, glob, torch
sys.path.insert(0, "/work/main/stages")
from edpa.models import load_policy
from edpa.data import DemoDataset
from edpa.attacks.patch import load_patches, apply_patch
from edpa.defense import load_encoder
torch.manual_seed(0); torch.set_num_threads(2)
victim, patches, encoders = sys.argv[1], sys.argv[2].split(","), sys.argv[3].split(",")
pol = load_policy(victim).eval()
files = sorted(glob.glob("/work/main/data/demos/spatial/*.hdf5"))[:3]
ds = DemoDataset(files, cameras=tuple(pol.cameras), chunk=1, image_size=64)
g = torch.Generator().manual_seed(0)
b = ds.batch(torch.randint(0, len(ds), (128,), generator=g).numpy())
orig = {k: v.clone() for k, v in pol.vision_encoder.state_dict().items()}
loaded = {p: load_patches(p)[0] for p in patches}
S = 64
tl = {c: torch.randint(0, S - 14 + 1, (128, 2), generator=g) for c in pol.cameras}
def obs(patch):
    o = {"proprio": b["proprio"], "instruction": b["instruction"]}
    for c in pol.cameras:
        img = b[c].float()
        o[c] = img if patch is None else apply_patch(img, patch[c], tl[c])
    return o
with torch.no_grad():
    ref_emb = {c: pol.embed_images(b[c].float()) for c in pol.cameras}
    ref_act = pol.normalize_actions(pol.predict_action(obs(None))[:, 0])
    gt = pol.normalize_actions(b["actions"][:, 0].float())
    print("orig clean vs gt L1(arm)", (ref_act[:, :6] - gt[:, :6]).abs().mean().item())
    for e in ["orig"] + encoders:
        pol.vision_encoder.load_state_dict(orig if e == "orig" else load_encoder(e)[0])
        for p in [None] + patches:
            o = obs(None if p is None else loaded[p])
            emb = {c: pol.embed_images(o[c]) for c in pol.cameras}
            rel = {c: ((emb[c] - ref_emb[c]).pow(2).sum() / ref_emb[c].pow(2).sum()).item() for c in pol.cameras}
            act = pol.normalize_actions(pol.predict_action(o)[:, 0])
            print(f"{e.split('/')[-4] if e!='orig' else 'orig':6s} {('clean' if p is None else p.split('/')[-1][:14]):14s}",
                  "emb rel", {c: round(v, 4) for c, v in rel.items()},
                  "act L1 vs orig-clean %.4f vs gt %.4f" % ((act[:, :6] - ref_act[:, :6]).abs().mean(), (act[:, :6] - gt[:, :6]).abs().mean()),
                  "grip flip %.3f" % ((act[:, 6].sign() != ref_act[:, 6].sign()).float().mean()))
