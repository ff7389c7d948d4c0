"""The one place where metres (URDF, Pinocchio, pytorch-kinematics) meet millimetres (ref_impl)."""
from __future__ import annotations

import numpy as np

MM_PER_M = 1000.0


def metres(length_mm):
    """mm → m."""
    return np.asarray(length_mm, dtype=np.float64) / MM_PER_M


def pose_to_mm(T_m: np.ndarray) -> np.ndarray:
    """Homogeneous matrices (..., 4, 4) with translations in m → mm."""
    T = np.array(T_m, dtype=np.float64)
    T[..., :3, 3] *= MM_PER_M
    return T


def pose_to_metres(T_mm) -> np.ndarray:
    """Homogeneous matrices (..., 4, 4) with translations in mm → m (a new array)."""
    T = np.array(T_mm, dtype=np.float64)
    T[..., :3, 3] /= MM_PER_M
    return T


def twist_jacobian_to_mm(J_m: np.ndarray) -> np.ndarray:
    """Jacobians (..., 6, n) with rows [v (m/rad); ω] → [v (mm/rad); ω], the rows of ⁶J₆."""
    J = np.array(J_m, dtype=np.float64)
    J[..., :3, :] *= MM_PER_M
    return J
