import numpy as np
import pytest

from edpa.envs import MAX_STEPS, SUITES, MissingAssetsError, UnknownSuiteError, UnknownTaskError, get_task, num_tasks
from edpa.envs import load_init_states


def test_suites_map_to_real_libero_benchmarks():
    assert SUITES["long"] == "libero_10"
    assert [num_tasks(s) for s in ("spatial", "object", "goal", "long", "libero_90")] == [10, 10, 10, 10, 90]


def test_step_limits_are_the_reference_ones():
    assert MAX_STEPS == {"spatial": 220, "object": 280, "goal": 300, "long": 520, "libero_90": 400}
    assert get_task("long", 0).max_steps == 520


def test_task_has_instruction_and_fifty_fixed_init_states():
    task = get_task("spatial", 0)
    assert task.instruction == "pick up the black bowl between the plate and the ramekin and place it on the plate"
    states = load_init_states(task)
    assert states.shape[0] == 50 and states.ndim == 2 and np.isfinite(states).all()


def test_unknown_suite_names_allowed_values():
    with pytest.raises(UnknownSuiteError, match="unknown suite 'spatail'.*spatial, object, goal, long"):
        get_task("spatail", 0)


@pytest.mark.parametrize("index", [-1, 10, "0"])
def test_unknown_task_index(index):
    with pytest.raises(UnknownTaskError, match="out of range for suite 'goal'"):
        get_task("goal", index)


def test_missing_assets_are_reported(monkeypatch, tmp_path):
    import libero.libero

    real = libero.libero.get_libero_path
    monkeypatch.setattr(libero.libero, "get_libero_path",
                        lambda key: str(tmp_path) if key == "init_states" else real(key))
    with pytest.raises(MissingAssetsError, match="initial states file missing"):
        get_task("object", 1)
