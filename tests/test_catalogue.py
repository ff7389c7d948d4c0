"""Proofs and IK scenarios for every catalogue robot (parametrised; long, so marked slow)."""
import pytest

from crosscheck.ik import scenarios as sc
from crosscheck.paper import proofs
from ref_impl import robots as rb

from helpers import expected_verdict as _expected

CATALOGUE = rb.catalogue()
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def symbolic():
    """The proofs with symbolic lengths (what the proofs report and verify's proofs check read)."""
    return proofs.symbolic_proofs().verdicts


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_proofs_hold_with_every_robots_exact_values(name, symbolic):
    """The whole derivation afresh with the robot's exact lengths: every claim has its expected
    verdict, and `with_values` (the symbolic residuals evaluated at the lengths, what verify runs)
    gives every verdict and residual of it (RX160: l3 = 0)."""
    verdicts = proofs.run_all(CATALOGUE[name])
    wrong = [(v.equation, v.claim, v.verdict, v.residual) for v in verdicts if v.verdict != _expected(v)]
    assert not wrong, wrong
    assert sum(v.holds for v in verdicts if v.equation == "(3.15)" and v.claim.startswith("J[")) == 36
    fast = proofs.with_values(symbolic, CATALOGUE[name])
    assert ([(v.equation, v.claim, v.verdict, v.residual) for v in fast]
            == [(v.equation, v.claim, v.verdict, v.residual) for v in verdicts])


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_guarded_ik_passes_every_singular_lin_of_every_robot(name):
    res = sc.run_all(CATALOGUE[name], methods={k: sc.METHODS[k] for k in ("guarded", "plain")})
    assert res.failures == (), [str(f) for f in res.failures]
    assert res.record(sc.scenario_name(sc.ScenarioKind.HOME), "plain").status == sc.SINGULAR
