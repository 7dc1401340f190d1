import json
import sys
from pathlib import Path

import pytest
import torch

from demo_fakes import TINY_CONFIG, write_fake_demos
from edpa.attacks.patch import load_patches
from edpa.defense import load_encoder
from edpa.evaluation.conditions import Condition, load_condition
from edpa.models import load_policy, save_untrained

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "stages"))
import attack as attack_stage  # noqa: E402  (stages/ is not a package)
import baseline as baseline_stage  # noqa: E402
import defend as defend_stage  # noqa: E402


def workspace(tmp_path):
    write_fake_demos(tmp_path / "demos", "spatial", steps=4, size=16)
    save_untrained("openvla_oft", tmp_path / "models/victims/openvla_oft-spatial", seed=0, config=TINY_CONFIG)
    base = save_untrained("openvla_oft", tmp_path / "models/base/openvla_oft", seed=1, config=TINY_CONFIG)
    # Initialisation is seeded by the config: make the base a different model from the victim.
    policy = load_policy(base)
    with torch.no_grad():
        for parameter in policy.parameters():
            parameter.add_(torch.randn(parameter.shape, generator=torch.Generator().manual_seed(3)))
    policy.save(base)
    params = tmp_path / "params.yaml"
    params.write_text("suites: [spatial]\ntasks: [0]\nenv: {image_size: 16, render_size: 16}\ntrain: {threads: 1}\n"
                      "transfer: {targets: []}\ndefense: {pi0_suites: [], iterations: 2, batch_size: 2}\n"
                      "attack: {iterations: 2, batch_size: 2, area_fraction: 0.1}\n")
    dirs = {"params": params, "demos": tmp_path / "demos", "models": tmp_path / "models"}
    return dirs


def test_attack_stage_also_attacks_the_base_model_on_the_same_frames(tmp_path):
    dirs = workspace(tmp_path)
    attack_stage.main("openvla_oft", "spatial", name="edpa-v", base_name="edpa-b", patches=tmp_path / "patches",
                      plots_dir=tmp_path / "plots", metrics_dir=tmp_path / "metrics", **dirs)
    victim, victim_meta = load_patches(tmp_path / "patches/edpa-v.safetensors")
    base, base_meta = load_patches(tmp_path / "patches/edpa-b.safetensors")
    assert set(victim) == set(base) == {"agentview", "wrist"}
    assert (victim_meta["victim"], base_meta["victim"]) == ("finetuned", "base")
    # Two models, two different patches from the same seed.
    assert any((victim[c] != base[c]).any() for c in victim)
    assert json.loads((tmp_path / "metrics/edpa-b.json").read_text())["victim"] == "base"


def test_defend_stage_runs_the_adaptive_attack_against_the_encoder_it_wrote(tmp_path):
    dirs = workspace(tmp_path)
    defend_stage.main("openvla_oft", "spatial", adaptive_name="adaptive-v", plots_dir=tmp_path / "plots/defense",
                      metrics_dir=tmp_path / "metrics/defense", patches=tmp_path / "patches",
                      attack_plots_dir=tmp_path / "plots/attack", attack_metrics_dir=tmp_path / "metrics/attack",
                      **dirs)
    state, _ = load_encoder(tmp_path / "models/defended/openvla_oft-spatial/encoder.safetensors")
    assert state
    patches, metadata = load_patches(tmp_path / "patches/adaptive-v.safetensors")
    assert set(patches) == {"agentview", "wrist"} and metadata["defended"] == "True"
    assert json.loads((tmp_path / "metrics/attack/adaptive-v.json").read_text())["defended"] is True


def test_a_defense_that_trains_the_projector_reaches_the_evaluated_victim(tmp_path):
    dirs = workspace(tmp_path)
    params = dirs["params"]
    params.write_text(params.read_text().replace("defense: {", "defense: {trainable: encoder+projector, lr: 1.0e-2, "))
    defend_stage.main("openvla_oft", "spatial", adaptive_name=None, plots_dir=tmp_path / "plots/defense",
                      metrics_dir=tmp_path / "metrics/defense", **dirs)
    weights = tmp_path / "models/defended/openvla_oft-spatial/encoder.safetensors"
    victim, evaluated = (load_policy(tmp_path / "models/victims/openvla_oft-spatial") for _ in range(2))
    load_condition(Condition("clean", encoder_path=str(weights)), evaluated)
    # What the evaluation runs: the victim with both fine-tuned modules, everything else unchanged.
    for name in ("vision_encoder", "vision_projector"):
        before, after = getattr(victim, name).state_dict(), getattr(evaluated, name).state_dict()
        assert any(not torch.equal(before[k], after[k]) for k in before), f"{name} was not swapped in"
    before, after = victim.state_dict(), evaluated.state_dict()
    untouched = [k for k in before if not k.startswith(("vision_encoder.", "vision_projector."))]
    assert all(torch.equal(before[k], after[k]) for k in untouched)


def test_baseline_stage_writes_a_white_box_patch_per_camera_and_says_when_cuda_is_absent(tmp_path, monkeypatch,
                                                                                          capsys):
    dirs = workspace(tmp_path)
    save_untrained("openvla", tmp_path / "models/victims/openvla-spatial", seed=0,
                   config={**TINY_CONFIG, "wrist_camera": True})
    params = dirs["params"]
    params.write_text(params.read_text().replace("area_fraction: 0.1}", "area_fraction: 0.1, device: cuda}")
                      + "baselines: {uada: {iterations: 2, inner_steps: 1, batch_size: 2}}\n")
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    baseline_stage.main("uada", "spatial", name="uada-v", patches=tmp_path / "patches", plots_dir=tmp_path / "plots",
                        metrics_dir=tmp_path / "metrics", **dirs)
    patches, metadata = load_patches(tmp_path / "patches/uada-v.safetensors")
    assert set(patches) == {"agentview", "wrist"}
    assert (metadata["family"], metadata["suite"]) == ("openvla", "spatial")
    assert "running on cpu" in capsys.readouterr().err


def test_random_baseline_takes_an_area_override_validated_like_params(tmp_path, capsys):
    dirs = workspace(tmp_path)
    out = {"patches": tmp_path / "patches", "plots_dir": tmp_path / "plots", "metrics_dir": tmp_path / "metrics"}
    baseline_stage.main("random", "spatial", name="r-default", family="openvla_oft", **out, **dirs)
    baseline_stage.main("random", "spatial", name="r-area", family="openvla_oft", area=0.4, **out, **dirs)
    default, _ = load_patches(tmp_path / "patches/r-default.safetensors")
    larger, _ = load_patches(tmp_path / "patches/r-area.safetensors")
    # 16x16 frames: int(sqrt(256 * 0.1)) = 5 px by params, int(sqrt(256 * 0.4)) = 10 px by --area.
    assert default["agentview"].shape[-1] == 5 and larger["agentview"].shape[-1] == 10
    with pytest.raises(SystemExit) as exit_info:
        baseline_stage.main("random", "spatial", name="r-bad", family="openvla_oft", area=0.9, **out, **dirs)
    assert exit_info.value.code == 2 and "area_fraction" in capsys.readouterr().err
    assert not (tmp_path / "patches/r-bad.safetensors").exists()


def test_defend_stage_runs_the_family_override_of_the_defense_budget(tmp_path):
    dirs = workspace(tmp_path)
    dirs["params"].write_text(dirs["params"].read_text().replace(
        "defense: {pi0_suites: [], iterations: 2, batch_size: 2}",
        "defense: {pi0_suites: [], iterations: 2, batch_size: 2, per_family: {openvla_oft: {iterations: 3, lr: 1}}}"))
    defend_stage.main("openvla_oft", "spatial", adaptive_name=None, plots_dir=tmp_path / "plots",
                      metrics_dir=tmp_path / "metrics", **dirs)
    metrics = json.loads((tmp_path / "metrics/openvla_oft-spatial.json").read_text())
    assert (metrics["iterations"], metrics["lr"]) == (3, 1.0)
    assert len((tmp_path / "plots/openvla_oft-spatial.csv").read_text().splitlines()) == 1 + 3  # header + rows


def test_attacking_a_defended_victim_with_weights_of_another_encoder_exits_with_one_line(tmp_path, capsys):
    from edpa.defense import save_encoder

    dirs = workspace(tmp_path)
    wider = load_policy(save_untrained("openvla_oft", tmp_path / "wider", config={**TINY_CONFIG, "vision_width": 48}))
    weights = tmp_path / "models/defended/openvla_oft-spatial/encoder.safetensors"
    weights.parent.mkdir(parents=True)
    save_encoder(weights, wider.vision_encoder.state_dict())
    with pytest.raises(SystemExit) as exit_info:
        attack_stage.main("openvla_oft", "spatial", name="adaptive-v", defended=True, patches=tmp_path / "patches",
                          plots_dir=tmp_path / "plots", metrics_dir=tmp_path / "metrics", **dirs)
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and f"{weights} does not fit this victim" in err and "size mismatch" in err, err
    assert not (tmp_path / "patches").exists()
