"""crosscheck.verify.chain and crosscheck.verify.classify: the chain a description gives (its base,
tip, joints, limits and notes, an OPW set's six joints, right angles written rounded) and what the
family classification is given of it."""
from __future__ import annotations

import math

import numpy as np
import pytest

import ref_impl as ri
from crosscheck.urdf import urdf_from_robot
from crosscheck.verify import chain as ch
from crosscheck.verify.classify import classify_source
from crosscheck.verify.corpus import CORPUS
from crosscheck.verify.load import VerifyInputError, load
from crosscheck.units import MM_PER_M
from ref_impl.tolerances import LIMIT_BOUND_RAD, REACH_MAX_MM

#: IRB-1400 as a URDF (frames 0…7 as links, joint1…joint6 revolute, right angles written in full).
IRB = urdf_from_robot(ri.IRB1400)
JOINT1 = '<joint name="joint1" type="revolute">'
LIMIT1 = 'lower="-2.9670597283903604" upper="2.9670597283903604"'
OPW = CORPUS / "ros-industrial__fanuc/fanuc_m10ia_support/config/opw_parameters_m10ia.yaml"


def _geometry(text: str, base: str | None = None, tip: str | None = None) -> ch.Geometry:
    return ch.urdf_geometry(load(text), base, tip)


def _refused(text: str, base: str | None = None, tip: str | None = None) -> str:
    with pytest.raises(VerifyInputError) as exc:
        _geometry(text, base, tip)
    return str(exc.value)


def test_an_opw_set_is_six_revolute_joints_at_the_base_frame_within_the_default_range():
    g = ch.opw_geometry(load(OPW))
    info = g.info
    assert info.joint_names == tuple(f"joint_{i}" for i in range(1, 7)) and info.kinds == ("revolute",) * 6
    assert (info.base, info.tip) == (None, None) and np.array_equal(info.root_to_base, np.eye(4))
    assert g.coupled == (None,) * 6 and g.points.shape == g.axes.shape == (6, 3) and g.flange.shape == (4, 4)
    assert np.all(info.lower == -ch.OPW_DEFAULT_LIMIT_RAD) and np.all(info.upper == ch.OPW_DEFAULT_LIMIT_RAD)
    assert info.notes == ("the OPW file gives no joint limits: each q ∈ ±200° (OPW_DEFAULT_LIMIT_RAD; give the "
                          "controller's with --limits FILE)",)


@pytest.mark.parametrize("base, tip", [(None, "tool0"), ("base_link", None), ("base_link", "tool0")])
def test_an_opw_set_has_no_links_to_name(base, tip):
    with pytest.raises(VerifyInputError, match="--base and --tip name links of a URDF; an OPW file has none"):
        classify_source(load(OPW), base, tip)


def test_a_continuous_joint_is_read_within_its_limits_or_else_over_one_turn():
    both = _geometry(IRB.replace(JOINT1, '<joint name="joint1" type="continuous">'))
    assert both.info.kinds[0] == "revolute" and both.info.lower[0] == -2.9670597283903604
    assert both.info.notes == ("joint 'joint1' is continuous and its <limit> gives lower and upper: read within "
                               "them, [-2.96706, 2.96706] rad",)
    for limit in ('lower="-2.9670597283903604"', 'upper="2.9670597283903604"', ''):
        text = IRB.replace(JOINT1, '<joint name="joint1" type="continuous">').replace(LIMIT1, limit)
        g = _geometry(text)
        assert (g.info.lower[0], g.info.upper[0]) == ch.CONTINUOUS_RANGE_RAD == (-math.pi, math.pi), limit
        assert g.info.notes == ("joint 'joint1' is continuous without lower and upper: read over one full turn, "
                                "[−π, π] (CONTINUOUS_RANGE_RAD)",)


@pytest.mark.parametrize("limit", ['lower="-2.9670597283903604"', 'upper="2.9670597283903604"'])
def test_a_revolute_joint_without_both_limits_is_refused_naming_it(limit):
    assert "revolute joint 'joint1' has no <limit lower=… upper=…>" in _refused(IRB.replace(LIMIT1, limit))


@pytest.mark.parametrize("bound", ["lower", "upper"])
def test_a_revolute_limit_beyond_four_pi_is_refused_and_one_at_four_pi_is_not(bound):
    beyond, value = {"lower": ('lower="-13" upper="2.9670597283903604"', "-13"),
                     "upper": ('lower="-2.9670597283903604" upper="13"', "13")}[bound]
    assert f"joint 'joint1': limit {bound} {value} is beyond ±4π" in _refused(IRB.replace(LIMIT1, beyond))
    at = f'lower="{-LIMIT_BOUND_RAD!r}" upper="{LIMIT_BOUND_RAD!r}"'
    g = _geometry(IRB.replace(LIMIT1, at))
    assert (g.info.lower[0], g.info.upper[0]) == (-LIMIT_BOUND_RAD, LIMIT_BOUND_RAD)


def test_a_continuous_joint_s_wide_limits_are_not_refused_as_degrees():
    """The ±4π rule is about a revolute joint's range written in degrees; a continuous joint's range
    is read as given (ref_impl's own bound on the range decides later)."""
    text = IRB.replace(JOINT1, '<joint name="joint1" type="continuous">').replace(LIMIT1, 'lower="-13" upper="13"')
    g = _geometry(text)
    assert (g.info.lower[0], g.info.upper[0]) == (-13.0, 13.0)


def test_an_origin_beyond_the_reach_bound_is_refused_in_millimetres():
    """REACH_MAX_MM = 10⁵⁰ mm: an origin 10⁴⁸ m away is beyond it, one 10⁴⁷ m (exactly 10⁵⁰ mm) away is not."""
    far = IRB.replace('<origin xyz="0.15 0.0 0.475"', '<origin xyz="1e48 0.0 0.475"')
    assert "joint 'dh1': origin xyz 1e+51 mm from its parent is beyond the 1e+50 mm" in _refused(far)
    assert REACH_MAX_MM == 1e47 * MM_PER_M
    near = IRB.replace('<origin xyz="0.15 0.0 0.475"', '<origin xyz="1e47 0.0 0.475"')
    assert _geometry(near).info.joint_names == tuple(f"joint{i}" for i in range(1, 7))


def test_a_mimic_joint_off_the_chain_is_noted_and_a_plain_one_is_not():
    aux = ('<link name="aux_a"/><link name="aux_b"/>'
           '<joint name="aux_mimic" type="revolute"><parent link="frame0"/><child link="aux_a"/><axis xyz="0 0 1"/>'
           '<limit lower="-1" upper="1" effort="0" velocity="0"/><mimic joint="joint1"/></joint>'
           '<joint name="aux_plain" type="revolute"><parent link="frame0"/><child link="aux_b"/><axis xyz="0 0 1"/>'
           '<limit lower="-1" upper="1" effort="0" velocity="0"/></joint>')
    g = _geometry(IRB.replace("</robot>", aux + "</robot>"), tip="frame7")
    assert g.info.notes == ("joint 'aux_mimic' mimics 'joint1' but is not on the chain: ignored",)
    assert g.coupled == (None,) * 6


def test_the_base_must_be_fixed_to_the_root():
    message = _refused(IRB, base="frame1")
    assert message == ("text: joint 'joint1' (revolute) moves between the root link 'frame0' and --base 'frame1': "
                       "the base must be fixed to the root")


def test_a_tip_is_needed_where_the_base_has_several_leaves_and_no_tool0():
    extra = '<link name="spare"/><joint name="spare_joint" type="fixed"><parent link="frame3"/><child link="spare"/></joint>'
    message = _refused(IRB.replace("</robot>", extra + "</robot>"))
    assert message == "text: no tool0 and 2 leaf links below 'frame0' ('frame7', 'spare'): give --tip"


def test_an_error_names_the_file_and_line_of_a_urdf_and_the_option(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text(IRB.replace('<joint name="dh1" type="fixed"><parent link="link1"/>', '<joint name="dh1" type="fixed">'))
    with pytest.raises(VerifyInputError) as exc:
        classify_source(load(bad))
    assert str(exc.value) == f"{bad}:6: joint 'dh1' has no <parent link=...>"
    good = tmp_path / "irb.urdf"
    good.write_text(IRB)
    with pytest.raises(VerifyInputError) as exc:
        classify_source(load(good), base="nowhere")
    assert str(exc.value).startswith(f"{good}: ") and "--base" in str(exc.value) and "'nowhere'" in str(exc.value)


def test_the_robot_records_the_file_it_was_read_from(tmp_path):
    path = tmp_path / "irb.urdf"
    path.write_text(IRB)
    assert classify_source(load(path))[1].robot.source == str(path)
    assert classify_source(load(IRB))[1].robot.source == ""


def test_right_angles_written_rounded_are_read_exact_and_say_by_how_much():
    """π/2 written 1.5708 (5 digits): 3.67 µrad off each of the 5 angles; the family is judged with
    them exact, and the note says which conditions miss their bounds as written."""
    info, fit = classify_source(load(IRB.replace("1.5707963267948966", "1.5708")))
    off = 1.5708 - math.pi / 2
    assert info.rounding_max_rad == pytest.approx(off, rel=1e-9) and info.rounding_rad == pytest.approx(5 * off, rel=1e-9)
    assert fit.in_family
    rounding, as_written = info.notes
    assert rounding == ("5 origin angles are multiples of π/2 within the precision they are written with (up to "
                        "3.7 µrad off each, 18 µrad in all): the family is judged on the chain with them exact, the "
                        "nearest family member, and the pose check allows for the difference")
    assert as_written.startswith("as written, J1 ⊥ J2, J3 ⊥ J4, J4 ⊥ J5, J5 ⊥ J6, no lateral offset: the wrist "
                                 "centre in the J1–J2 plane miss their bounds only by that rounding (axes 1 and 2 are "
                                 "not perpendicular: they make 89.9998°; ")
    assert as_written.endswith("; lateral offset 0.00264 mm between the J1–J2 plane and the wrist centre)")
    assert "J2 ∥ J3" not in as_written
