"""crosscheck.report: each report marks an injected failure, and the CLI exits 1 naming it; the
committed reports are a fresh run (the verdict of every claim, the text up to its numbers); worker
processes give the bytes of this one, and every build and render runs on one BLAS thread."""
import dataclasses
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import ref_impl as ri
from crosscheck.paper import accuracy, proofs, section4
from crosscheck.compare import engine as compare
from crosscheck import report
from crosscheck.compare import suite
from crosscheck.ik import truth
from crosscheck.failures import Failure
from crosscheck.render import (ENVIRONMENT_HEADING, Report, crosscheck as render_crosscheck, numerical_environment,
                                robots as render_robots)
from crosscheck.__main__ import main

from helpers import crosscheck_record


def _result(*records) -> compare.CrosscheckResult:
    return compare.CrosscheckResult("irb1400", 1, 10, tuple(records))


def test_a_record_fails_only_on_what_it_compared():
    assert crosscheck_record(True).ok and crosscheck_record(True).failures == ()
    assert [f.what for f in crosscheck_record(False).failures] == ["jacobian"]
    fk_only = dataclasses.replace(crosscheck_record(True), jacobian_compared=False)
    assert [name for name, _ in fk_only.checks()] == ["fk"]
    with pytest.raises(ValueError, match="at least one sample"):
        dataclasses.replace(crosscheck_record(True), n=0)


def test_a_crosscheck_result_of_nothing_is_an_error():
    with pytest.raises(ValueError, match="no comparison was made"):
        _result()


def test_crosscheck_report_marks_an_injected_failure():
    bad = suite.CrosscheckReport((_result(crosscheck_record(True), crosscheck_record(False)),), ())
    assert tuple(map(str, bad.failures)) == ("crosscheck irb1400/pinocchio/dh/random: jacobian",)
    # the render needs one float32 and one float64 record for its prose
    f32 = dataclasses.replace(crosscheck_record(True), library="pytorch_kinematics", path="urdf/autodiff", float32_origins=True)
    text, verdict = render_crosscheck.render_crosscheck(suite.CrosscheckReport((_result(crosscheck_record(False), f32),), ()), "x.png")
    assert "DISAGREES: jacobian" in text and verdict == "1 of 2 comparisons agree within their tolerances"


def test_section4_findings_are_not_failures_but_an_undecided_claim_is():
    result = section4.build_section4()
    assert {c.id for c in result.findings} == {"gripper_bound_theta3@worst", "gripper_bound_sum@worst"}
    assert result.failures == ()
    broken = dataclasses.replace(result, claims=result.claims[:-1] + (dataclasses.replace(result.claims[-1], value=math.nan),))
    assert broken.failures and "typical_accuracy" in str(broken.failures[0])
    with pytest.raises(ValueError, match="unique"):
        dataclasses.replace(result, claims=result.claims + result.claims[:1])


def test_proofs_report_marks_our_own_derivations_disagreeing():
    agree = proofs.Verdict("general method = body twist", "(3.12)–(3.14)", proofs.MISPRINT, "s1", internal=True)
    result = proofs.ProofsResult("symbolic", (agree,))
    assert result.failures and "body twist" in str(result.failures[0])


def test_accuracy_report_marks_a_row_outside_the_bound():
    bound = float(accuracy.conditioning_bound(1e-6)) / accuracy.U
    row = accuracy.AccuracyRow("wrist", 1e-6, {accuracy.REFERENCE_WAY: 3 * bound}, 1.0)
    assert accuracy.AccuracyResult("irb1400", (row,)).failures


def test_robots_report_marks_a_vendor_chain_outside_its_bound():
    robot = ri.robots.catalogue()["abb_irb2400"]
    row = suite.RobotRow(robot, ri.locus_reachability(robot), _result(crosscheck_record(True)), 1.0, 1.0, False)
    assert row.failures and "vendor chain" in str(row.failures[0])
    text, verdict = render_robots.render_robots(suite.RobotsReport((row,)), {robot.name: "x.png"})
    assert "DISAGREES" in text and "DISAGREES for some" in verdict


@pytest.mark.parametrize("name", list(report.REPORTS))
def test_cli_exits_1_naming_an_injected_failure_of_every_report(name, monkeypatch, tmp_path, capsys):
    injected = Report(f"{name}.md", "text\n", "verdict", (Failure("injected failure", name),))
    monkeypatch.setitem(report.REPORTS, name, report.Maker(lambda: None, lambda result, out_dir: injected))
    assert main(["report", "--only", name, "--out", str(tmp_path)]) == 1
    assert f"FAILED {name}: injected failure" in capsys.readouterr().err
    assert (tmp_path / f"{name}.md").read_text() == "text\n"


def test_report_only_rejects_an_unknown_name(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["report", "--only", "nope"])
    assert exc.value.code == 2


def test_make_rejects_an_unknown_report(tmp_path):
    with pytest.raises(ValueError, match="unknown report"):
        report.make("nope", tmp_path)


def test_a_build_in_worker_processes_gives_the_bytes_of_a_build_in_this_one(tmp_path):
    names = ["paper_reproduction", "singularities"]
    here, there = report.build(names, jobs=1), report.build(names, jobs=2)
    assert list(here) == list(there) == names
    for name in names:
        a, b = report.make(name, tmp_path / "here", here[name]), report.make(name, tmp_path / "there", there[name])
        assert a.text == b.text and a.verdict == b.verdict
    figures = sorted(p.name for p in (tmp_path / "here" / "figures").iterdir())
    assert figures and figures == sorted(p.name for p in (tmp_path / "there" / "figures").iterdir())
    for f in figures:
        assert (tmp_path / "here" / "figures" / f).read_bytes() == (tmp_path / "there" / "figures" / f).read_bytes(), f


@pytest.mark.parametrize("names, jobs, message", [(["nope"], 1, "unknown reports"), (None, 0, "jobs must be"),
                                                  (None, True, "jobs must be"), (None, 1.5, "jobs must be")])
def test_build_rejects_an_unknown_report_and_a_bad_number_of_jobs(names, jobs, message):
    with pytest.raises(ValueError, match=message):
        report.build(names, jobs=jobs)


_ADOPTED = """
from crosscheck import report
from crosscheck.paper import proofs
from crosscheck.verify import corpus
one = (proofs.Verdict("a claim", "(4.1)", proofs.HOLDS, "0"),)
given = proofs.ProofsResult("symbolic", one)
entry = {e.id: e for e in corpus.load_manifest()}["ur_ur5e"]
row = report._task("public_robots", entry, given)          # as a worker of report.build runs a part
assert row.result is not None and not row.result.in_family, row
assert proofs.symbolic_proofs() is given, "the worker derived its own proofs"
proofs.adopt_symbolic_proofs(proofs.ProofsResult("symbolic", one))
assert proofs.symbolic_proofs() is given, "a second result replaced the first"
print("adopted")
"""


def test_a_corpus_part_reads_the_symbolic_proofs_of_the_parent_instead_of_deriving_them():
    """build() computes a report's shared value (the corpus's: the symbolic proofs, 10 s of SymPy) once,
    in the parent, and passes it to every part; the worker keeps the first it gets."""
    assert report.REPORTS["public_robots"].parts.shared is report._corpus_shared
    run = subprocess.run([sys.executable, "-c", _ADOPTED], capture_output=True, text=True,
                         cwd=Path(__file__).resolve().parent.parent)
    assert run.returncode == 0 and run.stdout.split() == ["adopted"], run.stderr[-2000:]
    with pytest.raises(TypeError, match="ProofsResult of symbolic_proofs"):
        proofs.adopt_symbolic_proofs(proofs.ProofsResult("IRB-1400", (proofs.Verdict("c", "(4.1)", proofs.HOLDS, ""),)))


def test_the_named_reports_are_written_from_what_was_built_and_the_rest_built_here(tmp_path, monkeypatch):
    """write_reports(only=…): each named report's markdown (and figures) in out_dir, from `built` where
    given, else built (here: jobs=1); the index and verdicts.json only for a full run, each of them
    exactly what write_index and write_verdicts make of the reports."""
    from crosscheck import verdicts
    names = ("paper_reproduction", "singularities")
    given = {"singularities": report.REPORTS["singularities"].build()}
    built_here = []
    real = report.REPORTS["paper_reproduction"].build
    monkeypatch.setitem(report.REPORTS, "paper_reproduction", dataclasses.replace(
        report.REPORTS["paper_reproduction"], build=lambda: built_here.append(1) or real()))
    reps = report.write_reports(tmp_path / "out", only=names, built=given)
    assert [r.name for r in reps] == ["paper_reproduction.md", "singularities.md"] and built_here == [1]
    assert reps[1].result is given["singularities"]
    for r in reps:
        assert (tmp_path / "out" / r.name).read_text(encoding="utf-8") == r.text
    assert not (tmp_path / "out" / "README.md").exists() and not (tmp_path / "out" / report.VERDICTS_FILE).exists()
    report.write_index(tmp_path / "out", reps)
    assert (tmp_path / "out" / "README.md").read_text(encoding="utf-8") == (
        report.GENERATED + "# Reports\n\n" + "".join(f"- [{r.name}]({r.name}): {r.verdict}\n" for r in reps))
    report.write_verdicts(tmp_path / "out", reps)
    assert json.loads((tmp_path / "out" / report.VERDICTS_FILE).read_text(encoding="utf-8")) == {
        r.name.removesuffix(".md"): verdicts.of(r.name.removesuffix(".md"), r.result) for r in reps}


def test_report_builds_use_one_worker_per_core_this_process_may_run_on(monkeypatch):
    assert report.default_jobs() == len(os.sched_getaffinity(0))
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0})     # pinned to one of three cores: one
    monkeypatch.setattr(os, "cpu_count", lambda: 3)
    assert report.default_jobs() == 1
    monkeypatch.delattr(os, "sched_getaffinity")                   # no affinity to ask: every core
    assert report.default_jobs() == 3
    monkeypatch.setattr(os, "cpu_count", lambda: None)                 # unknown: one
    assert report.default_jobs() == 1


def test_the_corpus_result_is_joined_from_its_rows_in_the_manifests_order():
    from crosscheck.verify import corpus
    rows = [corpus.CorpusRow(e, None, "not read") for e in corpus.load_manifest()]
    assert [r.entry.id for r in corpus.public_robots(corpus.CORPUS, rows).rows] == [r.entry.id for r in rows]
    with pytest.raises(ValueError, match="manifest's robots in its order"):
        corpus.public_robots(corpus.CORPUS, rows[::-1])
    with pytest.raises(ValueError, match="manifest's robots in its order"):
        corpus.public_robots(corpus.CORPUS, rows[1:])


def test_a_corpus_part_is_its_robot_verified_with_the_parent_s_proofs_and_the_parts_join_in_the_manifest_order(
        monkeypatch):
    """What a worker of build() runs for one robot of the corpus (`Parts.build`), here in this process,
    and the parent's join of the rows into the corpus's result."""
    from crosscheck.verify import corpus
    monkeypatch.setattr(proofs, "_symbolic", proofs._symbolic)        # what this process adopts is given back after
    given = proofs._symbolic or proofs.ProofsResult("symbolic", (proofs.Verdict("a claim", "(4.1)", proofs.HOLDS, "0"),))
    entries = corpus.load_manifest()
    ur5e = {e.id: e for e in entries}["ur_ur5e"]
    row = report._corpus_part(ur5e, given)
    assert row.entry == ur5e and row.result is not None and not row.result.in_family, row     # UR: offset wrist
    assert proofs.symbolic_proofs() is given
    rows = [row if e.id == ur5e.id else corpus.CorpusRow(e, None, "not read") for e in entries]
    joined = report._corpus_join(rows)
    assert (joined.root, joined.rows, joined.n) == (corpus.CORPUS, tuple(rows), corpus.CORPUS_N)


def test_a_report_is_written_by_the_report_function_of_its_render_module_imported_when_written(tmp_path, monkeypatch):
    import types
    write = report._renderer("probe")                               # crosscheck.render.probe: not there yet
    module = types.ModuleType("crosscheck.render.probe")
    module.report = lambda result, out_dir: Report("probe.md", f"{result} in {out_dir.name}\n", "ok")
    monkeypatch.setitem(sys.modules, "crosscheck.render.probe", module)
    assert write("the typed result", tmp_path / "out") == Report("probe.md", "the typed result in out\n", "ok")


def test_the_main_table_is_that_of_the_result_given_else_of_a_fresh_build():
    from crosscheck.render.paper_reproduction import claims_table
    result = section4.build_section4()
    two = dataclasses.replace(result, claims=result.claims[:2])
    assert report.main_table(two) == claims_table(two.claims) and len(report.main_table(two).splitlines()) == 2 + 2
    assert report.main_table() == claims_table(result.claims)


def test_the_index_and_the_verdicts_file_are_utf8_whatever_the_locale(tmp_path, ascii_locale):
    from crosscheck import verdicts
    result = report.REPORTS["accuracy"].build()
    reps = [Report("accuracy.md", "text\n", "every row within 16u(1 + π/ε)", result=result)]
    report.write_index(tmp_path, reps)
    report.write_verdicts(tmp_path, reps)
    assert (tmp_path / "README.md").read_text(encoding="utf-8") == (
        report.GENERATED + "# Reports\n\n- [accuracy.md](accuracy.md): every row within 16u(1 + π/ε)\n")
    layer = json.loads((tmp_path / report.VERDICTS_FILE).read_text(encoding="utf-8"))
    assert layer == {"accuracy": verdicts.of("accuracy", result)}
    assert any("ε" in claim for claim in layer["accuracy"])             # the claims name ε: not ASCII


#: The README robot's file as the repository names it (the README shows this path).
README_FILE = "tests/data/public_robots/ros-industrial__kuka_experimental/kuka_kr6_support/urdf/kr6r700sixx.xacro"


def _readme_corpus(tip: str | None = None):
    """The corpus's result as the README's example reads it: the README robot read and classified,
    with one check (the others are not read); `tip` given to its entry."""
    from crosscheck import defaults
    from crosscheck.verify import checks, corpus
    from crosscheck.verify.classify import classify_source
    from crosscheck.verify.load import load
    from crosscheck.verify.run import VerifyResult
    rows = []
    for e in corpus.load_manifest():
        if e.id != report.README_ROBOT:
            rows.append(corpus.CorpusRow(e, None, "not read"))
            continue
        source = load(e.file, package_paths=e.package_paths)
        info, fit = classify_source(source, e.base, e.tip)
        pose = checks.Check("pose", checks.Verdict.AGREES, corpus.CORPUS_N, "tip pose of the file = base·T6(θ'(q))·tool")
        rows.append(corpus.CorpusRow(dataclasses.replace(e, tip=tip),
                                     VerifyResult(source, info, fit, (pose,), corpus.CORPUS_N, defaults.DEFAULT_SEED)))
    return corpus.public_robots(corpus.CORPUS, rows)


def test_the_readme_example_is_the_verify_command_and_what_it_prints_with_the_path_the_repository_names():
    corpus = _readme_corpus()
    assert report.verify_example(corpus) == "\n".join([
        f"$ crosscheck verify {README_FILE} --n {corpus.n}",
        f"kuka_kr6r700sixx (xacro {README_FILE}): joints joint_a1, joint_a2, joint_a3, joint_a4, joint_a5, joint_a6",
        "in the paper's family: l1 = 25, l2 = 315, l3 = 35, lambda1 = 400, lambda4 = 365, lambda6 = 80 mm",
        "  pose       agrees      tip pose of the file = base·T6(θ'(q))·tool",
        "report: verify-kuka_kr6r700sixx/verify.md"]) + "\n"


def test_the_readme_command_names_the_tip_where_the_manifest_gives_one():
    corpus = _readme_corpus(tip="tool0")
    assert report.verify_example(corpus).splitlines()[0] == f"$ crosscheck verify {README_FILE} --tip tool0 --n {corpus.n}"


def test_refreshing_the_readme_rewrites_its_example_and_nothing_else_in_utf8_whatever_the_locale(tmp_path,
                                                                                               ascii_locale):
    committed = (Path(__file__).resolve().parent.parent / "README.md").read_text(encoding="utf-8")
    before, rest = committed.split(report.README_BEGIN, 1)
    after = rest.split(report.README_END, 1)[1]
    assert any(ord(ch) > 127 for ch in before + after)              # ⁶J₆, θ'₃: not ASCII
    readme = tmp_path / "README.md"                                  # a copy: the repository's README is never written
    readme.write_text(committed, encoding="utf-8")
    corpus = _readme_corpus()
    assert report.refresh_readme(readme, corpus) is True            # the committed example has five checks, this one
    refreshed = before + report.README_BEGIN + report.verify_example(corpus) + report.README_END + after
    assert readme.read_text(encoding="utf-8") == refreshed
    assert report.refresh_readme(readme, corpus) is False
    assert readme.read_text(encoding="utf-8") == refreshed


@pytest.mark.parametrize("factor, far", [(3.0, 1), (0.5, 0)])
def test_ik_truth_counts_a_solution_far_from_every_branch_at_twice_the_guard_step(factor, far):
    """near_branch_rad's twin: a via-point whose θ'6 lies 3× the derived 2·Δθ'min (transcribed: the
    guards move θ'3 and θ'5 by ≤ Δθ'min each) from the analytic branch of its own pose is counted
    far, one at half of it is not; a bound widened past 3× would count neither."""
    from types import SimpleNamespace
    import numpy as np
    pytest.importorskip("py_opw_kinematics")
    robot = ri.IRB1400
    q = np.array([[0.3, 0.2, -0.4, 0.5, 0.7, 0.1]] * 2)
    poses = ri.forward_kinematics(robot, q)
    theta = q.copy()
    theta[1, 5] += factor * 2 * ri.minimal_increment()
    record = SimpleNamespace(scenario="s", method="guarded", trajectory=SimpleNamespace(theta=theta),
                             max_gripper_error_mm=0.0)
    result = SimpleNamespace(records=[record], robot=robot,
                             scenario=lambda name: SimpleNamespace(theta_start=q[0], poses=poses))
    (row,) = truth.truth_rows(result)
    assert (row.solved, row.far, row.label_changes) == (2, far, 0)
    assert row.max_distance_rad == pytest.approx(factor * 2 * ri.minimal_increment(), rel=1e-6)


@pytest.mark.slow
def test_readme_shows_what_verify_prints_for_its_example_robot(built):
    """The README's verify example is the command's own output on that corpus robot (the session's
    run), up to rounding-level numbers (`masked`)."""
    readme = Path(__file__).resolve().parent.parent / "README.md"
    text = readme.read_text(encoding="utf-8")
    block = text.split(report.README_BEGIN, 1)[1].split(report.README_END, 1)[0]
    assert masked(block) == masked(report.verify_example(built["public_robots"])), \
        "README is stale: run `bash .ci/run main`"


# -- the committed reports against a fresh run -------------------------------------------------------

COMMITTED = Path(__file__).resolve().parent.parent / "reports"
#: A number as the reports print one (integers, decimals, exponents): what `masked` replaces.
NUMBER = re.compile(r"[-+−]?\d+(?:[.,]\d+)*(?:e[-+]?\d+)?")
#: Reports whose wording follows rounding-level numbers: none (the IK peer comparison counts the
#: windows decided by rounding apart, `crosscheck.ik.rounding`).
WORDING_FOLLOWS_ROUNDING: tuple[str, ...] = ()


#: A report's environment section (`render.environment_block`): it names the machine.
ENVIRONMENT = re.compile(re.escape(ENVIRONMENT_HEADING) + r"(?:- .*\n)*")


def masked(text: str) -> str:
    """The text without its environment section and with every number replaced by #: what must not
    change from machine to machine (verdict words, claims, names, structure), the verdicts being
    compared in verdicts.json."""
    return NUMBER.sub("#", ENVIRONMENT.sub(ENVIRONMENT_HEADING, text))


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory, built):
    """The main command's reports, rendered afresh into a temporary folder from the session's
    shared results (the same builders the main command calls)."""
    out = tmp_path_factory.mktemp("reports")
    written = report.write_reports(out, built=built.all())
    assert not [f for rep in written for f in rep.failures]
    return out


def _files(folder: Path) -> list[str]:
    return sorted(str(f.relative_to(folder)) for f in folder.rglob("*") if f.is_file())


@pytest.mark.slow
def test_a_fresh_run_gives_the_committed_verdict_of_every_claim(regenerated):
    committed = json.loads((COMMITTED / report.VERDICTS_FILE).read_text(encoding="utf-8"))
    fresh = json.loads((regenerated / report.VERDICTS_FILE).read_text(encoding="utf-8"))
    assert sorted(committed) == sorted(fresh)
    differ = [f"{name}: {claim!r}: committed {committed[name].get(claim)!r}, fresh {fresh[name].get(claim)!r}"
              for name in fresh for claim in sorted(set(committed[name]) | set(fresh[name]))
              if committed[name].get(claim) != fresh[name].get(claim)]
    assert not differ, "\n".join(differ[:20]) + "\nrun `bash .ci/run main` if the change is meant"


@pytest.mark.slow
def test_the_committed_reports_are_a_fresh_run_up_to_their_numbers(regenerated):
    assert _files(COMMITTED) == _files(regenerated)
    for name in _files(regenerated):
        if not name.endswith(".md") or name in WORDING_FOLLOWS_ROUNDING:
            continue
        a, b = masked((COMMITTED / name).read_text(encoding="utf-8")), masked((regenerated / name).read_text(encoding="utf-8"))
        if a != b:
            line = next(i for i, (x, y) in enumerate(zip(a.splitlines() + [""], b.splitlines() + [""]), 1) if x != y)
            pytest.fail(f"reports/{name} differs from a fresh run beyond its numbers at line {line}: "
                        "run `bash .ci/run main`")


def _blas_thread_counts() -> list[int]:
    import threadpoolctl
    return sorted({i["num_threads"] for i in threadpoolctl.threadpool_info() if i["user_api"] == "blas"})


def test_every_report_is_built_and_rendered_on_one_blas_thread(monkeypatch, tmp_path):
    """No figure can depend on a machine's core count: a build in this process, a worker's task
    (`_task`, what each worker process runs) and the render all run on `report.BLAS_THREADS`
    thread, whatever the caller set, and the environment section says so."""
    import importlib
    import threadpoolctl
    importlib.import_module("scipy.linalg")      # its own OpenBLAS: under the outer limit too, whatever the cores
    assert report.BLAS_THREADS == 1
    seen: dict[str, list] = {"build": [], "write": []}

    def build():
        seen["build"].append(_blas_thread_counts())
        return "result"

    def write(result, out_dir):
        seen["write"].append(_blas_thread_counts())
        return Report("probe.md", numerical_environment(), "ok")

    monkeypatch.setitem(report.REPORTS, "probe", report.Maker(build, write))
    with threadpoolctl.threadpool_limits(2, user_api="blas"):      # the limit is set, not inherited
        assert _blas_thread_counts() == [2]
        report.build(["probe"], jobs=1)
        report._task("probe", None)
        text = report.make("probe", tmp_path).text
        assert _blas_thread_counts() == [2]                       # and given back after
    assert seen == {"build": [[1]] * 3, "write": [[1]]}
    blas = [re.search(r"kernel [^,;]+, (\d+ threads?)", part) for part in text.split("; ")]
    assert [m.group(1) for m in blas if m] and all(m.group(1) == "1 thread" for m in blas if m), text


def test_masking_keeps_the_words_and_drops_the_numbers_and_the_machine():
    text = f"completes 29 of 77; ratio 8.7e-05, 0.00012\n{ENVIRONMENT_HEADING}- AMD EPYC, kernel Haswell\n- seed 7\n"
    other = f"completes 28 of 77; ratio 1.2e-04, 3\n{ENVIRONMENT_HEADING}- Intel Xeon, kernel SkylakeX\n"
    assert masked(text) == masked(other) == f"completes # of #; ratio #, #\n{ENVIRONMENT_HEADING}"
    assert masked("plain stops") != masked("plain holds")


def test_the_ik_report_prints_a_diverged_increment_by_its_verdict_not_its_rounding_sized_value():
    from crosscheck.render.ik import report_message
    from ref_impl.ik.section5 import diverged_message
    for big in (8.71e4, 425.0, 1.6):                       # the producer's own wording, whatever the size
        msg = f"via-point 40: diverged: {diverged_message(big, math.pi / 2)}"
        assert report_message(msg) == "via-point 40: diverged: increment > max_step = 1.57 rad"
    other = "via-point 0: max_iterations: no convergence in 50 iterations (|Δp| = 0.5 mm, |Δφ| = 1e-05 rad)"
    assert report_message(other) == other and report_message("all 40 via-points solved") == "all 40 via-points solved"


def test_a_full_run_builds_what_is_missing_here_and_prints_a_line_per_report_with_its_failures(
        tmp_path, monkeypatch, capsys):
    """write_reports() with the defaults: every report of REPORTS, in its order, into a new nested
    out_dir; the ones not given built in this process (jobs=1: `build`'s worker pool is not used); a
    progress line per report whose verdict carries "(k FAILED)" only where the report has failures;
    the index and verdicts.json beside them."""
    from crosscheck import progress
    bound = float(accuracy.conditioning_bound(1e-6)) / accuracy.U
    real = report.REPORTS["accuracy"].build()
    outside = accuracy.AccuracyRow("wrist", 1e-6, {w: 3 * bound for w in real.rows[0].ways}, 1.0)
    failing = dataclasses.replace(real, rows=real.rows + (outside,))
    monkeypatch.setattr(report, "REPORTS", {n: report.REPORTS[n] for n in ("accuracy", "singularities")})

    def no_pool(names, jobs=None):
        raise AssertionError(f"build({names}, jobs={jobs}) called")

    monkeypatch.setattr(report, "build", no_pool)
    monkeypatch.setenv(progress.ENV_MODE, progress.Mode.LINES.value)
    out = tmp_path / "new" / "reports"
    reps = report.write_reports(out, built={"accuracy": failing})
    assert [r.name for r in reps] == ["accuracy.md", "singularities.md"] and reps[0].result is failing
    assert len(reps[0].failures) == 1 and reps[1].failures == ()
    assert sorted(p.name for p in out.glob("*.md")) == ["README.md", "accuracy.md", "singularities.md"]
    assert (out / report.VERDICTS_FILE).exists()
    lines = [line.split(progress.SEP) for line in capsys.readouterr().err.splitlines() if line.startswith("[")]
    assert [(what, verdict) for what, _, verdict in lines] == [
        ("[1/2] accuracy", f"{reps[0].verdict} (1 FAILED)"), ("[2/2] singularities", reps[1].verdict)]
