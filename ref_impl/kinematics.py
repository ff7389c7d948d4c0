"""Section 2: link matrices Aᵢ (2.1a), gripper matrix E (2.1b), chains ⁱ⁻¹T₆ (2.2a) and T₆ (2.2b).

All functions take q of shape (..., 6) of θ' [rad] and return float64 homogeneous matrices with
translations in mm; leading batch dimensions are kept.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from ._validate import as_real_array, check_unit_vectors, first_index, integer
from .robot import N_JOINTS, Robot, as_joint_array, require_robot
from .tolerances import RIGID_ATOL


def _broadcast(names: tuple[str, ...], arrays: list[np.ndarray]) -> list[np.ndarray]:
    try:
        return list(np.broadcast_arrays(*arrays))
    except ValueError as exc:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))
        raise ValueError(f"{', '.join(names)} must broadcast together, got {shapes}") from exc


def dh_transform(theta: Any, d: Any, a: Any, cos_alpha: Any, sin_alpha: Any) -> np.ndarray:
    """Standard DH link matrix Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α), the form of (2.1a).

    All arguments broadcast; θ [rad], d and a [mm], cos α and sin α given separately so that the
    paper's right angles stay exact (cos²α + sin²α = 1 within `RIGID_ATOL`).  Returns (..., 4, 4).
    """
    names = ("theta", "d", "a", "cos_alpha", "sin_alpha")
    units = ("rad", "mm", "mm", "1", "1")
    theta, d, a, ca, sa = _broadcast(names, [as_real_array(x, n, u) for x, n, u in
                                             zip((theta, d, a, cos_alpha, sin_alpha), names, units)])
    off = np.abs(ca * ca + sa * sa - 1.0) > RIGID_ATOL
    if np.any(off):
        idx = first_index(off)
        raise ValueError(f"cos_alpha and sin_alpha must be the cosine and sine of one angle "
                         f"(cos² + sin² = 1 within RIGID_ATOL), got {ca[idx]!r}, {sa[idx]!r} at index {idx}")
    C, S = np.cos(theta), np.sin(theta)
    A = np.zeros(theta.shape + (4, 4))
    A[..., 0, 0], A[..., 0, 1], A[..., 0, 2], A[..., 0, 3] = C, -S * ca, S * sa, a * C
    A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = S, C * ca, -C * sa, a * S
    A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = sa, ca, d
    A[..., 3, 3] = 1.0
    return A


def axis_angle_matrix(axes: Any, theta: Any) -> np.ndarray:
    """Rotation by θ about unit axes u (Rodrigues), as homogeneous matrices.

    axes : (..., 3) unit vectors (|u| = 1 within `RIGID_ATOL`; not normalised here);
    theta : (...) [rad], broadcast together.  Returns (..., 4, 4).
    """
    u = as_real_array(axes, "axes", "unit vectors")
    if u.ndim == 0 or u.shape[-1] != 3:
        raise ValueError(f"axes must have shape (..., 3), got {u.shape}")
    check_unit_vectors(u, "axes")
    theta = as_real_array(theta, "theta", "rad")
    try:
        np.broadcast_shapes(u.shape[:-1], theta.shape)
    except ValueError as exc:
        raise ValueError(f"axes (..., 3) and theta (...) must broadcast together, got axes {u.shape}, "
                         f"theta {theta.shape}") from exc
    K = np.zeros(u.shape[:-1] + (3, 3))
    K[..., 0, 1], K[..., 0, 2], K[..., 1, 2] = -u[..., 2], u[..., 1], -u[..., 0]
    K = K - np.swapaxes(K, -1, -2)
    s, c = np.sin(theta)[..., None, None], np.cos(theta)[..., None, None]
    R = np.eye(3) + s * K + (1 - c) * (K @ K)
    T = np.zeros(R.shape[:-2] + (4, 4))
    T[..., :3, :3] = R
    T[..., 3, 3] = 1.0
    return T


def link_matrices(robot: Robot, q: Any) -> np.ndarray:
    """A₁ … A₆ of Eq. (2.1a), exactly as printed (θ'₂ = θ₂ − 90° folded in).

    q : (..., 6) θ' [rad].  Returns (..., 6, 4, 4); translations in mm.
    """
    return _links(robot, q, "link_matrices (2.1a)")


def _links(robot: Robot, q: Any, what: str) -> np.ndarray:
    """A₁ … A₆ (2.1a) for the public function `what` (named in a TypeError for a non-Robot)."""
    require_robot(robot, what)
    q = as_joint_array(q)
    S, C = np.sin(q), np.cos(q)
    if q.shape == (N_JOINTS,):
        return _links_one(robot, S.tolist(), C.tolist())
    A = np.zeros(q.shape[:-1] + (N_JOINTS, 4, 4))
    A[..., :, 3, 3] = 1.0
    # A1: α1 = 90°, l1, λ1
    A[..., 0, 0, 0], A[..., 0, 0, 2], A[..., 0, 0, 3] = C[..., 0], S[..., 0], robot.l1 * C[..., 0]
    A[..., 0, 1, 0], A[..., 0, 1, 2], A[..., 0, 1, 3] = S[..., 0], -C[..., 0], robot.l1 * S[..., 0]
    A[..., 0, 2, 1], A[..., 0, 2, 3] = 1.0, robot.lambda1
    # A2: θ2 = θ'2 + 90°, α2 = 0, l2
    A[..., 1, 0, 0], A[..., 1, 0, 1], A[..., 1, 0, 3] = -S[..., 1], -C[..., 1], -robot.l2 * S[..., 1]
    A[..., 1, 1, 0], A[..., 1, 1, 1], A[..., 1, 1, 3] = C[..., 1], -S[..., 1], robot.l2 * C[..., 1]
    A[..., 1, 2, 2] = 1.0
    # A3: α3 = 90°, l3
    A[..., 2, 0, 0], A[..., 2, 0, 2], A[..., 2, 0, 3] = C[..., 2], S[..., 2], robot.l3 * C[..., 2]
    A[..., 2, 1, 0], A[..., 2, 1, 2], A[..., 2, 1, 3] = S[..., 2], -C[..., 2], robot.l3 * S[..., 2]
    A[..., 2, 2, 1] = 1.0
    # A4: α4 = −90°, λ4
    A[..., 3, 0, 0], A[..., 3, 0, 2] = C[..., 3], -S[..., 3]
    A[..., 3, 1, 0], A[..., 3, 1, 2] = S[..., 3], C[..., 3]
    A[..., 3, 2, 1], A[..., 3, 2, 3] = -1.0, robot.lambda4
    # A5: α5 = 90°
    A[..., 4, 0, 0], A[..., 4, 0, 2] = C[..., 4], S[..., 4]
    A[..., 4, 1, 0], A[..., 4, 1, 2] = S[..., 4], -C[..., 4]
    A[..., 4, 2, 1] = 1.0
    # A6: α6 = 0, λ6
    A[..., 5, 0, 0], A[..., 5, 0, 1] = C[..., 5], -S[..., 5]
    A[..., 5, 1, 0], A[..., 5, 1, 1] = S[..., 5], C[..., 5]
    A[..., 5, 2, 2], A[..., 5, 2, 3] = 1.0, robot.lambda6
    return A


def link_matrices_from_dh(robot: Robot, q: Any) -> np.ndarray:
    """A₁ … A₆ from the DH table of Fig. 2 through the generic `dh_transform` (..., 6, 4, 4)."""
    require_robot(robot, "link_matrices_from_dh (2.1a)")
    q = as_joint_array(q)
    t = robot.dh_table()
    return dh_transform(q + t["theta_offset"], t["d"], t["a"], t["cos_alpha"], t["sin_alpha"])


def _links_one(robot: Robot, S: list[float], C: list[float]) -> np.ndarray:
    """`_links` of one configuration from its sines and cosines: the same entries from the same
    products, on floats (each step of Section 5's iteration; numpy's cost per assignment into a
    (6, 4, 4) array is most of the time there).  (6, 4, 4)."""
    l1, l2, l3, lam1, lam4, lam6 = robot.l1, robot.l2, robot.l3, robot.lambda1, robot.lambda4, robot.lambda6
    S1, S2, S3, S4, S5, S6 = S
    C1, C2, C3, C4, C5, C6 = C
    bottom = [0.0, 0.0, 0.0, 1.0]
    return np.array([
        [[C1, 0.0, S1, l1 * C1], [S1, 0.0, -C1, l1 * S1], [0.0, 1.0, 0.0, lam1], bottom],    # A1
        [[-S2, -C2, 0.0, -l2 * S2], [C2, -S2, 0.0, l2 * C2], [0.0, 0.0, 1.0, 0.0], bottom],  # A2
        [[C3, 0.0, S3, l3 * C3], [S3, 0.0, -C3, l3 * S3], [0.0, 1.0, 0.0, 0.0], bottom],    # A3
        [[C4, 0.0, -S4, 0.0], [S4, 0.0, C4, 0.0], [0.0, -1.0, 0.0, lam4], bottom],          # A4
        [[C5, 0.0, S5, 0.0], [S5, 0.0, -C5, 0.0], [0.0, 1.0, 0.0, 0.0], bottom],            # A5
        [[C6, -S6, 0.0, 0.0], [S6, C6, 0.0, 0.0], [0.0, 0.0, 1.0, lam6], bottom],           # A6
    ])


def gripper_matrix(robot: Robot) -> np.ndarray:
    """E of Eq. (2.1b): frame 7 (gripper) in frame 6, a translation λ₇ along z₆.  (4, 4) [mm]."""
    require_robot(robot, "gripper_matrix (2.1b)")
    E = np.eye(4)
    E[2, 3] = robot.lambda7
    return E


def suffix_products(A: np.ndarray) -> np.ndarray:
    """ⁱ⁻¹Tₙ = Aᵢ ⋯ Aₙ for i = 1 … n, Eq. (2.2a), of link matrices A (..., n, 4, 4).

    Returns (..., n, 4, 4) whose entry i−1 is ⁱ⁻¹Tₙ.
    """
    T = np.empty_like(A)
    n = A.shape[-3]
    T[..., n - 1, :, :] = A[..., n - 1, :, :]
    for i in range(n - 2, -1, -1):  # over the 6 links, not over samples
        T[..., i, :, :] = A[..., i, :, :] @ T[..., i + 1, :, :]
    return T


def partial_chain(robot: Robot, q: Any, i: int) -> np.ndarray:
    """ⁱ⁻¹T₆ = Aᵢ Aᵢ₊₁ ⋯ A₆, Eq. (2.2a), 1 ≤ i ≤ 6.  q (..., 6) [rad] → (..., 4, 4) [mm]."""
    i = integer(i, "i", "an int in 1..6")
    if not 1 <= i <= N_JOINTS:
        raise ValueError(f"i must be in 1..6 (the chain ⁱ⁻¹T₆), got {i}")
    return _chain(robot, q, i, "partial_chain (2.2a)")


def _chain(robot: Robot, q: Any, i: int, what: str) -> np.ndarray:
    A = _links(robot, q, what)
    T = A[..., N_JOINTS - 1, :, :]
    for j in range(N_JOINTS - 2, i - 2, -1):
        T = A[..., j, :, :] @ T
    return T


def forward_kinematics(robot: Robot, q: Any) -> np.ndarray:
    """T₆ = A₁ ⋯ A₆ (2.2a with i = 1): frame 6 in the base frame 0.  (..., 6) → (..., 4, 4) [mm]."""
    return _chain(robot, q, 1, "forward_kinematics (2.2a)")


def gripper_pose(robot: Robot, q: Any) -> np.ndarray:
    """X = T₆ E: the gripper frame 7 in the base frame.  (..., 6) [rad] → (..., 4, 4) [mm]."""
    return _chain(robot, q, 1, "gripper_pose (2.2a), (2.1b)") @ gripper_matrix(robot)


def forward_kinematics_closed_form(robot: Robot, q: Any) -> np.ndarray:
    """T₆ as printed in Eq. (2.2b), entry by entry.  (..., 6) [rad] → (..., 4, 4) [mm]."""
    require_robot(robot, "forward_kinematics_closed_form (2.2b)")
    q = as_joint_array(q)
    S1, S2, S4, S5, S6 = (np.sin(q[..., k]) for k in (0, 1, 3, 4, 5))
    C1, C2, C4, C5, C6 = (np.cos(q[..., k]) for k in (0, 1, 3, 4, 5))
    S23, C23 = np.sin(q[..., 1] + q[..., 2]), np.cos(q[..., 1] + q[..., 2])
    l1, l2, l3 = robot.l1, robot.l2, robot.l3
    lam1, lam4, lam6 = robot.lambda1, robot.lambda4, robot.lambda6

    p = C4 * C5 * C6 - S4 * S6          # ³a₆ₓ
    m = -C4 * C5 * S6 - S4 * C6         # ³b₆ₓ
    u = S4 * C5 * C6 + C4 * S6          # ³a₆ᵧ
    w = -S4 * C5 * S6 + C4 * C6         # ³b₆ᵧ
    reach = -l2 * S2 - l3 * S23 + (lam4 + lam6 * C5) * C23 - lam6 * S23 * C4 * S5  # ¹d₆ₓ

    T = np.zeros(q.shape[:-1] + (4, 4))
    T[..., 0, 0] = C1 * (-S23 * p - C23 * S5 * C6) + S1 * u
    T[..., 1, 0] = S1 * (-S23 * p - C23 * S5 * C6) - C1 * u
    T[..., 2, 0] = C23 * p - S23 * S5 * C6
    T[..., 0, 1] = C1 * (-S23 * m + C23 * S5 * S6) + S1 * w
    T[..., 1, 1] = S1 * (-S23 * m + C23 * S5 * S6) - C1 * w
    T[..., 2, 1] = C23 * m + S23 * S5 * S6
    T[..., 0, 2] = C1 * (-S23 * C4 * S5 + C23 * C5) + S1 * S4 * S5
    T[..., 1, 2] = S1 * (-S23 * C4 * S5 + C23 * C5) - C1 * S4 * S5
    T[..., 2, 2] = C23 * C4 * S5 + S23 * C5
    T[..., 0, 3] = l1 * C1 + lam6 * S1 * S4 * S5 + reach * C1
    T[..., 1, 3] = l1 * S1 - lam6 * C1 * S4 * S5 + reach * S1
    T[..., 2, 3] = lam1 + l2 * C2 + (C4 * S5 * lam6 + l3) * C23 + (lam4 + lam6 * C5) * S23
    T[..., 3, 3] = 1.0
    return T
