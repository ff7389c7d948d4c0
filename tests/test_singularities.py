import dataclasses
import math
import re
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ref_impl as ri
from crosscheck.paper.numbers import ENCODER_COUNTS, FIG6_THETA_DEG, GEAR_RATIO, SECTION4
from ref_impl import singularities as sg
from ref_impl.singularities import SHOULDER, ELBOW, WRIST
from ref_impl.tolerances import (EPS, RANK_RTOL, det_rounding_bound, factor_atol_mm, jacobian_atol, jacobian_det_atol,
                                 root_atol_rad)

from helpers import random_q, worst

DELTA = ri.minimal_increment(ENCODER_COUNTS, GEAR_RATIO)


def _root_atol(robot):
    """|factor| at a computed root: the factor's own rounding plus the root's rounding times the
    factor's slope, which is ≤ R = √(λ4² + l3²) in θ'3."""
    return factor_atol_mm(robot) + root_atol_rad() * math.hypot(robot.lambda4, robot.l3)


def _det_bound(robot, q, J):
    """|det_LU(J) − (4.1)|: the LU determinant's rounding plus that of (4.1)."""
    return det_rounding_bound(J, jacobian_atol(robot)) + jacobian_det_atol(robot, ri.singular_factors(robot, q))


def _close_to_printed(key, computed):
    p = SECTION4[key]
    assert abs(computed - p.value) <= p.half_unit, f"{key}: computed {computed!r}, printed {p.text}"


def test_det_4_1_equals_det_of_3_15(robot, rng):
    q = random_q(rng, robot)
    J = ri.jacobian(robot, q)
    err = np.abs(np.linalg.det(J) - ri.jacobian_det(robot, q))
    bound = _det_bound(robot, q, J)
    assert np.all(err <= bound), worst(err / bound)


lengths = st.floats(-1500, 1500, allow_nan=False, allow_infinity=False)


@given(l1=lengths, l2=lengths, l3=lengths, lambda4=lengths, lambda6=lengths,
       q=st.lists(st.floats(-2 * np.pi, 2 * np.pi), min_size=6, max_size=6))
def test_det_4_1_for_any_signed_robot(l1, l2, l3, lambda4, lambda6, q):
    robot = ri.Robot(l1=l1, l2=l2, l3=l3, lambda1=300.0, lambda4=lambda4, lambda6=lambda6)
    J = ri.jacobian_general(robot, q)
    assert abs(np.linalg.det(J) - ri.jacobian_det(robot, q)) <= _det_bound(robot, q, J)


def test_theta3_star_roots_zero_the_elbow_factor(robot):
    q = np.zeros((2, 6))
    q[:, 2] = ri.theta3_star_roots(robot)
    assert np.all(np.abs(ri.singular_factors(robot, q)[:, ELBOW]) <= _root_atol(robot))
    assert -math.pi / 2 < ri.singular_theta3_star(robot) <= math.pi / 2


def test_theta3_double_star_roots_zero_the_shoulder_factor(robot, rng):
    theta2 = rng.uniform(-math.pi, math.pi, 4000)
    roots = ri.singular_theta3_double_star(robot, theta2)
    exists = ri.theta3_double_star_discriminant(robot, theta2) >= 0
    assert np.array_equal(~np.isnan(roots), np.repeat(exists[:, None], 2, axis=1))
    q = np.zeros(roots.shape + (6,))
    q[..., 1], q[..., 2] = theta2[:, None], roots
    f = ri.singular_factors(robot, q[exists])[..., SHOULDER]
    assert np.all(np.abs(f) <= _root_atol(robot)), worst(np.abs(f))


#: Keep samples where the printed form's numerator and denominator are ≥ this fraction of R: there
#: its cancellation amplifies rounding by at most 1/WELL_CONDITIONED.
WELL_CONDITIONED = 0.01


def test_theta3_double_star_root_order_is_the_printed_one(robot, rng):
    # (1) is the "+" root of the printed 2·arctg((−l3 ± √D)/(λ4 + l2S2 − l1)) − θ'2
    R = math.hypot(robot.lambda4, robot.l3)
    theta2 = rng.uniform(-math.pi, math.pi, 4000)
    K = robot.l2 * np.sin(theta2) - robot.l1
    D = robot.l3 ** 2 + robot.lambda4 ** 2 - K ** 2
    sq = np.sqrt(np.maximum(D, 0))
    nums = np.stack([-robot.l3 + sq, -robot.l3 - sq], -1)
    den = robot.lambda4 + K
    ok = (D > 0) & (np.abs(den) >= WELL_CONDITIONED * R) & np.all(np.abs(nums) >= WELL_CONDITIONED * R, -1)
    printed = 2 * np.arctan(nums[ok] / den[ok, None]) - theta2[ok, None]
    ours = ri.singular_theta3_double_star(robot, theta2[ok])
    diff = np.abs(np.angle(np.exp(1j * (ours - printed))))
    assert ok.sum() > 100
    assert diff.max() <= root_atol_rad() / WELL_CONDITIONED, worst(diff)


def test_no_real_double_star_root_is_nan_not_clamped():
    robot = ri.Robot(l1=0.0, l2=2000.0, l3=10.0, lambda1=0.0, lambda4=100.0, lambda6=10.0)
    theta2 = math.pi / 2                                  # |l2S2 − l1| = 2000 > √(l3² + λ4²)
    assert ri.theta3_double_star_discriminant(robot, theta2) < 0
    assert np.all(np.isnan(ri.singular_theta3_double_star(robot, theta2)))


def test_singular_configurations_have_rank_5_and_nearby_rank_6(robot, rng):
    q = random_q(rng, robot, 200)
    wrist = q.copy()
    wrist[:, 4] = 0.0
    elbow = q.copy()
    elbow[:, 2] = ri.singular_theta3_star(robot)
    shoulder = q.copy()
    shoulder[:, 2] = ri.singular_theta3_double_star(robot, q[:, 1])[:, 0]
    shoulder = shoulder[~np.isnan(shoulder[:, 2])]
    for name, joint, qs in (("wrist", 4, wrist), ("elbow", 2, elbow), ("shoulder", 2, shoulder)):
        assert np.all(ri.jacobian_rank(robot, qs) == 5), name
        for s in (1, -1):
            moved = qs.copy()
            moved[:, joint] += s * DELTA
            assert np.all(ri.jacobian_rank(robot, moved) == 6), name
    assert np.all(ri.jacobian_rank(robot, q) == 6)


def test_det_changes_sign_across_each_manifold(robot, rng):
    q = random_q(rng, robot, 200)
    for joint, value in ((4, np.zeros(200)), (2, np.full(200, ri.singular_theta3_star(robot))),
                         (2, ri.singular_theta3_double_star(robot, q[:, 1])[:, 0])):
        keep = ~np.isnan(value)
        lo, hi = q[keep].copy(), q[keep].copy()
        lo[:, joint], hi[:, joint] = value[keep] - DELTA, value[keep] + DELTA
        assert np.all(np.sign(ri.jacobian_det(robot, lo)) == -np.sign(ri.jacobian_det(robot, hi)))


def test_vanishing_factors_name_the_factor():
    q = np.zeros((3, 6))
    q[1, 2] = ri.singular_theta3_star(ri.IRB1400)
    q[2, 1] = math.radians(45)
    q[2, 2] = ri.singular_theta3_double_star(ri.IRB1400, q[2, 1])[0]
    q[1:, 4] = 0.5
    tol = root_atol_rad() + factor_atol_mm(ri.IRB1400) / math.hypot(720, 120)
    assert ri.vanishing_factors(ri.IRB1400, q, tol).tolist() == [
        [True, False, False], [False, True, False], [False, False, True]]
    with pytest.raises(ValueError, match="tol must be"):
        ri.vanishing_factors(ri.IRB1400, q, -1.0)


def test_irb1400_reachability():
    reach = ri.locus_reachability(ri.IRB1400)
    assert reach["wrist"]["reachable"]
    assert not reach["elbow"]["reachable"]
    assert reach["shoulder"]["reachable"] and reach["shoulder"]["root_reachable"].tolist() == [True, False]


def test_reachability_sees_a_reachable_elbow():
    robot = ri.Robot(l1=150, l2=600, l3=720, lambda1=475, lambda4=120, lambda6=85,
                     limits=((-3, 3),) * 6)                    # Θ'3* = atan(120/720) ≈ 9.5°
    assert ri.locus_reachability(robot)["elbow"]["reachable"]


def test_degenerate_forearm_is_rejected():
    robot = ri.Robot(l1=150, l2=600, l3=0, lambda1=475, lambda4=0, lambda6=85)
    with pytest.raises(ValueError, match="lambda4 = l3 = 0"):
        ri.singular_theta3_star(robot)


# -- Section 4 at the precision printed ------------------------------------------------------

def test_minimal_increment():
    _close_to_printed("delta_min", DELTA)
    assert DELTA == 2 * math.pi / (4096 * 100)


@pytest.mark.parametrize("counts, ratio, exc", [(0, 100, ValueError), (4096, -1, ValueError),
                                                (4096, float("inf"), ValueError), ("4096", 100, TypeError)])
def test_minimal_increment_rejects_bad_input(counts, ratio, exc):
    with pytest.raises(exc, match="encoder_counts|gear_ratio"):
        ri.minimal_increment(counts, ratio)


def test_section4_wrist_example():
    q = np.zeros(6)
    assert ri.jacobian_det(ri.IRB1400, q) == 0.0
    assert ri.jacobian_rank(ri.IRB1400, q) == 5
    for s, key in ((1, "det_theta5_plus"), (-1, "det_theta5_minus")):
        q5 = q.copy()
        q5[4] = s * DELTA
        _close_to_printed(key, ri.jacobian_det(ri.IRB1400, q5))
        assert ri.jacobian_rank(ri.IRB1400, q5) == 6


def test_section4_theta3_star():
    _close_to_printed("theta3_star", math.degrees(ri.singular_theta3_star(ri.IRB1400)))
    lo, hi = ri.IRB1400.limits_array[2]
    assert not any(lo <= t <= hi for t in ri.theta3_star_roots(ri.IRB1400))


def test_section4_shoulder_example():
    theta2 = math.radians(FIG6_THETA_DEG["theta2"])
    roots = ri.singular_theta3_double_star(ri.IRB1400, theta2)
    _close_to_printed("theta3_dstar_1", math.degrees(roots[0]))
    _close_to_printed("theta3_dstar_2", math.degrees(roots[1]))
    lo, hi = ri.IRB1400.limits_array[2]
    assert lo <= roots[0] <= hi and not lo <= roots[1] <= hi
    q = np.array([0.0, theta2, roots[0], 0.0, math.radians(FIG6_THETA_DEG["theta5"]), 0.0])
    f = ri.singular_factors(ri.IRB1400, q)
    assert abs(ri.jacobian_det(ri.IRB1400, q)) <= abs(600 * f[WRIST] * f[ELBOW]) * _root_atol(ri.IRB1400)
    J = ri.jacobian(ri.IRB1400, q)
    assert abs(np.linalg.det(J)) <= _det_bound(ri.IRB1400, q, J)
    assert SECTION4["det_theta3_dstar"].value <= _det_bound(ri.IRB1400, q, J)   # the printed 2.2918e-8 is rounding too
    assert ri.jacobian_rank(ri.IRB1400, q) == 5
    for s, key in ((1, "det_theta3_plus"), (-1, "det_theta3_minus")):
        q3 = q.copy()
        q3[2] += s * DELTA
        _close_to_printed(key, ri.jacobian_det(ri.IRB1400, q3))
        assert ri.jacobian_rank(ri.IRB1400, q3) == 6


# -- validation ---------------------------------------------------------------------


ROBOT_FUNCTIONS = [
    (ri.singular_factors, (np.zeros(6),)), (ri.jacobian_det, (np.zeros(6),)),
    (ri.jacobian_det_printed, (np.zeros(6),)), (ri.singular_distances, (np.zeros(6),)),
    (ri.vanishing_factors, (np.zeros(6), 1e-3)), (ri.elbow_distance, (0.3,)), (ri.theta3_star_dd, ()),
    (ri.singular_theta3_star, ()), (ri.theta3_star_roots, ()), (ri.theta3_double_star_discriminant, (0.3,)),
    (ri.singular_theta3_double_star, (0.3,)), (ri.locus_reachability, ()),
    (ri.dimensionless_jacobian, (np.eye(6),)), (ri.jacobian_rank, (np.zeros(6),)),
]


@pytest.mark.parametrize("fn, args", ROBOT_FUNCTIONS, ids=[f.__name__ for f, _ in ROBOT_FUNCTIONS])
@pytest.mark.parametrize("robot_arg", [None, {"l1": 150}], ids=["None", "dict"])
def test_a_non_robot_is_a_type_error_naming_the_function_called(fn, args, robot_arg):
    with pytest.raises(TypeError, match=f"^{fn.__name__}.*robot must be a Robot"):
        fn(robot_arg, *args)


def test_vanishing_factors_takes_numpy_scalars_and_refuses_bool_and_text():
    q = np.zeros((2, 6))
    q[1, 4] = 5e-4
    expected = ri.vanishing_factors(ri.IRB1400, q, 1e-3)
    assert np.array_equal(ri.vanishing_factors(ri.IRB1400, q, np.float32(1e-3)), expected)
    assert np.array_equal(ri.vanishing_factors(ri.IRB1400, q, np.int64(0)), ri.vanishing_factors(ri.IRB1400, q, 0))
    for tol, exc in ((True, TypeError), ("0.1", TypeError), (None, TypeError), (np.array([0.1]), TypeError),
                     (float("nan"), ValueError), (-1e-9, ValueError), (float("inf"), ValueError)):
        with pytest.raises(exc, match="tol must be"):
            ri.vanishing_factors(ri.IRB1400, q, tol)


@pytest.mark.parametrize("rtol, exc", [(-1.0, ValueError), (0.0, ValueError), (1.0, ValueError), (2, ValueError),
                                       (float("nan"), ValueError), (float("inf"), ValueError),
                                       ("1e-12", TypeError), (True, TypeError), (None, TypeError)])
def test_jacobian_rank_refuses_a_meaningless_rtol(rtol, exc):
    with pytest.raises(exc, match="rtol must be"):
        ri.jacobian_rank(ri.IRB1400, np.zeros(6), rtol)


def test_jacobian_rank_rtol_is_a_fraction_of_sigma_max():
    q = np.zeros(6)                                           # on the wrist locus: rank 5
    assert ri.jacobian_rank(ri.IRB1400, q, np.float32(1e-6)) == 5
    assert ri.jacobian_rank(ri.IRB1400, q, 0.999) == 1


@pytest.mark.parametrize("fn, bad, exc, text", [
    (ri.theta3_double_star_discriminant, np.nan, ValueError, "theta2 must be finite"),
    (ri.theta3_double_star_discriminant, "0.3", TypeError, "theta2 must be a real array"),
    (ri.singular_theta3_double_star, [0.1, np.inf], ValueError, "theta2 must be finite [rad], got inf at index (1,)"),
    (ri.singular_theta3_double_star, [True], TypeError, "theta2 must be a real array"),
    (ri.elbow_distance, np.nan, ValueError, "theta3 must be finite"),
    (ri.elbow_distance, "x", TypeError, "theta3 must be a real array"),
    (ri.dimensionless_jacobian, np.full((6, 6), np.nan), ValueError, "J must be finite"),
    (ri.dimensionless_jacobian, [["a"] * 6] * 6, TypeError, "J must be a real array"),
    (ri.dimensionless_jacobian, np.eye(5), ValueError, "J must have shape (..., 6, 6)"),
    (ri.dimensionless_jacobian, np.ones(6), ValueError, "J must have shape (..., 6, 6)"),
])
def test_angle_and_jacobian_arguments_are_checked(fn, bad, exc, text):
    with pytest.raises(exc, match=re.escape(text)):
        fn(ri.IRB1400, bad)


@pytest.mark.parametrize("counts, ratio, exc, text", [
    (4096.0, 100, TypeError, "encoder_counts must be an int"), (True, 100, TypeError, "encoder_counts must be an int"),
    (4096, True, TypeError, "gear_ratio must be a real number"), (4096, float("nan"), ValueError, "gear_ratio must be finite"),
    (4096, 0, ValueError, "gear_ratio must be > 0"), (1, 0.5, ValueError, "encoder_counts · gear_ratio must be ≥ 1"),
    (4096, 1e-300, ValueError, "encoder_counts · gear_ratio must be ≥ 1"),
])
def test_minimal_increment_is_at_most_one_turn(counts, ratio, exc, text):
    with pytest.raises(exc, match=re.escape(text)):
        ri.minimal_increment(counts, ratio)
    assert ri.minimal_increment(np.int64(1), 1.0) == 2 * math.pi


# -- locus_reachability is exact (a grid of n_grid θ'2 values could miss a locus) -------

def test_reachability_finds_a_shoulder_locus_that_only_touches_the_limits():
    # Θ'3(2)**(θ'2) of IRB-1400 has a maximum where its θ'2-derivative vanishes, S2 = (l1² + l2² − R²)/(2 l1 l2);
    # with the θ'3 range starting just below that maximum the locus is inside the limits on a θ'2
    # interval ~1e-6 rad wide: a grid of 20001 θ'2 values (step 1.2e-4 rad) misses it
    r = ri.IRB1400
    R = math.hypot(r.lambda4, r.l3)
    theta2 = math.asin((r.l1 ** 2 + r.l2 ** 2 - R ** 2) / (2 * r.l1 * r.l2))
    top = float(ri.singular_theta3_double_star(r, theta2)[1])
    lim = r.limits_array.copy()
    lim[2] = (top - 1e-12, top + 0.3)
    robot = dataclasses.replace(r, limits=tuple(map(tuple, lim)))
    q = np.array([0.0, theta2, top, 0.0, 0.5, 0.0])            # the witness: inside the limits, on the locus
    assert ri.within_limits(robot, q) and abs(ri.singular_factors(robot, q)[SHOULDER]) <= _root_atol(robot)
    reach = ri.locus_reachability(robot)["shoulder"]
    assert reach["reachable"] and reach["root_reachable"].tolist() == [False, True]
    lo, hi = reach["theta2_range"]
    assert lo <= theta2 <= hi and hi - lo < 1e-4


def test_reachability_sees_loci_beyond_one_turn():
    lim = np.array(ri.IRB1400.limits)
    lim[4] = (5.0, 7.0)                                        # contains θ'5 = 2π
    lim[2] = (10.8, 10.9)                                      # contains the other Θ'3* + 4π ≈ 10.83
    robot = dataclasses.replace(ri.IRB1400, limits=tuple(map(tuple, lim)))
    reach = ri.locus_reachability(robot)
    assert reach["wrist"]["reachable"] and reach["wrist"]["theta5"].tolist() == [2 * math.pi]
    assert reach["elbow"]["reachable"] and reach["elbow"]["within"].tolist() == [False, True]
    assert lim[2, 0] <= ri.theta3_star_roots(robot)[1] + 4 * math.pi <= lim[2, 1]


#: θ'2 grid of the witness below; the exact hull's ends may lie up to one step beyond the grid's.
WITNESS_GRID = 100_001


def test_reachability_agrees_with_a_dense_grid_for_random_robots(rng):
    for _ in range(40):
        L = rng.uniform(-1000, 1000, 6)
        lim = np.sort(rng.uniform(-2 * math.pi, 2 * math.pi, (6, 2)), axis=1)
        robot = ri.Robot(l1=L[0], l2=L[1], l3=L[2], lambda1=L[3], lambda4=L[4], lambda6=L[5], limits=tuple(map(tuple, lim)))
        theta2 = np.linspace(lim[1, 0], lim[1, 1], WITNESS_GRID)
        q = np.zeros((WITNESS_GRID, 2, 6))
        q[..., 1] = theta2[:, None]
        q[..., 2] = ri.singular_theta3_double_star(robot, theta2)
        wrapped = np.where(np.isnan(q[..., 2]), np.inf, q[..., 2])
        inside = np.zeros(wrapped.shape, bool)
        for k in range(-3, 4):                                  # the θ'3 limits lie within ±2π + π
            inside |= (wrapped + 2 * math.pi * k >= lim[2, 0]) & (wrapped + 2 * math.pi * k <= lim[2, 1])
        exact = ri.locus_reachability(robot)["shoulder"]
        assert exact["reachable"] or not inside.any()
        step = theta2[1] - theta2[0]
        if inside.any():
            assert exact["root_reachable"].tolist() == inside.any(axis=0).tolist()
            lo, hi = exact["theta2_range"]
            assert lo - step <= theta2[inside.any(-1)].min() <= lo + step
            assert hi - step <= theta2[inside.any(-1)].max() <= hi + step


# -- (4.1) and (4.2) against mpmath at 40 digits and brute-force sign changes, on every signed variant ------

#: Signed variants: every branch of the elbow zero Z = atan2(λ₄, l₃) and of the Θ'₃** formula.
ARMS = {
    "irb1400": ri.IRB1400,
    "l3_negative": ri.Robot(l1=260.0, l2=680.0, l3=-35.0, lambda1=675.0, lambda4=670.0, lambda6=158.0),
    "l3_zero": ri.Robot(l1=150.0, l2=825.0, l3=0.0, lambda1=550.0, lambda4=625.0, lambda6=110.0),
    "lambda4_negative": ri.Robot(l1=100.0, l2=700.0, l3=130.0, lambda1=500.0, lambda4=-650.0, lambda6=80.0),
    "both_negative": ri.Robot(l1=100.0, l2=700.0, l3=-130.0, lambda1=500.0, lambda4=-650.0, lambda6=80.0),
    "l3_zero_lambda4_negative": ri.Robot(l1=100.0, l2=700.0, l3=0.0, lambda1=500.0, lambda4=-650.0, lambda6=80.0),
    "lambda4_zero": ri.Robot(l1=100.0, l2=700.0, l3=130.0, lambda1=500.0, lambda4=0.0, lambda6=80.0),
    "lambda4_zero_l3_negative": ri.Robot(l1=100.0, l2=700.0, l3=-130.0, lambda1=500.0, lambda4=0.0, lambda6=80.0),
}


DPS = 40


def _mp_zero(robot: ri.Robot) -> mpmath.mpf:
    """Z = atan2(λ₄, l₃) to 40 digits."""
    return mpmath.atan2(mpmath.mpf(robot.lambda4), mpmath.mpf(robot.l3))


def _mp_det(robot: ri.Robot, t) -> float:
    t = [mpmath.mpf(float(x)) for x in t]
    s2, s3, c3, s5 = mpmath.sin(t[1]), mpmath.sin(t[2]), mpmath.cos(t[2]), mpmath.sin(t[4])
    s23, c23 = mpmath.sin(t[1] + t[2]), mpmath.cos(t[1] + t[2])
    return float(-robot.l2 * s5 * (robot.lambda4 * c3 - robot.l3 * s3)
                 * (-robot.l2 * s2 - robot.l3 * s23 + robot.lambda4 * c23 + robot.l1))


@pytest.mark.parametrize("name", list(ARMS))
def test_theta3_star_is_the_printed_branch_to_double_double_precision(name):
    robot = ARMS[name]
    with mpmath.workdps(DPS):
        z = _mp_zero(robot)
        star = z - mpmath.pi if z > mpmath.pi / 2 else (z + mpmath.pi if z <= -mpmath.pi / 2 else z)
        hi, lo = ri.theta3_star_dd(robot)
        assert abs(mpmath.mpf(hi) + mpmath.mpf(lo) - star) <= mpmath.mpf(2) ** -104
        assert hi == float(star) and abs(lo) <= EPS * abs(hi)
    assert ri.singular_theta3_star(robot) == hi
    assert -math.pi / 2 < hi <= math.pi / 2
    roots = ri.theta3_star_roots(robot)
    assert roots[0] == hi and abs(roots[1] - (hi - math.pi if hi > 0 else hi + math.pi)) == 0
    assert -math.pi < roots[1] <= math.pi


def _elbow_distance_error(robot: ri.Robot, k: int) -> np.ndarray:
    """Relative error of `elbow_distance` at distances 10⁻¹⁵ … 0.5 on both sides of the zero Z + kπ."""
    with mpmath.workdps(DPS):
        z = _mp_zero(robot)
        zero = float(z + k * mpmath.pi)
        theta = [zero + s * d for s in (1, -1) for d in (1e-15, 1e-9, 1e-3, 0.5)]
        got = ri.elbow_distance(robot, np.array(theta))
        exact = np.array([float(-mpmath.sin(mpmath.mpf(t) - z)) for t in theta])
    assert got.shape == (len(theta),)
    return np.abs(got - exact) / np.abs(exact)


@pytest.mark.parametrize("name", list(ARMS))
def test_elbow_distance_is_accurate_at_every_distance_from_its_zero(name):
    """(λ₄C₃ − l₃S₃)/R = −sin(θ'₃ − Z) to a few u relative beside Z = atan2(λ₄, l₃), and far from it."""
    robot = ARMS[name]
    assert _elbow_distance_error(robot, 0).max() <= 4 * EPS
    with mpmath.workdps(DPS):
        far = np.array([0.0, 2.0, -2.9])
        exact = np.array([float(-mpmath.sin(mpmath.mpf(t) - _mp_zero(robot))) for t in far])
    # far from Z, θ'₃ − Z itself is rounded: a few u of π absolute
    assert np.all(np.abs(ri.elbow_distance(robot, far) - exact) <= 4 * EPS * math.pi)


@pytest.mark.parametrize("name", list(ARMS))
@pytest.mark.parametrize("k", [-11, -2, -1, 1, 2, 11])
def test_elbow_distance_is_accurate_beside_every_other_zero(name, k):
    """Beside Z + kπ (Θ'₃* ∓ π for the printed branch, the zeros a turn away, and at ±11π, past 32 rad,
    where fl(π)'s low part k·π_b no longer adds exactly) as beside Z itself."""
    assert _elbow_distance_error(ARMS[name], k).max() <= 4 * EPS


def _star_is_z(robot: ri.Robot) -> bool:
    """Θ'₃* (the printed branch) is Z = atan2(λ₄, l₃) itself, not Z ∓ π."""
    return -math.pi / 2 < math.atan2(robot.lambda4, robot.l3) <= math.pi / 2


def _det_near_loci(robot: ri.Robot, rng) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, jacobian_det, (4.1) exactly) at 40 configurations, 10 beside Θ'₃*, 5 beside θ'₅ = 0."""
    q = rng.uniform(-math.pi, math.pi, size=(40, 6))
    q[:10, 2] = ri.theta3_star_roots(robot)[0] + np.logspace(-14, -2, 10)
    q[10:15, 4] = np.logspace(-14, -6, 5)
    with mpmath.workdps(DPS):
        exact = np.array([_mp_det(robot, t) for t in q])
    return q, ri.jacobian_det(robot, q), exact


@pytest.mark.parametrize("name", list(ARMS))
def test_jacobian_det_matches_4_1_evaluated_exactly(name, rng):
    robot = ARMS[name]
    q, det, exact = _det_near_loci(robot, rng)
    bound = jacobian_det_atol(robot, ri.singular_factors(robot, q))
    assert np.all(np.abs(det - exact) <= bound), (np.abs(det - exact) / bound).max()
    printed = ri.jacobian_det_printed(robot, q)
    assert np.all(np.abs(printed - exact) <= bound)
    f = ri.singular_factors(robot, q)
    assert np.array_equal(printed, -robot.l2 * f[:, 0] * f[:, 1] * f[:, 2])


@pytest.mark.parametrize("name", [n for n, r in ARMS.items() if _star_is_z(r)])
def test_jacobian_det_is_accurate_to_a_few_u_beside_theta3_star(name, rng):
    """Where the printed λ₄C₃ − l₃S₃ cancels, the distance form keeps a few u relative."""
    q, det, exact = _det_near_loci(ARMS[name], rng)
    assert np.all(np.abs(det[:10] - exact[:10]) <= 16 * EPS * np.abs(exact[:10]))


@pytest.mark.parametrize("name", [n for n, r in ARMS.items() if not _star_is_z(r) and r.lambda4 != 0])
def test_jacobian_det_is_accurate_beside_theta3_star_when_it_is_z_minus_pi(name, rng):
    q, det, exact = _det_near_loci(ARMS[name], rng)
    assert np.all(np.abs(det[:10] - exact[:10]) <= 16 * EPS * np.abs(exact[:10]))


def test_singular_factors_are_the_three_printed_factors(rng):
    r = ri.IRB1400
    q = rng.uniform(-3, 3, size=(30, 6))
    f = ri.singular_factors(r, q)
    S2, S3, C3, S5 = np.sin(q[:, 1]), np.sin(q[:, 2]), np.cos(q[:, 2]), np.sin(q[:, 4])
    S23, C23 = np.sin(q[:, 1] + q[:, 2]), np.cos(q[:, 1] + q[:, 2])
    tol = factor_atol_mm(r)
    assert f.shape == (30, 3)
    assert np.all(np.abs(f[:, 0] - S5) <= EPS)
    assert np.all(np.abs(f[:, 1] - (r.lambda4 * C3 - r.l3 * S3)) <= tol)
    assert np.all(np.abs(f[:, 2] - (-r.l2 * S2 - r.l3 * S23 + r.lambda4 * C23 + r.l1)) <= tol)
    d = ri.singular_distances(r, q)
    R = math.hypot(r.lambda4, r.l3)
    assert np.array_equal(d[:, 0], f[:, 0]) and np.array_equal(d[:, 2], f[:, 2] / R)
    assert np.array_equal(d[:, 1], ri.elbow_distance(r, q[:, 2]))


def test_a_robot_with_the_wrist_centre_on_joint_3_axis_is_rejected_or_has_det_zero():
    r = ri.Robot(l1=100.0, l2=500.0, l3=0.0, lambda1=400.0, lambda4=0.0, lambda6=80.0, name="flat")
    q = np.full((3, 6), 0.4)
    assert np.array_equal(ri.jacobian_det(r, q), np.zeros(3))
    for f in (lambda: ri.singular_theta3_double_star(r, 0.3), lambda: ri.theta3_star_dd(r),
              lambda: ri.singular_distances(r, q)):
        with pytest.raises(ValueError, match=r"flat: lambda4 = l3 = 0, the wrist centre lies on joint 3's axis"):
            f()


def test_double_star_input_validation_and_discriminant():
    r = ri.IRB1400
    with pytest.raises(TypeError, match="^theta2 must be (a )?real"):
        ri.singular_theta3_double_star(r, "0.3")
    with pytest.raises(ValueError, match="^theta2 must be finite"):
        ri.singular_theta3_double_star(r, [0.1, math.inf])
    theta2 = np.array([0.2, -1.0, 2.5])
    K = r.l2 * np.sin(theta2) - r.l1
    assert np.array_equal(ri.theta3_double_star_discriminant(r, theta2), r.l3 ** 2 + r.lambda4 ** 2 - K ** 2)
    assert ri.singular_theta3_double_star(r, theta2).shape == (3, 2)
    assert ri.singular_theta3_double_star(r, 0.2).shape == (2,)


@pytest.mark.parametrize("name", list(ARMS))
def test_double_star_roots_are_the_printed_pair(name, rng):
    """Both roots zero the shoulder factor, lie in (−π, π], are distinct where D > 0, and (1) is the
    '+' root of the printed 2·arctg((−l₃ ± √D)/(λ₄ + l₂S₂ − l₁)) − θ'₂ (compared as tangents)."""
    robot = ARMS[name]
    theta2 = rng.uniform(-math.pi, math.pi, 400)
    D = ri.theta3_double_star_discriminant(robot, theta2)
    roots = ri.singular_theta3_double_star(robot, theta2)
    ok = D > 1e-6 * (robot.l3 ** 2 + robot.lambda4 ** 2)
    assert ok.sum() > 20 and np.all(np.isnan(roots[D < 0]))
    r = roots[ok]
    assert np.all((r > -math.pi) & (r <= math.pi))
    K = robot.l2 * np.sin(theta2[ok]) - robot.l1
    for k, sign in ((0, 1.0), (1, -1.0)):
        half = (r[:, k] + theta2[ok]) / 2
        num, den = -robot.l3 + sign * np.sqrt(D[ok]), robot.lambda4 + K
        # tan(half) = num/den  ⇔  sin(half)·den − cos(half)·num = 0
        resid = np.abs(np.sin(half) * den - np.cos(half) * num) / np.hypot(num, den)
        assert resid.max() <= 1e-12, (k, resid.max())


#: ARMS and two more: 0 < l₃ ≤ 1 mm (the l₃ > 0 branch of the formula), and an arm whose discriminant
#: is exactly 0 at θ'₂ = π/2 (l₃² + λ₄² = 25 = (l₂ − l₁)², sin(π/2) = 1 in floats): one double root.
ONE_THETA2_ARMS = ARMS | {
    "l3_short": ri.Robot(l1=150.0, l2=825.0, l3=0.5, lambda1=550.0, lambda4=625.0, lambda6=110.0),
    "tangent_at_pi_2": ri.Robot(l1=595.0, l2=600.0, l3=3.0, lambda1=500.0, lambda4=4.0, lambda6=80.0),
}


@pytest.mark.parametrize("name", list(ONE_THETA2_ARMS))
def test_one_theta2_gives_the_bits_of_a_batch(name, rng):
    """One θ'₂ (each guard test of Section 5) is computed on scalars, a batch on arrays: the same
    bits, NaN where no real root exists (without a warning, as the batch), on every branch."""
    robot = ONE_THETA2_ARMS[name]
    theta2 = np.concatenate([rng.uniform(-4.0, 4.0, 300), [0.0, -0.0, math.pi / 2, -math.pi / 2]])
    batch = ri.singular_theta3_double_star(robot, theta2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for t2, roots in zip(theta2, batch):
            one = ri.singular_theta3_double_star(robot, t2)
            assert one.shape == (2,) and np.array_equal(one, roots, equal_nan=True), (t2, one, roots)
            assert np.array_equal(one[~np.isnan(one)].view(np.uint64), roots[~np.isnan(roots)].view(np.uint64))
    assert np.isnan(batch).any() and not np.isnan(batch).all()     # both cases met
    if name == "tangent_at_pi_2":
        assert ri.theta3_double_star_discriminant(robot, math.pi / 2) == 0.0 and not np.isnan(batch[-2]).any()


def test_double_star_roots_of_a_short_l3_where_the_printed_denominator_vanishes():
    """0 < l₃ ≤ 1 mm at the θ'₂ where λ₄ + l₂S₂ − l₁ = 0: the printed (−l₃ + √D)/(λ₄ + K) is then 0/0
    up to rounding (√D → l₃), so the "+" root must come from the equal (K − λ₄)/(−l₃ − √D) for every
    l₃ > 0; both roots zero the shoulder factor within its rounding (the root's rounding times its
    slope R, plus the factor's own)."""
    base = ri.IRB1400
    robot = ri.Robot(l1=base.l1, l2=base.l2, l3=0.5, lambda1=base.lambda1, lambda4=base.lambda4,
                     lambda6=base.lambda6)
    atol = factor_atol_mm(robot) + root_atol_rad() * math.hypot(robot.lambda4, robot.l3)
    t2 = math.asin((robot.l1 - robot.lambda4) / robot.l2)           # K = l2·S2 − l1 = −λ4
    theta2 = np.concatenate([t2 + np.array([-1e-9, -1e-11, 0.0, 1e-11, 1e-9, 1e-7]),
                             math.pi - t2 + np.array([-1e-9, 0.0, 1e-9])])
    D = ri.theta3_double_star_discriminant(robot, theta2)
    assert np.all(D > 0) and np.all(np.abs(np.sqrt(D) - robot.l3) <= 0.1 * robot.l3)   # √D ≈ l3 there
    roots = ri.singular_theta3_double_star(robot, theta2)
    q = np.zeros(roots.shape + (6,))
    q[..., 1], q[..., 2] = theta2[:, None], roots
    f = np.abs(ri.singular_factors(robot, q)[..., sg.SHOULDER])
    assert f.max() <= atol, (f.max() / atol, atol)


def test_locus_reachability_reports_the_angles_concerned():
    r = ri.IRB1400
    reach = ri.locus_reachability(r)
    assert reach["wrist"]["reachable"] and reach["wrist"]["theta5"].tolist() == [0.0]
    assert np.array_equal(reach["elbow"]["theta3_star"], ri.theta3_star_roots(r))
    assert reach["elbow"]["within"].tolist() == [False, False] and not reach["elbow"]["reachable"]
    wide = ri.Robot(l1=r.l1, l2=r.l2, l3=r.l3, lambda1=r.lambda1, lambda4=r.lambda4, lambda6=r.lambda6)
    w = ri.locus_reachability(wide)                # ±π everywhere: every locus, both zeros, every θ'2
    assert sorted(w["wrist"]["theta5"].tolist()) == [-math.pi, 0.0, math.pi]
    assert w["elbow"]["within"].tolist() == [True, True] and w["elbow"]["reachable"]
    assert w["shoulder"]["root_reachable"].tolist() == [True, True] and w["shoulder"]["reachable"]
    assert w["shoulder"]["theta2_range"] == (-math.pi, math.pi)


def _brute_force_shoulder(robot: ri.Robot, theta2: np.ndarray) -> np.ndarray:
    """(n, ) bool: the shoulder factor changes sign (or vanishes) for some θ'₃ within the limits."""
    lo, hi = robot.limits_array[2]
    theta3 = np.linspace(lo, hi, 2001)
    q = np.zeros((len(theta2), len(theta3), 6))
    q[..., 1], q[..., 2] = theta2[:, None], theta3[None, :]
    f = ri.singular_factors(robot, q)[..., 2]
    return (f.min(axis=1) <= 0) & (f.max(axis=1) >= 0)


@pytest.mark.parametrize("limits3", [(-1.2, 1.1), (-0.2, 0.25), (2.0, 2.6), (-3.0, -2.4)])
def test_shoulder_reachability_equals_brute_force(limits3):
    r = ri.IRB1400
    lim = list(r.limits)
    lim[1], lim[2] = (-1.5, 1.5), limits3
    robot = ri.Robot(l1=r.l1, l2=r.l2, l3=r.l3, lambda1=r.lambda1, lambda4=r.lambda4, lambda6=r.lambda6,
                     limits=tuple(lim))
    reach = ri.locus_reachability(robot)["shoulder"]
    theta2 = np.linspace(-1.5, 1.5, 301)
    brute = _brute_force_shoulder(robot, theta2)
    assert reach["reachable"] == bool(brute.any())
    if brute.any():
        lo, hi = reach["theta2_range"]
        step = theta2[1] - theta2[0]
        assert abs(lo - theta2[brute].min()) <= step and abs(hi - theta2[brute].max()) <= step
    else:
        assert reach["theta2_range"] is None and not reach["root_reachable"].any()


def test_shifts_within_includes_the_bounds_and_the_2pi_shifts():
    a = np.array([0.5, -3.0, 3.0, 2.0])
    assert sg._shifts_within(a, 0.5, 0.5).tolist() == [True, False, False, False]
    assert sg._shifts_within(a, 3.0, 3.3).tolist() == [False, True, True, False]        # −3 + 2π = 3.28
    assert sg._shifts_within(a, -4.3, -4.2).tolist() == [False, False, False, True]     # 2 − 2π = −4.28


def test_wrap_is_into_minus_pi_pi():
    x = np.array([math.pi, -math.pi, 3 * math.pi / 2, -3 * math.pi / 2, 0.0, 7.0])
    w = sg._wrap(x)
    assert np.all((w > -math.pi) & (w <= math.pi))
    assert np.allclose(np.exp(1j * w), np.exp(1j * x), rtol=0, atol=8 * EPS)
    assert w[0] == math.pi and w[1] == math.pi


def test_vanishing_factors_boundaries_and_validation():
    r = ri.IRB1400
    q = np.zeros((2, 6))
    q[0, 4] = 1e-3
    q[1, 4] = 2e-3
    v = ri.vanishing_factors(r, q, math.sin(1e-3))
    assert v[:, 0].tolist() == [True, False]
    assert ri.vanishing_factors(r, q, 0).shape == (2, 3)
    for bad in (-1e-9, math.nan, math.inf, "0.1"):
        with pytest.raises((ValueError, TypeError), match=r"^tol must be .*\[rad\]"):
            ri.vanishing_factors(r, q, bad)


def test_minimal_increment_and_its_validation():
    assert ri.minimal_increment() == 2 * math.pi / (4096 * 100)
    assert ri.minimal_increment(1000, 50) == 2 * math.pi / 50000
    for kw, exc, msg in ((dict(encoder_counts=True), TypeError, "^encoder_counts must be .*, got bool"),
                         (dict(gear_ratio="100"), TypeError, "^gear_ratio must be .*, got str"),
                         (dict(encoder_counts=0), ValueError, "^encoder_counts must be .*, got 0$"),
                         (dict(gear_ratio=math.inf), ValueError, "^gear_ratio must be .*, got inf$")):
        with pytest.raises(exc, match=msg):
            ri.minimal_increment(**kw)


def test_dimensionless_jacobian_divides_the_linear_rows_by_the_reach(rng):
    r = ri.IRB1400
    J = ri.jacobian(r, rng.uniform(-1, 1, size=(4, 6)))
    Jd = ri.dimensionless_jacobian(r, J)
    assert np.allclose(Jd[:, :3] * r.reach_mm, J[:, :3], rtol=4 * EPS, atol=0)
    assert np.array_equal(Jd[:, 3:], J[:, 3:])
    with pytest.raises(ValueError, match=r"J must have shape \(\.\.\., 6, 6\), got \(6, 5\)"):
        ri.dimensionless_jacobian(r, np.zeros((6, 5)))


def test_jacobian_rank_counts_singular_values_above_rtol_sigma_max():
    r = ri.IRB1400
    q = np.array([[0.3, 0.2, -0.4, 0.5, 0.0, 0.7], [0.3, 0.2, -0.4, 0.5, 0.4, 0.7]])
    assert ri.jacobian_rank(r, q).tolist() == [5, 6]
    assert ri.jacobian_rank(r, q[1]).shape == ()
    sv = np.linalg.svd(ri.dimensionless_jacobian(r, ri.jacobian(r, q[1])), compute_uv=False)
    just_above = float(sv[-1] / sv[0]) * (1 - 1e-9)
    assert ri.jacobian_rank(r, q[1], rtol=just_above) == 6
    assert ri.jacobian_rank(r, q[1], rtol=float(sv[-1] / sv[0])) == 5       # strictly above: not counted
    assert ri.jacobian_rank(r, q[1], rtol=float(sv[-2] / sv[0]) * (1 + 1e-9)) == 4
    assert RANK_RTOL < just_above


@pytest.fixture(autouse=True)
def _fresh_elbow_zeros():
    """Θ'₃* and Z are cached per robot; start each test without the cache, so that the decimal
    arctangent runs in the test (mutation testing forks after a run that filled it)."""
    clear = getattr(getattr(sg, "elbow_zeros_decimal", None), "cache_clear", None)
    if clear:
        clear()
    yield


def test_theta3_star_between_0_and_1_rad_has_its_other_root_in_range():
    r = ri.Robot(l1=100.0, l2=500.0, l3=600.0, lambda1=400.0, lambda4=346.0, lambda6=80.0)   # Θ'3* ≈ 30°
    star, other = ri.theta3_star_roots(r)
    assert 0 < star < 1 and other == star - math.pi


@pytest.mark.parametrize("fn", [ri.singular_factors, ri.jacobian_det])
def test_the_determinant_refuses_what_is_not_a_robot(fn):
    with pytest.raises(TypeError, match=rf"^(det|{fn.__name__}) \(4\.1\)\W.*\bRobot\b.*got str"):
        fn("irb1400", np.zeros(6))


def test_the_flat_wrist_message_ends_with_the_reason():
    r = ri.Robot(l1=100.0, l2=500.0, l3=0.0, lambda1=400.0, lambda4=0.0, lambda6=80.0, name="flat")
    with pytest.raises(ValueError, match=r"; det ⁶J₆ vanishes identically$"):
        ri.theta3_star_dd(r)


def test_double_star_refuses_text_arrays_and_keeps_roots_next_to_tangency():
    r = ri.IRB1400
    with pytest.raises(TypeError, match="^theta2 must be (a )?real"):
        ri.singular_theta3_double_star(r, np.array(["a"]))
    R = math.hypot(r.l3, r.lambda4)
    # l2 S2 − l1 = −√(R² − 0.25): the discriminant is 0.25 mm², next to where the two roots merge
    theta2 = math.asin((r.l1 - math.sqrt(R * R - 0.25)) / r.l2)
    D = float(ri.theta3_double_star_discriminant(r, theta2))
    assert 0 < D < 1
    roots = ri.singular_theta3_double_star(r, theta2)
    assert np.all(np.isfinite(roots)) and roots[0] != roots[1]


def test_shoulder_unreachable_reports_no_range():
    r = ri.IRB1400
    lim = list(r.limits)
    lim[1], lim[2] = (0.0, 0.01), (2.9, 3.0)
    robot = ri.Robot(l1=r.l1, l2=r.l2, l3=r.l3, lambda1=r.lambda1, lambda4=r.lambda4, lambda6=r.lambda6,
                     limits=tuple(lim))
    assert not _brute_force_shoulder(robot, np.linspace(0.0, 0.01, 11)).any()
    reach = ri.locus_reachability(robot)["shoulder"]
    assert not reach["reachable"] and reach["theta2_range"] is None and reach["root_reachable"].tolist() == [False, False]


def test_one_count_of_a_direct_drive_is_one_turn():
    assert ri.minimal_increment(1, 1.0) == 2 * math.pi


def test_singular_distances_keep_every_batch_dimension(rng):
    q = rng.uniform(-1, 1, size=(2, 3, 6))
    d = ri.singular_distances(ri.IRB1400, q)
    assert d.shape == (2, 3, 3) and np.array_equal(d[1, 2], ri.singular_distances(ri.IRB1400, q[1, 2]))


def test_the_wrist_zeros_of_a_range_below_zero():
    """θ'5 limited to [−4, −0.5] rad: the one zero of S5 inside is −π (k = −1)."""
    lim = list(ri.IRB1400.limits)
    lim[4] = (-4.0, -0.5)
    robot = ri.Robot(**{**{k: getattr(ri.IRB1400, k) for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")},
                        "limits": tuple(lim), "name": "theta5_negative"})
    wrist = ri.locus_reachability(robot)["wrist"]
    assert wrist["reachable"] and np.array_equal(np.asarray(wrist["theta5"]), [-math.pi])


def test_solve_sinusoid_at_unit_amplitude_and_without_one():
    """A cos θ + B sin θ = C with √(A² + B²) = 1 has its two roots; with A = B = 0 none (not a division by 0)."""
    roots = sorted(sg._solve_sinusoid(0.6, 0.8, 0.0, -math.pi, math.pi))
    psi = math.atan2(0.8, 0.6)
    assert roots == pytest.approx(sorted([psi - math.pi / 2, psi + math.pi / 2]), abs=4 * EPS)
    assert sg._solve_sinusoid(0.0, 0.0, 0.0, -math.pi, math.pi) == []
