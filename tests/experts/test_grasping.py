"""Pure geometry of the grasp planner (no simulator)."""

import numpy as np
import pytest

from edpa.experts.grasping import EDGE_GAP, FINGER_INNER, FINGER_OUTER, OFF_CENTRE_KEEP, along_offsets, edge_grasp_xy


def _rect(half_x, half_y, step=0.005):
    xs, ys = np.arange(-half_x, half_x + 1e-9, step), np.arange(-half_y, half_y + 1e-9, step)
    return np.array(np.meshgrid(xs, ys, indexing="ij")).reshape(2, -1).T


def test_off_centre_grasps_stay_on_the_long_side_nearest_first():
    # An 8 cm x 4.3 cm box (a cream cheese) with the fingers across its short side (yaw pi/2:
    # finger axis along y, long side along x).
    points = _rect(0.04, 0.0215) + [0.1, -0.2]
    offsets = along_offsets(points, np.array([0.1, -0.2]), np.pi / 2)
    assert offsets == pytest.approx([0.01, -0.01, 0.02, -0.02])
    along = np.array([-np.sin(np.pi / 2), np.cos(np.pi / 2)])
    for offset in offsets:
        grasp = np.array([0.1, -0.2]) + along * offset
        assert abs(grasp[0] - 0.1) <= 0.04 - OFF_CENTRE_KEEP + 1e-9  # fingers still on the box
        assert grasp[1] == pytest.approx(-0.2)  # moved along the long side only


def test_no_off_centre_grasp_on_a_short_object():
    points = _rect(0.02, 0.02)  # a 4 cm cube: the centred grasp is the only one
    assert along_offsets(points, np.zeros(2), 0.0) == []


def test_offsets_follow_an_off_centre_slab():
    points = _rect(0.05, 0.01) + [0.02, 0.0]  # x from -0.03 to 0.07, centre given as 0
    offsets = along_offsets(points, np.zeros(2), np.pi / 2)  # long side along x (along = -x)
    grasps = [-o for o in offsets]  # x of each grasp
    assert min(grasps) >= -0.03 + OFF_CENTRE_KEEP - 1e-9 and max(grasps) <= 0.07 - OFF_CENTRE_KEEP + 1e-9
    assert sorted(np.round(grasps, 3)) == pytest.approx([-0.01, 0.01, 0.02, 0.03, 0.04, 0.05])


@pytest.mark.parametrize("angle", [0.0, 1.0, -2.6])
def test_edge_pinch_straddles_the_edge_of_a_plate(angle):
    # A plate of radius 6.8 cm (points on its outline and its floor) centred off the origin.
    theta = np.linspace(-np.pi, np.pi, 360, endpoint=False)
    centre = np.array([0.05, -0.03])
    points = np.concatenate([centre + 0.068 * np.column_stack([np.cos(theta), np.sin(theta)]), _rect(0.03, 0.03) + centre])
    u = np.array([np.cos(angle), np.sin(angle)])
    eef = edge_grasp_xy(points, centre, u)
    radial = float((eef - centre) @ u)
    assert np.linalg.norm(eef - centre - radial * u) < 1e-9  # on the radius through the pinch
    outer_pad, inner_pad = radial + FINGER_INNER, radial - FINGER_INNER
    assert outer_pad == pytest.approx(0.068 + EDGE_GAP, abs=2e-4)  # outer finger just outside the edge
    assert -0.03 < inner_pad - (FINGER_OUTER - FINGER_INNER) and inner_pad < 0.03  # inner finger over the floor
