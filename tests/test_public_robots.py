"""crosscheck.verify.corpus and `crosscheck verify` on the public robot corpus (tests/data/public_robots):
the manifest describes the files beside it; every robot's family verdict is the one read from its
geometry independently of the tool; each OPW file's agreement with its URDF is the one found by hand;
and, over the whole corpus (the report's own run), no check disagrees on a robot of the family."""
from __future__ import annotations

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
