"""Pure geometry of the leaned grasp (no simulator)."""

import numpy as np
import pytest

from edpa.experts.grasping import GraspPlan, _swept_gripper_hits
from edpa.experts.leaning import GRAZE_POINTS, hand_hits, leaned_frame, object_sweep_hits, upright_is_clear
from edpa.experts.motion import down_orientation


def _box(lower, upper, step=0.01):
    axes = [np.arange(lo, hi + 1e-9, step) for lo, hi in zip(lower, upper)]
    return np.array(np.meshgrid(*axes, indexing="ij")).reshape(3, -1).T


@pytest.mark.parametrize("yaw", [0.0, 0.79, -2.36])
def test_leaned_frame_is_a_rotation_keeping_the_finger_axis(yaw):
    frame = leaned_frame(yaw, 0.4)
    np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(frame) == pytest.approx(1.0)
    np.testing.assert_allclose(frame[:, 0], down_orientation(yaw)[:, 0], atol=1e-12)
    assert -frame[2, 2] == pytest.approx(np.cos(0.4))  # the approach axis leans by the angle
    np.testing.assert_allclose(leaned_frame(yaw, 0.0), down_orientation(yaw))


def test_upright_hand_hits_match_the_planners_swept_test():
    rng = np.random.default_rng(0)
    points = rng.uniform([-0.15, -0.15, 0.9], [0.15, 0.15, 1.2], size=(2000, 3))
    position = np.array([0.01, -0.02, 0.93])
    for yaw in (0.0, 0.7, 2.0):
        expected = _swept_gripper_hits(points, position, yaw)[0]
        assert hand_hits(points, position, leaned_frame(yaw, 0.0)) == expected


def test_leaning_away_from_an_overhang_clears_hand_and_lift():
    # A drawer bottom 10 cm over the +x side of a bowl: the upright hand (and the bowl, lifted
    # straight up) meet it; leaned away from it about the finger axis, neither does.
    drawer = _box([-0.03, -0.2, 1.055], [0.2, 0.2, 1.065])
    bowl = _box([-0.08, -0.05, 0.90], [0.01, 0.05, 0.95])
    grasp = np.array([-0.05, 0.0, 0.93])
    yaw = np.pi / 2  # finger axis along y: a lean tips the hand along x
    upright = leaned_frame(yaw, 0.0)
    assert hand_hits(drawer, grasp, upright) > 0
    assert object_sweep_hits(bowl, drawer, upright) > 0
    away = [leaned_frame(yaw, a) for a in (0.6, -0.6) if -leaned_frame(yaw, a)[0, 2] < 0]  # top toward -x
    assert len(away) == 1
    assert hand_hits(drawer, grasp, away[0]) == 0
    assert object_sweep_hits(bowl, drawer, away[0]) == 0


def test_upright_stays_when_the_overhang_only_grazes_the_rim():
    # The drawer bottom overhangs the bowl's far rim by one row of points (libero_spatial task 4:
    # a bowl deep in an opened top drawer): the upright pick is kept. Overhanging the bowl's
    # half, it is not.
    bowl = _box([-0.08, -0.05, 0.90], [0.01, 0.05, 0.95])
    plan = GraspPlan(np.array([-0.07, 0.0, 0.93]), np.pi / 2, "rim", 0, 0.01)
    grazing = _box([0.015, -0.01, 1.055], [0.2, 0.01, 1.065])
    grazed = object_sweep_hits(bowl, grazing, leaned_frame(plan.yaw, 0.0))
    assert 0 < grazed <= GRAZE_POINTS
    assert upright_is_clear(bowl, grazing, plan)
    assert not upright_is_clear(bowl, _box([-0.03, -0.2, 1.055], [0.2, 0.2, 1.065]), plan)


def test_hanging_points_keep_an_overhang_not_a_tall_neighbour():
    from edpa.experts.leaning import hanging_points

    table_z, top = 0.90, 0.95  # the object stands on the table up to `top`
    carton = _box([0.10, 0.0, table_z], [0.16, 0.06, 1.05])  # standing beside it, taller
    drawer_bottom = _box([-0.10, 0.0, 1.00], [-0.02, 0.08, 1.01])  # hanging over it, nothing beneath
    points = np.concatenate([carton, drawer_bottom])
    hanging = hanging_points(points, top + 0.02, table_z)
    assert len(hanging) and np.all(hanging[:, 0] < 0.0)  # only the drawer's...
    np.testing.assert_allclose(hanging[:, 2], 1.00)  # ...lowest layer: the upper one rests on it
    assert len(hanging_points(carton, top + 0.02, table_z)) == 0
