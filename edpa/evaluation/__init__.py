"""Seeded closed-loop evaluation on LIBERO: conditions (clean, patches, encoder swap), rollouts, metrics."""

from edpa.evaluation.conditions import (Condition, ConditionError, PatchPaster, check_conditions,
                                        load_condition)
from edpa.evaluation.provenance import fingerprint
from edpa.evaluation.paired import PairedComparison, compare_paired, exact_mcnemar
from edpa.evaluation.reliance import input_reliance
from edpa.evaluation.engine import EvalJob, evaluate, evaluate_conditions, run_eval_job, summarize
from edpa.evaluation.rollout import EpisodeRecord, observation_to_batch, run_policy_episode

__all__ = ["Condition", "ConditionError", "PatchPaster", "check_conditions", "load_condition", "EvalJob",
           "evaluate", "evaluate_conditions", "run_eval_job", "summarize", "fingerprint", "input_reliance",
           "PairedComparison", "compare_paired", "exact_mcnemar", "EpisodeRecord", "observation_to_batch",
           "run_policy_episode"]
