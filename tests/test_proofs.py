"""crosscheck.paper.proofs: every verdict asserted, and a wrong transcription is caught."""
import pytest

import ref_impl as ri
from crosscheck.paper import printed, proofs

from helpers import PROOF_EXPECTED as EXPECTED
from helpers import expected_verdict as _expected


@pytest.fixture(scope="module", params=["symbolic", "irb1400"])
def verdicts(request, built):
    if request.param == "symbolic":                # the report's own run, shared for the session
        return list(built["proofs"].verdicts)
    return proofs.run_all(ri.IRB1400)


def test_every_verdict(verdicts):
    wrong = [(v.equation, v.claim, v.verdict, v.residual) for v in verdicts if v.verdict != _expected(v)]
    assert not wrong, wrong
    found = {(eq, p) for eq, p in EXPECTED for v in verdicts if v.equation == eq and v.claim.startswith(p)}
    assert found == set(EXPECTED)


def test_all_36_printed_jacobian_entries_hold_two_ways(verdicts):
    entries = [v for v in verdicts if v.equation == "(3.15)" and v.claim.startswith("J[")]
    assert len(entries) == 36
    assert all(v.holds and v.residual == "0" for v in entries)
    assert any(v.claim.startswith("general method (3.12)–(3.14) = body twist") and v.holds for v in verdicts)


def test_determinant_factorisation_is_derived(verdicts):
    det = [v for v in verdicts if v.equation == "(4.1)"]
    assert len(det) == 4 and all(v.holds for v in det)


def test_misprint_in_3_2_shows_the_correct_row(verdicts):
    (v,) = [v for v in verdicts if v.claim.startswith("dz6 =")]
    assert v.residual == "dx7 - dz7" and "dz6 = dz7" in v.note


def test_a_wrong_transcription_is_refuted(monkeypatch):
    table = [row[:] for row in printed.JACOBIAN]
    table[0][2] = table[0][2].replace("+ lam6*", "- lam6*")      # flip one sign of ∂x6/∂θ'3
    monkeypatch.setattr(printed, "JACOBIAN", table)
    (v,) = [v for v in proofs.run_all() if v.claim.startswith("J[1,3]")]
    assert v.verdict == proofs.MISPRINT and v.residual != "0"


def test_reduce_trig_decides_identities():
    s1, c1 = proofs.s[0], proofs.c[0]
    assert proofs.reduce_trig(s1 ** 2 + c1 ** 2 - 1) == 0
    assert proofs.reduce_trig(c1 ** 3 - c1 + c1 * s1 ** 2) == 0
    assert proofs.reduce_trig(s1 * c1) != 0


def test_an_erratum_that_vanishes_for_a_robots_lengths_holds_there(built):
    """A misprint whose residual is a multiple of l3 vanishes with l3 = 0 and not otherwise."""
    l3 = proofs.LENGTHS[2]
    fake = proofs.Verdict("c", "(x)", proofs.MISPRINT, "l3*s3", residual_expr=l3 * proofs.s[2])
    rx160 = ri.robots.catalogue()["staubli_rx160"]
    assert rx160.l3 == 0 and proofs.with_values([fake], rx160)[0].holds
    assert not proofs.with_values([fake], ri.IRB1400)[0].holds
