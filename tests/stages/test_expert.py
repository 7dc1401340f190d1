import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def run_expert_stage(tmp_path, params_text, suite="spatial", *options):
    params = tmp_path / "params.yaml"
    params.write_text(params_text)
    return subprocess.run(
        [sys.executable, "stages/expert.py", suite, "--params", str(params), "--metrics-dir", str(tmp_path / "metrics"),
         *options],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )


def test_bad_inits_exit_with_one_line(tmp_path):
    result = run_expert_stage(tmp_path, "expert:\n  inits: 51\n")
    assert result.returncode == 2
    assert result.stderr.strip().splitlines()[-1].startswith("error: expert.inits: must be in [1, 50], got 51")


@pytest.mark.parametrize("option", [["--tasks", "3-12"], ["--inits", "x"], ["--inits", "50"]])
def test_bad_index_option_exits_with_one_line(tmp_path, option):
    result = run_expert_stage(tmp_path, "{}\n", "spatial", *option)
    assert result.returncode == 2
    assert f"{option[0]} '{option[1]}': expected indices in" in result.stderr


def test_unknown_suite_exits_with_one_line(tmp_path):
    result = run_expert_stage(tmp_path, "{}\n", suite="kitchen")
    assert result.returncode == 2
    assert "unknown suite 'kitchen'" in result.stderr.strip().splitlines()[-1]


@pytest.mark.slow
def test_expert_measures_success_on_fixed_init_states(tmp_path):
    result = run_expert_stage(tmp_path, "tasks: [0]\nexpert:\n  inits: 2\n  workers: 1\n")
    assert result.returncode == 0, result.stderr[-2000:]
    metrics = json.loads((tmp_path / "metrics" / "expert_spatial.json").read_text())
    (task,) = metrics["per_task"].values()
    assert task["episodes"] == 2 and metrics["init_states"] == [0, 1]
    # Spatial task 0's expert solves every one of the 50 init states (reports/metrics/expert_spatial.json).
    assert task["success_rate"] == 1.0 and task["failures"] == {} and 0 < task["mean_steps"] < 220
    assert metrics["lowest_task_success_rate"] == 1.0
    assert json.loads((tmp_path / "timings" / "expert_spatial.json").read_text())["wall_time_s"] > 0


@pytest.mark.slow
def test_expert_index_options_replace_the_params(tmp_path):
    result = run_expert_stage(tmp_path, "tasks: [0]\nexpert:\n  inits: 50\n  workers: 1\n", "object",
                              "--tasks", "1", "--inits", "7")
    assert result.returncode == 0, result.stderr[-2000:]
    metrics = json.loads((tmp_path / "metrics" / "expert_object.json").read_text())
    (task,) = metrics["per_task"].values()
    assert task["task_index"] == 1 and metrics["init_states"] == [7] and task["episodes"] == 1
