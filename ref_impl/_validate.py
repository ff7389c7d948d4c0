"""The input gate of ref_impl: every public function checks its arguments here, and every message
names the argument, what was expected (with its unit) and what came.

Arguments are always (value, name[, unit]).  Type errors raise TypeError, wrong values ValueError;
nothing is clamped or normalised.  Two checks of homogeneous matrices, with two meanings:

- `check_rigid`: a rigid transform computed in float64 (robot data: `Robot.base`, `Robot.tool`,
  the link matrices of `jacobian_from_links`), orthonormal to its rounding, `RIGID_ATOL`;
- `check_pose`: a pose a user gives (the via-points, the end of a LIN), orthonormal to the digits it
  is written with, `POSE_ORTHO_ATOL` and `POSE_DET_ATOL`.

The gates that need the `Robot` class (`require_robot`, `as_joint_array`, `check_within_limits`)
live beside it in `ref_impl.robot`, which builds on this module.
"""
from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np

from .tolerances import POSE_DET_ATOL, POSE_ORTHO_ATOL, RIGID_ATOL


# -- scalars -------------------------------------------------------------------------------------

def real_scalar(value: Any, name: str, unit: str) -> float:
    """A real scalar (int, float or numpy scalar; not bool) as a float, ±inf and NaN kept; else
    TypeError, or ValueError for an int beyond the float range, naming the argument."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number [{unit}], got {type(value).__name__} {value!r}")
    try:
        return float(value)
    except OverflowError:
        raise ValueError(f"{name} must be within the float range [{unit}], got an integer of "
                         f"{int(value).bit_length()} bits") from None


def finite_scalar(value: Any, name: str, unit: str) -> float:
    """`real_scalar`, finite; else ValueError naming the argument."""
    value = real_scalar(value, name, unit)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite [{unit}], got {value}")
    return value


def positive_scalar(value: Any, name: str, unit: str = "") -> float:
    """A finite real number > 0 (TypeError for a non-number, ValueError otherwise)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a positive number{f' [{unit}]' if unit else ''}, got {type(value).__name__}")
    value = real_scalar(value, name, unit or "1")
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be finite and > 0, got {value}")
    return value


def nonnegative_scalar(value: Any, name: str, unit: str = "1") -> float:
    """A finite real number ≥ 0 (TypeError for a non-number, ValueError otherwise)."""
    value = real_scalar(value, name, unit)
    if not (math.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be finite and ≥ 0, got {value}")
    return value


def integer(value: Any, name: str, described: str = "an int") -> int:
    """An int (or numpy integer; not bool) as an int, else TypeError: "{name} must be {described}"."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be {described}, got {type(value).__name__} {value!r}")
    return int(value)


def check_bool(value: Any, name: str) -> bool:
    """True or False (or a numpy bool), else TypeError naming the argument."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__} {value!r}")
    return bool(value)


# -- arrays --------------------------------------------------------------------------------------

def real_array(x: Any, name: str, described: str) -> np.ndarray:
    """float64 array of x (x itself if it is a float64 ndarray), else TypeError naming the
    argument: x is not numeric (str, bool, complex, object, ragged).  `described` completes
    "{name} must be …", e.g. "a real array [mm]".  Finiteness is the caller's check."""
    if isinstance(x, np.ndarray) and x.dtype.kind in "fiu":
        return x.astype(np.float64, copy=False)
    try:
        arr = np.asarray(x)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be {described}, got {x!r}") from exc
    if arr.dtype.kind not in "fiu":
        raise TypeError(f"{name} must be {described}, got dtype {arr.dtype} ({type(x).__name__})")
    return arr.astype(np.float64)


def check_finite(arr: np.ndarray, name: str, unit: str = "") -> np.ndarray:
    """arr, or ValueError naming the argument and the index of its first NaN or ±inf."""
    if not np.isfinite(arr).all():
        idx = first_index(~np.isfinite(arr))
        raise ValueError(f"{name} must be finite{f' [{unit}]' if unit else ''}, got {arr[idx]} at index {idx}")
    return arr


def as_real_array(x: Any, name: str, unit: str) -> np.ndarray:
    """float64 array of the real, finite x, else TypeError (not numeric: str, bool, complex, object,
    ragged) or ValueError (NaN or ±inf, with the index of the first), naming the argument."""
    return check_finite(real_array(x, name, f"a real array [{unit}]"), name, unit)


def first_index(mask: np.ndarray) -> tuple[int, ...]:
    """The index of the first True entry of mask (() for a 0-d mask)."""
    return tuple(int(i) for i in np.argwhere(mask)[0]) if mask.ndim else ()


def _at(idx: tuple[int, ...]) -> str:
    return f" at index {idx}" if idx else ""


def _indexed(name: str, idx: tuple[int, ...]) -> str:
    return f"{name}[{', '.join(str(i) for i in idx)}]" if idx else name


# -- rigid transforms and poses ------------------------------------------------------------------

def _rotation_defects(T: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(last row not exactly [0, 0, 0, 1], max |RᵀR − I|, det R) of every matrix of T (..., 4, 4),
    each (...), from the entries one by one: no (..., 3, 3) temporaries, the same products whatever
    the batch.  Huge entries give inf, which every bound refuses."""
    batch = T.shape[:-2]
    F = np.ascontiguousarray(T.reshape(-1, 16).T)   # entry (i, j) of every matrix is row 4i + j
    r = [[F[4 * i + j] for j in range(4)] for i in range(4)]
    last = (r[3][0] != 0) | (r[3][1] != 0) | (r[3][2] != 0) | (r[3][3] != 1)
    defect = np.zeros(F.shape[1])
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(3):                          # (RᵀR)ᵢⱼ = column i · column j
            for j in range(i, 3):
                g = r[0][i] * r[0][j] + r[1][i] * r[1][j] + r[2][i] * r[2][j] - (1.0 if i == j else 0.0)
                np.maximum(defect, np.abs(g), out=defect)
        det = (r[0][0] * (r[1][1] * r[2][2] - r[2][1] * r[1][2]) - r[1][0] * (r[0][1] * r[2][2] - r[2][1] * r[0][2])
               + r[2][0] * (r[0][1] * r[1][2] - r[1][1] * r[0][2]))
    return last.reshape(batch), defect.reshape(batch), det.reshape(batch)


def check_rigid(T: np.ndarray, name: str) -> np.ndarray:
    """Return T (..., 4, 4), real and finite, if every matrix is a rigid transform computed in
    float64, else raise ValueError naming `name` and the index of the first that is not: last row
    exactly [0, 0, 0, 1], rotation block R orthonormal within `RIGID_ATOL` (max |RᵀR − I|) and
    det R = +1 (not a mirror; orthonormal within RIGID_ATOL, det R is ±1 within 1.5·RIGID_ATOL)."""
    last, defect, det = _rotation_defects(T)
    if np.any(last):
        idx = first_index(last)
        raise ValueError(f"{name} must have last row [0, 0, 0, 1]{_at(idx)}, got {T[idx][3].tolist()}")
    bad = ~(defect <= RIGID_ATOL)
    if np.any(bad):
        idx = first_index(bad)
        raise ValueError(f"{name} must be a rigid transform: its rotation block{_at(idx)} is not orthonormal, "
                         f"max |RᵀR − I| = {defect[idx]:.3g} > RIGID_ATOL = {RIGID_ATOL:.3g} (scaled, skewed, "
                         "or rounded to a few digits?)")
    bad = det < 0
    if np.any(bad):
        idx = first_index(bad)
        raise ValueError(f"{name} must be a rigid transform: its rotation block{_at(idx)} is a mirror "
                         f"(det R = {det[idx]:.6g}), not a rotation (det +1)")
    return T


def check_pose(P: np.ndarray, name: str) -> np.ndarray:
    """Return the float64 poses P (..., 4, 4) [mm] if every one is a rigid transform to the digits
    it is written with, else raise ValueError naming the first entry that is not, as name[i, j]:
    finite, rotation orthonormal (max |RᵀR − I| ≤ POSE_ORTHO_ATOL) with det within POSE_DET_ATOL
    of +1, last row exactly [0, 0, 0, 1]."""
    finite = np.all(np.isfinite(P), axis=(-2, -1))
    if not np.all(finite):
        i = first_index(~finite)
        raise ValueError(f"{_indexed(name, i)} must be finite, got {P[i].tolist()}")
    last, ortho, det = _rotation_defects(P)
    for bad, what in ((~(ortho <= POSE_ORTHO_ATOL),              # NaN (from overflow) is refused too
                       lambda i: f"rotation is not orthonormal: max |RᵀR − I| = {ortho[i]:.3g} > "
                                 f"POSE_ORTHO_ATOL = {POSE_ORTHO_ATOL:g}"),
                      (~(np.abs(det - 1) <= POSE_DET_ATOL),
                       lambda i: f"rotation has det {det[i]:.6g}, not +1 (a mirror)" if det[i] < 0 else
                                 f"rotation has det {det[i]:.12g}, not +1 within POSE_DET_ATOL = {POSE_DET_ATOL:g}"),
                      (last, lambda i: f"last row must be [0, 0, 0, 1], got {P[i][3].tolist()}")):
        if np.any(bad):
            i = first_index(bad)
            raise ValueError(f"{_indexed(name, i)} must be a rigid transform [mm]: {what(i)}")
    return P


def as_pose(pose: Any, name: str) -> np.ndarray:
    """One pose: float64 (4, 4) [mm], a rigid transform (`check_pose`)."""
    P = real_array(pose, name, "a real array (4, 4) [mm]")
    if P.shape != (4, 4):
        raise ValueError(f"{name} must be a (4, 4) homogeneous matrix [mm], got shape {P.shape}")
    return check_pose(P, name)


def poses_array(poses: Any, name: str, batch_ndim: int = 1) -> np.ndarray:
    """The type and shape half of `as_poses`: float64 (…, n, 4, 4) with `batch_ndim` leading
    axes, n ≥ 1 (not yet checked to be rigid)."""
    expected = "(" + "m, " * (batch_ndim - 1) + "n, 4, 4) [mm]"
    P = real_array(poses, name, f"a real array {expected}")
    if P.ndim != batch_ndim + 2 or P.shape[-2:] != (4, 4):
        raise ValueError(f"{name} must have shape {expected}, got {P.shape}")
    if P.shape[-3] == 0:
        raise ValueError(f"{name} must hold at least one via-point, got shape {P.shape}")
    return P


def as_poses(poses: Any, name: str, batch_ndim: int = 1) -> np.ndarray:
    """The via-points gate: float64 (…, n, 4, 4) with `batch_ndim` leading axes (1: (n, 4, 4)),
    n ≥ 1, each a rigid transform (`check_pose`, naming the first bad index)."""
    return check_pose(poses_array(poses, name, batch_ndim), name)


def check_unit_vectors(u: np.ndarray, name: str) -> np.ndarray:
    """Return u (..., 3) if every vector has length 1 within `RIGID_ATOL`, else ValueError naming
    `name` and the index of the first (a zero or unnormalised axis is refused, not normalised)."""
    norm = np.linalg.norm(u, axis=-1)
    bad = np.abs(norm - 1.0) > RIGID_ATOL
    if np.any(bad):
        idx = first_index(bad)
        raise ValueError(f"{name} must be unit vectors (| |u| − 1 | ≤ RIGID_ATOL = {RIGID_ATOL:.3g}), got "
                         f"|u| = {norm[idx]:.17g}{_at(idx)}; normalise it yourself if that is what you meant")
    return u
