import json
import subprocess
import sys
from pathlib import Path

import pytest

from edpa.data import DemoDataset, read_demo_file

ROOT = Path(__file__).resolve().parents[2]


def run_collect(tmp_path, params_text, suite="spatial"):
    params = tmp_path / "params.yaml"
    params.write_text(params_text)
    return subprocess.run(
        [sys.executable, "stages/collect.py", suite, "--params", str(params), "--out-root", str(tmp_path / "demos"),
         "--metrics-dir", str(tmp_path / "metrics")],
        cwd=ROOT, capture_output=True, text=True, timeout=1200,
    )


def test_bad_params_exit_with_one_line(tmp_path):
    result = run_collect(tmp_path, "collect:\n  demos_per_tsk: 3\n")
    assert result.returncode == 2
    assert result.stderr.strip().splitlines()[-1].startswith("error: collect.demos_per_tsk: unknown key")


def test_unknown_suite_exits_with_one_line(tmp_path):
    result = run_collect(tmp_path, "{}\n", suite="kitchen")
    assert result.returncode == 2
    assert "unknown suite 'kitchen'" in result.stderr.strip().splitlines()[-1]


@pytest.mark.slow
def test_collect_writes_libero_demos_and_attempt_metrics(tmp_path):
    result = run_collect(tmp_path, "tasks: [0]\nenv:\n  image_size: 32\n  render_size: 64\ncollect:\n  demos_per_task: 1\n"
                                   "  max_attempts_per_task: 3\n  workers: 1\n  joint_noise: 0.02\n  extra_attempts: 0.0\n")
    assert result.returncode == 0, result.stderr[-2000:]
    metrics = json.loads((tmp_path / "metrics" / "collect_spatial.json").read_text())
    (task,) = metrics["per_task"].values()
    assert task["demos_kept"] == 1 and 1 <= task["attempts"] <= 3
    # No extra attempts: one per wave, so the only success is the last attempt.
    assert task["attempt_success_rate"] == 1 / task["attempts"]
    assert 0 < task["attempt_success_rate"] <= 1 and task["frames"] > 0
    timing = json.loads((tmp_path / "timings" / "collect_spatial.json").read_text())
    assert timing["wall_time_s"] > 0 and timing["workers"] == 1
    (path,) = (tmp_path / "demos" / "spatial").glob("*_demo.hdf5")
    demo = read_demo_file(path)
    assert demo.attrs["mujoco_version"] and demo.attrs["robosuite_version"] == "1.4.0"
    # Demos record the camera resolution (env.render_size), not the policies' (env.image_size).
    assert demo.episodes[0].frames["agentview"].shape[1:] == (64, 64, 3)
    assert len(DemoDataset([path], chunk=8)) == task["frames"]
    # The arm starts off home, as in LIBERO's init states (collect.joint_noise).
    assert demo.attrs["joint_noise"] == 0.02
    home = [0.0, -0.161, 0.0, -2.445, 0.0, 2.227, 0.785]
    assert abs(demo.episodes[0].joint_states[0] - home).max() > 0.005
