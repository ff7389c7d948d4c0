"""Proofs and IK scenarios for every catalogue robot (parametrised)."""
import pytest

from crosscheck import ik_scenarios as sc
from crosscheck import proofs
from ref_impl import robots as rb

from helpers import expected_verdict as _expected

CATALOGUE = rb.catalogue()


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_proofs_hold_with_every_robots_exact_values(name):
    verdicts = proofs.run_all(CATALOGUE[name])
    wrong = [(v.equation, v.claim, v.verdict, v.residual) for v in verdicts if v.verdict != _expected(v)]
    assert not wrong, wrong
    assert sum(v.holds for v in verdicts if v.equation == "(3.15)" and v.claim.startswith("J[")) == 36


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_guarded_ik_passes_every_singular_lin_of_every_robot(name):
    records = sc.run_all(CATALOGUE[name])
    guarded = [r for r in records if r.method == "guarded" and "beside" not in r.scenario]
    assert guarded and all(r.success for r in guarded), [(r.scenario, r.message) for r in guarded if not r.success]
    plain_home = [r for r in records if r.method == "plain" and "singular home" in r.scenario]
    assert plain_home and plain_home[0].status == "singular"
