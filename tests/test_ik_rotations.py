"""ref_impl.ik.rotations: log and exp on SO(3) next to 0 and π, and the pose error ⁶ΔD₆ (judged by the
FK and the Jacobian)."""
import math

import numpy as np
import pytest

import ref_impl as ri
from ref_impl import ik
from ref_impl.ik import rotations
from ref_impl.tolerances import CHAIN_REL, EPS, FK_ROT_ATOL, fk_atol_mm

from helpers import broken_pose, random_q, worst

ROBOT = ri.IRB1400.with_gripper(150.0)
Q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])


def _pose(q):
    return ri.forward_kinematics(ROBOT, q)


def _exp(u, t):
    u = np.asarray(u, dtype=float) / np.linalg.norm(u)
    return ri.axis_angle_matrix(u, t)[:3, :3]


def test_rotation_log_exp_round_trip(rng):
    w = rng.normal(size=(500, 3))
    w *= (rng.uniform(0, math.pi, 500) / np.linalg.norm(w, axis=1))[:, None]
    w[:5] *= 0.0                                                       # the identity
    w[5:10] *= (math.pi - 1e-9) / np.linalg.norm(w[5:10], axis=1)[:, None]  # next to π
    R = ik.rotation_exp(w)
    back = ik.rotation_exp(ik.rotation_log(R))
    err = np.abs(back - R)
    assert err.max() <= 16 * CHAIN_REL, worst(err)


@pytest.mark.parametrize("u", [(0.6, -0.8, 0.0), (-0.36, 0.48, 0.8), (0.0, 0.0, -1.0), (1.0, 2.0, -2.0)])
@pytest.mark.parametrize("t", [1e-7, 0.3, 2.0, math.pi - 0.05, math.pi - 1e-6])
def test_rotation_log_is_the_rotation_vector(u, t):
    u = np.asarray(u) / np.linalg.norm(u)
    w = ik.rotation_log(_exp(u, t))
    assert w.shape == (3,)
    # the angle to 16 u relative, the axis to 16 u relative below π − 0.01 and to √u next to π
    assert abs(np.linalg.norm(w) - t) <= 16 * EPS * t
    axis_tol = 16 * EPS if t < math.pi - 0.01 else 4 * math.sqrt(EPS)
    assert np.abs(w / np.linalg.norm(w) - u).max() <= axis_tol, (w / np.linalg.norm(w), u)
    assert np.abs(ik.rotation_exp(w) - _exp(u, t)).max() <= 16 * CHAIN_REL


def test_one_rotation_gives_the_bits_of_a_batch(rng):
    """A single rotation's log is taken on floats (away from π), a batch's on arrays: the same bits,
    at the identity, at small and large angles and next to π."""
    w = rng.normal(size=(400, 3))
    angle = np.concatenate([rng.uniform(0, math.pi, 250), rng.uniform(0, 1e-7, 50), math.pi - rng.uniform(0, 1e-3, 50),
                            np.zeros(50)])
    R = ik.rotation_exp(w / np.linalg.norm(w, axis=1)[:, None] * angle[:, None])
    R[-10:] = np.eye(3)
    R[-1, :2, :2] = [[1 + EPS, -1e-9], [1e-9, 1 + EPS]]               # trace 3 + 2·EPS: cos clipped to 1
    batch = rotations.rotation_log_unchecked(R)
    for k in range(len(R)):
        assert np.array_equal(rotations.rotation_log_unchecked(R[k]).view(np.uint64), batch[k].view(np.uint64)), k


def test_rotation_log_of_the_identity_and_of_pi():
    assert np.array_equal(ik.rotation_log(np.eye(3)), np.zeros(3))
    assert np.array_equal(ik.rotation_log(np.eye(3, dtype=int)), np.zeros(3))
    w = ik.rotation_log(np.diag([1.0, -1.0, -1.0]))                 # π about x
    assert np.abs(np.abs(w) - [math.pi, 0, 0]).max() <= 4 * EPS
    batch = ik.rotation_log(np.stack([np.eye(3), np.diag([-1.0, 1.0, -1.0]), _exp((0, 0, 1), 0.5)]))
    assert batch.shape == (3, 3) and np.abs(np.abs(batch[1]) - [0, math.pi, 0]).max() <= 4 * EPS
    assert np.abs(batch[2] - [0, 0, 0.5]).max() <= 4 * EPS


def test_rotation_log_below_the_symmetric_part_branch_keeps_its_accuracy():
    u = np.array([2.0, -1.0, 2.0]) / 3
    for t in (0.15, 0.6):                                # cos t > −0.99: the skew part, accurate to a few u
        w = ik.rotation_log(_exp(u, t))
        assert np.abs(w - u * t).max() <= 16 * EPS * t


def test_rotation_exp_of_any_axis():
    for w in ([0.5, 0.0, 0.0], [0.0, -0.3, 0.4], [1e-9, 2e-9, -2e-9], [0.0, 0.0, 0.0]):
        w = np.array(w)
        t = np.linalg.norm(w)
        expected = _exp(w, t) if t > 0 else np.eye(3)
        assert np.abs(ik.rotation_exp(w) - expected).max() <= 4 * FK_ROT_ATOL
    assert ik.rotation_exp(np.zeros((4, 3))).shape == (4, 3, 3)


def test_pose_error_is_the_body_twist_to_first_order(rng):
    q = random_q(rng, ROBOT, 50)
    dq = rng.normal(size=q.shape) * 1e-7
    e = ik.pose_error(_pose(q), _pose(q + dq))
    lin = np.einsum("nij,nj->ni", ri.jacobian(ROBOT, q), dq)
    # second-order term ≤ |dq|²·reach; rounding of two FK ≤ 2·fk_atol
    atol = (6e-7) ** 2 * ROBOT.reach_mm + 2 * fk_atol_mm(ROBOT)
    assert np.abs(e - lin).max() <= atol


def test_pose_error_in_the_frame_of_the_current_pose():
    T = _pose(Q0)
    target = T.copy()
    target[:3, 3] += [1.0, 2.0, 3.0]
    target[:3, :3] = T[:3, :3] @ _exp((0, 1, 0), 0.2)
    e = ik.pose_error(T, target)
    assert np.abs(e[:3] - T[:3, :3].T @ [1.0, 2.0, 3.0]).max() <= fk_atol_mm(ROBOT)
    assert np.abs(e[3:] - [0, 0.2, 0]).max() <= 16 * CHAIN_REL


def test_pose_error_and_lin_and_circ_keep_a_rotation_next_to_pi():
    """Start and end poses 3.1 rad apart (past ROTATION_LOG_NEAR_PI_COS: the symmetric-part branch)."""
    u = np.array([-0.36, 0.48, 0.8])
    T = _pose(Q0)
    T_end = T.copy()
    T_end[:3, :3] = T[:3, :3] @ _exp(u, 3.1)
    e = ik.pose_error(T, T_end)
    assert np.allclose(e[:3], 0.0, atol=1e-12) and np.allclose(e[3:], 3.1 * u, rtol=0, atol=32 * EPS)
    poses = ik.lin_trajectory(ROBOT, Q0, T_end, 10.0, 0.5, angular_speed=1.0, frame="flange")
    assert np.allclose(poses[-1], T_end, rtol=0, atol=fk_atol_mm(ROBOT))
    mid = ik.pose_error(T, poses[len(poses) // 2])[3:]                  # the geodesic: about u all along
    assert np.allclose(np.cross(mid, u), 0.0, atol=1e-9)
    T_mid, T_arc = T.copy(), T_end.copy()
    T_mid[:3, 3] += [50.0, 30.0, 0.0]
    T_arc[:3, 3] += [100.0, 0.0, 0.0]
    arc = ik.circ_trajectory(ROBOT, Q0, T_mid, T_arc, 10.0, 0.5, frame="flange")
    assert np.allclose(arc[-1], T_arc, rtol=0, atol=fk_atol_mm(ROBOT))


# -- the gates -------------------------------------------------------------------------------------

def test_rotation_and_pose_helpers_check_their_arguments():
    with pytest.raises(ValueError, match="R must be a rigid transform"):
        ik.rotation_log(-np.eye(3))                        # a point reflection (det −1) gave NaN
    with pytest.raises(ValueError, match=r"R must have shape \(\.\.\., 3, 3\)"):
        ik.rotation_log(np.eye(4))
    with pytest.raises(ValueError, match="w must be finite"):
        ik.rotation_exp([1e308, 1e308, 0.0])
    T = _pose(Q0)                                          # T6: the same for every λ7
    with pytest.raises(ValueError, match=r"T_target\[1\] must be a rigid transform"):
        ik.pose_error(T, np.stack([T, broken_pose("skew", T)]))
    with pytest.raises(ValueError, match="do not broadcast"):
        ik.pose_error(np.stack([T] * 2), np.stack([T] * 3))


def test_pose_error_and_rotation_exp_reject_wrong_shapes():
    with pytest.raises(ValueError, match=r"T must have shape \(\.\.\., 4, 4\)"):
        ik.pose_error(np.eye(3), np.eye(4))
    with pytest.raises(ValueError, match=r"T_target must have shape"):
        ik.pose_error(np.eye(4), np.eye(3))
    with pytest.raises(ValueError, match=r"w must have shape \(\.\.\., 3\)"):
        ik.rotation_exp(np.zeros(4))
