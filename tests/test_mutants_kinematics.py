"""ref_impl.kinematics and ref_impl.jacobian: tests that kill mutants the module tests leave alive."""
from __future__ import annotations

import math

import numpy as np
import pytest

import ref_impl as ri
from ref_impl.tolerances import EPS, FK_ROT_ATOL, RIGID_ATOL, fk_atol_mm, jacobian_atol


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


def test_jacobian_of_any_batch_shape_is_its_entries(rng):
    q = rng.uniform(-1, 1, size=(2, 3, 6))
    J = ri.jacobian(ri.IRB1400, q)
    assert J.shape == (2, 3, 6, 6)
    assert np.array_equal(J[1, 2], ri.jacobian(ri.IRB1400, q[1, 2]))


def test_jacobian_from_links_keeps_float64_and_takes_batched_axes(rng):
    r = ri.IRB1400
    q = rng.uniform(-1, 1, size=(4, 6))
    A = ri.link_matrices(r, q)
    z = np.broadcast_to([0.0, 0.0, 1.0], (4, 6, 3))               # batched axes (..., n, 3): z again
    assert np.abs(ri.jacobian_from_links(A, z) - ri.jacobian_from_links(A)).max() <= jacobian_atol(r).max()
    Aint = np.tile(np.eye(4, dtype=int), (3, 1, 1))
    Aint[:, 0, 3] = [1, 2, 3]
    J = ri.jacobian_from_links(Aint)
    assert J.dtype == np.float64 and J.shape == (6, 3)
    with pytest.raises(ValueError, match=r"^axes must have shape \(\.\.\., 6, 3\), got \(5, 3\)$"):
        ri.jacobian_from_links(A, np.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"^A must have shape \(\.\.\., n, 4, 4\)( with n ≥ 1)?, got \(4, 4\)$"):
        ri.jacobian_from_links(np.eye(4))


def test_gripper_to_flange_differentials_names_its_units():
    r = ri.IRB1400.with_gripper(150.0)
    d7 = np.array([1.0, 2.0, 3.0, 0.01, 0.02, 0.03])
    d6 = ri.gripper_to_flange_differentials(r, d7)
    assert np.allclose(d6, [1.0 - 150 * 0.02, 2.0 + 150 * 0.01, 3.0, 0.01, 0.02, 0.03], rtol=0, atol=8 * EPS * 150)
    with pytest.raises(ValueError, match=r"^d7 must have shape \(\.\.\., 6\) \[mm, mm, mm, rad, rad, rad\], got \(5,\)$"):
        ri.gripper_to_flange_differentials(r, np.zeros(5))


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
