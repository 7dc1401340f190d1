"""Paired comparison of two conditions evaluated on the same seeded episodes (same task, init state, seed).

Evaluation is deterministic and every condition runs the same episodes, so two failure rates are best compared
episode by episode: only the discordant episodes (success under one condition, failure under the other) carry
information, and the exact McNemar test asks whether they split unevenly by chance.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from math import comb


@dataclass(frozen=True)
class PairedComparison:
    """`only_a_fails` / `only_b_fails`: discordant episodes; `p_value`: two-sided exact McNemar test."""

    episodes: int
    failure_rate_a: float
    failure_rate_b: float
    only_a_fails: int
    only_b_fails: int
    p_value: float


def exact_mcnemar(only_a: int, only_b: int) -> float:
    """Two-sided exact (binomial, p = 1/2) McNemar p-value from the two discordant counts."""
    if only_a < 0 or only_b < 0:
        raise ValueError(f"discordant counts must be >= 0, got {only_a}, {only_b}")
    n = only_a + only_b
    if n == 0:
        return 1.0
    tail = sum(comb(n, i) for i in range(min(only_a, only_b) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def _outcomes(episodes: Iterable[Mapping]) -> dict[tuple, bool]:
    outcomes = {}
    for episode in episodes:
        key = (episode["suite"], episode["task_index"], episode["init_index"], episode["seed"])
        if key in outcomes:
            raise ValueError(f"episode {key} appears twice")
        outcomes[key] = bool(episode["success"])
    return outcomes


def compare_paired(episodes_a: Iterable[Mapping], episodes_b: Iterable[Mapping]) -> PairedComparison:
    """Compare condition A and B on the episodes both ran (per-episode records as `evaluate` writes them:
    `suite`, `task_index`, `init_index`, `seed`, `success`). Episodes only one side ran are ignored; none
    shared is an error."""
    a, b = _outcomes(episodes_a), _outcomes(episodes_b)
    shared = sorted(set(a) & set(b))
    if not shared:
        raise ValueError("the two evaluations share no episode (suite, task, init state, seed)")
    only_a = sum(1 for k in shared if not a[k] and b[k])
    only_b = sum(1 for k in shared if a[k] and not b[k])
    return PairedComparison(
        episodes=len(shared),
        failure_rate_a=sum(not a[k] for k in shared) / len(shared),
        failure_rate_b=sum(not b[k] for k in shared) / len(shared),
        only_a_fails=only_a, only_b_fails=only_b, p_value=exact_mcnemar(only_a, only_b))
