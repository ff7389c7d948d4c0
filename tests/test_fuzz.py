"""Fuzz the public API of ref_impl (everything in ref_impl.__all__ but `ik` and `robots`) with random
good and bad input: a call with good arguments returns finite results; a call with a bad argument
raises ValueError or TypeError whose message names that argument (or, for a robot that is not a
`Robot`, the function called).  Arrays are at most a few samples, so every example is quick."""
import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ref_impl as ri
from ref_impl.tolerances import LIMIT_BOUND_RAD, RANK_RTOL, REACH_MAX_MM, REACH_MIN_MM

TWO_PI = 2 * math.pi

# -- good and bad values --------------------------------------------------------------------------

finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
#: Signed lengths [mm]: zero, tiny, robot-sized and huge (a reach up to ~1e41 mm stays in range).
length = st.one_of(st.just(0.0), st.floats(-2000, 2000, allow_nan=False),
                   st.builds(lambda s, e: s * 10.0 ** e, st.sampled_from([-1.0, 1.0]), st.integers(-3, 40)),
                   st.builds(np.float32, st.floats(-2000, 2000, width=32)))
not_a_number = st.sampled_from([None, "0.1", b"1", [1, "a"], {"x": 1}, object(), 1 + 2j])
non_finite = st.sampled_from([math.nan, math.inf, -math.inf])


def batch_shapes(last):
    return st.sampled_from([(), (0,), (1,), (3,), (2, 2)]).map(lambda s: s + last)


def real_arrays(last, elements=finite):
    return batch_shapes(last).flatmap(lambda shape: st.builds(
        lambda xs: np.array(xs, dtype=float).reshape(shape), st.lists(elements, min_size=math.prod(shape),
                                                                       max_size=math.prod(shape))))


def _spoil(a, v, k):
    """a copy of the array a with entry k (mod its size) set to v."""
    b = np.array(a, dtype=float)
    b.reshape(-1)[k % b.size] = v
    return b


def with_a_bad_entry(arrays):
    """Arrays with one entry NaN or ±inf (non-empty)."""
    return st.builds(_spoil, arrays.filter(lambda a: a.size > 0), non_finite, st.integers(0, 99))


def bad_arrays(last):
    """Arrays that are not real finite (..., last): wrong last axis, NaN/inf, text, complex, bool, None."""
    wrong = tuple(x + 1 for x in last) if last else (2,)
    return st.one_of(
        with_a_bad_entry(real_arrays(last)),
        real_arrays(wrong).filter(lambda a: a.size > 0),
        st.builds(lambda a: a.astype(complex), real_arrays(last).filter(lambda a: a.size > 0)),
        st.builds(lambda a: a > 0, real_arrays(last).filter(lambda a: a.size > 0)),
        st.builds(lambda a: a.astype(str), real_arrays(last).filter(lambda a: a.size > 0)),
        not_a_number,
    )


def bad_joint_arrays():
    return st.one_of(bad_arrays((6,)), st.just(1.0), st.just([[0.0] * 6, [0.0] * 5]))


angles_good = st.one_of(finite, real_arrays(()), real_arrays((2,)))
angles_bad = st.one_of(non_finite, with_a_bad_entry(real_arrays((3,))), not_a_number,
                       st.builds(lambda a: a.astype(complex), real_arrays((3,)).filter(lambda a: a.size > 0)),
                       st.just([True, False]), st.just(np.array(["0.1"])))


def rotations():
    """Rotation matrices (3, 3) computed from unit axes and angles through ref_impl."""
    axis = st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 0.1)
    return st.builds(lambda u, t: ri.axis_angle_matrix(np.array(u) / np.linalg.norm(u), t)[:3, :3],
                     axis, st.floats(-10, 10))


def rigid():
    def make(R, p):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, p
        return T
    return st.builds(make, rotations(), st.lists(st.floats(-1e4, 1e4), min_size=3, max_size=3))


def not_rigid():
    def scaled(T, s):
        T = T.copy()
        T[:3, :3] *= s
        return T

    def last_row(T, v):
        T = T.copy()
        T[3, :] = v
        return T
    return st.one_of(
        st.builds(scaled, rigid(), st.sampled_from([0.0, 0.5, 1 + 1e-9, 2.0])),
        st.builds(lambda T: T @ np.diag([1.0, 1.0, -1.0, 1.0]), rigid()),
        st.builds(last_row, rigid(), st.sampled_from([[1.0, 2, 3, 4], [0.0, 0, 0, 2], [0.0, 0, 0, 0]])),
        st.builds(_spoil, rigid(), non_finite, st.integers(0, 15)),
        st.just(np.eye(3)), st.just("identity"), st.just(None),
    )


def limits():
    return st.lists(st.lists(st.floats(-LIMIT_BOUND_RAD, LIMIT_BOUND_RAD), min_size=2, max_size=2).map(sorted),
                    min_size=6, max_size=6)


def good_robot_kwargs():
    return st.fixed_dictionaries(
        {k: length for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")},
        optional={"lambda7": length, "limits": limits(), "name": st.text(max_size=5),
                  "joint_signs": st.lists(st.sampled_from([-1, 1.0]), min_size=6, max_size=6),
                  "joint_offsets": st.lists(st.floats(-LIMIT_BOUND_RAD, LIMIT_BOUND_RAD), min_size=6, max_size=6),
                  "base": rigid(), "tool": rigid(), "source": st.text(max_size=5)})


def _reach(kw):
    return sum(abs(float(kw.get(k, 0.0))) for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6", "lambda7"))


robots = good_robot_kwargs().filter(lambda kw: REACH_MIN_MM <= _reach(kw) <= REACH_MAX_MM).map(lambda kw: ri.Robot(**kw))
not_robots = st.sampled_from([None, "irb1400", 3, {"l1": 150.0}, np.eye(4), ri.IRB1400.dh_table(), [ri.IRB1400]])

BAD_ROBOT_FIELDS = {
    "l1": st.one_of(non_finite, not_a_number, st.just(True)), "l2": st.just(1e300), "l3": st.just("120"),
    "lambda4": st.one_of(non_finite, st.just(None)), "lambda7": st.just(np.nan),
    "limits": st.one_of(st.just(((-170.0, 170.0),) * 6), st.just(((1.0, 0.0),) * 6), st.just(((0, 1),) * 5),
                        st.just("limits"), st.just(((0.0, math.nan),) * 6)),
    "name": st.sampled_from([None, 3, b"x"]), "source": st.sampled_from([None, 1.0]),
    "joint_signs": st.sampled_from([(1, 1, 2, 1, 1, 1), (1,) * 5, "++++++", (1, 1, 1, 1, 1, math.nan)]),
    "joint_offsets": st.sampled_from([(0, 90, 0, 0, 0, 0), (0,) * 7, "000000", (math.inf,) * 6]),
    "base": not_rigid(), "tool": not_rigid(),
}


# -- the calls ---------------------------------------------------------------------------------------

class Call:
    """Arguments drawn for one call, and the names of those drawn bad."""

    def __init__(self, data):
        self.data, self.args, self.bad = data, [], []

    def arg(self, name, good, bad):
        """Draw argument `name` from `bad` one time in four, else from `good`."""
        is_bad = self.data.draw(st.integers(0, 3), label=f"{name} bad") == 0
        value = self.data.draw(bad if is_bad else good, label=name)
        if is_bad:
            self.bad.append(name)
        self.args.append(value)
        return value


def robot_arg(c):
    return c.arg("robot", robots, not_robots)


def q_arg(c, name="q"):
    return c.arg(name, real_arrays((6,)), bad_joint_arrays())


def draw_links(c):
    """Good link matrices (..., n, 4, 4) Aᵢ = Rot(uᵢ, qᵢ) Bᵢ with their axes (n, 3), or bad ones."""
    n = c.data.draw(st.integers(1, 7), label="n")
    u = np.array(c.data.draw(st.lists(rotations(), min_size=n, max_size=n), label="axes"))[:, :, 2]
    B = np.array(c.data.draw(st.lists(rigid(), min_size=n, max_size=n), label="B"))
    q = c.data.draw(real_arrays((n,), st.floats(-10, 10)), label="q")
    A = ri.axis_angle_matrix(u, q) @ B
    def spoil_links(kind):
        B2 = A.copy()
        if B2.size == 0 or kind == "shape":
            return A[..., :3, :3]
        flat = B2.reshape(-1, 4, 4)
        if kind == "nan":
            flat[0, 1, 3] = math.nan
        elif kind == "scale":
            flat[-1, :3, :3] *= 1.001
        elif kind == "mirror":
            flat[0, :3, 2] *= -1
        elif kind == "row":
            flat[0, 3, 0] = 1.0
        return B2
    bad_A = st.one_of(st.sampled_from(["nan", "scale", "mirror", "row", "shape"]).map(spoil_links),
                      st.just("A"), st.just(A.astype(complex)), st.just(np.zeros((0, 4, 4))))
    c.arg("A", st.just(A), bad_A)
    bad_axes = st.sampled_from([np.zeros((n, 3)), 2 * u, u * (1 + 1e-9), np.ones((n + 1, 3)), "z", u + math.nan])
    c.arg("axes", st.sampled_from([u, None]), bad_axes)


SPECS = {
    "as_joint_array": (ri.as_joint_array, lambda c: q_arg(c)),
    "within_limits": (ri.within_limits, lambda c: (robot_arg(c), q_arg(c))),
    "check_within_limits": (ri.check_within_limits, lambda c: (robot_arg(c), q_arg(c))),
    "axis_angle_matrix": (ri.axis_angle_matrix, lambda c: (
        c.arg("axes", st.sampled_from([[0.0, 0.0, 1.0], [[1.0, 0.0, 0.0]] * 2, [0.6, 0.0, 0.8]]),
              st.sampled_from([[0.0, 0.0, 0.0], [0.0, 0.0, 2.0], [0.0, 1.0], "x", [math.nan, 0, 1]])),
        c.arg("theta", st.one_of(finite, real_arrays((2,))), angles_bad))),
    "dh_transform": (ri.dh_transform, lambda c: (
        c.arg("theta", angles_good, angles_bad), c.arg("d", finite, angles_bad), c.arg("a", finite, angles_bad),
        *_cos_sin(c))),
    "link_matrices": (ri.link_matrices, lambda c: (robot_arg(c), q_arg(c))),
    "link_matrices_from_dh": (ri.link_matrices_from_dh, lambda c: (robot_arg(c), q_arg(c))),
    "gripper_matrix": (ri.gripper_matrix, lambda c: robot_arg(c)),
    "partial_chain": (ri.partial_chain, lambda c: (robot_arg(c), q_arg(c), c.arg(
        "i", st.one_of(st.integers(1, 6), st.builds(np.int64, st.integers(1, 6))),
        st.sampled_from([0, 7, -1, 1.5, True, "1", None])))),
    "forward_kinematics": (ri.forward_kinematics, lambda c: (robot_arg(c), q_arg(c))),
    "forward_kinematics_closed_form": (ri.forward_kinematics_closed_form, lambda c: (robot_arg(c), q_arg(c))),
    "gripper_pose": (ri.gripper_pose, lambda c: (robot_arg(c), q_arg(c))),
    "jacobian": (ri.jacobian, lambda c: (robot_arg(c), q_arg(c))),
    "jacobian_general": (ri.jacobian_general, lambda c: (robot_arg(c), q_arg(c))),
    "jacobian_from_links": (ri.jacobian_from_links, draw_links),
    "gripper_to_flange_differentials": (ri.gripper_to_flange_differentials, lambda c: (robot_arg(c), q_arg(c, "d7"))),
    "jacobian_det": (ri.jacobian_det, lambda c: (robot_arg(c), q_arg(c))),
    "jacobian_det_printed": (ri.jacobian_det_printed, lambda c: (robot_arg(c), q_arg(c))),
    "singular_factors": (ri.singular_factors, lambda c: (robot_arg(c), q_arg(c))),
    "singular_distances": (ri.singular_distances, lambda c: (robot_arg(c), q_arg(c))),
    "vanishing_factors": (ri.vanishing_factors, lambda c: (robot_arg(c), q_arg(c), c.arg(
        "tol", st.one_of(st.floats(0, 10), st.builds(np.float32, st.floats(0, 1, width=32)), st.integers(0, 3)),
        st.one_of(st.floats(max_value=-1e-300), non_finite, not_a_number, st.just(True), st.just(np.array([0.1])))))),
    "elbow_distance": (ri.elbow_distance, lambda c: (robot_arg(c), c.arg("theta3", angles_good, angles_bad))),
    "theta3_star_dd": (ri.theta3_star_dd, lambda c: robot_arg(c)),
    "singular_theta3_star": (ri.singular_theta3_star, lambda c: robot_arg(c)),
    "theta3_star_roots": (ri.theta3_star_roots, lambda c: robot_arg(c)),
    "singular_theta3_double_star": (ri.singular_theta3_double_star,
                                    lambda c: (robot_arg(c), c.arg("theta2", angles_good, angles_bad))),
    "theta3_double_star_discriminant": (ri.theta3_double_star_discriminant,
                                        lambda c: (robot_arg(c), c.arg("theta2", angles_good, angles_bad))),
    "locus_reachability": (ri.locus_reachability, lambda c: robot_arg(c)),
    "minimal_increment": (ri.minimal_increment, lambda c: (
        c.arg("encoder_counts", st.one_of(st.integers(1, 10 ** 7), st.builds(np.int64, st.integers(1, 10 ** 7))),
              st.sampled_from([0, -5, 4096.0, True, "4096", None])),
        c.arg("gear_ratio", st.floats(1, 1e6), st.one_of(st.floats(max_value=0), non_finite, not_a_number,
                                                       st.just(False))))),
    "dimensionless_jacobian": (ri.dimensionless_jacobian, lambda c: (robot_arg(c), c.arg(
        "J", real_arrays((6, 6)), st.one_of(bad_arrays((6, 6)), st.just(np.ones(6)))))),
    "jacobian_rank": (ri.jacobian_rank, lambda c: (robot_arg(c), q_arg(c), c.arg(
        "rtol", st.one_of(st.just(RANK_RTOL), st.floats(1e-300, 0.999), st.builds(np.float32, st.floats(2 ** -20, 0.5, width=32))),
        st.one_of(st.floats(max_value=0), st.floats(min_value=1), non_finite, not_a_number, st.just(True))))),
}


def _cos_sin(c):
    angle = c.data.draw(st.floats(-10, 10), label="alpha")
    cos_alpha = c.arg("cos_alpha", st.just(math.cos(angle)), st.one_of(st.just(2.0), non_finite, st.just("0")))
    sin_alpha = c.arg("sin_alpha", st.just(math.sin(angle)), st.one_of(st.just(math.sin(angle) + 0.1), st.just(None)))
    return cos_alpha, sin_alpha


def _finite(out):
    """Every number in out (arrays, tuples, dicts of them) is finite; None and bools pass."""
    if isinstance(out, dict):
        return all(_finite(v) for v in out.values())
    if isinstance(out, (tuple, list)):
        return all(_finite(v) for v in out)
    if out is None or isinstance(out, (bool, np.bool_, str)):
        return True
    return bool(np.all(np.isfinite(np.asarray(out))))


def _names(message, names):
    return any(re.search(rf"(?<![\w']){re.escape(n)}(?![\w'])", message) for n in names)


def _degenerate_forearm(args):
    return any(isinstance(a, ri.Robot) and a.lambda4 == 0 and a.l3 == 0 for a in args)


FUZZ = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                        HealthCheck.too_slow])


@pytest.mark.parametrize("name", list(SPECS))
@FUZZ
@given(data=st.data())
def test_fuzz_public_api(name, data):
    fn, build = SPECS[name]
    call = Call(data)
    build(call)
    try:
        out = fn(*call.args)
    except (ValueError, TypeError) as exc:
        message = str(exc)
        if call.bad:
            allowed = ["robot" if b == "robot" else b for b in call.bad]
            assert _names(message, allowed), f"{name}{call.bad}: {type(exc).__name__}: {message}"
            if "robot" in call.bad and isinstance(exc, TypeError) and "robot must be a Robot" in message:
                assert message.startswith(name), message
        elif "lambda4 = l3 = 0" in message:
            assert _degenerate_forearm(call.args), message        # documented: (4.2) has no Θ'3* then
        elif name == "check_within_limits":
            assert "outside the limits" in message and _names(message, ["q"]), message
        else:
            raise AssertionError(f"{name} refused good input: {type(exc).__name__}: {message}") from exc
    else:
        assert not call.bad, f"{name} accepted bad {call.bad}: {[a for a in call.args]!r:.300}"
        if name == "singular_theta3_double_star":
            robot, theta2 = call.args
            real = ri.theta3_double_star_discriminant(robot, theta2) >= 0
            assert np.all(np.isfinite(out[real])) and np.all(np.isnan(out[~real])), "NaN only where no real root"
        else:
            assert _finite(out), f"{name} returned non-finite values for good input"


@FUZZ
@given(data=st.data())
def test_fuzz_robot_record(data):
    kwargs = data.draw(good_robot_kwargs(), label="good")
    bad = data.draw(st.lists(st.sampled_from(sorted(BAD_ROBOT_FIELDS)), max_size=2, unique=True), label="bad fields")
    for field in bad:
        kwargs[field] = data.draw(BAD_ROBOT_FIELDS[field], label=field)
    try:
        robot = ri.Robot(**kwargs)
    except (ValueError, TypeError) as exc:
        names = bad or ["l1", "l2", "l3", "lambda1", "lambda4", "lambda6", "lambda7"]   # good fields: only the reach
        assert _names(str(exc), names), f"{bad}: {exc}"
        if not bad:
            assert not REACH_MIN_MM <= _reach(kwargs) <= REACH_MAX_MM, exc
    else:
        assert not bad, f"Robot accepted bad {bad}: {[kwargs[b] for b in bad]!r}"
        assert 0 < robot.reach_mm < math.inf and _finite(ri.jacobian_rank(robot, np.zeros(6)))
