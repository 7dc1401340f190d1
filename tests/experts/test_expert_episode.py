"""Real expert episodes on LIBERO (physics only); success is LIBERO's own check."""

import numpy as np
import pytest

from edpa.data.collection import run_expert
from edpa.envs import LiberoEnv


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.parametrize("suite, task, init", [
    ("spatial", 0, 0),  # pick-and-place onto a plate (bowl rim pinch)
    ("goal", 0, 0),  # "open the middle drawer of the cabinet" (horizontal pinch of the handle bar)
    ("goal", 7, 0),  # "turn on the stove" (pinch the knob, turn the wrist about its pivot)
    ("long", 2, 0),  # "turn on the stove and put the moka pot on it" (knob, then a handle grasp)
    ("long", 1, 0),  # two boxes into one basket: leaving the basket must not hook and drag its wall
    ("long", 0, 2),  # a box on the floor beside the table must not lower the carry height under the basket rim
    ("long", 3, 0),  # bowl into the bottom drawer, then close it by pushing the handle (leaned hand)
    ("goal", 3, 0),  # open the top drawer, then a leaned pick of the bowl under the opened drawer
    ("spatial", 4, 3),  # a bowl deep in an opened top drawer: only grazed overhead, so the upright pick (in time)
])
def test_expert_solves_a_task_from_a_fixed_init_state(suite, task, init):
    env = LiberoEnv((suite, task), cameras=())
    result = run_expert(env, rng=np.random.default_rng(0), init_state_index=init)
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
