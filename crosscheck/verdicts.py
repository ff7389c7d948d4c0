"""The verdict layer of the reports: for each report, claim id → verdict, read from its typed result
(`report.REPORTS`), written to ``reports/verdicts.json`` beside the markdown.

A verdict here is what a report decides — a printed claim holds, a comparison agrees, a locus is
reachable, a LIN is solved, a check of a public robot agrees or is not judged — never a measured
number: measurements (errors in units of u, det ratios, iteration counts, gripper errors) are
rounding-level by nature and change in their last digits with the BLAS kernel, while each verdict
compares them with a bound far above rounding.  Outcomes a method's rounding decides (the plain
step at a Jacobian singular to working precision, OPW's branch at a pose on its rim or on z0:
`crosscheck.ik.rounding`) are counted apart, never as solved or stopped.

The layer is the same on every IEEE-754 machine; tests/test_report.py compares a fresh run with the
committed file claim by claim.
"""
from __future__ import annotations

import json
from typing import Callable

#: Verdict words.
HOLDS, FAILS = "holds", "does not hold"
AGREES, DISAGREES, NOT_JUDGED = "agrees", "disagrees", "not judged"
SOLVED, STOPPED = "solved", "stopped"
REACHABLE, UNREACHABLE = "reachable", "unreachable"


def _word(ok: bool, yes: str, no: str) -> str:
    return yes if ok else no


def paper_reproduction(result) -> dict[str, str]:
    return {c.id: _word(c.holds, HOLDS, FAILS) for c in result.claims}


def proofs(result) -> dict[str, str]:
    return {v.claim: str(v.verdict) for v in result.verdicts}


def _crosscheck_result(prefix: str, res) -> dict[str, str]:
    out = {f"{prefix} {r.where}": _word(r.ok, AGREES, DISAGREES) for r in res.records}
    out.update({f"{prefix} {u.name}": NOT_JUDGED for u in res.unbuilt})
    return out


def crosscheck(result) -> dict[str, str]:
    out: dict[str, str] = {}
    for res in result.family + result.arms:
        out.update(_crosscheck_result(res.robot, res))
    out["analytic truth"] = (NOT_JUDGED if result.truth is None                 # None without OPW
                             else _word(not result.truth.failures, AGREES, DISAGREES))
    return out


def accuracy(result) -> dict[str, str]:
    return {f"{r.factor} ε = {r.eps:.0e}: within 16u(1 + π/ε)": _word(result.ratio_to_bound(r) <= 1, HOLDS, FAILS)
            for r in result.rows}


def _reach(reach: dict) -> dict[str, str]:
    return {locus: _word(bool(v["reachable"]), REACHABLE, UNREACHABLE) for locus, v in reach.items()}


def singularities(result) -> dict[str, str]:
    return _reach(result.reach)


def ik(result) -> dict[str, str]:
    out = {f"{r.scenario} / {r.method}": _word(r.success, SOLVED, STOPPED) for r in result.scenarios.records}
    out.update({f"{t.scenario} / {t.method}: within the paper's budget": _word(t.within_paper_budget, HOLDS, FAILS)
                for t in result.truth or ()})                                 # None without OPW
    return out


def ik_peers(result) -> dict[str, str]:
    """Every window of every method solved or stopped, except those decided by rounding, and the
    report's counts (`PeersResult.counts`: those decided by rounding counted apart)."""
    out = {f"{rp.robot.name} {r.scenario} / {r.method}": _word(r.success, SOLVED, STOPPED)
           for rp in result.robots for r in rp.records if not r.decided_by_rounding}
    out.update({k: str(v) for k, v in result.counts().items()})
    return out


def robots(result) -> dict[str, str]:
    out: dict[str, str] = {}
    for row in result.rows:
        name = row.robot.name
        out.update({f"{name} {k}": v for k, v in _reach(row.reach).items()})
        out[f"{name} crosscheck"] = _word(row.crosscheck.ok, AGREES, DISAGREES)
        out[f"{name} vendor chain"] = _word(row.vendor_ok, AGREES, DISAGREES)
    return out


def public_robots(result) -> dict[str, str]:
    out: dict[str, str] = {}
    for row in result.rows:
        rid = row.entry.id
        if row.result is None:
            out[rid] = "bad input"
            continue
        out[rid] = row.result.family_verdict
        for c in row.result.checks:
            out[f"{rid} {c.name}"] = c.verdict.value
            for zero in c.figures.get("not_judged_zeros", {}) if c.name == "ik" else ():
                out[f"{rid} ik {zero}"] = NOT_JUDGED
        if row.opw is not None:
            for c in row.opw.result.checks if row.opw.result is not None else ():
                out[f"{rid} OPW file {c.name}"] = c.verdict.value
            agrees = row.opw.agrees
            out[f"{rid} OPW file against the URDF"] = NOT_JUDGED if agrees is None else _word(agrees, AGREES, DISAGREES)
    return out


#: Report name → its verdicts.
VERDICTS: dict[str, Callable[[object], dict[str, str]]] = {
    "paper_reproduction": paper_reproduction, "proofs": proofs, "crosscheck": crosscheck, "accuracy": accuracy,
    "singularities": singularities, "ik": ik, "ik_peers": ik_peers, "robots": robots, "public_robots": public_robots,
}


def of(name: str, result) -> dict[str, str]:
    """The verdicts of report `name`'s typed result; failures of the suite counted with them."""
    out = dict(VERDICTS[name](result))
    out["failures of the suite"] = str(len(result.failures))
    return out


def dumps(verdicts: dict[str, dict[str, str]]) -> str:
    """verdicts.json's text: sorted keys, one claim per line, so that a diff names the claim."""
    return json.dumps(verdicts, ensure_ascii=False, indent=1, sort_keys=True) + "\n"
