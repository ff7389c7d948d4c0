"""URDF written from a `Robot` (the paper's frames 0…7 as links), and a numpy reader of any serial
URDF chain, so that the general method (3.12)–(3.13) can run on robots outside the family.

Everything in a URDF is in metres; `units` converts.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

import ref_impl as ri
from ref_impl.robots import rpy_matrix

from .units import MM_PER_M, metres

#: Link names of the paper's frames in the generated URDF.
FRAME_LINKS = tuple(f"frame{i}" for i in range(8))
END_FRAME = "frame6"


def _num(x: float) -> str:
    """Shortest text that parses back to the same double."""
    return repr(float(x))


def _origin(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> str:
    return f'<origin xyz="{" ".join(map(_num, xyz))}" rpy="{" ".join(map(_num, rpy))}"/>'


def urdf_from_robot(robot: ri.Robot) -> str:
    """URDF of `robot` with links frame0 … frame7 at the paper's frames 0 … 7 (Fig. 2).

    Joint i turns link{i} about z of frame{i−1} (origin rpy (0, 0, θ-offset), so the URDF joint
    value is θ'ᵢ); a fixed joint places frame{i} at Trans_z(λᵢ) Trans_x(lᵢ) Rot_x(αᵢ) of link{i}.
    Joint limits are θ' limits [rad].  Lengths in metres.
    """
    t = robot.dh_table()
    alpha = np.arctan2(t["sin_alpha"], t["cos_alpha"])
    lim = robot.limits_array
    parts = [f'<robot name="{robot.name}">', '<link name="frame0"/>']
    for i in range(6):
        parts += [
            f'<link name="link{i + 1}"/>', f'<link name="frame{i + 1}"/>',
            f'<joint name="joint{i + 1}" type="revolute"><parent link="frame{i}"/><child link="link{i + 1}"/>'
            f'{_origin(rpy=(0.0, 0.0, t["theta_offset"][i]))}<axis xyz="0 0 1"/>'
            f'<limit lower="{_num(lim[i, 0])}" upper="{_num(lim[i, 1])}" effort="0" velocity="0"/></joint>',
            f'<joint name="dh{i + 1}" type="fixed"><parent link="link{i + 1}"/><child link="frame{i + 1}"/>'
            f'{_origin(xyz=metres([t["a"][i], 0.0, t["d"][i]]), rpy=(alpha[i], 0.0, 0.0))}</joint>',
        ]
    parts += ['<link name="frame7"/>',
              f'<joint name="gripper" type="fixed"><parent link="frame6"/><child link="frame7"/>'
              f'{_origin(xyz=metres([0.0, 0.0, robot.lambda7]))}</joint>', "</robot>"]
    return "\n".join(parts) + "\n"


@dataclass(frozen=True)
class SerialChain:
    """A serial chain read from a URDF: per moving joint its placement in the previous moving
    joint's frame (fixed joints folded in) and its unit axis, plus the fixed tip placement.

    ``placements`` (n, 4, 4) and ``tip`` (4, 4) have translations in mm.
    """

    joint_names: tuple[str, ...]
    placements: np.ndarray
    axes: np.ndarray
    tip: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    rpy: np.ndarray            # (k, 3) every origin rpy met on the way, as written [rad]
    xyz: np.ndarray            # (k, 3) every origin xyz met on the way, as written [m]

    @property
    def reach_mm(self) -> float:
        """Σ‖xyz‖ of the chain's origins [mm]: bounds |p| and every moment arm, like `Robot.reach_mm`."""
        return float(np.linalg.norm(self.xyz, axis=1).sum() * MM_PER_M)

    def link_matrices(self, q) -> np.ndarray:
        """Aᵢ = Rot(uᵢ, qᵢ) Pᵢ₊₁ (P after the last joint = tip), in the frame that joint i turns:
        T_tip = P₁ A₁ ⋯ Aₙ.  q (..., n) [rad] → (..., n, 4, 4) [mm]."""
        q = np.asarray(q, dtype=np.float64)
        n = len(self.joint_names)
        if q.shape[-1:] != (n,):
            raise ValueError(f"q must have shape (..., {n}) [rad], got {q.shape}")
        rot = ri.axis_angle_matrix(self.axes, q)
        following = np.concatenate([self.placements[1:], self.tip[None]], axis=0)
        return rot @ following

    def forward_kinematics(self, q) -> np.ndarray:
        """Tip pose in the root link frame, (..., 4, 4) [mm]."""
        return self.placements[0] @ ri.kinematics.suffix_products(self.link_matrices(q))[..., 0, :, :]

    def jacobian(self, q) -> np.ndarray:
        """Body Jacobian at the tip by the general method (3.12)–(3.13) with axes uᵢ, (..., 6, n)."""
        return ri.jacobian_from_links(self.link_matrices(q), axes=self.axes)


def _transform(origin) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    xyz = np.zeros(3)
    rpy = np.zeros(3)
    if origin is not None:
        if origin.get("xyz"):
            xyz = np.array([float(v) for v in origin.get("xyz").split()])
        if origin.get("rpy"):
            rpy = np.array([float(v) for v in origin.get("rpy").split()])
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(rpy)
    T[:3, 3] = xyz * MM_PER_M
    return T, xyz, rpy


def parse_serial_chain(urdf_text: str, tip: str, root: str | None = None) -> SerialChain:
    """The serial chain of a URDF from `root` (default: the root link) to the link `tip`.

    Revolute and continuous joints move; fixed joints are folded into placements; any other joint
    type on the path raises ValueError naming it.
    """
    tree = ET.fromstring(urdf_text)
    joints = {j.find("child").get("link"): j for j in tree.findall("joint")}
    links = {link.get("name") for link in tree.findall("link")}
    if tip not in links:
        raise ValueError(f"tip link {tip!r} is not in the URDF")
    path = []
    link = tip
    while link in joints and link != root:
        j = joints[link]
        path.append(j)
        link = j.find("parent").get("link")
    if root is not None and link != root:
        raise ValueError(f"link {root!r} is not an ancestor of {tip!r}")
    path.reverse()
    names, placements, axes, lower, upper, rpys, xyzs = [], [], [], [], [], [], []
    pending = np.eye(4)
    for j in path:
        T, xyz, rpy = _transform(j.find("origin"))
        rpys.append(rpy)
        xyzs.append(xyz)
        kind = j.get("type")
        if kind == "fixed":
            pending = pending @ T
            continue
        if kind not in ("revolute", "continuous"):
            raise ValueError(f"joint {j.get('name')!r} is {kind}: the general method here takes revolute joints only")
        axis_el = j.find("axis")
        u = np.array([float(v) for v in axis_el.get("xyz").split()]) if axis_el is not None else np.array([1.0, 0, 0])
        names.append(j.get("name"))
        placements.append(pending @ T)
        axes.append(u / np.linalg.norm(u))
        lim = j.find("limit")
        lo = float(lim.get("lower", -math.pi)) if lim is not None and kind == "revolute" else -math.pi
        hi = float(lim.get("upper", math.pi)) if lim is not None and kind == "revolute" else math.pi
        lower.append(lo)
        upper.append(hi)
        pending = np.eye(4)
    if not names:
        raise ValueError(f"no moving joint between the root and {tip!r}")
    return SerialChain(tuple(names), np.array(placements), np.array(axes), pending, np.array(lower),
                       np.array(upper), np.array(rpys), np.array(xyzs))


def urdf_from_vendor_chain(chain) -> str:
    """URDF of a catalogue vendor chain (ref_impl.robots.VendorChain) as its source gives it:
    links base_link, link_1 … link_6, tool0; metres."""
    parts = [f'<robot name="{chain.name}">', '<link name="base_link"/>']
    parent = "base_link"
    for i, j in enumerate(chain.joints):
        child = f"link_{i + 1}"
        parts += [f'<link name="{child}"/>',
                  f'<joint name="joint_{i + 1}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
                  f'{_origin(j.xyz, j.rpy)}<axis xyz="{" ".join(map(_num, j.axis))}"/>'
                  f'<limit lower="{_num(j.lower)}" upper="{_num(j.upper)}" effort="0" velocity="0"/></joint>']
        parent = child
    parts += ['<link name="tool0"/>',
              f'<joint name="tool0_joint" type="fixed"><parent link="{parent}"/><child link="tool0"/>'
              f'{_origin(chain.tip_xyz, chain.tip_rpy)}</joint>', "</robot>"]
    return "\n".join(parts) + "\n"
