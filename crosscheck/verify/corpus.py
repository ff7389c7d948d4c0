"""`crosscheck verify` on the public-robot corpus: real robot descriptions from public repositories
(the kinematic files of ROS-Industrial's support packages, Kawasaki, DENSO, Comau, Universal Robots,
Franka and Kinova, copied with their source, commit and licence into ``tests/data/public_robots/``),
each with the verdict a correct tool must give, read from the file's geometry independently of this
tool (`Entry.expected`).

`build_public_robots` verifies every robot (the family test, then every check at `CORPUS_N` random
configurations) and, where the package ships an OPW parameter file for the model, verifies that file
too and compares the two descriptions (`OpwComparison`): a yaml that disagrees with its own URDF is a
finding about the public data, reported, not a failure of the suite.  What fails the suite
(`PublicRobotsResult.failures`): a family verdict other than the expected one, and a check that
disagrees on a robot of the family.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from ref_impl import robots as rb

from ..failures import Failure
from ..tolerances import CHAIN_REL
from .load import VerifyInputError, load
from .run import Status, VerifyResult, run_checks
from .classify import classify_source

#: The corpus in a checkout of the repository (a package installed without its tests has none).
CORPUS = Path(__file__).resolve().parents[2] / "tests" / "data" / "public_robots"
#: Random configurations per robot in the corpus report (verify's default is 2000): the pose and
#: cross-check comparisons at 200 samples each still exercise every library on every robot, and keep
#: the whole corpus within the main command's time.
CORPUS_N = 200
#: Configurations at which an OPW file's FK is compared with its URDF's tool0.
OPW_COMPARE_N = 500
#: The manifest's keys of a robot entry (a typo in the manifest is an error, not a silently missing key).
ENTRY_KEYS = {"id", "vendor", "model", "dir", "file", "source_path", "tip", "base", "xacro_args", "package_paths",
              "opw", "expected", "opw_expected", "opw_agrees_with_file", "notes"}


class CorpusError(ValueError):
    """A manifest that does not describe the corpus beside it (a missing file, an unknown key)."""


@dataclass(frozen=True)
class Repository:
    dir: str
    repository: str
    commit: str
    licence: str
    licence_file: str | None


@dataclass(frozen=True)
class Expected:
    """A verdict the tool must give: in the family, or outside with exactly these failed conditions."""

    in_family: bool
    conditions: tuple[str, ...] = ()

    @classmethod
    def read(cls, obj: dict, where: str) -> "Expected":
        if not isinstance(obj, dict) or not isinstance(obj.get("in_family"), bool):
            raise CorpusError(f"{where}: expected must be {{'in_family': bool, 'conditions': [...]}}, got {obj!r}")
        known = {c.value for c in rb.Condition}
        conditions = tuple(sorted(obj.get("conditions", ())))
        if obj["in_family"] == bool(conditions) or set(conditions) - known:
            raise CorpusError(f"{where}: expected conditions must be given exactly when out of the family, among "
                              f"ref_impl.robots.Condition; got {obj!r}")
        return cls(obj["in_family"], conditions)

    def of(self, result: VerifyResult) -> bool:
        """Whether a verify's family verdict is this one."""
        if result.in_family != self.in_family:
            return False
        return self.in_family or tuple(sorted(f.condition.value for f in result.fit.findings if not f.ok)) == \
            self.conditions


@dataclass(frozen=True)
class Entry:
    """One robot of the manifest, its file resolved under the corpus root."""

    id: str
    vendor: str
    model: str
    repository: Repository
    file: Path
    source_path: str
    tip: str | None
    base: str | None
    package_paths: tuple[Path, ...]
    expected: Expected
    opw: Path | None = None
    opw_expected: Expected | None = None
    opw_agrees_with_file: bool | None = None     # read by hand: the OPW file's FK reproduces the URDF's tip
    notes: str = ""


def load_manifest(root: Path = CORPUS) -> tuple[Entry, ...]:
    """The corpus's robots, in the manifest's order; CorpusError for a manifest that does not fit."""
    root = Path(root)
    manifest = root / "manifest.json"
    if not manifest.is_file():
        raise CorpusError(f"{manifest}: no corpus manifest")
    doc = json.loads(manifest.read_text(encoding="utf-8"))
    repos = {}
    for r in doc["repositories"]:
        repos[r["dir"]] = Repository(r["dir"], r["repository"], r["commit"], r["licence"], r.get("licence_file"))
        if len(r["commit"]) != 40 or not r["licence"]:
            raise CorpusError(f"{manifest}: repository {r['dir']}: a 40-digit commit and a licence are required")
    out, seen = [], set()
    for r in doc["robots"]:
        where = f"{manifest}: robot {r.get('id')!r}"
        if set(r) - ENTRY_KEYS:
            raise CorpusError(f"{where}: unknown keys {sorted(set(r) - ENTRY_KEYS)}")
        if r["id"] in seen or r["dir"] not in repos:
            raise CorpusError(f"{where}: a repeated id or an unlisted repository {r['dir']!r}")
        seen.add(r["id"])
        paths = [root / r["file"]] + ([root / r["opw"]] if r.get("opw") else [])
        missing = [str(p) for p in paths if not p.is_file()]
        if missing:
            raise CorpusError(f"{where}: missing {', '.join(missing)}")
        out.append(Entry(r["id"], r["vendor"], r["model"], repos[r["dir"]], root / r["file"], r["source_path"],
                         r.get("tip"), r.get("base"), tuple(root / p for p in r.get("package_paths", ())),
                         Expected.read(r["expected"], where), root / r["opw"] if r.get("opw") else None,
                         Expected.read(r["opw_expected"], where) if r.get("opw_expected") else None,
                         r.get("opw_agrees_with_file"), r.get("notes", "")))
    return tuple(out)


@dataclass(frozen=True)
class OpwComparison:
    """A package's OPW parameter file against its own URDF: each verified, and the OPW closed form's
    flange against the URDF's tip at the same joint values q (within the file's limits).  Lengths are
    compared as written (a yaml's 0.33 m and a URDF's 0.33 m are the same decimal); the joint offsets
    are angles a decimal cannot write exactly (π/2 as 1.57079632679), so the bounds are Σh, h half a
    unit of each offset's last written digit, in rotation, and Σh·reach in position, plus the URDF's
    own right angles as written (`right_angle_departure`, likewise), plus both chains' float64
    rounding (4·CHAIN_REL, ·reach)."""

    result: VerifyResult | None
    error: str = ""
    position_max_mm: float = math.nan
    rotation_max: float = math.nan
    bound_mm: float = math.nan
    rotation_bound: float = math.nan
    dh_difference_mm: float = math.nan

    @property
    def agrees(self) -> bool | None:
        """Whether the yaml describes the URDF's robot (None: not compared)."""
        if math.isnan(self.position_max_mm):
            return None
        return bool(self.position_max_mm <= self.bound_mm and self.rotation_max <= self.rotation_bound)


@dataclass(frozen=True)
class CorpusRow:
    """One robot of the corpus: its entry, what verify said (or the one-line error, exit 2), and the
    comparison with the package's OPW file where there is one."""

    entry: Entry
    result: VerifyResult | None
    error: str = ""
    opw: OpwComparison | None = None

    @property
    def status(self) -> Status:
        return Status.BAD_INPUT if self.result is None else self.result.status

    @property
    def as_expected(self) -> bool:
        return self.result is not None and self.entry.expected.of(self.result)

    @property
    def failures(self) -> tuple[Failure, ...]:
        where = f"public_robots {self.entry.id}"
        if self.result is None:
            return (Failure("the description could not be read", where, detail=self.error),)
        out = []
        if not self.as_expected:
            out.append(Failure("family verdict not the expected one", where,
                               detail=f"{self.result.family_verdict} ({'; '.join(self.result.reasons) or 'no reason'})"
                                      f", expected {self.entry.expected}"))
        out += [Failure(f.what, f"{where}: {f.where}", f.measured, f.bound, f.detail) for f in self.result.failures]
        if self.opw is not None and self.opw.result is not None:       # the package's OPW file, verified on its own
            out += [Failure(f.what, f"{where} OPW file: {f.where}", f.measured, f.bound, f.detail)
                    for f in self.opw.result.failures]
        return tuple(out)


@dataclass(frozen=True)
class PublicRobotsResult:
    root: Path
    rows: tuple[CorpusRow, ...]
    n: int
    seed: int
    repositories: tuple[Repository, ...] = field(default=())

    @property
    def failures(self) -> tuple[Failure, ...]:
        return tuple(f for row in self.rows for f in row.failures)


def _verify(path: Path, entry: Entry, n: int, seed: int) -> tuple[VerifyResult | None, str]:
    try:
        source = load(path, package_paths=entry.package_paths)
        tip, base = (entry.tip, entry.base) if path == entry.file else (None, None)
        info, fit = classify_source(source, base, tip)
    except VerifyInputError as exc:
        return None, " ".join(str(exc).split())
    return run_checks(source, info, fit, n, seed, None), ""


def _opw_bounds(params: rb.OpwParameters, text: str, urdf_departure_rad: float) -> tuple[float, float]:
    """(position [mm], rotation) bounds of an OPW file's flange against its URDF's (`OpwComparison`)."""
    import re

    import yaml
    from ..urdf import written_half_unit
    from .load import OPW_LENGTHS

    def offsets(doc):                       # the raw text of each offset, wherever the block is nested
        if isinstance(doc, dict):
            if "opw_kinematics_joint_offsets" in doc:
                return doc["opw_kinematics_joint_offsets"]
            return next((o for v in doc.values() if (o := offsets(v)) is not None), None)
        return None

    # a decimal number as YAML writes one: 1.5708, -1.57e0, 1.5708E+0, .5 (not 1.5708/2 nor pi/2)
    decimal = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
    raw = offsets(yaml.load(text, Loader=yaml.BaseLoader)) or []            # BaseLoader: every scalar a str
    h = sum(written_half_unit(x) for x in raw if isinstance(x, str) and decimal.fullmatch(x.strip()))
    h += urdf_departure_rad
    reach = 1e3 * sum(abs(getattr(params, k)) for k in OPW_LENGTHS)
    return h * reach + 4 * CHAIN_REL * reach, h + 4 * CHAIN_REL


def compare_opw(entry: Entry, urdf: VerifyResult | None, n: int, seed: int) -> OpwComparison:
    """The package's OPW file verified on its own, and its flange against the URDF's tip."""
    result, error = _verify(entry.opw, entry, n, seed)
    if result is None or urdf is None or result.source.opw is None:
        return OpwComparison(result, error)
    params = result.source.opw
    info = urdf.chain
    q = np.random.default_rng(seed).uniform(info.lower, info.upper, size=(OPW_COMPARE_N, 6))
    from .. import urdf as ur
    model = ur.read_urdf(urdf.source.urdf)
    chain = ur.serial_chain(model.path(info.base, info.tip), info.tip)
    T_file, T_opw = chain.forward_kinematics(q), rb.opw_forward_kinematics(params, q)
    departure = right_angle_departure(model.path(info.base, info.tip))
    dp = float(np.linalg.norm(T_file[:, :3, 3] - T_opw[:, :3, 3], axis=1).max())
    dr = float(np.abs(T_file[:, :3, :3] - T_opw[:, :3, :3]).max())
    dh = math.nan
    if urdf.robot is not None and result.robot is not None:
        keys = ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")
        dh = max(abs(abs(getattr(urdf.robot, k)) - abs(getattr(result.robot, k))) for k in keys)
    return OpwComparison(result, "", dp, dr, *_opw_bounds(params, entry.opw.read_text(encoding="utf-8"), departure), dh)


def right_angle_departure(joints) -> float:
    """Σ|rpy − kπ/2| [rad] over the origin angles of the joints (base to tip, fixed ones included) that
    lie within one unit of their last written digit of a multiple of π/2: the angles the URDF means as
    right angles, written rounded (within half a unit) or truncated (within one: 3.1415926 is π
    truncated to 7 decimals, 5.4·10⁻⁸ off); the OPW model has them exact."""
    total = 0.0
    for j in joints:
        change = j.rpy - np.round(j.rpy / (np.pi / 2)) * (np.pi / 2)
        near = (j.rpy_half_unit > 0) & (np.abs(change) <= 2 * j.rpy_half_unit)
        total += float(np.abs(change[near]).sum())
    return total


def verify_entry(entry: Entry, n: int = CORPUS_N, seed: int | None = None) -> CorpusRow:
    """One robot of the corpus verified (and its package's OPW file, where it has one): a row of
    `build_public_robots`, independent of every other row (the report builds them in parallel)."""
    from .. import defaults
    seed = defaults.DEFAULT_SEED if seed is None else seed
    result, error = _verify(entry.file, entry, n, seed)
    return CorpusRow(entry, result, error, compare_opw(entry, result, n, seed) if entry.opw else None)


def public_robots(root: Path, rows: Sequence[CorpusRow], n: int = CORPUS_N, seed: int | None = None
                  ) -> PublicRobotsResult:
    """The corpus's result from its rows (`verify_entry` of every `load_manifest(root)` entry, in order)."""
    from .. import defaults
    seed = defaults.DEFAULT_SEED if seed is None else seed
    entries = load_manifest(root)
    if [r.entry.id for r in rows] != [e.id for e in entries]:
        raise ValueError(f"rows must be the manifest's robots in its order ({len(entries)}), got {len(rows)} rows")
    repos = tuple(dict.fromkeys(e.repository for e in entries))
    return PublicRobotsResult(Path(root), tuple(rows), n, seed, repos)


def build_public_robots(root: Path = CORPUS, n: int = CORPUS_N, seed: int | None = None) -> PublicRobotsResult:
    """Verify every robot of the corpus at `root` (and its package's OPW file, where it has one)."""
    return public_robots(root, [verify_entry(e, n, seed) for e in load_manifest(root)], n, seed)
