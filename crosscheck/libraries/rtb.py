"""Robotics Toolbox for Python (Corke, `roboticstoolbox-python`) behind one interface: a standard-DH
`DHRobot` built from a `Robot`'s DH table (no URDF, no meshes, nothing downloaded), its FK, its
end-effector Jacobian `jacobe` (⁶J₆), its base-frame `jacob0` and its Yoshikawa `manipulability`.

Two model paths of the same DH table:

* ``dh``  — `DHRobot.fkine` and `DHRobot.jacobe` (Python: the link matrices Rz(θ) Tz(d) Tx(a) Rx(α) of
  (2.1a) and Paul's backward recursion, the general method (3.12)–(3.13));
* ``ets`` — the robot's elementary transform sequence `DHRobot.ets()` and its compiled
  `ETS.fkine` / `ETS.jacobe` (the toolbox's C extension), a second implementation.

Conventions converted here, once: the toolbox works in SI units, so the model is built in metres
(`units.metres`) and poses and Jacobians come back in mm (`units`); `jacobe` has rows [v; ω] in the
end-effector frame, which is ⁶J₆; `jacob0` has them in the base frame, ⁰J = diag(R₆, R₆) ⁶J₆;
`manipulability` is |det ⁰J| = |det ⁶J₆| (its square case, an LU determinant) in m³, returned in mm³.
Never touches `robot_descriptions` (the toolbox's downloading model loader).
`Capability.PATH_IK`: `ETS.ikine_LM` with Chan's, Wampler's and Sugihara's damping (`path_ik`),
poses converted to metres, q = θ'.
"""
from __future__ import annotations

import importlib.metadata
import math
from dataclasses import dataclass

import numpy as np
import roboticstoolbox as rtb

import ref_impl as ri
from ref_impl.robot import as_joint_array, require_robot

from ..tolerances import Bounds, float64_bounds
from ..units import MM_PER_M, metres, pose_to_metres, pose_to_mm, twist_jacobian_to_mm
from . import Adapter, Capability, PathIK, PathIKStep, Provider, path_inputs, path_tolerances

LIBRARY_NAME = "rtb"
VERSION = importlib.metadata.version("roboticstoolbox-python")
SPATIALMATH_VERSION = importlib.metadata.version("spatialmath-python")
#: The adapter's model paths (see the module docstring).
PATHS = ("dh", "ets")


def dh_robot(robot: ri.Robot) -> rtb.DHRobot:
    """A standard-DH `DHRobot` of the paper's table (Fig. 2) in metres: link i is
    `RevoluteDH(d=λ, a=l, alpha=atan2(sin α, cos α), offset=θ-offset)` with the θ' limits as qlim."""
    require_robot(robot, "the Robotics Toolbox DH model")
    t = robot.dh_table()
    links = [rtb.RevoluteDH(d=float(metres(t["d"][i])), a=float(metres(t["a"][i])),
                            alpha=math.atan2(t["sin_alpha"][i], t["cos_alpha"][i]), offset=float(t["theta_offset"][i]),
                            qlim=np.array(robot.limits[i]))
             for i in range(6)]
    return rtb.DHRobot(links, name=robot.name)


@dataclass
class Model:
    """A toolbox model of a `Robot` and the path its FK and ⁶J₆ take ("dh" or "ets")."""

    path: str
    robot: rtb.DHRobot

    def __post_init__(self) -> None:
        if self.path not in PATHS:
            raise ValueError(f"path must be one of {PATHS}, got {self.path!r}")
        self.ets = self.robot.ets()


def models(robot: ri.Robot) -> list[Model]:
    """Both paths of one `DHRobot` of `robot`."""
    m = dh_robot(robot)
    return [Model(path, m) for path in PATHS]


def _configurations(q) -> tuple[np.ndarray, tuple[int, ...]]:
    q = as_joint_array(q, "q")
    return q.reshape(-1, 6), q.shape[:-1]


def forward_kinematics(m: Model, q) -> np.ndarray:
    """T₆ of θ' (..., 6) [rad] → (..., 4, 4) [mm], batched by the toolbox."""
    flat, lead = _configurations(q)
    fk = m.robot.fkine if m.path == "dh" else m.ets.fkine
    T = np.asarray(fk(flat).A, dtype=np.float64).reshape(len(flat), 4, 4)
    return pose_to_mm(T).reshape(lead + (4, 4))


def jacobe(m: Model, q) -> np.ndarray:
    """`jacobe`: the Jacobian in the end-effector frame, ⁶J₆, θ' (..., 6) → (..., 6, 6), rows [v (mm); ω]."""
    flat, lead = _configurations(q)
    fn = m.robot.jacobe if m.path == "dh" else m.ets.jacobe
    J = np.stack([fn(qk) for qk in flat]) if len(flat) else np.zeros((0, 6, 6))   # one configuration per call
    return twist_jacobian_to_mm(J).reshape(lead + (6, 6))


def jacob0(m: Model, q) -> np.ndarray:
    """`jacob0`: the Jacobian in the base frame, diag(R₆, R₆) ⁶J₆, θ' (..., 6) → (..., 6, 6), v in mm."""
    flat, lead = _configurations(q)
    fn = m.robot.jacob0 if m.path == "dh" else m.ets.jacob0
    J = np.stack([fn(qk) for qk in flat]) if len(flat) else np.zeros((0, 6, 6))
    return twist_jacobian_to_mm(J).reshape(lead + (6, 6))


def manipulability(m: Model, q) -> np.ndarray:
    """Yoshikawa's manipulability √det(J Jᵀ) of the base-frame Jacobian, which for the square ⁰J the
    toolbox evaluates as |det ⁰J| (LU) = |det ⁶J₆|; it takes ⁰J from the ETS path (`ETS.jacob0`)
    whichever path `m` is.  θ' (..., 6) → (...) [mm³]."""
    flat, lead = _configurations(q)
    w = np.atleast_1d(np.asarray(m.robot.manipulability(flat, method="yoshikawa", axes="all"), dtype=np.float64))
    return (w * MM_PER_M ** 3).reshape(lead)


class RoboticsToolbox(Adapter):
    """The registry's adapter: a DH model of a `Robot`, its FK and `jacobe` on two paths (no URDF
    chains: the toolbox reads URDF files with their meshes; the adapter builds DH models only)."""

    name = LIBRARY_NAME
    title = "Robotics Toolbox"
    package = "roboticstoolbox-python"
    capabilities = frozenset({Capability.FK, Capability.JACOBIAN, Capability.PATH_IK})

    def versions(self) -> dict[str, str]:
        return {"roboticstoolbox-python": VERSION, "spatialmath-python": SPATIALMATH_VERSION}

    def reference_provider(self, robot: ri.Robot) -> Provider:
        return _provider(Model("ets", dh_robot(robot)), float64_bounds(robot.reach_mm))

    def providers(self, robot: ri.Robot) -> list[Provider]:
        bounds = float64_bounds(robot.reach_mm)
        return [_provider(m, bounds) for m in models(robot)]

    def path_ik(self, robot: ri.Robot, tol_mm: float, tol_rad: float) -> list[PathIK]:
        """`Capability.PATH_IK`: `ikine_LM` with Chan's, Wampler's and Sugihara's damping (`path_ik`)."""
        return path_ik(robot, tol_mm, tol_rad)


def _provider(m: Model, bounds: Bounds) -> Provider:
    return Provider(LIBRARY_NAME, f"{m.path}/jacobe", lambda q: forward_kinematics(m, q), lambda q: jacobe(m, q),
                    bounds)


LIBRARY = RoboticsToolbox()


# -- IK along a path: ikine_LM with Chan's, Wampler's and Sugihara's damping ------------------------

#: The damping gain k of each `ikine_LM` method, within the toolbox's own guide in the `ikine_LM`
#: docstring ("chan, k = 1.0 - 0.01, wampler, k = 0.01 - 0.0001, and sugihara, k = 0.1 - 0.0001"):
#: Chan at its default 1.0; Wampler and Sugihara at 10⁻³, inside their ranges, because at the
#: tolerance handed to them (½|e|² < ½·10⁻¹⁸) the upper ends need up to 629 iterations (Wampler 0.01)
#: or stop regular LINs after every search (Sugihara 0.1), measured on the catalogue's random LINs,
#: and the signature's single default k = 1.0 stops every via-point of a regular LIN for both.
LM_GAINS = {"chan": 1.0, "wampler": 1e-3, "sugihara": 1e-3}
#: Iterations per search: the toolbox's default.
LM_ILIMIT = 30
#: Searches per via-point (the first from the previous solution, then random restarts): 10, not the
#: toolbox's 100, for the report's CPU budget (a failing via-point costs slimit·ilimit iterations,
#: 38 s against 7 s for the catalogue).  Measured on every catalogue window: the two give the same
#: records except three wrist windows of abb_irb4600_60_205 by Sugihara, where a restart after the
#: 10th succeeds (so there 100 searches pass the via-point that 10 stop at).
LM_SLIMIT = 10
#: Joint limits enforced (the default: a converged solution outside qlim starts a new search), and
#: a fixed seed for the restarts, so that they are reproducible.
LM_SEED = 0


def path_ik(robot: ri.Robot, tol_mm: float, tol_rad: float) -> list[PathIK]:
    """`Capability.PATH_IK`: `ETS.ikine_LM` of the DH model's ETS, one `PathIK` per method
    (`LM_GAINS`), q0 the previous solution, tol on E = ½|e|² (e the angle-axis error, m and rad)
    set to ½·min(tol_mm [→ m], tol_rad)², so that E < tol bounds both errors by the tolerances."""
    tol_mm, tol_rad = path_tolerances(tol_mm, tol_rad)
    ets = dh_robot(robot).ets()
    tol_E = 0.5 * min(float(metres(tol_mm)), tol_rad) ** 2
    out = []
    for method, k in LM_GAINS.items():
        def solve(theta_prev, T6, method=method, k=k) -> PathIKStep:
            theta, T = path_inputs(theta_prev, T6)
            M = pose_to_metres(T)
            q, ok, it = [], [], []
            for q0, Tk in zip(theta, M):
                sol = ets.ikine_LM(Tk, q0=q0, ilimit=LM_ILIMIT, slimit=LM_SLIMIT, tol=tol_E, seed=LM_SEED,
                                   k=k, method=method)
                q.append(np.asarray(sol.q, dtype=np.float64))
                ok.append(bool(sol.success))
                it.append(int(sol.iterations))
            return PathIKStep(np.array(q), np.array(ok), np.array(it, dtype=np.int64))

        settings = (f"ikine_LM method {method!r}, k = {k:g}, ilimit {LM_ILIMIT}, slimit {LM_SLIMIT} (random "
                    f"restarts, seed {LM_SEED}), joint limits enforced, E = ½|e|² < {tol_E:.2g}")
        out.append(PathIK(LIBRARY_NAME, f"ikine_LM {method}", settings, True, solve))
    return out
