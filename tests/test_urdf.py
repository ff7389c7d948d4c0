"""crosscheck.urdf: the generated URDFs read back, and every kind of bad URDF named (UrdfError)."""
from __future__ import annotations

import dataclasses
import math
import re
import subprocess
import sys
import time

import numpy as np
import pytest

import ref_impl as ri
from crosscheck import urdf as ur
from crosscheck.limits import MAX_LINKS
from crosscheck.urdf import urdf_from_robot
from ref_impl import robots as rb
from ref_impl.tolerances import CHAIN_REL, FK_ROT_ATOL, fd_atol, fk_atol_mm


def _two_joint_urdf(**edits) -> str:
    text = """<robot name="r">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="0" velocity="0"/></joint>
</robot>"""
    for old, new in edits.values():
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


def test_generated_urdf_reads_back_as_the_robot(rng):
    robot = ri.IRB1400
    chain = ur.parse_serial_chain(ur.urdf_from_robot(robot), ur.END_FRAME)
    q = rng.uniform(robot.limits_array[:, 0], robot.limits_array[:, 1], size=(200, 6))
    err = np.abs(chain.forward_kinematics(q) - ri.forward_kinematics(robot, q))
    assert err[:, :3, 3].max() <= 2 * fk_atol_mm(robot) and err[:, :3, :3].max() <= 2 * FK_ROT_ATOL
    assert np.allclose(chain.lower, robot.limits_array[:, 0], rtol=0, atol=0)


def test_model_tree_path_and_leaves():
    text = ur.urdf_from_vendor_chain(rb.vendor_chain("kuka_kr16_2"))
    m = ur.read_urdf(text)
    assert m.root == "base_link" and m.leaves() == ["tool0"]
    path = m.path("link_2", "tool0")
    assert [j.name for j in path] == ["joint_3", "joint_4", "joint_5", "joint_6", "tool0_joint"]
    assert m.subtree("link_5") == ["link_5", "link_6", "tool0"]
    assert np.allclose(ur.fixed_pose(m.path("base_link", "link_1"))[:3, 3], [0, 0, 675.0])


@pytest.mark.parametrize("edit, message", [
    (("</robot>", ""), "malformed XML"),
    (('<robot name="r">', '<rob name="r">'), "malformed XML"),
    (('<link name="c"/>', '<link name="b"/>'), "link 'b' is defined twice"),
    (('<joint name="j2"', '<joint name="j1"'), "joint 'j1' is defined twice"),
    (('type="revolute"', 'type="hinge"'), "has type 'hinge'"),
    (('<parent link="b"/>', '<parent link="x"/>'), "its parent link 'x' is not defined (a missing parent)"),
    (('<child link="c"/>', '<child link="z"/>'), "its child link 'z' is not defined"),
    (('<child link="c"/>', '<child link="b"/>'), "link 'b' is the child of two joints"),
    (('<parent link="a"/>', '<parent link="c"/>'), "the joints form a loop"),
    (('xyz="0.3 0 0"', 'xyz="0.3 0 inf"'), "non-finite number"),
    (('xyz="0.3 0 0"', 'xyz="0.3 0"'), "origin xyz must be 3 numbers"),
    (('rpy="0 0 0"', 'rpy="0 O 0"'), "origin rpy must be 3 numbers"),
    (('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>'), "has zero length"),
    (('lower="-2" upper="2"', 'lower="2" upper="-2"'), "limit lower 2 > upper -2"),
    (('lower="-2"', 'lower="nan"'), "non-finite number"),
    (('<limit lower="-2"', '<mimic joint="j9"/><limit lower="-2"'), "mimics 'j9', which is not a joint"),
])
def test_bad_urdfs_are_named(edit, message):
    with pytest.raises(ur.UrdfError, match=message.replace("(", r"\(").replace(")", r"\)")):
        ur.read_urdf(_two_joint_urdf(e=edit))


def test_several_roots_and_unknown_frames():
    with pytest.raises(ur.UrdfError, match="2 root links"):
        ur.read_urdf(_two_joint_urdf(e=('<link name="a"/>', '<link name="a"/><link name="lonely"/>')))
    m = ur.read_urdf(_two_joint_urdf())
    with pytest.raises(ur.UrdfError, match="tip 'q' is not a link"):
        m.path("a", "q")
    with pytest.raises(ur.UrdfError, match="tip 'a' is not below base 'c'"):
        m.path("c", "a")
    with pytest.raises(ur.UrdfError, match="root element is <foo>"):
        ur.read_urdf("<foo/>")
    with pytest.raises(TypeError, match="urdf_text must be a str"):
        ur.read_urdf(None)


def test_mimic_and_missing_limits_are_read_as_written():
    m = ur.read_urdf(_two_joint_urdf(e=('<limit lower="-2" upper="2" effort="0" velocity="0"/>',
                                        '<mimic joint="j1" multiplier="-2" offset="0.5"/>')))
    j2 = m.parent_joint["c"]
    assert (j2.mimic, j2.multiplier, j2.offset, j2.has_limit, j2.lower) == ("j1", -2.0, 0.5, False, None)
    chain = ur.serial_chain(m.path("a", "c"))                # the general method takes ±π where none is given
    assert chain.lower.tolist() == [-1.0, -math.pi]


def test_prismatic_joint_on_a_serial_chain_is_refused():
    with pytest.raises(ValueError, match="joint 'j2' is prismatic"):
        ur.parse_serial_chain(_two_joint_urdf(e=('name="j2" type="revolute"', 'name="j2" type="prismatic"')), "c")


def test_an_error_carries_the_line_of_its_element():
    with pytest.raises(ur.UrdfError) as exc:
        ur.read_urdf(_two_joint_urdf(e=('xyz="0.3 0 0"', 'xyz="${x} 0 0"')))
    assert exc.value.line == 5 and "joint 'j2': origin xyz must be 3 numbers, got '${x} 0 0'" in str(exc.value)
    with pytest.raises(ur.UrdfError) as exc:
        ur.read_urdf(_two_joint_urdf(e=("</robot>", "")))
    assert exc.value.line == 7 and "malformed XML: no element found" in str(exc.value)     # the end of the text


def test_xml_a_urdf_may_not_hold_is_refused():
    with pytest.raises(ur.UrdfError, match="refused XML: a DTD"):
        ur.read_urdf('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "x">]><robot name="&a;"/>')
    too_many = '<robot name="r">' + "<link name='l'/>" * (MAX_LINKS + 1) + "</robot>"
    with pytest.raises(ur.UrdfError, match="MAX_LINKS"):
        ur.read_urdf(too_many)
    with pytest.raises(ur.UrdfError, match="AXIS_COMPONENT_MAX"):
        ur.read_urdf(_two_joint_urdf(e=('<axis xyz="0 1 0"/>', '<axis xyz="0 1e200 0"/>')))
    m = ur.read_urdf(_two_joint_urdf(e=('<axis xyz="0 1 0"/>', f'<axis xyz="0 {ur.AXIS_COMPONENT_MAX:g} 0"/>')))
    assert m.joints[1].axis.tolist() == [0.0, 1.0, 0.0]                     # the twin: at the bound it normalises


#: Reading, walking and searching a chain of MAX_LINKS joints [s]: each step is linear (~3 s here on
#: an idle core); the loop check that followed each link's parents through a list took 83 s for 3000
#: joints and grows with the cube (~50 min for 10⁴), so a bound with room for a loaded machine still
#: tells them apart.
LONG_CHAIN_S = 20.0


def test_a_chain_of_the_most_links_allowed_is_read_in_linear_time():
    n = MAX_LINKS - 1
    text = "\n".join(['<robot name="chain">', *(f'<link name="l{i}"/>' for i in range(n + 1)),
                      *(f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
                        '<axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint>' for i in range(1, n + 1)),
                      "</robot>"])
    start = time.perf_counter()
    m = ur.read_urdf(text)
    assert m.leaves() == [f"l{n}"] and len(m.path("l0", f"l{n}")) == n and len(m.subtree("l0")) == n + 1
    assert time.perf_counter() - start <= LONG_CHAIN_S
    loop = text.replace('<parent link="l0"/>', f'<parent link="l{n}"/>')
    with pytest.raises(ur.UrdfError, match=r"the joints form a loop: .* \(9999 joints\)"):
        ur.read_urdf(loop)


@pytest.mark.parametrize("token, half_unit", [("1.5708", 5e-5), ("3.1416e0", 5e-5), ("-0.25", 5e-3), ("1.57e-2", 5e-5),
                                              ("0", 0.0), ("-1", 0.0), ("0.0", 0.0), ("1.5707963267948966", 5e-17)])
def test_the_precision_a_number_is_written_with(token, half_unit):
    assert ur.written_half_unit(token) == pytest.approx(half_unit, rel=1e-12, abs=0.0)


def test_right_angles_are_read_exactly_only_within_the_precision_they_are_written_with():
    from crosscheck.verify.chain import snap_right_angles
    text = urdf_from_robot(ri.IRB1400).replace("1.5707963267948966", "1.5708").replace(
        'rpy="0.0 0.0 0.0"', 'rpy="0.0 0.0 0.00002"', 1)
    model = ur.read_urdf(text)
    snapped, total, worst, count = snap_right_angles(model.joints)
    assert count == 5 and worst == pytest.approx(1.5708 - math.pi / 2) and total == pytest.approx(5 * worst)
    assert all(np.all(np.abs(j.rpy - np.round(j.rpy / (math.pi / 2)) * math.pi / 2) == 0)
               for j in snapped if np.any(np.abs(j.rpy) > 1))
    assert any(np.any(j.rpy == 0.00002) for j in snapped)          # 2·10⁻⁵ is no multiple of π/2 to its 5·10⁻⁶
    unchanged, total, _, count = snap_right_angles(ur.read_urdf(urdf_from_robot(ri.IRB1400)).joints)
    assert count == 0 and total == 0.0


def test_the_reader_stands_below_verify_and_the_libraries():
    """The URDF reader, its XML reader and its limits import nothing of `crosscheck verify` nor of
    the library adapters, which build on them: not on import, not while reading a file or naming
    what is wrong in it."""
    code = ("import sys\nfrom crosscheck import urdf\n"
            f"model = urdf.read_urdf({_two_joint_urdf()!r})\n"
            "try:\n    model.path('a', 'nowhere')\nexcept urdf.UrdfError as e:\n    print(e)\n"
            "print('ABOVE', sorted(m for m in sys.modules if m.startswith(('crosscheck.verify', 'crosscheck.libraries'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "ABOVE []" in out, out


def test_a_chain_is_read_from_the_root_given_and_a_chain_without_a_moving_joint_is_named():
    chain = ur.parse_serial_chain(_two_joint_urdf(), "c", root="b")
    assert chain.joint_names == ("j2",) and chain.lower.tolist() == [-2.0]
    assert chain.placements[0][:3, 3].tolist() == [300.0, 0.0, 0.0]              # j2's origin in b [mm]
    assert ur.parse_serial_chain(_two_joint_urdf(), "c").joint_names == ("j1", "j2")   # default: the root link
    fixed = _two_joint_urdf(a=('name="j1" type="revolute"', 'name="j1" type="fixed"'),
                            b=('name="j2" type="revolute"', 'name="j2" type="fixed"'))
    with pytest.raises(ValueError) as exc:
        ur.parse_serial_chain(fixed, "c")
    assert str(exc.value) == "no moving joint between the root and 'c'"


def test_a_links_children_are_the_joints_below_it_in_document_order_and_a_leaf_has_none():
    m = ur.read_urdf(_two_joint_urdf(e=('<link name="c"/>', '<link name="c"/><link name="d"/>'),
                                     f=("</robot>", '<joint name="j3" type="fixed"><parent link="a"/>'
                                                    '<child link="d"/></joint></robot>')))
    assert [j.name for j in m.children("a")] == ["j1", "j3"] and [j.name for j in m.children("b")] == ["j2"]
    assert m.children("c") == [] and m.children("d") == []
    m.children("a").clear()                                            # a copy: the model is unchanged
    assert len(m.children("a")) == 2


def _with_rotated_origin(chain: rb.VendorChain) -> rb.VendorChain:
    """The chain with its second joint's origin turned by rpy (0.1, −0.2, 0.3) rad (no catalogue chain
    turns a joint origin)."""
    joints = list(chain.joints)
    joints[1] = dataclasses.replace(joints[1], rpy=(0.1, -0.2, 0.3))
    return dataclasses.replace(chain, name=chain.name + "_rotated", joints=tuple(joints))


VENDOR_CHAINS = {c.name: c for c in rb.VENDOR_CHAINS} | {"kuka_kr16_2_rotated": _with_rotated_origin(
    rb.vendor_chain("kuka_kr16_2"))}


@pytest.mark.parametrize("name", list(VENDOR_CHAINS))
def test_the_urdf_of_a_vendor_chain_is_one_element_a_line_and_reads_back_as_the_chain(name, rng):
    chain = VENDOR_CHAINS[name]
    text = ur.urdf_from_vendor_chain(chain)
    lines = text.splitlines()
    assert text.endswith("</robot>\n") and len(lines) == 2 + 2 * len(chain.joints) + 3
    assert lines[:2] == [f'<robot name="{chain.name}">', '<link name="base_link"/>']
    assert lines[-3] == '<link name="tool0"/>' and lines[-2].startswith('<joint name="tool0_joint" type="fixed">')
    assert all(re.fullmatch(r'<link name="link_\d"/>|<joint .*</joint>', x) for x in lines[2:-3])
    read = ur.parse_serial_chain(text, "tool0")
    q = rng.uniform(read.lower, read.upper, size=(100, len(chain.joints)))
    assert read.lower.tolist() == [j.lower for j in chain.joints] and read.upper.tolist() == [j.upper for j in chain.joints]
    err = np.abs(read.forward_kinematics(q) - rb.vendor_forward_kinematics(chain, q))
    # each side a chain of products within fk_atol_mm / FK_ROT_ATOL for its reach (Σ‖xyz‖, SerialChain.reach_mm)
    assert err[:, :3, 3].max() <= 2 * CHAIN_REL * read.reach_mm and err[:, :3, :3].max() <= 2 * FK_ROT_ATOL


def test_the_body_jacobian_of_a_urdf_chain_is_the_derivative_of_its_pose_about_each_joints_own_axis(rng):
    """The KR 16-2's URDF turns about −z, y, y, −x, y, −x: the general method with these axes, against
    central differences of the chain's FK."""
    from helpers import body_jacobian_fd
    robot = ri.robots.catalogue()["kuka_kr16_2"]
    chain = ur.parse_serial_chain(ur.urdf_from_vendor_chain(rb.vendor_chain("kuka_kr16_2")), "tool0")
    assert chain.reach_mm <= robot.reach_mm                     # fd_atol of the robot bounds the chain's
    q = rng.uniform(chain.lower, chain.upper, size=(50, 6))
    err = np.abs(chain.jacobian(q) - body_jacobian_fd(chain.forward_kinematics, q))
    assert (err <= fd_atol(robot)).all(), err.max(axis=0)


def test_a_chain_takes_one_q_or_any_batch_and_names_a_q_of_the_wrong_length(rng):
    chain = ur.parse_serial_chain(_two_joint_urdf(), "c")
    q = rng.uniform(-1.0, 1.0, size=(2, 3, 2))
    T = chain.forward_kinematics(q)
    assert T.shape == (2, 3, 4, 4) and chain.jacobian(q).shape == (2, 3, 6, 2)
    assert np.allclose(chain.forward_kinematics(q[1, 2]), T[1, 2], rtol=0, atol=CHAIN_REL * chain.reach_mm)
    assert np.allclose(chain.jacobian(q[1, 2]), chain.jacobian(q)[1, 2], rtol=0, atol=CHAIN_REL * chain.reach_mm)
    with pytest.raises(ValueError) as exc:
        chain.link_matrices(np.zeros(3))
    assert str(exc.value) == "q must have shape (..., 2) [rad], got (3,)"


@pytest.mark.parametrize("q, error", [(["0.5", "0"], TypeError), ([True, False], TypeError),
                                      ([0.5 + 1j, 0.0], TypeError), ([math.nan, 0.0], ValueError)])
def test_a_chain_reads_q_through_the_reference_s_gate(q, error):
    """As ref_impl.forward_kinematics: no string, bool or complex is read as an angle, no NaN passes."""
    chain = ur.parse_serial_chain(_two_joint_urdf(), "c")
    with pytest.raises(error, match=r"^q must be"):
        chain.forward_kinematics(q)
    with pytest.raises(error, match=r"^q must be"):
        ri.forward_kinematics(ri.IRB1400, q * 3)
