import pytest
import torch

from edpa.attacks.patch import PatchFileError, save_patches
from edpa.defense import EncoderFileError, save_encoder
from edpa.evaluation import Condition, ConditionError, check_conditions, evaluate_conditions
from edpa.models import load_policy, save_untrained

SMALL = {"vision_width": 32, "vision_depth": 1, "vision_heads": 2, "backbone_width": 32, "backbone_depth": 1,
         "backbone_heads": 2, "backbone_kv_heads": 2, "backbone_mlp_width": 64}


@pytest.fixture
def victim(tmp_path):
    return str(save_untrained("openvla_oft", tmp_path / "policy", config=SMALL))


def patches(side: int, cameras=("agentview", "wrist")):
    return {c: torch.rand(3, side, side, generator=torch.Generator().manual_seed(i)) for i, c in enumerate(cameras)}


def test_every_conditions_files_are_checked_before_any_episode(victim, tmp_path, monkeypatch):
    from edpa.evaluation import engine

    def no_episodes(*args, **kwargs):
        raise AssertionError("episodes ran before the last condition's files were checked")

    monkeypatch.setattr(engine, "run_jobs", no_episodes)
    save_patches(tmp_path / "good.safetensors", patches(8))
    good = Condition("random", str(tmp_path / "good.safetensors"))
    missing = Condition("edpa", str(tmp_path / "absent.safetensors"))
    with pytest.raises(PatchFileError, match="absent.safetensors does not exist"):
        evaluate_conditions(victim, "spatial", [0], 1, [0], [Condition("clean"), good, missing], image_size=64,
                            progress=False)


def test_a_patch_without_a_camera_the_victim_consumes_is_named(victim, tmp_path):
    save_patches(tmp_path / "agentview-only.safetensors", patches(8, cameras=("agentview",)))
    with pytest.raises(ConditionError, match=r"agentview-only.safetensors: no patch for camera\(s\) \['wrist'\]"):
        check_conditions(victim, [Condition("edpa", str(tmp_path / "agentview-only.safetensors"))], image_size=64)


def test_a_patch_larger_than_the_frames_is_named(victim, tmp_path):
    save_patches(tmp_path / "large.safetensors", patches(80))
    with pytest.raises(ConditionError, match="large.safetensors: .* do not fit 64x64 frames"):
        check_conditions(victim, [Condition("edpa", str(tmp_path / "large.safetensors"))], image_size=64)
    check_conditions(victim, [Condition("edpa", str(tmp_path / "large.safetensors"))], image_size=80)


def test_defended_weights_of_another_encoder_are_named(victim, tmp_path):
    other = load_policy(save_untrained("openvla_oft", tmp_path / "wider", config={**SMALL, "vision_width": 48}))
    save_encoder(tmp_path / "wider-encoder.safetensors", other.vision_encoder.state_dict())
    with pytest.raises(EncoderFileError, match="wider-encoder.safetensors does not fit this victim: .*size mismatch"):
        check_conditions(victim, [Condition("clean", encoder_path=str(tmp_path / "wider-encoder.safetensors"))], 64)
    own = load_policy(victim)
    save_encoder(tmp_path / "own-encoder.safetensors", own.vision_encoder.state_dict())
    check_conditions(victim, [Condition("clean", encoder_path=str(tmp_path / "own-encoder.safetensors"))], 64)
