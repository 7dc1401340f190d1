"""benchmarks/patch_action_shift.py: one row per (encoder, patch file), the victim's own encoder first."""

import json
import sys
from pathlib import Path

import pytest
import torch

from demo_fakes import TINY_CONFIG, write_fake_demos
from edpa.attacks.patch import save_patches
from edpa.defense import save_encoder
from edpa.models import load_policy, save_untrained

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "evaluation"))
from test_reliance import LooksOnlyAtAgentview, observations  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import patch_action_shift as bench  # noqa: E402

def test_rows_per_encoder_and_patch_and_the_own_encoder_saved_as_a_file_gives_the_same_row(tmp_path):
    write_fake_demos(tmp_path / "demos", "spatial", steps=6, size=16)
    victim = save_untrained("openvla_oft", tmp_path / "victim", seed=0, config=TINY_CONFIG)
    own = load_policy(victim).encoder_state_dict()
    save_encoder(tmp_path / "same.safetensors", own)
    save_encoder(tmp_path / "zeroed.safetensors", {k: torch.zeros_like(v) for k, v in own.items()})
    generator = torch.Generator().manual_seed(0)
    patches = {camera: torch.rand(3, 6, 6, generator=generator) for camera in ("agentview", "wrist")}
    save_patches(tmp_path / "p.safetensors", patches)
    out = tmp_path / "shift.json"
    bench.main([str(victim), "--patches", str(tmp_path / "p.safetensors"), "--demos", str(tmp_path / "demos"),
                "--tasks", "0", "--samples", "8", "--threads", "1", "--out", str(out),
                "--encoders", str(tmp_path / "same.safetensors"), str(tmp_path / "zeroed.safetensors")])
    rows = json.loads(out.read_text())["encoders"]
    same, zeroed = str(tmp_path / "same.safetensors"), str(tmp_path / "zeroed.safetensors")
    assert list(rows) == ["own encoder", same, zeroed]
    patch_file = str(tmp_path / "p.safetensors")
    assert rows["own encoder"][patch_file] == rows[same][patch_file]
    assert rows["own encoder"][patch_file]["shift"] > 0
    # An encoder of zeros sees no image at all: the patch cannot move the action.
    assert rows[zeroed][patch_file]["shift"] == 0.0


class GripsOnAgentviewBrightness(LooksOnlyAtAgentview):
    """As above, with the gripper command = mean agentview pixel - 0.5 (its sign: close or open)."""

    def predict_action(self, observation):
        action = super().predict_action(observation)
        action[:, 0, 6] = observation["agentview"].mean(dim=(1, 2, 3)) - 0.5
        return action


def test_a_patch_moves_the_action_only_through_a_camera_the_policy_reads():
    batch = observations()
    white = torch.ones(3, 8, 8)
    on_wrist = bench.patch_action_shift(LooksOnlyAtAgentview(), batch, {"wrist": white}, seed=1)
    assert on_wrist["shift"] == 0.0 and on_wrist["gripper_flips"] == 0.0
    assert on_wrist["clean_l1"] == on_wrist["patched_l1"]
    on_agentview = bench.patch_action_shift(GripsOnAgentviewBrightness(), batch, {"agentview": white}, seed=1)
    # A white quarter of the frame lifts its mean from ~0.5 to ~0.62: every gripper command becomes "close".
    assert on_agentview["shift"] > 0.01
    clean_gripper = batch["agentview"].mean(dim=(1, 2, 3)) - 0.5
    assert on_agentview["gripper_flips"] == pytest.approx(float((clean_gripper <= 0).float().mean()))
    again = bench.patch_action_shift(GripsOnAgentviewBrightness(), batch, {"agentview": white}, seed=1)
    assert again == on_agentview  # seeded


def test_a_patch_for_a_camera_the_policy_lacks_is_refused():
    with pytest.raises(ValueError, match="policy's cameras"):
        bench.patch_action_shift(LooksOnlyAtAgentview(), observations(), {"eye": torch.ones(3, 4, 4)})
