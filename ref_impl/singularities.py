"""Section 4: the determinant of ⁶J₆ (4.1), the singular configurations (4.2), which of them a
configuration is on and which are reachable within the joint limits, and the minimal increment
Δθ'min of the corrections.
"""
from __future__ import annotations

import functools
import math
from decimal import Decimal, localcontext
from typing import Any

import numpy as np

from .jacobian import jacobian
from ._validate import as_real_array, finite_scalar, integer
from .robot import Robot, as_joint_array, require_robot
from .tolerances import RANK_RTOL

#: Index of each factor of (4.1) in the arrays returned below.
WRIST, ELBOW, SHOULDER = 0, 1, 2
#: Names of the factors of (4.1), in that order.
FACTOR_NAMES = ("S5", "lambda4*C3 - l3*S3", "-l2*S2 - l3*S23 + lambda4*C23 + l1")


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angle [rad] → (−π, π]."""
    return np.pi - np.mod(np.pi - angle, 2 * np.pi)


def singular_factors(robot: Robot, q: Any) -> np.ndarray:
    """The three θ-dependent factors of (4.1): [S₅, λ₄C₃ − l₃S₃ (mm), −l₂S₂ − l₃S₂₃ + λ₄C₂₃ + l₁ (mm)].

    q : (..., 6) θ' [rad].  Returns (..., 3).  det ⁶J₆ = −l₂ · product of the three.
    """
    require_robot(robot, "singular_factors (4.1)")
    q = as_joint_array(q)
    S2, S3, C3, S5 = np.sin(q[..., 1]), np.sin(q[..., 2]), np.cos(q[..., 2]), np.sin(q[..., 4])
    S23, C23 = np.sin(q[..., 1] + q[..., 2]), np.cos(q[..., 1] + q[..., 2])
    return np.stack([S5,
                     robot.lambda4 * C3 - robot.l3 * S3,
                     -robot.l2 * S2 - robot.l3 * S23 + robot.lambda4 * C23 + robot.l1], axis=-1)


def jacobian_det_printed(robot: Robot, q: Any) -> np.ndarray:
    """det ⁶J₆, Eq. (4.1) exactly as printed: −l₂ S₅ (λ₄C₃ − l₃S₃)(−l₂S₂ − l₃S₂₃ + λ₄C₂₃ + l₁).

    q : (..., 6) θ' [rad].  Returns (...) [mm³].  Near Θ'₃* the printed λ₄C₃ − l₃S₃ cancels
    (relative error ≈ u/ε at distance ε); `jacobian_det` avoids that.
    """
    require_robot(robot, "jacobian_det_printed (4.1)")
    f = singular_factors(robot, q)
    return -robot.l2 * f[..., WRIST] * f[..., ELBOW] * f[..., SHOULDER]


def jacobian_det(robot: Robot, q: Any) -> np.ndarray:
    """det ⁶J₆, Eq. (4.1), −l₂ S₅ (λ₄C₃ − l₃S₃)(−l₂S₂ − l₃S₂₃ + λ₄C₂₃ + l₁), with the elbow
    factor written as a function of the distance to its zero: λ₄C₃ − l₃S₃ = −R sin(θ'₃ − Θ'₃*),
    R = √(λ₄² + l₃²), Θ'₃* held as a sum of two doubles (`theta3_star_dd`), so that it is accurate
    to a few u at every distance; S₅ is too; the shoulder factor keeps the printed form.

    q : (..., 6) θ' [rad].  Returns (...) [mm³].
    """
    require_robot(robot, "jacobian_det (4.1)")
    q = as_joint_array(q)
    if robot.lambda4 == 0 and robot.l3 == 0:                # λ₄C₃ − l₃S₃ ≡ 0: det ≡ 0
        return np.zeros(q.shape[:-1])
    R = forearm_radius(robot)
    S2, S5 = np.sin(q[..., 1]), np.sin(q[..., 4])
    S23, C23 = np.sin(q[..., 1] + q[..., 2]), np.cos(q[..., 1] + q[..., 2])
    shoulder = -robot.l2 * S2 - robot.l3 * S23 + robot.lambda4 * C23 + robot.l1
    return -robot.l2 * S5 * (R * elbow_distance(robot, q[..., 2])) * shoulder


def forearm_radius(robot: Robot) -> float:
    """√(λ₄² + l₃²) [mm]: distance from the axis z₂ of joint 3 to the wrist centre O₄."""
    R = math.hypot(robot.lambda4, robot.l3)
    if R == 0.0:
        raise ValueError(f"{robot.name}: lambda4 = l3 = 0, the wrist centre lies on joint 3's axis; "
                         "det ⁶J₆ vanishes identically")
    return R


_DIGITS = 40


def _atan_decimal(z: Decimal) -> Decimal:
    """arctan z to _DIGITS digits: halve the argument (atan z = 2 atan(z/(1 + √(1 + z²)))) until
    |z| < 10⁻⁴, then the Taylor series."""
    doublings = 0
    while abs(z) > Decimal("1e-4"):
        z = z / (1 + (1 + z * z).sqrt())
        doublings += 1
    term, total, k, z2 = z, z, 1, z * z
    while True:
        term = -term * z2
        k += 2
        step = term / k
        if abs(step) < Decimal(10) ** (-_DIGITS - 5):
            break
        total += step
    return total * (2 ** doublings)


def decimal_to_dd(x: Decimal) -> tuple[float, float]:
    """x as an unevaluated sum hi + lo of two doubles (hi = fl(x), lo = fl(x − hi))."""
    hi = float(x)
    return hi, float(x - Decimal(hi))


@functools.lru_cache(maxsize=256)
def elbow_zeros_decimal(robot: Robot) -> tuple[Decimal, Decimal]:
    """(Z, Θ'₃*) to _DIGITS digits: Z = atan2(λ₄, l₃) ∈ (−π, π], for which λ₄C₃ − l₃S₃ = −R sin(θ'₃ − Z)
    exactly, and the printed branch Θ'₃* = arctg(λ₄/l₃) ∈ (−π/2, π/2] (Z or Z ∓ π)."""
    forearm_radius(robot)
    with localcontext() as ctx:
        ctx.prec = _DIGITS + 10
        lam4, l3 = Decimal(robot.lambda4), Decimal(robot.l3)     # the doubles, exactly
        pi = 4 * _atan_decimal(Decimal(1))
        if l3 == 0:
            z = pi / 2 if lam4 > 0 else -pi / 2
        else:
            z = _atan_decimal(lam4 / l3)
            if l3 < 0:
                z += pi if lam4 >= 0 else -pi
        star = z - pi if z > pi / 2 else (z + pi if z <= -pi / 2 else z)
        return +z, +star


def theta3_star_dd(robot: Robot) -> tuple[float, float]:
    """Θ'₃* (the printed branch) as an unevaluated sum hi + lo of two doubles [rad]."""
    require_robot(robot, "theta3_star_dd (4.2)")
    return decimal_to_dd(elbow_zeros_decimal(robot)[1])


#: π as a sum of two doubles.
PI_HI, PI_LO = math.pi, 1.2246467991473532e-16
#: fl(π) = PI_A + PI_B exactly, PI_A its leading 26 bits: k·PI_A and k·PI_B are exact for |k| < 2²⁶.
PI_A = float.fromhex("0x1.921fb4p+1")
PI_B = PI_HI - PI_A


def two_sum(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth's TwoSum)."""
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def elbow_distance(robot: Robot, theta3: Any) -> np.ndarray:
    """(λ₄C₃ − l₃S₃)/R = −sin(θ'₃ − Z), Z = atan2(λ₄, l₃), evaluated from the nearest zero Z + kπ
    held in double-double, so accurate to a few u relative at every distance [dimensionless].
    theta3 : real array (any shape) [rad].

    The zero Z + kπ = hi + lo + k(π_a + π_b + π_lo) with π_a + π_b = fl(π) split so that k·π_a and
    k·π_b are exact (|k| < 2²⁶), summed by TwoSum into zh + zl; θ'₃ − zh is then exact next to
    the zero (Sterbenz) whichever zero it is, and (θ'₃ − zh) − zl rounds once, relative."""
    require_robot(robot, "elbow_distance (4.1)")
    theta3 = as_real_array(theta3, "theta3", "rad")
    hi, lo = decimal_to_dd(elbow_zeros_decimal(robot)[0])
    k = np.round((theta3 - hi) / PI_HI)                   # the nearest zero Z + kπ
    s1, e1 = two_sum(np.asarray(hi), k * PI_A)             # k·π_a exact: π_a has 26 bits
    zh, e2 = two_sum(s1, k * PI_B)                         # k·π_b exact: π_b has 26 bits
    zl = (e1 + e2) + (lo + k * PI_LO)                        # |zl| ≲ u·|zh|: its rounding is u²
    t = (theta3 - zh) - zl
    return -np.where(np.mod(k, 2) == 0, 1.0, -1.0) * np.sin(t)


def singular_theta3_star(robot: Robot) -> float:
    """Θ'₃* = arctg(λ₄/l₃) of (4.2), the printed branch in (−π/2, π/2] [rad], correctly rounded.

    λ₄C₃ − l₃S₃ has period π in θ'₃: Θ'₃* − π (or + π) is a zero too, see `theta3_star_roots`.
    """
    require_robot(robot, "singular_theta3_star (4.2)")
    return theta3_star_dd(robot)[0]


def theta3_star_roots(robot: Robot) -> np.ndarray:
    """Both zeros of λ₄C₃ − l₃S₃ in (−π, π]: [Θ'₃*, the other one] [rad], shape (2,)."""
    require_robot(robot, "theta3_star_roots (4.2)")
    t = singular_theta3_star(robot)
    return np.array([t, t - math.pi if t > 0 else t + math.pi])


def theta3_double_star_discriminant(robot: Robot, theta2: Any) -> np.ndarray:
    """l₃² + λ₄² − (l₂S₂ − l₁)² of (4.2) [mm²]: Θ'₃** exist (real) where it is ≥ 0.  Shape of θ'₂."""
    require_robot(robot, "theta3_double_star_discriminant (4.2)")
    theta2 = as_real_array(theta2, "theta2", "rad")
    K = robot.l2 * np.sin(theta2) - robot.l1
    return robot.l3 ** 2 + robot.lambda4 ** 2 - K ** 2


def singular_theta3_double_star(robot: Robot, theta2: Any) -> np.ndarray:
    """Θ'₃(1,2)**(θ'₂) of (4.2) [rad], wrapped to (−π, π]; shape θ'₂.shape + (2,).

    Θ'₃(1,2)** = 2 arctg((−l₃ ± √(l₃² + λ₄² − (l₂S₂ − l₁)²)) / (λ₄ + l₂S₂ − l₁)) − θ'₂ with (1) the
    "+" root.  The half angle is taken with atan2 (no division by λ₄ + l₂S₂ − l₁, which may be zero),
    and for the root whose numerator cancels (−l₃ + √… with l₃ > 0) the equal ratio
    (l₂S₂ − l₁ − λ₄)/(−l₃ ∓ √…) is used.  Where the discriminant is negative no real root exists and
    the entry is NaN (see `theta3_double_star_discriminant`); nothing is clamped.
    """
    require_robot(robot, "singular_theta3_double_star (4.2)")
    theta2 = as_real_array(theta2, "theta2", "rad")
    forearm_radius(robot)                           # rejects λ₄ = l₃ = 0
    if theta2.ndim == 0:
        return _double_star_one(robot, theta2[()])
    l3, lam4 = robot.l3, robot.lambda4
    K = robot.l2 * np.sin(theta2) - robot.l1
    disc = theta3_double_star_discriminant(robot, theta2)
    root = np.sqrt(np.where(disc >= 0, disc, np.nan))
    # tan(φ/2) = (−l3 ± √D)/(λ4 + K) = (K − λ4)/(−l3 ∓ √D); φ = θ'₂ + θ'₃
    if l3 > 0:
        half1 = np.arctan2(K - lam4, -l3 - root)
        half2 = np.arctan2(-l3 - root, lam4 + K)
    else:
        half1 = np.arctan2(-l3 + root, lam4 + K)
        half2 = np.arctan2(K - lam4, -l3 + root)
    phi = 2 * np.stack([half1, half2], axis=-1)
    return _wrap(phi - theta2[..., None])


def _double_star_one(robot: Robot, theta2: np.float64) -> np.ndarray:
    """`singular_theta3_double_star` of one θ'₂ (each guard test of Section 5's iteration): the same
    operations on numpy scalars, so the same bits, without numpy's cost per operation on 0-d arrays.
    K·K is the array path's K ** 2 (numpy squares an array by a product).  (2,) [rad]."""
    l3, lam4 = robot.l3, robot.lambda4
    K = robot.l2 * np.sin(theta2) - robot.l1
    disc = robot.l3 ** 2 + robot.lambda4 ** 2 - K * K
    root = np.sqrt(disc) if disc >= 0 else np.nan
    if l3 > 0:
        half1, half2 = np.arctan2(K - lam4, -l3 - root), np.arctan2(-l3 - root, lam4 + K)
    else:
        half1, half2 = np.arctan2(-l3 + root, lam4 + K), np.arctan2(K - lam4, -l3 + root)
    return _wrap(2 * np.array([half1, half2]) - theta2)


def singular_distances(robot: Robot, q: Any) -> np.ndarray:
    """Signed dimensionless distances to the singular manifolds, (..., 3): [S₅, (λ₄C₃ − l₃S₃)/R, r/R].

    R = √(λ₄² + l₃²).  The first two are sines of the angular distance to Θ'₅* and Θ'₃* (the second
    by `elbow_distance`, accurate to a few u); the third, the printed shoulder factor over R, is a
    lower bound on the angular distance in θ'₃ to Θ'₃** (|∂r/∂θ'₃| ≤ R).
    """
    require_robot(robot, "singular_distances (4.1)")
    q = as_joint_array(q)
    R = forearm_radius(robot)
    f = singular_factors(robot, q)
    return np.stack([f[..., WRIST], elbow_distance(robot, q[..., 2]), f[..., SHOULDER] / R], axis=-1)


def vanishing_factors(robot: Robot, q: Any, tol: float) -> np.ndarray:
    """(..., 3) bool: which factors of (4.1) vanish at q, |`singular_distances`| ≤ tol [rad].

    tol : a real number (int, float, numpy scalar; not bool), finite and ≥ 0 [rad]."""
    require_robot(robot, "vanishing_factors (4.1)")
    tol = finite_scalar(tol, "tol", "rad")
    if tol < 0:
        raise ValueError(f"tol must be ≥ 0 [rad], got {tol}")
    return np.abs(singular_distances(robot, q)) <= tol


def _shifts_within(angles: np.ndarray, lower: float, upper: float) -> np.ndarray:
    """Any of angle + 2πk (k integer) in [lower, upper], elementwise (NaN: False)."""
    angles = np.asarray(angles, dtype=np.float64)
    k_low = np.ceil((lower - angles) / (2 * np.pi))
    with np.errstate(invalid="ignore"):
        return ~np.isnan(angles) & (angles + 2 * np.pi * k_low <= upper)


def _solve_sinusoid(A: float, B: float, C: float, lower: float, upper: float) -> list[float]:
    """Every θ in [lower, upper] with A cos θ + B sin θ = C [rad] (none if A = B = 0)."""
    M = math.hypot(A, B)
    if M == 0.0 or abs(C) > M:
        return []
    psi, half = math.atan2(B, A), math.acos(C / M)      # A cos θ + B sin θ = M cos(θ − ψ)
    out = []
    for base in (psi + half, psi - half):
        k = math.ceil((lower - base) / (2 * math.pi))
        while base + 2 * math.pi * k <= upper:
            out.append(base + 2 * math.pi * k)
            k += 1
    return out


def _shoulder_breakpoints(robot: Robot, lower2: float, upper2: float, lower3: float, upper3: float) -> np.ndarray:
    """The θ'₂ in [lower2, upper2] where a root Θ'₃**(θ'₂) can enter or leave [lower3, upper3] + 2πk,
    sorted, ends included: where a root passes a θ'₃ limit (the shoulder factor r(θ'₂, c) = 0 at
    c = lower3 or upper3, a sinusoid in θ'₂: (λ₄C_c − l₃S_c)C₂ − (l₂ + l₃C_c + λ₄S_c)S₂ = −l₁) and
    where the roots appear or merge (discriminant 0: l₂S₂ = l₁ ± √(λ₄² + l₃²))."""
    l1, l2, l3, lam4 = robot.l1, robot.l2, robot.l3, robot.lambda4
    R = math.hypot(lam4, l3)
    points = [lower2, upper2]
    for c in (lower3, upper3):
        points += _solve_sinusoid(lam4 * math.cos(c) - l3 * math.sin(c),
                                  -(l2 + l3 * math.cos(c) + lam4 * math.sin(c)), -l1, lower2, upper2)
    for rhs in (l1 + R, l1 - R):                     # l₂ sin θ'₂ = rhs
        points += _solve_sinusoid(0.0, l2, rhs, lower2, upper2)
    return np.unique(np.clip(points, lower2, upper2))


def locus_reachability(robot: Robot) -> dict[str, dict[str, Any]]:
    """Which singular loci of (4.2) lie within the joint limits of `robot`, decided exactly.

    Returns, per locus ("wrist" θ'₅ = kπ, "elbow" Θ'₃*, "shoulder" Θ'₃**): ``reachable`` (bool) and
    the angles concerned [rad].  wrist: ``theta5`` the zeros kπ of S₅ within the θ'₅ limits; elbow:
    ``theta3_star`` both zeros (`theta3_star_roots`), ``within`` which of them (+ 2πk) lie in the θ'₃
    limits; shoulder: ``root_reachable`` (2,) per root of (4.2), ``theta2_range`` the hull of the
    θ'₂ within its limits at which a root lies within the θ'₃ limits (None if none).

    No grid: whether Θ'₃(k)**(θ'₂) + 2πk lies in the θ'₃ limits can only change at the θ'₂ where a
    root crosses a θ'₃ limit or where the roots appear (`_shoulder_breakpoints`, closed forms), so
    it is decided at those points and once between each two of them, and the hull's ends are
    breakpoints — exact up to the rounding of the roots (`root_atol_rad`).
    """
    require_robot(robot, "locus_reachability (4.2)")
    lim = robot.limits_array
    lo5, hi5 = lim[4]
    wrist_zeros = np.pi * np.arange(math.ceil(lo5 / math.pi), math.floor(hi5 / math.pi) + 1)
    wrist_zeros = wrist_zeros[(wrist_zeros >= lo5) & (wrist_zeros <= hi5)]
    star = theta3_star_roots(robot)
    star_in = _shifts_within(star, lim[2, 0], lim[2, 1])
    points = _shoulder_breakpoints(robot, lim[1, 0], lim[1, 1], lim[2, 0], lim[2, 1])
    probes = np.concatenate([points, (points[:-1] + points[1:]) / 2])      # breakpoints, then midpoints
    inside = _shifts_within(singular_theta3_double_star(robot, probes), lim[2, 0], lim[2, 1])   # (m, 2)
    n = len(points)
    at_point, between = inside[:n].any(-1), inside[n:].any(-1)
    hull = np.concatenate([points[at_point], points[:-1][between], points[1:][between]])
    return {
        "wrist": {"reachable": bool(wrist_zeros.size), "theta5": wrist_zeros},
        "elbow": {"reachable": bool(star_in.any()), "theta3_star": star, "within": star_in},
        "shoulder": {
            "reachable": bool(hull.size),
            "root_reachable": inside.any(axis=0),
            "theta2_range": (float(hull.min()), float(hull.max())) if hull.size else None,
        },
    }


def minimal_increment(encoder_counts: int = 4096, gear_ratio: float = 100) -> float:
    """Δθ'min = 2π / (counts · gear ratio) [rad], the smallest joint step the servo sees (Section 4).

    encoder_counts : int ≥ 1 (counts per motor turn); gear_ratio : real, finite, > 0, with
    counts · ratio ≥ 1 (one count cannot exceed one joint turn: Δθ'min ≤ 2π)."""
    encoder_counts = integer(encoder_counts, "encoder_counts", "an int ≥ 1")
    if encoder_counts < 1:
        raise ValueError(f"encoder_counts must be an int ≥ 1, got {encoder_counts}")
    gear_ratio = finite_scalar(gear_ratio, "gear_ratio", "motor turns per joint turn")
    if gear_ratio <= 0:
        raise ValueError(f"gear_ratio must be > 0, got {gear_ratio}")
    if encoder_counts * gear_ratio < 1:
        raise ValueError(f"encoder_counts · gear_ratio must be ≥ 1 (one count at most one joint turn), got "
                         f"{encoder_counts} · {gear_ratio}")
    return 2 * math.pi / (encoder_counts * gear_ratio)


def dimensionless_jacobian(robot: Robot, J: Any) -> np.ndarray:
    """⁶J₆ (..., 6, 6) with its linear rows divided by the reach [mm], so that rank and singular
    values do not depend on the unit of length.  J real and finite."""
    require_robot(robot, "dimensionless_jacobian")
    J = as_real_array(J, "J", "mm/rad, rad/rad")
    if J.ndim < 2 or J.shape[-2:] != (6, 6):
        raise ValueError(f"J must have shape (..., 6, 6), got {J.shape}")
    scale = np.array([1 / robot.reach_mm] * 3 + [1.0] * 3)[:, None]
    return J * scale


def jacobian_rank(robot: Robot, q: Any, rtol: float = RANK_RTOL) -> np.ndarray:
    """rank ⁶J₆ at q (..., 6) [rad]: singular values of the dimensionless Jacobian above
    rtol·σ_max (default `RANK_RTOL`, the entries' rounding).  rtol real, finite, 0 < rtol < 1.
    Returns (...) int."""
    require_robot(robot, "jacobian_rank")
    rtol = finite_scalar(rtol, "rtol", "relative to σ_max")
    if not 0 < rtol < 1:
        raise ValueError(f"rtol must be in (0, 1) (a fraction of σ_max), got {rtol}")
    sv = np.linalg.svd(dimensionless_jacobian(robot, jacobian(robot, q)), compute_uv=False)
    return np.sum(sv > rtol * sv[..., :1], axis=-1)
