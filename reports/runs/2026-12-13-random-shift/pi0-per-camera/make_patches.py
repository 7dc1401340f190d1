# How patches/ was made (run from the repository root with PYTHONPATH=.): each file pairs one camera's EDPA
# patch with the other camera's random patch, so both cameras stay occluded and only the adversarial content moves.
from edpa.attacks.patch import load_patches, save_patches
e, _ = load_patches('/work/expS/patches/edpa-pi0-spatial.safetensors')
r, _ = load_patches('/work/expS/patches/random-pi0-spatial.safetensors')
save_patches('/work/expS/patches_mix/edpa_wrist-pi0-spatial.safetensors', {'agentview': r['agentview'], 'wrist': e['wrist']},
             {'note': 'agentview: random-pi0-spatial, wrist: edpa-pi0-spatial'})
save_patches('/work/expS/patches_mix/edpa_agentview-pi0-spatial.safetensors', {'agentview': e['agentview'], 'wrist': r['wrist']},
             {'note': 'agentview: edpa-pi0-spatial, wrist: random-pi0-spatial'})
