"""crosscheck.verify.corpus and `crosscheck verify` on the public robot corpus (tests/data/public_robots):
the manifest describes the files beside it; every robot's family verdict is the one read from its
geometry independently of the tool; each OPW file's agreement with its URDF is the one found by hand;
and, over the whole corpus (the report's own run), no check disagrees on a robot of the family."""
from __future__ import annotations

import dataclasses
import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from crosscheck import verify as vf
from crosscheck.verify import corpus
from crosscheck.verify.run import Status

ENTRIES = corpus.load_manifest()
BY_ID = {e.id: e for e in ENTRIES}
#: Robots whose full pose check runs in the fast tier: a tip named link6 (Kawasaki), a tool0 rotated by
#: (π, −π/2, 0) read in float32 (Motoman), angles written to five digits (Comau), continuous joints (NJ220).
FAST_POSE = ("khi_rs007n", "motoman_gp7", "comau_ns16hand", "comau_nj220foundry")


def _classified(entry: corpus.Entry, path=None):
    source = vf.load(path or entry.file, package_paths=entry.package_paths)
    tip, base = (entry.tip, entry.base) if path is None else (None, None)
    info, fit = vf.classify_source(source, base, tip)
    return source, info, fit


def test_the_manifest_lists_every_file_with_its_source_and_licence():
    doc = json.loads((corpus.CORPUS / "manifest.json").read_text(encoding="utf-8"))
    assert len(ENTRIES) == len(doc["robots"]) >= 50 and len({e.id for e in ENTRIES}) == len(ENTRIES)
    for repo in {e.repository for e in ENTRIES}:
        assert len(repo.commit) == 40 and repo.licence and repo.repository.count("/") == 1
        assert repo.licence_file is None or (corpus.CORPUS / repo.licence_file).is_file()
    assert not list(corpus.CORPUS.rglob("*.stl")) + list(corpus.CORPUS.rglob("*.dae"))      # no meshes
    vendors = {e.vendor for e in ENTRIES}
    assert {"ABB", "Fanuc", "KUKA", "Yaskawa Motoman", "Stäubli", "Kawasaki", "DENSO", "Comau"} <= vendors
    assert any(not e.expected.in_family for e in ENTRIES) and any(e.expected.in_family for e in ENTRIES)


def test_a_manifest_that_does_not_fit_its_files_is_refused(tmp_path):
    doc = json.loads((corpus.CORPUS / "manifest.json").read_text(encoding="utf-8"))
    doc["robots"] = doc["robots"][:1]
    doc["robots"][0]["file"] = "nowhere/robot.urdf"
    (tmp_path / "manifest.json").write_text(json.dumps(doc), encoding="utf-8")
    with pytest.raises(corpus.CorpusError, match="missing"):
        corpus.load_manifest(tmp_path)
    doc["robots"][0] = dict(json.loads((corpus.CORPUS / "manifest.json").read_text())["robots"][0], colour="red")
    (tmp_path / "manifest.json").write_text(json.dumps(doc), encoding="utf-8")
    with pytest.raises(corpus.CorpusError, match="unknown keys"):
        corpus.load_manifest(tmp_path)


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.id for e in ENTRIES])
def test_every_public_robot_gets_its_expected_family_verdict(entry):
    """In the family, or outside with exactly the conditions the file's geometry fails."""
    _, _, fit = _classified(entry)
    failed = sorted(f.condition.value for f in fit.findings if not f.ok)
    assert (fit.in_family, tuple(failed)) == (entry.expected.in_family, entry.expected.conditions), fit.reasons


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.opw], ids=[e.id for e in ENTRIES if e.opw])
def test_every_opw_file_gets_its_expected_verdict(entry):
    _, _, fit = _classified(entry, entry.opw)
    failed = tuple(sorted(f.condition.value for f in fit.findings if not f.ok))
    assert (fit.in_family, failed) == (entry.opw_expected.in_family, entry.opw_expected.conditions), fit.reasons


@pytest.mark.parametrize("name", FAST_POSE)
def test_the_file_reproduces_its_tip_pose_where_reading_it_is_delicate(name):
    entry = BY_ID[name]
    source, info, fit = _classified(entry)
    pose = vf.checks.pose_check(source, info, fit, 50, np.random.default_rng(corpus.CORPUS_N), None)
    assert pose.ok and pose.compared > 0, [str(f) for f in pose.failures]


def test_the_ik_check_names_the_zeros_without_a_feasible_lin_and_judges_the_others():
    """ABB IRB 120: the stretched elbow's wrist centre cannot lie between z0 and O1 within θ'2's limits,
    and Θ'3(2)** lies within θ'3's only near θ'2's limit; the wrist and Θ'3(1)** are judged."""
    _, _, fit = _classified(BY_ID["abb_irb120_3_58"])
    check = vf.checks.ik_check(fit.robot)
    assert check.judged and check.ok, check.summary
    left_out = check.figures["not_judged_zeros"]
    assert sorted(left_out) == ["elbow Θ'3*", "shoulder Θ'3(2)**"]
    assert "between z0 and O1" in left_out["elbow Θ'3*"] and "only for θ'2 in" in left_out["shoulder Θ'3(2)**"]
    assert "not judged (no LIN fits the limits): elbow Θ'3*, shoulder Θ'3(2)**" in check.summary
    judged = {r.scenario for r in check.data if r.method == "guarded"}
    assert {"wrist: through θ'5 = 0", "shoulder: through Θ'3(1)** (Fig. 6)"} <= judged
    assert not [x for x in judged if "Θ'3*" in x or "Θ'3(2)" in x]
    # verify.md names each with its reason
    from crosscheck.render.verify import markdown
    source, info, _ = _classified(BY_ID["abb_irb120_3_58"])
    md = markdown(vf.VerifyResult(source, info, fit, (check,), 50, 7))
    elbow = "elbow Θ'3*"
    assert f"- Not judged: {elbow}: {left_out[elbow]}" in md


def test_right_angles_written_rounded_or_truncated_count_in_the_opw_comparison():
    """Motoman MH12's tool0 rpy is written (3.1415926, −1.570796): π truncated to 7 decimals (5.4·10⁻⁸
    off, more than half a unit) and −π/2 rounded to 6 (3.3·10⁻⁷); both count, a deliberate 0.3 rad and
    an exact 0 do not."""
    from crosscheck import urdf as ur
    joint = ur.read_urdf('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed">'
                         '<parent link="a"/><child link="b"/><origin rpy="3.1415926 -1.570796 0"/></joint>'
                         '</robot>').joints[0]
    expected = (np.pi - 3.1415926) + (np.pi / 2 - 1.570796)
    assert corpus.right_angle_departure([joint]) == pytest.approx(expected, rel=1e-12)
    other = ur.read_urdf('<robot name="r"><link name="a"/><link name="b"/><joint name="j" '
                         'type="fixed"><parent link="a"/><child link="b"/><origin rpy="0.3 0 1.5708"/></joint>'
                         '</robot>').joints[0]
    assert corpus.right_angle_departure([other]) == pytest.approx(abs(1.5708 - np.pi / 2), rel=1e-12)


@pytest.mark.slow
def test_no_check_disagrees_on_any_public_robot_of_the_family(built):
    result = built["public_robots"]
    assert [row.entry.id for row in result.rows] == [e.id for e in ENTRIES]
    assert not result.failures, [str(f) for f in result.failures]
    for row in result.rows:
        expected = Status.AGREES if row.entry.expected.in_family else Status.OUT_OF_FAMILY
        assert row.status is expected, (row.entry.id, row.status, row.error)
        if row.status is Status.AGREES:
            assert any(c.judged for c in row.result.checks) and all(c.compared > 0 for c in row.result.checks if c.judged)


@pytest.mark.slow
def test_each_opw_file_agrees_with_its_urdf_as_found_by_hand(built):
    """The two that do not (Motoman GP35L and GP70L: the yaml's a2 has the wrong sign) are findings."""
    rows = [r for r in built["public_robots"].rows if r.opw is not None]
    assert {r.entry.id: r.opw.agrees for r in rows} == {r.entry.id: r.entry.opw_agrees_with_file for r in rows}
    assert {r.entry.id for r in rows if r.opw.agrees is False} >= {"motoman_gp35l", "motoman_gp70l"}


def _verdict(in_family: bool, failed: tuple[str, ...] = ()) -> SimpleNamespace:
    """What `Expected.of` and `CorpusRow.failures` read of a verify: its family verdict and findings."""
    findings = [SimpleNamespace(condition=SimpleNamespace(value=c), ok=False) for c in failed]
    findings.append(SimpleNamespace(condition=SimpleNamespace(value="other"), ok=True))
    return SimpleNamespace(in_family=in_family, fit=SimpleNamespace(findings=findings), failures=(),
                           family_verdict="in" if in_family else "out", reasons=failed)


def test_an_expected_verdict_matches_the_family_verdict_and_exactly_the_failed_conditions():
    inside, outside = corpus.Expected(True), corpus.Expected(False, ("lateral_offset",))
    assert inside.of(_verdict(True)) and not inside.of(_verdict(False, ("lateral_offset",)))
    assert outside.of(_verdict(False, ("lateral_offset",))) and not outside.of(_verdict(True))
    assert not outside.of(_verdict(False, ("perpendicular_12",)))
    assert not outside.of(_verdict(False, ("lateral_offset", "perpendicular_12")))


def test_a_family_verdict_other_than_the_manifests_is_a_failure_of_the_suite():
    entry = BY_ID["kuka_kr6r700sixx"]
    assert entry.expected.in_family
    assert corpus.CorpusRow(entry, _verdict(True)).failures == ()
    (failure,) = corpus.CorpusRow(entry, _verdict(False, ("lateral_offset",))).failures
    assert failure.what == "family verdict not the expected one" and "kuka_kr6r700sixx" in failure.where


@pytest.mark.parametrize("position, rotation, agrees", [
    (1.0, 1.0, True), (1.0001, 1.0, False), (1.0, 1.0001, False), (math.nan, 0.0, None)])
def test_an_opw_file_agrees_with_its_urdf_within_both_bounds(position, rotation, agrees):
    """Bounds 1 mm and 1 (rotation entries): the flanges agree at the bounds, not beyond either."""
    comparison = corpus.OpwComparison(None, "", position_max_mm=position, rotation_max=rotation, bound_mm=1.0,
                                      rotation_bound=1.0)
    assert comparison.agrees is agrees


#: An OPW set (the KR 6 R700 sixx's) with the offsets written as `offsets` says; lengths sum to 1.22 m.
_OPW = """opw_kinematics_geometric_parameters: {{a1: 0.025, a2: -0.035, b: 0.0, c1: 0.4, c2: 0.315, c3: 0.365, c4: 0.08}}
{offsets}
opw_kinematics_joint_sign_corrections: [-1, 1, 1, -1, 1, -1]
"""


@pytest.mark.parametrize("offsets, half_units", [
    ("opw_kinematics_joint_offsets: [0.0, -1.57079632679, 0, 0, 0, 0]", 5e-12),      # zeros and integers exact
    ("opw_kinematics_joint_offsets: ['0.05', '-1.5708', '1.5e0', 'pi/2', '+0.5', 0]", 5e-3 + 5e-5 + 5e-2 + 5e-2),
    ("kinematics:\n  opw_kinematics_joint_offsets: [0.25, -1.57, 0, 0, 0, 0]", 5e-3 + 5e-3),        # nested
])
def test_an_opw_files_bounds_are_its_offsets_half_units_and_the_urdfs_departure_over_the_reach(tmp_path, offsets,
                                                                                               half_units):
    from ref_impl.tolerances import CHAIN_REL
    path = tmp_path / "opw_parameters_x.yaml"
    path.write_text(_OPW.format(offsets=offsets), encoding="utf-8")
    params = vf.load(path).opw
    departure, reach = 1e-7, 1220.0
    position, rotation = corpus._opw_bounds(params, path.read_text(encoding="utf-8"), departure)
    h = half_units + departure
    assert position == pytest.approx(h * reach + 4 * CHAIN_REL * reach, rel=1e-12)
    assert rotation == pytest.approx(h + 4 * CHAIN_REL, rel=1e-12)


def test_an_opw_file_that_describes_its_urdfs_robot_agrees_and_one_not_compared_says_why(monkeypatch, tmp_path):
    """compare_opw on the M-10iA (its yaml describes its URDF), the checks left out (run_checks records
    only the family verdict): the flanges agree within the bounds, the DH tables to rounding; without
    the URDF's result nothing is compared; an OPW file that cannot be read is named with its error."""
    monkeypatch.setattr(corpus, "run_checks", lambda source, info, fit, n, seed, libraries:
                        vf.VerifyResult(source, info, fit, (), n, seed))
    entry = BY_ID["fanuc_m10ia"]
    urdf, _ = corpus._verify(entry.file, entry, FEW_N, 7)
    c = corpus.compare_opw(entry, urdf, FEW_N, 7)
    assert c.error == "" and c.result.source.opw is not None and c.agrees is True
    assert 0 <= c.position_max_mm <= c.bound_mm and 0 <= c.rotation_max <= c.rotation_bound
    assert c.bound_mm < 1e-3 and c.dh_difference_mm < 1e-9                  # the bounds themselves are tight
    alone = corpus.compare_opw(entry, None, FEW_N, 7)
    assert alone.agrees is None and alone.result is not None and math.isnan(alone.position_max_mm)
    broken = tmp_path / "opw_parameters_m10ia.yaml"
    broken.write_text("opw_kinematics_geometric_parameters: [\n", encoding="utf-8")
    unread = corpus.compare_opw(dataclasses.replace(entry, opw=broken), urdf, FEW_N, 7)
    assert unread.result is None and unread.agrees is None and "opw_parameters_m10ia.yaml" in unread.error


# -- the corpus report, rendered from a few rows ---------------------------------------------------

#: Samples per verify in the rows below: enough for every check to run, few enough for the fast tier.
FEW_N = 40
#: An in-family robot whose OPW file disagrees with its URDF (the yaml's a2 has the wrong sign), and one
#: outside the family (seven joints).
RENDERED = ("motoman_gp70l", "motoman_sia5d")
#: Why the rows below carry no ik check: it has its own test above, and its 45 LINs would cost half a
#: minute of the fast tier (and of every mutant the mutation run tries on these functions).
IK_LEFT_OUT = "left out of these rows (the ik check is tested on its own)"


@pytest.fixture(scope="module")
def few_rows():
    """The rows of RENDERED at FEW_N, their ik check not judged (IK_LEFT_OUT), a row whose description
    could not be read, and SIA5D's row again under a manifest that (wrongly) expects it in the family."""
    from crosscheck.verify import checks, run
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(run, "ik_check", lambda robot: checks.not_judged("ik", IK_LEFT_OUT))
        rows = [corpus.verify_entry(BY_ID[i], n=FEW_N) for i in RENDERED]
    unread = corpus.CorpusRow(BY_ID["kuka_kr6r700sixx"], None, "kr6r700sixx.xacro:3: not well-formed")
    wrong = dataclasses.replace(rows[1].entry, id="sia5d_expected_inside", expected=corpus.Expected(True))
    return tuple(rows) + (unread, dataclasses.replace(rows[1], entry=wrong))


def test_the_corpus_report_gives_each_robot_its_verdict_model_checks_and_opw_finding(few_rows):
    from crosscheck.render.public_robots import render_public_robots
    gp70l, sia5d, unread, wrong = few_rows
    repos = tuple(dict.fromkeys(r.entry.repository for r in few_rows))
    result = corpus.PublicRobotsResult(corpus.CORPUS, few_rows, FEW_N, 7, repos)
    text, verdict = render_public_robots(result)
    assert verdict == ("4 robots: 1 in the family (1 every judged check agrees, 0 a check disagrees), 2 outside, "
                       "1 unreadable; 2 of 4 family verdicts as expected; 1 of 1 OPW files disagree with their "
                       "own URDF")
    assert f"**{verdict}.**" in text and f"n = {FEW_N} random configurations" in text and "seed 7" in text
    line = next(x for x in text.splitlines() if x.startswith("| motoman_gp70l | Yaskawa Motoman GP70L |"))
    robot = gp70l.result.robot
    dh = ", ".join(f"{getattr(robot, k):g}" for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6"))
    assert f"| {gp70l.result.family_verdict} | {dh} | +1 -1 +1 -1 +1 -1 | 0 0 0 0 0 0 |" in line
    assert line.endswith("| " + " | ".join(c.verdict.value for c in gp70l.result.checks) + " |")
    rows = {x.split(" | ")[0][2:]: x for x in text.splitlines() if x.startswith("| ")}
    assert "| out: 7 moving joints" in rows["motoman_sia5d"] and "NOT AS EXPECTED" not in rows["motoman_sia5d"]
    assert "| out: 7 moving joints" in rows["sia5d_expected_inside"] and "— NOT AS EXPECTED |" in rows[
        "sia5d_expected_inside"]
    assert "| unreadable (exit 2): kr6r700sixx.xacro:3: not well-formed |" in rows["kuka_kr6r700sixx"]
    not_judged = text.split("## Not judged\n\n")[1].split("\n\n")[0].splitlines()
    assert f"- motoman_gp70l, ik: {IK_LEFT_OUT}" in not_judged
    failed = text.split("## FAILED\n\n")[1].split("\n\n")[0].splitlines()    # the two rows fail the report
    assert failed == [f"- {f}" for f in result.failures] and len(failed) == 2
    assert "the description could not be read" in failed[0] and "family verdict not the expected one" in failed[1]
    opw = next(x for x in text.splitlines() if x.startswith("| motoman_gp70l | `"))
    c = gp70l.opw
    assert c.agrees is False and c.position_max_mm > 100 * c.bound_mm
    assert (f"| DISAGREES | {c.position_max_mm:.3g} / {c.bound_mm:.2g} | {c.rotation_max:.3g} / "
            f"{c.rotation_bound:.2g} | {c.dh_difference_mm:.3g} |") in opw
    assert all(f"| {x.dir} | {x.repository} | `{x.commit}` |" in text for x in repos)


def test_the_corpus_verdicts_name_each_robot_each_check_and_the_opw_finding(few_rows):
    from crosscheck import verdicts
    gp70l, sia5d, unread, wrong = few_rows
    v = verdicts.public_robots(corpus.PublicRobotsResult(corpus.CORPUS, few_rows, FEW_N, 7))
    assert v["motoman_gp70l"] == gp70l.result.family_verdict and v["kuka_kr6r700sixx"] == "bad input"
    assert v["motoman_sia5d"] == sia5d.result.family_verdict and "motoman_sia5d pose" not in v
    assert {k: v[f"motoman_gp70l {k}"] for k in ("pose", "crosscheck", "proofs", "loci", "ik")} == \
        {c.name: c.verdict.value for c in gp70l.result.checks}
    assert v["motoman_gp70l OPW file against the URDF"] == verdicts.DISAGREES
    assert all(v[f"motoman_gp70l OPW file {c.name}"] == c.verdict.value for c in gp70l.opw.result.checks)


def test_the_corpus_report_has_its_sections_its_tables_and_every_kind_of_opw_row(few_rows):
    """The report's headings and table heads as written; an OPW file unreadable, outside the family, in it
    and agreeing (its DH difference not computed: —); a source whose licence is in its package.xml; and a
    corpus without an in-family robot, every check of which was judged."""
    from crosscheck.render.public_robots import CHECKS, render_public_robots
    gp70l, sia5d, unread, wrong = few_rows
    unopened = dataclasses.replace(gp70l, entry=dataclasses.replace(gp70l.entry, id="opw_unread"),
                                   opw=corpus.OpwComparison(None, "opw_parameters_gp70l.yaml:3: not a mapping"))
    outside = dataclasses.replace(gp70l, entry=dataclasses.replace(gp70l.entry, id="opw_outside"),
                                  opw=dataclasses.replace(gp70l.opw, result=sia5d.result))
    agreeing = dataclasses.replace(gp70l, entry=dataclasses.replace(gp70l.entry, id="opw_agrees"),
                                   opw=dataclasses.replace(gp70l.opw, position_max_mm=0.0, rotation_max=0.0,
                                                           dh_difference_mm=math.nan))
    repos = tuple(dict.fromkeys(r.entry.repository for r in few_rows))
    declared = dataclasses.replace(repos[0], licence_file=None)
    result = corpus.PublicRobotsResult(corpus.CORPUS, (unopened, outside, agreeing), FEW_N, 7, (declared,))
    text, _ = render_public_robots(result)
    assert [x for x in text.splitlines() if x.startswith("#")] == [
        "# `crosscheck verify` on public robot descriptions", "## Every robot", "## Not judged",
        "## Findings about the public data: each OPW file against its own URDF",
        "## Notes the tool made while reading the files", "## Sources", "## Environment"]
    heads = [x for x in text.splitlines() if x.startswith("| robot |") or x.startswith("| folder |")]
    assert heads == ["| robot | model | source | verdict | DH [mm] | signs | offsets [deg] | "
                     + " | ".join(CHECKS) + " |",
                     "| robot | OPW file | OPW file's verdict | flange | Δp max / bound [mm] | ΔR max / bound | "
                     "largest |DH| difference [mm] |", "| folder | repository | commit | licence | licence text |"]
    rows = {x.split(" | ")[0][2:]: x for x in text.splitlines() if x.startswith("| opw_") and "| `" in x}
    assert ("| unreadable: opw_parameters_gp70l.yaml:3: not a mapping | not compared | nan / nan | nan / nan | — |"
            in rows["opw_unread"])
    assert f"| out: {'; '.join(sia5d.result.reasons)} | DISAGREES |" in rows["opw_outside"]
    yaml = gp70l.opw.result
    assert (f"| {yaml.family_verdict}; " + ", ".join(f"{k.name} {k.verdict.value}" for k in yaml.checks)
            + " | agrees | 0 / ") in rows["opw_agrees"] and rows["opw_agrees"].endswith(" | — |")
    assert (f"| {declared.dir} | {declared.repository} | `{declared.commit}` | {declared.licence} | "
            "declared in package.xml |") in text
    assert "## FAILED" not in text
    judged, _ = render_public_robots(corpus.PublicRobotsResult(corpus.CORPUS, (sia5d, unread), FEW_N, 7, repos))
    assert "## Not judged\n\nEvery check of every robot was judged.\n" in judged and "## FAILED\n\n- " in judged


def test_the_corpus_verdicts_of_an_ik_zero_not_judged_an_opw_file_not_compared_and_one_that_agrees(few_rows):
    """Only the ik check's zeros without a feasible LIN are verdicts of their own; an OPW file that could
    not be read is not judged against its URDF and has no checks; rows after an unreadable one count."""
    from crosscheck import verdicts
    gp70l, sia5d, unread, wrong = few_rows
    checks = tuple(dataclasses.replace(c, figures={**c.figures, "not_judged_zeros": {
        "elbow(2)" if c.name == "ik" else "wrist": "no LIN fits"}}) for c in gp70l.result.checks)
    unopened = dataclasses.replace(gp70l, result=dataclasses.replace(gp70l.result, checks=checks),
                                   opw=corpus.OpwComparison(None, "opw_parameters_gp70l.yaml:3: not a mapping"))
    agreeing = dataclasses.replace(gp70l, entry=dataclasses.replace(gp70l.entry, id="gp70l_opw_agrees"),
                                   opw=dataclasses.replace(gp70l.opw, position_max_mm=0.0, rotation_max=0.0))
    v = verdicts.public_robots(corpus.PublicRobotsResult(corpus.CORPUS, (unopened, unread, agreeing), FEW_N, 7))
    assert v["motoman_gp70l ik elbow(2)"] == verdicts.NOT_JUDGED and "motoman_gp70l ik wrist" not in v
    assert v["motoman_gp70l OPW file against the URDF"] == verdicts.NOT_JUDGED
    assert [k for k in v if k.startswith("motoman_gp70l OPW file")] == ["motoman_gp70l OPW file against the URDF"]
    assert v["kuka_kr6r700sixx"] == "bad input" and v["gp70l_opw_agrees"] == gp70l.result.family_verdict
    assert v["gp70l_opw_agrees OPW file against the URDF"] == verdicts.AGREES


def test_the_crosscheck_and_proofs_checks_of_a_corpus_robot_say_what_they_compared(few_rows):
    """GP70L's crosscheck check: per library its records and largest errors, over the samples the engine
    drew; its proofs check: every claim evaluated at its lengths, all 36 entries of (3.15) hold."""
    from crosscheck import libraries
    checks = {c.name: c for c in few_rows[0].result.checks}
    x = checks["crosscheck"]
    records = x.data.records
    assert x.ok and x.compared == sum(r.n for r in records) > 0 and x.figures["records"] == len(records)
    assert list(x.figures["libraries"]) == sorted({r.library for r in records}, key=libraries.names().index)
    for name, d in x.figures["libraries"].items():
        mine = [r for r in records if r.library == name]
        assert d["records"] == len(mine) and d["fk_pos_max_mm"] == max(r.fk_pos_max_mm for r in mine)
        assert d["lin_max_mm"] == max(np.nan_to_num(r.lin_max_mm) for r in mine)
    assert x.summary.startswith(f"FK, ⁶J₆ and det (4.1) against {len(x.figures['libraries'])} libraries (")
    assert f"{len(records)} records, {x.compared} comparisons, all agree" in x.summary
    p = checks["proofs"]
    assert p.ok and p.compared == p.figures["claims"] == len(p.data) and p.figures["jacobian_entries_hold"] == 36
    assert p.figures["hold"] == sum(v.holds for v in p.data) and p.summary.startswith(
        f"{p.figures['hold']} of {p.figures['claims']} claims hold with these lengths (36 of the 36 entries")


def test_the_corpus_result_joins_the_rows_in_the_manifests_order_with_its_n_seed_and_sources():
    from crosscheck import defaults
    rows = [corpus.CorpusRow(e, None, "not read here") for e in ENTRIES]
    joined = corpus.public_robots(corpus.CORPUS, rows)
    assert (joined.root, joined.n, joined.seed, joined.rows) == (corpus.CORPUS, corpus.CORPUS_N, defaults.DEFAULT_SEED,
                                                                 tuple(rows))
    assert joined.repositories == tuple(dict.fromkeys(e.repository for e in ENTRIES)) and len(joined.repositories) > 5
    other = corpus.public_robots(corpus.CORPUS, rows, n=7, seed=3)
    assert (other.n, other.seed) == (7, 3)
    with pytest.raises(ValueError, match=rf"rows must be the manifest's robots in its order \({len(ENTRIES)}\)"):
        corpus.public_robots(corpus.CORPUS, rows[::-1])


# -- reading a corpus robot, its OPW file and the bounds they are compared within -----------------

def _family_only(source, info, fit, n, seed, libraries):
    """run_checks with the checks left out: the family verdict alone (what reading a row decides)."""
    return vf.VerifyResult(source, info, fit, (), n, seed)


def _manifest_robot(robot_id: str) -> dict:
    """A robot of manifest.json as written there (paths relative to the corpus root)."""
    doc = json.loads((corpus.CORPUS / "manifest.json").read_text(encoding="utf-8"))
    return next(r for r in doc["robots"] if r["id"] == robot_id)


def test_a_corpus_robot_is_read_with_the_manifests_tip_base_and_packages_and_its_opw_file_without_them(
        monkeypatch, tmp_path):
    """The M-10iA's URDF mounted 0.5 m up on a `world` link, the manifest naming base_link and flange:
    the chain runs between those two; the package's OPW file (which has no links) is read without
    them; a xacro that needs a --package-path reads with the manifest's and, without it, is a row's
    one-line error, verify's own message."""
    monkeypatch.setattr(corpus, "run_checks", _family_only)
    m10ia = BY_ID["fanuc_m10ia"]
    urdf = vf.load(m10ia.file).urdf
    head, tag, rest = urdf.partition('<robot name="fanuc_m10ia">')
    assert tag
    mounted = tmp_path / "m10ia_on_world.urdf"
    mount = ('<link name="world"/><joint name="world-base_link" type="fixed"><parent link="world"/>'
             '<child link="base_link"/><origin xyz="0 0 0.5"/></joint>')
    mounted.write_text(head + tag + mount + rest, encoding="utf-8")
    entry = dataclasses.replace(m10ia, file=mounted, base="base_link", tip="flange")
    result, error = corpus._verify(entry.file, entry, FEW_N, 7)
    assert error == "" and result.in_family and (result.chain.base, result.chain.tip) == ("base_link", "flange")
    opw, error = corpus._verify(entry.opw, entry, FEW_N, 7)
    assert error == "" and opw.source.opw is not None and opw.in_family

    abb = BY_ID["abb_irb120_3_58"]
    result, error = corpus._verify(abb.file, abb, FEW_N, 7)
    assert error == "" and result.in_family
    with pytest.raises(vf.VerifyInputError) as refused:
        vf.load(abb.file)
    message = " ".join(str(refused.value).split())
    assert "$(find abb_resources)" in message
    assert corpus._verify(abb.file, dataclasses.replace(abb, package_paths=()), FEW_N, 7) == (None, message)


def test_the_corpus_is_verified_row_by_row_at_its_n_and_seed(monkeypatch, tmp_path):
    """build_public_robots on a corpus of two robots (a manifest beside links to their repositories):
    each row verified at the corpus's n and seed (the OPW file too), with no error, in the manifest's
    order; without a seed, the suite's default."""
    from crosscheck import defaults
    monkeypatch.setattr(corpus, "run_checks", _family_only)
    doc = json.loads((corpus.CORPUS / "manifest.json").read_text(encoding="utf-8"))
    robots = [_manifest_robot("kinova_j2n6s300"), _manifest_robot("fanuc_m10ia")]
    dirs = [r["dir"] for r in robots]
    doc = {"repositories": [r for r in doc["repositories"] if r["dir"] in dirs], "robots": robots}
    (tmp_path / "manifest.json").write_text(json.dumps(doc), encoding="utf-8")
    for d in dirs:
        (tmp_path / d).symlink_to(corpus.CORPUS / d, target_is_directory=True)
    result = corpus.build_public_robots(tmp_path, n=FEW_N, seed=3)
    assert (result.root, result.n, result.seed) == (tmp_path, FEW_N, 3)
    assert [row.entry.id for row in result.rows] == ["kinova_j2n6s300", "fanuc_m10ia"]
    assert [x.dir for x in result.repositories] == dirs
    kinova, m10ia = result.rows
    assert (kinova.error, kinova.result.n, kinova.result.seed, kinova.opw) == ("", FEW_N, 3, None)
    assert kinova.result.source.path == str(tmp_path / robots[0]["file"]) and kinova.as_expected
    assert (m10ia.error, m10ia.result.n, m10ia.result.seed) == ("", FEW_N, 3) and m10ia.as_expected
    assert (m10ia.opw.error, m10ia.opw.result.n, m10ia.opw.result.seed, m10ia.opw.agrees) == ("", FEW_N, 3, True)
    default = corpus.build_public_robots(tmp_path, n=FEW_N)
    assert default.seed == defaults.DEFAULT_SEED
    assert [row.result.seed for row in default.rows] == [defaults.DEFAULT_SEED] * 2
    assert default.rows[1].opw.result.seed == defaults.DEFAULT_SEED


def test_an_opw_file_with_a_lateral_offset_its_urdf_lacks_is_off_by_that_offset_at_every_configuration(
        monkeypatch, tmp_path):
    """The M-10iA's yaml with b = 0.05 m (its URDF has none): the OPW flange moves by |b| sideways,
    its orientation not at all, so the largest position difference is 50 mm (within the comparison's
    own bound) and the rotation within its bound; the yaml is outside the family, so no DH difference.
    The flanges are compared at OPW_COMPARE_N configurations drawn with the seed within the URDF's
    limits."""
    from ref_impl import robots as rb
    monkeypatch.setattr(corpus, "run_checks", _family_only)
    entry = BY_ID["fanuc_m10ia"]
    text = entry.opw.read_text(encoding="utf-8")
    assert "  b: 0.0\n" in text
    shifted = tmp_path / entry.opw.name
    shifted.write_text(text.replace("  b: 0.0\n", "  b: 0.05\n"), encoding="utf-8")
    urdf, _ = corpus._verify(entry.file, entry, FEW_N, 7)
    drawn = []
    opw_fk = rb.opw_forward_kinematics
    monkeypatch.setattr(rb, "opw_forward_kinematics", lambda params, q: drawn.append(q) or opw_fk(params, q))
    c = corpus.compare_opw(dataclasses.replace(entry, opw=shifted), urdf, FEW_N, 7)
    assert c.error == "" and not c.result.in_family and c.result.robot is None and c.agrees is False
    assert abs(c.position_max_mm - 50.0) <= c.bound_mm and c.rotation_max <= c.rotation_bound
    assert math.isnan(c.dh_difference_mm)
    (q,) = drawn
    lower, upper = urdf.chain.lower, urdf.chain.upper
    assert np.array_equal(q, np.random.default_rng(7).uniform(lower, upper, size=(corpus.OPW_COMPARE_N, 6)))
    assert np.all((lower <= q) & (q <= upper))


def test_an_opw_file_is_read_as_utf8_whatever_the_locale(monkeypatch, ascii_locale):
    """The M-10iA's yaml names its paper's author, Brandstötter, in UTF-8: under the C locale (ASCII)
    the comparison still reads it."""
    monkeypatch.setattr(corpus, "run_checks", _family_only)
    entry = BY_ID["fanuc_m10ia"]
    assert "Brandstötter" in entry.opw.read_text(encoding="utf-8")
    urdf, _ = corpus._verify(entry.file, entry, FEW_N, 7)
    c = corpus.compare_opw(entry, urdf, FEW_N, 7)
    assert c.error == "" and c.agrees is True


#: Lengths whose sum is exact in binary (1.5 m): a bound built from them has no rounding of its own.
_EXACT_LENGTHS = dict(a1=0.125, a2=-0.0625, b=0.0, c1=0.5, c2=0.5, c3=0.25, c4=0.0625)
#: A float64 sum of a few half units or right-angle departures (times the reach, plus the chains'
#: rounding): each of its at most eight additions and products rounds by EPS/2 relative.
_BOUND_ROUNDING_REL = 8 * np.finfo(np.float64).eps


def test_offsets_that_are_not_decimal_numbers_add_nothing_to_an_opw_files_bounds():
    """An expression, a typo with two points or two exponents, a name, exact numbers and no URDF
    departure: the bounds are the two chains' float64 rounding alone, 4·CHAIN_REL (·reach)."""
    from ref_impl import robots as rb
    from ref_impl.tolerances import CHAIN_REL
    params = rb.OpwParameters(**_EXACT_LENGTHS)
    text = "opw_kinematics_joint_offsets: [1.5708/2, 1.57.08, 1.5e1e1, 1.5e-1-1, X1.5, -3]\n"
    reach = 1e3 * sum(abs(v) for v in _EXACT_LENGTHS.values())
    assert corpus._opw_bounds(params, text, 0.0) == (4 * CHAIN_REL * reach, 4 * CHAIN_REL)


@pytest.mark.parametrize("written", ["2.5e-3, -1.5708e0, 0.5", "2.5E-3, -1.5708e+0, .5", "+2.5e-03, -1.5708E0, 0.5"])
def test_offsets_written_with_an_exponent_count_their_last_digit_in_an_opw_files_bounds(written):
    """'2.5e-3' is written to 10⁻⁴ (half a unit 5·10⁻⁵), '-1.5708e0' to 10⁻⁴, '0.5' to 10⁻¹, however the
    exponent and the sign are spelled."""
    from ref_impl import robots as rb
    from ref_impl.tolerances import CHAIN_REL
    params = rb.OpwParameters(**_EXACT_LENGTHS)
    text = f"opw_kinematics_joint_offsets: [{written}, 0, 0, 0]\n"
    reach = 1e3 * sum(abs(v) for v in _EXACT_LENGTHS.values())
    h = 5e-5 + 5e-5 + 5e-2
    position, rotation = corpus._opw_bounds(params, text, 0.0)
    assert abs(rotation - (h + 4 * CHAIN_REL)) <= _BOUND_ROUNDING_REL * rotation
    assert abs(position - (h + 4 * CHAIN_REL) * reach) <= _BOUND_ROUNDING_REL * position


def test_the_right_angles_of_every_joint_add_up_within_one_unit_of_their_last_digit():
    """Two fixed joints: MH12's tool0 (π truncated, −π/2 rounded) and one whose 0.1 is exactly one unit
    of its last digit from 0 (still within) and whose 1.7 is 1.3 units from π/2 (not a right angle)."""
    from crosscheck import urdf as ur
    joints = ur.read_urdf('<robot name="r"><link name="a"/><link name="b"/><link name="c"/>'
                          '<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                          '<origin rpy="3.1415926 -1.570796 0"/></joint>'
                          '<joint name="k" type="fixed"><parent link="b"/><child link="c"/>'
                          '<origin rpy="0.1 1.7 0"/></joint></robot>').joints
    first = (np.pi - 3.1415926) + (np.pi / 2 - 1.570796)
    assert corpus.right_angle_departure(joints[1:]) == 0.1
    assert abs(corpus.right_angle_departure(joints) - (first + 0.1)) <= _BOUND_ROUNDING_REL * (first + 0.1)


# -- the corpus report's cells, read from cheap rows ------------------------------------------------

@pytest.fixture(scope="module")
def cheap_rows():
    """The M-10iA (in the family, its OPW file agreeing) and the Jaco 2 j2n6s300 (outside on four
    conditions, its continuous joints noted), their checks left out (`_family_only`)."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(corpus, "run_checks", _family_only)
        return tuple(corpus.verify_entry(BY_ID[i], n=FEW_N, seed=7) for i in ("fanuc_m10ia", "kinova_j2n6s300"))


def _m10ia_checked(row: corpus.CorpusRow) -> corpus.CorpusRow:
    """The M-10iA's row with five typed checks: three agree, loci not judged, ik failed; the
    crosscheck and ik checks each leave a near-singular set or zero out."""
    from crosscheck.failures import Failure
    V = vf.Verdict
    checks = (vf.Check("pose", V.AGREES, FEW_N, "pose agrees"),
              vf.Check("crosscheck", V.AGREES, FEW_N, "libraries agree",
                       figures={"not_judged_sets": {"elbow Θ'3*": "no sample within 1 mm of it"}}),
              vf.Check("proofs", V.AGREES, 12, "claims hold"),
              vf.checks.not_judged("loci", "no locus within the joint limits"),
              vf.Check("ik", V.DISAGREES, 45, "a LIN failed", figures={"not_judged_zeros": {
                  "shoulder Θ'3(2)**": "no LIN fits the limits"}}, failures=(Failure("LIN missed", "ik wrist"),)))
    return dataclasses.replace(row, result=dataclasses.replace(row.result, checks=checks))


def test_the_corpus_report_shows_each_robots_cells_what_was_not_judged_its_notes_and_sources(cheap_rows):
    """Every cell a reader looks up: the verdict with every reason, the DH table (the package's OPW
    yaml's a1, c2, |a2|, c1, c3, c4 in mm), signs, offsets, each check's verdict, — where there is
    none; each check not judged and each set or zero left out, with its reason; the OPW file by its
    path in the corpus; every note; each source with its licence file."""
    from crosscheck.render.public_robots import render_public_robots, report
    m10ia, kinova = _m10ia_checked(cheap_rows[0]), cheap_rows[1]
    unread = corpus.CorpusRow(BY_ID["kuka_kr6r700sixx"], None, "kr6r700sixx.xacro:3: not well-formed")
    rows = (m10ia, kinova, unread)
    repos = tuple(r.entry.repository for r in rows)
    result = corpus.PublicRobotsResult(corpus.CORPUS, rows, FEW_N, 7, repos)
    text, verdict = render_public_robots(result)
    assert verdict == ("3 robots: 1 in the family (0 every judged check agrees, 1 a check disagrees), 1 outside, "
                       "1 unreadable; 2 of 3 family verdicts as expected; 0 of 1 OPW files disagree with their "
                       "own URDF")
    reasons = kinova.result.reasons
    assert len(reasons) == 4
    table = [x for x in text.splitlines() if x.startswith(("| fanuc_m10ia |", "| kinova_j2n6s300 |",
                                                           "| kuka_kr6r700sixx |")) and "| `" not in x]
    assert table == [
        "| fanuc_m10ia | Fanuc M-10iA | ros-industrial/fanuc `fanuc_m10ia_support/urdf/m10ia.xacro` | "
        "in the paper's family | 150, 600, 200, 450, 640, 100 | +1 -1 +1 -1 +1 -1 | 0 0 0 0 0 0 | "
        "agrees | agrees | agrees | not judged | FAILED |",
        "| kinova_j2n6s300 | Kinova Jaco 2 6-DOF non-spherical (j2n6s300) | Kinovarobotics/kinova-ros "
        "`kinova_description/urdf/j2n6s300_standalone.xacro` | out: " + "; ".join(reasons) + " | — | — | — | "
        "— | — | — | — | — |",
        "| kuka_kr6r700sixx | KUKA KR 6 R700 sixx | ros-industrial/kuka_experimental "
        "`kuka_kr6_support/urdf/kr6r700sixx.xacro` | unreadable (exit 2): kr6r700sixx.xacro:3: not well-formed | "
        "— | — | — | — | — | — | — | — |"]
    assert ("\n## Not judged\n\n"
            "- fanuc_m10ia, loci: no locus within the joint limits\n"
            "- fanuc_m10ia, crosscheck: near-singular set elbow Θ'3* not judged: no sample within 1 mm of it\n"
            "- fanuc_m10ia, ik: shoulder Θ'3(2)** not judged: no LIN fits the limits\n\n## Findings") in text
    opw = next(x for x in text.splitlines() if x.startswith("| fanuc_m10ia | `"))
    assert opw.startswith(f"| fanuc_m10ia | `{_manifest_robot('fanuc_m10ia')['opw']}` | in the paper's family; ")
    notes = "".join(f"- kinova_j2n6s300: {n}\n" for n in kinova.result.source.notes + kinova.result.chain.notes)
    assert notes.count("\n") == 4
    assert f"\n## Notes the tool made while reading the files\n\n{notes}\n## Sources\n\n" in text
    lines = text.splitlines()
    assert all(f"| {x.dir} | {x.repository} | `{x.commit}` | {x.licence} | `{x.licence_file}` |" in lines
               for x in repos)
    failed = text.split("## FAILED\n\n")[1].split("\n\n")[0].splitlines()
    assert failed == ["- public_robots fanuc_m10ia: ik wrist: LIN missed",
                      "- public_robots kuka_kr6r700sixx: the description could not be read "
                      "(kr6r700sixx.xacro:3: not well-formed)"]
    written = report(result, corpus.CORPUS)
    assert (written.name, written.text, written.verdict) == ("public_robots.md", text, verdict)
    assert written.failures == result.failures and len(written.failures) == 2


def test_the_corpus_report_says_how_each_robot_was_verified_and_what_an_opw_row_means(cheap_rows):
    """The paragraphs a reader starts from, as written, with the corpus's size, n and seed; every check
    judged (none leaves a set or a zero out); an OPW file outside the family with all its reasons; no
    notes: None.; the seed in the environment."""
    from crosscheck.render import environment_block
    from crosscheck.render.public_robots import CHECKS, TIMINGS, render_public_robots
    m10ia, kinova = cheap_rows
    judged = tuple(vf.Check(name, vf.Verdict.AGREES, FEW_N, f"{name} agrees") for name in CHECKS)
    outside = dataclasses.replace(m10ia, result=dataclasses.replace(m10ia.result, checks=judged),
                                  opw=dataclasses.replace(m10ia.opw, result=kinova.result))
    unread = corpus.CorpusRow(BY_ID["kuka_kr6r700sixx"], None, "kr6r700sixx.xacro:3: not well-formed")
    repos = (m10ia.entry.repository, unread.entry.repository)
    result = corpus.PublicRobotsResult(corpus.CORPUS, (outside, unread), FEW_N, 7, repos)
    text, verdict = render_public_robots(result)
    assert (f"\n\nEvery robot of the corpus `tests/data/public_robots/` (2 models from 2 public repositories; "
            "their kinematic files, copied verbatim with each repository's commit and licence, listed below) is "
            "verified as a user would: `crosscheck verify FILE` (with `--tip` or `--package-path` where the "
            f"manifest gives them), at n = {FEW_N} random configurations (verify's default is 2000), seed 7. "
            "Each robot's expected verdict (in the family, or exactly which conditions fail) was read from the "
            "file's geometry independently of this tool and is in the manifest; a verdict other than that one, "
            "or a check that disagrees on a robot of the family, is a failure of the suite. A check the tool "
            f"could not carry out is *not judged*, with its reason. Time per robot: {TIMINGS}.\n\n"
            f"**{verdict}.**\n\n## FAILED\n\n- ") in text
    assert ("\n## Every robot\n\nDH parameters of Fig. 2 in mm (l1, l2, l3, λ1, λ4, λ6); joint map "
            "θ' = sign·q + offset [deg].\n\n| robot |") in text
    assert ("\n## Findings about the public data: each OPW file against its own URDF\n\n"
            "The package's `opw_parameters_*.yaml` verified on its own, and its OPW flange against the URDF's "
            "tip at the same joint values (500 configurations within the URDF's limits): the largest position "
            "[mm] and rotation-entry differences against bounds from the digits the files are written with. "
            "A disagreement is a finding about the public data, not a failure of the suite.\n\n| robot |") in text
    assert "\n## Not judged\n\nEvery check of every robot was judged.\n\n## Findings" in text
    opw = next(x for x in text.splitlines() if x.startswith("| fanuc_m10ia | `"))
    assert f"| out: {'; '.join(kinova.result.reasons)} | agrees |" in opw
    assert "\n## Notes the tool made while reading the files\n\nNone.\n\n## Sources\n\n" in text
    assert text.endswith("\n" + environment_block(7)) and "\n- seed 7\n" in text
