"""Real expert episodes on LIBERO (physics only); success is LIBERO's own check."""

import numpy as np
import pytest

from edpa.data.collection import run_expert
from edpa.envs import LiberoEnv


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_expert_solves_a_spatial_task_from_a_fixed_init_state():
    env = LiberoEnv(("spatial", 0), cameras=())
    result = run_expert(env, rng=np.random.default_rng(0), init_state_index=0)
    assert result.success, result.reason
    assert env.raw.check_success()
    assert 0 < result.steps <= env.max_steps


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_unsupported_goal_makes_the_expert_give_up_without_moving():
    from edpa.experts import make_expert

    env = LiberoEnv(("spatial", 0), cameras=())
    env.reset(init_state_index=0)
    env.raw.env.parsed_problem["goal_state"] = [["stack", "akita_black_bowl_1", "plate_1"]]
    expert = make_expert(env.raw, rng=np.random.default_rng(0))
    assert expert.gave_up and "stack" in expert.failure_reason
    np.testing.assert_array_equal(expert.act(env.raw_obs)[:6], np.zeros(6))


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_expert_opens_a_drawer():
    # libero_goal 0: "open the middle drawer of the cabinet" (horizontal pinch of the handle bar).
    env = LiberoEnv(("goal", 0), cameras=())
    result = run_expert(env, rng=np.random.default_rng(0), init_state_index=0)
    assert result.success, result.reason
    assert env.raw.check_success()


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_expert_turns_on_the_stove():
    # libero_goal 7: "turn on the stove" (pinch the knob, turn the wrist about its pivot).
    env = LiberoEnv(("goal", 7), cameras=())
    result = run_expert(env, rng=np.random.default_rng(0), init_state_index=0)
    assert result.success, result.reason
    assert env.raw.check_success()


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_expert_grasps_a_moka_pot_by_its_handle():
    # libero_10 2: "turn on the stove and put the moka pot on it" (knob, then a part grasp).
    env = LiberoEnv(("long", 2), cameras=())
    result = run_expert(env, rng=np.random.default_rng(0), init_state_index=0)
    assert result.success, result.reason
    assert env.raw.check_success()
