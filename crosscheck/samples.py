"""Seeded sample sets: uniform random within the joint limits, and near every singular manifold
of (4.1) at log-spaced distances ε on both sides, singly and in pairs, and exactly on them.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

import ref_impl as ri

#: Default number of random configurations per robot; `CROSSCHECK_N` (or the CLI) scales it to 10⁶.
DEFAULT_N_RANDOM = 2000
#: Distances from a singular manifold [rad]: 10⁻¹² … 10⁻¹, one per decade.
EPS_GRID = np.logspace(-12, -1, 12)
#: Random base configurations per near-singular set.
DEFAULT_N_BASE = 8
DEFAULT_SEED = 20261213


def n_random_default() -> int:
    """DEFAULT_N_RANDOM unless the environment variable CROSSCHECK_N says otherwise."""
    text = os.environ.get("CROSSCHECK_N", "")
    if not text:
        return DEFAULT_N_RANDOM
    if not text.isdigit() or int(text) < 1:
        raise ValueError(f"CROSSCHECK_N must be a positive integer, got {text!r}")
    return int(text)


@dataclass(frozen=True)
class SampleSet:
    """Configurations q (n, 6) [rad] and what they are.

    factors: the (4.1) factors the set approaches (empty for random); eps (n,): signed distance
    [rad] added to each approached joint (0 = exactly singular); base (n,): index of the base
    configuration; within_limits (n,): inside the robot's joint limits.
    """

    name: str
    q: np.ndarray
    factors: tuple[str, ...] = ()
    eps: np.ndarray | None = None
    base: np.ndarray | None = None
    within_limits: np.ndarray | None = None

    @property
    def order(self) -> int:
        """How many factors vanish at ε = 0: det ∝ ε^order."""
        return len(self.factors)


def uniform_within_limits(robot: ri.Robot, n: int, rng: np.random.Generator) -> np.ndarray:
    """n configurations uniform within the joint limits, (n, 6) [rad]."""
    lim = robot.limits_array
    return rng.uniform(lim[:, 0], lim[:, 1], size=(n, 6))


def random_set(robot: ri.Robot, n: int, rng: np.random.Generator) -> SampleSet:
    q = uniform_within_limits(robot, n, rng)
    return SampleSet("random", q, within_limits=np.ones(n, bool))


def _shoulder_theta2(robot: ri.Robot, n: int, rng: np.random.Generator) -> np.ndarray:
    """θ'₂ where Θ'₃** is real: within the limits if possible, else anywhere."""
    for lo, hi in (tuple(robot.limits_array[1]), (-math.pi, math.pi)):
        cand = rng.uniform(lo, hi, 64 * n)
        ok = cand[ri.theta3_double_star_discriminant(robot, cand) > 0]
        if ok.size >= n:
            return ok[:n]
    raise ValueError(f"{robot.name}: Θ'3** is real for no θ'2")


def _elbow_shoulder_theta2(robot: ri.Robot, root: int) -> float | None:
    """θ'₂ where Θ'₃*(root) also zeroes the shoulder factor: S₂ = l₁/(l₂ ± R)."""
    theta3 = ri.theta3_star_roots(robot)[root]
    # at Θ'3*: −l3S23 + λ4C23 = −S2 (l3C3 + λ4S3), so the factor is l1 − (l2 + l3C3 + λ4S3) S2
    k = robot.l2 + robot.l3 * math.cos(theta3) + robot.lambda4 * math.sin(theta3)
    if k == 0 or abs(robot.l1 / k) > 1:
        return None
    return math.asin(robot.l1 / k)


def near_singular_sets(robot: ri.Robot, rng: np.random.Generator, eps: np.ndarray = EPS_GRID,
                       n_base: int = DEFAULT_N_BASE) -> list[SampleSet]:
    """Sets approaching each factor of (4.1) and pairs of them, at ±ε and ε = 0.

    wrist: θ'₅ = ±ε; elbow(k): θ'₃ = Θ'₃*(k) ± ε, k = 1, 2 (Θ'₃* and Θ'₃* ∓ π); shoulder(k):
    θ'₃ = Θ'₃(k)**(θ'₂) ± ε; pairs: wrist + elbow(1), wrist + shoulder(1), elbow(1) + shoulder
    (θ'₂ chosen so both vanish).  Base configurations uniform within limits for the other joints.
    """
    eps = np.asarray(eps, dtype=np.float64)
    offsets = np.concatenate([[0.0], eps, -eps])                     # ε = 0, +ε, −ε
    star = ri.theta3_star_roots(robot)
    sets = []

    def build(name, factors, base_q, joints):
        """base_q (n_base, 6) on the manifold; joints: which joints step by the offset."""
        nb, no = len(base_q), len(offsets)
        q = np.repeat(base_q, no, axis=0)
        e = np.tile(offsets, nb)
        for j in joints:
            q[:, j] += e
        sets.append(SampleSet(name, q, factors, e, np.repeat(np.arange(nb), no), ri.within_limits(robot, q)))

    base = uniform_within_limits(robot, n_base, rng)
    wrist = base.copy()
    wrist[:, 4] = 0.0
    build("wrist", ("wrist",), wrist, [4])
    for k in (0, 1):
        b = uniform_within_limits(robot, n_base, rng)
        b[:, 2] = star[k]
        build(f"elbow({k + 1})", ("elbow",), b, [2])
    for k in (0, 1):
        b = uniform_within_limits(robot, n_base, rng)
        b[:, 1] = _shoulder_theta2(robot, n_base, rng)
        b[:, 2] = ri.singular_theta3_double_star(robot, b[:, 1])[:, k]
        build(f"shoulder({k + 1})", ("shoulder",), b, [2])
    b = uniform_within_limits(robot, n_base, rng)
    b[:, 2], b[:, 4] = star[0], 0.0
    build("wrist+elbow(1)", ("wrist", "elbow"), b, [2, 4])
    b = uniform_within_limits(robot, n_base, rng)
    b[:, 1] = _shoulder_theta2(robot, n_base, rng)
    b[:, 2] = ri.singular_theta3_double_star(robot, b[:, 1])[:, 0]
    b[:, 4] = 0.0
    build("wrist+shoulder(1)", ("wrist", "shoulder"), b, [2, 4])
    theta2 = _elbow_shoulder_theta2(robot, 0)
    if theta2 is not None:
        b = uniform_within_limits(robot, n_base, rng)
        b[:, 1], b[:, 2] = theta2, star[0]
        build("elbow(1)+shoulder", ("elbow", "shoulder"), b, [2])   # θ'3 leaves both loci at once
    return sets
