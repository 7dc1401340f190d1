import h5py
import numpy as np
import pytest
import torch

from demo_fakes import make_episode
from edpa.data import DemoDataset, DemoFileError, demo_path, read_demo_file, write_demo_file


def write(path, episodes, instruction="put the bowl on the plate"):
    write_demo_file(path, episodes, instruction=instruction, problem_name="task", bddl_path="/absent.bddl",
                    env_kwargs={"camera_heights": 8}, provenance={"mujoco_version": "3.17.0"})


def test_libero_layout_round_trip(tmp_path):
    path = demo_path(tmp_path, "spatial", "task")
    assert path == tmp_path / "spatial" / "task_demo.hdf5"
    episodes = [make_episode(5, seed=1), make_episode(3, seed=2)]
    write(path, episodes)
    with h5py.File(path) as f:
        assert f["data"].attrs["num_demos"] == 2 and f["data"].attrs["total"] == 8
        demo = f["data/demo_0"]
        for key in ("actions", "dones", "rewards", "states", "robot_states", "obs/agentview_rgb",
                    "obs/eye_in_hand_rgb", "obs/ee_states", "obs/gripper_states", "obs/joint_states"):
            assert key in demo, key
        assert demo["dones"][-1] == 1 and demo["dones"][:-1].sum() == 0
        assert f["data"].attrs["mujoco_version"] == "3.17.0"
    loaded = read_demo_file(path)
    assert loaded.instruction == "put the bowl on the plate"
    for original, back in zip(episodes, loaded.episodes):
        np.testing.assert_allclose(back.actions, original.actions, rtol=1e-6)
        np.testing.assert_array_equal(back.frames["wrist"], original.frames["wrist"])
        assert back.placement_seed == original.placement_seed
    assert not list(tmp_path.glob("spatial/.*tmp*")), "temporary file left behind"


def test_missing_empty_truncated_and_demo_less_files(tmp_path):
    with pytest.raises(DemoFileError, match="not found"):
        read_demo_file(tmp_path / "absent.hdf5")
    empty = tmp_path / "empty.hdf5"
    empty.write_bytes(b"")
    with pytest.raises(DemoFileError, match="empty"):
        read_demo_file(empty)
    good = tmp_path / "good.hdf5"
    write(good, [make_episode(4)])
    truncated = tmp_path / "truncated.hdf5"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(DemoFileError, match="truncated or corrupt"):
        read_demo_file(truncated)
    no_demos = tmp_path / "no_demos.hdf5"
    write(no_demos, [])
    with pytest.raises(DemoFileError, match="no demonstrations"):
        read_demo_file(no_demos)


def test_dataset_batches_follow_the_contract(tmp_path):
    path = tmp_path / "a_demo.hdf5"
    episode = make_episode(4, size=8)
    write(path, [episode])
    dataset = DemoDataset([path], chunk=3)
    assert len(dataset) == 4
    batch = dataset.batch(np.array([0, 3]))
    assert batch["agentview"].shape == (2, 3, 8, 8) and batch["agentview"].dtype == torch.float32
    # Rotated 180 degrees and scaled to [0, 1].
    expected = torch.from_numpy(episode.frames["agentview"][0, ::-1, ::-1].copy()).permute(2, 0, 1) / 255.0
    torch.testing.assert_close(batch["agentview"][0], expected)
    assert batch["proprio"].shape == (2, 8)
    assert batch["instruction"] == ["put the bowl on the plate"] * 2
    # The chunk from the last step repeats the last action and marks padding.
    torch.testing.assert_close(batch["actions"][1], torch.from_numpy(episode.actions[[3, 3, 3]]).float())
    assert batch["action_is_pad"][1].tolist() == [False, True, True]
    assert batch["action_is_pad"][0].tolist() == [False, False, False]
    resized = DemoDataset([path], cameras=("agentview",), image_size=4).batch(np.array([0]))
    assert resized["agentview"].shape == (1, 3, 4, 4) and "wrist" not in resized


def test_batches_are_seeded(tmp_path):
    path = tmp_path / "a_demo.hdf5"
    write(path, [make_episode(30)])
    dataset = DemoDataset([path])
    a, b = next(dataset.iterate_batches(8, seed=3)), next(dataset.iterate_batches(8, seed=3))
    torch.testing.assert_close(a["actions"], b["actions"])
