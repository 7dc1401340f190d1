"""LIBERO environments: suites, tasks, the evaluation protocol and a render-on-demand wrapper."""

from edpa.envs.libero_env import CAMERAS, LiberoEnv, Observation, RenderSettings, to_policy_frame
from edpa.envs.suites import (
    MAX_STEPS,
    SUITES,
    WARMUP_STEPS,
    MissingAssetsError,
    TaskSpec,
    UnknownSuiteError,
    UnknownTaskError,
    check_suite,
    get_task,
    list_tasks,
    load_init_states,
    num_tasks,
)

__all__ = [
    "CAMERAS", "LiberoEnv", "Observation", "RenderSettings", "to_policy_frame", "MAX_STEPS", "SUITES",
    "WARMUP_STEPS", "MissingAssetsError", "TaskSpec", "UnknownSuiteError", "UnknownTaskError", "check_suite",
    "get_task", "list_tasks", "load_init_states", "num_tasks",
]
