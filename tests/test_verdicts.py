"""crosscheck.verdicts: each report's claims and their verdicts, words not numbers, one per claim id,
a verdict that follows its claim, and the same verdicts under other BLAS kernels (the BLAS thread
count, which the reports fix at one: tests/test_report.py)."""
import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import ref_impl as ri
from crosscheck import report, verdicts

from helpers import crosscheck_record

#: The reports cheap enough to build here (the others are checked on the session's run, tests/test_report.py).
CHEAP = ("paper_reproduction", "accuracy", "singularities")
WORDS = {verdicts.HOLDS, verdicts.FAILS, verdicts.AGREES, verdicts.DISAGREES, verdicts.NOT_JUDGED, verdicts.SOLVED,
         verdicts.STOPPED, verdicts.REACHABLE, verdicts.UNREACHABLE}


@pytest.fixture(scope="module")
def results():
    return {name: report.REPORTS[name].build() for name in CHEAP}


def test_every_report_has_its_verdicts():
    assert set(verdicts.VERDICTS) == set(report.REPORTS)


@pytest.mark.parametrize("name", CHEAP)
def test_a_verdict_is_a_word_and_the_suite_s_failures_a_count(results, name):
    v = verdicts.of(name, results[name])
    assert v.pop("failures of the suite") == "0"
    assert v and set(v.values()) <= WORDS


def test_each_printed_claim_is_one_entry_with_its_verdict(results):
    res = results["paper_reproduction"]
    v = verdicts.paper_reproduction(res)
    assert len(v) == len(res.claims) == 18
    assert sum(x == verdicts.FAILS for x in v.values()) == sum(not c.holds for c in res.claims) == 2
    first = res.claims[0]
    flipped = dataclasses.replace(res, claims=(dataclasses.replace(first, holds=not first.holds),) + res.claims[1:])
    assert verdicts.paper_reproduction(flipped)[first.id] != v[first.id]


def test_a_locus_out_of_reach_is_unreachable(results):
    res = results["singularities"]
    reach = {k: dict(x) for k, x in res.reach.items()}
    reach["wrist"]["reachable"] = False
    assert verdicts.singularities(dataclasses.replace(res, reach=reach))["wrist"] == verdicts.UNREACHABLE
    assert verdicts.singularities(res)["wrist"] == verdicts.REACHABLE


def test_an_accuracy_row_holds_up_to_its_bound_and_is_named_by_its_factor_and_distance():
    from types import SimpleNamespace
    rows = [SimpleNamespace(factor="S5", eps=1e-3, ratio=1.0), SimpleNamespace(factor="C3*", eps=2.5e-7, ratio=1.0001)]
    v = verdicts.accuracy(SimpleNamespace(rows=rows, ratio_to_bound=lambda r: r.ratio))
    assert v == {"S5 ε = 1e-03: within 16u(1 + π/ε)": verdicts.HOLDS, "C3* ε = 2e-07: within 16u(1 + π/ε)": verdicts.FAILS}


def test_the_file_is_sorted_json_one_entry_a_line_with_its_symbols_as_written():
    assert verdicts.dumps({"b": {"θ'5 = 0": "holds"}, "a": {"z": "fails", "y": "holds"}}) == (
        '{\n "a": {\n  "y": "holds",\n  "z": "fails"\n },\n "b": {\n  "θ\'5 = 0": "holds"\n }\n}\n')


def test_the_file_has_one_claim_per_line_in_order():
    text = verdicts.dumps({"b": {"y": "holds", "x": "agrees"}, "a": {"z": "solved"}})
    assert json.loads(text) == {"a": {"z": "solved"}, "b": {"x": "agrees", "y": "holds"}}
    assert text.splitlines()[1:3] == [' "a": {', '  "z": "solved"'] and text.endswith("}\n")



# -- the reports only a full build reaches, from small typed results ------------------------------

def _truth(*failures):
    """The analytic truth of the cross-check as its verdict reads it: only whether it failed."""
    from types import SimpleNamespace
    return SimpleNamespace(failures=tuple(failures))


def test_a_crosscheck_claim_is_each_comparison_of_the_family_and_the_arms_and_a_set_not_built_is_not_judged():
    from crosscheck.compare import engine, samples, suite
    from crosscheck.failures import Failure
    family = engine.CrosscheckResult("irb1400", 1, 10, (crosscheck_record(True), crosscheck_record(False, sample_set="wrist")),
                                     (samples.Unbuilt("shoulder", "no configuration within the limits"),))
    arm = engine.CrosscheckResult("ur5", 1, 10, (crosscheck_record(True, robot="ur5"),))
    result = suite.CrosscheckReport((family,), (arm,), _truth())
    assert verdicts.crosscheck(result) == {
        "irb1400 irb1400/pinocchio/dh/random": verdicts.AGREES,
        "irb1400 irb1400/pinocchio/dh/wrist": verdicts.DISAGREES,
        "irb1400 shoulder": verdicts.NOT_JUDGED,
        "ur5 ur5/pinocchio/dh/random": verdicts.AGREES,
        "analytic truth": verdicts.AGREES}
    refuted = dataclasses.replace(result, truth=_truth(Failure("2 samples outside every branch", "opw truth irb1400")))
    assert verdicts.crosscheck(refuted)["analytic truth"] == verdicts.DISAGREES
    assert verdicts.of("crosscheck", refuted)["failures of the suite"] == "2"


def test_an_ik_claim_is_each_lin_of_each_method_solved_or_stopped_and_each_within_the_paper_s_budget_or_not():
    from types import SimpleNamespace
    from crosscheck.ik import scenarios, truth
    records = (SimpleNamespace(scenario="through wrist", method="guarded", success=True),
               SimpleNamespace(scenario="through wrist", method="plain", success=False))
    rows = (truth.IKTruthRow("through wrist", "guarded", 40, 0.0, 0, 0, 0.0, True),
            truth.IKTruthRow("random 0", "dls", 40, 0.0, 0, 0, 1.0, False))
    v = verdicts.ik(scenarios.IKReport(SimpleNamespace(records=records), rows))
    assert v == {"through wrist / guarded": verdicts.SOLVED, "through wrist / plain": verdicts.STOPPED,
                 "through wrist / guarded: within the paper's budget": verdicts.HOLDS,
                 "random 0 / dls: within the paper's budget": verdicts.FAILS}


def test_an_ik_peers_claim_is_each_window_solved_or_stopped_but_one_decided_by_rounding_is_only_counted():
    from types import SimpleNamespace
    kr16 = ri.robots.catalogue()["kuka_kr16_2"]

    def window(scenario, method, success, rounding):
        return SimpleNamespace(scenario=scenario, method=method, success=success, decided_by_rounding=rounding)

    records = (window("through wrist", "guarded", True, False), window("through wrist", "plain", False, False),
               window("through elbow", "plain", False, True))
    counts = {"plain | kuka_kr16_2 | through | of": 1, "plain | kuka_kr16_2 | through | decided by rounding": 1,
              "plain | kuka_kr16_2 | through elbow | rounding from": 7}
    result = SimpleNamespace(robots=(SimpleNamespace(robot=kr16, records=records),), counts=lambda: counts)
    assert verdicts.ik_peers(result) == {
        "kuka_kr16_2 through wrist / guarded": verdicts.SOLVED, "kuka_kr16_2 through wrist / plain": verdicts.STOPPED,
        "plain | kuka_kr16_2 | through | of": "1", "plain | kuka_kr16_2 | through | decided by rounding": "1",
        "plain | kuka_kr16_2 | through elbow | rounding from": "7"}


def test_without_the_analytic_solver_the_truth_is_not_judged_and_no_budget_is_claimed():
    """py-opw-kinematics is what the analytic truth needs: without it `build_truth` and the IK report's
    truth rows are None, and the verdict layer says what it could not judge instead of failing."""
    from types import SimpleNamespace
    from crosscheck.compare import engine, suite
    from crosscheck.ik import scenarios
    family = engine.CrosscheckResult("irb1400", 1, 10, (crosscheck_record(True),))
    v = verdicts.of("crosscheck", suite.CrosscheckReport((family,), (), None))
    assert v == {"irb1400 irb1400/pinocchio/dh/random": verdicts.AGREES, "analytic truth": verdicts.NOT_JUDGED,
                 "failures of the suite": "0"}
    records = (SimpleNamespace(scenario="through wrist", method="guarded", success=True),)
    assert verdicts.ik(scenarios.IKReport(SimpleNamespace(records=records), None)) == {
        "through wrist / guarded": verdicts.SOLVED}


def test_a_catalogue_robot_s_claims_are_its_loci_its_crosscheck_and_its_vendor_chain():
    from crosscheck.compare import engine, suite
    robot = ri.robots.catalogue()["abb_irb2400"]
    reach = ri.locus_reachability(robot)
    assert [bool(reach[k]["reachable"]) for k in ("wrist", "elbow", "shoulder")] == [True, False, True]
    agreeing = suite.RobotRow(robot, reach, engine.CrosscheckResult(robot.name, 1, 10, (crosscheck_record(True, robot.name),)),
                              0.0, 0.0, True)
    refuted = suite.RobotRow(robot, reach, engine.CrosscheckResult(robot.name, 1, 10, (crosscheck_record(False, robot.name),)),
                             1.0, 1.0, False)
    assert verdicts.robots(suite.RobotsReport((agreeing,))) == {
        "abb_irb2400 wrist": verdicts.REACHABLE, "abb_irb2400 elbow": verdicts.UNREACHABLE,
        "abb_irb2400 shoulder": verdicts.REACHABLE,
        "abb_irb2400 crosscheck": verdicts.AGREES, "abb_irb2400 vendor chain": verdicts.AGREES}
    v = verdicts.robots(suite.RobotsReport((refuted,)))
    assert (v["abb_irb2400 crosscheck"], v["abb_irb2400 vendor chain"]) == (verdicts.DISAGREES, verdicts.DISAGREES)


def test_a_proof_s_claim_carries_what_the_proof_found():
    from crosscheck.paper import proofs
    result = proofs.ProofsResult("symbolic", (proofs.Verdict("det ⁶J₆ (4.1)", "(4.1)", proofs.HOLDS, "0"),
                                              proofs.Verdict("entry (2, 3) of (3.15)", "(3.15)", proofs.MISPRINT, "l3")))
    assert verdicts.proofs(result) == {"det ⁶J₆ (4.1)": "holds", "entry (2, 3) of (3.15)": "misprint"}


# -- the same verdicts under other numerical environments --------------------------------------------

#: The reports whose verdicts are rebuilt under another BLAS kernel: every one but the IK peers, whose
#: counts tests/test_ik_rounding.py compares across kernels, the public corpus, minutes long, and the
#: proofs, whose verdicts SymPy decides in exact arithmetic (a remainder is 0 or it is not; no BLAS).
CROSS_KERNEL = ("paper_reproduction", "crosscheck", "accuracy", "singularities", "ik", "robots")
#: OpenBLAS kernels this x86-64 OpenBLAS offers besides the one it picks.
ENVIRONMENTS = ({"OPENBLAS_CORETYPE": "Sandybridge"}, {"OPENBLAS_CORETYPE": "Prescott"})
_SNIPPET = """
import json, sys, threadpoolctl
from crosscheck import report, verdicts
layer = {n: verdicts.of(n, report.REPORTS[n].build()) for n in sys.argv[1:]}
kernels = sorted({i.get("architecture") for i in threadpoolctl.threadpool_info() if i.get("user_api") == "blas"})
print(json.dumps({"kernels": kernels, "verdicts": layer}))
"""


def _kernels() -> list[str]:
    import threadpoolctl
    return sorted({i.get("architecture") for i in threadpoolctl.threadpool_info() if i.get("user_api") == "blas"})


@pytest.mark.slow
@pytest.mark.parametrize("env", ENVIRONMENTS, ids=lambda e: ",".join(f"{k}={v}" for k, v in e.items()))
def test_the_verdicts_are_the_committed_ones_under_another_numerical_environment(env):
    committed = json.loads((Path(__file__).resolve().parent.parent / "reports" / report.VERDICTS_FILE).read_text("utf-8"))
    run = subprocess.run([sys.executable, "-c", _SNIPPET, *CROSS_KERNEL], env={**os.environ, **env},
                         capture_output=True, text=True, check=True, cwd=Path(__file__).resolve().parent.parent)
    out = json.loads(run.stdout.strip().splitlines()[-1])
    if out["kernels"] == _kernels():
        pytest.skip(f"{env}: OpenBLAS runs the same kernel here ({out['kernels']})")
    differ = [f"{name}: {claim!r}: committed {committed[name].get(claim)!r}, under {env} {v.get(claim)!r}"
              for name, v in out["verdicts"].items() for claim in sorted(set(v) | set(committed[name]))
              if v.get(claim) != committed[name].get(claim)]
    assert not differ, "\n".join(differ[:20])
