"""Helpers shared by the tests (imported as `helpers`; fixtures live in conftest.py): the robots with
readable ids, seeded samples, the FK finite-difference witness, assertion messages, and the broken
poses and good and bad values of the IK fuzz tests."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, event, settings
from hypothesis import strategies as st

import ref_impl as ri
from ref_impl import ik
from crosscheck.defaults import DEFAULT_SEED
from crosscheck.paper import proofs
from ref_impl.tolerances import FD_STEP, POSE_ORTHO_ATOL

SEED = DEFAULT_SEED
N_RANDOM = 5000
DEG = math.pi / 180

#: The paper's robot and signed variants that real robots have (l3 < 0, l1 = 0, l3 = 0).
ROBOTS = {
    "irb1400": ri.IRB1400,
    "negative_l3": ri.Robot(l1=260.0, l2=680.0, l3=-35.0, lambda1=675.0, lambda4=670.0, lambda6=115.0,
                            lambda7=40.0, name="negative_l3"),
    "l1_zero": ri.Robot(l1=0.0, l2=450.0, l3=90.0, lambda1=330.0, lambda4=410.0, lambda6=80.0, name="l1_zero"),
    "l3_zero": ri.Robot(l1=75.0, l2=270.0, l3=0.0, lambda1=335.0, lambda4=295.0, lambda6=80.0, name="l3_zero"),
}


#: The catalogue robots a catalogue-wide test runs on in the fast tier (the default; --run-slow adds the rest): the paper's
#: robot and the KR 16-2, whose l3 < 0 and λ4 < 0 flip the signs of the elbow factor; the rest of
#: the catalogue runs in the whole suite.
FAST_CATALOGUE = ("irb1400", "kuka_kr16_2")


def catalogue_params(names) -> list:
    """pytest parameters over catalogue names: those of FAST_CATALOGUE as they are, the others
    marked slow."""
    return [pytest.param(n, id=n, marks=() if n in FAST_CATALOGUE else pytest.mark.slow) for n in names]


def random_q(rng: np.random.Generator, robot: ri.Robot, n: int = N_RANDOM) -> np.ndarray:
    """n configurations uniform within the robot's limits, (n, 6) [rad]."""
    lim = robot.limits_array
    return rng.uniform(lim[:, 0], lim[:, 1], size=(n, 6))


def random_lins(robot: ri.Robot, rng: np.random.Generator, n: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """n LINs between random configurations within 80 % of the limits, 1 mm per via-point,
    reorienting at ≤ 1.5 rad/s: [(θ'start, poses)]."""
    lim = robot.limits_array
    out = []
    while len(out) < n:
        q = rng.uniform(0.8 * lim[:, 0], 0.8 * lim[:, 1])
        q1 = np.clip(q + rng.uniform(-0.3, 0.3, 6), lim[:, 0], lim[:, 1])
        T0, T1 = ri.forward_kinematics(robot, q), ri.forward_kinematics(robot, q1)
        if np.linalg.norm(T1[:3, 3] - T0[:3, 3]) < 5.0:
            continue
        out.append((q, ri.ik.lin_trajectory(robot, q, T1, 250.0, 0.004, angular_speed=1.5, frame="flange")))
    return out


def body_jacobian_fd(fk, q: np.ndarray, h: float = FD_STEP) -> np.ndarray:
    """Body Jacobian by central differences of an FK (..., 6) → (..., 4, 4):
    v = Rᵀ ∂p/∂θ, [ω]× = Rᵀ ∂R/∂θ (skew part).  Returns (..., 6, 6)."""
    q = np.asarray(q, dtype=np.float64)
    R = fk(q)[..., :3, :3]
    cols = []
    for j in range(6):
        step = np.zeros(6)
        step[j] = h
        dT = (fk(q + step) - fk(q - step)) / (2 * h)
        v = np.einsum("...kr,...k->...r", R, dT[..., :3, 3])
        W = np.swapaxes(R, -1, -2) @ dT[..., :3, :3]
        w = 0.5 * np.stack([W[..., 2, 1] - W[..., 1, 2], W[..., 0, 2] - W[..., 2, 0],
                            W[..., 1, 0] - W[..., 0, 1]], axis=-1)
        cols.append(np.concatenate([v, w], axis=-1))
    return np.stack(cols, axis=-1)


def dimensionless_sv(robot: ri.Robot, q) -> np.ndarray:
    """Singular values of the dimensionless ⁶J₆ (linear rows over the reach) at θ' (..., 6), descending."""
    return np.linalg.svd(ri.dimensionless_jacobian(robot, ri.jacobian(robot, q)), compute_uv=False)


def beside_the_wrist_locus(robot: ri.Robot, q, measure, target: float) -> np.ndarray:
    """q (6,) with θ'5 ∈ (0, 0.5] set so that measure(dimensionless σ's) = target, by bisection on
    log θ'5; `measure` must grow as θ'5 → 0 (e.g. the condition number), with q far from the other
    loci.  For placing a configuration at a chosen multiple of a conditioning bound."""
    lo, hi = math.log(1e-14), math.log(0.5)
    out = np.array(q, dtype=np.float64)

    def value(t):
        out[4] = math.exp(t)
        return measure(dimensionless_sv(robot, out))

    if not value(lo) > target > value(hi):
        raise ValueError(f"target {target:g} not bracketed by θ'5 in [1e-14, 0.5]")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if value(mid) > target else (lo, mid)
        if hi - lo < 1e-12:
            break
    out[4] = math.exp(hi)
    return out


def worst(err: np.ndarray) -> str:
    """Where the largest error is, for assertion messages."""
    idx = np.unravel_index(np.argmax(err), err.shape)
    return f"max {err[idx]:.3g} at index {tuple(int(i) for i in idx)}"


#: The claims that do not simply hold, and the verdict each must get.
PROOF_EXPECTED = {
    ("(4.2)", "S5 = 0 is written Θ5**"): proofs.TYPO,
    ("(4.2)", "λ4C3 − l3S3 has period π"): proofs.NOTE,
    ("(4.2)", "conditions for Θ'3** to exist"): proofs.NOTE,
    ("(3.2)", "dz6 = dx7"): proofs.MISPRINT,
    ("(3.2)", "'⁶dφy' in (3.2) lacks the index 6"): proofs.TYPO,
    ("(4.2), l3 = 0", "l3 = 0: Θ'3* = ±90°"): proofs.NOTE,
    ("(3.4)", "(3.4): row 5 ends"): proofs.TYPO,
    ("(3.15)", "(3.15): ∂x6/∂Θ'2 and ∂y6/∂Θ'2 have unbalanced brackets"): proofs.TYPO,
    ("Section 4", "Section 4: the θ'3 correction"): proofs.MISPRINT,
    ("Fig. 6", "Fig. 6: Θ23(1,2)**"): proofs.TYPO,
}


def expected_verdict(v):
    """The verdict a proof of crosscheck.paper.proofs must reach: HOLDS unless listed in PROOF_EXPECTED."""
    for (eq, prefix), verdict in PROOF_EXPECTED.items():
        if v.equation == eq and v.claim.startswith(prefix):
            return verdict
    return proofs.HOLDS


# -- the IK tests: broken poses, and the good and bad input of the IK fuzz tests ---------------------
# Each fuzzed call draws which of its arguments (if any) is bad, so that about half the calls are
# good and every bad kind meets every function.

def broken_pose(kind: str, P: np.ndarray) -> np.ndarray:
    """P (4, 4) spoilt one way: skewed, a wrong last row, mirrored, NaN, scaled past POSE_ORTHO_ATOL."""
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


IK_BAD_NUMBERS = [0.0, -1.0, math.nan, math.inf, -math.inf, 1e-300, 1e300, True, None, "1", [1.0], 1j]
IK_BAD_JOINTS = ["short", "batch", "nan", "inf", "str", "none", "outside", "complex", "huge"]
IK_BAD_POSES = ["skew", "last_row", "mirror", "nan", "scaled", "rows", "str", "none", "huge"]


def ik_fuzz_settings() -> settings:
    """The IK fuzz tests' settings, made when a test module is imported (after conftest.py has loaded
    the suite's profile, which they inherit)."""
    return settings(max_examples=150, deadline=5000, suppress_health_check=[HealthCheck.too_slow])


def good_theta(draw, robot: ri.Robot) -> np.ndarray:
    lim = robot.limits_array
    u = np.array(draw(st.lists(st.floats(0.05, 0.95), min_size=6, max_size=6)))
    return lim[:, 0] + u * (lim[:, 1] - lim[:, 0])


def bad_theta(draw, good: np.ndarray):
    kind = draw(st.sampled_from(IK_BAD_JOINTS))
    return {"short": good[:5], "batch": np.stack([good, good]), "nan": np.where(np.arange(6) == 2, np.nan, good),
            "inf": np.where(np.arange(6) == 4, np.inf, good), "str": "0 0 0 0 0 0", "none": None,
            "outside": good + 10.0, "complex": good + 0j, "huge": good * 1e300}[kind]


def good_pose(draw, robot: ri.Robot, theta: np.ndarray) -> np.ndarray:
    P = ri.forward_kinematics(robot, theta)
    P[:3, 3] += np.array(draw(st.lists(st.floats(-30, 30), min_size=3, max_size=3)))
    return P


def bad_pose(draw, P: np.ndarray):
    kind = draw(st.sampled_from(IK_BAD_POSES))
    return {"rows": P[:3], "str": "pose", "none": None, "huge": P * 1e300}.get(kind, None) \
        if kind in ("rows", "str", "none", "huge") else broken_pose(kind, P)


def pick_bad(draw, names):
    """None (all good) half the time, else the name of the one bad argument."""
    return draw(st.one_of(st.none(), st.sampled_from(names)))


def check_call(fn, names, *args, **kwargs):
    """Call; a ValueError/TypeError must name an argument; anything else fails the test."""
    try:
        out = fn(*args, **kwargs)
    except (ValueError, TypeError) as exc:
        assert any(n in str(exc) for n in names), f"{type(exc).__name__} names no argument of {names}: {exc}"
        event(f"{fn.__name__}: {type(exc).__name__}")
        return None
    event(f"{fn.__name__}: answered")
    return out


#: A configuration of IRB-1400 away from every locus: the start of the IK tests' LINs [rad].
IK_Q0 = np.array([0.2, 0.1, -0.3, 0.5, 0.8, -0.4])


def ik_lin(robot: ri.Robot, d=(20.0, -10.0, 15.0)) -> np.ndarray:
    """T6req (n, 4, 4) [mm] of a LIN of the flange from IK_Q0, moved by d [mm], at 250 mm/s and 4 ms."""
    T1 = ri.forward_kinematics(robot, IK_Q0)
    T1[:3, 3] += d
    return ik.lin_trajectory(robot, IK_Q0, T1, 250.0, 0.004, frame="flange")


def far_pose() -> np.ndarray:
    """(1, 4, 4): IK_Q0's flange pose moved 3 m out, beyond IRB-1400's reach [mm]."""
    far = ri.forward_kinematics(ri.IRB1400, IK_Q0)
    far[:3, 3] = [3000.0, 0.0, 500.0]
    return far[None]


def crosscheck_record(ok: bool, robot: str = "irb1400", sample_set: str = "random"):
    """A record of Pinocchio's DH path on `robot`'s `sample_set` whose Jacobian is (ok) or is not within
    its tolerance (crosscheck.compare.engine.Record), for the layers that read records."""
    from crosscheck.compare import engine
    return engine.Record(robot, "pinocchio", "dh", sample_set, 10, 1e-13, 1e-16, True,
                         lin_max_mm=1e-13 if ok else 1e-6, lin_p99_mm=1e-13, ang_max=1e-16, ang_p99=1e-16,
                         rel_fro_max=1e-16, det_lu_ratio_max=0.01, det_sv_ratio_max=0.01, lin_atol_mm=1e-11,
                         ang_atol=1e-14, jacobian_compared=True)
