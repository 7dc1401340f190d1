"""Adversarial patch attacks on VLA victims: EDPA (ours) and the baselines random, UADA, UPA.

- :mod:`edpa.attacks.patch`: patch size, random placement, eq. 1 application, safetensors patch files.
- :mod:`edpa.attacks.edpa`: EDPA (needs only ``embed_images`` and ``embed_text``).
- :mod:`edpa.attacks.pool`: an indexable frame pool and the clean/text embedding caches EDPA uses with it.
- :mod:`edpa.attacks.random_patch`: clipped N(0, 1) noise patch.
- :mod:`edpa.attacks.uada`, :mod:`edpa.attacks.upa`: Wang et al.'s white-box baselines (full victim).
"""

from edpa.attacks.base import REQUIREMENT_ROWS, AttackRequirements, AttackResult
from edpa.attacks.edpa import EDPA, EDPAObjective, alignment_loss, patch_contrastive_loss
from edpa.attacks.patch import (
    DEFAULT_AREA_FRACTION,
    PatchError,
    PatchFileError,
    apply_patch,
    load_patches,
    patch_mask,
    patch_side,
    random_top_left,
    save_patches,
)
from edpa.attacks.pool import FramePool
from edpa.attacks.random_patch import RandomPatch
from edpa.attacks.uada import UADA, uada_loss
from edpa.attacks.upa import UPA, upa_loss

# Method name (as used in stage names and params.yaml) -> attack class.
ATTACKS = {"edpa": EDPA, "random": RandomPatch, "uada": UADA, "upa": UPA}


def requirements_table(methods=("uada", "upa", "edpa")) -> list[dict]:
    """Rows of the paper's "Comparison of attack requirements" table, one dict per requirement:
    ``{"category", "requirement", <method>: bool, ...}``, in the paper's row and column order."""
    unknown = [m for m in methods if m not in ATTACKS]
    if unknown:
        raise KeyError(f"unknown attack method(s) {unknown}; known: {sorted(ATTACKS)}")
    return [
        {"category": category, "requirement": requirement,
         **{m: getattr(ATTACKS[m].REQUIREMENTS, field) for m in methods}}
        for category, requirement, field in REQUIREMENT_ROWS
    ]


__all__ = [
    "ATTACKS",
    "AttackRequirements",
    "AttackResult",
    "DEFAULT_AREA_FRACTION",
    "EDPA",
    "EDPAObjective",
    "FramePool",
    "PatchError",
    "PatchFileError",
    "RandomPatch",
    "REQUIREMENT_ROWS",
    "UADA",
    "UPA",
    "alignment_loss",
    "apply_patch",
    "load_patches",
    "patch_contrastive_loss",
    "patch_mask",
    "patch_side",
    "random_top_left",
    "requirements_table",
    "save_patches",
    "uada_loss",
    "upa_loss",
]
