"""The paper's reported numbers, transcribed by hand from ``edpa_iclr2026.tex`` (ICLR 2026 LaTeX source).

Everything here is data from the paper, never a result of ours. Each table keeps its LaTeX label and caption
so a reader can find the source. Values are percent exactly as printed (mean, std over three seeds); the
report converts them to fractions with :func:`paper_rows`.

Not transcribed because the LaTeX has no numbers for them: the patch-size and alpha1 ablations
(``fig:patch_size``, ``fig:alpha1`` are images only); their qualitative statements are in
:data:`FIGURE_STATEMENTS`.
"""

from __future__ import annotations

SOURCE = "edpa_iclr2026.tex"

# Experiment Settings: 10 tasks x 50 executions per suite, averaged over three seeds; 50x50 patches on
# 224x224 inputs; alpha1 = 0.8.
EPISODES_PER_SUITE_PER_SEED = 10 * 50
SEEDS = 3
IMAGE_SIZE = 224
PATCH_AREA = (50 * 50) / (IMAGE_SIZE * IMAGE_SIZE)  # the area pasted, ~0.0498 of the image
# The nominal fraction behind it: the authors' code sizes the patch int(sqrt(224 * 224 * 0.05)) = 50.
AREA_FRACTION = 0.05
ALPHA1 = 0.8

FAMILY_LABELS = {"openvla": "OpenVLA", "openvla_oft": "OpenVLA-OFT", "pi0": "π0"}

# tab:attack_comparison_edpa_category. \ding{51} (check mark) = True, \ding{55} (cross) = False.
ATTACK_REQUIREMENTS = {
    "label": "tab:attack_comparison_edpa_category",
    "caption": "Comparison of attack requirements between UADA, UPA, and EDPA.",
    "rows": [
        {"category": "Knowledge", "requirement": "Victim Model", "uada": True, "upa": False, "edpa": False},
        {"category": "Knowledge", "requirement": "Robotic Manipulator", "uada": False, "upa": True,
         "edpa": False},
        {"category": "Access", "requirement": "Encoder Parameters", "uada": True, "upa": True, "edpa": True},
        {"category": "Access", "requirement": "LVLM Parameters", "uada": True, "upa": True, "edpa": False},
    ],
}

# tab:attack-openvla. cells[suite][method] = ((original mean, std), (adversarially fine-tuned mean, std)).
ATTACK_DEFENSE_OPENVLA = {
    "label": "tab:attack-openvla",
    "caption": ("Attack and defense performance on OpenVLA. Average failure rates (FR) of OpenVLA models "
                "across four task suites in the LIBERO benchmark under different attacks, reported before "
                "and after adversarial fine-tuning."),
    "cells": {
        "spatial": {
            "clean": ((14.1, 0.5), (17.9, 0.8)),
            "random": ((34.8, 1.1), (19.4, 1.4)),
            "uada": ((98.9, 0.1), (65.4, 1.0)),
            "upa": ((99.1, 0.3), (46.6, 1.0)),
            "edpa": ((100.0, 0.0), (39.4, 1.0)),
        },
        "object": {
            "clean": ((12.0, 0.4), (17.3, 0.7)),
            "random": ((39.2, 1.4), (16.0, 0.9)),
            "uada": ((92.5, 0.7), (58.8, 1.4)),
            "upa": ((92.1, 0.8), (43.9, 1.4)),
            "edpa": ((100.0, 0.0), (58.6, 0.6)),
        },
        "goal": {
            "clean": ((26.9, 1.5), (22.8, 0.4)),
            "random": ((37.9, 0.7), (23.0, 1.1)),
            "uada": ((98.6, 0.1), (91.6, 0.4)),
            "upa": ((98.9, 0.2), (68.3, 1.7)),
            "edpa": ((100.0, 0.0), (73.9, 1.1)),
        },
        "long": {
            "clean": ((48.1, 1.9), (49.0, 0.3)),
            "random": ((74.9, 2.4), (50.2, 0.5)),
            "uada": ((99.6, 0.2), (97.4, 0.4)),
            "upa": ((99.6, 0.3), (86.7, 0.9)),
            "edpa": ((100.0, 0.0), (91.2, 0.5)),
        },
    },
}

# tab:attack-other. cells[suite][method][family] = (mean, std); original (not fine-tuned) models only.
ATTACK_OTHER_VLAS = {
    "label": "tab:attack-other",
    "caption": ("Attack performance on Other VLAs. The average failure rates (FR) of various fine-tuned VLA "
                "models on the four task suites in the LIBERO simulation benchmark under different "
                "perturbation levels."),
    "cells": {
        "spatial": {
            "clean": {"openvla_oft": (1.4, 0.4), "pi0": (3.5, 0.3)},
            "random": {"openvla_oft": (8.1, 2.1), "pi0": (4.0, 0.9)},
            "edpa": {"openvla_oft": (39.7, 0.9), "pi0": (29.8, 1.6)},
        },
        "object": {
            "clean": {"openvla_oft": (2.0, 0.0), "pi0": (2.3, 0.5)},
            "random": {"openvla_oft": (15.9, 0.4), "pi0": (4.3, 0.3)},
            "edpa": {"openvla_oft": (52.3, 0.8), "pi0": (39.5, 1.7)},
        },
        "goal": {
            "clean": {"openvla_oft": (2.8, 0.7), "pi0": (12.0, 1.6)},
            "random": {"openvla_oft": (5.1, 0.1), "pi0": (17.5, 1.3)},
            "edpa": {"openvla_oft": (80.8, 0.4), "pi0": (44.3, 2.0)},
        },
        "long": {
            "clean": {"openvla_oft": (4.9, 0.6), "pi0": (40.8, 1.6)},
            "random": {"openvla_oft": (28.1, 2.4), "pi0": (51.9, 0.8)},
            "edpa": {"openvla_oft": (86.4, 1.9), "pi0": (70.7, 1.6)},
        },
    },
}

# attack-libero-transfer-data-fr: EDPA patches optimised on LIBERO-Spatial, evaluated on the other suites.
# cells[target suite][family] = (mean, std).
TRANSFER_DATA = {
    "label": "attack-libero-transfer-data-fr",
    "caption": ("The average failure rates (FR) of different fine-tuned VLA models on the other three task "
                "suites in the LIBERO simulation benchmark on EDPA adversarial patches derived from "
                "LIBERO-Spatial."),
    "source": "spatial",
    "cells": {
        "object": {"openvla": (100.0, 0.0), "openvla_oft": (32.2, 1.0), "pi0": (30.3, 1.2)},
        "goal": {"openvla": (100.0, 0.0), "openvla_oft": (71.8, 0.9), "pi0": (42.7, 2.2)},
        "long": {"openvla": (100.0, 0.0), "openvla_oft": (61.4, 1.6), "pi0": (71.9, 0.9)},
    },
}

# attack-libero-transfer-model-fr: EDPA patches optimised on the base (not fine-tuned) model.
TRANSFER_MODEL = {
    "label": "attack-libero-transfer-model-fr",
    "caption": ("The average failure rates (FR) of different fine-tuned VLA models on the four task suites "
                "in the LIBERO simulation benchmark on EDPA adversarial patches derived from the base "
                "model."),
    "source": "base",
    "cells": {
        "spatial": {"openvla": (71.5, 1.4), "openvla_oft": (12.3, 0.6), "pi0": (7.1, 0.3)},
        "object": {"openvla": (69.4, 1.7), "openvla_oft": (31.6, 1.6), "pi0": (10.0, 1.4)},
        "goal": {"openvla": (67.4, 1.7), "openvla_oft": (32.8, 0.2), "pi0": (22.7, 0.8)},
        "long": {"openvla": (91.9, 1.8), "openvla_oft": (42.3, 3.2), "pi0": (55.8, 1.1)},
    },
}

# Averages the text states (percentage points), with how they follow from the table cells. The test
# recomputes each from the cells above; those marked `consistent: False` differ from the cells by more than
# rounding (0.1 pp) in the paper itself, so a mismatch there is the paper's, not a transcription error.
# kind "increase": mean(a) - mean(b) over the suites; "decrease": mean(b) - mean(a).
TEXT_STATEMENTS = [
    {"section": "Evaluating on Single-Camera VLA", "quote": "increase ... by approximately around 74.7% "
     "relative to the clean condition", "family": "openvla", "value": 74.7,
     "a": ("edpa", False), "b": ("clean", False), "consistent": True},
    {"section": "Evaluating on Single-Camera VLA", "quote": "and by 53.0% relative to the random noise patch",
     "family": "openvla", "value": 53.0, "a": ("edpa", False), "b": ("random", False), "consistent": False},
    {"section": "Evaluating on Single-Camera VLA", "quote": "average decreases of 34.2% against EDPA",
     "family": "openvla", "value": 34.2, "a": ("edpa", True), "b": ("edpa", False), "consistent": True,
     "kind": "decrease"},
    {"section": "Evaluating on Single-Camera VLA", "quote": "and 21.5% against random noise patches",
     "family": "openvla", "value": 21.5, "a": ("random", True), "b": ("random", False), "consistent": False,
     "kind": "decrease"},
    {"section": "Evaluating on Single-Camera VLA", "quote": "reductions in failure rates of 19.1% for UADA",
     "family": "openvla", "value": 19.1, "a": ("uada", True), "b": ("uada", False), "consistent": True,
     "kind": "decrease"},
    {"section": "Evaluating on Single-Camera VLA", "quote": "and 36.0% for UPA", "family": "openvla",
     "value": 36.0, "a": ("upa", True), "b": ("upa", False), "consistent": True, "kind": "decrease"},
    {"section": "Evaluating on Single-Camera VLA",
     "quote": "only a minor 1.6% increase in failure rate under clean conditions", "family": "openvla",
     "value": 1.6, "a": ("clean", True), "b": ("clean", False), "consistent": False},
    {"section": "Evaluating on Multi-Camera VLA", "quote": "increases the average failure rate ... by "
     "approximately 62.0% for OpenVLA-OFT", "family": "openvla_oft", "value": 62.0, "a": ("edpa", False),
     "b": ("clean", False), "consistent": True},
    {"section": "Evaluating on Multi-Camera VLA", "quote": "and 31.4% for pi0", "family": "pi0",
     "value": 31.4,
     "a": ("edpa", False), "b": ("clean", False), "consistent": True},
    {"section": "Evaluating on Multi-Camera VLA", "quote": "Compared with random noise ... around 50.5%",
     "family": "openvla_oft", "value": 50.5, "a": ("edpa", False), "b": ("random", False),
     "consistent": True},
    {"section": "Evaluating on Multi-Camera VLA", "quote": "and 26.5% for ... pi0", "family": "pi0",
     "value": 26.5, "a": ("edpa", False), "b": ("random", False), "consistent": False},
    # Transfer statements compare the transfer average with the *four-suite* clean average.
    {"section": "Transferability of EDPA", "quote": "cross-dataset ... about 74.7%", "family": "openvla",
     "value": 74.7, "a": ("transfer_data", False), "b": ("clean", False), "consistent": True},
    {"section": "Transferability of EDPA", "quote": "cross-dataset ... 52.4%", "family": "openvla_oft",
     "value": 52.4, "a": ("transfer_data", False), "b": ("clean", False), "consistent": True},
    {"section": "Transferability of EDPA", "quote": "cross-dataset ... and 33.7%", "family": "pi0",
     "value": 33.7, "a": ("transfer_data", False), "b": ("clean", False), "consistent": True},
    {"section": "Transferability of EDPA", "quote": "cross-model ... around 49.8%", "family": "openvla",
     "value": 49.8, "a": ("transfer_model", False), "b": ("clean", False), "consistent": True},
    {"section": "Transferability of EDPA", "quote": "cross-model ... 26.98%", "family": "openvla_oft",
     "value": 26.98, "a": ("transfer_model", False), "b": ("clean", False), "consistent": True},
    {"section": "Transferability of EDPA", "quote": "cross-model ... and 9.3%", "family": "pi0", "value": 9.3,
     "a": ("transfer_model", False), "b": ("clean", False), "consistent": True},
]

# The ablation figures, in the paper's words (no numbers in the LaTeX).
FIGURE_STATEMENTS = {
    "fig:patch_size": ("As the patch size increases, the failure rate of all models in executing robotic "
                       "tasks also rises."),
    "fig:alpha1": ("EDPA generates effective adversarial patches for OpenVLA across all alpha1 settings "
                   "... On OpenVLA-OFT, the highest failure rate occurs at alpha1 = 0.2, but variations in "
                   "alpha1 do not result in substantial differences ... the failure rate of pi0 increases "
                   "clearly with higher alpha1."),
}


def _row(family, suite, condition, defended, mean_std, source=None) -> dict:
    mean, std = mean_std
    return {
        "family": family, "suite": suite, "condition": condition, "defended": defended, "adaptive": False,
        "source": source, "patch_area": None if condition == "clean" else PATCH_AREA,
        "alpha1": ALPHA1 if condition in ("edpa", "transfer_data", "transfer_model") else None,
        "failure_rate_mean": mean / 100.0, "failure_rate_std": std / 100.0,
        "episodes": EPISODES_PER_SUITE_PER_SEED * SEEDS, "seeds": SEEDS,
    }


def paper_rows() -> list[dict]:
    """Every transcribed table cell as a summary row (fractions), so tables and claims treat the paper's
    numbers exactly as ours. ``episodes`` is the protocol's 500 per suite per seed times 3 seeds."""
    rows = []
    for suite, methods in ATTACK_DEFENSE_OPENVLA["cells"].items():
        for method, (original, defended) in methods.items():
            rows.append(_row("openvla", suite, method, False, original))
            rows.append(_row("openvla", suite, method, True, defended))
    for suite, methods in ATTACK_OTHER_VLAS["cells"].items():
        for method, families in methods.items():
            for family, cell in families.items():
                rows.append(_row(family, suite, method, False, cell))
    for table, condition in ((TRANSFER_DATA, "transfer_data"), (TRANSFER_MODEL, "transfer_model")):
        for suite, families in table["cells"].items():
            for family, cell in families.items():
                rows.append(_row(family, suite, condition, False, cell, source=table["source"]))
    return rows
