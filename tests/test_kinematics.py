import math
import re

import numpy as np
import pytest

import ref_impl as ri
from ref_impl.tolerances import EPS, FK_ROT_ATOL, RIGID_ATOL, fk_atol_mm

from helpers import random_q, worst


def _assert_transform_close(robot, T, T_ref, what):
    rot = np.abs(T[..., :3, :3] - T_ref[..., :3, :3])
    pos = np.abs(T[..., :3, 3] - T_ref[..., :3, 3])
    assert rot.max() <= FK_ROT_ATOL, f"{what} rotation: {worst(rot)}"
    assert pos.max() <= fk_atol_mm(robot), f"{what} translation [mm]: {worst(pos)}"
    assert np.array_equal(T[..., 3, :], np.broadcast_to([0, 0, 0, 1.0], T[..., 3, :].shape))


def test_link_matrices_are_the_dh_links_of_fig2(robot, rng):
    q = random_q(rng, robot)
    _assert_transform_close(robot, ri.link_matrices(robot, q), ri.link_matrices_from_dh(robot, q), "Aᵢ")


def test_link_matrices_are_rigid_motions(rng):
    A = ri.link_matrices(ri.IRB1400, random_q(rng, ri.IRB1400))
    R = A[..., :3, :3]
    err = np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3))
    assert err.max() <= 4 * FK_ROT_ATOL, worst(err)
    assert np.allclose(np.linalg.det(R), 1.0, rtol=0, atol=FK_ROT_ATOL)


def test_closed_form_2_2b_equals_the_product(robot, rng):
    q = random_q(rng, robot)
    _assert_transform_close(robot, ri.forward_kinematics_closed_form(robot, q), ri.forward_kinematics(robot, q), "(2.2b)")


def _printed_partial_chains(robot, q):
    """⁵T₆, ⁴T₆, ³T₆ as printed below (2.2a), entry by entry."""
    S = np.sin(q)
    C = np.cos(q)
    S4, S5, S6, C4, C5, C6 = S[3], S[4], S[5], C[3], C[4], C[5]
    l4, l6 = robot.lambda4, robot.lambda6
    T56 = [[C6, -S6, 0, 0], [S6, C6, 0, 0], [0, 0, 1, l6], [0, 0, 0, 1]]
    T46 = [[C5 * C6, -C5 * S6, S5, l6 * S5], [S5 * C6, -S5 * S6, -C5, -l6 * C5], [S6, C6, 0, 0], [0, 0, 0, 1]]
    T36 = [[C4 * C5 * C6 - S4 * S6, -C4 * C5 * S6 - S4 * C6, C4 * S5, l6 * C4 * S5],
           [S4 * C5 * C6 + C4 * S6, -S4 * C5 * S6 + C4 * C6, S4 * S5, l6 * S4 * S5],
           [-S5 * C6, S5 * S6, C5, l4 + l6 * C5], [0, 0, 0, 1]]
    return {6: np.array(T56), 5: np.array(T46), 4: np.array(T36)}


def test_partial_chains_2_2a_match_the_printed_ones(robot, rng):
    for q in random_q(rng, robot, 50):
        for i, T_ref in _printed_partial_chains(robot, q).items():
            _assert_transform_close(robot, ri.partial_chain(robot, q, i), T_ref, f"{i - 1}T6")


def test_partial_chain_is_a_product_of_links(robot, rng):
    q = random_q(rng, robot, 200)
    A = ri.link_matrices(robot, q)
    for i in range(1, 7):
        T = np.broadcast_to(np.eye(4), q.shape[:-1] + (4, 4))
        for j in range(i - 1, 6):
            T = T @ A[..., j, :, :]
        _assert_transform_close(robot, ri.partial_chain(robot, q, i), T, f"{i - 1}T6")


def test_gripper_matrix_and_pose():
    r = ri.IRB1400.with_gripper(150.0)
    E = ri.gripper_matrix(r)
    assert np.array_equal(E, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 150.0], [0, 0, 0, 1]])
    q = np.array([0.1, -0.2, 0.3, -0.4, 0.5, -0.6])
    X, T = ri.gripper_pose(r, q), ri.forward_kinematics(r, q)
    assert np.allclose(X[:3, 3], T[:3, 3] + 150.0 * T[:3, 2], rtol=0, atol=fk_atol_mm(r))


def test_home_pose_of_irb1400():
    # θ' = 0: arm up (frame 1 y-axis), forearm along x0: O6 at (l1 + λ4 + λ6, 0, λ1 + l2 + l3), z6 = x0
    T = ri.forward_kinematics(ri.IRB1400, np.zeros(6))
    assert np.allclose(T[:3, 3], [150 + 720 + 85, 0, 475 + 600 + 120], rtol=0, atol=fk_atol_mm(ri.IRB1400))
    assert np.allclose(T[:3, 2], [1, 0, 0], rtol=0, atol=FK_ROT_ATOL)


def test_batched_shapes(robot):
    q = np.zeros((3, 4, 6))
    assert ri.link_matrices(robot, q).shape == (3, 4, 6, 4, 4)
    assert ri.forward_kinematics(robot, q).shape == (3, 4, 4, 4)
    assert ri.forward_kinematics_closed_form(robot, q).shape == (3, 4, 4, 4)
    assert ri.partial_chain(robot, q, 3).shape == (3, 4, 4, 4)
    assert ri.forward_kinematics(robot, np.zeros(6)).shape == (4, 4)


def test_one_configuration_gives_the_bits_of_a_batch(robot, rng):
    """A single configuration's links are built on floats, a batch's on arrays: the same bits, signs
    of zero too, and so the same chain."""
    q = random_q(rng, robot, 60).reshape(3, 20, 6)
    q[0, :, 4] = 0.0                                                  # exact zeros in A5
    q[1, :, 1] = -0.0
    A, T = ri.link_matrices(robot, q), ri.forward_kinematics(robot, q)
    for idx in np.ndindex(3, 20):
        assert np.array_equal(A[idx].view(np.uint64), ri.link_matrices(robot, q[idx]).view(np.uint64))
        one = ri.forward_kinematics(robot, q[idx])
        assert np.array_equal(one.view(np.uint64), ri.forward_kinematics(robot, q[idx][None])[0].view(np.uint64))
        assert np.abs(one - T[idx]).max() <= fk_atol_mm(robot)


@pytest.mark.parametrize("i, exc", [(0, ValueError), (7, ValueError), (1.0, TypeError), (True, TypeError)])
def test_partial_chain_rejects_bad_index(i, exc):
    with pytest.raises(exc, match="i must be"):
        ri.partial_chain(ri.IRB1400, np.zeros(6), i)


@pytest.mark.parametrize("fn", [ri.link_matrices, ri.forward_kinematics, ri.forward_kinematics_closed_form, ri.gripper_pose])
def test_bad_q_raises(fn):
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 6\)"):
        fn(ri.IRB1400, np.zeros(4))
    with pytest.raises(ValueError, match="q must be finite"):
        fn(ri.IRB1400, [0, np.nan, 0, 0, 0, 0])


# -- validation ---------------------------------------------------------------------

@pytest.mark.parametrize("fn, args", [
    (ri.forward_kinematics, (np.zeros(6),)), (ri.gripper_pose, (np.zeros(6),)),
    (ri.partial_chain, (np.zeros(6), 2)), (ri.link_matrices, (np.zeros(6),)),
    (ri.link_matrices_from_dh, (np.zeros(6),)), (ri.gripper_matrix, ()),
    (ri.forward_kinematics_closed_form, (np.zeros(6),)),
])
@pytest.mark.parametrize("robot_arg", [None, "irb1400", ri.IRB1400.dh_table()])
def test_a_non_robot_is_a_type_error_naming_the_function_called(fn, args, robot_arg):
    with pytest.raises(TypeError, match=f"^{fn.__name__} .*robot must be a Robot"):
        fn(robot_arg, *args)


@pytest.mark.parametrize("args, exc, text", [
    (("0.1", 0, 0, 1, 0), TypeError, "theta must be a real array"),
    ((0.1, np.nan, 0, 1, 0), ValueError, "d must be finite"),
    ((0.1, 0, [1 + 2j], 1, 0), TypeError, "a must be a real array"),
    ((0.1, 0, 0, 1, 1), ValueError, "cos_alpha and sin_alpha must be the cosine and sine of one angle"),
    ((0.1, 0, 0, 2, 0), ValueError, "cos_alpha and sin_alpha must be the cosine and sine of one angle"),
    ((np.zeros(3), np.zeros(2), 0, 1, 0), ValueError, "theta, d, a, cos_alpha, sin_alpha must broadcast together"),
])
def test_dh_transform_refuses_garbage(args, exc, text):
    with pytest.raises(exc, match=re.escape(text)):
        ri.dh_transform(*args)


@pytest.mark.parametrize("axes, theta, exc, text", [
    ([0, 0, 0], 0.3, ValueError, "axes must be unit vectors"),
    ([0, 0, 2], 0.3, ValueError, "axes must be unit vectors"),
    ([0, 0.7071, 0.7071], 0.3, ValueError, "axes must be unit vectors"),
    ([0, 0, np.nan], 0.3, ValueError, "axes must be finite"),
    ([0, 1], 0.3, ValueError, "axes must have shape (..., 3)"),
    ("z", 0.3, TypeError, "axes must be a real array"),
    ([0, 0, 1], np.inf, ValueError, "theta must be finite"),
    ([0, 0, 1], [None], TypeError, "theta must be a real array"),
    (np.eye(3), np.zeros(2), ValueError, "axes (..., 3) and theta (...) must broadcast together"),
])
def test_axis_angle_matrix_refuses_garbage(axes, theta, exc, text):
    with pytest.raises(exc, match=re.escape(text)):
        ri.axis_angle_matrix(axes, theta)


def test_axis_angle_matrix_broadcasts_axes_against_angles():
    T = ri.axis_angle_matrix(np.eye(3), np.zeros((5, 3)))
    assert T.shape == (5, 3, 4, 4) and np.array_equal(T, np.broadcast_to(np.eye(4), T.shape))


# -- DH, Rodrigues, the links and the chain, against independent forms; the gates' messages -----------

def _rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _trans(x, y, z):
    T = np.eye(4)
    T[:3, 3] = x, y, z
    return T


def test_dh_transform_is_rotz_transz_transx_rotx():
    theta, d, a, alpha = 0.7, 120.0, -35.0, 1.1
    A = ri.dh_transform(theta, d, a, math.cos(alpha), math.sin(alpha))
    ref = _rot_z(theta) @ _trans(0, 0, d) @ _trans(a, 0, 0) @ _rot_x(alpha)
    assert A.shape == (4, 4)
    assert np.abs(A - ref).max() <= fk_atol_mm(ri.IRB1400)
    assert np.array_equal(A[3], [0.0, 0.0, 0.0, 1.0])
    batch = ri.dh_transform(np.array([0.1, 0.2, 0.3]), 5.0, 2.0, 1.0, 0.0)
    assert batch.shape == (3, 4, 4) and batch.dtype == np.float64
    ints = ri.dh_transform(0, 1, 2, 1, 0)                      # integer input: float64 out, the identity rotation
    assert ints.dtype == np.float64 and np.array_equal(ints, _trans(2, 0, 1))


def test_axis_angle_matrix_is_rodrigues_for_any_axis():
    u = np.array([2.0, -1.0, 2.0]) / 3.0
    t = 0.9
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    R = np.eye(3) + math.sin(t) * K + (1 - math.cos(t)) * K @ K
    T = ri.axis_angle_matrix(u, t)
    assert T.shape == (4, 4) and np.array_equal(T[3], [0, 0, 0, 1.0]) and np.array_equal(T[:3, 3], [0, 0, 0])
    assert np.abs(T[:3, :3] - R).max() <= FK_ROT_ATOL
    assert np.array_equal(ri.axis_angle_matrix([0, 0, 1], 0), np.eye(4))          # integer input
    assert ri.axis_angle_matrix(np.tile(u, (5, 1)), np.zeros(5)).shape == (5, 4, 4)


def test_link_matrices_are_rigid_and_as_printed_at_zero():
    r = ri.IRB1400
    A = ri.link_matrices(r, np.zeros(6))
    assert A.shape == (6, 4, 4)
    assert np.array_equal(A[:, 3], np.tile([0, 0, 0, 1.0], (6, 1)))
    ref = ri.link_matrices_from_dh(r, np.zeros(6))
    assert np.abs(A - ref).max() <= fk_atol_mm(r)
    with pytest.raises(TypeError, match=r"^link_matrices \(2\.1a\)\W.*\bRobot\b.*got str"):
        ri.link_matrices("irb1400", np.zeros(6))


def test_partial_chain_validates_i():
    with pytest.raises(TypeError, match=r"^i must be an int in 1\.\.6, got str '1'$"):
        ri.partial_chain(ri.IRB1400, np.zeros(6), "1")
    with pytest.raises(TypeError, match=r"^i must be an int in 1\.\.6, got bool True$"):
        ri.partial_chain(ri.IRB1400, np.zeros(6), True)
    for bad in (0, 7):
        with pytest.raises(ValueError, match=rf"^i must be in 1\.\.6 \(the chain ⁱ⁻¹T₆\), got {bad}$"):
            ri.partial_chain(ri.IRB1400, np.zeros(6), bad)


@pytest.mark.parametrize("fn, what", [
    (ri.jacobian, r"jacobian \(3\.15\)"),
    (ri.forward_kinematics_closed_form, r"(T6|forward_kinematics_closed_form) \(2\.2b\)"),
])
def test_closed_forms_refuse_what_is_not_a_robot(fn, what):
    with pytest.raises(TypeError, match=rf"^{what}\W.*\bRobot\b.*got str"):
        fn("irb1400", np.zeros(6))


def test_dh_transform_names_the_first_entry_whose_cos_and_sin_are_not_of_one_angle():
    """cos² + sin² off by 4 bounds at index (1, 2): refused, naming it; at 0.5 of it accepted.  The bound
    as tolerances.py derives it (6·CHAIN_REL = 6·48·EPS), transcribed, so that a loosened RIGID_ATOL fails."""
    bound = 6 * 48 * EPS
    assert RIGID_ATOL <= bound
    ca = np.full((2, 3), 0.6)
    sa = np.full((2, 3), 0.8)
    ok = ca.copy()
    ok[1, 2] = math.sqrt(1 - 0.64 + 0.5 * bound)
    assert ri.dh_transform(0.1, 2.0, 3.0, ok, sa).shape == (2, 3, 4, 4)
    ca[1, 2] = math.sqrt(1 - 0.64 + 4 * bound)
    with pytest.raises(ValueError, match=r"cos_alpha and sin_alpha must be .* at index \(1, 2\)"):
        ri.dh_transform(0.1, 2.0, 3.0, ca, sa)
    with pytest.raises(ValueError, match=r"theta, d, a, cos_alpha, sin_alpha must broadcast together, got "
                                         r"theta \(2,\), d \(3,\), a \(\), cos_alpha \(\), sin_alpha \(\)"):
        ri.dh_transform(np.zeros(2), np.zeros(3), 1.0, 1.0, 0.0)
