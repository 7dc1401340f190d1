import numpy as np
import pytest

from edpa.envs import LiberoEnv, RenderSettings, to_policy_frame
from edpa.envs.libero_env import (
    UnknownCameraError,
    offscene_spotlights,
    proprio_from_raw,
    quat_xyzw_to_axis_angle,
)


def test_policy_frame_is_rotated_180_degrees():
    frame = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    rotated = to_policy_frame(frame)
    assert rotated[0, 0].tolist() == frame[1, 2].tolist()
    assert rotated[1, 2].tolist() == frame[0, 0].tolist()
    np.testing.assert_array_equal(to_policy_frame(rotated), frame)


def test_axis_angle_of_known_rotations():
    np.testing.assert_allclose(quat_xyzw_to_axis_angle([0, 0, 0, 1]), [0, 0, 0])
    half = np.sqrt(0.5)
    np.testing.assert_allclose(quat_xyzw_to_axis_angle([0, 0, half, half]), [0, 0, np.pi / 2], atol=1e-9)
    np.testing.assert_allclose(quat_xyzw_to_axis_angle([1, 0, 0, 0]), [np.pi, 0, 0], atol=1e-9)


def test_proprio_layout():
    raw = {"robot0_eef_pos": np.array([1.0, 2.0, 3.0]), "robot0_eef_quat": np.array([0, 0, 0, 1.0]),
           "robot0_gripper_qpos": np.array([0.04, -0.04])}
    np.testing.assert_allclose(proprio_from_raw(raw), [1, 2, 3, 0, 0, 0, 0.04, -0.04], rtol=1e-6)


def test_offscene_spotlights_are_the_spotlights_whose_cone_misses_every_body():
    import mujoco

    model = mujoco.MjModel.from_xml_string("""<mujoco><worldbody>
      <light name="on_the_box" pos="0 0 3" dir="0 0 -1" cutoff="30"/>
      <light name="beside_it" pos="-3 -3 4" dir="0 0 -1" cutoff="45"/>
      <light name="directional" pos="-3 -3 4" dir="0 0 -1" directional="true"/>
      <light name="switched_off" pos="-3 -3 4" dir="0 0 -1" cutoff="45" active="false"/>
      <body name="box" pos="0.5 0 0.8"><geom type="box" size="0.1 0.1 0.1"/></body>
    </worldbody></mujoco>""")
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert offscene_spotlights(model, data) == [1]
    model.body_pos[1] = [-3, -3, 0.8]  # the box now stands under the second light (and outside the first cone)
    mujoco.mj_forward(model, data)
    assert offscene_spotlights(model, data) == [0]


def test_unknown_camera_is_rejected_before_building_a_simulator():
    with pytest.raises(UnknownCameraError, match="allowed: \\['agentview', 'wrist'\\]"):
        LiberoEnv(("spatial", 0), cameras=("frontview",))


@pytest.mark.slow
def test_wrapper_observations_render_on_demand():
    env = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview", "wrist"))
    obs = env.reset(init_state_index=0)
    assert obs.images["agentview"].shape == (64, 64, 3) and obs.images["agentview"].dtype == np.uint8
    np.testing.assert_array_equal(obs.images["wrist"], obs.frames["wrist"][::-1, ::-1])
    assert obs.proprio.shape == (8,) and obs.instruction.startswith("pick up the black bowl")
    # Not asked for: not rendered.
    obs, done = env.step(np.zeros(7), render=False)
    assert obs.images == {} and done is False
    obs, _ = env.step(np.zeros(7), render=("agentview",))
    assert set(obs.images) == {"agentview"}
    # Fixed init states are deterministic.
    again = env.reset(init_state_index=0)
    first = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview",)).reset(init_state_index=0)
    np.testing.assert_array_equal(first.images["agentview"], again.images["agentview"])
    np.testing.assert_allclose(first.proprio, again.proprio)
    env.close()


@pytest.mark.slow
def test_policy_frames_are_the_rendered_frames_area_resized_as_the_demo_loader_does():
    from edpa.data.dataset import resize_frames

    env = LiberoEnv(("spatial", 0), image_size=32, render_size=64, cameras=("agentview",))
    obs = env.reset(init_state_index=0)
    assert obs.frames["agentview"].shape == (64, 64, 3) and obs.images["agentview"].shape == (32, 32, 3)
    expected = resize_frames(to_policy_frame(obs.frames["agentview"])[None], 32)[0]
    np.testing.assert_array_equal(obs.images["agentview"], expected)
    # 2x2 area average of the rotated frame, computed independently.
    rotated = to_policy_frame(obs.frames["agentview"]).astype(float)
    by_hand = rotated.reshape(32, 2, 32, 2, 3).mean(axis=(1, 3))
    assert np.abs(obs.images["agentview"] - by_hand).max() <= 0.5 + 1e-9
    env.close()


@pytest.mark.slow
def test_fast_render_settings_change_pixels_little():
    fast = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview",))
    default = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview",),
                        render_settings=RenderSettings.libero_default())
    a = fast.reset(init_state_index=3).frames["agentview"].astype(int)
    b = default.reset(init_state_index=3).frames["agentview"].astype(int)
    assert 0 < np.abs(a - b).mean() < 8


@pytest.mark.slow
def test_turning_off_offscene_spotlights_changes_pixels_by_far_less_than_one_level():
    frames = {}
    for keep in (True, False):
        env = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview", "wrist"),
                        render_settings=RenderSettings(offscene_spotlights=keep))
        frames[keep] = env.reset(init_state_index=0).frames
        model = env.raw.env.sim.model._model
        assert model.light_active.sum() == (2 if keep else 1)
        env.close()
    for camera in ("agentview", "wrist"):
        assert np.abs(frames[True][camera].astype(int) - frames[False][camera].astype(int)).mean() < 0.5


@pytest.mark.slow
def test_render_context_outlives_resets_and_draws_what_a_fresh_context_draws():
    # Two envs in one process also checks that neither draws with the other's GL objects.
    kept = LiberoEnv(("goal", 1), image_size=64, cameras=("agentview", "wrist"))
    fresh = LiberoEnv(("goal", 1), image_size=64, cameras=("agentview", "wrist"))
    context = None
    for init in (0, 1, 2):
        a = kept.reset(init_state_index=init)
        context = context or kept._render_context()
        assert kept._render_context() is context
        fresh._release_render_context()  # robosuite then builds a new context during the reset
        b = fresh.reset(init_state_index=init)
        for _ in range(2):
            for camera in ("agentview", "wrist"):
                np.testing.assert_array_equal(a.frames[camera], b.frames[camera])
            action = np.array([0.3, 0.0, -0.2, 0.0, 0.0, 0.0, -1.0])
            (a, _), (b, _) = kept.step(action), fresh.step(action)
    kept.close()
    fresh.close()


@pytest.mark.slow
def test_an_episode_does_not_depend_on_the_episodes_its_env_ran_before():
    # spatial task 4 starts with a cabinet drawer closed: LIBERO re-registers its joint sampler on every reset.
    actions = np.random.default_rng(0).uniform(-0.5, 0.5, size=(20, 7))

    def episode(env, init):
        env.reset(init_state_index=init, render=False)
        for action in actions:
            env.step(action, render=False)
        sim = env.raw.env.sim
        return np.array(sim.model.body_pos), np.array(sim.data.qpos)

    fresh = LiberoEnv(("spatial", 4), image_size=64, cameras=())
    first = episode(fresh, 1)
    fresh.close()
    reused = LiberoEnv(("spatial", 4), image_size=64, cameras=())
    episode(reused, 0)
    for _ in range(2):
        later = episode(reused, 1)
        np.testing.assert_array_equal(later[0], first[0])
        np.testing.assert_array_equal(later[1], first[1])
    reused.close()


@pytest.mark.slow
def test_a_simulator_from_the_compiled_model_cache_runs_and_draws_as_a_freshly_compiled_one():
    from edpa.envs.libero_env import _COMPILED_MODELS

    actions = np.random.default_rng(1).uniform(-0.5, 0.5, size=(8, 7))

    def episode(env):
        observation = env.reset(init_state_index=1)
        frames = [observation.frames["agentview"]]
        for action in actions:
            observation, _ = env.step(action)
            frames.append(observation.frames["agentview"])
        sim = env.raw.env.sim
        return frames, np.array(sim.data.qpos), np.array(sim.data.qvel), np.array(sim.model.body_pos)

    _COMPILED_MODELS.clear()
    _COMPILED_MODELS.restores = 0
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(_COMPILED_MODELS, "capacity", 0)  # off: every reset compiles the XML
        plain = LiberoEnv(("spatial", 4), image_size=64, cameras=("agentview",))
        compiled = episode(plain)
        plain.close()
    env = LiberoEnv(("spatial", 4), image_size=64, cameras=("agentview",))  # compiles once, keeps the model
    misses, hits = _COMPILED_MODELS.misses, _COMPILED_MODELS.hits
    env.reset(init_state_index=2)  # another init state first (its own fixture placement)
    cached = episode(env)
    # A task's XML does not depend on the init state: neither reset compiled anything, and each restored the
    # model its predecessor had used instead of copying the kept one.
    assert (_COMPILED_MODELS.misses, _COMPILED_MODELS.hits) == (misses, hits + 2)
    assert _COMPILED_MODELS.restores == 2
    for a, b in zip(compiled[0], cached[0]):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(compiled[1:], cached[1:]):
        np.testing.assert_array_equal(a, b)
    env.close()


@pytest.mark.slow
def test_a_recycled_model_is_restored_to_the_bytes_of_the_compile():
    import mujoco

    from edpa.envs.libero_env import _COMPILED_MODELS

    def model_bytes(model) -> np.ndarray:
        buffer = np.empty(mujoco.mj_sizeModel(model), np.uint8)
        mujoco.mj_saveModel(model, None, buffer)
        return buffer

    compiled_xml = []
    compile_through_cache = _COMPILED_MODELS.model

    def recording_compile(xml, recycle=None):
        compiled_xml.append(xml)
        return compile_through_cache(xml, recycle)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(_COMPILED_MODELS, "model", recording_compile)
        env = LiberoEnv(("spatial", 4), image_size=64, cameras=("agentview",))
        env.reset(init_state_index=3)
        for action in np.random.default_rng(0).uniform(-0.5, 0.5, size=(4, 7)):
            env.step(action)
    used = env.raw.env.sim.model._model
    fresh = model_bytes(mujoco.MjModel.from_xml_string(compiled_xml[-1]))
    # The reset's placement and the render settings edited the model the episode ran on.
    assert (model_bytes(used) != fresh).any()
    assert _COMPILED_MODELS.model(compiled_xml[-1], recycle=used) is used
    np.testing.assert_array_equal(model_bytes(used), fresh)
    # A model the cache did not issue is never restored: it gets a copy.
    stranger = mujoco.MjModel.from_xml_string(compiled_xml[-1])
    assert _COMPILED_MODELS.model(compiled_xml[-1], recycle=stranger) is not stranger
    env.close()


@pytest.mark.slow
def test_joint_noise_moves_the_arm_off_home_as_seeded_and_keeps_the_placement():
    env = LiberoEnv(("goal", 0), image_size=64, cameras=())
    robot = env.raw.env.robots[0]
    arm = list(robot._ref_joint_pos_indexes)
    objects = [i for i in range(env.raw.env.sim.model.nq) if i not in arm and i not in robot._ref_gripper_joint_pos_indexes]

    def start(seed, noise):
        env.reset(seed=seed, render=False, joint_noise=noise)
        return np.array(env.raw.env.sim.data.qpos)

    home = start(7, 0.0)
    noisy = start(7, 0.02)
    np.testing.assert_allclose(home[arm], robot.init_qpos, atol=2e-3)  # the 10 no-op warm-up steps sag a little
    offset = noisy[arm] - home[arm]
    assert 0.003 < np.abs(offset).mean() < 0.06  # std 0.02 rad per joint
    np.testing.assert_array_equal(start(7, 0.02), noisy)  # seeded
    assert not np.allclose(start(8, 0.02)[arm] - start(8, 0.0)[arm], offset, atol=1e-4)  # a seed of its own
    np.testing.assert_allclose(noisy[objects], home[objects], atol=2e-3)  # same placement
    with pytest.raises(ValueError, match="fixed init state"):
        env.reset(init_state_index=0, render=False, joint_noise=0.02)
    with pytest.raises(ValueError, match="joint_noise must be >= 0"):
        env.reset(seed=7, render=False, joint_noise=-0.01)
    env.close()
