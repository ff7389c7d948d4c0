"""Section 5's claim made testable: LIN motions through and near the singular configurations of a
robot, and random non-singular ones, solved by the guarded iteration and by every baseline.

Results come back as records (one per scenario and method) for the tests and the report.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import ref_impl as ri
from ref_impl import ik

from .paper import GRIPPER_LAMBDA7_MM, SECTION4

#: LIN parameters: 250 mm/s at a 4 ms interpolation step, 1 mm between via-points.
SPEED_MM_S = 250.0
DT_S = 0.004
HALF_LENGTH_MM = 40.0
#: Offset of the "near" scenarios from the singular via-point [mm].
NEAR_OFFSET_MM = 1.0
#: Assumed actuator speed limits of IRB-1400 [deg/s] for the joint-speed check. The paper gives
#: none; these are the order of magnitude of arms of its class (axes 1–3 slower than the wrist),
#: stated here as an assumption, not a vendor figure.
ASSUMED_AXIS_SPEED_DEG_S = (120.0, 120.0, 120.0, 280.0, 280.0, 280.0)
N_RANDOM_LINS = 5
SCENARIO_SEED = 7
#: The methods compared, with their options.
METHODS = {
    "guarded": ("guarded", {}),
    "plain": ("plain", {}),
    "dls": ("dls", {}),
    "dls-adaptive": ("dls", {"adaptive": True, "damping": 0.05}),
    "svd": ("svd", {}),
}


@dataclass(frozen=True)
class Scenario:
    name: str
    theta_start: np.ndarray
    poses: np.ndarray           # T6req of the via-points
    singular_via_point: int | None      # index of the via-point that is the singular pose
    check_limits: bool = True
    description: str = ""
    singular_pose: np.ndarray | None = None


def _shifted(T: np.ndarray, d) -> np.ndarray:
    T = T.copy()
    T[:3, 3] += d
    return T


def _start_for(robot: ri.Robot, T0: np.ndarray, seed: np.ndarray) -> np.ndarray:
    """θ' of pose T0 by the plain iteration from a nearby seed (the scenario's own set-up)."""
    r = ik.solve_trajectory(robot, seed, T0[None], method="plain", max_iter=100, check_limits=False)
    if not r.success:
        raise RuntimeError(f"scenario set-up: {r.message}")
    return r.theta[0]


def _through(robot, name, q_singular, direction, seed_offset, offset=None, check_limits=True, description=""):
    Ts = ri.forward_kinematics(robot, q_singular)
    d = HALF_LENGTH_MM * np.asarray(direction, dtype=np.float64) / np.linalg.norm(direction)
    off = np.zeros(3) if offset is None else np.asarray(offset, dtype=np.float64)
    T0, T1 = _shifted(Ts, -d + off), _shifted(Ts, d + off)
    theta0 = _start_for(robot, T0, q_singular + seed_offset)
    poses = ik.lin_trajectory(robot, theta0, T1, SPEED_MM_S, DT_S, frame="flange")
    mid = int(np.argmin(np.linalg.norm(poses[:, :3, 3] - Ts[:3, 3], axis=1)))
    if offset is not None:
        return Scenario(name, theta0, poses, None, check_limits, description)
    return Scenario(name, theta0, poses, mid, check_limits, description, Ts)


def scenarios(robot: ri.Robot = ri.IRB1400, seed: int = SCENARIO_SEED) -> list[Scenario]:
    """The LINs of Section 5 for `robot` (constant orientation, 1 mm between via-points)."""
    theta2 = math.radians(45.0)
    theta3 = float(ri.singular_theta3_double_star(robot, theta2)[0])
    q_wrist = np.array([0.0, 0.3, -0.2, 0.0, 0.0, 0.0])
    q_shoulder = np.array([0.0, theta2, theta3, 0.0, math.pi / 2, 0.0])
    in_plane = [0.6, 0.0, -0.8]
    out = []
    q0 = np.zeros(6)
    T0 = ri.forward_kinematics(robot, q0)
    out.append(Scenario("wrist: from the singular home (Fig. 4)", q0,
                        ik.lin_trajectory(robot, q0, _shifted(T0, [0.0, 0.0, -20.0]), SPEED_MM_S, DT_S, frame="flange"),
                        None, True, "starts at θ' = 0, where θ'5 = 0 makes ⁶J₆ exactly singular"))
    out.append(_through(robot, "wrist: through θ'5 = 0", q_wrist, in_plane, [0, 0, 0, 0, 0.05, 0],
                        description="a via-point is the wrist-singular pose; θ'4 = θ'6 = 0 throughout"))
    out.append(_through(robot, "shoulder: through Θ'3(1)** (Fig. 6)", q_shoulder, [1.0, 0, 0], [0, 0, 0.02, 0, 0, 0],
                        description="O4 crosses the z0 axis in the arm's plane"))
    out.append(_through(robot, "wrist: 1 mm beside θ'5 = 0", q_wrist, in_plane, [0, 0, 0, 0, 0.05, 0],
                        offset=[0, NEAR_OFFSET_MM, 0], check_limits=False,
                        description="θ'4 and θ'6 swing by about 180° within a few via-points (joint limits not enforced)"))
    out.append(_through(robot, "shoulder: 1 mm beside Θ'3(1)**", q_shoulder, [1.0, 0, 0], [0, 0, 0.02, 0, 0, 0],
                        offset=[0, NEAR_OFFSET_MM, 0], check_limits=False,
                        description="θ'1 swings by about 180° as O4 passes the z0 axis (joint limits not enforced)"))
    rng = np.random.default_rng(seed)
    lim = robot.limits_array
    while sum(s.name.startswith("random") for s in out) < N_RANDOM_LINS:
        q = rng.uniform(0.6 * lim[:, 0], 0.6 * lim[:, 1])
        q1 = q + rng.uniform(-0.15, 0.15, 6)
        dist = np.abs(ri.singular_distances(robot, np.stack([q, q1])))
        if dist.min() < 0.2:                         # keep away from every singular manifold
            continue
        T1 = ri.forward_kinematics(robot, q1)
        poses = ik.lin_trajectory(robot, q, T1, SPEED_MM_S, DT_S, angular_speed=math.radians(90), frame="flange")
        k = sum(s.name.startswith("random") for s in out)
        out.append(Scenario(f"random LIN {k + 1}", q, poses, None, True, "away from every singular manifold"))
    return out


@dataclass
class IKRecord:
    """One scenario solved by one method."""

    scenario: str
    method: str
    success: bool
    status: str                         # the first status that is not converged, else converged
    message: str
    n_via_points: int
    iterations_mean: float
    iterations_max: int
    max_joint_step_rad: float
    max_position_error_mm: float        # of the flange, over solved via-points
    max_orientation_error_rad: float
    max_gripper_error_mm: float         # of O7 with λ7 = 150 mm, over solved via-points
    guard_events: int
    joint_speed_ratio: float            # max |Δθ'|/(dt·limit); > 1 is too fast
    limits_crossed: bool


def run_scenario(robot: ri.Robot, s: Scenario) -> list[IKRecord]:
    gripper = robot.with_gripper(GRIPPER_LAMBDA7_MM)
    E = ri.gripper_matrix(gripper)
    limits = np.radians(ASSUMED_AXIS_SPEED_DEG_S)
    out = []
    for label, (method, opts) in METHODS.items():
        res = ik.solve_trajectory(robot, s.theta_start, s.poses, method=method, check_limits=s.check_limits, **opts)
        solved = ~np.isnan(res.theta[:, 0])
        grip = np.nan
        if solved.any():
            X = ri.forward_kinematics(gripper, res.theta[solved]) @ E
            grip = float(np.max(np.linalg.norm(X[:, :3, 3] - (s.poses[solved] @ E)[:, :3, 3], axis=1)))
        speed = ik.joint_speed_check(s.theta_start, res, DT_S, limits)
        bad = [x for x in res.status if x not in ("converged", "converged_guarded")]
        crossed = bool(np.any(~ri.within_limits(robot, res.theta[solved]))) if solved.any() else False
        out.append(IKRecord(s.name, label, res.success, bad[0] if bad else "converged", res.message,
                            len(s.poses), float(res.iterations[solved].mean()) if solved.any() else math.nan,
                            int(res.iterations.max()), float(np.nanmax(res.joint_step)) if solved.any() else math.nan,
                            float(np.nanmax(res.position_error_mm)), float(np.nanmax(res.orientation_error_rad)),
                            grip, int(res.guard_events.sum()), speed["max_ratio"], crossed))
    return out


def run_all(robot: ri.Robot = ri.IRB1400) -> list[IKRecord]:
    return [r for s in scenarios(robot) for r in run_scenario(robot, s)]


def paper_gripper_bound_mm() -> float:
    """The paper's bound on the gripper error of the corrections: 18.3·10⁻³ mm (Section 5)."""
    return SECTION4["gripper_bound_sum"].value


def render_markdown(records: list[IKRecord]) -> str:
    lines = ["| scenario | method | success | status | via-points | iterations mean / max | "
             "largest joint step [rad] | flange error [mm] / [rad] | gripper error [mm] | guards fired | "
             "joint speed / limit | message |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        lines.append(f"| {r.scenario} | {r.method} | {'yes' if r.success else 'no'} | {r.status} | {r.n_via_points} | "
                     f"{r.iterations_mean:.2f} / {r.iterations_max} | {r.max_joint_step_rad:.3g} | "
                     f"{r.max_position_error_mm:.2g} / {r.max_orientation_error_rad:.2g} | {r.max_gripper_error_mm:.2g} | "
                     f"{r.guard_events} | {r.joint_speed_ratio:.3g}{' (limits crossed)' if r.limits_crossed else ''} | "
                     f"{r.message} |")
    return "\n".join(lines) + "\n"
