"""Rotations on SO(3), log and exp, and the pose error ⁶ΔD₆ of Section 5 built on them: the
increment of the discretised Eq. (3.3), Δθ' = (⁶J₆)⁻¹ ⁶ΔD₆, is solved for it.

The public functions check their input (`ref_impl._validate`); the `*_unchecked` forms are for
arrays already known to be rotations or poses (the backends' iterations, the trajectories).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import check_pose, real_array
from ..kinematics import axis_angle_matrix
from ..tolerances import ROTATION_LOG_NEAR_PI_COS


def rotation_log_unchecked(R: np.ndarray) -> np.ndarray:
    """`rotation_log` of R (..., 3, 3) known to be rotations."""
    if R.shape == (3, 3):
        out = _rotation_log_one(R)
        if out is not None:
            return out
    w = 0.5 * np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    s = np.linalg.norm(w, axis=-1)
    cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1) / 2, -1.0, 1.0)   # |cos| ≤ 1 up to rounding
    angle = np.arctan2(s, cos)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(s > 0, angle / s, 1.0)
    out = w * scale[..., None]
    # near π the skew part vanishes: take the axis from the symmetric part
    near_pi = cos < ROTATION_LOG_NEAR_PI_COS
    if np.any(near_pi):
        B = (R[near_pi] + np.swapaxes(R[near_pi], -1, -2)) / 2 - cos[near_pi][..., None, None] * np.eye(3)
        k = np.argmax(np.diagonal(B, axis1=-2, axis2=-1), axis=-1)
        axis = B[np.arange(len(k)), k]
        axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
        axis *= np.where(np.sum(axis * w[near_pi], -1, keepdims=True) < 0, -1.0, 1.0)
        out[near_pi] = axis * angle[near_pi][..., None]
    return out


def _rotation_log_one(R: np.ndarray) -> np.ndarray | None:
    """`rotation_log_unchecked` of one rotation (3, 3) away from π, None near it: the same operations
    on the same values (numpy's norm, trace and arctan2, the others on floats) without the cost of
    numpy's stacking, masks and error states on one sample (each step of Section 5's iteration)."""
    r = R.tolist()
    w = np.array([0.5 * (r[2][1] - r[1][2]), 0.5 * (r[0][2] - r[2][0]), 0.5 * (r[1][0] - r[0][1])])
    cos = (float(np.trace(R)) - 1) / 2
    if cos < ROTATION_LOG_NEAR_PI_COS:           # below −1 by rounding too: the batch's branch at π
        return None
    cos = min(cos, 1.0)                            # above 1 by rounding, as the batch clips it
    s = np.linalg.norm(w, axis=-1)
    return w * (np.arctan2(s, cos) / s if s > 0 else 1.0)


def rotation_log(R: Any) -> np.ndarray:
    """Rotation vector of R (..., 3, 3) → (..., 3) [rad], angle in [0, π]; exact near 0 and π.

    R must be rotations (orthonormal within POSE_ORTHO_ATOL, det +1)."""
    R = real_array(R, "R", "a real array (..., 3, 3)")
    if R.ndim < 2 or R.shape[-2:] != (3, 3):
        raise ValueError(f"R must have shape (..., 3, 3), got {R.shape}")
    P = np.zeros(R.shape[:-2] + (4, 4))
    P[..., :3, :3], P[..., 3, 3] = R, 1.0
    check_pose(P, "R")
    return rotation_log_unchecked(R)


def rotation_exp(w: Any) -> np.ndarray:
    """Rotation of the rotation vector w (..., 3) [rad] → (..., 3, 3)."""
    w = real_array(w, "w", "a real array (..., 3) [rad]")
    if w.ndim < 1 or w.shape[-1] != 3:
        raise ValueError(f"w must have shape (..., 3) [rad], got {w.shape}")
    with np.errstate(over="ignore"):
        angle = np.linalg.norm(w, axis=-1)
    if not np.all(np.isfinite(angle)):
        raise ValueError("w must be finite rotation vectors [rad] (|w| overflows or is not finite)")
    axis = np.where(angle[..., None] > 0, w / np.where(angle > 0, angle, 1.0)[..., None], [0.0, 0.0, 1.0])
    return axis_angle_matrix(axis, angle)[..., :3, :3]


def pose_error_unchecked(T: np.ndarray, T_target: np.ndarray) -> np.ndarray:
    """`pose_error` of T, T_target known to be poses."""
    R = T[..., :3, :3]
    dp = np.einsum("...ki,...k->...i", R, T_target[..., :3, 3] - T[..., :3, 3])
    return np.concatenate([dp, rotation_log_unchecked(np.swapaxes(R, -1, -2) @ T_target[..., :3, :3])], axis=-1)


def pose_error(T: Any, T_target: Any) -> np.ndarray:
    """⁶ΔD₆: the increment from pose T to T_target in frame 6 of T, (..., 6):
    [Rᵀ(p* − p) (mm); log(RᵀR*) (rad)] — the x-y-z current-angle increments to first order.
    T, T_target : rigid transforms (..., 4, 4) [mm], broadcast together."""
    T = real_array(T, "T", "a real array (..., 4, 4) [mm]")
    T_target = real_array(T_target, "T_target", "a real array (..., 4, 4) [mm]")
    for name, X in (("T", T), ("T_target", T_target)):
        if X.ndim < 2 or X.shape[-2:] != (4, 4):
            raise ValueError(f"{name} must have shape (..., 4, 4) [mm], got {X.shape}")
        check_pose(X, name)
    try:
        np.broadcast_shapes(T.shape, T_target.shape)
    except ValueError as exc:
        raise ValueError(f"T {T.shape} and T_target {T_target.shape} do not broadcast") from exc
    return pose_error_unchecked(T, T_target)
