"""pytorch-kinematics behind one interface: chains of a `Robot`, FK, its own Jacobian and a true
autodiff Jacobian, all batched over samples, float64 on the CPU.

Conventions converted here, once: metres → mm (`units`); the library's `jacobian()` is expressed
in the base frame (v of the end-effector point, ω), rotated here into frame 6 by Rᵀ.
Known limitation, measured not hidden: pytorch-kinematics 0.10 parses URDF origins as float32
(`urdf.py`: `torch.tensor(origin.rpy, dtype=torch.float32)`, and `Transform3d(pos=xyz)` in float32),
so a chain built from a URDF keeps rounded joint origins after `.to(torch.float64)`.
`chain_exact` builds the chain from its Frame/Joint classes in float64 instead.
`Capability.PATH_IK`: the library's `PseudoInverseIK` on `chain_exact`, warm-started (`path_ik`).
"""
from __future__ import annotations

import contextlib
import io
from dataclasses import dataclass

import numpy as np
import pytorch_kinematics as pk
import torch

import ref_impl as ri

from ..tolerances import Bounds, float32_origin_bounds, float64_bounds
from ..units import metres, pose_to_metres, pose_to_mm, twist_jacobian_to_mm
from ..urdf import END_FRAME, SerialChain, parse_serial_chain, urdf_from_robot
from . import Adapter, Capability, PathIK, PathIKStep, Provider, UnreadableDescription, path_inputs, path_tolerances

LIBRARY_NAME = "pytorch_kinematics"
#: What the URDF parser printed, by end link (unknown tags it skips), kept rather than shown.
parser_notes: dict[str, str] = {}
VERSION = getattr(pk, "__version__", "0.10.0")
DTYPE = torch.float64


@dataclass
class Chain:
    """A float64 serial chain and how it was built: "urdf" (the library's parser) or "exact"."""

    path: str
    chain: pk.SerialChain

    @property
    def end_index(self) -> int:
        return self.chain._serial_eef_frame_idx


def chain_from_urdf(urdf_text: str, end_link: str = END_FRAME, path: str = "urdf") -> Chain:
    """The library's URDF parser, then `.to(float64)` (origins stay float32-rounded).  The parser
    prints a line per URDF tag it does not model (transmissions, dynamics); those go to `parser_notes`."""
    notes = io.StringIO()
    with contextlib.redirect_stdout(notes), contextlib.redirect_stderr(notes):
        chain = pk.build_serial_chain_from_urdf(urdf_text.encode("utf-8"), end_link)   # lxml wants bytes
    parser_notes[end_link] = notes.getvalue()
    return Chain(path, chain.to(dtype=DTYPE))


def _transform(T_mm: np.ndarray) -> pk.Transform3d:
    return pk.Transform3d(matrix=torch.tensor(pose_to_metres(T_mm), dtype=DTYPE).unsqueeze(0), dtype=DTYPE)


def chain_from_placements(placements: np.ndarray, axes: np.ndarray, tip: np.ndarray, end_link: str = END_FRAME,
                          path: str = "exact") -> Chain:
    """Built from Frame/Joint objects in float64, no parser: joint i sits at placements[i] (4x4, mm)
    in the previous joint's frame and turns about axes[i]; `tip` (4x4, mm) places the end link."""
    root = pk.Frame(f"{end_link}/root", link=pk.Link(f"{end_link}/root"), joint=pk.Joint(dtype=DTYPE))
    parent = root
    for i, (P, u) in enumerate(zip(placements, axes)):
        joint = pk.Joint(f"joint{i + 1}", offset=_transform(P), joint_type="revolute", axis=tuple(u), dtype=DTYPE)
        name = f"{end_link}/moving{i + 1}"          # never the end link's own name (a file may call it link6)
        frame = pk.Frame(name, link=pk.Link(name), joint=joint)
        parent.add_child(frame)
        parent = frame
    end = pk.Frame(end_link, link=pk.Link(end_link),
                   joint=pk.Joint("tip", offset=_transform(tip), joint_type="fixed", dtype=DTYPE))
    parent.add_child(end)
    return Chain(path, pk.SerialChain(pk.Chain(root, dtype=DTYPE), end_link, dtype=DTYPE))


def chain_exact(robot: ri.Robot) -> Chain:
    """`chain_from_placements` of the DH table: joint i at Trans_z(λᵢ₋₁) Trans_x(lᵢ₋₁) Rot_x(αᵢ₋₁)
    Rot_z(θ-offsetᵢ) of the previous joint, axis z; frame 6 at Trans_z(λ₆)."""
    t = robot.dh_table()
    fixed = [np.eye(4)]
    for i in range(6):
        ca, sa = t["cos_alpha"][i], t["sin_alpha"][i]
        fixed.append(np.array([[1.0, 0, 0, t["a"][i]], [0, ca, -sa, 0], [0, sa, ca, t["d"][i]], [0, 0, 0, 1]]))
    placements = []
    for i in range(6):
        c, s = np.cos(t["theta_offset"][i]), np.sin(t["theta_offset"][i])
        placements.append(fixed[i] @ np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1]]))
    return chain_from_placements(np.array(placements), np.tile([0.0, 0.0, 1.0], (6, 1)), fixed[6])


def chains(robot: ri.Robot) -> list[Chain]:
    """Both chain paths of `robot`: the library's URDF parser and the exact float64 build."""
    return [chain_from_urdf(urdf_from_robot(robot)), chain_exact(robot)]


#: Threads torch may use inside the adapter's batched calls: one.  The batches here are small
#: (≤ 10⁴ samples of 6×6), where torch's intra-op threads cost more than they save on two cores
#: (measured: an autodiff Jacobian of 500 samples 16× slower with two threads under load than with one),
#: and one thread makes the reductions' order, and so the last bits, independent of the machine.
TORCH_THREADS = 1


@contextlib.contextmanager
def _threads(n: int = TORCH_THREADS):
    previous = torch.get_num_threads()
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(previous)


def _tensor(q) -> torch.Tensor:
    return torch.as_tensor(np.atleast_2d(np.asarray(q, dtype=np.float64)), dtype=DTYPE)


def _fk_tensor(c: Chain, th: torch.Tensor) -> torch.Tensor:
    return c.chain.forward_kinematics_tensor(th, analytical_grad=False)[c.end_index]


def forward_kinematics(c: Chain, q) -> np.ndarray:
    """End-frame pose, q (N, n) [rad] → (N, 4, 4) [mm], batched."""
    with torch.no_grad(), _threads():
        return pose_to_mm(_fk_tensor(c, _tensor(q)).numpy())


def jacobian_library(c: Chain, q) -> np.ndarray:
    """The library's `jacobian()` (base frame, at the end point) rotated into the end frame:
    [Rᵀv; Rᵀω].  q (N, n) → (N, 6, n), v in mm."""
    with torch.no_grad(), _threads():
        th = _tensor(q)
        J, T = c.chain.jacobian(th, ret_eef_pose=True)
        Rt = T[:, :3, :3].transpose(1, 2)
        body = torch.cat([Rt @ J[:, :3, :], Rt @ J[:, 3:, :]], dim=1)
    return twist_jacobian_to_mm(body.numpy())


def jacobian_autodiff(c: Chain, q) -> np.ndarray:
    """True autodiff body Jacobian through `forward_kinematics_tensor(analytical_grad=False)`, by
    reverse mode on the body twist of Σ_samples T with R₀ = R(θ) held constant: v = R₀ᵀ ∂p/∂θ and
    ω = vee of the skew part of R₀ᵀ ∂R/∂θ (R₀ᵀ∂R/∂θ is skew at θ).  Samples are independent, so the
    gradient of the sum holds each sample's own derivative; six outputs, not the sixteen of T.
    q (N, n) → (N, 6, n), v in mm."""
    th = _tensor(q)
    with torch.no_grad(), _threads():
        Rt = _fk_tensor(c, th)[:, :3, :3].transpose(1, 2)                     # R₀ᵀ (N, 3, 3)

    def summed_twist(x: torch.Tensor) -> torch.Tensor:
        T = _fk_tensor(c, x)
        v = (Rt @ T[:, :3, 3:4])[..., 0]
        W = Rt @ T[:, :3, :3]
        w = 0.5 * torch.stack([W[:, 2, 1] - W[:, 1, 2], W[:, 0, 2] - W[:, 2, 0], W[:, 1, 0] - W[:, 0, 1]], -1)
        return torch.cat([v, w], dim=-1).sum(dim=0)                           # (6,)

    with _threads():        # six reverse passes, one per output: about 3× faster than vmap's batched one
        J = torch.autograd.functional.jacobian(summed_twist, th)                   # (6, N, n)
    return twist_jacobian_to_mm(J.permute(1, 0, 2).detach().numpy())


class PytorchKinematics(Adapter):
    """The registry's adapter: per chain (the URDF parser's, float32 origins; and the exact float64
    build) its `jacobian()` and an autodiff Jacobian of its FK."""

    name = LIBRARY_NAME
    title = "pytorch-kinematics"
    package = "pytorch-kinematics"
    capabilities = frozenset({Capability.FK, Capability.JACOBIAN, Capability.AUTODIFF, Capability.URDF,
                              Capability.PATH_IK})

    def versions(self) -> dict[str, str]:
        return {"torch": torch.__version__, "pytorch-kinematics": VERSION}

    def reference_provider(self, robot: ri.Robot) -> Provider:
        return _providers([chain_exact(robot)], float64_bounds(robot.reach_mm), None)[1]     # exact/autodiff

    def providers(self, robot: ri.Robot) -> list[Provider]:
        urdf = urdf_from_robot(robot)
        parsed = parse_serial_chain(urdf, END_FRAME)
        return _providers([chain_from_urdf(urdf), chain_exact(robot)], float64_bounds(robot.reach_mm),
                          float32_origin_bounds(parsed.rpy, parsed.xyz, robot.reach_mm))

    def chain_providers(self, urdf_text: str, tip: str, chain: SerialChain) -> list[Provider]:
        try:                            # its parser (lxml, then its own tree walk) raises these
            parsed = chain_from_urdf(urdf_text, tip)
        except (ValueError, KeyError, IndexError) as exc:
            raise UnreadableDescription(LIBRARY_NAME, f"{type(exc).__name__}: {exc}") from None
        chains = [parsed, chain_from_placements(chain.placements, chain.axes, chain.tip, tip)]
        return _providers(chains, float64_bounds(chain.reach_mm),
                          float32_origin_bounds(chain.rpy, chain.xyz, chain.reach_mm))

    def path_ik(self, robot: ri.Robot, tol_mm: float, tol_rad: float) -> list[PathIK]:
        """`Capability.PATH_IK`: the library's `PseudoInverseIK`, warm-started (`path_ik`)."""
        return path_ik(robot, tol_mm, tol_rad)


def _providers(chains: list[Chain], f64: Bounds, f32: Bounds) -> list[Provider]:
    """Per chain its `jacobian()` and the autodiff Jacobian; URDF-parsed chains get the float32 bound."""
    out = []
    for c in chains:
        bounds = f32 if c.path == "urdf" else f64
        fk = lambda q, c=c: forward_kinematics(c, q)
        out.append(Provider(LIBRARY_NAME, f"{c.path}/jacobian()", fk, lambda q, c=c: jacobian_library(c, q), bounds))
        out.append(Provider(LIBRARY_NAME, f"{c.path}/autodiff", fk, lambda q, c=c: jacobian_autodiff(c, q), bounds))
    return out


LIBRARY = PytorchKinematics()


# -- IK along a path: the library's PseudoInverseIK ------------------------------------------------

def path_ik(robot: ri.Robot, tol_mm: float, tol_rad: float) -> list[PathIK]:
    """`Capability.PATH_IK`: `pytorch_kinematics.PseudoInverseIK` on the exact float64 chain with
    the library's defaults (pytorch-kinematics 0.10: max_iterations 50, lr 1, regularlization 1e-9
    added to JJᵀ, lm_damping 0.1·‖dx‖², early_stopping_no_improvement "any" with patience 2; the
    chain has no joint limits, so `enforce_joint_limits` does nothing), pos_tolerance = tol_mm [→ m],
    rot_tolerance = tol_rad.

    Warm start: one retry per problem (num_retries 1), its initial configuration the previous
    solution: built with retry_configs (1, 6), then `initial_config` set to (m, 1, 6), the
    per-problem shape its `solve` accepts ("initial_config must have shape (M, num_retries, DOF)").
    The m problems of one call share the iteration loop (it runs until none remains), so a problem
    that stalls keeps being stepped while another is still converging: a batch property of the
    library, reported as it is."""
    tol_mm, tol_rad = path_tolerances(tol_mm, tol_rad)
    c = chain_exact(robot)
    pos_tol = float(metres(tol_mm))

    def solve(theta_prev, T6) -> PathIKStep:
        theta, T = path_inputs(theta_prev, T6)
        M = pose_to_metres(T)
        with torch.no_grad(), _threads():
            q0 = torch.as_tensor(theta, dtype=DTYPE)
            solver = pk.PseudoInverseIK(c.chain, retry_configs=q0[:1].clone(), pos_tolerance=pos_tol,
                                        rot_tolerance=tol_rad)
            solver.initial_config = q0.reshape(len(theta), 1, 6).clone()
            sol = solver.solve(pk.Transform3d(matrix=torch.as_tensor(M, dtype=DTYPE), dtype=DTYPE))
            q = sol.solutions[:, 0, :].numpy().astype(np.float64)
            ok = sol.converged[:, 0].numpy().astype(bool)
        return PathIKStep(q, ok, np.full(len(theta), int(sol.iterations), dtype=np.int64))

    settings = ("PseudoInverseIK, the library's defaults (50 iterations, lr 1, regularisation 1e-9, "
                f"lm_damping 0.1·‖dx‖²), pos_tolerance {pos_tol:.2g} m, rot_tolerance {tol_rad:.2g} rad, "
                "one retry warm-started from the previous solution")
    return [PathIK(LIBRARY_NAME, "PseudoInverseIK", settings, True, solve)]
