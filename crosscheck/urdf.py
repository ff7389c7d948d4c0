"""URDF written from a `Robot` (the paper's frames 0…7 as links), and a numpy reader of any serial
URDF chain, so that the general method (3.12)–(3.13) can run on robots outside the family.

`read_urdf` validates the kinematic tree (well-formed XML, unique names, every parent defined, no
loop, one root, finite numbers) and raises `UrdfError` (a ValueError), one line, for bad input, with
the line of the element where it has one; the XML is read by `crosscheck.safexml` (no DTD, no
entity, bounded size and depth), and every step is linear in the number of links and joints;
`UrdfModel.path` finds the joints between two links; `serial_chain` folds them into a `SerialChain`.

Everything in a URDF is in metres; `units` converts.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

import ref_impl as ri
from ref_impl._validate import as_real_array
from ref_impl.robots import rpy_matrix

from . import safexml
from .limits import MAX_LINKS, listed, shown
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
        T_tip = P₁ A₁ ⋯ Aₙ.  q (..., n) [rad] → (..., n, 4, 4) [mm]; q is read by ref_impl's gate (real,
        finite: a str, bool or complex q is a TypeError, as for `ref_impl.forward_kinematics`)."""
        q = as_real_array(q, "q", "rad")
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


class UrdfError(ValueError):
    """A URDF that cannot be read as a kinematic tree (bad input): malformed XML, a loop, a missing
    parent, duplicated names, non-finite numbers, unknown frames.  `line`: the line of the element
    concerned in the text read (None where there is none); the message does not repeat it."""

    def __init__(self, message: str, line: int | None = None):
        super().__init__(message)
        self.line = line


#: Largest |axis component| whose squared norm float64 holds (√(1.8·10³⁰⁸) ≈ 1.3·10¹⁵⁴, with margin):
#: a larger axis would normalise to zero or NaN.
AXIS_COMPONENT_MAX = 1e150


def _names(names) -> str:
    """A few names and the count of all (a message never lists every link of a large file)."""
    return listed(names)


#: The joint types of the URDF specification.
JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")


@dataclass(frozen=True)
class Joint:
    """One <joint> of a URDF: origin (xyz [m], rpy [rad]) in the parent link, unit axis, limits
    [rad or m] as written (None where the file gives none), the joint it mimics, if any, and the
    precision each rpy angle is written with (`written_half_unit`)."""

    name: str
    kind: str
    parent: str
    child: str
    xyz: np.ndarray
    rpy: np.ndarray
    axis: np.ndarray
    lower: float | None
    upper: float | None
    has_limit: bool
    mimic: str | None = None
    multiplier: float = 1.0
    offset: float = 0.0
    rpy_half_unit: np.ndarray = field(default_factory=lambda: np.zeros(3))   # [rad], 0: written exactly

    @property
    def origin(self) -> np.ndarray:
        """The origin as a 4x4 transform [mm]."""
        T = np.eye(4)
        T[:3, :3] = rpy_matrix(self.rpy)
        T[:3, 3] = self.xyz * MM_PER_M
        return T


@dataclass(frozen=True)
class UrdfModel:
    """The kinematic tree of a URDF (links and joints, validated by `read_urdf`)."""

    name: str
    links: tuple[str, ...]
    joints: tuple[Joint, ...]
    root: str

    @cached_property
    def parent_joint(self) -> dict[str, Joint]:
        return {j.child: j for j in self.joints}

    @cached_property
    def _children(self) -> dict[str, list[Joint]]:
        out: dict[str, list[Joint]] = {}
        for j in self.joints:
            out.setdefault(j.parent, []).append(j)
        return out

    @cached_property
    def _link_set(self) -> frozenset[str]:
        return frozenset(self.links)

    def children(self, link: str) -> list[Joint]:
        return list(self._children.get(link, ()))

    def check_link(self, link: str, what: str) -> str:
        if not isinstance(link, str):
            raise UrdfError(f"{what} must be a link name, got {type(link).__name__} {link!r}")
        if link not in self._link_set:
            raise UrdfError(f"{what} {shown(link)} is not a link of {shown(self.name)} (links: {_names(self.links)})")
        return link

    def leaves(self, below: str | None = None) -> list[str]:
        """Links without children (under `below`, default the root), in document order."""
        below = self.root if below is None else below
        under = set(self.subtree(below))
        return [link for link in self.links if link in under and link not in self._children]

    def subtree(self, link: str) -> list[str]:
        out, todo = [], [link]
        while todo:
            x = todo.pop()
            out.append(x)
            todo += [j.child for j in self._children.get(x, ())]
        return out

    def path(self, base: str, tip: str) -> tuple[Joint, ...]:
        """The joints from link `base` down to link `tip`; UrdfError if `tip` is not below `base`."""
        self.check_link(base, "base")
        self.check_link(tip, "tip")
        up = self.parent_joint
        out, link = [], tip
        while link != base:
            if link not in up:
                raise UrdfError(f"tip {shown(tip)} is not below base {shown(base)} in {shown(self.name)}")
            out.append(up[link])
            link = up[link].parent
        return tuple(reversed(out))


def _floats(text: str | None, n: int, what: str, default: tuple[float, ...], line: int | None = None) -> np.ndarray:
    if text is None:
        return np.array(default, dtype=np.float64)
    try:
        values = [float(x) for x in text.split()]
    except ValueError:
        raise UrdfError(f"{what} must be {n} numbers, got {shown(text)}", line) from None
    if len(values) != n:
        raise UrdfError(f"{what} must be {n} numbers, got {shown(text)}", line)
    if not all(map(math.isfinite, values)):
        raise UrdfError(f"{what} has a non-finite number: {shown(text)}", line)
    return np.array(values, dtype=np.float64)


def written_half_unit(token: str) -> float:
    """Half a unit in the last digit a number is written with: '1.5708' → 5e-5, '3.1416e0' → 5e-5,
    '-0.25' → 5e-3.  0 for a number written exactly: an integer ('0', '-1') or a zero ('0.0')."""
    mantissa, _, exponent = token.strip().lower().partition("e")
    if "." not in mantissa or float(token) == 0.0:
        return 0.0
    decimals = len(mantissa.split(".", 1)[1])
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def _half_units(text: str | None, n: int) -> np.ndarray:
    """`written_half_unit` of each of the n numbers of a (validated) attribute; zeros if absent."""
    return np.zeros(n) if text is None else np.array([written_half_unit(x) for x in text.split()])


def _float(text: str | None, what: str, line: int | None = None) -> float | None:
    if text is None:
        return None
    return float(_floats(text, 1, what, (), line)[0])


def _joint(el, index: int, line: int | None = None) -> Joint:
    name = el.get("name")
    if not name:
        raise UrdfError(f"joint #{index + 1} has no name", line)
    kind = el.get("type")
    label = f"joint {shown(name)}"
    if kind not in JOINT_TYPES:
        raise UrdfError(f"{label} has type {shown(kind)}; a URDF joint is one of {', '.join(JOINT_TYPES)}", line)
    links = []
    for tag in ("parent", "child"):
        found = el.find(tag)
        if found is None or not found.get("link"):
            raise UrdfError(f"{label} has no <{tag} link=...>", line)
        links.append(found.get("link"))
    origin = el.find("origin")
    xyz = _floats(origin.get("xyz") if origin is not None else None, 3, f"{label}: origin xyz", (0.0,) * 3, line)
    rpy = _floats(origin.get("rpy") if origin is not None else None, 3, f"{label}: origin rpy", (0.0,) * 3, line)
    axis_el = el.find("axis")
    axis = _floats(axis_el.get("xyz") if axis_el is not None else None, 3, f"{label}: axis", (1.0, 0.0, 0.0), line)
    if np.abs(axis).max() > AXIS_COMPONENT_MAX:
        raise UrdfError(f"{label}: axis {shown(axis_el.get('xyz'))} has a component beyond ±{AXIS_COMPONENT_MAX:g} "
                        "(AXIS_COMPONENT_MAX): its length overflows float64", line)
    norm = float(np.linalg.norm(axis))
    if kind not in ("fixed", "floating") and norm == 0:
        raise UrdfError(f"{label}: axis {shown(axis_el.get('xyz'))} has zero length", line)
    lim = el.find("limit")
    lower = _float(lim.get("lower"), f"{label}: limit lower", line) if lim is not None else None
    upper = _float(lim.get("upper"), f"{label}: limit upper", line) if lim is not None else None
    if lower is not None and upper is not None and lower > upper:
        raise UrdfError(f"{label}: limit lower {lower:g} > upper {upper:g}", line)
    mimic = el.find("mimic")
    mimicked = None
    multiplier, offset = 1.0, 0.0
    if mimic is not None:
        mimicked = mimic.get("joint")
        if not mimicked:
            raise UrdfError(f"{label}: <mimic> names no joint", line)
        multiplier = _float(mimic.get("multiplier"), f"{label}: mimic multiplier", line) or 1.0
        offset = _float(mimic.get("offset"), f"{label}: mimic offset", line) or 0.0
    return Joint(name, kind, links[0], links[1], xyz, rpy, axis / norm if norm else axis, lower, upper,
                 lim is not None, mimicked, multiplier, offset,
                 _half_units(origin.get("rpy") if origin is not None else None, 3))


def read_urdf(urdf_text: str, label: str = "text") -> UrdfModel:
    """Read and validate the kinematic tree of a URDF.  UrdfError, one line, for: malformed or refused
    XML (`crosscheck.safexml`: a DTD, an entity, beyond its size, depth or element count), more
    than MAX_LINKS links or joints, a root element other than <robot>, links without names or defined
    twice, joints without names or defined twice, an unknown joint type, a parent or child link that
    is not defined, a link with two parent joints, a loop, more than one root link, numbers that do
    not parse or are not finite, a zero (or overflowing) axis, lower > upper, a mimic of a joint that
    does not exist.  `label` names the text in XML messages."""
    if not isinstance(urdf_text, str):
        raise TypeError(f"urdf_text must be a str, got {type(urdf_text).__name__}")
    try:
        tree, line_of = safexml.parse_tree(urdf_text, label, {"link": (MAX_LINKS, "MAX_LINKS"),
                                                              "joint": (MAX_LINKS, "MAX_LINKS")})
    except safexml.XmlError as exc:
        raise UrdfError(exc.reason if exc.reason.startswith("malformed XML") else f"refused XML: {exc.reason}",
                        exc.line) from None
    if tree.tag != "robot":
        raise UrdfError(f"the root element is <{str(tree.tag)[:40]}>; a URDF has <robot>", line_of(tree))
    name = tree.get("name") or "robot"
    link_elements, joint_elements = tree.findall("link"), tree.findall("joint")
    links: dict[str, int] = {}
    for k, el in enumerate(link_elements):
        link = el.get("name")
        if not link:
            raise UrdfError(f"link #{k + 1} has no name", line_of(el))
        if link in links:
            raise UrdfError(f"link {shown(link)} is defined twice: link names must be unique", line_of(el))
        links[link] = k
    joints = [_joint(el, k, line_of(el)) for k, el in enumerate(joint_elements)]
    lines = {id(j): line_of(el) for j, el in zip(joints, joint_elements)}
    seen: dict[str, Joint] = {}
    parent_of: dict[str, Joint] = {}
    for j in joints:
        if j.name in seen:
            raise UrdfError(f"joint {shown(j.name)} is defined twice: joint names must be unique", lines[id(j)])
        seen[j.name] = j
        for role, link in (("parent", j.parent), ("child", j.child)):
            if link not in links:
                raise UrdfError(f"joint {shown(j.name)}: its {role} link {shown(link)} is not defined (a missing {role})",
                                lines[id(j)])
        if j.child in parent_of:
            raise UrdfError(f"link {shown(j.child)} is the child of two joints, {shown(parent_of[j.child].name)} and "
                            f"{shown(j.name)}: a URDF is a tree", lines[id(j)])
        parent_of[j.child] = j
    for j in joints:
        if j.mimic is not None and j.mimic not in seen:
            raise UrdfError(f"joint {shown(j.name)} mimics {shown(j.mimic)}, which is not a joint of the URDF",
                            lines[id(j)])
    state: dict[str, int] = {}                           # 1: on the current walk up, 2: reaches a root
    for link in links:                                   # follow the parents: a revisit is a loop (each link once)
        trail, x = [], link
        while x not in state:
            state[x] = 1
            trail.append(x)
            if x not in parent_of:
                break
            x = parent_of[x].parent
        else:
            if state[x] == 1:
                loop = trail[trail.index(x):] + [x]
                shown_loop = " → ".join(shown(v) for v in reversed(loop[-12:]))
                raise UrdfError(f"the joints form a loop: {shown_loop}" +
                                (f" ({len(loop) - 1} joints)" if len(loop) > 12 else ""), lines[id(parent_of[x])])
        for v in trail:
            state[v] = 2
    roots = [link for link in links if link not in parent_of]
    if not roots:
        raise UrdfError("the URDF has no link without a parent (no root)")
    if len(roots) > 1:
        raise UrdfError(f"the URDF has {len(roots)} root links ({_names(roots)}): a URDF is one tree")
    return UrdfModel(name, tuple(links), tuple(joints), roots[0])


def fixed_pose(joints: tuple[Joint, ...]) -> np.ndarray:
    """The product of the origins of a run of joints at zero joint values, (4, 4) [mm]."""
    T = np.eye(4)
    for j in joints:
        T = T @ j.origin
    return T


def serial_chain(joints: tuple[Joint, ...], tip: str = "") -> SerialChain:
    """The SerialChain of a path of joints (base → tip): revolute and continuous joints move, fixed
    ones are folded; any other type raises ValueError naming it.  Limits: the file's, else ±π."""
    names, placements, axes, lower, upper, rpys, xyzs = [], [], [], [], [], [], []
    pending = np.eye(4)
    for j in joints:
        rpys.append(j.rpy)
        xyzs.append(j.xyz)
        if j.kind == "fixed":
            pending = pending @ j.origin
            continue
        if j.kind not in ("revolute", "continuous"):
            raise ValueError(f"joint {j.name!r} is {j.kind}: the general method here takes revolute joints only")
        names.append(j.name)
        placements.append(pending @ j.origin)
        axes.append(j.axis)
        limited = j.kind == "revolute" and j.has_limit
        lower.append(j.lower if limited and j.lower is not None else -math.pi)
        upper.append(j.upper if limited and j.upper is not None else math.pi)
        pending = np.eye(4)
    if not names:
        raise ValueError(f"no moving joint between the root and {tip!r}")
    return SerialChain(tuple(names), np.array(placements), np.array(axes), pending, np.array(lower),
                       np.array(upper), np.array(rpys), np.array(xyzs))


def parse_serial_chain(urdf_text: str, tip: str, root: str | None = None) -> SerialChain:
    """The serial chain of a URDF from `root` (default: the root link) to the link `tip`.

    Revolute and continuous joints move; fixed joints are folded into placements; any other joint
    type on the path raises ValueError naming it.  A URDF that is not a valid tree raises UrdfError.
    """
    model = read_urdf(urdf_text)
    return serial_chain(model.path(model.root if root is None else root, tip), tip)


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
