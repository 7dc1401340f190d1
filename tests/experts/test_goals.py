"""parse_goal / order_subgoals on the BDDL goals of real LIBERO tasks (no simulator)."""

import os

import pytest

from edpa.experts import (
    CloseArticulated,
    ExpertGaveUp,
    OpenArticulated,
    PlaceIn,
    PlaceOn,
    TurnOn,
    UnsupportedGoalError,
    order_subgoals,
    parse_goal,
)


def _goal(suite: str, task_id: int) -> list:
    from libero.libero import benchmark, get_libero_path
    from libero.libero.envs.bddl_utils import robosuite_parse_problem

    task = benchmark.get_benchmark_dict()[suite]().get_task(task_id)
    path = os.path.join(get_libero_path("bddl_files"), task.problem_folder, task.bddl_file)
    return robosuite_parse_problem(path)["goal_state"]


def test_spatial_goal_is_one_place_on():
    (subgoal,) = parse_goal(_goal("libero_spatial", 0))
    assert isinstance(subgoal, PlaceOn)
    assert (subgoal.obj, subgoal.target) == ("akita_black_bowl_1", "plate_1")
    assert subgoal.bddl == ["on", "akita_black_bowl_1", "plate_1"]


def test_object_goal_is_place_in_basket():
    (subgoal,) = parse_goal(_goal("libero_object", 0))
    assert isinstance(subgoal, PlaceIn)
    assert subgoal.region == "basket_1_contain_region"


@pytest.mark.parametrize(
    "task_id, expected",
    [(0, OpenArticulated), (1, PlaceOn), (3, PlaceIn), (7, TurnOn)],
)
def test_goal_suite_predicates(task_id, expected):
    (subgoal,) = parse_goal(_goal("libero_goal", task_id))
    assert isinstance(subgoal, expected)


def test_long_task_close_goes_after_putting_into_the_drawer():
    # "put the black bowl in the bottom drawer of the cabinet and close it": BDDL lists close first.
    subgoals = parse_goal(_goal("libero_10", 3))
    assert isinstance(subgoals[0], CloseArticulated)
    ordered = order_subgoals(subgoals)
    assert [type(s) for s in ordered] == [PlaceIn, CloseArticulated]


def test_long_task_stove_first_then_moka_pot():
    ordered = order_subgoals(parse_goal(_goal("libero_10", 2)))
    assert [type(s) for s in ordered] == [TurnOn, PlaceOn]


def test_close_unrelated_drawer_goes_first():
    # libero_90 task 1: "close the top drawer of the cabinet and put the black bowl on top of it".
    ordered = order_subgoals(parse_goal(_goal("libero_90", 1)))
    assert [type(s) for s in ordered] == [CloseArticulated, PlaceOn]


def test_every_libero_goal_in_the_five_suites_parses():
    from libero.libero import benchmark

    for suite in ["libero_spatial", "libero_object", "libero_goal", "libero_10", "libero_90"]:
        bench = benchmark.get_benchmark_dict()[suite]()
        for task_id in range(bench.n_tasks):
            assert parse_goal(_goal(suite, task_id)), (suite, task_id)


def test_unsupported_predicate_names_it():
    with pytest.raises(UnsupportedGoalError, match="'stack'"):
        parse_goal([["on", "a_1", "b_1"], ["stack", "a_1", "b_1"]])


def test_unsupported_is_an_expert_give_up_and_a_value_error():
    with pytest.raises(ExpertGaveUp):
        parse_goal([["up", "bowl_1"]])
    with pytest.raises(ValueError):
        parse_goal([["up", "bowl_1"]])


@pytest.mark.parametrize("bad", [[], "on bowl plate", [["on", "only_one_arg"]], [["open"]], [[]]])
def test_malformed_goals_are_rejected(bad):
    with pytest.raises(UnsupportedGoalError):
        parse_goal(bad)


def test_predicate_case_is_normalised():
    (subgoal,) = parse_goal([["On", "akita_black_bowl_1", "plate_1"]])
    assert isinstance(subgoal, PlaceOn) and subgoal.predicate[0] == "on"
