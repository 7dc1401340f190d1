import pytest
import torch
from torch import nn

from edpa.evaluation import input_reliance
from edpa.models import make_model


class LooksOnlyAtAgentview(nn.Module):
    """Action = (mean agentview pixel, proprio[0], 0...): blind to the wrist camera by construction."""

    cameras = ("agentview", "wrist")
    reads_proprio = True

    def __init__(self):
        super().__init__()
        self.scale = nn.Parameter(torch.ones(()))

    @property
    def device(self):
        return self.scale.device

    def normalize_actions(self, actions):
        return actions

    def predict_action(self, observation):
        action = torch.zeros(len(observation["instruction"]), 1, 7)
        action[:, 0, 0] = observation["agentview"].mean(dim=(1, 2, 3)) * self.scale
        action[:, 0, 1] = observation["proprio"][:, 0]
        return action


def observations(size=8):
    generator = torch.Generator().manual_seed(0)
    return {"agentview": torch.rand(size, 3, 16, 16, generator=generator),
            "wrist": torch.rand(size, 3, 16, 16, generator=generator),
            "proprio": torch.randn(size, 8, generator=generator),
            "instruction": ["pick up the bowl"] * size,
            "actions": torch.zeros(size, 1, 7)}


def test_a_camera_the_policy_ignores_scores_zero_and_the_others_do_not():
    batch = observations()
    result = input_reliance(LooksOnlyAtAgentview(), batch, seed=3)
    assert result["wrist"] == 0.0
    assert result["agentview"] > 0 and result["proprio"] > 0 and result["cameras"] == result["agentview"]
    # The demo actions are zero: the baseline is the mean |action|.
    expected = (batch["agentview"].mean(dim=(1, 2, 3)).abs().sum() + batch["proprio"][:, 0].abs().sum()) / (8 * 7)
    assert result["baseline_l1"] == pytest.approx(float(expected), abs=1e-4)
    assert input_reliance(LooksOnlyAtAgentview(), batch, seed=3) == result  # seeded


class ReadsOnlyTheInstruction(LooksOnlyAtAgentview):
    def predict_action(self, observation):
        action = torch.zeros(len(observation["instruction"]), 1, 7)
        action[:, 0, 2] = torch.tensor([float(len(s)) for s in observation["instruction"]])
        return action


def test_instruction_is_swapped_for_another_tasks_and_absent_for_one_task():
    batch = observations()
    assert "instruction" not in input_reliance(ReadsOnlyTheInstruction(), batch)  # one task: nothing to swap
    batch["instruction"] = ["pick up the bowl", "open the top drawer"] * 4  # lengths 16 and 19
    result = input_reliance(ReadsOnlyTheInstruction(), batch)
    assert result["instruction"] == pytest.approx(3 / 7, abs=1e-4)  # |16 - 19| on one of 7 dimensions, every frame
    assert result["agentview"] == result["wrist"] == result["proprio"] == 0.0
    assert input_reliance(LooksOnlyAtAgentview(), batch)["instruction"] == 0.0


def test_openvla_has_no_proprio_entry_and_a_batch_of_one_is_refused():
    model = make_model("openvla", {"image_size": 16, "patch_size": 8, "vision_width": 16, "vision_depth": 1,
                                   "vision_heads": 2, "backbone_width": 16, "backbone_depth": 1, "backbone_heads": 2,
                                   "backbone_kv_heads": 2, "backbone_mlp_width": 32, "action_bins": 8,
                                   "random_shift_pixels": 0})
    from edpa.models import ActionStats
    stats = torch.linspace(-1, 1, 14).reshape(2, 7)
    model.set_action_stats(ActionStats.from_array(stats), ActionStats.from_array(torch.randn(20, 8), raw_dims=()))
    batch = {k: v for k, v in observations(4).items() if k != "wrist"}
    result = input_reliance(model, batch)
    assert set(result) == {"agentview", "cameras", "baseline_l1"}
    with pytest.raises(ValueError, match="at least 2 observations"):
        input_reliance(model, {k: v[:1] for k, v in batch.items()})
