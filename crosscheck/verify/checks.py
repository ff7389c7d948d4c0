"""The checks of an in-family robot, each returning a `Check` (its verdict, how many comparisons it
made, figures as JSON values, the named failures, and the evidence `crosscheck.render.verify` draws):

``pose``       the file's tip pose by every library that reads the file (Pinocchio, pytorch-kinematics)
               — or the OPW closed form — against base·T₆(θ'(q))·tool, and its body Jacobian against
               `vendor_flange_jacobian`, at random q within the file's limits;
``crosscheck`` `compare.run`: FK, ⁶J₆ and det (4.1) against every registered library on random and
               near-singular samples;
``proofs``     the SymPy proofs for all lengths evaluated at the robot's exact values (the errata that
               vanish for it named); fails if our own derivations disagree;
``loci``       `locus_reachability` within the θ' limits, each reachable locus witnessed by a
               configuration within the limits where every library's ⁶J₆ is rank-deficient;
``ik``         the LIN scenarios of `ik.scenarios.plan(robot)` (feasible LINs only; a zero without one
               is named, not judged), guarded IK against the baselines.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

import ref_impl as ri
from ref_impl import robots as rb
from ref_impl.tolerances import FK_ROT_ATOL, RANK_RTOL, fk_atol_mm, jacobian_atol

from .. import libraries as lib
from .. import urdf as ur
from ..failures import Failure
from .chain import ChainInfo
from .load import Source, SourceKind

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
#: The pose reproduction an in-family file is expected to reach [mm] (printed beside the measured
#: figure); the check itself uses the derived bound `pose_bounds`, which is far smaller for files
#: written with exact right angles.
POSE_TARGET_MM = 1e-6
#: θ'2 grid on which a configuration on the shoulder locus is looked for (only to have a witness:
#: whether the locus is reachable is decided exactly by `ref_impl.locus_reachability`); 20001 points
#: over a range ≤ 2π step by ≤ 3·10⁻⁴ rad, far finer than any interval of reachable θ'2 of a real arm.
WITNESS_GRID = 20001


class Verdict(enum.Enum):
    """What a check concluded.  NOT_JUDGED: the tool could not carry the check out (the reason says
    why); it is neither a disagreement nor an agreement and does not change the exit status."""

    AGREES = "agrees"
    DISAGREES = "FAILED"
    NOT_JUDGED = "not judged"


@dataclass(frozen=True)
class Check:
    """One check of an in-family robot: its verdict, how many comparisons it made, a summary, figures
    (JSON values), the failures (exactly when it disagrees), why it was not judged, and the typed
    evidence the report renders (`data`).  An agreement that compared nothing cannot be built."""

    name: str
    verdict: Verdict
    compared: int
    summary: str
    figures: dict = field(default_factory=dict)
    failures: tuple[Failure, ...] = ()
    reason: str = ""
    data: Any = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.verdict, Verdict):
            raise TypeError(f"verdict must be a Verdict, got {self.verdict!r}")
        if (self.verdict is Verdict.DISAGREES) != bool(self.failures):
            raise ValueError(f"check {self.name!r}: a check fails exactly when it names a failure")
        if self.verdict is Verdict.AGREES and self.compared < 1:
            raise ValueError(f"check {self.name!r}: an agreement that compared nothing is no check")
        if (self.verdict is Verdict.NOT_JUDGED) != bool(self.reason):
            raise ValueError(f"check {self.name!r}: a check is not judged exactly when it says why")

    @property
    def ok(self) -> bool:
        """Whether the check agrees (a check not judged is not ok, and not failed either)."""
        return self.verdict is Verdict.AGREES

    @property
    def judged(self) -> bool:
        return self.verdict is not Verdict.NOT_JUDGED


def judge(name: str, compared: int, summary: str, figures: dict, failures, data=None) -> Check:
    """The check's verdict from its failures: DISAGREES if any, else AGREES (it compared something)."""
    failures = tuple(failures)
    return Check(name, Verdict.DISAGREES if failures else Verdict.AGREES, compared, summary, figures, failures,
                 data=data)


def not_judged(name: str, reason: str, figures: dict | None = None, data=None) -> Check:
    """A check the tool could not carry out, and why."""
    return Check(name, Verdict.NOT_JUDGED, 0, reason, figures or {}, reason=" ".join(reason.split()), data=data)


@dataclass(frozen=True)
class PoseWitness:
    """One way of computing the file's tip pose in the base frame: its label, FK q (n, k) → (n, 4, 4)
    [mm], body Jacobian at the tip (None if it has none), its position [mm] and rotation bounds, and
    the library provider it comes from (None: ref_impl's own closed forms)."""

    label: str
    fk: Callable[[np.ndarray], np.ndarray]
    jacobian: Callable[[np.ndarray], np.ndarray] | None
    position_atol_mm: float
    rotation_atol: float
    provider: lib.Provider | None = None

    @property
    def float32_origins(self) -> bool:
        return self.provider is not None and self.provider.bounds.float32_origins


def pose_bounds(robot: ri.Robot, fit: rb.FamilyFit, rounding_rad: float = 0.0) -> tuple[float, float]:
    """(position [mm], rotation) bound of |file pose − base·T₆(θ'(q))·tool| from the derivation alone:
    ref_impl's chain rounding (fk_atol_mm, FK_ROT_ATOL) plus the departure of the file from the exact
    family geometry the model assumes — each tilt η moves the flange by ≤ TILT_GAIN·η·reach, each
    offset δ by δ (`FamilyFit.residual_mm`, `residual_rad`) — plus the origin angles read as
    multiples of π/2 (`ChainInfo.rounding_rad`, Σ|Δ|): each Δ turns the rest of the chain rigidly,
    moving the flange by ≤ Δ·reach and turning it by Δ."""
    tilt = TILT_GAIN * fit.residual_rad
    return (fk_atol_mm(robot) + fit.residual_mm + (tilt + rounding_rad) * robot.reach_mm,
            FK_ROT_ATOL + tilt + rounding_rad)


def file_samples(info: ChainInfo, n: int, rng: np.random.Generator) -> np.ndarray:
    """n joint vectors q (n, k) of the file, uniform within its limits [rad]."""
    return rng.uniform(info.lower, info.upper, size=(n, len(info.lower)))


def _opw_witnesses(source: Source, robot: ri.Robot, figures: dict) -> list[PoseWitness]:
    direct = rb.robot_from_opw(source.opw)
    dh = np.array([[getattr(r, k) for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")]
                   for r in (direct, robot)])
    figures["dh_direct_map_max_diff_mm"] = float(np.abs(dh[0] - dh[1]).max())
    atol, ratol = 2 * fk_atol_mm(robot), 2 * FK_ROT_ATOL
    return [PoseWitness("OPW closed form (ref_impl.robots.opw_forward_kinematics)",
                        lambda x: rb.opw_forward_kinematics(source.opw, x), None, atol, ratol),
            PoseWitness("direct map l1 = a1, l2 = c2, l3 = −a2, λ1 = c1, λ4 = c3, λ6 = c4 (robot_from_opw)",
                        lambda x: rb.vendor_flange_pose(direct, x), None, atol, ratol)]


def _urdf_witnesses(source: Source, info: ChainInfo, pos_b: float, rot_b: float,
                    libraries: Sequence[str] | None) -> tuple[list[PoseWitness], list[str]]:
    """Every library's reading of the file (in the base frame), and a failure for each library that
    could not read it."""
    model = ur.read_urdf(source.urdf)
    chain = ur.serial_chain(model.path(model.root, info.tip), info.tip)
    to_base = np.linalg.inv(info.root_to_base)
    names = lib.available() if libraries is None else lib.check_names(libraries)
    witnesses, failures = [], []
    for name in names:
        try:
            providers = lib.get(name).chain_providers(source.urdf, info.tip, chain)
        except lib.UnreadableDescription as exc:
            failures.append(Failure(f"could not read the file: {exc.message}", f"pose: {exc.library}"))
            continue
        witnesses += [PoseWitness(f"{p.library} {p.path}", lambda x, p=p: to_base @ p.fk(x), p.jacobian,
                                  p.fk_atol_mm + pos_b, p.fk_rot_atol + rot_b, p) for p in providers]
    return witnesses, failures


def pose_check(source: Source, info: ChainInfo, fit: rb.FamilyFit, n: int, rng: np.random.Generator,
               libraries: Sequence[str] | None) -> Check:
    robot = fit.robot
    q = file_samples(info, n, rng)
    T_model = rb.vendor_flange_pose(robot, q)
    pos_b, rot_b = pose_bounds(robot, fit, info.rounding_rad)
    rows, compared = [], 0
    figures: dict[str, Any] = {"samples": n, "jacobian_samples": min(n, FLANGE_JACOBIAN_N),
                               "model_position_bound_mm": pos_b, "model_rotation_bound": rot_b}
    if source.kind is SourceKind.OPW:
        witnesses, failures = _opw_witnesses(source, robot, figures), []
    else:
        witnesses, failures = _urdf_witnesses(source, info, pos_b, rot_b, libraries)
    if not witnesses:
        return judge("pose", 0, "no library reads this file", figures,
                     failures or (Failure("no library reads URDF chains", "pose"),))
    J_model = rb.vendor_flange_jacobian(robot, q[:FLANGE_JACOBIAN_N])
    tool_arm = float(np.linalg.norm(np.asarray(robot.tool)[:3, 3]))
    for w in witnesses:
        T = w.fk(q)
        dp = np.linalg.norm(T[:, :3, 3] - T_model[:, :3, 3], axis=1)
        dr = np.abs(T[:, :3, :3] - T_model[:, :3, :3]).max(axis=(1, 2))
        compared += len(q)
        row = {"witness": w.label, "position_max_mm": float(dp.max()), "position_bound_mm": w.position_atol_mm,
               "rotation_max": float(dr.max()), "rotation_bound": w.rotation_atol, "worst_sample": int(np.argmax(dp))}
        if dp.max() > w.position_atol_mm or dr.max() > w.rotation_atol:
            failures.append(Failure(f"tip pose off by {dp.max():.3g} mm / {dr.max():.3g} (bounds "
                                    f"{w.position_atol_mm:.3g} mm / {w.rotation_atol:.3g})", f"pose: {w.label}",
                                    float(dp.max()), w.position_atol_mm,
                                    f"at q = {np.round(q[int(np.argmax(dp))], 6).tolist()}"))
        if w.jacobian is not None:
            J = w.jacobian(q[:FLANGE_JACOBIAN_N])
            # the library's entries within its jac_atol; the model's: ⁶J₆'s bound through the adjoint (one
            # rotation and a cross product with |p_tool|), plus the geometry residual of the file
            ja = jacobian_atol(robot)
            atol_j = w.provider.jac_atol + 2 * ja + 2 * ja[3:4] * tool_arm + np.array(
                [[pos_b]] * 3 + [[rot_b]] * 3)
            ratio = float((np.abs(J - J_model) / atol_j).max())
            row["jacobian_ratio_max"] = ratio
            compared += len(J)
            if ratio > 1:
                failures.append(Failure(f"body Jacobian of the tip off by {ratio:.3g}× its bound", f"pose: {w.label}",
                                        ratio, 1.0))
        rows.append(row)
    figures["witnesses"] = rows
    f64 = [r["position_max_mm"] for r, w in zip(rows, witnesses) if not w.float32_origins]
    f32 = [r["position_max_mm"] for r, w in zip(rows, witnesses) if w.float32_origins]
    figures["position_max_mm"] = max(f64) if f64 else math.nan
    figures["position_max_float32_origins_mm"] = max(f32) if f32 else math.nan
    summary = (f"tip pose of the file = base·T6(θ'(q))·tool within {figures['position_max_mm']:.2g} mm by the "
               f"float64 witnesses (target {POSE_TARGET_MM:g} mm)" + (
                   f", {max(f32):.2g} mm by the parsers that round origins to float32 (within their bounds)"
                   if f32 else "") + f"; {n} samples × {len(rows)} witnesses, body Jacobians at "
               f"{min(n, FLANGE_JACOBIAN_N)}")
    return judge("pose", compared, summary, figures, failures)


def crosscheck_check(robot: ri.Robot, n: int, seed: int, libraries: Sequence[str] | None) -> Check:
    from ..compare import engine as compare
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
               f"{len(res.records)} records, {compared} comparisons, {'all agree' if ok else 'DISAGREEMENT'}" + "".join(
                   f"; near-singular set {u.name} not judged: {u.reason}" for u in res.unbuilt))
    failures = tuple(Failure(f.what, f"crosscheck: {f.where}", f.measured, f.bound) for f in res.failures)
    return judge("crosscheck", compared, summary, {"libraries": per_lib, "records": len(res.records),
                                                   "not_judged_sets": {u.name: u.reason for u in res.unbuilt}},
                 failures if compared else (Failure("no comparison made", "crosscheck"),), res)


def symbolic_proofs():
    """The SymPy proofs with symbolic lengths (`crosscheck.paper.proofs.symbolic_proofs`, once per process)."""
    from ..paper import proofs
    return proofs.symbolic_proofs()


def proofs_check(robot: ri.Robot) -> Check:
    """Every printed claim for the robot's exact lengths: the proofs for all lengths evaluated at them
    (`proofs.with_values`); an erratum may vanish here.  Fails if our own derivations disagree."""
    from ..paper import proofs
    symbolic = symbolic_proofs()
    verdicts = proofs.with_values(symbolic.verdicts, robot)
    failures = tuple(Failure(f.what, f"proofs: {f.where}", detail=f.detail) for f in symbolic.failures)
    vanished = [v.claim for v, s in zip(verdicts, symbolic.verdicts) if v.holds and not s.holds]
    entries = sum(v.holds for v in verdicts if v.equation == "(3.15)" and v.claim.startswith("J["))
    holds = sum(v.holds for v in verdicts)
    summary = (f"{holds} of {len(verdicts)} claims hold with these lengths ({entries} of the 36 entries of (3.15)), "
               "each proved for all lengths and evaluated at these"
               + (f"; errata that vanish here: {'; '.join(vanished)}" if vanished else "")
               if not failures else f"{len(failures)} of our own derivations disagree: no verdict stands")
    return judge("proofs", len(verdicts), summary,
                 {"claims": len(verdicts), "hold": holds, "jacobian_entries_hold": entries,
                  "errata_that_vanish_here": vanished}, failures, tuple(verdicts))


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


def loci_check(robot: ri.Robot, q_random: np.ndarray, libraries: Sequence[str] | None) -> Check:
    reach = ri.locus_reachability(robot)
    witnesses = locus_witnesses(robot)
    names = lib.available() if libraries is None else lib.check_names(libraries)
    dist = np.abs(ri.singular_distances(robot, q_random)).min(axis=0)       # nearest random sample, per locus
    figures, failures, compared = {}, [], 0
    for k, locus in enumerate(("wrist", "elbow", "shoulder")):
        q = witnesses[locus]
        entry = {"reachable": bool(reach[locus]["reachable"]), "nearest_random_sample": float(dist[k])}
        if reach[locus]["reachable"] and q is None:
            failures.append(Failure("reachable, but no configuration on it within the limits was found",
                                    f"loci: {locus}"))
        if q is not None:
            entry["witness"] = q.tolist()
            if not ri.within_limits(robot, q):
                failures.append(Failure(f"witness {np.round(q, 6).tolist()} outside the limits", f"loci: {locus}"))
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
                    failures.append(Failure(f"{name}'s ⁶J₆ has full rank at the witness (σmin/σmax = {ratios[name]:.3g})",
                                            f"loci: {locus}", ratios[name], RANK_RTOL))
            entry["sigma_ratio"] = ratios
        figures[locus] = entry
    reachable = [x for x in ("wrist", "elbow", "shoulder") if figures[x]["reachable"]]
    with_jacobian = sorted({n for x in reachable if figures[x].get("sigma_ratio") for n in figures[x]["sigma_ratio"]})
    summary = (f"reachable within the limits: {', '.join(reachable)}; each witnessed rank-deficient by "
               f"{len(with_jacobian)} libraries with a Jacobian ({', '.join(with_jacobian)})"
               if not failures else "; ".join(str(f) for f in failures))
    if not reachable and not failures:
        return not_judged("loci", "no singular locus lies within the limits: there is no rank deficiency to "
                                  "witness", figures)
    return judge("loci", compared, summary, figures, failures)


#: The IK backend of the ik check where numba is installed (the accel extra): the compiled iteration,
#: equal to the numpy reference (tests/test_ik_numba.py) and, on the corpus's ABB IRB 2400 (21 LINs ×
#: 5 methods), 0.3 s against 10.8 s for numpy (both warm); else numpy.
IK_BACKEND = "numba"


def ik_check(robot: ri.Robot) -> Check:
    """Section 5's LINs about every reachable zero (`ik.scenarios.plan`): judged on the zeros about which
    a LIN fits the limits (feasible on OPW's analytic branch), the others named, not judged."""
    from ..ik import scenarios as sc
    from ref_impl import ik
    backend = IK_BACKEND if IK_BACKEND in ik.available_backends() else "numpy"
    result = sc.run_all(robot, partial=True, backend=backend)
    records = list(result.records)
    guarded = [r for r in records if r.method == sc.GUARDED]
    singular = result.singular()
    left_out = {f"{u.zero.locus.value} {u.zero.label}": u.reason for u in result.undesigned}
    if result.undesigned and not singular:
        return not_judged("ik", "no LIN could be designed: " + "; ".join(u.reason for u in result.undesigned),
                          {"not_judged_zeros": left_out})
    # judged as the scenarios judge them: every LIN on or through a locus and every random LIN must be
    # solved within the gripper bound; the LINs 1 mm beside a locus are reported, not judged
    failures = tuple(Failure(f.what, f"ik: {f.where}", f.measured, f.bound, f.detail) for f in result.failures)
    baselines = {m: sum(not x.success for x in result.singular(m)) for m in sc.METHODS if m != sc.GUARDED}
    summary = (f"guarded IK solves {sum(r.success for r in singular)} of {len(singular)} LINs on or through a "
               f"singular configuration ({sum(r.success for r in guarded)} of {len(guarded)} LINs in all, "
               f"those 1 mm beside a locus reported, not judged); baselines failing on the singular ones: "
               + ", ".join(f"{m} {k}" for m, k in baselines.items()))
    if left_out:
        summary += f"; not judged (no LIN fits the limits): {', '.join(left_out)}"
    figures = {"scenarios": [{"scenario": r.scenario, "method": r.method, "success": r.success,
                              "max_position_error_mm": r.max_position_error_mm, "guard_events": r.guard_events}
                             for r in records], "baseline_failures": baselines, "not_judged_zeros": left_out,
               "backend": backend}
    return judge("ik", sum(r.n_via_points for r in guarded), summary, figures,
                 failures if guarded else (Failure("no scenario was run", "ik"),), tuple(records))
