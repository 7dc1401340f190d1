"""One real expert episode on libero_spatial (physics only); success is LIBERO's own check."""

import numpy as np
import pytest


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_expert_solves_a_spatial_task_from_a_fixed_init_state():
    from edpa.experts import make_expert
    from edpa.experts.rollout import MAX_STEPS, WARMUP_ACTION, WARMUP_STEPS, fixed_init_states, make_physics_env

    env = make_physics_env("libero_spatial", 0)
    try:
        env.reset()
        obs = env.set_init_state(fixed_init_states("libero_spatial", 0)[0])
        for _ in range(WARMUP_STEPS):
            obs, _, _, _ = env.step(WARMUP_ACTION)
        expert = make_expert(env, rng=np.random.default_rng(0), noise_scale=0.0)
        done = False
        for _ in range(MAX_STEPS["libero_spatial"]):
            action = expert.act(obs)
            assert action.shape == (7,) and np.all(np.abs(action) <= 1.0)
            obs, _, done, _ = env.step(action)
            if done or expert.gave_up:
                break
        assert not expert.gave_up, expert.failure_reason
        assert done and env.check_success()
    finally:
        env.close()


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_unsupported_goal_makes_the_expert_give_up_without_moving():
    from edpa.experts import make_expert
    from edpa.experts.rollout import make_physics_env

    env = make_physics_env("libero_spatial", 0)
    try:
        env.reset()
        env.env.parsed_problem["goal_state"] = [["stack", "akita_black_bowl_1", "plate_1"]]
        expert = make_expert(env, rng=np.random.default_rng(0))
        assert expert.gave_up and "stack" in expert.failure_reason
        np.testing.assert_array_equal(expert.act(None)[:6], np.zeros(6))
    finally:
        env.close()
