"""ref_impl.ik: tests that kill mutants the IK tests leave alive (rotations next to 0 and π, the
trajectories' geometry and step counts, the guards' branches, the solver's result fields).

Statuses and guard names are compared as text, which also holds for string-valued enums.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import ref_impl as ri
from ref_impl import ik
from ref_impl.tolerances import CHAIN_REL, EPS, FK_ROT_ATOL, fk_atol_mm

ROBOT = ri.IRB1400.with_gripper(150.0)
DELTA = ri.minimal_increment()
Q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])


def _pose(q):
    return ri.forward_kinematics(ROBOT, q)


def _exp(u, t):
    u = np.asarray(u, dtype=float) / np.linalg.norm(u)
    return ri.axis_angle_matrix(u, t)[:3, :3]


# -- rotations ------------------------------------------------------------------------------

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


def test_rotation_log_of_the_identity_and_of_pi():
    assert np.array_equal(ik.rotation_log(np.eye(3)), np.zeros(3))
    assert np.array_equal(ik.rotation_log(np.eye(3, dtype=int)), np.zeros(3))
    w = ik.rotation_log(np.diag([1.0, -1.0, -1.0]))                 # π about x
    assert np.abs(np.abs(w) - [math.pi, 0, 0]).max() <= 4 * EPS
    batch = ik.rotation_log(np.stack([np.eye(3), np.diag([-1.0, 1.0, -1.0]), _exp((0, 0, 1), 0.5)]))
    assert batch.shape == (3, 3) and np.abs(np.abs(batch[1]) - [0, math.pi, 0]).max() <= 4 * EPS
    assert np.abs(batch[2] - [0, 0, 0.5]).max() <= 4 * EPS


def test_rotation_exp_of_any_axis():
    for w in ([0.5, 0.0, 0.0], [0.0, -0.3, 0.4], [1e-9, 2e-9, -2e-9], [0.0, 0.0, 0.0]):
        w = np.array(w)
        t = np.linalg.norm(w)
        expected = _exp(w, t) if t > 0 else np.eye(3)
        assert np.abs(ik.rotation_exp(w) - expected).max() <= 4 * FK_ROT_ATOL
    assert ik.rotation_exp(np.zeros((4, 3))).shape == (4, 3, 3)


def test_pose_error_in_the_frame_of_the_current_pose():
    T = _pose(Q0)
    target = T.copy()
    target[:3, 3] += [1.0, 2.0, 3.0]
    target[:3, :3] = T[:3, :3] @ _exp((0, 1, 0), 0.2)
    e = ik.pose_error(T, target)
    assert np.abs(e[:3] - T[:3, :3].T @ [1.0, 2.0, 3.0]).max() <= fk_atol_mm(ROBOT)
    assert np.abs(e[3:] - [0, 0.2, 0]).max() <= 16 * CHAIN_REL


# -- trajectories ---------------------------------------------------------------------------

def _rigid(T: np.ndarray) -> bool:
    R = T[..., :3, :3]
    return bool(np.all(T[..., 3, :] == [0, 0, 0, 1]) and np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max() <= 1e-12)


def test_lin_step_counts_and_pure_reorientations():
    X0 = _pose(Q0) @ ri.gripper_matrix(ROBOT)
    turned = X0.copy()
    turned[:3, :3] = X0[:3, :3] @ _exp((1, 0, 0), 0.3)
    with pytest.raises(ValueError, match="^a pure reorientation needs angular_speed"):
        ik.lin_trajectory(ROBOT, Q0, turned, 100.0, 0.01)
    T = ik.lin_trajectory(ROBOT, Q0, turned, 100.0, 0.01, angular_speed=1.0)     # 0.3 rad at 1 rad/s: 30 steps
    assert len(T) == 30 and _rigid(T)
    assert np.array_equal(T[-1], turned @ np.linalg.inv(ri.gripper_matrix(ROBOT)))
    moved = X0.copy()
    moved[:3, 3] += [0.0, 0.0, 1.0]
    assert len(ik.lin_trajectory(ROBOT, Q0, moved, 100.0, 0.5)) == 1                # 1 mm in less than one step
    slow_turn = moved.copy()
    slow_turn[:3, :3] = turned[:3, :3]
    assert len(ik.lin_trajectory(ROBOT, Q0, slow_turn, 100.0, 0.01, angular_speed=1.0)) == 30   # the turn dominates
    with pytest.raises(ValueError, match="^the trajectory has zero length"):
        ik.lin_trajectory(ROBOT, Q0, X0, 100.0, 0.01)
    with pytest.raises(ValueError, match="^angular_speed must be"):
        ik.lin_trajectory(ROBOT, Q0, turned, 100.0, 0.01, angular_speed=-1.0)
    with pytest.raises(ValueError, match="^theta_start must"):
        ik.lin_trajectory(ROBOT, np.zeros(5), turned, 100.0, 0.01)


def _circle_poses(radius=80.0, sweep_deg=270.0, mid_frac=0.4):
    """Start pose X0 (gripper) at Q0, and mid/end poses on a circle through its position."""
    X0 = _pose(Q0) @ ri.gripper_matrix(ROBOT)
    c = X0[:3, 3] + np.array([radius, 0.0, 0.0])
    nhat = np.array([0.0, 0.6, 0.8])
    r0 = X0[:3, 3] - c
    def at(angle):
        X = X0.copy()
        X[:3, 3] = c + _exp(nhat, angle) @ r0
        return X
    sweep = math.radians(sweep_deg)
    Xm, X1 = at(mid_frac * sweep), at(sweep)
    X1[:3, :3] = X0[:3, :3] @ _exp((0, 0, 1), 0.4)
    return X0, Xm, X1, c, nhat, sweep


@pytest.mark.parametrize("sweep_deg", [60.0, 200.0, 300.0])
def test_circ_follows_the_arc_through_the_mid_point(sweep_deg):
    X0, Xm, X1, c, nhat, sweep = _circle_poses(sweep_deg=sweep_deg)
    speed, dt = 200.0, 0.01                                   # 2 mm per via-point
    T = ik.circ_trajectory(ROBOT, Q0, Xm, X1, speed, dt)      # the default frame: the gripper
    X = T @ ri.gripper_matrix(ROBOT)
    assert len(T) == math.ceil(80.0 * sweep / (speed * dt) * (1 - ik.STEP_RTOL)) and _rigid(T)
    assert np.array_equal(T[-1], X1 @ np.linalg.inv(ri.gripper_matrix(ROBOT)))
    radius = np.linalg.norm(X[:, :3, 3] - c, axis=1)
    assert np.abs(radius - 80.0).max() <= 1e-9
    angles = np.unwrap(np.arctan2(np.cross(X0[:3, 3] - c, X[:, :3, 3] - c) @ nhat,
                                  (X[:, :3, 3] - c) @ (X0[:3, 3] - c)))
    assert np.all(np.diff(angles) > 0) and abs(angles[-1] - sweep) <= 1e-9
    flange = ik.circ_trajectory(ROBOT, Q0, Xm @ np.linalg.inv(ri.gripper_matrix(ROBOT)),
                                X1 @ np.linalg.inv(ri.gripper_matrix(ROBOT)), speed, dt, frame="flange")
    assert np.array_equal(flange[-1], X1 @ np.linalg.inv(ri.gripper_matrix(ROBOT)))


def test_circ_collinearity_is_relative_to_the_chord_lengths():
    X0 = _pose(Q0) @ ri.gripper_matrix(ROBOT)
    a = X0[:3, 3]

    def poses(sine):
        Xm, X1 = X0.copy(), X0.copy()
        Xm[:3, 3] = a + [100.0, 0.0, 0.0]
        X1[:3, 3] = a + 100.0 * np.array([math.sqrt(1 - sine ** 2), sine, 0.0])    # |ab| = |ac| = 100
        return Xm, X1

    with pytest.raises(ValueError, match="^(pose_mid: )?the start, mid and end positions of a CIRC must not be collinear"):
        ik.circ_trajectory(ROBOT, Q0, *poses(1e-14), 100.0, 0.01)
    assert len(ik.circ_trajectory(ROBOT, Q0, *poses(1e-9), 1e6, 0.01)) >= 1
    with pytest.raises(ValueError, match="^pose_mid must be"):
        ik.circ_trajectory(ROBOT, Q0, np.eye(3), X0, 100.0, 0.01)
    with pytest.raises(ValueError, match="^pose_end must be"):
        ik.circ_trajectory(ROBOT, Q0, X0, np.eye(3), 100.0, 0.01)
    with pytest.raises(ValueError, match="^speed must be"):
        ik.circ_trajectory(ROBOT, Q0, *poses(0.5), 0.0, 0.01)
    with pytest.raises(ValueError, match="^dt must be"):
        ik.circ_trajectory(ROBOT, Q0, *poses(0.5), 100.0, -1.0)
    with pytest.raises(ValueError, match="^theta_start must"):
        ik.circ_trajectory(ROBOT, np.zeros(7), *poses(0.5), 100.0, 0.01)


@pytest.mark.parametrize("deviation", [5e-9, 2e-6, 0.5])
def test_a_pose_slightly_off_rigid_is_refused(deviation):
    X = _pose(Q0) @ ri.gripper_matrix(ROBOT)
    X[0, 0] *= 1 + deviation
    with pytest.raises(ValueError, match="^pose_end must be a rigid transform"):
        ik.lin_trajectory(ROBOT, Q0, X, 100.0, 0.01)


def test_pose_checks_name_the_pose():
    with pytest.raises(ValueError, match=r"^pose_end must be a \(4, 4\) homogeneous matrix \[mm\], got shape \(3, 3\)$"):
        ik.lin_trajectory(ROBOT, Q0, np.eye(3), 100.0, 0.01)
    bad = np.eye(4)
    bad[0, 3] = math.nan
    with pytest.raises(ValueError, match="^pose_end must be finite"):
        ik.lin_trajectory(ROBOT, Q0, bad, 100.0, 0.01)
    with pytest.raises(TypeError, match=r"^speed must be a positive number( \[mm/s\])?, got str"):
        ik.lin_trajectory(ROBOT, Q0, bad, "fast", 0.01)


# -- guards ---------------------------------------------------------------------------------

def _guard(theta, inc=np.zeros(6), motion=np.zeros(6)):
    return ik.apply_guards(ROBOT, np.asarray(theta, dtype=float), np.asarray(inc, dtype=float),
                           np.asarray(motion, dtype=float), DELTA, DELTA)


def test_each_theta3_locus_guard_is_named_and_uses_joint_3s_history():
    star, other = ri.theta3_star_roots(ROBOT)
    for locus, name in ((star, "theta3_star"), (other, "theta3_star-pi")):
        theta = np.array([0.0, 0.3, locus + 0.1 * DELTA, 0.0, 0.7, 0.0])
        inc = np.array([9.0, 9.0, 0.0, 9.0, 9.0, 9.0])         # every other joint moved: joint 3 did not
        motion = np.array([-9.0, -9.0, -1e-3, -9.0, -9.0, -9.0])
        out, fired = _guard(theta, inc, motion)
        assert [str(f) for f in fired] == [name]
        assert out[2] == pytest.approx(locus + DELTA, abs=4 * EPS)   # −sign(motion of joint 3) = +1
        out, _ = _guard(theta, np.array([0, 0, 2e-3, 0, 0, 0.0]), motion)
        assert out[2] == pytest.approx(locus - DELTA, abs=4 * EPS)   # the increment wins over the motion
        out, _ = _guard(theta + np.eye(6)[2] * 2 * math.pi, inc, motion)     # one turn further: same locus
        assert out[2] == pytest.approx(locus + DELTA + 2 * math.pi, abs=16 * EPS)


def test_the_wrist_guard_uses_joint_5s_history_and_signed_zero():
    out, fired = _guard([0, 0.3, 0.2, 0, -0.0, 0])
    assert [str(f) for f in fired] == ["theta5_star"] and out[4] == DELTA           # exactly on it: the + side
    out, _ = _guard([0, 0.3, 0.2, 0, 0.0, 0], motion=np.array([0, 0, 0, 0, 1e-3, 0.0]))
    assert out[4] == -DELTA
    out, _ = _guard([0, 0.3, 0.2, 0, 0.0, 0], motion=np.array([0, 0, 0, 1e-3, 0.0, 0.0]))
    assert out[4] == DELTA                                                              # joint 4's motion is not 5's
    out, _ = _guard([0, 0.3, 0.2, 0, math.pi - 0.1 * DELTA, 0])                      # θ'5 = π is singular too
    assert out[4] == pytest.approx(math.pi - DELTA, abs=4 * EPS)
    out, fired = _guard([0, 0.3, 0.2, 0, 1.5 * DELTA, 0])
    assert fired == [] and out[4] == 1.5 * DELTA


def test_guard_error_bound_is_the_documented_sum():
    mm, rad = ik.guard_error_bound(ROBOT, 2e-5, 3e-5)
    R = math.hypot(ROBOT.l3, ROBOT.lambda4)
    assert mm == pytest.approx(2e-5 * (R + ROBOT.lambda6) + 3e-5 * ROBOT.lambda6, rel=4 * EPS)
    assert rad == pytest.approx(5e-5, rel=4 * EPS)


# -- reachability, steps and results --------------------------------------------------------

def test_every_pose_of_the_fk_is_reachable_and_far_ones_are_not(rng):
    q = rng.uniform(-math.pi, math.pi, size=(300, 6))
    for T in _pose(q):
        ok, why = ik.wrist_centre_reachable(ROBOT, T)
        assert ok and why == ""
    far = _pose(Q0)
    far[:3, 3] = [0.0, 0.0, 5000.0]
    ok, why = ik.wrist_centre_reachable(ROBOT, far)
    assert not ok and why.startswith("the wrist centre is ") and "outside the reachable" in why


def _solve(method="guarded", d=(20.0, -10.0, 15.0), **opts):
    T1 = _pose(Q0)
    T1[:3, 3] += d
    poses = ik.lin_trajectory(ROBOT, Q0, T1, 250.0, 0.004, frame="flange")
    return poses, ik.solve_trajectory(ROBOT, Q0, poses, method=method, **opts)


def test_a_solved_trajectory_reports_every_field():
    poses, res = _solve()
    n = len(poses)
    assert res.success and str(res.method) == "guarded" and res.failed_index is None
    assert res.message == f"all {n} via-points solved"
    assert [str(s) for s in res.status] == ["converged"] * n
    assert res.iterations.dtype.kind == "i" and np.all(res.iterations >= 1) and np.all(res.iterations <= 5)
    path = np.vstack([Q0, res.theta])
    assert np.array_equal(res.joint_step, np.abs(np.diff(path, axis=0)).max(axis=1))
    e = ik.pose_error(_pose(res.theta), poses)
    assert np.array_equal(res.position_error_mm.shape, (n,)) and np.all(res.position_error_mm <= ik.DEFAULTS["tol_mm"])
    assert np.all(res.orientation_error_rad <= ik.DEFAULTS["tol_rad"])
    assert np.linalg.norm(e[:, :3], axis=1).max() <= ik.DEFAULTS["tol_mm"]
    assert np.array_equal(res.guard_events, np.zeros(n)) and res.guard_events.dtype.kind == "i"
    assert [list(f) for f in res.guards_fired] == [[]] * n


def test_a_failed_trajectory_keeps_the_fields_of_the_via_points_before():
    T1 = _pose(Q0)
    T1[:3, 3] += [10.0, 0.0, 0.0]
    poses = ik.lin_trajectory(ROBOT, Q0, T1, 250.0, 0.004, frame="flange")
    far = _pose(Q0)
    far[:3, 3] = [3000.0, 0.0, 500.0]
    poses = np.concatenate([poses, far[None], poses[-1:]])
    res = ik.solve_trajectory(ROBOT, Q0, poses, method="plain")
    k = len(poses) - 2
    assert str(res.method) == "plain" and res.failed_index == k and not res.success
    assert [str(s) for s in res.status] == ["converged"] * k + ["unreachable", "not_reached"]
    assert np.all(np.isfinite(res.position_error_mm[:k])) and np.all(np.isnan(res.position_error_mm[k:]))
    assert np.all(np.isfinite(res.joint_step[:k])) and np.all(np.isnan(res.joint_step[k:]))
    assert np.all(res.iterations[:k] >= 1) and res.iterations[k] == 0
    assert len(res.guards_fired) == len(poses) and res.message.startswith(f"via-point {k}: unreachable: the wrist centre")


def test_a_guarded_via_point_counts_its_guards_and_iterations():
    q0 = np.zeros(6)
    T1 = _pose(q0)
    T1[:3, 3] += [0.0, 0.0, -20.0]
    poses = ik.lin_trajectory(ROBOT, q0, T1, 250.0, 0.004, frame="flange")
    res = ik.solve_trajectory(ROBOT, q0, poses, method="guarded")
    assert res.success and res.guard_events[0] == 1 and [str(g) for g in res.guards_fired[0]] == ["theta5_star"]
    assert res.iterations[0] >= 2                                   # the guard's own iteration, then Newton's
    assert str(res.status[0]) in ("converged", "converged_guarded")
    assert np.all(res.theta[:, 4] != 0.0)


def test_divergence_and_its_message():
    _, res = _solve(method="plain", max_step=1e-6)
    assert [str(s) for s in res.status][0] == "diverged" and res.failed_index == 0
    assert res.message.startswith("via-point 0: diverged: an increment of ") and "exceeds max_step = 1e-06 rad" in res.message
    assert res.iterations[0] == 0 and np.isfinite(res.position_error_mm[0])


def test_the_joint_limits_are_checked_only_when_asked():
    q0 = np.array([0.0, 0.1, 1.10, 0.0, 0.8, 0.0])                # θ'3 = 63°, limit 65°
    T1 = _pose(q0)
    T1[:3, 3] += [0.0, 0.0, 60.0]
    poses = ik.lin_trajectory(ROBOT, q0, T1, 250.0, 0.004, frame="flange")
    res = ik.solve_trajectory(ROBOT, q0, poses, method="plain")
    k = res.failed_index
    assert str(res.status[k]) == "joint_limits"
    lim = ROBOT.limits_array[2]
    assert f"[{lim[0]:.6g}, {lim[1]:.6g}]" in res.message
    free = ik.solve_trajectory(ROBOT, q0, poses, method="plain", check_limits=False)
    assert "joint_limits" not in [str(x) for x in free.status]
    outside = ik.solve_trajectory(ROBOT, [0, 0, 2.0, 0, 0.8, 0], poses, method="plain", check_limits=False)
    assert str(outside.method) == "plain"


def test_the_step_rules_of_the_least_squares_baselines():
    q = Q0.copy()
    q[4] = 1e-4                                                      # near the wrist locus
    J = ri.jacobian(ROBOT, q)
    e = np.array([0.1, -0.2, 0.05, 1e-4, -2e-4, 3e-4])
    for method, opts in (("dls", {}), ("dls", {"adaptive": True, "manipulability_threshold": 1e6}), ("svd", {})):
        _, res = _solve(method=method, **opts)
        assert res.success, (method, res.message)
    s = np.array([1 / ROBOT.reach_mm] * 3 + [1.0] * 3)
    Js, es = J * s[:, None], e * s
    opts = ik.DEFAULTS | {"damping": 0.05}
    lam = 0.05
    expected = Js.T @ np.linalg.solve(Js @ Js.T + lam ** 2 * np.eye(6), es)
    assert np.allclose(ik._step(ROBOT, "dls", J, e, opts), expected, rtol=1e-12, atol=0)
    w = abs(np.linalg.det(Js))
    lam = 0.05 * (1 - w / 1.0)
    expected = Js.T @ np.linalg.solve(Js @ Js.T + lam ** 2 * np.eye(6), es)
    got = ik._step(ROBOT, "dls", J, e, opts | {"adaptive": True, "manipulability_threshold": 1.0})
    assert np.allclose(got, expected, rtol=1e-12, atol=0)
    got = ik._step(ROBOT, "dls", J, e, opts | {"adaptive": True, "manipulability_threshold": w / 2})
    assert np.allclose(got, Js.T @ np.linalg.solve(Js @ Js.T, es), rtol=1e-12, atol=0)   # above w0: no damping
    U, sv, Vt = np.linalg.svd(Js)
    keep = sv > 1e-3 * sv[0]
    expected = Vt[keep].T @ ((U[:, keep].T @ es) / sv[keep])
    assert keep.sum() == 5
    assert np.allclose(ik._step(ROBOT, "svd", J, e, opts | {"sv_rtol": 1e-3}), expected, rtol=1e-12, atol=0)
    assert np.allclose(ik._step(ROBOT, "plain", J, e, opts), np.linalg.solve(J, e), rtol=1e-12, atol=0)


def test_joint_speed_check_ratios():
    _, res = _solve()
    dt, limits = 0.004, np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    out = ik.joint_speed_check(Q0, res, dt, limits)
    path = np.vstack([Q0, res.theta])
    ratio = np.abs(np.diff(path, axis=0)) / (dt * limits)
    assert np.allclose(out["ratio"], ratio, rtol=4 * EPS, atol=0) and out["max_ratio"] == pytest.approx(ratio.max())
    exact = ik.joint_speed_check(Q0, res, dt, np.abs(np.diff(path, axis=0)).max(axis=0) / dt)
    assert exact["ok"] and exact["over_limit_via_points"] == []          # a ratio of exactly 1 is within the limit
    with pytest.raises(ValueError, match="^speed_limits must be 6 positive numbers"):
        ik.joint_speed_check(Q0, res, dt, np.array([1.0, 1, 1, 1, 1, 0]))
    with pytest.raises(ValueError, match="^dt must be"):
        ik.joint_speed_check(Q0, res, 0.0, limits)
    with pytest.raises(ValueError, match="^theta_start must"):
        ik.joint_speed_check(np.zeros(5), res, dt, limits)
    failed = ik.solve_trajectory(ROBOT, Q0, np.concatenate([_solve()[0][:2], np.eye(4)[None] * 0 + _far()]),
                                 method="plain")
    out = ik.joint_speed_check(Q0, failed, dt, np.full(6, 1e-6))
    assert out["over_limit_via_points"] == [0, 1] and not out["ok"] and np.isnan(out["ratio"][2]).all()


def _far():
    far = _pose(Q0)
    far[:3, 3] = [3000.0, 0.0, 500.0]
    return far[None]


# -- more branches: each test names the behaviour it pins ---------------------------------------

def test_rotation_log_below_the_symmetric_part_branch_keeps_its_accuracy():
    u = np.array([2.0, -1.0, 2.0]) / 3
    for t in (0.15, 0.6):                                # cos t > −0.99: the skew part, accurate to a few u
        w = ik.rotation_log(_exp(u, t))
        assert np.abs(w - u * t).max() <= 16 * EPS * t


def test_a_uniformly_scaled_rotation_is_not_rigid():
    X = _pose(Q0) @ ri.gripper_matrix(ROBOT)
    X[:3, :3] *= 1 + 2e-6                               # RᵀR = (1 + 4·10⁻⁶) I: inside numpy's default rtol
    with pytest.raises(ValueError, match="^pose_end must be a rigid transform"):
        ik.lin_trajectory(ROBOT, Q0, X, 100.0, 0.01)


def test_a_pure_reorientation_takes_angle_over_angular_speed():
    X0 = _pose(Q0) @ ri.gripper_matrix(ROBOT)
    turned = X0.copy()
    turned[:3, :3] = X0[:3, :3] @ _exp((1, 0, 0), 0.3)
    assert len(ik.lin_trajectory(ROBOT, Q0, turned, 100.0, 0.01, angular_speed=2.0)) == 15


def test_theta3_guard_direction_from_the_side_and_from_joint_3_only():
    star = ri.theta3_star_roots(ROBOT)[0]
    below = np.array([0.0, 0.3, star - 0.25 * DELTA, 0.0, 0.7, 0.0])
    out, _ = _guard(below)                                         # no history: stay on the side θ' is on
    assert out[2] == pytest.approx(star - DELTA, abs=4 * EPS)
    out, _ = _guard(below, motion=np.array([0, 0, 0.0, -9.0, 0, 0]))  # joint 4's motion is not joint 3's
    assert out[2] == pytest.approx(star - DELTA, abs=4 * EPS)


def test_far_targets_are_unreachable_in_every_direction():
    for p in ([0.0, 3000.0, ROBOT.lambda1], [3000.0, 0.0, 500.0], [0.0, 0.0, 5000.0]):
        T = _pose(Q0)
        T[:3, 3] = np.asarray(p) + ROBOT.lambda6 * T[:3, 2]
        assert not ik.wrist_centre_reachable(ROBOT, T)[0], p


def test_the_guarded_method_solves_and_fails_like_the_paper_says():
    J = ri.jacobian(ROBOT, np.zeros(6))                            # θ'5 = 0: exactly singular
    with pytest.raises(np.linalg.LinAlgError):
        ik._step(ROBOT, "guarded", J, np.ones(6), ik.DEFAULTS)


def test_truncated_svd_keeps_singular_values_above_rtol_times_the_largest():
    q = Q0.copy()
    q[4] = 1e-3
    J = ri.jacobian(ROBOT, q)
    s = np.array([1 / ROBOT.reach_mm] * 3 + [1.0] * 3)
    Js, es = J * s[:, None], np.ones(6) * s
    U, sv, Vt = np.linalg.svd(Js)
    rtol = float(sv[-1] / sv[0]) * 1.01                             # σ₆ just below rtol·σ₁: dropped
    assert sv[1] / sv[0] < 0.99 and sv[0] > 1.01
    keep = sv > rtol * sv[0]
    expected = Vt[keep].T @ ((U[:, keep].T @ es) / sv[keep])
    assert keep.sum() == 5
    assert np.allclose(ik._step(ROBOT, "svd", J, np.ones(6), ik.DEFAULTS | {"sv_rtol": rtol}), expected, rtol=1e-12, atol=0)


def test_a_via_point_at_the_start_of_the_singular_home_is_accepted_after_one_guard():
    """Start at θ'5 = 0, target the pose at θ'5 = Δ/2: the θ'5 guard moves θ'5 to +Δ (no history: the
    + side), and the remaining error ≈ λ₆·Δ/2 is within the guards' bound: accepted after that single
    corrected iteration."""
    q0 = np.zeros(6)
    target = _pose(np.array([0, 0, 0, 0, DELTA / 2, 0]))
    res = ik.solve_trajectory(ROBOT, q0, target[None], method="guarded")
    assert res.success and [str(s) for s in res.status] == ["converged_guarded"]
    assert res.theta[0, 4] == DELTA and np.array_equal(res.theta[0, [0, 1, 2, 3, 5]], np.zeros(5))
    assert res.iterations.tolist() == [1] and res.guard_events.tolist() == [1]
    assert [str(g) for g in res.guards_fired[0]] == ["theta5_star"]
    assert res.position_error_mm[0] == pytest.approx(np.linalg.norm(ik.pose_error(_pose(res.theta[0]), target)[:3]))
    other = ik.solve_trajectory(ROBOT, q0, target[None], method="guarded", encoder_counts=1000, gear_ratio=10)
    assert other.theta[0, 4] == ri.minimal_increment(1000, 10)


def test_one_newton_step_and_the_errors_it_reports():
    target = _pose(Q0 + 1e-7 * np.array([1, -1, 1, -1, 1, -1.0]))
    res = ik.solve_trajectory(ROBOT, Q0, target[None], method="plain")
    assert res.success and res.iterations.tolist() == [1]
    e = ik.pose_error(_pose(res.theta[0]), target)
    assert res.position_error_mm[0] == float(np.linalg.norm(e[:3]))
    assert res.orientation_error_rad[0] == float(np.linalg.norm(e[3:]))


def test_every_field_of_a_diverged_and_of_an_unreachable_result():
    _, res = _solve(method="dls", max_step=1e-6)
    n = len(res.status)
    assert str(res.method) == "dls" and res.failed_index == 0
    assert np.isfinite(res.orientation_error_rad[0]) and np.all(np.isnan(res.orientation_error_rad[1:]))
    assert np.all(np.isnan(res.joint_step)) and res.guard_events.tolist() == [0] * n
    assert [list(f) for f in res.guards_fired] == [[]] * n and np.all(np.isnan(res.theta))
    far = _far()
    res = ik.solve_trajectory(ROBOT, Q0, far, method="svd")
    assert str(res.method) == "svd" and res.failed_index == 0 and [str(s) for s in res.status] == ["unreachable"]
    assert np.isnan(res.orientation_error_rad[0]) and np.isnan(res.position_error_mm[0])
    assert res.guard_events.tolist() == [0] and [list(f) for f in res.guards_fired] == [[]]


def test_the_solver_names_bad_starts_and_poses():
    with pytest.raises(ValueError, match=r"^theta_start must have shape \(\.\.\., 6\)"):
        ik.solve_trajectory(ROBOT, np.zeros(5), _far(), check_limits=False)
    with pytest.raises(ValueError, match=r"^theta_start must have shape \(6,\)"):
        ik.solve_trajectory(ROBOT, np.zeros((2, 6)), _far(), check_limits=False)
    with pytest.raises(ValueError, match=r"^poses must have shape \(n, 4, 4\)"):
        ik.solve_trajectory(ROBOT, np.zeros(6), np.zeros((2, 4, 5)))
    bad = np.repeat(np.eye(4)[None], 2, axis=0)
    bad[1, 0, 3] = math.nan
    with pytest.raises(ValueError, match=r"^poses(\[1\])? must be finite"):
        ik.solve_trajectory(ROBOT, np.zeros(6), bad)


def test_joint_speed_check_names_exactly_the_via_points_over_the_limit():
    _, res = _solve()
    dt = 0.004
    path = np.vstack([Q0, res.theta])
    ratio1 = np.abs(np.diff(path, axis=0)) / dt                    # ratios at limits of 1 rad/s
    worst = ratio1.max(axis=1)
    cut = float(np.median(worst))
    out = ik.joint_speed_check(Q0, res, dt, np.full(6, cut))
    assert out["over_limit_via_points"] == np.flatnonzero(worst / cut > 1).tolist()
    assert 0 < len(out["over_limit_via_points"]) < len(worst)
    mild = ik.joint_speed_check(Q0, res, dt, np.full(6, worst.max() / 1.5))   # the worst at 1.5
    assert mild["over_limit_via_points"] == np.flatnonzero(worst / (worst.max() / 1.5) > 1).tolist()
    assert mild["max_ratio"] == pytest.approx(1.5)
    failed = ik.solve_trajectory(ROBOT, Q0, _far(), method="plain")
    none = ik.joint_speed_check(Q0, failed, dt, np.ones(6))
    assert math.isnan(none["max_ratio"]) and none["over_limit_via_points"] == [] and none["ok"]


# -- option bounds at their edges -------------------------------------------------------------------

def test_option_bounds_are_inclusive_where_documented_and_exclusive_elsewhere():
    opts = ik.check_options(ROBOT, {"max_iter": ik.MAX_ITER_LIMIT, "damping": 0.0})
    assert opts["max_iter"] == ik.MAX_ITER_LIMIT and opts["damping"] == 0.0
    for bad in ({"max_iter": ik.MAX_ITER_LIMIT + 1}, {"max_iter": 0}, {"max_step": 0.0}, {"sv_rtol": 1.0},
                {"sv_rtol": 1.5}, {"damping": -1e-300}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            ik.check_options(ROBOT, bad)
    with pytest.raises(TypeError, match="damping must be a real number"):
        ik.check_options(ROBOT, {"damping": "0.1"})


def test_damping_is_bounded_where_its_square_would_round_the_jacobian_away():
    """DAMPING_MAX's twin, derived EPS^(−1/2) (transcribed): accepted at the bound, refused just above
    it and at 10³⁰⁰ (whose square overflowed inside the DLS solve before this gate, found by the fuzz
    test), with the bound named."""
    bound = EPS ** -0.5
    assert ik.check_options(ROBOT, {"damping": bound})["damping"] == bound
    for bad in (np.nextafter(bound, math.inf), 1e300):
        with pytest.raises(ValueError, match=r"damping must be ≤ 6\.71e\+07 \(DAMPING_MAX"):
            ik.check_options(ROBOT, {"damping": bad})
    with pytest.raises(ValueError, match="damping must be"):
        ik.solve_trajectory(ROBOT, Q0, _pose(Q0)[None], method="dls", damping=1e300)


def _gear_ratio_for(delta: float, counts: int = 4096) -> float:
    """A gear ratio whose Δθ'min = 2π/(counts·ratio) is exactly `delta` in float64 (searched ulp by ulp)."""
    g = 2 * math.pi / (counts * delta)
    for _ in range(64):
        d = ri.minimal_increment(counts, g)
        if d == delta:
            return g
        g = np.nextafter(g, math.inf if d > delta else -math.inf)
    pytest.skip("no float64 gear ratio hits the bound exactly")


def test_the_guard_increment_bounds_are_inclusive():
    lo, hi = ri.tolerances.guard_increment_bounds(ROBOT)
    for edge in (lo, hi):
        g = _gear_ratio_for(edge)
        assert ik.check_options(ROBOT, {"gear_ratio": g})["delta"] == edge
    with pytest.raises(ValueError, match="outside"):
        ik.check_options(ROBOT, {"gear_ratio": _gear_ratio_for(hi) * 0.999})


# -- the wrist-centre distance bound: passes at 0.95 of its tolerance, fails at 1.5 ----------------------

def _at_distance(robot: ri.Robot, D: float, phi: float = 0.3) -> np.ndarray:
    """A flange pose (z6 = z0) whose wrist centre is D [mm] from the shoulder O1 (l1 = 0)."""
    T = np.eye(4)
    T[:3, 3] = [D * math.cos(phi), 0.0, robot.lambda1 + D * math.sin(phi) + robot.lambda6]
    return T


def test_wrist_centre_reachability_is_decided_at_its_tolerance():
    robot = ri.Robot(l1=0.0, l2=600.0, l3=120.0, lambda1=475.0, lambda4=720.0, lambda6=85.0, name="l1_zero")
    atol = 3 * 48 * EPS * (600.0 + 120.0 + 475.0 + 720.0 + 85.0)      # WRIST_DISTANCE_REL as derived, transcribed
    R = math.hypot(120.0, 720.0)
    lo, hi = abs(600.0 - R), 600.0 + R
    for D, inside in ((hi + 0.95 * atol, True), (hi + 1.5 * atol, False), (lo - 0.95 * atol, True),
                      (lo - 1.5 * atol, False), ((lo + hi) / 2, True)):
        ok, detail = ik.wrist_centre_reachable(robot, _at_distance(robot, D))
        assert ok is inside, (D - hi, D - lo, atol, detail)
        assert (detail == "") is inside


# -- poses, rotations, errors: shapes and messages ------------------------------------------------------

def test_poses_gate_names_the_expected_shape_and_the_bad_index():
    P = np.broadcast_to(np.eye(4), (2, 3, 4, 4)).copy()
    assert ik.check_poses("poses", P, 2).shape == (2, 3, 4, 4)
    assert ik.poses_array("poses", P[0]).shape == (3, 4, 4)          # default: one batch axis
    with pytest.raises(ValueError, match=r"poses must have shape \(m, n, 4, 4\) \[mm\], got \(3, 4, 4\)"):
        ik.poses_array("poses", P[0], 2)
    with pytest.raises(TypeError, match=r"poses must be a real array \(n, 4, 4\) \[mm\], got dtype"):
        ik.poses_array("poses", np.full((1, 4, 4), "a"))
    P[1, 2, 0, 0] = 2.0
    with pytest.raises(ValueError, match=r"poses\[1, 2\] must be a rigid transform"):
        ik.check_poses("poses", P, 2)


def test_pose_error_and_rotation_exp_reject_wrong_shapes():
    with pytest.raises(ValueError, match=r"T must have shape \(\.\.\., 4, 4\)"):
        ik.pose_error(np.eye(3), np.eye(4))
    with pytest.raises(ValueError, match=r"T_target must have shape"):
        ik.pose_error(np.eye(4), np.eye(3))
    with pytest.raises(ValueError, match=r"w must have shape \(\.\.\., 3\)"):
        ik.rotation_exp(np.zeros(4))


def test_a_singular_plain_step_reports_numpys_reason():
    """θ'5 = 0 exactly: the plain solve meets an exactly singular ⁶J₆; the message carries LinAlgError's text."""
    q = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    target = _pose(q + np.array([0.0, 0.0, 0.0, 0.0, 0.01, 0.0]))
    J = ri.jacobian(ROBOT, q)
    try:
        np.linalg.solve(J, np.ones(6))
    except np.linalg.LinAlgError as exc:
        reason = str(exc)
    else:
        pytest.skip("⁶J₆ at θ' = 0 is not exactly singular in float64 on this platform")
    r = ik.solve_trajectory(ROBOT, q, target[None], method="plain")
    assert not r.success and str(r.status[0]).lower().endswith("singular")
    assert f"LinAlgError: {reason} (det" in r.message


# -- rotations next to π through the pose error and the trajectories ---------------------------------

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


@pytest.mark.parametrize("option, unit", [("tol_mm", "mm"), ("gear_ratio", "1"), ("max_step", "rad"), ("damping", "1")])
def test_an_integer_beyond_the_float_range_names_the_option_and_its_unit(option, unit):
    with pytest.raises(ValueError, match=rf"{option} must be within the float range \[{unit}\]"):
        ik.check_options(ROBOT, {option: 10 ** 400})


def test_the_pose_gate_names_its_argument():
    with pytest.raises(TypeError, match=r"T6 must be a real array \(4, 4\) \[mm\], got dtype"):
        ik.wrist_centre_reachable(ROBOT, np.full((4, 4), "a"))


# -- the guards within the solver: when they act, what they read, how they are counted ----------

class _Spy:
    """Records, in order, each via-point's start (`ik._wrist_centre`), each Newton increment
    (`ik._step`) and each `ik.apply_guards` call with its inputs and the guards that fired."""

    def __init__(self, monkeypatch):
        self.events: list[tuple] = []
        real_centre, real_step, real_guards = ik._wrist_centre, ik._step, ik.apply_guards

        def centre(robot, T6):
            self.events.append(("via-point",))
            return real_centre(robot, T6)

        def step(*args, **kwargs):
            dtheta = real_step(*args, **kwargs)
            self.events.append(("step", np.array(dtheta, copy=True)))
            return dtheta

        def guards(robot, theta, increment, motion, delta3, delta5):
            corrected, fired = real_guards(robot, theta, increment, motion, delta3, delta5)
            self.events.append(("guards", np.array(increment, copy=True), np.array(motion, copy=True), list(fired)))
            return corrected, fired

        monkeypatch.setattr(ik, "_wrist_centre", centre)
        monkeypatch.setattr(ik, "_step", step)
        monkeypatch.setattr(ik, "apply_guards", guards)

    def per_via_point(self) -> list[list[tuple]]:
        out: list[list[tuple]] = []
        for ev in self.events:
            if ev[0] == "via-point":
                out.append([])
            else:
                out[-1].append(ev)
        return out


def _shoulder_target(theta2: float, root: int, beside: float) -> np.ndarray:
    """Q0 with θ'2 = theta2 and θ'3 `beside`·Δθ'min off the shoulder locus Θ'3(root)**(θ'2)."""
    q = Q0.copy()
    q[1] = theta2
    q[2] = ri.singular_theta3_double_star(ROBOT, theta2)[root] + beside * DELTA
    return q


def test_guards_fire_again_after_each_newton_step_and_every_firing_is_counted(monkeypatch):
    """A target half a Δθ'min beside Θ'3** pulls θ'3 back into the guard's band after each correction:
    the guards act on θ'start after a Newton step only (never twice in a row), read that step's
    increment (0 before the first), and guard_events / guards_fired count every firing, in order."""
    spy = _Spy(monkeypatch)
    target = _shoulder_target(0.1, 0, 0.5)                # Θ'3(1)**(0.1) ≈ 82° lies past θ'3's limit
    start = target + 0.03 * np.array([1, -1, 1, -1, 1, -1.0])
    res = ik.solve_trajectory(ROBOT, start, _pose(target)[None], method="guarded", check_limits=False)
    assert res.success and str(res.status[0]) == "converged_guarded"
    (calls,) = spy.per_via_point()
    fired = [ev[3] for ev in calls if ev[0] == "guards" and ev[3]]
    assert len(fired) >= 2                                          # the case this test is for
    assert res.guard_events[0] == len(fired)
    assert res.guards_fired[0] == [g for f in fired for g in f]
    last_step = np.zeros(6)
    for before, ev in zip([("step",)] + calls, calls):
        if ev[0] == "guards":
            assert before[0] == "step", "the guards ran twice without a Newton step between"
            assert np.array_equal(ev[1], last_step)                 # Δθ'(k−1): the last Newton increment
        else:
            last_step = ev[1]
    bound = ik.guard_error_bound(ROBOT, DELTA, DELTA, res.guards_fired[0])
    assert res.position_error_mm[0] <= ik.DEFAULTS["tol_mm"] + bound[0]
    assert res.orientation_error_rad[0] <= ik.DEFAULTS["tol_rad"] + bound[1]


def test_the_guards_read_the_previous_via_points_motion(monkeypatch):
    """θ'start(k)'s guards choose a side from Δθ'(k−1) = θ'(k−1) − θ'(k−2) when the Newton increment
    is still 0 (`_direction`): each via-point's first guard call gets exactly that (0 at k = 0)."""
    spy = _Spy(monkeypatch)
    q0 = np.zeros(6)
    q0[4] = 0.02
    T1 = _pose(q0)
    T1[:3, 3] += [0.0, 0.0, -20.0]
    poses = ik.lin_trajectory(ROBOT, q0, T1, 250.0, 0.004, frame="flange")
    res = ik.solve_trajectory(ROBOT, q0, poses, method="guarded")
    assert res.success and len(poses) >= 3
    path = np.vstack([q0, q0, res.theta])                           # θ'(−2) = θ'(−1): no motion before
    for k, calls in enumerate(spy.per_via_point()):
        first = calls[0]
        assert first[0] == "guards" and np.array_equal(first[1], np.zeros(6))
        assert np.array_equal(first[2], path[k + 1] - path[k]), k


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_a_non_finite_increment_is_divergence_of_infinite_size(monkeypatch, bad):
    """Validated inputs give finite increments; should a step still return NaN or ±inf (injected
    here), the via-point diverges, its size is reported as inf, and no θ' is returned for it."""
    def broken(*args, **kwargs):
        return np.array([0.0, bad, 0.0, 0.0, 0.0, 0.0])

    monkeypatch.setattr(ik, "_step", broken)
    res = ik.solve_trajectory(ROBOT, Q0, _pose(Q0 + 1e-3)[None], method="guarded")
    assert not res.success and [str(s) for s in res.status] == ["diverged"] and res.failed_index == 0
    assert "an increment of inf rad exceeds max_step" in res.message
    assert np.all(np.isnan(res.theta[0]))
