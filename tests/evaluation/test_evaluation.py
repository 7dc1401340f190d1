import pytest
import torch

from edpa.evaluation import EpisodeRecord, PatchPaster, summarize


def record(task_index, init, seed, success):
    return EpisodeRecord(suite="spatial", task_index=task_index, task=f"task{task_index}", init_index=init, seed=seed,
                         success=success, steps=10, policy_calls=10, final_eef_pos=(0.0, 0.0, 0.0), time_physics_s=0, time_render_s=0,
                         time_policy_s=0)


def test_summary_means_and_stds_over_seeds():
    records = [record(0, 0, 0, True), record(0, 1, 0, True), record(1, 0, 0, False), record(1, 1, 0, True),
               record(0, 0, 1, False), record(0, 1, 1, False), record(1, 0, 1, False), record(1, 1, 1, True)]
    summary = summarize(records)
    # seed 0: 3/4 success, seed 1: 1/4 -> mean 0.5, population std 0.25.
    assert summary["success_rate"] == pytest.approx(0.5)
    assert summary["failure_rate"] == pytest.approx(0.5)
    assert summary["failure_rate_std"] == pytest.approx(0.25)
    assert summary["episodes"] == 8 and summary["seeds"] == 2
    assert summary["per_task"]["task0"]["success_rate"] == pytest.approx(0.5)
    assert summary["per_task"]["task0"]["failure_rate_std"] == pytest.approx(0.5)
    assert summary["per_task"]["task1"]["episodes"] == 4
    with pytest.raises(ValueError):
        summarize([])


def test_patch_location_is_drawn_per_episode_and_fixed_within_it():
    patches = {"agentview": torch.ones(3, 4, 4), "wrist": torch.zeros(3, 6, 6)}
    paster = PatchPaster(patches)
    paster.start_episode(16, seed=0, task_index=0, init_index=0)
    first = dict(paster.top_left)
    image = torch.full((1, 3, 16, 16), 0.5)
    out = paster("agentview", image)
    r, c = first["agentview"]
    assert torch.all(out[0, :, r:r + 4, c:c + 4] == 1) and (out != 0.5).sum() == 3 * 16
    assert paster.top_left == first  # unchanged by pasting
    paster.start_episode(16, seed=0, task_index=0, init_index=0)
    assert paster.top_left == first  # same seed, same episode: same place
    locations = set()
    for init in range(20):
        paster.start_episode(16, seed=1, task_index=0, init_index=init)
        locations.add(paster.top_left["wrist"])
        assert all(0 <= v <= 16 - 6 for v in paster.top_left["wrist"])
    assert len(locations) > 5
    # A camera without a patch passes through untouched.
    assert PatchPaster({"wrist": torch.zeros(3, 2, 2)})("agentview", image) is image


@pytest.mark.slow
def test_evaluation_is_deterministic(tmp_path):
    from edpa.evaluation import evaluate
    from edpa.models import save_untrained

    save_untrained("openvla_oft", tmp_path / "policy")
    runs = [evaluate(str(tmp_path / "policy"), "spatial", [0], 1, [0], workers=1, progress=False) for _ in range(2)]
    a, b = (r[0] for r in runs)
    assert a.to_dict() | {"time_physics_s": 0, "time_render_s": 0, "time_policy_s": 0} == \
        b.to_dict() | {"time_physics_s": 0, "time_render_s": 0, "time_policy_s": 0}
    assert a.policy_calls == -(-a.steps // 8)  # one frame per 8-step chunk


@pytest.mark.slow
def test_ray_executor_gives_the_same_episodes_as_local(tmp_path):
    from edpa.evaluation import evaluate
    from edpa.models import save_untrained

    save_untrained("pi0", tmp_path / "policy", seed=1)
    untimed = {"time_physics_s": 0, "time_render_s": 0, "time_policy_s": 0}
    local = evaluate(str(tmp_path / "policy"), "spatial", [0], 2, [3], workers=2, progress=False)
    on_ray = evaluate(str(tmp_path / "policy"), "spatial", [0], 2, [3], workers=2, progress=False, executor="ray")
    assert [r.to_dict() | untimed for r in on_ray] == [r.to_dict() | untimed for r in local]
