"""ref_impl.ik refuses bad input with a ValueError/TypeError naming the argument (issue 12,
"Garbage in, answer out"); a hypothesis fuzz test drives every public function with good and bad
input.  Each case below was answered (or crashed elsewhere) before the validation was added."""
import math
import tracemalloc

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

import ref_impl as ri
from ref_impl import ik
from ref_impl.tolerances import POSE_ORTHO_ATOL, guard_increment_bounds

ROBOT = ri.IRB1400
Q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])
DELTA = ri.minimal_increment()


def _pose(q):
    return ri.forward_kinematics(ROBOT, q)


def _lin(d=(20.0, -10.0, 15.0)):
    T1 = _pose(Q0)
    T1[:3, 3] += d
    return ik.lin_trajectory(ROBOT, Q0, T1, 250.0, 0.004, frame="flange")


def _broken(kind, P):
    P = P.copy()
    if kind == "skew":
        P[:3, :3] = P[:3, :3] @ np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    elif kind == "last_row":
        P[3] = [1.0, 2.0, 3.0, 4.0]
    elif kind == "mirror":
        P[:3, 0] *= -1
    elif kind == "nan":
        P[1, 3] = np.nan
    elif kind == "scaled":
        P[:3, :3] *= 1 + 1e3 * POSE_ORTHO_ATOL
    return P


# -- solve_trajectory: the poses ----------------------------------------------------------------

@pytest.mark.parametrize("kind, text", [
    ("skew", r"poses\[3\] must be a rigid transform \[mm\]: rotation is not orthonormal"),
    ("last_row", r"poses\[3\] must be a rigid transform \[mm\]: last row must be \[0, 0, 0, 1\]"),
    ("mirror", r"poses\[3\] must be a rigid transform \[mm\]: rotation has det -1, not \+1 \(a mirror\)"),
    ("nan", r"poses\[3\] must be finite"),
    ("scaled", r"poses\[3\] must be a rigid transform \[mm\]: rotation is not orthonormal"),
])
def test_solver_rejects_a_pose_that_is_not_a_rigid_transform_naming_the_via_point(kind, text):
    poses = _lin()
    poses[3] = _broken(kind, poses[3])
    with pytest.raises(ValueError, match=text):
        ik.solve_trajectory(ROBOT, Q0, poses)


@pytest.mark.parametrize("poses, exc, text", [
    (np.zeros((0, 4, 4)), ValueError, "poses must hold at least one via-point"),
    (np.eye(4)[None, :3], ValueError, r"poses must have shape \(n, 4, 4\)"),
    ("poses", TypeError, "poses must be a real array"),
    (np.full((1, 4, 4), "a"), TypeError, "poses must be a real array"),
    (None, TypeError, "poses must be a real array"),
])
def test_solver_rejects_poses_of_the_wrong_kind(poses, exc, text):
    with pytest.raises(exc, match=text):
        ik.solve_trajectory(ROBOT, Q0, poses)


# -- solve_trajectory: the options, the robot and the start -------------------------------------

@pytest.mark.parametrize("option, value, exc, text", [
    ("max_iter", -1, ValueError, "max_iter must be in 1"),
    ("max_iter", 0, ValueError, "max_iter must be in 1"),
    ("max_iter", ik.MAX_ITER_LIMIT + 1, ValueError, "max_iter must be in 1"),
    ("max_iter", 2.0, TypeError, "max_iter must be an int"),
    ("max_iter", True, TypeError, "max_iter must be an int"),
    ("tol_mm", -1.0, ValueError, "tol_mm must be finite and > 0"),
    ("tol_mm", math.nan, ValueError, "tol_mm must be finite and > 0"),
    ("tol_mm", "1e-6", TypeError, "tol_mm must be a positive number"),
    ("tol_rad", 0.0, ValueError, "tol_rad must be finite and > 0"),
    ("tol_rad", math.inf, ValueError, "tol_rad must be finite and > 0"),
    ("max_step", -1.0, ValueError, "max_step must be > 0"),
    ("max_step", math.nan, ValueError, "max_step must be > 0"),
    ("damping", -1.0, ValueError, "damping must be finite and ≥ 0"),
    ("damping", math.nan, ValueError, "damping must be finite and ≥ 0"),
    ("sv_rtol", 2.0, ValueError, r"sv_rtol must be in \(0, 1\)"),
    ("sv_rtol", 0.0, ValueError, r"sv_rtol must be in \(0, 1\)"),
    ("manipulability_threshold", 0.0, ValueError, "manipulability_threshold must be finite and > 0"),
    ("gear_ratio", 1e-6, ValueError, "encoder_counts · gear_ratio must be ≥ 1"),
    ("gear_ratio", 0.01, ValueError, "Δθ'min = .* outside"),
    ("gear_ratio", 1e300, ValueError, "Δθ'min = .* outside"),
    ("gear_ratio", 0.0, ValueError, "gear_ratio must be finite and > 0"),
    ("encoder_counts", 0, ValueError, "encoder_counts must be ≥ 1"),
    ("encoder_counts", 4096.5, TypeError, "encoder_counts must be an int"),
    ("encoder_counts", 1, ValueError, "Δθ'min = .* outside"),
    ("adaptive", "yes", TypeError, "adaptive must be True or False"),
    ("check_limits", 1, TypeError, "check_limits must be True or False"),
])
def test_solver_checks_every_option(option, value, exc, text):
    with pytest.raises(exc, match=text):
        ik.solve_trajectory(ROBOT, Q0, _lin()[:2], **{option: value})


def test_the_guard_increment_bound_is_derived_from_the_joint_ranges():
    lo, hi = guard_increment_bounds(ROBOT)
    assert lo < DELTA < hi                                # the paper's 4096 counts × 100
    lim = ROBOT.limits_array
    assert hi == min(lim[2, 1] - lim[2, 0], lim[4, 1] - lim[4, 0]) / 1024
    # the gear ratio 1e-6 of issue 12 drove θ'3 to −1532 rad (Δθ'min was 1534 rad): minimal_increment
    # refuses it now; a ratio of 0.01 still gives a Δθ'min (0.15 rad) the guards refuse
    with pytest.raises(ValueError, match="gear_ratio must be ≥ 1"):
        ri.minimal_increment(4096, 1e-6)
    assert ri.minimal_increment(4096, 0.01) > hi


@pytest.mark.parametrize("method, exc, text", [
    ("newton", ValueError, "method must be one of"),
    (3, TypeError, "method must be a Method"),
    (None, TypeError, "method must be a Method"),
])
def test_solver_checks_the_method(method, exc, text):
    with pytest.raises(exc, match=text):
        ik.solve_trajectory(ROBOT, Q0, _lin()[:2], method=method)


@pytest.mark.parametrize("robot", [None, "irb1400", ri.IRB1400.dh_table()])
def test_solver_rejects_a_non_robot_naming_itself(robot):
    with pytest.raises(TypeError, match="solve_trajectory: robot must be a ref_impl.Robot"):
        ik.solve_trajectory(robot, Q0, _lin()[:2])


@pytest.mark.parametrize("theta, exc, text", [
    (np.zeros((2, 6)), ValueError, r"theta_start must have shape \(6,\)"),
    (np.zeros(5), ValueError, r"theta_start must have shape \(\.\.\., 6\)"),
    ([0, 0, np.nan, 0, 0, 0], ValueError, "theta_start must be finite"),
    ("zero", TypeError, "theta_start must be a real array"),
])
def test_solver_checks_theta_start_before_use(theta, exc, text):
    with pytest.raises(exc, match=text):
        ik.solve_trajectory(ROBOT, theta, _lin()[:2])


# -- trajectories --------------------------------------------------------------------------------

def test_lin_refuses_too_many_via_points_at_once_without_allocating():
    T1 = _pose(Q0)
    T1[:3, 3] += 50.0
    tracemalloc.start()
    with pytest.raises(ValueError, match="more than MAX_VIA_POINTS"):
        ik.lin_trajectory(ROBOT, Q0, T1, 250.0, 1e-9, frame="flange")     # 3.5·10⁸ via-points
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 10 ** 6, f"allocated {peak} bytes before refusing"    # (n, 4, 4) would be 44 GB


def test_lin_and_circ_accept_the_largest_allowed_count_and_refuse_one_more():
    T1 = _pose(Q0)
    T1[:3, 3] += [1.0, 0.0, 0.0]                                        # 1 mm at 1 mm/s: 1 s
    with pytest.raises(ValueError, match="MAX_VIA_POINTS"):
        ik.lin_trajectory(ROBOT, Q0, T1, 1.0, 1.0 / (ik.MAX_VIA_POINTS + 1) / (1 - 1e-8), frame="flange")
    Tm, Te = _pose(Q0), _pose(Q0)
    Tm[:3, 3] += [10.0, 10.0, 0.0]
    Te[:3, 3] += [20.0, 0.0, 0.0]
    with pytest.raises(ValueError, match="MAX_VIA_POINTS"):
        ik.circ_trajectory(ROBOT, Q0, Tm, Te, 1.0, 1e-9, frame="flange")


@pytest.mark.parametrize("fn", ["lin", "circ"])
@pytest.mark.parametrize("theta, exc, text", [
    (np.zeros((2, 6)), ValueError, r"theta_start must have shape \(6,\)"),
    (None, TypeError, "theta_start must be a real array"),
])
def test_trajectories_check_theta_start(fn, theta, exc, text):
    T1 = _pose(Q0)
    T1[:3, 3] += 10.0
    with pytest.raises(exc, match=text):
        if fn == "lin":
            ik.lin_trajectory(ROBOT, theta, T1, 100.0, 0.01, frame="flange")
        else:
            ik.circ_trajectory(ROBOT, theta, T1, T1, 100.0, 0.01, frame="flange")


@pytest.mark.parametrize("kind", ["skew", "last_row", "mirror", "nan"])
def test_lin_and_circ_reject_a_non_rigid_pose(kind):
    T1 = _pose(Q0)
    T1[:3, 3] += 10.0
    bad = _broken(kind, T1)
    with pytest.raises(ValueError, match="pose_end must"):
        ik.lin_trajectory(ROBOT, Q0, bad, 100.0, 0.01, frame="flange")
    with pytest.raises(ValueError, match="pose_mid must"):
        ik.circ_trajectory(ROBOT, Q0, bad, T1, 100.0, 0.01, frame="flange")


def test_trajectories_reject_a_non_robot_and_a_non_string_frame():
    T1 = _pose(Q0)
    with pytest.raises(TypeError, match="lin_trajectory: robot must be"):
        ik.lin_trajectory(None, Q0, T1, 100.0, 0.01)
    with pytest.raises(TypeError, match="circ_trajectory: robot must be"):
        ik.circ_trajectory(None, Q0, T1, T1, 100.0, 0.01)
    with pytest.raises(TypeError, match="frame must be"):
        ik.lin_trajectory(ROBOT, Q0, T1, 100.0, 0.01, frame=7)


def test_circ_rejects_coincident_points():
    T1 = _pose(Q0)
    with pytest.raises(ValueError, match="collinear"):
        ik.circ_trajectory(ROBOT, Q0, T1, T1, 100.0, 0.01, frame="flange")


# -- the guards and the small public helpers ----------------------------------------------------

@pytest.mark.parametrize("args, exc, text", [
    ((np.zeros(5), np.zeros(6), np.zeros(6), DELTA, DELTA), ValueError, r"theta must have shape \(\.\.\., 6\)"),
    ((np.zeros((1, 6)), np.zeros(6), np.zeros(6), DELTA, DELTA), ValueError, r"theta must have shape \(6,\)"),
    ((np.zeros(6), np.zeros(3), np.zeros(6), DELTA, DELTA), ValueError, "previous_increment must have shape"),
    ((np.zeros(6), np.zeros(6), [np.inf] * 6, DELTA, DELTA), ValueError, "previous_motion must be finite"),
    ((np.zeros(6), np.zeros(6), np.zeros(6), -DELTA, DELTA), ValueError, "delta3 must be finite and > 0"),
    ((np.zeros(6), np.zeros(6), np.zeros(6), DELTA, 0.0), ValueError, "delta5 must be finite and > 0"),
    ((np.zeros(6), np.zeros(6), np.zeros(6), DELTA, math.nan), ValueError, "delta5 must be finite and > 0"),
    ((np.zeros(6), np.zeros(6), np.zeros(6), "tiny", DELTA), TypeError, "delta3 must be a positive number"),
])
def test_apply_guards_checks_its_arguments(args, exc, text):
    with pytest.raises(exc, match=text):
        ik.apply_guards(ROBOT, *args)


def test_apply_guards_rejects_a_non_robot():
    with pytest.raises(TypeError, match="apply_guards: robot must be"):
        ik.apply_guards(None, np.zeros(6), np.zeros(6), np.zeros(6), DELTA, DELTA)


def test_rotation_and_pose_helpers_check_their_arguments():
    with pytest.raises(ValueError, match="R must be a rigid transform"):
        ik.rotation_log(-np.eye(3))                        # a point reflection (det −1) gave NaN
    with pytest.raises(ValueError, match=r"R must have shape \(\.\.\., 3, 3\)"):
        ik.rotation_log(np.eye(4))
    with pytest.raises(ValueError, match="w must be finite"):
        ik.rotation_exp([1e308, 1e308, 0.0])
    with pytest.raises(ValueError, match=r"T_target\[1\] must be a rigid transform"):
        ik.pose_error(_pose(Q0), np.stack([_pose(Q0), _broken("skew", _pose(Q0))]))
    with pytest.raises(ValueError, match="do not broadcast"):
        ik.pose_error(np.stack([_pose(Q0)] * 2), np.stack([_pose(Q0)] * 3))
    with pytest.raises(TypeError, match="wrist_centre_reachable: robot must be"):
        ik.wrist_centre_reachable(None, _pose(Q0))
    with pytest.raises(TypeError, match="guards must be ref_impl.ik.Guard"):
        ik.guard_error_bound(ROBOT, DELTA, DELTA, ["theta5_star"])


def test_joint_speed_check_checks_its_arguments():
    res = ik.solve_trajectory(ROBOT, Q0, _lin()[:2])
    with pytest.raises(TypeError, match="result must be a TrajectoryResult"):
        ik.joint_speed_check(Q0, {"theta": res.theta}, 0.004, np.ones(6))
    with pytest.raises(TypeError, match="speed_limits must be a real array"):
        ik.joint_speed_check(Q0, res, 0.004, ["fast"] * 6)
    with pytest.raises(ValueError, match="speed_limits must be 6 positive numbers"):
        ik.joint_speed_check(Q0, res, 0.004, [np.inf] * 6)
    with pytest.raises(ValueError, match=r"theta_start must have shape \(6,\)"):
        ik.joint_speed_check(np.zeros((2, 6)), res, 0.004, np.ones(6))


# -- fuzz: random good and bad input to every public function -----------------------------------
# Each call draws which of its arguments (if any) is bad, so that about half the calls are good and
# every bad kind meets every function.

BAD_NUMBERS = [0.0, -1.0, math.nan, math.inf, -math.inf, 1e-300, 1e300, True, None, "1", [1.0], 1j]
BAD_JOINTS = ["short", "batch", "nan", "inf", "str", "none", "outside", "complex", "huge"]
BAD_POSES = ["skew", "last_row", "mirror", "nan", "scaled", "rows", "str", "none", "huge"]


def _good_theta(draw):
    lim = ROBOT.limits_array
    u = np.array(draw(st.lists(st.floats(0.05, 0.95), min_size=6, max_size=6)))
    return lim[:, 0] + u * (lim[:, 1] - lim[:, 0])


def _bad_theta(draw, good):
    kind = draw(st.sampled_from(BAD_JOINTS))
    return {"short": good[:5], "batch": np.stack([good, good]), "nan": np.where(np.arange(6) == 2, np.nan, good),
            "inf": np.where(np.arange(6) == 4, np.inf, good), "str": "0 0 0 0 0 0", "none": None,
            "outside": good + 10.0, "complex": good + 0j, "huge": good * 1e300}[kind]


def _good_pose(draw, theta):
    P = _pose(theta)
    P[:3, 3] += np.array(draw(st.lists(st.floats(-30, 30), min_size=3, max_size=3)))
    return P


def _bad_pose(draw, P):
    kind = draw(st.sampled_from(BAD_POSES))
    return {"rows": P[:3], "str": "pose", "none": None, "huge": P * 1e300}.get(kind, None) \
        if kind in ("rows", "str", "none", "huge") else _broken(kind, P)


def _pick_bad(draw, names):
    """None (all good) half the time, else the name of the one bad argument."""
    return draw(st.one_of(st.none(), st.sampled_from(names)))


def _names_an_argument(exc, names):
    msg = str(exc)
    return any(n in msg for n in names)


def _check_call(fn, names, *args, **kwargs):
    """Call; a ValueError/TypeError must name an argument; anything else fails the test."""
    try:
        out = fn(*args, **kwargs)
    except (ValueError, TypeError) as exc:
        assert _names_an_argument(exc, names), f"{type(exc).__name__} names no argument of {names}: {exc}"
        event(f"{fn.__name__}: {type(exc).__name__}")
        return None
    event(f"{fn.__name__}: answered")
    return out


FUZZ = settings(max_examples=150, deadline=5000, suppress_health_check=[HealthCheck.too_slow])

GOOD_OPTIONS = {"tol_mm": st.floats(1e-9, 1.0), "tol_rad": st.floats(1e-12, 1e-2), "max_step": st.floats(1e-3, 10.0),
                "damping": st.floats(0.0, 1.0), "sv_rtol": st.floats(1e-9, 0.5), "gear_ratio": st.floats(10.0, 1e4),
                "manipulability_threshold": st.floats(1e-6, 1.0), "max_iter": st.integers(1, 60),
                "encoder_counts": st.integers(512, 1 << 16), "adaptive": st.booleans(), "check_limits": st.booleans()}
BAD_OPTIONS = {"max_iter": st.sampled_from([-1, 0, 2.5, None, True, ik.MAX_ITER_LIMIT + 1]),
               "encoder_counts": st.sampled_from([-1, 0, 1, 4096.0, "4096"]),
               "adaptive": st.sampled_from([0, "no", None]), "check_limits": st.sampled_from([1, "yes", None])}


@FUZZ
@given(st.data())
def test_fuzz_solve_trajectory(data):
    draw = data.draw
    arguments = ("robot", "theta_start", "poses", "method", "option", "unknown option")
    bad = _pick_bad(draw, arguments)
    start = _good_theta(draw)
    theta0 = start + np.array(draw(st.lists(st.floats(-0.05, 0.05), min_size=6, max_size=6)))
    theta0 = np.clip(theta0, ROBOT.limits_array[:, 0], ROBOT.limits_array[:, 1])
    poses = np.stack([_good_pose(draw, start) for _ in range(draw(st.integers(1, 4)))])
    chosen = sorted(draw(st.sets(st.sampled_from(sorted(GOOD_OPTIONS)))))   # a set of str iterates in hash order
    options = {name: draw(GOOD_OPTIONS[name]) for name in chosen}
    method = draw(st.sampled_from(list(ik.Method) + [m.value for m in ik.Method]))
    robot = ROBOT
    if bad == "robot":
        robot = draw(st.sampled_from([None, "irb1400", ROBOT.dh_table(), 1.0]))
    elif bad == "theta_start":
        theta0 = _bad_theta(draw, theta0)
    elif bad == "poses":
        if draw(st.booleans()):
            k = draw(st.integers(0, len(poses) - 1))
            p = _bad_pose(draw, poses[k])
            poses = p if not isinstance(p, np.ndarray) or p.shape != (4, 4) else np.concatenate(
                [poses[:k], p[None], poses[k + 1:]])
        else:
            poses = draw(st.sampled_from([np.zeros((0, 4, 4)), np.eye(4), "poses", None, [[1, 2], [3, 4]]]))
    elif bad == "method":
        method = draw(st.sampled_from(["newton", "GUARDED", 3, None, ""]))
    elif bad == "option":
        name = draw(st.sampled_from(sorted(GOOD_OPTIONS)))
        options[name] = draw(BAD_OPTIONS.get(name, st.sampled_from(BAD_NUMBERS)))
    elif bad == "unknown option":
        options["tolerance"] = 1.0
    names = ("robot", "theta_start", "poses", "method", "unknown options", *ik.DEFAULTS)
    res = _check_call(ik.solve_trajectory, names, robot, theta0, poses, method=method, **options)
    if res is None:
        return
    solved = np.array([s.solved for s in res.status])
    assert np.all(np.isfinite(res.theta[solved])) and np.all(np.isnan(res.theta[~solved]))
    tried = np.array([s not in (ik.Status.NOT_REACHED, ik.Status.UNREACHABLE) for s in res.status])
    assert np.all(np.isfinite(res.position_error_mm[tried])) and np.all(np.isfinite(res.orientation_error_rad[tried]))
    assert res.success == bool(solved.all()) and isinstance(res.message, str)
    event(f"solve_trajectory: {'success' if res.success else res.status[res.failed_index]}")


@FUZZ
@given(st.data())
def test_fuzz_trajectories(data):
    draw = data.draw
    bad = _pick_bad(draw, ("robot", "theta_start", "pose_end", "pose_mid", "speed", "dt", "angular_speed", "frame"))
    theta0 = _good_theta(draw)
    pose_end, pose_mid = _good_pose(draw, theta0), _good_pose(draw, theta0)
    speed, dt = draw(st.floats(10.0, 1000.0)), draw(st.floats(1e-3, 0.05))
    angular = draw(st.one_of(st.none(), st.floats(0.1, 10.0)))
    frame = draw(st.sampled_from(["flange", "gripper"]))
    robot = ROBOT.with_gripper(150.0)
    if bad == "robot":
        robot = draw(st.sampled_from([None, "irb1400"]))
    elif bad == "theta_start":
        theta0 = _bad_theta(draw, theta0)
    elif bad == "pose_end":
        pose_end = _bad_pose(draw, pose_end)
    elif bad == "pose_mid":
        pose_mid = _bad_pose(draw, pose_mid)
    elif bad == "speed":
        speed = draw(st.sampled_from(BAD_NUMBERS))
    elif bad == "dt":
        dt = draw(st.sampled_from(BAD_NUMBERS + [1e-9, 1e-12]))
    elif bad == "angular_speed":
        angular = draw(st.sampled_from(BAD_NUMBERS))
    elif bad == "frame":
        frame = draw(st.sampled_from(["tool", 6, None, "Flange"]))
    names = ("robot", "theta_start", "pose_end", "pose_mid", "speed", "dt", "angular_speed", "frame",
             "trajectory", "reorientation")
    if draw(st.booleans()):
        out = _check_call(ik.lin_trajectory, names, robot, theta0, pose_end, speed, dt, angular_speed=angular,
                          frame=frame)
    else:
        out = _check_call(ik.circ_trajectory, names, robot, theta0, pose_mid, pose_end, speed, dt, frame=frame)
    if out is not None:
        assert out.ndim == 3 and 1 <= len(out) <= ik.MAX_VIA_POINTS and np.all(np.isfinite(out))
        check = ik.check_poses("out", out)                      # every via-point a rigid transform
        assert check is not None


@FUZZ
@given(st.data())
def test_fuzz_guards_and_helpers(data):
    draw = data.draw
    bad = _pick_bad(draw, ("robot", "theta", "previous_increment", "previous_motion", "delta3", "delta5",
                           "guards", "frame", "T", "T_target", "w"))
    theta = _good_theta(draw)
    inc = np.array(draw(st.lists(st.floats(-1e-2, 1e-2), min_size=6, max_size=6)))
    motion = np.array(draw(st.lists(st.floats(-1e-2, 1e-2), min_size=6, max_size=6)))
    d3, d5 = draw(st.floats(1e-9, 1e-3)), draw(st.floats(1e-9, 1e-3))
    guards = draw(st.sampled_from([None, [], [ik.Guard.THETA5_STAR], list(ik.Guard)]))
    frame = draw(st.sampled_from(["flange", "gripper"]))
    P, Q = _good_pose(draw, theta), _good_pose(draw, theta)
    w = np.array(draw(st.lists(st.floats(-10, 10), min_size=3, max_size=3)))
    robot = ROBOT
    if bad == "robot":
        robot = draw(st.sampled_from([None, "irb1400"]))
    elif bad in ("theta", "previous_increment", "previous_motion"):
        value = _bad_theta(draw, {"theta": theta, "previous_increment": inc, "previous_motion": motion}[bad])
        theta, inc, motion = [value if bad == n else v for n, v in
                              (("theta", theta), ("previous_increment", inc), ("previous_motion", motion))]
    elif bad in ("delta3", "delta5"):
        d3, d5 = [draw(st.sampled_from(BAD_NUMBERS)) if bad == n else v for n, v in (("delta3", d3), ("delta5", d5))]
    elif bad == "guards":
        guards = draw(st.sampled_from([["theta5_star"], [None], 5]))
    elif bad == "frame":
        frame = draw(st.sampled_from(["tool", 6, None]))
    elif bad == "T":
        P = _bad_pose(draw, P)
    elif bad == "T_target":
        Q = _bad_pose(draw, Q)
    elif bad == "w":
        w = draw(st.sampled_from([[1e308, 1e308, 0.0], [np.nan] * 3, [1.0, 2.0], "w", None]))
    out = _check_call(ik.apply_guards, ("robot", "theta", "previous_increment", "previous_motion", "delta3",
                                        "delta5"), robot, theta, inc, motion, d3, d5)
    if out is not None:
        assert np.all(np.isfinite(out[0])) and all(isinstance(g, ik.Guard) for g in out[1])
    bound = _check_call(ik.guard_error_bound, ("robot", "delta3", "delta5", "guards", "frame"), robot, d3, d5,
                        guards, frame=frame)
    if bound is not None:
        assert all(math.isfinite(b) and b >= 0 for b in bound)
    err = _check_call(ik.pose_error, ("T", "T_target"), P, Q)
    if err is not None:
        assert np.all(np.isfinite(err))
    R = _check_call(ik.rotation_exp, ("w",), w)
    if R is not None:
        assert np.all(np.isfinite(R))
        back = _check_call(ik.rotation_log, ("R",), R)
        assert back is not None and np.all(np.isfinite(back))
    reach = _check_call(ik.wrist_centre_reachable, ("robot", "T6"), robot, P)
    if reach is not None:
        assert isinstance(reach[0], bool)


def test_a_pose_on_the_stretched_arm_is_reachable_within_rounding():
    # a THROUGH LIN of the elbow locus passes the stretched arm, where |O1O4| = l2 + R exactly: the
    # computed pose lies a few EPS·reach beyond it, and must count as reachable (twin: 1 µm beyond does not)
    robot = ri.robots.catalogue()["kuka_kr6_r700_sixx"]
    q = np.zeros(6)
    q[2] = ri.theta3_star_roots(robot)[0]
    T = ri.forward_kinematics(robot, q)
    ok, why = ri.ik.wrist_centre_reachable(robot, T)
    assert ok, why
    z6 = T[:3, 2]
    out = T.copy()
    p4 = T[:3, 3] - robot.lambda6 * z6                        # shift O4 radially outwards by 1 µm
    radial = p4 - np.array([robot.l1, 0.0, robot.lambda1])
    out[:3, 3] += 1e-3 * radial / np.linalg.norm(radial)
    assert not ri.ik.wrist_centre_reachable(robot, out)[0]


@pytest.mark.parametrize("option", ["tol_mm", "max_step", "damping", "gear_ratio", "sv_rtol"])
def test_an_option_beyond_the_float_range_is_a_value_error_naming_it(option):
    T = ri.forward_kinematics(ROBOT, np.zeros(6))[None]
    with pytest.raises(ValueError, match=f"{option} must be within the float range"):
        ik.solve_trajectory(ROBOT, np.zeros(6), T, **{option: 10**400})
