"""ref_impl.ik: trajectories, guards, the solver and its failure statuses (judged by the FK)."""
import math

import numpy as np
import pytest

import ref_impl as ri
from ref_impl import ik
from ref_impl.tolerances import CHAIN_REL, fk_atol_mm

from helpers import random_q, worst

ROBOT = ri.IRB1400.with_gripper(150.0)
DELTA = ri.minimal_increment()



def _pose(q):
    return ri.forward_kinematics(ROBOT, q)


def test_rotation_log_exp_round_trip(rng):
    w = rng.normal(size=(500, 3))
    w *= (rng.uniform(0, math.pi, 500) / np.linalg.norm(w, axis=1))[:, None]
    w[:5] *= 0.0                                                       # the identity
    w[5:10] *= (math.pi - 1e-9) / np.linalg.norm(w[5:10], axis=1)[:, None]  # next to π
    R = ik.rotation_exp(w)
    back = ik.rotation_exp(ik.rotation_log(R))
    err = np.abs(back - R)
    assert err.max() <= 16 * CHAIN_REL, worst(err)


def test_pose_error_is_the_body_twist_to_first_order(rng):
    q = random_q(rng, ROBOT, 50)
    dq = rng.normal(size=q.shape) * 1e-7
    e = ik.pose_error(_pose(q), _pose(q + dq))
    lin = np.einsum("nij,nj->ni", ri.jacobian(ROBOT, q), dq)
    # second-order term ≤ |dq|²·reach; rounding of two FK ≤ 2·fk_atol
    atol = (6e-7) ** 2 * ROBOT.reach_mm + 2 * fk_atol_mm(ROBOT)
    assert np.abs(e - lin).max() <= atol


def test_lin_is_a_straight_line_at_the_declared_speed():
    q0 = np.array([0.1, 0.2, -0.1, 0.3, 0.6, -0.2])
    X0 = _pose(q0) @ ri.gripper_matrix(ROBOT)
    X1 = X0.copy()
    X1[:3, 3] += [30.0, -40.0, 0.0]                       # 50 mm
    speed, dt = 100.0, 0.01                               # 1 mm per via-point → 50 via-points
    T6 = ik.lin_trajectory(ROBOT, q0, X1, speed, dt)
    X = T6 @ ri.gripper_matrix(ROBOT)
    assert len(X) == 50
    p = X[:, :3, 3]
    assert np.allclose(np.diff(np.vstack([X0[:3, 3], p]), axis=0), [0.6, -0.8, 0.0], rtol=0, atol=fk_atol_mm(ROBOT))
    assert np.allclose(X[:, :3, :3], X0[:3, :3], rtol=0, atol=CHAIN_REL)
    assert np.array_equal(X[-1], X1)
    # the required flange pose is X_req E⁻¹
    assert np.allclose(T6[:, :3, 3], p - ROBOT.lambda7 * X[:, :3, 2], rtol=0, atol=fk_atol_mm(ROBOT))


def test_lin_interpolates_orientation_on_the_geodesic():
    q0 = np.array([0.1, 0.2, -0.1, 0.3, 0.6, -0.2])
    T0 = _pose(q0)
    w = np.array([0.0, 0.0, 0.5])
    T1 = T0.copy()
    T1[:3, :3] = T0[:3, :3] @ ik.rotation_exp(w)
    T = ik.lin_trajectory(ROBOT, q0, T1, 100.0, 0.01, angular_speed=1.0, frame="flange")
    assert len(T) == 50                                   # 0.5 rad at 1 rad/s in 10 ms steps
    angles = np.linalg.norm(ik.rotation_log(np.swapaxes(T0[:3, :3], 0, 1) @ T[:, :3, :3]), axis=1)
    assert np.allclose(angles, 0.5 * np.arange(1, 51) / 50, rtol=0, atol=16 * CHAIN_REL)


def test_circ_passes_through_the_mid_point():
    q0 = np.array([0.1, 0.2, -0.1, 0.3, 0.6, -0.2])
    T0 = _pose(q0)
    c = T0[:3, 3] + [0.0, 50.0, 0.0]
    Tm, T1 = T0.copy(), T0.copy()
    Tm[:3, 3] = c + [50.0, 0.0, 0.0]
    T1[:3, 3] = c + [0.0, 50.0, 0.0]                      # a half circle of radius 50 mm
    T = ik.circ_trajectory(ROBOT, q0, Tm, T1, 100.0, 0.01, frame="flange")
    r = np.linalg.norm(T[:, :3, 3] - c, axis=1)
    assert np.allclose(r, 50.0, rtol=0, atol=fk_atol_mm(ROBOT))
    assert len(T) == math.ceil(50 * math.pi / 1.0)
    assert np.min(np.linalg.norm(T[:, :3, 3] - Tm[:3, 3], axis=1)) <= 1.0
    with pytest.raises(ValueError, match="collinear"):
        Tm2 = T0.copy()
        Tm2[:3, 3] += [0, 25.0, 0]
        ik.circ_trajectory(ROBOT, q0, Tm2, T1, 100.0, 0.01, frame="flange")


@pytest.mark.parametrize("kwargs, exc, text", [
    ({"speed": 0.0}, ValueError, "speed must be finite and > 0"),
    ({"dt": -1.0}, ValueError, "dt must be finite and > 0"),
    ({"speed": "fast"}, TypeError, "speed must be a positive number"),
    ({"frame": "tool"}, ValueError, "frame must be"),
])
def test_lin_rejects_bad_input(kwargs, exc, text):
    q0 = np.zeros(6)
    args = {"speed": 100.0, "dt": 0.01, "frame": "flange"} | kwargs
    T1 = _pose(q0)
    T1[:3, 3] += 10
    with pytest.raises(exc, match=text):
        ik.lin_trajectory(ROBOT, q0, T1, args.pop("speed"), args.pop("dt"), **args)


def test_lin_rejects_a_non_rigid_pose_and_a_zero_length():
    q0 = np.zeros(6)
    bad = _pose(q0)
    bad[:3, :3] *= 2
    with pytest.raises(ValueError, match="pose_end must be a rigid transform"):
        ik.lin_trajectory(ROBOT, q0, bad, 100.0, 0.01, frame="flange")
    with pytest.raises(ValueError, match="zero length"):
        ik.lin_trajectory(ROBOT, q0, _pose(q0), 100.0, 0.01, frame="flange")


# -- the guards, as printed, and the sign chosen when the previous increment is zero -----------

def test_theta5_guard_follows_the_printed_rule():
    theta = np.array([0.1, 0.2, 0.3, 0.4, 0.3 * DELTA, 0.5])
    out, fired = ik.apply_guards(ROBOT, theta, np.array([0, 0, 0, 0, +1e-3, 0]), np.zeros(6), DELTA, DELTA)
    assert fired == ["theta5_star"] and out[4] == -DELTA                     # −sign(+)·Δ
    out, _ = ik.apply_guards(ROBOT, theta, np.array([0, 0, 0, 0, -1e-3, 0]), np.zeros(6), DELTA, DELTA)
    assert out[4] == DELTA
    assert np.array_equal(np.delete(out, 4), np.delete(theta, 4))          # the other joints stay


def test_guard_sign_when_the_previous_increment_is_zero():
    theta = np.array([0.1, 0.2, 0.3, 0.4, 0.3 * DELTA, 0.5])
    # falls back to the previous via-point's motion …
    out, _ = ik.apply_guards(ROBOT, theta, np.zeros(6), np.array([0, 0, 0, 0, -1e-3, 0]), DELTA, DELTA)
    assert out[4] == DELTA
    # … then to the side θ'5 is on …
    out, _ = ik.apply_guards(ROBOT, theta, np.zeros(6), np.zeros(6), DELTA, DELTA)
    assert out[4] == DELTA
    theta[4] = -0.3 * DELTA
    out, _ = ik.apply_guards(ROBOT, theta, np.zeros(6), np.zeros(6), DELTA, DELTA)
    assert out[4] == -DELTA
    # … and exactly on the locus to the + side
    theta[4] = 0.0
    out, _ = ik.apply_guards(ROBOT, theta, np.zeros(6), np.zeros(6), DELTA, DELTA)
    assert out[4] == DELTA


def test_theta3_guards_use_the_current_theta2():
    theta2 = 0.7
    locus = ri.singular_theta3_double_star(ROBOT, theta2)[0]
    theta = np.array([0.0, theta2, locus + 0.5 * DELTA, 0.0, 1.0, 0.0])
    out, fired = ik.apply_guards(ROBOT, theta, np.array([0, 0, -1e-3, 0, 0, 0]), np.zeros(6), DELTA, DELTA)
    assert fired == ["theta3_double_star"] and out[2] == pytest.approx(locus + DELTA, abs=4 * np.finfo(float).eps)
    star = ri.singular_theta3_star(ROBOT)
    theta[2] = star - 0.5 * DELTA
    out, fired = ik.apply_guards(ROBOT, theta, np.array([0, 0, 1e-3, 0, 0, 0]), np.zeros(6), DELTA, DELTA)
    assert fired == ["theta3_star"] and out[2] == pytest.approx(star - DELTA, abs=4 * np.finfo(float).eps)


def test_guards_leave_a_regular_configuration_alone():
    theta = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    out, fired = ik.apply_guards(ROBOT, theta, np.ones(6), np.ones(6), DELTA, DELTA)
    assert fired == [] and np.array_equal(out, theta)


# -- the solver -----------------------------------------------------------------------------

def _lin(q0, d, frame="flange"):
    T1 = _pose(q0)
    T1[:3, 3] += d
    return ik.lin_trajectory(ROBOT, q0, T1, 250.0, 0.004, frame=frame)


@pytest.mark.parametrize("method, opts", [("guarded", {}), ("plain", {}), ("dls", {}), ("dls", {"adaptive": True}),
                                          ("svd", {})])
def test_every_method_reaches_the_poses_of_a_regular_lin(method, opts):
    q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])
    poses = _lin(q0, [20.0, -10.0, 15.0])
    res = ik.solve_trajectory(ROBOT, q0, poses, method=method, **opts)
    assert res.success, res.message
    e = ik.pose_error(_pose(res.theta), poses)          # judged by the FK, not by joint values
    assert np.linalg.norm(e[:, :3], axis=1).max() <= ik.DEFAULTS["tol_mm"]
    assert np.linalg.norm(e[:, 3:], axis=1).max() <= ik.DEFAULTS["tol_rad"]


def test_plain_solve_stops_at_the_singular_home_and_the_guarded_one_passes():
    q0 = np.zeros(6)
    poses = _lin(q0, [0.0, 0.0, -20.0])
    plain = ik.solve_trajectory(ROBOT, q0, poses, method="plain")
    assert not plain.success and plain.status[0] == "singular" and "LinAlgError" in plain.message
    assert plain.failed_index == 0 and np.all(np.isnan(plain.theta))
    guarded = ik.solve_trajectory(ROBOT, q0, poses, method="guarded")
    assert guarded.success and guarded.guard_events[0] == 1
    mm, rad = ik.guard_error_bound(ROBOT, DELTA, DELTA)
    e = ik.pose_error(_pose(guarded.theta), poses)
    assert np.linalg.norm(e[:, :3], axis=1).max() <= ik.DEFAULTS["tol_mm"] + mm
    assert np.linalg.norm(e[:, 3:], axis=1).max() <= ik.DEFAULTS["tol_rad"] + rad


def test_unreachable_target_fails_with_the_via_point_named():
    q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])
    far = _pose(q0)
    far[:3, 3] = [3000.0, 0.0, 500.0]                    # outside the workspace
    poses = np.concatenate([_lin(q0, [20.0, 0.0, 0.0]), far[None]])
    res = ik.solve_trajectory(ROBOT, q0, poses, method="guarded")
    assert res.failed_index == len(poses) - 1
    assert not res.success and "unreachable" in res.status
    k = res.failed_index
    assert res.status[k] == "unreachable" and f"via-point {k}: unreachable" in res.message
    assert np.all(np.isnan(res.theta[k:])) and np.all(np.isfinite(res.theta[:k]))
    assert all(x == "not_reached" for x in res.status[k + 1:])


def test_leaving_the_joint_limits_fails_naming_the_joint():
    q0 = np.array([0.0, 0.1, 1.10, 0.0, 0.8, 0.0])       # θ'3 = 63°, limit 65°
    poses = _lin(q0, [0.0, 0.0, 60.0])
    res = ik.solve_trajectory(ROBOT, q0, poses, method="guarded")
    assert not res.success and res.status[res.failed_index] == "joint_limits"
    assert "θ'3" in res.message and "outside" in res.message


def test_no_convergence_is_bounded_and_reported():
    q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])
    poses = _lin(q0, [20.0, -10.0, 15.0])
    res = ik.solve_trajectory(ROBOT, q0, poses, method="guarded", max_iter=1)
    assert not res.success and res.status[0] == "max_iterations" and "no convergence in 1 iterations" in res.message


@pytest.mark.parametrize("kwargs, exc, text", [
    ({"method": "newton"}, ValueError, "method must be one of"),
    ({"tolerance": 1.0}, TypeError, "unknown options"),
])
def test_solver_rejects_bad_arguments(kwargs, exc, text):
    with pytest.raises(exc, match=text):
        ik.solve_trajectory(ROBOT, np.zeros(6), np.eye(4)[None], **kwargs)


def test_solver_rejects_bad_start_and_poses():
    with pytest.raises(ValueError, match="theta_start: θ'3"):
        ik.solve_trajectory(ROBOT, [0, 0, 2.0, 0, 0, 0], np.eye(4)[None])
    with pytest.raises(ValueError, match=r"poses must have shape \(n, 4, 4\)"):
        ik.solve_trajectory(ROBOT, np.zeros(6), np.eye(4))


def test_joint_speed_check():
    q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])
    res = ik.solve_trajectory(ROBOT, q0, _lin(q0, [20.0, -10.0, 15.0]))
    fast = ik.joint_speed_check(q0, res, 0.004, np.full(6, 10.0))
    slow = ik.joint_speed_check(q0, res, 0.004, np.full(6, 1e-3))
    assert fast["ok"] and fast["max_ratio"] < 1
    assert not slow["ok"] and slow["over_limit_via_points"][0] == 0
    with pytest.raises(ValueError, match="speed_limits must be 6 positive numbers"):
        ik.joint_speed_check(q0, res, 0.004, np.ones(5))


# -- methods and statuses are enums; the guards combine with every increment ----------------------

def test_methods_and_statuses_are_enums_with_the_printed_values():
    assert [m.value for m in ik.Method] == ["guarded", "plain", "dls", "svd", "guarded+dls", "guarded+svd"]
    assert [s.value for s in ik.Status] == ["converged", "converged_guarded", "max_iterations", "singular",
                                            "diverged", "joint_limits", "unreachable", "not_reached"]
    assert {m for m in ik.Method if m.guarded} == {ik.Method.GUARDED, ik.Method.GUARDED_DLS, ik.Method.GUARDED_SVD}
    assert ik.Method.GUARDED_SVD.step is ik.Method.SVD and ik.Method.GUARDED.step is ik.Method.PLAIN
    assert {s for s in ik.Status if s.solved} == {ik.Status.CONVERGED, ik.Status.CONVERGED_GUARDED}
    assert f"{ik.Status.CONVERGED_GUARDED}" == "converged_guarded"      # reports render the value


@pytest.mark.parametrize("method", ["guarded+dls", "guarded+svd"])
def test_guards_combined_with_dls_and_svd_pass_the_singular_home(method):
    q0 = np.zeros(6)
    poses = _lin(q0, [0.0, 0.0, -20.0])
    res = ik.solve_trajectory(ROBOT, q0, poses, method=method)
    assert res.success, res.message
    assert res.method is ik.Method(method) and all(isinstance(s, ik.Status) for s in res.status)
    assert res.guard_events[0] >= 1 and res.guards_fired[0][0] is ik.Guard.THETA5_STAR
    mm, rad = ik.guard_error_bound(ROBOT, DELTA, DELTA)
    e = ik.pose_error(_pose(res.theta), poses)
    assert np.linalg.norm(e[:, :3], axis=1).max() <= ik.DEFAULTS["tol_mm"] + mm
    assert np.linalg.norm(e[:, 3:], axis=1).max() <= ik.DEFAULTS["tol_rad"] + rad


# -- the guarded acceptance: within the bound of the guards that actually fired -------------------

def test_guard_error_bound_per_guard():
    R = math.hypot(ROBOT.l3, ROBOT.lambda4)
    five = ik.guard_error_bound(ROBOT, DELTA, DELTA, [ik.Guard.THETA5_STAR])
    three = ik.guard_error_bound(ROBOT, DELTA, DELTA, [ik.Guard.THETA3_DOUBLE_STAR])
    both = ik.guard_error_bound(ROBOT, DELTA, DELTA)
    assert five == (DELTA * ROBOT.lambda6, DELTA)
    assert three == (DELTA * (R + ROBOT.lambda6), DELTA)
    assert both == pytest.approx((five[0] + three[0], 2 * DELTA), rel=4 * np.finfo(float).eps)
    assert ik.guard_error_bound(ROBOT, DELTA, DELTA, [ik.Guard.THETA5_STAR] * 3) == five    # each term once
    assert ik.guard_error_bound(ROBOT, DELTA, DELTA, []) == (0.0, 0.0)
    grip = ik.guard_error_bound(ROBOT, DELTA, DELTA, [ik.Guard.THETA5_STAR], frame="gripper")
    assert grip[0] == DELTA * (ROBOT.lambda6 + ROBOT.lambda7)        # the paper's Δθ'5min·(λ6 + λ7)


def _lin_through_the_wrist_singularity():
    """A LIN of O6 whose via-point 40 is the wrist-singular pose θ' = (0, 0.3, −0.2, 0, 0, 0)
    (θ'4 = θ'6 = 0 throughout), 80 via-points of 1 mm in the arm's plane."""
    q_singular = np.array([0.0, 0.3, -0.2, 0.0, 0.0, 0.0])
    Ts = _pose(q_singular)
    d = 40.0 * np.array([0.6, 0.0, -0.8])
    T0, T1 = Ts.copy(), Ts.copy()
    T0[:3, 3] -= d
    T1[:3, 3] += d
    start = ik.solve_trajectory(ROBOT, q_singular + [0, 0, 0, 0, 0.05, 0], T0[None], method="plain", max_iter=100)
    assert start.success, start.message
    poses = ik.lin_trajectory(ROBOT, start.theta[0], T1, 250.0, 0.004, frame="flange")
    return start.theta[0], poses, Ts


def test_guarded_via_points_are_accepted_within_the_bound_of_the_guards_that_fired():
    # issue 12: the combined bound Δ(R + 2λ6) let a θ'5-only via-point end at 3.89e-3 mm at the
    # gripper (λ7 = 150 mm), above the θ'5 bound Δ(λ6 + λ7) = 3.6e-3 mm that is tight
    theta0, poses, Ts = _lin_through_the_wrist_singularity()
    k_singular = int(np.argmin(np.linalg.norm(poses[:, :3, 3] - Ts[:3, 3], axis=1)))
    assert np.abs(poses[k_singular] - Ts).max() <= ik.DEFAULTS["tol_mm"]
    res = ik.solve_trajectory(ROBOT, theta0, poses, method="guarded")
    assert res.success, res.message
    guarded = np.flatnonzero(res.guard_events)
    assert k_singular in guarded
    assert all(set(res.guards_fired[k]) == {ik.Guard.THETA5_STAR} for k in guarded)
    E = ri.gripper_matrix(ROBOT)
    grip = np.linalg.norm((_pose(res.theta) @ E)[:, :3, 3] - (poses @ E)[:, :3, 3], axis=1)
    mm5, _ = ik.guard_error_bound(ROBOT, DELTA, DELTA, [ik.Guard.THETA5_STAR], frame="gripper")
    # accepted at |Δp6| ≤ tol_mm + Δλ6 and |Δφ| ≤ tol_rad + Δ, so |Δp7| ≤ that + λ7·|Δφ|
    bound = mm5 + ik.DEFAULTS["tol_mm"] + ROBOT.lambda7 * ik.DEFAULTS["tol_rad"]
    assert grip[guarded].max() <= bound, (grip[guarded], bound)
    flange = res.position_error_mm[guarded]
    assert flange.max() <= ik.DEFAULTS["tol_mm"] + ik.guard_error_bound(ROBOT, DELTA, DELTA, [ik.Guard.THETA5_STAR])[0]
