import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ref_impl as ri
from crosscheck.paper import ENCODER_COUNTS, FIG6_THETA_DEG, GEAR_RATIO, SECTION4
from ref_impl.singularities import SHOULDER, ELBOW, WRIST
from ref_impl.tolerances import (det_rounding_bound, factor_atol_mm, jacobian_atol, jacobian_det_atol,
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
