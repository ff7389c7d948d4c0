"""crosscheck.compare's verdicts at their boundaries: tests that kill mutants of Record and its helpers.

mutmut does not mutate properties (jac_ok, det_ok, near_ok, ok); benchmarks/mutation.py applies
hand mutants to them, and these tests are what kill those: each threshold is met exactly and then
missed by one ulp, and every failed check is named by `failures()`.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from crosscheck import compare
from crosscheck import samples as smp


def _record(**kw) -> compare.Record:
    base = dict(robot="r", library="lib", path="p", sample_set="random", n=1, fk_pos_max_mm=0.0, fk_rot_max=0.0,
                fk_ok=True, lin_max_mm=1.0, ang_max=1.0, lin_atol_mm=1.0, ang_atol=1.0,
                det_lu_ratio_max=1.0, det_sv_ratio_max=1.0)
    base.update(kw)
    return compare.Record(**base)


def _above(x: float) -> float:
    return float(np.nextafter(x, math.inf))


def test_a_record_exactly_at_every_bound_is_ok():
    rec = _record()
    assert rec.jac_ok and rec.det_ok and rec.near_ok and rec.ok
    assert rec.failures() == []


@pytest.mark.parametrize("field, check", [
    ("lin_max_mm", "jacobian"), ("ang_max", "jacobian"),
    ("det_lu_ratio_max", "det"), ("det_sv_ratio_max", "det"),
])
def test_one_ulp_beyond_a_bound_fails_and_is_named(field, check):
    rec = _record(**{field: _above(1.0)})
    assert not rec.ok
    assert rec.failures() == [check]
    assert getattr(rec, {"jacobian": "jac_ok", "det": "det_ok"}[check]) is False


def test_a_nan_measurement_is_a_failure_not_a_pass():
    assert not _record(lin_max_mm=math.nan).jac_ok
    assert not _record(det_lu_ratio_max=math.nan).det_ok
    assert not _record(det_sv_ratio_max=math.nan).det_ok


def test_fk_failure_is_named_first_and_fails_the_record():
    rec = _record(fk_ok=False)
    assert not rec.ok and rec.failures() == ["fk"]
    rec = _record(fk_ok=False, lin_max_mm=2.0, det_lu_ratio_max=2.0)
    assert rec.failures() == ["fk", "jacobian", "det"]


def test_chains_without_a_determinant_are_not_judged_on_it():
    rec = _record(has_det=False, det_lu_ratio_max=math.nan, det_sv_ratio_max=math.nan)
    assert rec.det_ok and rec.ok
    assert not _record(has_det=True, det_lu_ratio_max=math.nan).det_ok


def test_near_singular_checks_are_read_by_their_ok_suffix():
    rec = _record(near={"order": 1, "slope41_ok": True, "sign_lib_ok": True, "rank_at_zero": [5]})
    assert rec.near_ok and rec.ok and rec.failures() == []
    rec = _record(near={"order": 1, "slope41_ok": True, "sign_lib_ok": False, "rank_full_ok": False})
    assert not rec.near_ok and not rec.ok
    assert rec.failures() == ["sign_lib_ok", "rank_full_ok"]


def test_crosscheck_result_names_each_failing_record():
    good, bad = _record(), _record(sample_set="wrist", det_sv_ratio_max=2.0)
    res = compare.CrosscheckResult("r", 1, 1, [good, bad])
    assert not res.ok
    assert res.failures() == ["r/lib/p/wrist: det"]
    assert compare.CrosscheckResult("r", 1, 1, [good]).ok and compare.CrosscheckResult("r", 1, 1, [good]).failures() == []


# --- the near-singular helpers on data whose answers are known ----------------------------------------

def _line(order: float, eps: np.ndarray, c: float = 3.0) -> np.ndarray:
    return c * np.sign(eps) ** round(order) * np.abs(eps) ** order


def test_slopes_fit_each_base_and_side_separately():
    eps = np.tile(np.concatenate([np.logspace(-8, -4, 5), -np.logspace(-8, -4, 5)]), 2)
    base = np.repeat([0, 1], 10)
    det = np.where(base == 0, _line(1, eps), _line(2, eps, c=7.0))
    slopes = compare._slopes(eps, det, base, np.ones_like(eps, bool))
    assert np.allclose(slopes, [1, 1, 2, 2], rtol=0, atol=1e-12)
    keep = np.abs(eps) > 1e-5                                          # 2 points per side: no fit
    assert compare._slopes(eps, det, base, keep).size == 0
    keep = np.abs(eps) > 1e-7                                          # 3 points per side: a fit
    assert compare._slopes(eps, det, base, keep).size == 4


def test_sign_ok_compares_plus_and_minus_of_each_level_and_base():
    e = np.array([1e-6, -1e-6, 1e-5, -1e-5, 0.0])
    s = smp.SampleSet("wrist", np.zeros((10, 6)), ("wrist",), np.tile(e, 2), np.repeat([0, 1], 5))
    det = _line(1, s.eps)
    keep = np.ones(10, bool)
    assert compare._sign_ok(s, det, keep)
    flipped = det.copy()
    flipped[7] *= -1                                                   # base 1, ε = +1e-5
    assert not compare._sign_ok(s, flipped, keep)
    assert compare._sign_ok(s, flipped, keep & (np.arange(10) != 8))   # its partner not kept: not compared
    s2 = dataclasses.replace(s, factors=("wrist", "elbow"))            # order 2: same sign on both sides
    assert not compare._sign_ok(s2, det, keep)
    assert compare._sign_ok(s2, np.abs(det), keep)
