"""The NumPy backend of `ref_impl.ik`: Section 5's iteration on the discretised Eq. (3.3),
Δθ' = (⁶J₆)⁻¹ ⁶ΔD₆, via-point by via-point, the readable reference that the compiled backend is
held equal to.  Its arguments are checked by the front (`ref_impl.ik.solve_trajectory`).
"""
from __future__ import annotations

import math

import numpy as np

from ..jacobian import jacobian
from ..kinematics import forward_kinematics
from ..robot import Robot
from .options import IKOptions
from .rotations import pose_error_unchecked
from .section5 import (Guard, Method, Status, TrajectoryResult, apply_guards, diverged_message, failed_message,
                       guard_error_bound, limits_message, max_iterations_message, outside_limits, singular_message,
                       solved_message, unreachable_message, wrist_centre)


def _scaled(robot: Robot, J: np.ndarray, e: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Dimensionless J and error (linear rows / reach) for the least-squares baselines."""
    s = np.array([1 / robot.reach_mm] * 3 + [1.0] * 3)
    return J * s[:, None], e * s, s


def _step(robot: Robot, method: Method, J: np.ndarray, e: np.ndarray, options: IKOptions) -> np.ndarray:
    """One increment Δθ' of the method's step (PLAIN, DLS or SVD) for the error ⁶ΔD₆ e (6,)."""
    step = Method(method).step
    if step is Method.PLAIN:
        return np.linalg.solve(J, e)          # raises LinAlgError on an exactly singular J
    Js, es, _ = _scaled(robot, J, e)
    if step is Method.DLS:
        lam = options.damping
        if options.adaptive:
            w = abs(np.linalg.det(Js))          # manipulability √det(JJᵀ) of the square J
            w0 = options.manipulability_threshold
            lam = options.damping * (1 - (w / w0)) if w < w0 else 0.0
        return Js.T @ np.linalg.solve(Js @ Js.T + lam ** 2 * np.eye(6), es)
    U, sv, Vt = np.linalg.svd(Js)
    keep = sv > options.sv_rtol * sv[0]
    return Vt[keep].T @ ((U[:, keep].T @ es) / sv[keep])


def solve(robot: Robot, theta_start: np.ndarray, poses: np.ndarray, method: Method, options: IKOptions,
          delta: float) -> TrajectoryResult:
    """One trajectory: θ'start (6,) [rad], the required flange poses (n, 4, 4) [mm], all checked;
    delta = Δθ'min of the guards [rad].  Each via-point starts from the previous solution,
    θ'start(k) = θ'end(k−1); the first that fails stops the trajectory."""
    theta = theta_start
    n = len(poses)
    out_theta = np.full((n, 6), np.nan)
    iters = np.zeros(n, dtype=int)
    status = [Status.NOT_REACHED] * n
    pos_err, rot_err = np.full(n, np.nan), np.full(n, np.nan)
    steps, events = np.full(n, np.nan), np.zeros(n, dtype=int)
    fired_log: list[list[Guard]] = [[] for _ in range(n)]
    previous_motion = np.zeros(6)

    def result(failed_index: int | None, message: str) -> TrajectoryResult:
        return TrajectoryResult(method=method, success=failed_index is None, theta=out_theta, iterations=iters,
                                status=status, message=message, position_error_mm=pos_err,
                                orientation_error_rad=rot_err, joint_step=steps, guard_events=events,
                                guards_fired=fired_log, failed_index=failed_index)

    def failed(k: int, state: Status, detail: str) -> TrajectoryResult:
        status[k] = state
        return result(k, failed_message(k, state, detail))

    for k in range(n):
        target = poses[k]
        ok, distance, lo, hi = wrist_centre(robot, target)
        if not ok:
            return failed(k, Status.UNREACHABLE, unreachable_message(distance, lo, hi))
        start = theta.copy()
        increment = np.zeros(6)
        just_guarded = False
        bound_mm, bound_rad = 0.0, 0.0
        state, detail = Status.MAX_ITERATIONS, ""
        for it in range(options.max_iter + 1):
            e = pose_error_unchecked(forward_kinematics(robot, theta), target)
            ep, er = float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))
            if ep <= options.tol_mm and er <= options.tol_rad:
                state = Status.CONVERGED
                break
            if events[k] and ep <= options.tol_mm + bound_mm and er <= options.tol_rad + bound_rad:
                state = Status.CONVERGED_GUARDED       # the paper's acceptance, for the guards that fired
                break
            if it == options.max_iter:
                detail = max_iterations_message(options.max_iter, ep, er)
                break
            if method.guarded and not just_guarded:   # θ'start(k) after a Newton step
                corrected, fired = apply_guards(robot, theta, increment, previous_motion, delta, delta)
                if fired:                              # Θ'end(k): corrected joints, others unchanged
                    theta = corrected                  # `increment` stays Newton's: a step precedes the next guards
                    events[k] += 1
                    fired_log[k] += fired
                    bound_mm, bound_rad = guard_error_bound(robot, delta, delta, fired_log[k])
                    iters[k] = it + 1
                    just_guarded = True
                    continue
            just_guarded = False
            try:
                dtheta = _step(robot, method, jacobian(robot, theta), e, options)
            except np.linalg.LinAlgError as exc:
                state, detail = Status.SINGULAR, singular_message(robot, theta, str(exc))
                break
            big = float(np.max(np.abs(dtheta))) if np.isfinite(dtheta).all() else math.inf
            if not big <= options.max_step:
                state, detail = Status.DIVERGED, diverged_message(big, options.max_step)
                break
            increment = dtheta
            theta = theta + dtheta
            iters[k] = it + 1
        pos_err[k], rot_err[k] = ep, er
        if state.solved and options.check_limits:
            j = outside_limits(robot, theta)
            if j is not None:
                state, detail = Status.JOINT_LIMITS, limits_message(robot, theta, j)
        if not state.solved:
            return failed(k, state, detail)
        status[k] = state
        out_theta[k] = theta
        steps[k] = float(np.max(np.abs(theta - start)))
        previous_motion = theta - start
    return result(None, solved_message(n))


def solve_batch(robot: Robot, theta_start: np.ndarray, poses: np.ndarray, method: Method, options: IKOptions,
                delta: float) -> list[TrajectoryResult]:
    """m trajectories, one after the other: θ'start (m, 6) [rad], poses (m, n, 4, 4) [mm], checked."""
    return [solve(robot, t, p, method, options, delta) for t, p in zip(theta_start, poses)]
