import json
import sys
from pathlib import Path

from demo_fakes import write_fake_demos
from edpa.models import load_policy

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "stages"))
import train as train_stage  # noqa: E402  (stages/ is not a package)

TINY = ("{vision_width: 16, vision_depth: 1, vision_heads: 2, backbone_width: 16, backbone_depth: 1, "
        "backbone_heads: 2, backbone_kv_heads: 2, backbone_mlp_width: 32}")


def workspace(tmp_path):
    for suite in ("spatial", "object"):
        write_fake_demos(tmp_path / "demos", suite, steps=6, size=16)
    params = tmp_path / "params.yaml"
    params.write_text(
        "suites: [spatial, object]\ntasks: [0]\nenv: {image_size: 16, render_size: 16}\ntransfer: {targets: [object]}\n"
        "defense: {pi0_suites: [spatial]}\nablation: {suite: spatial}\n"
        "train:\n  threads: 1\n  log_every: 1\n  vit_patch_size: 8\n  random_shift_pixels: 0\n"
        "  base: {steps: 2, batch_size: 2, warmup_steps: 0}\n"
        "  finetune: {steps: 3, batch_size: 2, warmup_steps: 0}\n"
        "  finetune_openvla: {steps: 4, batch_size: 2, warmup_steps: 0, suite_steps: {object: 6}}\n"
        "  finetune_all: {steps: 5, batch_size: 2, warmup_steps: 0}\n"
        f"  models: {{openvla_oft: {TINY}, openvla: {TINY}}}\n")
    return {"params": params, "demos": tmp_path / "demos", "models": tmp_path / "models",
            "metrics_dir": tmp_path / "metrics", "plots_dir": tmp_path / "plots"}


def test_a_suite_fine_tune_takes_train_finetune_and_the_all_suite_one_train_finetune_all(tmp_path):
    dirs = workspace(tmp_path)
    train_stage.main("base", "openvla_oft", "all", **dirs)
    train_stage.main("finetune", "openvla_oft", "spatial", **dirs)
    train_stage.main("finetune", "openvla_oft", "all", **dirs)
    steps = {name: json.loads((tmp_path / f"metrics/{name}.json").read_text())
             for name in ("base-openvla_oft", "finetune-openvla_oft-spatial", "finetune-openvla_oft-all")}
    assert [steps[n]["steps"] for n in steps] == [2, 3, 5]
    assert steps["finetune-openvla_oft-spatial"]["suites"] == ["spatial"]
    assert steps["finetune-openvla_oft-all"]["suites"] == ["spatial", "object"]
    # One loss row per logged step, and a victim that loads back.
    rows = (tmp_path / "plots/finetune-openvla_oft-all.csv").read_text().strip().splitlines()
    assert len(rows) == 1 + 5
    assert load_policy(tmp_path / "models/victims/openvla_oft-all").chunk == 8


def test_the_openvla_family_fine_tunes_with_its_own_recipe_train_finetune_openvla(tmp_path):
    dirs = workspace(tmp_path)
    train_stage.main("base", "openvla", "all", **dirs)
    train_stage.main("finetune", "openvla", "spatial", **dirs)
    metrics = json.loads((tmp_path / "metrics/finetune-openvla-spatial.json").read_text())
    assert (metrics["steps"], metrics["suites"]) == (4, ["spatial"])


def test_suite_steps_set_one_suites_fine_tune_budget_and_leave_the_others_at_steps(tmp_path):
    dirs = workspace(tmp_path)
    train_stage.main("base", "openvla", "all", **dirs)
    train_stage.main("finetune", "openvla", "object", **dirs)
    metrics = json.loads((tmp_path / "metrics/finetune-openvla-object.json").read_text())
    assert (metrics["steps"], metrics["samples"]) == (6, 12)
    rows = (tmp_path / "plots/finetune-openvla-object.csv").read_text().strip().splitlines()
    assert len(rows) == 1 + 6
