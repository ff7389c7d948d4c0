"""`crosscheck verify`: whether the paper's formulas hold for a robot given by its URDF, its xacro or
a ROS-Industrial ``opw_parameters_*.yaml``, with the evidence.

1. Load: a URDF; a xacro, expanded by `crosscheck.xacro` (xacrodoc, ``$(find pkg)`` resolved beside the
   file and under ``--package-path``, ``--xacro-arg name:=value``); or an OPW parameter set, mapped by
   `ref_impl.robots.opw_vendor_chain` onto its zero geometry.  The chain runs from ``base`` (default:
   the root link) to ``tip`` (default: ``tool0`` if present, else the single leaf below the base).
2. Classify (`ref_impl.robots.classify`): every condition of the family, each failed one reported with
   the offending quantity.  Outside the family: `Status.OUT_OF_FAMILY`, no checks.
3. In the family, with the derived Robot (DH, θ' = sign·q + offset, base, tool, θ' limits), the checks:
   ``pose``       the file's tip pose by every library that reads the file (Pinocchio, pytorch-kinematics)
                  — or the OPW closed form — against base·T₆(θ'(q))·tool, and its body Jacobian against
                  `vendor_flange_jacobian`, at random q within the file's limits;
   ``crosscheck`` `compare.run`: FK, ⁶J₆ and det (4.1) against every registered library on random and
                  near-singular samples;
   ``proofs``     the SymPy proofs with the robot's exact values: every claim that holds with symbolic
                  lengths holds with these;
   ``loci``       `locus_reachability` within the θ' limits, each reachable locus witnessed by a
                  configuration within the limits where every library's ⁶J₆ is rank-deficient;
   ``ik``         the LIN scenarios of `ik_scenarios.scenarios(robot)`, guarded IK against the baselines.
4. `write_report` writes ``verify.md`` (self-contained, figures beside it) and ``verify.json``.

Bad input raises `VerifyInputError` (a ValueError, one line): the CLI prints it and exits 2.
"""
from __future__ import annotations

import argparse
import ast
import enum
import functools
import json
import math
import operator
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

import ref_impl as ri
from ref_impl import robots as rb
from ref_impl.tolerances import FK_ROT_ATOL, RANK_RTOL, fk_atol_mm, jacobian_atol

from . import libraries as lib
from . import samples as smp
from . import urdf as ur
from . import xacro as xc

#: Default and largest number of random configurations (as `crosscheck crosscheck`).
DEFAULT_N = smp.DEFAULT_N_RANDOM
MAX_N = 10 ** 6
DEFAULT_SEED = smp.DEFAULT_SEED
#: Base configurations per near-singular set of the cross-check: 8 sets × 2 × 25 ε values = 400
#: samples, so that the near-singular part costs a fraction of the random part at the default n.
N_BASE = 2
#: Configurations (the first of the pose samples) at which each library's body Jacobian of the file is
#: compared: the autodiff Jacobians cost ~100× an FK, so a fixed subset keeps a verify proportionate.
FLANGE_JACOBIAN_N = 200
#: How far a joint axis tilted by η moves everything beyond it, per unit of reach: Rot(u, q) − Rot(u′, q)
#: = sin q·[u − u′]× + (1 − cos q)(uuᵀ − u′u′ᵀ) has 2-norm ≤ 2·|u − u′| to first order in η (the sup,
#: at q = π: 2·sin∠(u, u′); measured in tests/test_verify.py); ×1.25 for the second-order terms.
TILT_GAIN = 2.5
#: Issue 14's acceptance figure for the pose reproduction of an in-family file [mm]; the check itself
#: uses the derived bound `pose_bounds`, which is far smaller for files written with exact right angles.
POSE_TARGET_MM = 1e-6
OPW_KEY = "opw_kinematics_geometric_parameters"
OPW_LENGTHS = ("a1", "a2", "b", "c1", "c2", "c3", "c4")


class Status(enum.IntEnum):
    """The exit status of a verify."""

    AGREES = 0
    DISAGREES = 1
    BAD_INPUT = 2
    OUT_OF_FAMILY = 3


class SourceKind(enum.Enum):
    URDF = "URDF"
    XACRO = "xacro"
    OPW = "OPW parameters"


class VerifyInputError(ValueError):
    """Input that cannot be verified as given (exit status 2)."""


@dataclass(frozen=True)
class Source:
    """What was read: the kind, the file (None for text), a name, the URDF text or OPW set, notes."""

    kind: SourceKind
    path: str | None
    name: str
    urdf: str | None = None
    opw: rb.OpwParameters | None = None
    packages: dict[str, str] = field(default_factory=dict)
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class ChainInfo:
    """The chain between base and tip: its moving joints as the file names them, and, for a URDF,
    the fixed pose of the base link in the root link (zero joints above the base) [mm]."""

    base: str | None
    tip: str | None
    joint_names: tuple[str, ...]
    kinds: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    root_to_base: np.ndarray
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Check:
    """One check of an in-family robot: its verdict, how many comparisons it made, figures (JSON
    values) and the named failures."""

    name: str
    ok: bool
    compared: int
    summary: str
    figures: dict = field(default_factory=dict)
    failures: tuple[str, ...] = ()
    details: str = ""           # markdown for the report


@dataclass(frozen=True)
class VerifyResult:
    """Everything a verify found; `to_json` is the ``--json`` object, `write_report` the report."""

    source: Source
    chain: ChainInfo
    fit: rb.FamilyFit
    checks: tuple[Check, ...]
    n: int
    seed: int
    extra: dict = field(default_factory=dict, compare=False, repr=False)   # results the report draws

    @property
    def in_family(self) -> bool:
        return self.fit.in_family

    @property
    def reasons(self) -> tuple[str, ...]:
        return self.fit.reasons

    @property
    def robot(self) -> ri.Robot | None:
        return self.fit.robot

    @property
    def failures(self) -> tuple[str, ...]:
        """`check: failure` for every failed check (empty outside the family: nothing was checked)."""
        return tuple(f"{c.name}: {f}" for c in self.checks if not c.ok for f in (c.failures or ("failed",)))

    @property
    def ok(self) -> bool:
        return self.in_family and bool(self.checks) and all(c.ok for c in self.checks)

    @property
    def status(self) -> Status:
        if not self.in_family:
            return Status.OUT_OF_FAMILY
        return Status.AGREES if self.ok else Status.DISAGREES

    def to_json(self) -> dict:
        """The ``--json`` object: in_family, reasons, dh [mm], joint_signs, joint_offsets [rad], base and
        tool (4×4, mm), limits (6×2, rad), checks (name, ok, compared, figures, failures), ok; and what
        was read."""
        r = self.robot
        out = {
            "name": self.source.name, "source": {"kind": self.source.kind.value, "path": self.source.path,
                                                 "packages": self.source.packages, "notes": list(self.source.notes)},
            "base_link": self.chain.base, "tip_link": self.chain.tip, "joint_names": list(self.chain.joint_names),
            "in_family": self.in_family, "reasons": list(self.reasons),
            "findings": [{"condition": f.condition.value, "ok": f.ok, "measured": f.measured, "unit": f.unit,
                          "message": f.message} for f in self.fit.findings],
            "dh": None if r is None else {"l1": r.l1, "l2": r.l2, "l3": r.l3, "lambda1": r.lambda1,
                                          "lambda4": r.lambda4, "lambda6": r.lambda6},
            "joint_signs": None if r is None else list(r.joint_signs),
            "joint_offsets": None if r is None else list(r.joint_offsets),
            "base": None if r is None else [list(row) for row in r.base],
            "tool": None if r is None else [list(row) for row in r.tool],
            "limits": None if r is None else [list(x) for x in r.limits],
            "checks": [{"name": c.name, "ok": c.ok, "compared": c.compared, "summary": c.summary,
                        "figures": c.figures, "failures": list(c.failures)} for c in self.checks],
            "n": self.n, "seed": self.seed, "status": int(self.status), "ok": self.ok,
        }
        return _jsonable(out)



#: θ'2 grid on which a configuration on the shoulder locus is looked for (only to have a witness:
#: whether the locus is reachable is decided exactly by `ref_impl.locus_reachability`); 20001 points
#: over a range ≤ 2π step by ≤ 3·10⁻⁴ rad, far finer than any interval of reachable θ'2 of a real arm.
WITNESS_GRID = 20001

def _jsonable(x):
    """Floats that JSON can hold (NaN and ±inf → None), numpy scalars and arrays → Python."""
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    return x


# -- loading ------------------------------------------------------------------------------------

def _is_text(x: str) -> bool:
    s = x.lstrip()
    return s.startswith("<") or OPW_KEY in x


def load(path_or_text: str | Path, xacro_args: Mapping[str, str] | Iterable[str] | None = None,
         package_paths: Iterable[str | Path] = ()) -> Source:
    """Read a URDF, xacro or OPW YAML file (or such text).  VerifyInputError for bad input."""
    if isinstance(path_or_text, Path) or (isinstance(path_or_text, str) and not _is_text(path_or_text)):
        path = Path(path_or_text)
        if not path.exists():
            raise VerifyInputError(f"{path}: no such file")
        if not path.is_file():
            raise VerifyInputError(f"{path}: not a file")
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise VerifyInputError(f"{path}: unreadable: {exc}") from None
    elif isinstance(path_or_text, str):
        path, text = None, path_or_text
    else:
        raise TypeError(f"path_or_text must be a path or URDF/xacro/YAML text, got {type(path_or_text).__name__}")
    if xacro_args is None:
        args: dict[str, str] = {}
    elif isinstance(xacro_args, Mapping):
        args = {str(k): str(v) for k, v in xacro_args.items()}
    else:
        try:
            args = xc.parse_xacro_args(xacro_args)
        except ValueError as exc:
            raise VerifyInputError(str(exc)) from None
    label = str(path) if path is not None else "text"
    if (path is not None and path.suffix in (".yaml", ".yml")) or OPW_KEY in text:
        stem = path.stem if path is not None else "opw"
        name = stem[len("opw_parameters_"):] if stem.startswith("opw_parameters_") else stem
        return Source(SourceKind.OPW, None if path is None else str(path), name, opw=read_opw_yaml(text, name, label))
    if xc.looks_like_xacro(text, path):
        try:
            exp = xc.expand(path, args, package_paths) if path is not None else \
                xc.expand_text(text, Path.cwd(), args, package_paths)
        except xc.XacroError as exc:
            raise VerifyInputError(str(exc)) from None
        return Source(SourceKind.XACRO, None if path is None else str(path), _robot_name(exp.urdf, path),
                      urdf=exp.urdf, packages=exp.packages, notes=exp.notes)
    if args:
        raise VerifyInputError(f"{label}: --xacro-arg given, but this is a plain URDF")
    return Source(SourceKind.URDF, None if path is None else str(path), _robot_name(text, path), urdf=text)


def _robot_name(urdf_text: str, path: Path | None) -> str:
    m = re.search(r"<robot\b[^>]*\bname\s*=\s*[\"']([^\"']+)[\"']", urdf_text)
    if m:
        return m.group(1)
    return path.name.split(".")[0] if path is not None else "robot"


_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.USub: operator.neg, ast.UAdd: operator.pos}


def _arith(node) -> float:
    """A number from a small arithmetic expression: literals, pi, + − × ÷, deg(x), rad(x)."""
    if isinstance(node, ast.Expression):
        return _arith(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id == "pi":
        return math.pi
    if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_arith(node.left), _arith(node.right))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_arith(node.operand))
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("deg", "rad") \
            and len(node.args) == 1 and not node.keywords:
        x = _arith(node.args[0])
        return math.radians(x) if node.func.id == "deg" else x
    raise ValueError("not a number")


def _number(value: Any, what: str) -> float:
    """A YAML number, or rosparam's deg(…)/rad(…) text; finite."""
    if isinstance(value, bool):
        raise VerifyInputError(f"{what} must be a number, got {value!r}")
    if isinstance(value, (int, float)):
        x = float(value)
    elif isinstance(value, str):
        try:
            x = _arith(ast.parse(value.strip(), mode="eval"))
        except (SyntaxError, ValueError, ZeroDivisionError):
            raise VerifyInputError(f"{what} must be a number (or deg(…)/rad(…)), got {value!r}") from None
    else:
        raise VerifyInputError(f"{what} must be a number, got {value!r}")
    if not math.isfinite(x):
        raise VerifyInputError(f"{what} must be finite, got {value!r}")
    return x


def _find_opw_block(doc: Any, depth: int = 0) -> list[dict]:
    if not isinstance(doc, dict) or depth > 3:
        return []
    if OPW_KEY in doc:
        return [doc]
    return [b for v in doc.values() for b in _find_opw_block(v, depth + 1)]


def read_opw_yaml(text: str, name: str = "opw", label: str = "text") -> rb.OpwParameters:
    """The OPW parameter set of a ROS-Industrial ``opw_parameters_*.yaml`` (the block holding
    `opw_kinematics_geometric_parameters`, at the top or nested), lengths in metres.  Offsets and sign
    corrections default to 0 and +1 when absent; rosparam's ``deg(…)``/``rad(…)`` are understood."""
    import yaml
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise VerifyInputError(f"{label}: malformed YAML: {' '.join(str(exc).split())}") from None
    blocks = _find_opw_block(doc)
    if not blocks:
        raise VerifyInputError(f"{label}: no {OPW_KEY} in the file")
    if len(blocks) > 1:
        raise VerifyInputError(f"{label}: {len(blocks)} OPW parameter sets in the file; give one")
    block = blocks[0]
    geo = block[OPW_KEY]
    if not isinstance(geo, dict):
        raise VerifyInputError(f"{label}: {OPW_KEY} must map a1, a2, b, c1 … c4 to lengths [m]")
    missing = [k for k in OPW_LENGTHS if k not in geo]
    if missing:
        raise VerifyInputError(f"{label}: {OPW_KEY} lacks {', '.join(missing)}")
    values = [_number(geo[k], f"{label}: {k}") for k in OPW_LENGTHS]

    def six(key: str, default: float) -> tuple[float, ...]:
        v = block.get(key, [default] * 6)
        if not isinstance(v, (list, tuple)) or len(v) != 6:
            raise VerifyInputError(f"{label}: {key} must be a list of 6 numbers, got {v!r}")
        return tuple(_number(x, f"{label}: {key}[{i}]") for i, x in enumerate(v))

    offsets = six("opw_kinematics_joint_offsets", 0.0)
    signs = six("opw_kinematics_joint_sign_corrections", 1.0)
    try:
        return rb.OpwParameters(*values, offsets=offsets, sign_corrections=signs, name=name, source=label)
    except ValueError as exc:
        raise VerifyInputError(f"{label}: {exc}") from None


# -- the chain ----------------------------------------------------------------------------------

def _urdf_geometry(source: Source, base: str | None, tip: str | None):
    """(ChainInfo, points, axes, flange, coupled) of a URDF's chain from base to tip."""
    try:
        model = ur.read_urdf(source.urdf)
        base = model.root if base is None else model.check_link(base, "--base")
        if tip is None:
            leaves = model.leaves(base)
            if "tool0" in model.subtree(base):
                tip = "tool0"
            elif len(leaves) == 1:
                tip = leaves[0]
            else:
                raise VerifyInputError(f"{source.name}: no tool0 and {len(leaves)} leaf links below {base!r} "
                                       f"({', '.join(leaves[:8])}): give --tip")
        else:
            model.check_link(tip, "--tip")
        joints = model.path(base, tip)
        above = [j for j in model.path(model.root, base) if j.kind != "fixed"]
    except ur.UrdfError as exc:
        raise VerifyInputError(f"{source.name}: {exc}") from None
    if above:
        raise VerifyInputError(f"{source.name}: joint {above[0].name!r} ({above[0].kind}) moves between the root "
                               f"link {model.root!r} and --base {base!r}: the base must be fixed to the root")
    moving = [j for j in joints if j.kind != "fixed"]
    if not moving:
        raise VerifyInputError(f"{source.name}: no moving joint between {base!r} and {tip!r}")
    for j in moving:
        if j.kind == "continuous":
            raise VerifyInputError(f"{source.name}: joint {j.name!r} is continuous, without limits: θ' limits, the "
                                   "samples and the reachable loci need its range; make it revolute with "
                                   "<limit lower=… upper=…> (±π for a full turn)")
        if j.kind == "revolute" and (not j.has_limit or j.lower is None or j.upper is None):
            raise VerifyInputError(f"{source.name}: revolute joint {j.name!r} has no <limit lower=… upper=…>: the URDF "
                                   "specification requires it (and reads a missing bound as 0)")
    notes = [f"joint {j.name!r} mimics {j.mimic!r} but is not on the chain: ignored" for j in model.joints
             if j.mimic is not None and j not in joints]
    T = np.eye(4)
    points, axes = [], []
    for j in joints:
        T = T @ j.origin
        if j.kind != "fixed":
            points.append(T[:3, 3].copy())
            axes.append(T[:3, :3] @ j.axis)
    info = ChainInfo(base, tip, tuple(j.name for j in moving), tuple(j.kind for j in moving),
                     np.array([j.lower if j.lower is not None else 0.0 for j in moving]),
                     np.array([j.upper if j.upper is not None else 0.0 for j in moving]),
                     ur.fixed_pose(model.path(model.root, base)), tuple(notes))
    return info, np.array(points), np.array(axes), T, [j.mimic for j in moving]


def _opw_geometry(source: Source):
    chain = rb.opw_vendor_chain(source.opw)
    points, axes, flange = rb.chain_geometry(chain)
    lim = np.array([(j.lower, j.upper) for j in chain.joints])
    info = ChainInfo(None, None, tuple(f"joint_{i + 1}" for i in range(6)), ("revolute",) * 6, lim[:, 0], lim[:, 1],
                     np.eye(4), ("the OPW file gives no joint limits: each q ∈ [−π, π] (one full turn)",))
    return info, points, axes, flange, [None] * 6


def classify_source(source: Source, base: str | None = None, tip: str | None = None) -> tuple[ChainInfo, rb.FamilyFit]:
    """The chain of `source` and its family classification."""
    if source.kind is SourceKind.OPW:
        if base is not None or tip is not None:
            raise VerifyInputError(f"{source.name}: --base and --tip name links of a URDF; an OPW file has none")
        info, points, axes, flange, coupled = _opw_geometry(source)
    else:
        info, points, axes, flange, coupled = _urdf_geometry(source, base, tip)
    fit = rb.classify(source.name, points, axes, flange, np.stack([info.lower, info.upper], axis=1),
                      kinds=info.kinds, coupled=coupled, labels=info.joint_names, source=source.path or "")
    return info, fit


# -- the checks ---------------------------------------------------------------------------------

def pose_bounds(robot: ri.Robot, fit: rb.FamilyFit) -> tuple[float, float]:
    """(position [mm], rotation) bound of |file pose − base·T₆(θ'(q))·tool| from the derivation alone:
    ref_impl's chain rounding (fk_atol_mm, FK_ROT_ATOL) plus the departure of the file from the exact
    family geometry the model assumes — each tilt η moves the flange by ≤ TILT_GAIN·η·reach, each
    offset δ by δ (`FamilyFit.residual_mm`, `residual_rad`)."""
    tilt = TILT_GAIN * fit.residual_rad
    return fk_atol_mm(robot) + fit.residual_mm + tilt * robot.reach_mm, FK_ROT_ATOL + tilt


def _file_samples(info: ChainInfo, n: int, rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(info.lower, info.upper, size=(n, len(info.lower)))


def _pose_check(source: Source, info: ChainInfo, fit: rb.FamilyFit, n: int, rng: np.random.Generator,
                libraries: Sequence[str] | None) -> Check:
    robot = fit.robot
    q = _file_samples(info, n, rng)
    T_model = rb.vendor_flange_pose(robot, q)
    pos_b, rot_b = pose_bounds(robot, fit)
    rows, failures, compared = [], [], 0
    figures: dict[str, Any] = {"samples": n, "jacobian_samples": min(n, FLANGE_JACOBIAN_N),
                               "model_position_bound_mm": pos_b, "model_rotation_bound": rot_b}
    if source.kind is SourceKind.OPW:
        witnesses = [("OPW closed form (ref_impl.robots.opw_forward_kinematics)", lambda x: rb.opw_forward_kinematics(
            source.opw, x), None, 2 * fk_atol_mm(robot), 2 * FK_ROT_ATOL, None)]
        direct = rb.robot_from_opw(source.opw)
        dh = np.array([[getattr(r, k) for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")]
                       for r in (direct, robot)])
        figures["dh_direct_map_max_diff_mm"] = float(np.abs(dh[0] - dh[1]).max())
        witnesses.append(("direct map l1 = a1, l2 = c2, l3 = −a2, λ1 = c1, λ4 = c3, λ6 = c4 (robot_from_opw)",
                          lambda x: rb.vendor_flange_pose(direct, x), None,
                          2 * fk_atol_mm(robot), 2 * FK_ROT_ATOL, None))
    else:
        model = ur.read_urdf(source.urdf)
        chain = ur.serial_chain(model.path(model.root, info.tip), info.tip)
        to_base = np.linalg.inv(info.root_to_base)
        witnesses = []
        try:
            from . import compare
            providers = compare.chain_providers(source.urdf, info.tip, chain, libraries)
        except Exception as exc:                          # a library that cannot read the file is a failure
            return Check("pose", False, 0, f"a library could not read the file: {exc}",
                         failures=(f"reading the URDF: {' '.join(str(exc).split())}",))
        for p in providers:
            witnesses.append((f"{p.library} {p.path}", lambda x, p=p: to_base @ p.fk(x), p.jacobian,
                              p.fk_atol_mm + pos_b, p.fk_rot_atol + rot_b, p))
    if not witnesses:
        return Check("pose", False, 0, "no library reads this file", failures=("no library reads URDF chains",))
    J_model = rb.vendor_flange_jacobian(robot, q[:FLANGE_JACOBIAN_N])
    tool_arm = float(np.linalg.norm(np.asarray(robot.tool)[:3, 3]))
    for label, fk, jac, atol, ratol, p in witnesses:
        T = fk(q)
        dp = np.linalg.norm(T[:, :3, 3] - T_model[:, :3, 3], axis=1)
        dr = np.abs(T[:, :3, :3] - T_model[:, :3, :3]).max(axis=(1, 2))
        compared += len(q)
        row = {"witness": label, "position_max_mm": float(dp.max()), "position_bound_mm": atol,
               "rotation_max": float(dr.max()), "rotation_bound": ratol, "worst_sample": int(np.argmax(dp))}
        if dp.max() > atol or dr.max() > ratol:
            failures.append(f"{label}: tip pose off by {dp.max():.3g} mm / {dr.max():.3g} (bounds {atol:.3g} mm / "
                            f"{ratol:.3g}) at q = {np.round(q[int(np.argmax(dp))], 6).tolist()}")
        if jac is not None:
            J = jac(q[:FLANGE_JACOBIAN_N])
            # the library's entries within p.jac_atol; the model's: ⁶J₆'s bound through the adjoint (one
            # rotation and a cross product with |p_tool|), plus the geometry residual of the file
            ja = jacobian_atol(robot)
            atol_j = p.jac_atol + 2 * ja + 2 * ja[3:4] * tool_arm + np.array(
                [[pos_b]] * 3 + [[rot_b]] * 3)
            ratio = float((np.abs(J - J_model) / atol_j).max())
            row["jacobian_ratio_max"] = ratio
            compared += len(J)
            if ratio > 1:
                failures.append(f"{label}: body Jacobian of the tip off by {ratio:.3g}× its bound")
        rows.append(row)
    figures["witnesses"] = rows
    f64 = [r["position_max_mm"] for r, w in zip(rows, witnesses) if w[5] is None or not w[5].bounds.float32_origins]
    f32 = [r["position_max_mm"] for r, w in zip(rows, witnesses) if w[5] is not None and w[5].bounds.float32_origins]
    figures["position_max_mm"] = max(f64) if f64 else math.nan
    figures["position_max_float32_origins_mm"] = max(f32) if f32 else math.nan
    summary = (f"tip pose of the file = base·T6(θ'(q))·tool within {figures['position_max_mm']:.2g} mm by the "
               f"float64 witnesses (target {POSE_TARGET_MM:g} mm)" + (
                   f", {max(f32):.2g} mm by the parsers that round origins to float32 (within their bounds)"
                   if f32 else "") + f"; {n} samples × {len(rows)} witnesses, body Jacobians at "
               f"{min(n, FLANGE_JACOBIAN_N)}")
    details = ["| witness | max \\|Δp\\| [mm] | bound [mm] | max \\|ΔR\\| | bound | Jacobian error / bound |",
               "|---|---|---|---|---|---|"]
    for r in rows:
        jr = f"{r['jacobian_ratio_max']:.3g}" if "jacobian_ratio_max" in r else "—"
        details.append(f"| {r['witness']} | {r['position_max_mm']:.3g} | {r['position_bound_mm']:.3g} | "
                       f"{r['rotation_max']:.3g} | {r['rotation_bound']:.3g} | {jr} |")
    return Check("pose", not failures, compared, summary, figures, tuple(failures), "\n".join(details) + "\n")


def _crosscheck_check(robot: ri.Robot, n: int, seed: int, libraries: Sequence[str] | None):
    from . import compare, render
    res = compare.run(robot, n_random=n, seed=seed, libraries=libraries, n_base=N_BASE)
    compared = sum(r.n for r in res.records)
    per_lib: dict[str, dict] = {}
    for r in res.records:
        d = per_lib.setdefault(r.library, {"records": 0, "fk_pos_max_mm": 0.0, "lin_max_mm": 0.0, "ang_max": 0.0,
                                           "det_ratio_max": 0.0})
        d["records"] += 1
        d["fk_pos_max_mm"] = max(d["fk_pos_max_mm"], r.fk_pos_max_mm)
        d["lin_max_mm"] = max(d["lin_max_mm"], np.nan_to_num(r.lin_max_mm))
        d["ang_max"] = max(d["ang_max"], np.nan_to_num(r.ang_max))
        d["det_ratio_max"] = max(d["det_ratio_max"], np.nan_to_num(r.det_lu_ratio_max), np.nan_to_num(r.det_sv_ratio_max))
    ok = res.ok and compared > 0
    summary = (f"FK, ⁶J₆ and det (4.1) against {len(per_lib)} libraries ({', '.join(per_lib)}): "
               f"{len(res.records)} records, {compared} comparisons, {'all agree' if ok else 'DISAGREEMENT'}")
    details = render.errors_table([res]) + "\n" + render.near_singular_table([res]) + "\n"
    return Check("crosscheck", ok, compared, summary, {"libraries": per_lib, "records": len(res.records)},
                 tuple(res.failures()) if compared else ("no comparison made",), details), res


@functools.lru_cache(maxsize=1)
def _symbolic_verdicts() -> dict:
    from . import proofs
    return {(v.equation, v.claim): v for v in proofs.run_all(None)}


def _proofs_check(robot: ri.Robot) -> Check:
    from . import proofs
    verdicts = proofs.run_all(robot)
    symbolic = _symbolic_verdicts()
    paired = [(v, symbolic[(v.equation, v.claim)]) for v in verdicts if (v.equation, v.claim) in symbolic]
    failures = tuple(f"{v.equation} {v.claim}: {v.verdict} with these values (residual {v.residual})"
                     for v, s in paired if s.holds and not v.holds)
    vanished = [v.claim for v, s in paired if not s.holds and v.holds]
    entries = sum(v.holds for v in verdicts if v.equation == "(3.15)" and v.claim.startswith("J["))
    holds = sum(v.holds for v in verdicts)
    summary = (f"{holds} of {len(verdicts)} claims hold with the exact values ({entries} of the 36 entries of (3.15)); "
               f"every claim that holds symbolically holds here" if not failures else
               f"{len(failures)} claims that hold symbolically fail with these values")
    details = "| equation | claim | verdict | residual |\n|---|---|---|---|\n" + "".join(
        f"| {v.equation} | {v.claim} | {v.verdict} | {v.residual or ''} |\n" for v in verdicts)
    return Check("proofs", not failures and bool(paired), len(paired), summary,
                 {"claims": len(verdicts), "hold": holds, "jacobian_entries_hold": entries,
                  "errata_that_vanish_here": vanished}, failures or (() if paired else ("no claim compared",)), details)


def _shift_into(angle: float, lo: float, hi: float) -> float | None:
    for k in (0, -1, 1, -2, 2):
        x = angle + 2 * math.pi * k
        if lo <= x <= hi:
            return x
    return None


def locus_witnesses(robot: ri.Robot) -> dict[str, np.ndarray | None]:
    """A configuration within the θ' limits on each locus that `locus_reachability` finds reachable
    (the other joints at the middle of their limits), or None."""
    lim = robot.limits_array
    mid = lim.mean(axis=1)
    reach = ri.locus_reachability(robot)
    out: dict[str, np.ndarray | None] = {"wrist": None, "elbow": None, "shoulder": None}
    if reach["wrist"]["reachable"]:
        q = mid.copy()
        q[4] = float(reach["wrist"]["theta5"][0])
        out["wrist"] = q
    for root in reach["elbow"]["theta3_star"]:
        x = _shift_into(float(root), lim[2, 0], lim[2, 1])
        if reach["elbow"]["reachable"] and x is not None:
            q = mid.copy()
            q[2] = x
            out["elbow"] = q
            break
    if reach["shoulder"]["reachable"]:
        theta2 = np.linspace(lim[1, 0], lim[1, 1], WITNESS_GRID)
        roots = ri.singular_theta3_double_star(robot, theta2)
        for i in range(len(theta2)):
            for k in (0, 1):
                if not math.isnan(roots[i, k]):
                    x = _shift_into(float(roots[i, k]), lim[2, 0], lim[2, 1])
                    if x is not None:
                        q = mid.copy()
                        q[1], q[2] = theta2[i], x
                        out["shoulder"] = q
                        break
            if out["shoulder"] is not None:
                break
    return out


def _loci_check(robot: ri.Robot, q_random: np.ndarray, libraries: Sequence[str] | None) -> Check:
    reach = ri.locus_reachability(robot)
    witnesses = locus_witnesses(robot)
    names = lib.available() if libraries is None else lib.check_names(libraries)
    dist = np.abs(ri.singular_distances(robot, q_random)).min(axis=0)       # nearest random sample, per locus
    figures, failures, compared, rows = {}, [], 0, []
    for k, locus in enumerate(("wrist", "elbow", "shoulder")):
        q = witnesses[locus]
        entry = {"reachable": bool(reach[locus]["reachable"]), "nearest_random_sample": float(dist[k])}
        if reach[locus]["reachable"] and q is None:
            failures.append(f"{locus}: reachable, but no configuration on it within the limits was found")
        if q is not None:
            entry["witness"] = q.tolist()
            if not ri.within_limits(robot, q):
                failures.append(f"{locus}: witness {np.round(q, 6).tolist()} outside the limits")
            ratios = {}
            for name in names:
                provider = lib.get(name).reference_provider(robot)
                if provider.jacobian is None:              # an FK-only library (OPW) has no rank to show
                    continue
                J = provider.jacobian(q[None])
                sv = np.linalg.svd(ri.dimensionless_jacobian(robot, J), compute_uv=False)[0]
                ratios[name] = float(sv[-1] / sv[0])
                compared += 1
                if ratios[name] > RANK_RTOL:
                    failures.append(f"{locus}: {name}'s ⁶J₆ has full rank at the witness (σmin/σmax = {ratios[name]:.3g})")
            entry["sigma_ratio"] = ratios
        figures[locus] = entry
        rows.append(f"| {locus} | {'yes' if entry['reachable'] else 'no'} | "
                    f"{'' if q is None else ', '.join(f'{math.degrees(x):.2f}' for x in q)} | "
                    f"{'' if q is None else ', '.join(f'{n}: {r:.1e}' for n, r in entry['sigma_ratio'].items())} | "
                    f"{dist[k]:.3g} |")
    reachable = [x for x in ("wrist", "elbow", "shoulder") if figures[x]["reachable"]]
    with_jacobian = sorted({n for x in reachable if figures[x].get("sigma_ratio") for n in figures[x]["sigma_ratio"]})
    summary = (f"reachable within the limits: {', '.join(reachable) or 'none'}; each witnessed rank-deficient by "
               f"{len(with_jacobian)} libraries with a Jacobian ({', '.join(with_jacobian)})"
               if not failures else "; ".join(failures))
    details = ("| locus | reachable | witness θ' [deg] | σmin/σmax of each library's ⁶J₆ there | nearest random "
               "sample (distance, `singular_distances`) |\n|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
    return Check("loci", not failures and (compared > 0 or not reachable), compared, summary, figures,
                 tuple(failures), details)


def _ik_check(robot: ri.Robot) -> Check:
    from . import ik_scenarios as sc
    try:
        result = sc.run_all(robot)
    except (RuntimeError, ValueError) as exc:
        msg = " ".join(str(exc).split())
        return Check("ik", False, 0, f"scenario design failed: {msg}", failures=(f"scenario design: {msg}",))
    records = list(result.records)
    guarded = [r for r in records if r.method == sc.GUARDED]
    # judged as the scenarios judge them: every LIN on or through a locus and every random LIN must be
    # solved within the gripper bound; the LINs 1 mm beside a locus are reported, not judged
    failures = tuple(f"ik: {f}" for f in result.failures)
    baselines = {m: sum(not x.success for x in result.singular(m)) for m in sc.METHODS if m != sc.GUARDED}
    singular = result.singular()
    summary = (f"guarded IK solves {sum(r.success for r in singular)} of {len(singular)} LINs on or through a "
               f"singular configuration ({sum(r.success for r in guarded)} of {len(guarded)} LINs in all, "
               f"those 1 mm beside a locus reported, not judged); baselines failing on the singular ones: "
               + ", ".join(f"{m} {k}" for m, k in baselines.items()))
    figures = {"scenarios": [{"scenario": r.scenario, "method": r.method, "success": r.success,
                              "max_position_error_mm": r.max_position_error_mm, "guard_events": r.guard_events}
                             for r in records], "baseline_failures": baselines}
    return Check("ik", bool(guarded) and not failures, sum(r.n_via_points for r in guarded), summary, figures,
                 failures if guarded else ("no scenario",), sc.render_markdown(records))


# -- verify -------------------------------------------------------------------------------------

def _check_int(name: str, value: Any, lo: int, hi: int | None) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an int, got {type(value).__name__} {value!r}")
    if value < lo or (hi is not None and value > hi):
        raise ValueError(f"{name} must be in [{lo}, {hi if hi is not None else '∞'}], got {value}")
    return int(value)


def verify(path_or_text: str | Path, tip: str | None = None, base: str | None = None, n: int = DEFAULT_N,
           seed: int = DEFAULT_SEED, xacro_args: Mapping[str, str] | Iterable[str] | None = None,
           package_paths: Iterable[str | Path] = (), libraries: Sequence[str] | None = None) -> VerifyResult:
    """Classify the robot of a URDF, xacro or OPW file (or text) and, in the family, run every check.

    n: random configurations (1 … 10⁶); seed ≥ 0; libraries: default every installed registered one.
    Raises VerifyInputError for bad input (exit status 2), TypeError/ValueError for bad arguments."""
    n = _check_int("n", n, 1, MAX_N)
    seed = _check_int("seed", seed, 0, None)
    for what, v in (("tip", tip), ("base", base)):
        if v is not None and not isinstance(v, str):
            raise TypeError(f"{what} must be a link name (str) or None, got {type(v).__name__} {v!r}")
    if libraries is not None:
        libraries = lib.check_names(libraries)
    source = load(path_or_text, xacro_args, package_paths)
    info, fit = classify_source(source, base, tip)
    if not fit.in_family:
        return VerifyResult(source, info, fit, (), n, seed)
    robot = fit.robot
    rng = np.random.default_rng(seed)
    from . import progress

    def step(name, run):                    # each check a progress step: a bar on a terminal, a line elsewhere
        with progress.step(f"verify {robot.name}: {name}") as s:
            out = run()
            check = out[0] if isinstance(out, tuple) else out
            s.verdict = f"{'agrees' if check.ok else 'DISAGREES'}: {check.summary}"
        return out

    pose = step("pose", lambda: _pose_check(source, info, fit, n, rng, libraries))
    cross, cross_result = step("crosscheck", lambda: _crosscheck_check(robot, n, seed, libraries))
    q_random = smp.uniform_within_limits(robot, n, np.random.default_rng(seed))
    checks = (pose, cross, step("proofs", lambda: _proofs_check(robot)),
              step("loci", lambda: _loci_check(robot, q_random, libraries)), step("ik", lambda: _ik_check(robot)))
    return VerifyResult(source, info, fit, checks, n, seed, {"crosscheck": cross_result})


# -- report -------------------------------------------------------------------------------------

def _matrix_md(M) -> str:
    return "\n".join("    " + "  ".join(f"{x: .9g}" for x in row) for row in np.asarray(M)) + "\n"


def default_out_dir(result: VerifyResult) -> Path:
    return Path(f"verify-{re.sub(r'[^A-Za-z0-9_.-]+', '_', result.source.name)}")


def render_markdown(result: VerifyResult, figures: Mapping[str, str] | None = None) -> str:
    """The self-contained report of a verify (no timestamps: reruns write the same text)."""
    src = result.source
    lines = [f"# crosscheck verify: {src.name}", "",
             f"Source: {src.kind.value} `{src.path or '(text)'}`" + (
                 f"; expanded by xacrodoc with packages {', '.join(f'`{k}` → `{v}`' for k, v in src.packages.items())}"
                 if src.kind is SourceKind.XACRO else "") + ".",
             f"Chain: {result.chain.base or 'OPW base'} → {result.chain.tip or 'OPW flange'}, joints "
             f"{', '.join(result.chain.joint_names)}. Random samples: n = {result.n}, seed {result.seed}.", ""]
    for note in src.notes + result.chain.notes:
        lines.append(f"- Note: {note}")
    verdict = {Status.AGREES: "in the paper's family; every check agrees",
               Status.DISAGREES: "in the paper's family; a check DISAGREES: " + "; ".join(result.failures),
               Status.OUT_OF_FAMILY: "NOT in the paper's family"}[result.status]
    lines += ["", f"**Verdict: {verdict}** (exit status {int(result.status)}).", "", "## The family's conditions", "",
              "| condition | holds | measured | bound | finding |", "|---|---|---|---|---|"]
    for f in result.fit.findings:
        bound = "" if f.bound == 0 else (f"{math.degrees(f.bound):.2g}°" if f.unit == "deg" else f"{f.bound:g} mm")
        lines.append(f"| {f.condition.value} | {'yes' if f.ok else 'NO'} | {f.measured:.6g} {f.unit} | {bound} | "
                     f"{f.message} |")
    r = result.robot
    if r is not None:
        lines += ["", "## The derived model", "",
                  "DH parameters of Fig. 2 [mm]: " + ", ".join(f"{k} = {getattr(r, k):.9g}" for k in
                                                             ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")) + ".",
                  "", "Joint map θ' = sign·q + offset (q the file's joint values) and θ' limits:", "",
                  "| θ' | file joint | sign | offset [deg] | file limits [deg] | θ' limits [deg] |",
                  "|---|---|---|---|---|---|"]
        for i in range(6):
            lines.append(f"| θ'{i + 1} | {result.chain.joint_names[i]} | {r.joint_signs[i]:+g} | "
                         f"{math.degrees(r.joint_offsets[i]):.6g} | {math.degrees(result.chain.lower[i]):.6g} … "
                         f"{math.degrees(result.chain.upper[i]):.6g} | {math.degrees(r.limits[i][0]):.6g} … "
                         f"{math.degrees(r.limits[i][1]):.6g} |")
        lines += ["", "base (file base → paper frame 0) [mm]:", "", _matrix_md(r.base),
                  "tool (paper frame 6 → file tip) [mm]:", "", _matrix_md(r.tool)]
        lines += ["## Checks", "", "| check | verdict | comparisons | summary |", "|---|---|---|---|"]
        for c in result.checks:
            lines.append(f"| {c.name} | {'agrees' if c.ok else 'FAILED'} | {c.compared} | {c.summary} |")
        for c in result.checks:
            lines += ["", f"### {c.name}", "", c.summary + ".", ""]
            lines += [f"- FAILED: {f}" for f in c.failures] + ([""] if c.failures else [])
            lines.append(c.details)
        for title, name in (figures or {}).items():
            lines += [f"![{title}](figures/{name})", ""]
    else:
        lines += ["", "Reasons:", ""] + [f"- {x}" for x in result.reasons]
    versions = {}
    for name in lib.available():
        versions.update(lib.get(name).versions())
    lines += ["", "Environment: " + ", ".join(f"{k} {v}" for k, v in versions.items()) + f"; numpy {np.__version__}.", ""]
    return "\n".join(lines)


def write_report(result: VerifyResult, out_dir: str | Path | None = None) -> Path:
    """Write verify.md, verify.json and the figures into out_dir (default ./verify-<name>/); returns
    the path of verify.md."""
    out = default_out_dir(result) if out_dir is None else Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    if result.robot is not None:
        from . import figures as fig
        figures["sign of det ⁶J₆ over (θ'2, θ'3), the loci and the θ' limits"] = fig.sign_map(
            result.robot, out / "figures" / "sign_map.png")
        cross = result.extra.get("crosscheck")
        if cross is not None and any(rec.near for rec in cross.records):
            figures["near-singular sets: |det|, σmin and the largest entry error against ε"] = fig.near_singular_plot(
                cross, out / "figures" / "near_singular.png")
    path = out / "verify.md"
    path.write_text(render_markdown(result, figures), encoding="utf-8")
    (out / "verify.json").write_text(json.dumps(result.to_json(), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    return path


# -- command line -------------------------------------------------------------------------------

def int_option(option: str, lo: int, hi: int | None):
    """An argparse type: an integer in [lo, hi] (hi None: no upper bound)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{option} must be an integer, got {text!r}") from None
        if value < lo or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"{option} must be in [{lo}, {hi}], got {value}" if hi is not None
                                             else f"{option} must be ≥ {lo}, got {value}")
        return value
    return parse


def _xacro_arg(text: str) -> str:
    try:
        xc.parse_xacro_args([text])
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def _libraries(text: str) -> tuple[str, ...]:
    try:
        return lib.check_names(tuple(x.strip() for x in text.split(",") if x.strip()))
    except (TypeError, ValueError) as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The arguments of ``crosscheck verify`` (malformed ones exit 2 at parse time)."""
    parser.add_argument("path", metavar="PATH", help="a URDF, a xacro, or a ROS-Industrial opw_parameters_*.yaml")
    parser.add_argument("--tip", default=None, help="tip link (default: tool0 if present, else the single leaf)")
    parser.add_argument("--base", default=None, help="base link (default: the root link)")
    parser.add_argument("--n", type=int_option("--n", 1, MAX_N), default=DEFAULT_N,
                        help=f"random configurations (default {DEFAULT_N}, at most {MAX_N})")
    parser.add_argument("--seed", type=int_option("--seed", 0, None), default=DEFAULT_SEED, help=f"seed (default {DEFAULT_SEED})")
    parser.add_argument("--out", type=Path, default=None, help="report folder (default ./verify-<robot name>/)")
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    parser.add_argument("--xacro-arg", dest="xacro_args", action="append", type=_xacro_arg, default=[],
                        metavar="NAME:=VALUE", help="a xacro argument (repeatable)")
    parser.add_argument("--package-path", dest="package_paths", action="append", type=Path, default=[],
                        metavar="DIR", help="where to look for $(find pkg) packages (repeatable)")
    parser.add_argument("--libraries", type=_libraries, default=None,
                        help="comma-separated registered libraries (default: every installed one)")
    return parser


def command(args: argparse.Namespace, stdout=None, stderr=None) -> int:
    """Run ``crosscheck verify`` from parsed arguments; returns the exit status (`Status`)."""
    out = sys.stdout if stdout is None else stdout
    err = sys.stderr if stderr is None else stderr
    try:
        result = verify(args.path, tip=args.tip, base=args.base, n=args.n, seed=args.seed,
                        xacro_args=args.xacro_args, package_paths=args.package_paths, libraries=args.libraries)
    except VerifyInputError as exc:
        print(f"crosscheck verify: error: {' '.join(str(exc).split())}", file=err)
        return int(Status.BAD_INPUT)
    report = write_report(result, args.out) if result.in_family else None
    if args.json:
        obj = result.to_json()
        obj["report"] = None if report is None else str(report)
        print(json.dumps(obj, ensure_ascii=False), file=out)
    else:
        src = result.source
        print(f"{src.name} ({src.kind.value}{'' if src.path is None else ' ' + src.path}): joints "
              f"{', '.join(result.chain.joint_names)}", file=out)
        if not result.in_family:
            print("not in the paper's family:", file=out)
            for reason in result.reasons:
                print(f"  - {reason}", file=out)
        else:
            r = result.robot
            print("in the paper's family: " + ", ".join(f"{k} = {getattr(r, k):.6g}" for k in
                                                       ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")) + " mm",
                  file=out)
            for c in result.checks:
                print(f"  {c.name:10s} {'agrees' if c.ok else 'FAILED'}  {c.summary}", file=out)
            print(f"report: {report}", file=out)
    for f in result.failures:
        print(f"FAILED {f}", file=err)
    if not result.in_family and args.json:
        for reason in result.reasons:
            print(f"not in the family: {reason}", file=err)
    return int(result.status)
