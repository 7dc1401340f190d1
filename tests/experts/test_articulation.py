"""Pure geometry of the articulated-object primitives (no simulator)."""

import numpy as np
import pytest

from edpa.experts.articulation import (
    arc_waypoint,
    door_push_point,
    frame_from_axes,
    gripper_steps_for_opening,
    handle_box,
    handle_grasp_frame,
)
from edpa.experts.motion import down_orientation


def _box(lower, upper):
    corners = np.array(np.meshgrid(*zip(lower, upper))).reshape(3, -1).T
    return corners.astype(float)


# The middle drawer of LIBERO's wooden cabinet (measured): front panel, a post, the handle bar.
FRONT = _box([-0.073, -0.161, 0.984], [0.146, -0.156, 1.053])
POST = _box([0.005, -0.161, 1.010], [0.015, -0.140, 1.021])
BAR = _box([-0.002, -0.140, 1.007], [0.087, -0.125, 1.024])
PULL = np.array([0.0, 1.0, 0.0])  # the drawer opens toward +y


def test_handle_is_the_geom_sticking_out_furthest_along_the_pull():
    centre, size = handle_box([FRONT, POST, BAR], PULL)
    np.testing.assert_allclose(centre, [0.0425, -0.1325, 1.0155], atol=1e-9)
    np.testing.assert_allclose(size, [0.089, 0.015, 0.017], atol=1e-9)


def test_frame_from_axes_is_a_rotation_with_the_given_axes():
    frame = frame_from_axes([0.0, 0.0, 1.0], [0.0, -1.0, 0.0])
    np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(frame) == pytest.approx(1.0)
    np.testing.assert_allclose(frame[:, 0], [0, 0, 1])
    np.testing.assert_allclose(frame[:, 2], [0, -1, 0])


def test_handle_grasp_points_into_the_drawer_with_fingers_across_the_bar():
    _, size = handle_box([FRONT, POST, BAR], PULL)
    frame = handle_grasp_frame(PULL, size, down_orientation(0.0))
    np.testing.assert_allclose(frame[:, 2], -PULL, atol=1e-12)  # approach against the pull
    assert abs(frame[2, 0]) == pytest.approx(1.0)  # fingers close vertically on a horizontal bar


def test_handle_grasp_takes_the_finger_sign_nearer_the_current_hand():
    size = np.array([0.089, 0.015, 0.017])
    up = handle_grasp_frame(PULL, size, frame_from_axes([0, 0, 1], [0, -1, 0]))
    down = handle_grasp_frame(PULL, size, frame_from_axes([0, 0, -1], [0, -1, 0]))
    assert up[2, 0] == pytest.approx(1.0) and down[2, 0] == pytest.approx(-1.0)


def test_vertical_bar_gets_horizontal_fingers():
    frame = handle_grasp_frame(PULL, np.array([0.015, 0.015, 0.09]), down_orientation(0.0))
    assert abs(frame[0, 0]) == pytest.approx(1.0)


def test_arc_waypoint_turns_about_the_pivot():
    pivot = np.array([1.0, 2.0, 0.5])
    moved = arc_waypoint(pivot, [0, 0, 1], pivot + [0.1, 0.0, 0.3], np.pi / 2)
    np.testing.assert_allclose(moved, pivot + [0.0, 0.1, 0.3], atol=1e-12)


def test_gripper_steps_for_opening():
    assert gripper_steps_for_opening(0.078) == 8  # fully open from fully closed
    assert gripper_steps_for_opening(0.039) == 4
    assert gripper_steps_for_opening(0.0) == 0
    assert gripper_steps_for_opening(1.0) == 8


def test_door_push_point_is_behind_the_trailing_face():
    # An open door leaf along -y from a hinge at the origin, 1 cm thick (x from 0 to 0.01).
    door = _box([0.0, -0.25, 0.0], [0.01, 0.0, 0.2])
    hinge = np.zeros(3)
    # Swinging by +90 deg about +z takes the leaf from -y to +x: its -x face trails, push from there.
    point = door_push_point(door, hinge, [0, 0, 1], swing=np.pi / 2, radius_fraction=0.8, standoff=0.03)
    assert point[0] == pytest.approx(-0.03, abs=0.01)  # the leaf runs to its far corner
    assert point[1] == pytest.approx(-0.8 * np.hypot(0.25, 0.01), abs=2e-3)
    assert point[2] == pytest.approx(0.1)
    # The other way round, the +x face trails.
    other = door_push_point(door, hinge, [0, 0, 1], swing=-np.pi / 2, radius_fraction=0.8, standoff=0.03)
    assert other[0] == pytest.approx(0.04, abs=0.01)
