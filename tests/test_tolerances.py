"""Twin tests: every tolerance and verdict threshold passes today, fails at a small multiple of itself.

For each bound of `ref_impl.tolerances` and `crosscheck.tolerances`, the Section 4 agreement
(`Printed.half_unit`) and the cross-check's det-ratio threshold, a *case* evaluates the check that
the bound guards, through the code that decides it (`compare.compare`'s `Record` verdicts,
`section4`'s claims, `jacobian_rank`, or the suite's own comparison where the check lives in tests),
in three ways:

* today: the real quantity passes, and worst/tol is in the message;
* perturbed: the compared quantity moved by K = 3 tolerances fails;
* loosened: the same perturbed quantity passes once the bound is LOOSER = 10 times wider (via
  monkeypatch), so the perturbed test is the one that catches a loosened bound.

The det-ratio threshold of `Record.det_ok` (ratio ≤ 1) is a literal: the det_rounding_bound and
sv_product_atol cases drive a ratio of ≈ K through it, so a threshold raised past K fails them.
A case returns (verdict, worst/tol).  The sample sets are small and seeded: the file runs in seconds.
"""
from __future__ import annotations

import dataclasses
import math
import re
import types
from typing import Callable

import mpmath
import numpy as np
import pytest

import ref_impl as ri
from crosscheck import compare, section4
from crosscheck import libraries as lib
from crosscheck import samples as smp
from crosscheck.libraries import Provider
from crosscheck.paper import SECTION4, Printed
from crosscheck.tolerances import float32_origin_bounds, float64_bounds
from crosscheck.urdf import END_FRAME, parse_serial_chain, urdf_from_robot
from ref_impl.singularities import SHOULDER
from ref_impl.tolerances import (FD_STEP, FK_ROT_ATOL, RANK_RTOL, det_rounding_bound, factor_atol_mm, fd_atol,
                                 fk_atol_mm, jacobian_atol, jacobian_det_atol, root_atol_rad, sv_product_atol)

ROBOT = ri.IRB1400
SEED = 20261213
K = 3.0          # a perturbation of three tolerances must fail
LOOSER = 10.0    # ... and pass once the tolerance is ten times wider


@dataclasses.dataclass
class Ctx:
    """What the cases share: the Pinocchio provider, seeded sample sets with their references."""

    pin: Provider
    sets: dict[str, smp.SampleSet]
    refs: dict[str, tuple[np.ndarray, np.ndarray]]
    monkeypatch: pytest.MonkeyPatch | None = None

    def compare(self, p: Provider, name: str) -> compare.Record:
        return compare.compare(ROBOT, p, self.sets[name], self.refs[name])


@pytest.fixture(scope="module")
def shared():
    rng = np.random.default_rng(SEED)
    sets = {s.name: s for s in [smp.random_set(ROBOT, 200, rng)] + smp.near_singular_sets(ROBOT, rng, n_base=2)}
    refs = {n: (ri.forward_kinematics(ROBOT, s.q), ri.jacobian(ROBOT, s.q)) for n, s in sets.items()}
    return lib.get("pinocchio").reference_provider(ROBOT), sets, refs


@pytest.fixture
def ctx(shared, monkeypatch):
    return Ctx(*shared, monkeypatch=monkeypatch)


def _near(rec: compare.Record, key: str):
    return rec.near[key] if isinstance(rec.near, dict) else getattr(rec.near, key)


def _scaled(p: Provider, scale: float, fk=None, jacobian=None) -> Provider:
    """p with its FK/Jacobian replaced and its bounds multiplied by scale."""
    b = p.bounds
    bounds = dataclasses.replace(b, fk_atol_mm=b.fk_atol_mm * scale, fk_rot_atol=b.fk_rot_atol * scale,
                                 jac_atol=b.jac_atol * scale)
    return dataclasses.replace(p, fk=fk or p.fk, jacobian=jacobian or p.jacobian, bounds=bounds)


def _added(fn: Callable, index: tuple, amount: float) -> Callable:
    """fn with `amount` added to one entry of its output."""
    def g(q):
        out = np.array(fn(q), dtype=np.float64, copy=True)
        out[index] += amount
        return out
    return g


# --- the library's FK and ⁶J₆ entries: float64_bounds = ref_impl's fk_atol_mm, FK_ROT_ATOL, jacobian_atol ---

def case_fk_translation(c: Ctx, loosen: float, perturb: bool):
    p = c.pin
    assert p.fk_atol_mm == fk_atol_mm(ROBOT) == float64_bounds(ROBOT.reach_mm).fk_atol_mm
    fk = _added(p.fk, (0, 0, 3), K * p.fk_atol_mm) if perturb else None
    rec = c.compare(_scaled(p, loosen, fk=fk), "random")
    return rec.fk_ok, rec.fk_pos_max_mm / (loosen * p.fk_atol_mm)


def case_fk_rotation(c: Ctx, loosen: float, perturb: bool):
    p = c.pin
    assert p.fk_rot_atol == FK_ROT_ATOL
    fk = _added(p.fk, (0, 1, 2), K * p.fk_rot_atol) if perturb else None
    rec = c.compare(_scaled(p, loosen, fk=fk), "random")
    return rec.fk_ok, rec.fk_rot_max / (loosen * p.fk_rot_atol)


def _case_jacobian_entry(row: int):
    def case(c: Ctx, loosen: float, perturb: bool):
        p = c.pin
        assert np.array_equal(p.jac_atol, jacobian_atol(ROBOT))
        jac = _added(p.jacobian, (0, row, 4), K * p.jac_atol[row, 0]) if perturb else None
        rec = c.compare(_scaled(p, loosen, jacobian=jac), "random")
        worst = rec.lin_max_mm / rec.lin_atol_mm if row < 3 else rec.ang_max / rec.ang_atol
        return rec.jac_ok, worst
    return case


def _float32_origin_provider(robot: ri.Robot) -> Provider:
    """The robot's URDF with every origin number rounded to float32, as pytorch-kinematics 0.10 reads
    it, evaluated in float64: the error float32_origin_bounds is derived for, without torch."""
    urdf = urdf_from_robot(robot)
    exact = parse_serial_chain(urdf, END_FRAME)

    def f32(m):
        return re.sub(r"-?[0-9.]+(?:[eE][-+]?[0-9]+)?", lambda x: repr(float(np.float32(float(x.group(0))))), m.group(0))

    rounded = re.sub(r"<origin[^>]*/>", f32, urdf)
    chain = parse_serial_chain(rounded, END_FRAME)
    assert not np.array_equal(chain.xyz, exact.xyz), "rounding to float32 changed nothing"
    return Provider("float32 origins", "urdf", chain.forward_kinematics, chain.jacobian,
                    float32_origin_bounds(exact.rpy, exact.xyz, robot.reach_mm))


def case_float32_origin_bounds(c: Ctx, loosen: float, perturb: bool):
    p = _float32_origin_provider(ROBOT)
    fk = _added(p.fk, (0, 0, 3), K * p.fk_atol_mm) if perturb else None
    rec = c.compare(_scaled(p, loosen, fk=fk), "random")
    if not perturb:     # the rounding is real: beyond the float64 bound, within the float32 one
        assert fk_atol_mm(ROBOT) < rec.fk_pos_max_mm, rec.fk_pos_max_mm
    return rec.fk_ok, rec.fk_pos_max_mm / (loosen * p.fk_atol_mm)


# --- the determinant three ways: det_rounding_bound (LU), sv_product_atol (∏σ), the ratio ≤ 1 threshold ---

def case_det_rounding_bound(c: Ctx, loosen: float, perturb: bool):
    """det_LU of the library's J off by K·bound: column 0 of sample 0 scaled by (1 + δ), which
    moves det by δ·det (∏σ too, but its bound is ~75× wider here, so only LU is decided)."""
    p, s = c.pin, c.sets["random"]
    if perturb:
        J0 = p.jacobian(s.q[:1])
        bound = det_rounding_bound(J0, p.jac_atol) + jacobian_det_atol(ROBOT, ri.singular_factors(ROBOT, s.q[:1]))
        delta = K * float(bound[0]) / abs(float(np.linalg.det(J0)[0]))

        def jac(q, f=p.jacobian):
            J = np.array(f(q), copy=True)
            J[0, :, 0] *= 1 + delta
            return J
        p = dataclasses.replace(p, jacobian=jac)
    if loosen != 1:
        c.monkeypatch.setattr(compare, "det_rounding_bound", lambda J, a: loosen * det_rounding_bound(J, a))
    rec = c.compare(p, "random")
    return rec.det_ok, rec.det_lu_ratio_max


class _NumpySVDScaled:
    """numpy as compare.py sees it, with σ₁ of sample 0 scaled by (1 + δ): ∏σ off, the LU det untouched."""

    def __init__(self, delta: float):
        def svd(a, *args, **kw):
            out = np.linalg.svd(a, *args, **kw)
            if kw.get("compute_uv", True) is False and out.ndim == 2:
                out = out.copy()
                out[0, 0] *= 1 + delta
            return out
        self.linalg = types.SimpleNamespace(**{n: getattr(np.linalg, n) for n in dir(np.linalg) if not n.startswith("_")})
        self.linalg.svd = svd

    def __getattr__(self, name):
        return getattr(np, name)


def case_sv_product_atol(c: Ctx, loosen: float, perturb: bool):
    p, s = c.pin, c.sets["random"]
    if perturb:
        J0 = p.jacobian(s.q[:1])
        sv0 = np.linalg.svd(J0, compute_uv=False)
        bound = sv_product_atol(sv0, p.jac_atol) + jacobian_det_atol(ROBOT, ri.singular_factors(ROBOT, s.q[:1]))
        c.monkeypatch.setattr(compare, "np", _NumpySVDScaled(K * float(bound[0]) / float(np.prod(sv0))))
    if loosen != 1:
        c.monkeypatch.setattr(compare, "sv_product_atol", lambda sv, a: loosen * sv_product_atol(sv, a))
    rec = c.compare(p, "random")
    return rec.det_ok, rec.det_sv_ratio_max


# --- near-singular verdicts: SLOPE_BAND, RESOLVED --------------------------------------------------------

def _eps_of(s: smp.SampleSet, q: np.ndarray) -> np.ndarray:
    assert q.shape == s.q.shape and np.array_equal(q, s.q), "the provider is called with the set's q"
    return s.eps


def case_slope_band_library(c: Ctx, loosen: float, perturb: bool):
    """The library's det made ∝ ε^(order + K·SLOPE_BAND): column 0 of J scaled by |ε|^(K·band)."""
    p, s = c.pin, c.sets["wrist"]
    if perturb:
        k = K * compare.SLOPE_BAND

        def jac(q, f=p.jacobian):
            J = np.array(f(q), copy=True)
            J[:, :, 0] *= (np.abs(_eps_of(s, q)) ** k)[:, None]
            return J
        p = dataclasses.replace(p, jacobian=jac)
    band = compare.SLOPE_BAND
    if loosen != 1:
        c.monkeypatch.setattr(compare, "SLOPE_BAND", loosen * band)
    rec = c.compare(p, "wrist")
    dev = max(abs(_near(rec, "slope_lib_min") - s.order), abs(_near(rec, "slope_lib_max") - s.order))
    return _near(rec, "slope_lib_ok"), dev / (loosen * band)


def case_slope_band_41(c: Ctx, loosen: float, perturb: bool):
    """(4.1) as the cross-check evaluates it made ∝ ε^(order + K·SLOPE_BAND) on the wrist set."""
    s = c.sets["wrist"]
    if perturb:
        real = ri.jacobian_det
        k = K * compare.SLOPE_BAND

        def det(robot, q):
            out = real(robot, q)
            return out * np.abs(_eps_of(s, np.asarray(q))) ** k if np.shape(q) == s.q.shape else out
        c.monkeypatch.setattr(compare.ri, "jacobian_det", det)
    band = compare.SLOPE_BAND
    if loosen != 1:
        c.monkeypatch.setattr(compare, "SLOPE_BAND", loosen * band)
    rec = c.compare(c.pin, "wrist")
    dev = max(abs(_near(rec, "slope41_min") - s.order), abs(_near(rec, "slope41_max") - s.order))
    return _near(rec, "slope41_ok"), dev / (loosen * band)


def case_resolved(c: Ctx, loosen: float, perturb: bool):
    """RESOLVED decides which library dets the sign check reads.  The library's det is given the wrong
    sign at +ε wherever both ±ε are resolved but by less than LOOSER·RESOLVED: the check must see it;
    a RESOLVED ten times higher would not read those samples (a lenient check)."""
    p, s = c.pin, c.sets["wrist"]
    J = p.jacobian(s.q)
    lu_atol = det_rounding_bound(J, p.jac_atol) + jacobian_det_atol(ROBOT, ri.singular_factors(ROBOT, s.q))
    resolution = np.abs(np.linalg.det(J)) / lu_atol / compare.RESOLVED        # ≥ 1: read by the check
    partner = {(b, e): i for i, (b, e) in enumerate(zip(s.base, s.eps))}
    flip = np.array([e > 0 and 1 <= min(resolution[i], resolution[partner[(b, -e)]]) < LOOSER
                     for i, (b, e) in enumerate(zip(s.base, s.eps))])
    assert flip.any(), "no ε level is resolved by less than LOOSER·RESOLVED: choose another set"
    if perturb:
        def jac(q, f=p.jacobian):
            out = np.array(f(q), copy=True)
            out[flip, :, 0] *= -1
            return out
        p = dataclasses.replace(p, jacobian=jac)
    if loosen != 1:
        c.monkeypatch.setattr(compare, "RESOLVED", loosen * compare.RESOLVED)
    rec = c.compare(p, "wrist")
    # the quantity is a sign: report how close the flipped samples come to the threshold (≤ 1: read)
    return _near(rec, "sign_lib_ok"), loosen / float(resolution[flip].min())


case_resolved.sign_only = True      # a wrong sign has no "worst/tol" beyond the threshold itself


# --- ref_impl's own bounds, where the checks live in the suite ------------------------------------------

def _fd_jacobian(q: np.ndarray, h: float = FD_STEP) -> np.ndarray:
    """Body Jacobian by central differences of ri.forward_kinematics (as tests/test_jacobian.py)."""
    R = ri.forward_kinematics(ROBOT, q)[..., :3, :3]
    cols = []
    for j in range(6):
        step = np.eye(6)[j] * h
        dT = (ri.forward_kinematics(ROBOT, q + step) - ri.forward_kinematics(ROBOT, q - step)) / (2 * h)
        W = np.swapaxes(R, -1, -2) @ dT[..., :3, :3]
        w = 0.5 * np.stack([W[..., 2, 1] - W[..., 1, 2], W[..., 0, 2] - W[..., 2, 0], W[..., 1, 0] - W[..., 0, 1]], -1)
        cols.append(np.concatenate([np.einsum("...kr,...k->...r", R, dT[..., :3, 3]), w], -1))
    return np.stack(cols, -1)


def case_fd_atol(c: Ctx, loosen: float, perturb: bool):
    q = c.sets["random"].q
    J = ri.jacobian(ROBOT, q)
    if perturb:
        J[0, 1, 2] += K * fd_atol(ROBOT)[1, 0]
    ratio = np.abs(_fd_jacobian(q) - J) / (loosen * fd_atol(ROBOT))
    return bool(np.all(ratio <= 1)), float(ratio.max())


def _shoulder_roots(n: int = 500):
    theta2 = np.random.default_rng(SEED).uniform(-math.pi, math.pi, n)
    roots = ri.singular_theta3_double_star(ROBOT, theta2)
    ok = ~np.isnan(roots[:, 0])
    q = np.zeros((int(ok.sum()), 2, 6))
    q[..., 1], q[..., 2] = theta2[ok, None], roots[ok]
    return q.reshape(-1, 6)


def _case_root_zero(loosened: str):
    """|shoulder factor at a computed Θ'3**| ≤ factor_atol_mm + root_atol_rad·R (tests/test_singularities.py):
    the root moved so that the factor is K bounds off; `loosened` names the bound made LOOSER wider."""
    def case(c: Ctx, loosen: float, perturb: bool):
        fa, ra = factor_atol_mm(ROBOT), root_atol_rad()
        R = math.hypot(ROBOT.lambda4, ROBOT.l3)
        bound = fa + ra * R
        q = _shoulder_roots()
        if perturb:
            slope = -ROBOT.l3 * np.cos(q[:, 1] + q[:, 2]) - ROBOT.lambda4 * np.sin(q[:, 1] + q[:, 2])  # ∂f/∂θ'3
            q[:, 2] += K * bound / slope
        fa, ra = (fa * loosen, ra) if loosened == "factor_atol_mm" else (fa, ra * loosen)
        ratio = np.abs(ri.singular_factors(ROBOT, q)[:, SHOULDER]) / (fa + ra * R)
        return bool(np.all(ratio <= 1)), float(ratio.max())
    return case


def case_section4_zero_det(c: Ctx, loosen: float, perturb: bool):
    """The claim "det = 0 at Θ'3(1)**": |(4.1)| ≤ |l2 f1 f2|·(factor_atol_mm + root_atol_rad·R)."""
    q6 = section4.fig6_configuration(ROBOT, 0)
    f = ri.singular_factors(ROBOT, q6)
    bound = abs(ROBOT.l2 * f[0] * f[1]) * (factor_atol_mm(ROBOT) + root_atol_rad() * math.hypot(ROBOT.l3, ROBOT.lambda4))
    if perturb:
        real = ri.jacobian_det
        c.monkeypatch.setattr(section4.ri, "jacobian_det", lambda robot, q: real(robot, q) + K * bound)
    if loosen != 1:
        c.monkeypatch.setattr(section4, "factor_atol_mm", lambda robot: loosen * factor_atol_mm(robot))
        c.monkeypatch.setattr(section4, "root_atol_rad", lambda *a: loosen * root_atol_rad(*a))
    claim = next(x for x in section4.section4_claims(ROBOT) if x.key == "det_theta3_dstar")
    return claim.ok, abs(claim.value) / (loosen * bound)


def case_jacobian_det_atol(c: Ctx, loosen: float, perturb: bool):
    """|jacobian_det − (4.1) evaluated exactly (mpmath, 40 digits) at the same θ'| ≤ jacobian_det_atol."""
    q = c.sets["random"].q[:60]
    det = ri.jacobian_det(ROBOT, q)
    bound = jacobian_det_atol(ROBOT, ri.singular_factors(ROBOT, q))
    r = ROBOT
    with mpmath.workdps(40):
        def exact(t):
            t = [mpmath.mpf(float(x)) for x in t]
            s2, s3, c3, s5 = mpmath.sin(t[1]), mpmath.sin(t[2]), mpmath.cos(t[2]), mpmath.sin(t[4])
            s23, c23 = mpmath.sin(t[1] + t[2]), mpmath.cos(t[1] + t[2])
            return float(-r.l2 * s5 * (r.lambda4 * c3 - r.l3 * s3) * (-r.l2 * s2 - r.l3 * s23 + r.lambda4 * c23 + r.l1))
        ref = np.array([exact(t) for t in q])
    if perturb:
        det[0] += K * bound[0]
    ratio = np.abs(det - ref) / (loosen * bound)
    return bool(np.all(ratio <= 1)), float(ratio.max())


def _wrist_q_at_sigma_ratio(target: float) -> np.ndarray:
    """A configuration θ'5 = t beside the wrist locus whose σ_min/σ_max (dimensionless ⁶J₆) is `target`."""
    q = np.array([0.3, 0.2, -0.4, 0.5, 1e-6, 0.7])

    def ratio(t):
        qq = q.copy()
        qq[4] = t
        sv = np.linalg.svd(ri.dimensionless_jacobian(ROBOT, ri.jacobian(ROBOT, qq)), compute_uv=False)
        return sv[-1] / sv[0]
    t = 1e-6 * target / ratio(1e-6)                  # σ_min ∝ θ'5 near the locus
    q[4] = t
    assert ratio(t) == pytest.approx(target, rel=1e-6)
    return q


def case_rank_rtol_singular(c: Ctx, loosen: float, perturb: bool):
    """"Rank 5 on the wrist locus": at θ'5 = 0 today; perturbed, σ_min/σ_max = K·RANK_RTOL must be rank 6."""
    q = np.array([0.3, 0.2, -0.4, 0.5, 0.0, 0.7]) if not perturb else _wrist_q_at_sigma_ratio(K * RANK_RTOL)
    sv = np.linalg.svd(ri.dimensionless_jacobian(ROBOT, ri.jacobian(ROBOT, q)), compute_uv=False)
    rank = int(ri.jacobian_rank(ROBOT, q, rtol=loosen * RANK_RTOL))
    return rank == 5, float(sv[-1] / sv[0]) / (loosen * RANK_RTOL)


def case_rank_rtol_regular(c: Ctx, loosen: float, perturb: bool):
    """"Rank 6 beside the locus": at θ'5 = Δθ'5min today; perturbed, σ_min/σ_max = RANK_RTOL/K must be rank 5."""
    if perturb:
        q = _wrist_q_at_sigma_ratio(RANK_RTOL / K)
    else:
        q = np.array([0.3, 0.2, -0.4, 0.5, ri.minimal_increment(), 0.7])
    sv = np.linalg.svd(ri.dimensionless_jacobian(ROBOT, ri.jacobian(ROBOT, q)), compute_uv=False)
    rank = int(ri.jacobian_rank(ROBOT, q, rtol=RANK_RTOL / loosen))
    return rank == 6, (RANK_RTOL / loosen) / float(sv[-1] / sv[0])


CASES = {
    "fk_atol_mm": case_fk_translation,
    "FK_ROT_ATOL": case_fk_rotation,
    "jacobian_atol-linear": _case_jacobian_entry(1),
    "jacobian_atol-angular": _case_jacobian_entry(4),
    "float32_origin_bounds": case_float32_origin_bounds,
    "det_rounding_bound": case_det_rounding_bound,
    "sv_product_atol": case_sv_product_atol,
    "SLOPE_BAND-library": case_slope_band_library,
    "SLOPE_BAND-(4.1)": case_slope_band_41,
    "RESOLVED": case_resolved,
    "fd_atol": case_fd_atol,
    "factor_atol_mm": _case_root_zero("factor_atol_mm"),
    "root_atol_rad": _case_root_zero("root_atol_rad"),
    "factor_and_root_atol-section4_zero": case_section4_zero_det,
    "jacobian_det_atol": case_jacobian_det_atol,
    "RANK_RTOL-singular": case_rank_rtol_singular,
    "RANK_RTOL-regular": case_rank_rtol_regular,
}


@pytest.mark.parametrize("name", list(CASES))
def test_passes_today(name, ctx):
    ok, ratio = CASES[name](ctx, 1.0, False)
    assert ok and ratio <= 1, f"{name}: worst/tol = {ratio:.3g}"


@pytest.mark.parametrize("name", list(CASES))
def test_fails_at_three_tolerances(name, ctx):
    ok, ratio = CASES[name](ctx, 1.0, True)
    assert not ok, f"{name}: a quantity {K:g} tolerances off passed (worst/tol = {ratio:.3g})"
    assert ratio > 1 or getattr(CASES[name], "sign_only", False), f"{name}: worst/tol = {ratio:.3g}"


@pytest.mark.parametrize("name", list(CASES))
def test_a_tenfold_looser_tolerance_would_pass_it(name, ctx):
    ok, ratio = CASES[name](ctx, LOOSER, True)
    assert ok, f"{name}: still failing with the tolerance ×{LOOSER:g} (worst/tol = {ratio:.3g}): the twin proves nothing"


# --- the Section 4 agreement: half a unit of the last printed digit ---------------------------------------

@pytest.fixture(scope="module")
def claims():
    return section4.section4_claims(ROBOT)


AT_PRECISION = ["delta_min", "det_theta5_plus", "det_theta5_minus", "theta3_star", "theta3_dstar_1", "theta3_dstar_2",
                "det_theta3_plus", "det_theta3_minus"]


@pytest.mark.parametrize("key", AT_PRECISION)
def test_section4_agreement_twin(key, claims, monkeypatch):
    p = SECTION4[key]
    claim = next(c for c in claims if c.key == key)
    today = abs(claim.value - p.value) / p.half_unit
    assert claim.ok and today <= 1, f"{key}: worst/tol = {today:.3g}"
    away = claim.value + K * p.half_unit * (1.0 if claim.value >= p.value else -1.0)
    off = section4._at_printed_precision(key, away)
    assert not off.ok, f"{key}: {K:g} half-units off passed (worst/tol = {abs(away - p.value) / p.half_unit:.3g})"
    half = Printed.half_unit
    monkeypatch.setattr(Printed, "half_unit", property(lambda self: LOOSER * half.fget(self)))
    assert section4._at_printed_precision(key, away).ok


def test_section4_bound_twin(claims, monkeypatch):
    """A printed bound ("≤ 3.6·10⁻³ mm") holds to half a unit: a displacement K half-units above it fails."""
    p = SECTION4["gripper_bound_theta5"]
    claim = next(c for c in claims if c.key == "gripper_bound_theta5")
    assert claim.ok, f"worst/tol = {(claim.value - p.value) / p.half_unit:.3g}"
    over = p.value + K * p.half_unit
    assert not section4._as_bound("gripper_bound_theta5", over, "").ok
    half = Printed.half_unit
    monkeypatch.setattr(Printed, "half_unit", property(lambda self: LOOSER * half.fget(self)))
    assert section4._as_bound("gripper_bound_theta5", over, "").ok


def test_section4_claims_see_a_determinant_off_by_three_half_units(monkeypatch):
    """Through the public path: (4.1) moved by K half-units of −5.7653·10³ makes that claim fail."""
    p = SECTION4["det_theta5_plus"]
    real = ri.jacobian_det
    monkeypatch.setattr(section4.ri, "jacobian_det", lambda robot, q: real(robot, q) + K * p.half_unit)
    failed = {c.key for c in section4.section4_claims(ROBOT) if not c.ok}
    assert {"det_theta5_plus", "det_theta5_minus"} <= failed
