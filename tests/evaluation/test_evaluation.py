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
    assert a.outcome() == b.outcome()
    assert a.policy_calls == -(-a.steps // 8)  # one frame per 8-step chunk


@pytest.mark.slow
def test_ray_executor_gives_the_same_episodes_as_local(tmp_path):
    from edpa.evaluation import evaluate
    from edpa.models import save_untrained

    save_untrained("pi0", tmp_path / "policy", seed=1)
    local = evaluate(str(tmp_path / "policy"), "spatial", [0], 2, [3], workers=2, progress=False)
    on_ray = evaluate(str(tmp_path / "policy"), "spatial", [0], 2, [3], workers=2, progress=False, executor="ray")
    assert [r.outcome() for r in on_ray] == [r.outcome() for r in local]


def test_several_conditions_go_out_task_by_task_and_come_back_per_condition(monkeypatch):
    import edpa.evaluation.engine as engine
    from edpa.evaluation import Condition, evaluate_conditions

    sent = []

    def fake_run_jobs(fn, jobs, workers, **kwargs):
        sent.extend(jobs)
        return [record(j.task_index, j.init_index, j.seed, j.condition.name == "clean") for j in jobs]

    monkeypatch.setattr(engine, "run_jobs", fake_run_jobs)
    monkeypatch.setattr(engine, "check_conditions", lambda *args: None)  # no victim or patch files here
    conditions = [Condition("clean"), Condition("edpa", "patch.safetensors")]
    per_condition = evaluate_conditions("policy", "spatial", [3, 1], 2, [0, 5], conditions, progress=False)
    # Every job of task 3 (both conditions) before any of task 1: a worker builds each simulator once.
    assert [j.task_index for j in sent] == [3] * 8 + [1] * 8
    assert [j.condition.name for j in sent[:8]] == ["clean"] * 4 + ["edpa"] * 4
    # Each condition's records in the order `evaluate` gives them alone: seed, task, init.
    for condition, records in zip(conditions, per_condition):
        assert [(r.seed, r.task_index, r.init_index) for r in records] == \
            [(s, t, i) for s in (0, 5) for t in (3, 1) for i in (0, 1)]
        assert all(r.success == (condition.name == "clean") for r in records)
    with pytest.raises(ValueError, match="no conditions"):
        evaluate_conditions("policy", "spatial", [0], 1, [0], [], progress=False)


@pytest.mark.slow
def test_conditions_evaluated_together_give_the_episodes_each_gets_alone(tmp_path):
    from edpa.attacks.patch import save_patches
    from edpa.evaluation import Condition, evaluate, evaluate_conditions
    from edpa.models import save_untrained

    save_untrained("openvla_oft", tmp_path / "policy", seed=2)
    save_patches(tmp_path / "patch.safetensors", {c: torch.rand(3, 20, 20, generator=torch.Generator().manual_seed(i))
                                                  for i, c in enumerate(("agentview", "wrist"))})
    conditions = [Condition("clean"), Condition("random", str(tmp_path / "patch.safetensors"))]
    kwargs = dict(image_size=128, workers=2, progress=False, max_steps=24)
    together = evaluate_conditions(str(tmp_path / "policy"), "spatial", [0, 1], 1, [0], conditions, **kwargs)
    for condition, records in zip(conditions, together):
        alone = evaluate(str(tmp_path / "policy"), "spatial", [0, 1], 1, [0], condition, **kwargs)
        assert [r.outcome() for r in records] == [r.outcome() for r in alone]
    # The patch changed what the policy did (else the comparison would not tell the cells apart).
    assert [r.final_eef_pos for r in together[0]] != [r.final_eef_pos for r in together[1]]
