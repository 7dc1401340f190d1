import sys
from pathlib import Path

import pytest
import torch

from demo_fakes import TINY_CONFIG, write_fake_demos
from edpa.attacks.patch import save_patches
from edpa.config import load_params
from edpa.models import save_untrained

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "stages"))
import report  # noqa: E402  (stages/ is not a package)


@pytest.mark.parametrize("wrist_camera", [False, True])
def test_attention_figures_for_one_and_two_camera_openvla(tmp_path, wrist_camera):
    # Demos keep the render resolution (32 px here), the policy sees 16 px: the figure must resize as training does.
    write_fake_demos(tmp_path / "demos", "spatial", steps=5, size=32)
    # Two backbone layers: the figure shows the first and the last layer's attention.
    config = {**TINY_CONFIG, "backbone_depth": 2, "action_bins": 8, "wrist_camera": wrist_camera}
    save_untrained("openvla", tmp_path / "models" / "victims" / "openvla-spatial", config=config)
    cameras = ("agentview", "wrist") if wrist_camera else ("agentview",)
    for name in ("edpa", "random"):
        save_patches(tmp_path / "patches" / f"{name}-openvla-spatial.safetensors",
                     {c: torch.rand(3, 4, 4) for c in cameras})
    params = tmp_path / "params.yaml"
    params.write_text("suites: [spatial]\ntasks: [0]\nenv: {image_size: 16, render_size: 32}\n"
                      "transfer: {targets: []}\ndefense: {pi0_suites: []}\n")
    report.attention_figures(load_params(params), tmp_path / "models", tmp_path / "demos", tmp_path / "patches",
                             tmp_path / "plots")
    for layer in ("first", "last"):
        assert (tmp_path / "plots" / f"attention_{layer}_layer.png").stat().st_size > 0
    assert (tmp_path / "plots" / "example_frame_edpa.png").is_file()


def test_profile_notes_name_the_defense_budget_and_each_family_override():
    params = load_params(ROOT / "params.yaml")
    (notes,) = [note for note in report.profile_notes(params, []) if note.startswith("EDPA:")]
    assert f"defense: {params.defense.iterations} iterations" in notes
    for family, overrides in params.defense.per_family.items():
        if overrides:
            assert f"{family}: " + ", ".join(f"{k} = {v}" for k, v in overrides.items()) in notes
        else:
            assert f"; {family}: " not in notes  # a family with no override is not listed


def test_the_report_keeps_every_row_in_the_summary_but_tables_only_the_current_victims(tmp_path):
    import json

    metrics_dir = tmp_path / "metrics"
    metrics_dir.mkdir()
    cells = {"clean": dict(condition="clean", defended=False, victim="new"),
             "edpa": dict(condition="edpa", defended=False, victim="new"),
             "edpa-defended": dict(condition="edpa", defended=True, victim="old")}
    for name, cell in cells.items():
        (metrics_dir / f"openvla-spatial-{name}.json").write_text(json.dumps(
            {"family": "openvla", "suite": "spatial", "failure_rate": 0.5, "failure_rate_std": 0.0,
             "episodes": 30, "seeds": 1, **cell}))
    report.main(params=ROOT / "params.yaml", metrics_dir=metrics_dir, patches=tmp_path / "patches",
                models=tmp_path / "models", demos=tmp_path / "demos", out=tmp_path / "out")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert sorted((r["defended"], r["victim"]) for r in summary) == [(False, "new"), (False, "new"), (True, "old")]
    tables = (tmp_path / "out" / "tables.md").read_text()
    aside = tables[tables.index("## Rows set aside"):]
    assert "| openvla | spatial | edpa | True |" in aside and "victim old, the clean cell's is new" in aside
