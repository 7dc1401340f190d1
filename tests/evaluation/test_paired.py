import pytest

from edpa.evaluation import compare_paired, exact_mcnemar


def episode(task, init, success, seed=0):
    return {"suite": "spatial", "task_index": task, "init_index": init, "seed": seed, "success": success}


def test_exact_mcnemar_against_hand_values():
    # 7 vs 2 discordant: 2 * (C(9,0) + C(9,1) + C(9,2)) / 2^9 = 2 * 46 / 512
    assert exact_mcnemar(7, 2) == pytest.approx(92 / 512)
    assert exact_mcnemar(2, 7) == exact_mcnemar(7, 2)
    assert exact_mcnemar(0, 0) == 1.0 and exact_mcnemar(3, 3) == 1.0
    assert exact_mcnemar(10, 0) == pytest.approx(2 / 1024)
    with pytest.raises(ValueError):
        exact_mcnemar(-1, 2)


def test_compare_paired_counts_only_shared_episodes():
    a = [episode(0, 0, True), episode(0, 1, False), episode(1, 0, True), episode(1, 1, True)]
    b = [episode(0, 0, False), episode(0, 1, False), episode(1, 0, False), episode(1, 1, True),
         episode(2, 0, False)]  # not run under A: ignored
    result = compare_paired(a, b)
    assert result.episodes == 4
    assert (result.failure_rate_a, result.failure_rate_b) == (0.25, 0.75)
    assert (result.only_a_fails, result.only_b_fails) == (0, 2)
    assert result.p_value == pytest.approx(0.5)


def test_compare_paired_refuses_disjoint_or_duplicated_episodes():
    with pytest.raises(ValueError, match="share no episode"):
        compare_paired([episode(0, 0, True)], [episode(0, 0, True, seed=1)])
    with pytest.raises(ValueError, match="appears twice"):
        compare_paired([episode(0, 0, True), episode(0, 0, False)], [episode(0, 0, True)])
