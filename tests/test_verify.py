"""crosscheck.verify on files nobody here wrote (rtb-data's ROS-Industrial xacros, example-robot-data's
URDFs, read from the installed packages at test time), on the catalogue's vendor chains, on OPW parameter
files and on malformed input; the CLI through `add_arguments` and `command`."""
from __future__ import annotations

import argparse
import dataclasses
import errno
import importlib
import io
import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
import rtbdata

from crosscheck.compare import arms
from crosscheck.failures import Failure
from crosscheck import urdf as ur, verify as vf
from crosscheck.urdf import urdf_from_robot
from crosscheck.libraries import pinocchio as pa
from crosscheck.tolerances import float64_bounds
import ref_impl as ri
from ref_impl import robots as rb
from ref_impl.tolerances import CHAIN_REL, FK_ROT_ATOL, RANK_RTOL, fk_atol_mm, jacobian_atol, root_atol_rad
from crosscheck.defaults import DEFAULT_SEED

SEED = DEFAULT_SEED
#: Rounding of a length summed from URDF offsets of ≤ 1 m: CHAIN_REL × 1000 mm.
SUM_ATOL_MM = CHAIN_REL * 1000.0
RTB = Path(rtbdata.__file__).parent / "xacro"
KUKA = RTB / "kuka_description"
#: rtb-data files that are in the paper's family (ROS-Industrial support packages).
IN_FAMILY = {
    "irb140": RTB / "abb_irb140_description/urdf/irb140.xacro",
    "kr3r540": KUKA / "kuka_kr3/urdf/kr3r540.xacro",
    "kr5_arc": KUKA / "kuka_kr5/urdf/kr5_arc.xacro",
    "kr6r700sixx": KUKA / "kuka_kr6/urdf/kr6r700sixx.xacro",
    "kr6r900sixx": KUKA / "kuka_kr6/urdf/kr6r900sixx.xacro",
    "kr10r1100sixx": KUKA / "kuka_kr10/urdf/kr10r1100sixx.xacro",
}
KR6 = IN_FAMILY["kr6r700sixx"]
#: The OPW set ROS-Industrial publishes for the KR 6 R700 sixx (moveit_opw_kinematics_plugin's README).
KR6_OPW = """\
opw_kinematics_geometric_parameters:
  a1:  0.025
  a2: -0.035
  b:   0.000
  c1:  0.400
  c2:  0.315
  c3:  0.365
  c4:  0.080
opw_kinematics_joint_offsets: [0.0, -1.57079632679, 0, 0, 0, 0]
opw_kinematics_joint_sign_corrections: [-1, 1, 1, -1, 1, -1]
"""


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    parser = argparse.ArgumentParser(prog="crosscheck verify")
    vf.add_arguments(parser)
    args = parser.parse_args(argv)
    out, err = io.StringIO(), io.StringIO()
    code = vf.command(args, stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


def parse_error(argv: list[str], capsys) -> str:
    parser = argparse.ArgumentParser(prog="crosscheck verify")
    vf.add_arguments(parser)
    with pytest.raises(SystemExit) as exc:
        parser.parse_args(argv)
    assert exc.value.code == 2
    return capsys.readouterr().err


@pytest.fixture(scope="module")
def kr6_urdf() -> str:
    return vf.load(KR6).urdf


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


# -- in the family: the derived model reproduces the file ------------------------------------------

@pytest.mark.parametrize("name", list(IN_FAMILY))
def test_crosscheck_rtb_xacro_in_family_reproduces_the_tip_pose_in_pinocchio(name):
    source = vf.load(IN_FAMILY[name])
    info, fit = vf.classify_source(source)
    assert fit.in_family, fit.reasons
    assert source.kind is vf.SourceKind.XACRO and info.tip == "tool0" and len(info.joint_names) == 6
    robot = fit.robot
    model = pa.model_from_urdf(source.urdf, info.tip, joints=info.joint_names)
    q = np.random.default_rng(SEED).uniform(info.lower, info.upper, size=(500, 6))
    T_file = pa.forward_kinematics(model, q)
    T = rb.vendor_flange_pose(robot, q)
    pos = np.linalg.norm(T[:, :3, 3] - T_file[:, :3, 3], axis=1)
    rot = np.abs(T[:, :3, :3] - T_file[:, :3, :3]).max(axis=(1, 2))
    pos_bound, rot_bound = vf.pose_bounds(robot, fit, info.rounding_rad)
    assert pos.max() <= vf.POSE_TARGET_MM, f"max {pos.max():.3g} mm at q = {q[np.argmax(pos)]}"
    assert pos.max() <= pos_bound + float64_bounds(robot.reach_mm).fk_atol_mm      # the derived bound, too
    assert rot.max() <= rot_bound + FK_ROT_ATOL
    # the body Jacobian of the file's tip = ⁶J₆ through the joint map and the tool's adjoint
    J = pa.jacobian(model, q[:100])
    ja = jacobian_atol(robot)
    atol = (3 * ja + 2 * ja[3:4] * np.linalg.norm(np.asarray(robot.tool)[:3, 3])
            + np.array([[pos_bound]] * 3 + [[rot_bound]] * 3))         # the file's departure from the model
    assert np.all(np.abs(J - rb.vendor_flange_jacobian(robot, q[:100])) <= atol)


def test_the_tilt_gain_bounds_the_measured_sup_and_is_not_looser():
    """TILT_GAIN's twin: ‖Rot(u, q) − Rot(u′, q)‖₂ / |u − u′| measured over tilts η = 10⁻⁶ of random unit
    axes and a grid of q has the derived first-order sup 2 (at q = π, transcribed): the gain covers it,
    and a gain widened past 1.25× of it (the second-order margin) is looser than its derivation."""
    rng = np.random.default_rng(SEED)
    u = rng.normal(size=(400, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    v = u + 1e-6 * rng.normal(size=u.shape)
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    eta = np.linalg.norm(u - v, axis=1)
    measured = 0.0
    for q in np.linspace(-math.pi, math.pi, 721):
        Ru = ri.axis_angle_matrix(u, q)[..., :3, :3]
        Rv = ri.axis_angle_matrix(v, q)[..., :3, :3]
        measured = max(measured, float((np.linalg.norm(Ru - Rv, ord=2, axis=(1, 2)) / eta).max()))
    sup = 2.0
    assert measured == pytest.approx(sup, rel=1e-6)
    assert measured <= vf.TILT_GAIN <= 1.25 * sup


def test_the_kr6_xacro_and_its_opw_file_give_the_same_robot(tmp_path):
    from_urdf = vf.classify_source(vf.load(KR6))[1].robot
    from_opw = vf.classify_source(vf.load(write(tmp_path, "opw_parameters_kr6r700sixx.yaml", KR6_OPW)))[1].robot
    for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6"):
        assert getattr(from_opw, k) == pytest.approx(getattr(from_urdf, k), abs=SUM_ATOL_MM)
    assert from_opw.joint_signs == from_urdf.joint_signs                 # the same controller joint values q
    written = abs(1.57079632679 - math.pi / 2)                           # the OPW file's π/2, 5·10⁻¹² rad short
    assert np.allclose(from_opw.joint_offsets, from_urdf.joint_offsets, rtol=0, atol=written + root_atol_rad())


KR6_LIMITS = """unit: deg
limits:
  - [-170, 170]
  - [-190, 45]
  - [-120, 156]
  - [-185, 185]
  - [-120, 120]
  - [-350, 350]
"""


def test_an_opw_file_is_read_within_200_degrees_or_within_its_limits_file(tmp_path):
    opw = write(tmp_path, "opw_parameters_kr6r700sixx.yaml", KR6_OPW)
    info, fit = vf.classify_source(vf.load(opw))
    assert np.allclose(info.lower, -math.radians(200)) and np.allclose(info.upper, math.radians(200))
    assert any("±200°" in n for n in info.notes)
    # both wrist zeros θ'5 = ±π lie inside: a LIN about each is designed
    from crosscheck.ik import scenarios as sc
    plan = sc.plan(fit.robot)
    assert not [u for u in plan.undesigned if u.zero.locus is sc.Locus.WRIST]
    assert {z.label for z in sc.reachable_zeros(fit.robot) if z.locus is sc.Locus.WRIST} >= {"θ'5 = −π", "θ'5 = π"}
    info, fit = vf.classify_source(vf.load(opw, limits=write(tmp_path, "kr6_limits.yaml", KR6_LIMITS)))
    assert np.allclose(np.degrees(info.lower), [-170, -190, -120, -185, -120, -350])
    assert np.allclose(np.degrees(info.upper), [170, 45, 156, 185, 120, 350])
    q = np.radians([[-170, -190, -120, -185, -120, -350], [170, 45, 156, 185, 120, 350]])
    theta = np.asarray(fit.robot.joint_signs) * q + np.asarray(fit.robot.joint_offsets)
    assert np.allclose(np.sort(theta, axis=0), np.asarray(fit.robot.limits).T)


@pytest.mark.parametrize("text, message", [
    ("unit: grad\nlimits: []\n", "unit must be one of deg, rad"),
    ("unit: deg\n", "exactly 'unit'"),
    ("unit: deg\nlimits: [[1, 2]]\n", r"six \[lower, upper\] pairs"),
    ("unit: deg\nlimits: [[-1, 1], [-1, 1], [2, 1], [-1, 1], [-1, 1], [-1, 1]]\n", "joint 3: lower 2 is not below"),
    ("unit: rad\nlimits: [[-1, 1], [-1, 1], [-1, 1], [-1, 1], [-1, 1], [-1, 20]]\n", "joint 6: .* beyond ±4π"),
    ("unit: deg\nlimits: [[-1, 1], [-1, x], [-1, 1], [-1, 1], [-1, 1], [-1, 1]]\n", "joint 2"),
])
def test_a_bad_limits_file_is_refused_naming_the_file_and_joint(tmp_path, text, message):
    opw = write(tmp_path, "opw_parameters_kr6r700sixx.yaml", KR6_OPW)
    bad = write(tmp_path, "lim.yaml", text)
    with pytest.raises(vf.VerifyInputError, match=f"lim.yaml: .*{message}"):
        vf.load(opw, limits=bad)


_SIX = "\n".join(["  - [-170, 170]"] * 6) + "\n"


@pytest.mark.parametrize("text, message", [
    ("unit: deg\nlimit: []\n",
     "a limits file maps exactly 'unit' (deg or rad) and 'limits' (six [lower, upper] pairs), got a dict of 2 items"),
    ("unit: deg\nlimits:\n" + _SIX[16:], "limits must be a list of six [lower, upper] pairs, got a list of 5 items"),
    ("unit: deg\nlimits:\n  - [-1, 1]\n  - [-1, 0, 1]\n" + _SIX[32:],
     "joint 2: must be [lower, upper], got a list of 3 items"),
    ("unit: deg\nlimits:\n  - 5\n" + _SIX[16:], "joint 1: must be [lower, upper], got 5"),
    ("unit: deg\nlimits:\n" + _SIX[:32] + "  - [10, 10]\n" + _SIX[48:],
     "joint 3: lower 10 is not below upper 10 (deg)"),
    ("unit: rad\nlimits:\n" + "  - [-3, 3]\n" * 5 + "  - [-12.6, 1]\n",
     "joint 6: [-12.6, 1] rad reaches beyond ±4π rad (ref_impl's LIMIT_BOUND_RAD)"),
    ("unit: 18446744073709551616\nlimits: []\n", "unit must be one of deg, rad, got an integer of 20 digits"),  # 2**64
    ("unit: 9223372036854775808\nlimits: []\n", "unit must be one of deg, rad, got 9223372036854775808"),     # 2**63
    ("unit: " + "x" * 100 + "\nlimits: []\n",
     "unit must be one of deg, rad, got '" + "x" * 59 + "… (102 characters)"),
])
def test_a_bad_limits_file_gets_one_message_naming_the_file_the_joint_and_what_it_holds(tmp_path, text, message):
    """Integers beyond 64 bits are described, not printed; other values are shown cut to 60 characters."""
    bad = write(tmp_path, "lim.yaml", text)
    with pytest.raises(vf.VerifyInputError) as exc:
        vf.read_limits(bad)
    assert str(exc.value) == f"{bad}: {message}"


def test_a_limits_file_that_yaml_cannot_parse_or_that_is_missing_is_named(tmp_path):
    bad = write(tmp_path, "lim.yaml", "unit: [deg\n")
    with pytest.raises(vf.VerifyInputError, match=f"^{re.escape(str(bad))}: malformed YAML"):
        vf.read_limits(bad)
    with pytest.raises(vf.VerifyInputError, match=f"^{re.escape(str(tmp_path / 'nope.yaml'))}: no such file"):
        vf.read_limits(tmp_path / "nope.yaml")


def test_limits_at_4_pi_are_read_and_a_file_in_degrees_is_read_in_radians(tmp_path):
    at_bound = write(tmp_path, "at.yaml", "unit: rad\nlimits:\n" + "  - [-3, 3]\n" * 5 + f"  - [{-4 * math.pi!r}, 1]\n")
    assert vf.read_limits(at_bound)[-1] == (-4 * math.pi, 1.0)
    assert vf.read_limits(write(tmp_path, "deg.yaml", "unit: deg\nlimits:\n" + _SIX)) == ((-math.radians(170),
                                                                                              math.radians(170)),) * 6


def _packaged_kr6(tmp_path: Path, kr6_urdf: str) -> Path:
    """A top-level xacro named "$(arg name)_$(env VERIFY_TEST_NAME)" that includes the KR6's body from
    the package bot_support under tmp_path/packages, with a root link "world" above base_link."""
    pkg = tmp_path / "packages" / "bot_support"
    (pkg / "urdf").mkdir(parents=True)
    (pkg / "package.xml").write_text("<package><name>bot_support</name></package>", encoding="utf-8")
    body = kr6_urdf[kr6_urdf.index(">", kr6_urdf.index("<robot")) + 1: kr6_urdf.rindex("</robot>")]
    world = ('<link name="world"/><joint name="world_joint" type="fixed"><parent link="world"/>'
             '<child link="base_link"/><origin xyz="0 0 0.5"/></joint>')                   # a root above base_link
    xmlns = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'
    (pkg / "urdf" / "body.xacro").write_text(f"<robot {xmlns}>{world}{body}</robot>", encoding="utf-8")
    return write(tmp_path, "top.xacro", '<robot name="$(arg name)_$(env VERIFY_TEST_NAME)" '
                 'xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:arg name="name" default="none"/>'
                 '<xacro:include filename="$(find bot_support)/urdf/body.xacro"/></robot>')


def test_verify_passes_each_of_its_arguments_to_the_step_that_reads_it(tmp_path, kr6_urdf, monkeypatch):
    """verify() = load → classify_source → run_checks: n, seed, libraries, kind, limits, xacro_args,
    package_paths, allow_env, tip and base each reach the step that reads it (the checks recorded here)."""
    seen = {}

    def record(source, info, fit, n, seed, libraries):
        seen.update(source=source, info=info, fit=fit, n=n, seed=seed, libraries=libraries)
        return "checked"

    monkeypatch.setattr(vf.run, "run_checks", record)
    opw = write(tmp_path, "opw_parameters_kr6r700sixx.yaml", KR6_OPW)
    limits = write(tmp_path, "lim.yaml", KR6_LIMITS)
    assert vf.verify(opw, n=7, seed=3, libraries=["pinocchio"], limits=limits) == "checked"
    assert (seen["n"], seen["seed"], seen["libraries"]) == (7, 3, ("pinocchio",))
    assert np.allclose(np.degrees(seen["info"].upper), [170, 45, 156, 185, 120, 350])          # the limits file's
    vf.verify(KR6_OPW, kind="opw")
    assert seen["source"].kind is vf.SourceKind.OPW and (seen["n"], seen["seed"]) == (vf.DEFAULT_N, DEFAULT_SEED)
    top = _packaged_kr6(tmp_path, kr6_urdf)
    monkeypatch.setenv("VERIFY_TEST_NAME", "env")
    vf.verify(top, tip="link_6", base="base_link", xacro_args={"name": "kr6"}, package_paths=[tmp_path / "packages"],
              allow_env=["VERIFY_TEST_NAME"])
    assert seen["source"].name == "kr6_env" and (seen["info"].base, seen["info"].tip) == ("base_link", "link_6")
    with pytest.raises(TypeError, match="base must be a link name"):
        vf.verify(top, base=1, xacro_args={"name": "kr6"}, package_paths=[tmp_path / "packages"],
                  allow_env=["VERIFY_TEST_NAME"])
    with pytest.raises(vf.VerifyInputError, match="bot_support"):                # found only on package_paths
        vf.verify(top, xacro_args={"name": "kr6"}, allow_env=["VERIFY_TEST_NAME"])


def test_limits_are_refused_for_a_urdf(tmp_path):
    with pytest.raises(vf.VerifyInputError, match="--limits given, but this is not an OPW file"):
        vf.load(KR6, limits=write(tmp_path, "lim.yaml", KR6_LIMITS))


@pytest.mark.slow
@pytest.mark.parametrize("name", list(IN_FAMILY))
def test_crosscheck_verify_every_check_agrees_on_rtb_xacros(name):
    result = vf.verify(IN_FAMILY[name], n=100, seed=SEED)
    assert result.status is vf.Status.AGREES, result.failures
    assert [c.name for c in result.checks] == ["pose", "crosscheck", "proofs", "loci", "ik"]
    assert all(c.ok and c.compared > 0 for c in result.checks)
    assert result.checks[0].figures["position_max_mm"] <= vf.POSE_TARGET_MM


# -- outside the family: exit 3 with the reason ----------------------------------------------------

def findings(result_or_fit) -> dict:
    fit = getattr(result_or_fit, "fit", result_or_fit)
    return {f.condition: f for f in fit.findings}


def test_kr210_of_rtb_data_has_a_lateral_offset():
    # rtb-data's KR 210 L150 is a CAD export, not the ROS-Industrial one: the joint origins put axis 1 at
    # y = 0.97586 mm and the forearm at y = 0.97586 − 37.476 − 147.5 + 184.0 = −0.00014 mm, so the wrist
    # centre sits 0.976 mm beside the J1–J2 plane: outside the family (a real KR 210 has none)
    info, fit = vf.classify_source(vf.load(KUKA / "kuka_kr210/urdf/kr210l150.xacro"))
    assert fit.reasons == ("lateral offset 0.976 mm between the J1–J2 plane and the wrist centre",)
    expected = 37.476 + 147.5 - 184.0
    assert findings(fit)[rb.Condition.NO_LATERAL_OFFSET].measured == pytest.approx(expected, abs=SUM_ATOL_MM)


@pytest.mark.parametrize("path, tip, reasons", [
    (KUKA / "kuka_lbr_iiwa/urdf/lbr_iiwa_14_r820.xacro", None,
     ["7 moving joints between base and tip (7 revolute): the paper's family has six revolute joints"]),
    # Puma 560: l2_2 + l3_2 + l4_4y = 142.24 + 25.4 − 38.1 mm between the shoulder plane and the wrist
    (RTB / "unimation_puma560_description/urdf/puma560_robot.urdf.xacro", None,
     ["lateral offset 129.5 mm between the J1–J2 plane and the wrist centre"]),
    (KUKA / "kuka_kr210/urdf/kr210l150.xacro", None,
     ["lateral offset 0.976 mm between the J1–J2 plane and the wrist centre"]),
], ids=["lbr_iiwa", "puma560", "kr210l150"])
def test_rtb_xacros_outside_the_family_exit_3_with_the_reason(path, tip, reasons):
    code, out, err = run_cli([str(path), "--n", "10"])
    assert code == 3
    assert [line.strip()[2:] for line in out.splitlines() if line.startswith("  - ")] == reasons


def test_ur5_is_refused_with_every_reason(tmp_path):
    p = write(tmp_path, "ur5.urdf", arms.urdf_text("ur5"))
    result = vf.verify(p, n=10)
    assert result.status is vf.Status.OUT_OF_FAMILY and not result.checks
    f = findings(result)
    # UR5 DH: axes 2, 3, 4 parallel; d5 = 94.65 mm between the axes 5 and 6 crossings; d4 = 109.15 mm
    assert [x.condition for x in result.fit.findings if not x.ok] == [
        rb.Condition.J3_PERP_J4, rb.Condition.AXIS6_THROUGH_CENTRE, rb.Condition.NO_LATERAL_OFFSET]
    assert f[rb.Condition.J3_PERP_J4].measured <= math.degrees(rb.GEOMETRY_ATOL_RAD)
    assert f[rb.Condition.AXIS6_THROUGH_CENTRE].measured == pytest.approx(94.65, abs=rb.GEOMETRY_ATOL)
    assert f[rb.Condition.NO_LATERAL_OFFSET].measured == pytest.approx(109.15, abs=rb.GEOMETRY_ATOL)
    code, out, _ = run_cli([str(p), "--n", "10"])
    assert code == 3 and "axes 3 and 4 are not perpendicular: they make 0°" in out
    assert "wrist axis 6 misses the wrist centre by 94.6" in out and "lateral offset 109.1" in out


def test_panda_is_refused_for_its_seven_joints(tmp_path):
    p = write(tmp_path, "panda.urdf", arms.urdf_text("panda"))
    code, out, _ = run_cli([str(p), "--tip", arms.ARMS["panda"]])
    assert code == 3 and "7 moving joints between base and tip (7 revolute)" in out
    code, _, err = run_cli([str(p)])                                  # three leaves, no tool0
    assert code == 2 and "give --tip" in err and "panda_leftfinger" in err


# -- the catalogue's vendor chains through verify ---------------------------------------------------

@pytest.mark.parametrize("name", [c.name for c in rb.VENDOR_CHAINS])
def test_crosscheck_every_vendor_chain_through_verify_agrees_with_the_catalogue(name, tmp_path):
    chain = rb.vendor_chain(name)
    entry = rb.catalogue()[name]
    source = vf.load(write(tmp_path, f"{name}.urdf", ur.urdf_from_vendor_chain(chain)))
    info, fit = vf.classify_source(source)
    assert fit.in_family and info.tip == "tool0"
    r = fit.robot
    for k in ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6"):
        assert getattr(r, k) == pytest.approx(getattr(entry, k), abs=fk_atol_mm(entry))
    assert r.joint_signs == entry.joint_signs
    assert np.allclose(r.joint_offsets, entry.joint_offsets, rtol=0, atol=root_atol_rad())
    assert np.allclose(r.limits, entry.limits, rtol=0, atol=root_atol_rad(4 * math.pi))
    assert np.allclose(r.base, entry.base, rtol=0, atol=fk_atol_mm(entry))
    assert np.allclose(r.tool, entry.tool, rtol=0, atol=fk_atol_mm(entry))
    pose = vf.checks.pose_check(source, info, fit, 200, np.random.default_rng(SEED), ("pinocchio",))
    assert pose.ok and pose.figures["position_max_mm"] <= vf.POSE_TARGET_MM, pose.failures


# -- OPW parameter files ---------------------------------------------------------------------------

def test_opw_file_in_the_family_and_its_stated_joint_map(tmp_path):
    p = write(tmp_path, "opw_parameters_kr6r700sixx.yaml", KR6_OPW)
    source = vf.load(p)
    assert source.kind is vf.SourceKind.OPW and source.name == "kr6r700sixx"
    info, fit = vf.classify_source(source)
    direct = rb.robot_from_opw(source.opw)
    assert (direct.l1, direct.l2, direct.l3, direct.lambda1, direct.lambda4, direct.lambda6) == pytest.approx(
        (25.0, 315.0, 35.0, 400.0, 365.0, 80.0), abs=fk_atol_mm(direct))         # a1, c2, −a2, c1, c3, c4
    assert fit.robot.joint_signs == direct.joint_signs
    pose = vf.checks.pose_check(source, info, fit, 300, np.random.default_rng(SEED), None)
    assert pose.ok and pose.figures["position_max_mm"] <= vf.POSE_TARGET_MM
    assert pose.figures["dh_direct_map_max_diff_mm"] <= fk_atol_mm(fit.robot)


#: The two ways an OPW file's pose is computed besides the model, as the report names them.
OPW_WITNESSES = ["OPW closed form (ref_impl.robots.opw_forward_kinematics)",
                 "direct map l1 = a1, l2 = c2, l3 = −a2, λ1 = c1, λ4 = c3, λ6 = c4 (robot_from_opw)"]


def test_an_opw_file_is_witnessed_by_its_closed_form_and_its_direct_map_within_twice_the_chain_bound(monkeypatch):
    """Each witness and the model compute the pose by their own chain of products, each within
    fk_atol_mm / FK_ROT_ATOL of the exact pose: they agree within twice that, and a witness off by
    twice the bound fails."""
    source = vf.load(KR6_OPW, kind="opw")
    info, fit = vf.classify_source(source)
    robot = fit.robot
    check = vf.checks.pose_check(source, info, fit, 20, np.random.default_rng(SEED), None)
    assert check.ok and [r["witness"] for r in check.figures["witnesses"]] == OPW_WITNESSES
    assert all((r["position_bound_mm"], r["rotation_bound"]) == (2 * fk_atol_mm(robot), 2 * FK_ROT_ATOL)
               for r in check.figures["witnesses"])
    real = rb.opw_forward_kinematics
    for entry, step in (((0, 3), 4 * fk_atol_mm(robot)), ((0, 0), 4 * FK_ROT_ATOL)):     # p_x, then R_xx
        def off(params, q, entry=entry, step=step):
            T = real(params, q)
            T[..., entry[0], entry[1]] += step
            return T

        monkeypatch.setattr(vf.checks.rb, "opw_forward_kinematics", off)
        failed = vf.checks.pose_check(source, info, fit, 20, np.random.default_rng(SEED), None)
        assert [f.where for f in failed.failures] == [f"pose: {OPW_WITNESSES[0]}"]
    direct = rb.robot_from_opw(source.opw)
    moved = dataclasses.replace(direct, l2=direct.l2 + vf.POSE_TARGET_MM)
    figures = {}
    vf.checks._opw_witnesses(source, moved, figures)
    assert figures == {"dh_direct_map_max_diff_mm": abs(moved.l2 - direct.l2)}


#: The head of the pose check's evidence table in verify.md.
POSE_TABLE_HEAD = ["| witness | max \\|Δp\\| [mm] | bound [mm] | max \\|ΔR\\| | bound | Jacobian error / bound |",
                   "|---|---|---|---|---|---|"]


def test_the_pose_evidence_of_an_opw_file_shows_no_jacobian_error_for_its_fk_only_witnesses():
    """The closed form and the direct map give a pose but no Jacobian: their rows say so with a dash."""
    from crosscheck.render import verify as rv
    source = vf.load(KR6_OPW, kind="opw")
    info, fit = vf.classify_source(source)
    check = vf.checks.pose_check(source, info, fit, 20, np.random.default_rng(SEED), None)
    rows = check.figures["witnesses"]
    assert [r["witness"] for r in rows] == OPW_WITNESSES and not any("jacobian_ratio_max" in r for r in rows)
    assert rv.details(check) == "\n".join(POSE_TABLE_HEAD + [
        f"| {r['witness']} | {r['position_max_mm']:.3g} | {r['position_bound_mm']:.3g} | {r['rotation_max']:.3g} | "
        f"{r['rotation_bound']:.3g} | — |" for r in rows]) + "\n"


def test_opw_file_with_b_is_outside_with_a_lateral_offset(tmp_path):
    p = write(tmp_path, "opw_parameters_x.yaml", KR6_OPW.replace("b:   0.000", "b:   0.040"))
    code, out, _ = run_cli([str(p)])
    assert code == 3 and "lateral offset 40.0 mm between the J1–J2 plane and the wrist centre" in out


def test_opw_file_nested_with_rosparam_degrees(tmp_path):
    nested = "manipulator:\n  kinematics_solver: x\n" + "".join("  " + line + "\n" for line in KR6_OPW.splitlines())
    nested = nested.replace("[0.0, -1.57079632679, 0, 0, 0, 0]", "[0.0, deg(-90), 0, 0, 0, 0]")
    params = vf.read_opw_yaml(nested)
    assert params.offsets[1] == -math.pi / 2 and params.c3 == 0.365


@pytest.mark.parametrize("text, message", [
    ("a: [1, 2", "malformed YAML"),
    ("foo: 1\n", "no opw_kinematics_geometric_parameters"),
    (KR6_OPW.replace("  c4:  0.080\n", ""), "lacks c4"),
    (KR6_OPW.replace("0.365", ".nan"), "c3 must be finite"),
    (KR6_OPW.replace("[-1, 1, 1, -1, 1, -1]", "[-1, 1, 1, -1, 1]"), "must be a list of 6 numbers"),
    (KR6_OPW.replace("[-1, 1, 1, -1, 1, -1]", "[-1, 1, 2, -1, 1, -1]"), "must each be +1 or -1"),
    (KR6_OPW.replace("-1.57079632679", "'import os'"), "must be a number"),
])
def test_malformed_opw_files_exit_2(tmp_path, text, message):
    code, _, err = run_cli([str(write(tmp_path, "opw_parameters_bad.yaml", text))])
    assert code == 2 and message in err and err.count("\n") == 1 and "Traceback" not in err


def _indented(text: str, levels: int) -> str:
    """text nested `levels` mappings deep (keys k0, k1, …)."""
    for i in reversed(range(levels)):
        text = f"k{i}:\n" + "".join("  " + line + "\n" for line in text.splitlines())
    return text


def test_an_opw_block_is_found_three_levels_down_and_no_deeper():
    assert vf.read_opw_yaml(_indented(KR6_OPW, 3)).c3 == 0.365
    with pytest.raises(vf.VerifyInputError) as exc:
        vf.read_opw_yaml(_indented(KR6_OPW, 4), label="deep.yaml")
    assert str(exc.value) == "deep.yaml: no opw_kinematics_geometric_parameters in the file"


def test_an_opw_file_without_offsets_or_signs_reads_zeros_and_ones_and_keeps_its_name_and_label():
    bare = "\n".join(line for line in KR6_OPW.splitlines() if not line.startswith("opw_kinematics_joint"))
    params = vf.read_opw_yaml(bare, name="kr6", label="kr6.yaml")
    assert (params.offsets, params.sign_corrections) == ((0.0,) * 6, (1.0,) * 6)
    assert (params.name, params.source) == ("kr6", "kr6.yaml")
    unnamed = vf.read_opw_yaml(bare)
    assert (unnamed.name, unnamed.source) == ("opw", "text")
    assert (params.a1, params.a2, params.b, params.c1, params.c2, params.c3, params.c4) == (
        0.025, -0.035, 0.0, 0.4, 0.315, 0.365, 0.08)


@pytest.mark.parametrize("blocks", [2, 3])
def test_an_opw_file_with_several_parameter_sets_is_refused_by_their_count(blocks):
    text = "".join(_indented(KR6_OPW, 1).replace("k0:", f"robot{i}:") for i in range(blocks))
    with pytest.raises(vf.VerifyInputError) as exc:
        vf.read_opw_yaml(text, label="two.yaml")
    assert str(exc.value) == f"two.yaml: {blocks} OPW parameter sets in the file; give one"


def test_an_opw_length_is_read_up_to_the_reach_bound_and_refused_beyond_it():
    from ref_impl.tolerances import REACH_MAX_MM
    at = KR6_OPW.replace("c4:  0.080", f"c4:  {REACH_MAX_MM / 1000.0!r}")
    assert vf.read_opw_yaml(at).c4 == REACH_MAX_MM / 1000.0
    beyond = KR6_OPW.replace("c4:  0.080", f"c4:  {REACH_MAX_MM / 1000.0 * (1 + 1e-9)!r}")
    with pytest.raises(vf.VerifyInputError) as exc:
        vf.read_opw_yaml(beyond, label="far.yaml")
    assert str(exc.value).startswith("far.yaml: c4 = ") and str(exc.value).endswith(
        f" m is beyond the {REACH_MAX_MM:g} mm a robot may reach (REACH_MAX_MM)")


@pytest.mark.parametrize("value, message", [
    ("true", "text: c3 must be a number, got True"), ("[1]", "text: c3 must be a number, got a list of 1 items"),
    ("1" + "0" * 400, "text: c3 must be a finite number, got an integer of 401 digits (beyond float64)"),
    (".inf", "text: c3 must be finite, got inf")])
def test_an_opw_length_that_is_no_finite_number_is_named_with_its_value(value, message):
    with pytest.raises(vf.VerifyInputError) as exc:
        vf.read_opw_yaml(KR6_OPW.replace("c3:  0.365", f"c3:  {value}"))
    assert str(exc.value) == message


@pytest.mark.parametrize("old, new, message", [
    ("opw_kinematics_geometric_parameters:\n", "opw_kinematics_geometric_parameters: [0.025, -0.035]\nlengths:\n",
     "text: opw_kinematics_geometric_parameters must map a1, a2, b, c1 … c4 to lengths [m]"),
    ("  c3:  0.365\n  c4:  0.080\n", "", "text: opw_kinematics_geometric_parameters lacks c3, c4"),
    ("[-1, 1, 1, -1, 1, -1]", "[-1, 1, 1, -1, 1]",
     "text: opw_kinematics_joint_sign_corrections must be a list of 6 numbers, got a list of 5 items"),
    ("[0.0, -1.57079632679, 0, 0, 0, 0]", "0",
     "text: opw_kinematics_joint_offsets must be a list of 6 numbers, got 0"),
])
def test_a_malformed_opw_parameter_set_is_refused_saying_what_it_holds(old, new, message):
    with pytest.raises(vf.VerifyInputError) as exc:
        vf.read_opw_yaml(_edit(KR6_OPW, old, new))
    assert str(exc.value) == message


# -- malformed URDFs: each its exit status and message -----------------------------------------------

def _edit(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


def _joint(text: str, name: str) -> str:
    start = text.index(f'<joint name="{name}"')
    return text[start:text.index("</joint>", start) + len("</joint>")]


@pytest.mark.parametrize("case, code, message", [
    ("truncated", 2, "malformed XML"),
    ("mimic", 3, "joint 3 (joint_a3) mimics 'joint_a2': a coupled angle"),
    ("prismatic", 3, "joint 3 (joint_a3) is prismatic: the paper's family has six revolute joints"),
    ("duplicate_link", 2, "link 'link_3' is defined twice"),
    ("loop", 2, "the joints form a loop"),
    ("missing_parent", 2, "its parent link 'nowhere' is not defined (a missing parent)"),
    ("nan", 2, "non-finite number"),
    ("no_limit", 2, "revolute joint 'joint_a5' has no <limit"),
    ("bad_number", 2, "origin xyz must be 3 numbers"),
])
def test_malformed_urdf_exit_status_and_message(kr6_urdf, tmp_path, case, code, message):
    t = kr6_urdf
    j3, j5 = _joint(t, "joint_a3"), _joint(t, "joint_a5")
    text = {
        "truncated": t[: len(t) // 2],
        "mimic": _edit(t, j3, j3.replace("</joint>", '<mimic joint="joint_a2"/></joint>')),
        "prismatic": _edit(t, j3, j3.replace('type="revolute"', 'type="prismatic"')),
        "duplicate_link": _edit(t, '<link name="link_4"', '<link name="link_3"'),
        "loop": _edit(t, j3, j3.replace('<parent link="link_2"/>', '<parent link="link_6"/>')),
        "missing_parent": _edit(t, j3, j3.replace('<parent link="link_2"/>', '<parent link="nowhere"/>')),
        "nan": _edit(t, j3, j3.replace('xyz="0.315 0 0"', 'xyz="0.315 nan 0"')),
        "no_limit": _edit(t, j5, j5[: j5.index("<limit")] + j5[j5.index("/>", j5.index("<limit")) + 2:]),
        "bad_number": _edit(t, j3, j3.replace('xyz="0.315 0 0"', 'xyz="0.315,0,0"')),
    }[case]
    code_, out, err = run_cli([str(write(tmp_path, f"{case}.urdf", text)), "--n", "10"])
    assert code_ == code
    if code == 2:
        assert message in err and err.count("\n") == 1 and "Traceback" not in err
    else:
        assert message in out


def test_input_errors_exit_2(kr6_urdf, tmp_path):
    good = write(tmp_path, "kr6.urdf", kr6_urdf)
    for argv, message in ([[str(tmp_path / "missing.urdf")], "no such file"],
                          [[str(good), "--tip", "flange9"], "--tip 'flange9' is not a link"],
                          [[str(good), "--base", "link_3", "--tip", "link_1"], "tip 'link_1' is not below base 'link_3'"],
                          [[str(good), "--tip", "base"], "no moving joint between 'base_link' and 'base'"],
                          [[str(KR6), "--package-path", str(tmp_path / "nope")], "not a folder"],
                          [[str(good), "--xacro-arg", "a:=1"], "plain URDF"]):
        code, _, err = run_cli(argv)
        assert code == 2 and message in err and err.count("\n") == 1, (argv, err)


def test_cli_argument_errors_exit_2_before_any_work(capsys):
    assert f"--n must be in [1, {vf.MAX_N}]" in parse_error([str(KR6), "--n", "0"], capsys)
    assert "--seed must be ≥ 0" in parse_error([str(KR6), "--seed", "-1"], capsys)
    assert "name:=value" in parse_error([str(KR6), "--xacro-arg", "novalue"], capsys)
    assert "libraries must be among" in parse_error([str(KR6), "--libraries", "foo"], capsys)
    assert "at least one library" in parse_error([str(KR6), "--libraries", ","], capsys)


def test_verify_argument_types():
    with pytest.raises(TypeError, match="n must be an int"):
        vf.verify(KR6, n=2.5)
    with pytest.raises(ValueError, match="seed must be in"):
        vf.verify(KR6, seed=-1)
    with pytest.raises(TypeError, match="tip must be a link name"):
        vf.verify(KR6, tip=3)
    with pytest.raises(TypeError, match="path_or_text"):
        vf.load(42)


# -- the CLI, the JSON and the report ---------------------------------------------------------------

def test_the_help_names_every_option_and_states_the_defaults_the_command_uses(monkeypatch):
    """`crosscheck verify --help`: each option with its metavar, and the defaults it states are those
    the parser gives and the command runs with (n, its bound, the seed, an OPW file's ±200°)."""
    monkeypatch.setenv("COLUMNS", "400")                      # one line per option: nothing wrapped
    parser = vf.add_arguments(argparse.ArgumentParser(prog="crosscheck verify"))
    text = parser.format_help()
    for usage in ("PATH", "--tip TIP", "--base BASE", "--n N", "--seed SEED", "--out OUT", "--json",
                  "--xacro-arg NAME:=VALUE", "--package-path DIR", "--allow-env NAME", "--limits FILE",
                  "--libraries LIBRARIES"):
        assert f" {usage}" in text, usage
    assert f"random configurations (default {vf.DEFAULT_N}, at most {vf.MAX_N})" in text
    assert f"seed (default {DEFAULT_SEED})" in text
    assert f"default ±{math.degrees(vf.chain.OPW_DEFAULT_LIMIT_RAD):g}° each" in text
    args = parser.parse_args(["robot.urdf"])
    assert vars(args) == {"path": "robot.urdf", "tip": None, "base": None, "n": vf.DEFAULT_N, "seed": DEFAULT_SEED,
                          "out": None, "json": False, "xacro_args": [], "package_paths": [], "allow_env": [],
                          "limits": None, "libraries": None}
    repeated = parser.parse_args(["r.xacro", "--xacro-arg", "a:=1", "--xacro-arg", "b:=2", "--package-path", "p",
                                  "--package-path", "q", "--allow-env", "HOME", "--allow-env", "USER",
                                  "--libraries", "pinocchio, rtb", "--limits", "l.yaml", "--out", "o"])
    assert (repeated.xacro_args, repeated.package_paths, repeated.allow_env) == (
        ["a:=1", "b:=2"], [Path("p"), Path("q")], ["HOME", "USER"])
    assert (repeated.libraries, repeated.limits, repeated.out) == (("pinocchio", "rtb"), Path("l.yaml"), Path("o"))


@pytest.fixture(scope="module")
def kr6_json(tmp_path_factory):
    out = tmp_path_factory.mktemp("verify")
    code, text, err = run_cli([str(KR6), "--n", "60", "--json", "--out", str(out)])
    return code, json.loads(text), out, err


@pytest.mark.slow
def test_crosscheck_cli_json_object_of_an_in_family_file(kr6_json):
    code, obj, out, err = kr6_json
    assert code == 0 and err == ""
    assert obj["in_family"] is True and obj["reasons"] == [] and obj["ok"] is True and obj["status"] == 0
    assert obj["dh"] == pytest.approx({"l1": 25.0, "l2": 315.0, "l3": 35.0, "lambda1": 400.0, "lambda4": 365.0,
                                       "lambda6": 80.0}, abs=SUM_ATOL_MM)             # the xacro's origins
    assert len(obj["joint_signs"]) == 6 and len(obj["joint_offsets"]) == 6
    assert np.array(obj["base"]).shape == (4, 4) and np.array(obj["tool"]).shape == (4, 4)
    assert np.array(obj["limits"]).shape == (6, 2)
    assert [c["name"] for c in obj["checks"]] == ["pose", "crosscheck", "proofs", "loci", "ik"]
    assert all(c["ok"] and c["compared"] > 0 for c in obj["checks"])
    report = Path(obj["report"])
    assert report == out / "verify.md" and report.is_file()
    text = report.read_text(encoding="utf-8")
    assert "**Verdict: in the paper's family; every check agrees** (exit status 0)" in text
    assert (out / "figures" / "sign_map.png").is_file() and (out / "figures" / "near_singular.png").is_file()
    assert json.loads((out / "verify.json").read_text(encoding="utf-8"))["checks"] == obj["checks"]


@pytest.mark.slow
def test_crosscheck_same_seed_same_report(kr6_json, tmp_path):
    _, obj, out, _ = kr6_json
    code, text, _ = run_cli([str(KR6), "--n", "60", "--json", "--out", str(tmp_path)])
    again = json.loads(text)
    assert code == 0 and {k: v for k, v in again.items() if k != "report"} == {
        k: v for k, v in obj.items() if k != "report"}
    assert (tmp_path / "verify.md").read_text(encoding="utf-8") == (out / "verify.md").read_text(encoding="utf-8")


def test_a_wrong_model_is_caught_by_the_pose_check():
    source = vf.load(KR6)
    info, fit = vf.classify_source(source)
    for delta in (vf.POSE_TARGET_MM, -vf.POSE_TARGET_MM):     # 1 nm on l2: above the bound, below any print
        wrong = dataclasses.replace(fit, robot=dataclasses.replace(fit.robot, l2=fit.robot.l2 + delta))
        check = vf.checks.pose_check(source, info, wrong, 50, np.random.default_rng(SEED), ("pinocchio",))
        assert not check.ok and "tip pose off by" in str(check.failures[0])


def test_a_wrong_model_exits_1_naming_the_check(monkeypatch, tmp_path):
    real = rb.classify

    def off_by_a_micron(*args, **kwargs):
        fit = real(*args, **kwargs)
        return dataclasses.replace(fit, robot=dataclasses.replace(fit.robot, lambda4=fit.robot.lambda4 + rb.GEOMETRY_ATOL))

    monkeypatch.setattr(vf.classify.rb, "classify", off_by_a_micron)
    agrees = vf.checks.Verdict.AGREES
    monkeypatch.setattr(vf.run, "crosscheck_check", lambda *a: vf.Check("crosscheck", agrees, 1, "skipped"))
    monkeypatch.setattr(vf.run, "proofs_check", lambda robot: vf.Check("proofs", agrees, 1, "skipped"))
    monkeypatch.setattr(vf.run, "ik_check", lambda robot: vf.Check("ik", agrees, 1, "skipped"))
    code, out, err = run_cli([str(KR6), "--n", "20", "--out", str(tmp_path), "--libraries", "pinocchio"])
    assert code == 1 and "FAILED pose: pinocchio urdf: tip pose off by" in err
    assert "**Verdict: in the paper's family; a check DISAGREES" in (tmp_path / "verify.md").read_text(encoding="utf-8")


def test_a_report_is_written_again_over_an_earlier_one_with_its_json_indented_and_its_symbols_as_written(
        monkeypatch, tmp_path):
    """verify.json is the result's to_json(), indent 1, non-ASCII kept (θ', λ); a second run into the same
    folder replaces the report and its figures and leaves no temporary behind."""
    agrees = vf.checks.Verdict.AGREES
    monkeypatch.setattr(vf.run, "crosscheck_check", lambda *a: vf.Check("crosscheck", agrees, 1, "skipped"))
    monkeypatch.setattr(vf.run, "proofs_check", lambda robot: vf.Check("proofs", agrees, 1, "skipped"))
    monkeypatch.setattr(vf.run, "ik_check", lambda robot: vf.Check("ik", agrees, 1, "skipped"))
    for _ in range(2):
        code, _, err = run_cli([str(KR6), "--n", "20", "--out", str(tmp_path), "--libraries", "pinocchio"])
        assert code == 0, err
        text = (tmp_path / "verify.json").read_text(encoding="utf-8")
        obj = json.loads(text)
        assert text == json.dumps(obj, indent=1, ensure_ascii=False) + "\n" and "θ" in text
        assert sorted(p.name for p in tmp_path.iterdir()) == ["figures", "verify.json", "verify.md"]
        figures = sorted(p.name for p in (tmp_path / "figures").iterdir())
        assert figures and all(f.endswith(".png") for f in figures)
        assert all(f"figures/{f}" in (tmp_path / "verify.md").read_text(encoding="utf-8") for f in figures)


def test_the_report_draws_the_sign_map_and_the_near_singular_sets_its_crosscheck_measured(monkeypatch, tmp_path):
    from crosscheck.render import verify as rv
    agrees = vf.checks.Verdict.AGREES
    monkeypatch.setattr(vf.run, "proofs_check", lambda robot: vf.Check("proofs", agrees, 1, "skipped"))
    monkeypatch.setattr(vf.run, "ik_check", lambda robot: vf.Check("ik", agrees, 1, "skipped"))
    result = vf.verify(KR6, n=20, libraries=["pinocchio"])
    sign = "sign of det ⁶J₆ over (θ'2, θ'3), the loci and the θ' limits"
    near = "near-singular sets: |det|, σmin and the largest entry error against ε"
    (tmp_path / "a").mkdir()
    assert rv.draw_figures(result, tmp_path / "a") == {sign: "sign_map.png", near: "near_singular.png"}
    png = b"\x89PNG\r\n\x1a\n"
    assert all((tmp_path / "a" / f).read_bytes()[:8] == png for f in ("sign_map.png", "near_singular.png"))
    unmeasured = dataclasses.replace(result, checks=tuple(dataclasses.replace(c, data=None) if c.name == "crosscheck"
                                                          else c for c in result.checks))
    (tmp_path / "b").mkdir()
    assert rv.draw_figures(unmeasured, tmp_path / "b") == {sign: "sign_map.png"}


def test_the_json_object_holds_what_was_read_the_model_and_every_check_as_it_was_judged(monkeypatch):
    """to_json(): every key with the value the result holds; a check that failed, one not judged, and
    figures JSON cannot hold as they are (NaN, ±inf → null; numpy scalars and arrays → numbers, lists)."""
    from crosscheck.failures import Failure
    v = vf.checks.Verdict
    odd = {"nan": math.nan, "inf": -np.inf, "array": np.arange(3), "flag": np.bool_(True), 3: np.int64(4),
           "pair": (np.float64(0.5), 1)}
    failed = vf.Check("crosscheck", v.DISAGREES, 2, "a library disagrees", odd,
                      (Failure("tip pose off", "pinocchio urdf", 0.25, 1e-6, "at sample 3"),))
    monkeypatch.setattr(vf.run, "crosscheck_check", lambda *a: failed)
    monkeypatch.setattr(vf.run, "proofs_check", lambda robot: vf.checks.not_judged("proofs", "left out here"))
    monkeypatch.setattr(vf.run, "ik_check", lambda robot: vf.Check("ik", v.AGREES, 1, "skipped"))
    result = vf.verify(KR6, n=20, libraries=["pinocchio"])
    obj = result.to_json()
    assert json.loads(json.dumps(obj, allow_nan=False)) == obj                       # valid JSON as it is
    source = result.source
    assert obj["name"] == "kuka_kr6r700sixx" and obj["source"] == {
        "kind": "xacro", "path": source.path, "packages": source.packages, "notes": list(source.notes)}
    assert (obj["base_link"], obj["tip_link"]) == ("base_link", "tool0")
    assert obj["joint_names"] == [f"joint_a{i}" for i in range(1, 7)]
    assert obj["in_family"] is True and obj["reasons"] == []
    chain = dataclasses.replace(result.chain, rounding_rad=3e-6, rounding_max_rad=2e-6)
    rounded = dataclasses.replace(result, chain=chain)
    assert rounded.to_json()["family_rounding_rad"] == {"sum": 3e-6, "max": 2e-6}
    assert obj["findings"] == [{"condition": f.condition.value, "ok": f.ok, "measured": f.measured, "unit": f.unit,
                                "message": f.message} for f in result.fit.findings] and len(obj["findings"]) > 5
    r = result.robot
    assert obj["dh"] == {"l1": r.l1, "l2": r.l2, "l3": r.l3, "lambda1": r.lambda1, "lambda4": r.lambda4,
                         "lambda6": r.lambda6} and obj["dh"]["l2"] == pytest.approx(315.0)
    assert obj["joint_signs"] == list(r.joint_signs) and obj["joint_offsets"] == list(r.joint_offsets)
    assert obj["base"] == np.asarray(r.base).tolist() and obj["tool"] == np.asarray(r.tool).tolist()
    assert obj["limits"] == np.asarray(r.limits).tolist() and np.shape(obj["limits"]) == (6, 2)
    checks = {c["name"]: c for c in obj["checks"]}
    assert list(checks) == ["pose", "crosscheck", "proofs", "loci", "ik"]
    assert checks["crosscheck"] == {
        "name": "crosscheck", "verdict": "FAILED", "judged": True, "reason": None, "ok": False, "compared": 2,
        "summary": "a library disagrees",
        "figures": {"nan": None, "inf": None, "array": [0, 1, 2], "flag": True, "3": 4, "pair": [0.5, 1]},
        "failures": [{"what": "tip pose off", "where": "pinocchio urdf", "measured": 0.25, "bound": 1e-6,
                      "detail": "at sample 3"}]}
    assert checks["proofs"] == {"name": "proofs", "verdict": "not judged", "judged": False, "reason": "left out here",
                                "ok": False, "compared": 0, "summary": "left out here", "figures": {}, "failures": []}
    assert checks["ik"]["verdict"] == "agrees" and checks["ik"]["ok"] is True and checks["ik"]["reason"] is None
    assert (obj["n"], obj["seed"], obj["status"], obj["ok"]) == (20, DEFAULT_SEED, 1, False)
    assert all(type(x) is bool for x in (obj["ok"], obj["in_family"], checks["crosscheck"]["figures"]["flag"]))


def test_the_loci_table_shows_an_unreachable_locus_without_a_witness():
    """Under its header, one row per locus; a locus without a witness has neither "witness" nor
    "sigma_ratio" in its figures (as loci_check leaves it) and empty cells for both."""
    from crosscheck.render import verify as rv
    figures = {"wrist": {"reachable": True, "witness": [0.0, 0.0, 0.0, 0.0, 0.0, math.pi / 2],
                         "sigma_ratio": {"pinocchio": 1.25e-17, "rtb": 3e-16}, "nearest_random_sample": 0.01234},
               "elbow": {"reachable": False, "nearest_random_sample": 0.5},
               "shoulder": {"reachable": True, "witness": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
                            "sigma_ratio": {"pinocchio": 2e-16}, "nearest_random_sample": 1.0}}
    table = rv._loci_details(vf.Check("loci", vf.checks.Verdict.AGREES, 3, "reachable: wrist, shoulder", figures))
    assert table.splitlines()[:2] == [
        "| locus | reachable | witness θ' [deg] | σmin/σmax of each library's ⁶J₆ there | nearest random sample "
        "(distance, `singular_distances`) |", "|---|---|---|---|---|"]
    assert table.endswith(" |\n") and table.splitlines()[2:] == [
        "| wrist | yes | 0.00, 0.00, 0.00, 0.00, 0.00, 90.00 | pinocchio: 1.2e-17, rtb: 3.0e-16 | 0.0123 |",
        "| elbow | no |  |  | 0.5 |",
        "| shoulder | yes | 5.73, 11.46, 17.19, 22.92, 28.65, 34.38 | pinocchio: 2.0e-16 | 1 |"]


def test_an_out_of_family_verdict_compared_nothing_and_is_not_ok():
    result = vf.verify(RTB / "unimation_puma560_description/urdf/puma560_robot.urdf.xacro")
    assert not result.ok and result.checks == () and result.failures == ()
    obj = result.to_json()
    assert obj["in_family"] is False and obj["dh"] is None and obj["status"] == 3
    assert obj["reasons"] == list(result.reasons) and json.dumps(obj)


# -- a description is read by its suffix; the report folder is checked before any check -----------------

def test_the_kind_comes_from_the_suffix_and_text_is_a_urdf_unless_told(kr6_urdf, tmp_path):
    xacro_text = ('<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="n" value="b"/>'
                  '<link name="${n}"/></robot>')
    assert vf.load(write(tmp_path, "x.urdf.xacro", xacro_text)).kind is vf.SourceKind.XACRO
    assert vf.load(xacro_text).kind is vf.SourceKind.URDF and "${n}" in vf.load(xacro_text).urdf
    expanded = vf.load(xacro_text, kind="xacro")
    assert expanded.kind is vf.SourceKind.XACRO and '<link name="b"/>' in expanded.urdf
    assert vf.load(KR6_OPW, kind="opw").kind is vf.SourceKind.OPW
    with pytest.raises(ValueError, match="kind must be one of urdf, xacro, opw"):
        vf.load(xacro_text, kind="python")
    with pytest.raises(vf.VerifyInputError, match=r"the suffix '.xml' is not one verify reads"):
        vf.load(write(tmp_path, "robot.xml", kr6_urdf))
    plain = write(tmp_path, "plain.urdf", kr6_urdf.replace('<robot name="', '<robot name="${1+1}', 1))
    assert vf.load(plain).name.startswith("${1+1}")                       # a .urdf is never expanded


def _earlier_report(folder: Path) -> Path:
    folder.mkdir()
    (folder / "verify.md").write_text("report\n", encoding="utf-8")
    (folder / "verify.json").write_text(json.dumps({k: None for k in vf.output.REPORT_KEYS}), encoding="utf-8")
    (folder / "figures").mkdir()
    (folder / "figures" / "sign_map.png").write_bytes(b"png")
    return folder


def test_the_report_folder_is_new_empty_or_an_earlier_report(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert vf.prepare_report_dir(None, "kr6r700sixx") == Path("verify-kr6r700sixx") and Path("verify-kr6r700sixx").is_dir()
    (tmp_path / "empty").mkdir()
    assert vf.prepare_report_dir(tmp_path / "empty", "r") == tmp_path / "empty"
    assert vf.prepare_report_dir(_earlier_report(tmp_path / "old"), "r") == tmp_path / "old"
    refused = {"foreign": "holds 'notes.txt'", "linked": "'verify.md' is a symbolic link",
               "figure_link": "figures/'sign_map.png' is not a figure", "not_ours": "is not a verify report"}
    for name, reason in refused.items():
        folder = _earlier_report(tmp_path / name)
        if name == "foreign":
            (folder / "notes.txt").write_text("mine", encoding="utf-8")
        elif name == "linked":
            (folder / "verify.md").unlink()
            (folder / "verify.md").symlink_to(tmp_path / "target.txt")
        elif name == "figure_link":
            (folder / "figures" / "sign_map.png").unlink()
            (folder / "figures" / "sign_map.png").symlink_to(tmp_path / "target.txt")
        else:
            (folder / "verify.json").write_text('{"name": "x"}', encoding="utf-8")
        with pytest.raises(vf.output.ReportDirError, match=reason):
            vf.prepare_report_dir(folder, "r")
    (tmp_path / "a_file").write_text("mine", encoding="utf-8")
    (tmp_path / "link").symlink_to(tmp_path / "empty")
    for out, reason in ((tmp_path / "a_file", "an existing file"), (tmp_path / "a_file" / "below", "cannot be created"),
                        (tmp_path / "link", "a symbolic link")):
        with pytest.raises(vf.output.ReportDirError, match=reason):
            vf.prepare_report_dir(out, "r")
    assert (tmp_path / "a_file").read_text(encoding="utf-8") == "mine"


def _planted(folder: Path, what: str) -> None:
    """Change an earlier report in `folder` as `what` says (test_a_folder_that_is_not_an_earlier_report_...)."""
    figures, report = folder / "figures", folder / "verify.json"
    if what == "figures_a_file":
        (figures / "sign_map.png").unlink()
        figures.rmdir()
        figures.write_text("x", encoding="utf-8")
    elif what == "not_a_png":
        (figures / "notes.txt").write_text("x", encoding="utf-8")
    elif what == "a_folder_in_figures":
        (figures / "more.png").mkdir()
    elif what == "md_a_folder":
        (folder / "verify.md").unlink()
        (folder / "verify.md").mkdir()
    elif what == "no_json":
        report.unlink()
    elif what == "json_too_large":
        with report.open("ab") as f:
            f.truncate(vf.output.MAX_REPORT_JSON_BYTES + 1)
    elif what == "not_json":
        report.write_text("{", encoding="utf-8")
    elif what == "json_a_list":
        report.write_text(json.dumps(sorted(vf.output.REPORT_KEYS)), encoding="utf-8")
    elif what == "temp_folder":
        (folder / (vf.output.TEMP_PREFIX + "x")).mkdir()
    elif what == "temp_link":
        (folder / (vf.output.TEMP_PREFIX + "x")).symlink_to(folder / "verify.md")


@pytest.mark.parametrize("what, reason", [
    ("figures_a_file", "its 'figures' is not a folder"),
    ("not_a_png", "its figures/'notes.txt' is not a figure of a verify report"),
    ("a_folder_in_figures", "its figures/'more.png' is not a figure of a verify report"),
    ("md_a_folder", "its 'verify.md' is not a file"),
    ("no_json", "it has no verify.json"), ("json_too_large", "its verify.json is too large to be ours"),
    ("not_json", "its verify.json is not JSON"), ("json_a_list", "its verify.json is not a verify report"),
    ("temp_link", "it holds '.verify-tmp-x', which is not part of a verify report"),
])
def test_a_folder_that_is_not_an_earlier_report_is_refused_saying_what_it_holds(tmp_path, what, reason):
    folder = _earlier_report(tmp_path / "old")
    _planted(folder, what)
    with pytest.raises(vf.output.ReportDirError) as exc:
        vf.prepare_report_dir(folder, "r")
    assert str(exc.value) == (f"--out {folder}: not empty and not an earlier verify report ({reason}); give a new or "
                              "empty folder")


def test_an_earlier_report_with_a_temporary_file_left_by_an_interrupted_write_is_one(tmp_path):
    folder = _earlier_report(tmp_path / "old")
    _planted(folder, "temp_folder")
    assert vf.prepare_report_dir(folder, "r") == folder


def test_an_earlier_reports_json_is_read_up_to_its_size_bound(tmp_path):
    folder = _earlier_report(tmp_path / "old")
    text = json.dumps({k: None for k in vf.output.REPORT_KEYS})
    (folder / "verify.json").write_text(text + " " * (vf.output.MAX_REPORT_JSON_BYTES - len(text)), encoding="utf-8")
    assert (folder / "verify.json").stat().st_size == vf.output.MAX_REPORT_JSON_BYTES
    assert vf.prepare_report_dir(folder, "r") == folder


@pytest.mark.parametrize("temporary_first", [True, False])
def test_a_temporary_entry_hides_nothing_else_a_folder_holds_whatever_order_it_is_listed_in(
        tmp_path, monkeypatch, temporary_first):
    folder = _earlier_report(tmp_path / "old")
    _planted(folder, "temp_folder")
    (folder / "notes.txt").write_text("mine", encoding="utf-8")
    real = Path.iterdir
    monkeypatch.setattr(Path, "iterdir", lambda self: iter(sorted(
        real(self), key=lambda p: p.name.startswith(vf.output.TEMP_PREFIX) != temporary_first)))
    with pytest.raises(vf.output.ReportDirError, match="it holds 'notes.txt', which is not part of a verify report"):
        vf.prepare_report_dir(folder, "r")


def test_a_new_report_folder_is_made_with_its_parents_and_the_default_one_is_named_as_such(tmp_path, monkeypatch):
    assert vf.prepare_report_dir(tmp_path / "new" / "deeper", "r") == tmp_path / "new" / "deeper"
    assert (tmp_path / "new" / "deeper").is_dir()
    monkeypatch.chdir(tmp_path)
    Path("verify-r").write_text("mine", encoding="utf-8")
    with pytest.raises(vf.output.ReportDirError, match="^report folder verify-r: an existing file"):
        vf.prepare_report_dir(None, "r")


def test_a_folder_below_a_file_is_refused_with_the_systems_reason(tmp_path):
    (tmp_path / "a_file").write_text("mine", encoding="utf-8")
    out = tmp_path / "a_file" / "below"
    with pytest.raises(vf.output.ReportDirError) as exc:
        vf.prepare_report_dir(out, "r")
    assert str(exc.value) == f"--out {out}: cannot be created ({os.strerror(errno.ENOTDIR)})"


@pytest.mark.parametrize("error, shown", [
    (PermissionError(errno.EACCES, os.strerror(errno.EACCES), "x"), os.strerror(errno.EACCES)),  # not its repr
    (OSError("device gone"), "device gone"),                             # an error without a reason: its text
])
def test_a_folder_that_cannot_be_read_or_written_is_refused_with_the_reason(tmp_path, monkeypatch, error, shown):
    """The permission bits do not bind root, so the folder's refusal is made by the two calls that meet
    it: listing an existing folder, and making the probe file in it (never elsewhere: a probe in the
    system's temporary folder would say nothing about the report's)."""
    from crosscheck.verify import output
    old = _earlier_report(tmp_path / "old")
    real_iterdir, real_mkstemp = Path.iterdir, output.tempfile.mkstemp

    def unreadable(self):
        if self == old:
            raise error
        return real_iterdir(self)

    with monkeypatch.context() as m:
        m.setattr(Path, "iterdir", unreadable)
        with pytest.raises(vf.output.ReportDirError) as exc:
            vf.prepare_report_dir(old, "r")
    assert str(exc.value) == f"--out {old}: cannot be read ({shown})"

    def unwritable(*args, dir=None, **kw):
        if dir is not None and Path(dir).is_relative_to(tmp_path):
            raise error
        return real_mkstemp(*args, dir=dir, **kw)

    monkeypatch.setattr(output.tempfile, "mkstemp", unwritable)
    (tmp_path / "empty").mkdir()
    for out in (old, tmp_path / "empty", tmp_path / "new"):
        with pytest.raises(vf.output.ReportDirError) as exc:
            vf.prepare_report_dir(out, "r")
        assert str(exc.value) == f"--out {out}: cannot be written ({shown})"


def test_a_probe_left_by_an_interrupted_run_does_not_make_the_folder_foreign(tmp_path, monkeypatch):
    """The write probe is made in the report folder under TEMP_PREFIX: if the run is stopped before it
    is removed, the folder is still recognised as an earlier report."""
    import tempfile
    folder = _earlier_report(tmp_path / "old")
    (tmp_path / "system").mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "system"))    # the system's temporary folder, here
    left = []

    def interrupted(path, *args, **kw):
        left.append(Path(path))
        raise KeyboardInterrupt

    with monkeypatch.context() as m:
        m.setattr(os, "unlink", interrupted)
        with pytest.raises(KeyboardInterrupt):
            vf.prepare_report_dir(folder, "r")
    (probe,) = left
    assert probe.parent == folder and probe.name.startswith(vf.output.TEMP_PREFIX) and probe.is_file()
    assert vf.prepare_report_dir(folder, "r") == folder and probe.is_file()


def test_a_report_file_is_written_beside_its_place_and_renamed_there_and_a_failed_write_leaves_nothing(
        tmp_path, monkeypatch):
    """The temporary file is in the report folder, named TEMP_PREFIX…, and renamed over the report (atomic
    on one file system); if that fails, it is removed and the error raised."""
    import os
    renamed = []
    real = os.replace
    monkeypatch.setattr(os, "replace", lambda src, dst: renamed.append((Path(src), Path(dst))) or real(src, dst))
    vf.output._write(tmp_path, "verify.md", "θ' = 0\n")
    ((src, dst),) = renamed
    assert src.parent == tmp_path and src.name.startswith(vf.output.TEMP_PREFIX) and dst == tmp_path / "verify.md"
    assert (tmp_path / "verify.md").read_bytes() == "θ' = 0\n".encode("utf-8")

    def refused(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", refused)
    with pytest.raises(OSError, match="No space left"):
        vf.output._write(tmp_path, "verify.json", "{}")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["verify.md"]


@pytest.mark.parametrize("umask, mode", [(0o027, 0o640), (0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_a_report_file_gets_the_mode_the_umask_gives_a_new_file(tmp_path, umask, mode):
    import os
    previous = os.umask(umask)
    try:
        assert vf.output._file_mode() == mode
        vf.output._write(tmp_path, "verify.md", "x")
        assert (tmp_path / "verify.md").stat().st_mode & 0o777 == mode
        assert os.umask(umask) == umask                                  # the umask itself is left as it was
    finally:
        os.umask(previous)


def test_a_failed_write_whose_temporary_is_already_gone_raises_the_writes_own_error(tmp_path, monkeypatch):
    import os

    def removed_then_refused(src, dst):
        os.unlink(src)
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", removed_then_refused)
    with pytest.raises(OSError, match="No space left"):
        vf.output._write(tmp_path, "verify.md", "x")
    assert list(tmp_path.iterdir()) == []


def test_a_report_is_written_and_recognised_as_utf8_whatever_the_locale(tmp_path, ascii_locale):
    vf.output._write(tmp_path, "verify.md", "θ' = 0, λ4\n")
    assert (tmp_path / "verify.md").read_bytes() == "θ' = 0, λ4\n".encode("utf-8")
    folder = _earlier_report(tmp_path / "old")
    (folder / "verify.json").write_text(json.dumps({k: "θ'" for k in vf.output.REPORT_KEYS}, ensure_ascii=False),
                                        encoding="utf-8")
    assert vf.prepare_report_dir(folder, "r") == folder


def test_a_report_file_is_renamed_over_a_planted_link_never_written_through_it(tmp_path):
    target = tmp_path / "target.txt"
    target.write_text("precious", encoding="utf-8")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "verify.md").symlink_to(target)
    vf.output._write(tmp_path / "out", "verify.md", "the report")
    assert target.read_text(encoding="utf-8") == "precious"
    assert not (tmp_path / "out" / "verify.md").is_symlink()
    assert (tmp_path / "out" / "verify.md").read_text(encoding="utf-8") == "the report"
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["verify.md"]            # no temporary file left


def _kr6_result(tmp_path: Path, kr6_urdf: str) -> vf.VerifyResult:
    """A VerifyResult of the KR 6 R700 sixx with one check that agrees (nothing run)."""
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    return vf.VerifyResult(src, info, fit, (vf.Check("pose", vf.Verdict.AGREES, 1, "agrees"),), 1, SEED)


PNG = b"\x89PNG\r\n\x1a\n"


def _drawn_by(monkeypatch, draw):
    """verify.md's figures drawn by `draw(result, folder)` instead of matplotlib; the folders it was given."""
    from crosscheck.render import verify as rv
    folders = []

    def drawer(result, folder):
        folders.append(folder)
        return draw(result, folder)

    monkeypatch.setattr(rv, "draw_figures", drawer)
    return folders


def _one_figure(result, folder):
    (folder / "sign_map.png").write_bytes(PNG)
    return {"sign map": "sign_map.png"}


def test_a_report_goes_to_the_default_folder_of_the_robots_name(tmp_path, kr6_urdf, monkeypatch):
    result = _kr6_result(tmp_path, kr6_urdf)
    _drawn_by(monkeypatch, _one_figure)
    monkeypatch.chdir(tmp_path)
    assert vf.default_out_dir(result) == Path("verify-kuka_kr6r700sixx")
    assert vf.write_report(result) == Path("verify-kuka_kr6r700sixx") / "verify.md"
    assert sorted(p.name for p in Path("verify-kuka_kr6r700sixx").iterdir()) == ["figures", "verify.json", "verify.md"]
    assert json.loads(Path("verify-kuka_kr6r700sixx", "verify.json").read_text(encoding="utf-8"))["name"] == \
        "kuka_kr6r700sixx"


def test_the_figures_are_drawn_in_a_temporary_folder_of_the_report_and_moved_there(tmp_path, kr6_urdf, monkeypatch):
    """An interrupted run leaves the folder TEMP_PREFIX… in the report folder, which a later run may
    write over; the figures reach figures/ by a rename on one file system."""
    result = _kr6_result(tmp_path, kr6_urdf)
    folders = _drawn_by(monkeypatch, _one_figure)
    out = tmp_path / "out"
    assert vf.write_report(result, out) == out / "verify.md"
    (drawn,) = folders
    assert drawn.parent == out and drawn.name.startswith(vf.output.TEMP_PREFIX) and not drawn.exists()
    assert (out / "figures" / "sign_map.png").read_bytes() == PNG
    assert "](figures/sign_map.png)" in (out / "verify.md").read_text(encoding="utf-8")


@pytest.mark.parametrize("planted", ["a link to a folder", "a file"])
def test_a_figures_entry_planted_while_drawing_is_refused_never_written_through(tmp_path, kr6_urdf, monkeypatch,
                                                                                 planted):
    result = _kr6_result(tmp_path, kr6_urdf)
    out, elsewhere = tmp_path / "out", tmp_path / "elsewhere"
    elsewhere.mkdir()

    def plant(result, folder):
        if planted == "a file":
            (out / "figures").write_text("mine", encoding="utf-8")
        else:
            (out / "figures").symlink_to(elsewhere, target_is_directory=True)
        return _one_figure(result, folder)

    _drawn_by(monkeypatch, plant)
    with pytest.raises(vf.output.ReportDirError) as exc:
        vf.write_report(result, out)
    assert str(exc.value) == f"{out / 'figures'}: not a folder of figures"
    assert list(elsewhere.iterdir()) == [] and [p.name for p in out.iterdir()] == ["figures"]


def test_a_temporary_folder_of_figures_removed_meanwhile_does_not_fail_the_report(tmp_path, kr6_urdf, monkeypatch):
    import shutil
    result = _kr6_result(tmp_path, kr6_urdf)

    def removed(result, folder):
        shutil.rmtree(folder)
        return {}

    _drawn_by(monkeypatch, removed)
    assert vf.write_report(result, tmp_path / "out") == tmp_path / "out" / "verify.md"
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["verify.json", "verify.md"]


@pytest.mark.parametrize("name, expected", [("kr6r700sixx", "kr6r700sixx"), ("../../etc/passwd", "etc_passwd"),
                                            ("..", "robot"), ("", "robot"), ("a b/c.d", "a_b_c_d"),
                                            ("x" * 300, "x" * 64), ("x" * 63 + "_y", "x" * 63),
                                            ("_a-", "a"), ("ABB IRB 2400", "ABB_IRB_2400"), ("X-arm-X", "X-arm-X"),
                                            ("../" + "x" * 100, "x" * 64)])
def test_the_default_folder_is_a_short_slug_of_the_robot_name(name, expected):
    assert vf.output.slug(name) == expected
    assert vf.default_out_dir(name) == Path(f"verify-{expected}")


def test_the_report_folder_is_ready_before_any_check_runs(monkeypatch, tmp_path):
    import sys
    seen = []

    def checks(*args):
        seen.append((tmp_path / "new").is_dir())
        raise vf.VerifyInputError("stopped before the checks")

    monkeypatch.setattr(sys.modules["crosscheck.verify.command"], "run_checks", checks)
    code, _, err = run_cli([str(KR6), "--out", str(tmp_path / "new")])
    assert code == 2 and "stopped before the checks" in err and seen == [True]
    (tmp_path / "file").write_text("mine", encoding="utf-8")
    code, _, err = run_cli([str(KR6), "--out", str(tmp_path / "file")])
    assert code == 2 and "an existing file" in err and seen == [True]             # refused: no check was reached


def test_allow_env_names_the_variables_a_xacro_may_read(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("VERIFY_TEST_LINK", "tool0")
    top = write(tmp_path, "env.xacro", '<robot name="$(env VERIFY_TEST_LINK)" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                '<link name="a"/></robot>')
    code, _, err = run_cli([str(top)])
    assert code == 2 and "--allow-env" in err
    assert vf.load(top, allow_env=["VERIFY_TEST_LINK"]).name == "tool0"
    assert "--allow-env takes an environment variable name" in parse_error([str(top), "--allow-env", "A=B"], capsys)


# -- what a file may write: continuous joints, a default axis, a base below the root, rounded angles ------

def _classified(tmp_path, name: str, text: str, **kw):
    return vf.classify_source(vf.load(write(tmp_path, name, text)), **kw)


def test_a_continuous_joint_is_read_with_its_limits_or_over_one_full_turn(kr6_urdf, tmp_path):
    t = kr6_urdf
    j6 = _joint(t, "joint_a6")
    with_limits = _edit(t, j6, j6.replace('type="revolute"', 'type="continuous"'))
    info, fit = _classified(tmp_path, "limits.urdf", with_limits)
    ref_info, ref_fit = _classified(tmp_path, "kr6.urdf", t)
    assert fit.in_family and fit.robot == dataclasses.replace(ref_fit.robot, source=fit.robot.source)
    assert np.array_equal(info.upper, ref_info.upper) and "continuous and its <limit> gives lower and upper" in info.notes[0]
    bare = j6.replace('type="revolute"', 'type="continuous"')
    bare = bare[: bare.index("<limit")] + bare[bare.index("/>", bare.index("<limit")) + 2:]
    info, fit = _classified(tmp_path, "bare.urdf", _edit(t, j6, bare))
    assert fit.in_family and (info.lower[5], info.upper[5]) == (-math.pi, math.pi)
    assert "continuous without lower and upper: read over one full turn" in info.notes[0]


def test_a_joint_without_an_axis_verifies_like_the_same_joint_with_axis_x(kr6_urdf, tmp_path):
    """The URDF default axis is (1, 0, 0): leaving it out must give exactly what writing it gives."""
    j4 = _joint(kr6_urdf, "joint_a4")
    assert '<axis xyz="-1 0 0"/>' in j4
    written = _edit(kr6_urdf, j4, j4.replace('<axis xyz="-1 0 0"/>', '<axis xyz="1 0 0"/>'))
    omitted = _edit(kr6_urdf, j4, j4.replace('<axis xyz="-1 0 0"/>', ""))
    (wi, wf), (oi, of) = _classified(tmp_path, "w.urdf", written), _classified(tmp_path, "o.urdf", omitted)
    assert wf.in_family and of.in_family
    assert dataclasses.replace(of.robot, source="") == dataclasses.replace(wf.robot, source="")
    assert wf.findings == of.findings and np.array_equal(wi.upper, oi.upper)
    src = vf.load(write(tmp_path, "o.urdf", omitted))
    pose = vf.checks.pose_check(src, oi, of, 100, np.random.default_rng(SEED), ("pinocchio",))
    assert pose.ok, pose.failures


def test_a_base_link_below_the_root_at_a_fixed_offset(kr6_urdf, tmp_path):
    """A cell frame above the robot: with --base base_link the robot is the same as without the cell;
    from the root, the fixed offset is the model's base; the pose check agrees either way."""
    cell = ('<link name="cell"/><joint name="cell_to_base" type="fixed"><parent link="cell"/>'
            '<child link="base_link"/><origin xyz="0.5 -0.2 0.75" rpy="0 0 1.2"/></joint>')
    text = _edit(kr6_urdf, '<link name="base_link"', cell + '<link name="base_link"')
    _, ref = _classified(tmp_path, "kr6.urdf", kr6_urdf)
    info, below = _classified(tmp_path, "cell.urdf", text, base="base_link")
    assert below.robot == dataclasses.replace(ref.robot, source=below.robot.source)
    assert info.base == "base_link" and not np.allclose(info.root_to_base, np.eye(4))
    info_root, from_root = _classified(tmp_path, "cell.urdf", text)
    assert from_root.in_family and info_root.base == "cell"
    cell_pose = np.eye(4)
    cell_pose[:3, :3], cell_pose[:3, 3] = rb.rpy_matrix([0.0, 0.0, 1.2]), [500.0, -200.0, 750.0]
    q = np.random.default_rng(SEED).uniform(info.lower, info.upper, size=(50, 6))
    moved = np.abs(rb.vendor_flange_pose(from_root.robot, q) - cell_pose @ rb.vendor_flange_pose(ref.robot, q))
    assert moved[:, :3, 3].max() <= 2 * fk_atol_mm(from_root.robot) + fk_atol_mm(ref.robot)
    assert moved[:, :3, :3].max() <= 3 * FK_ROT_ATOL
    for i, fit in ((info, below), (info_root, from_root)):
        src = vf.load(write(tmp_path, "cell.urdf", text))
        pose = vf.checks.pose_check(src, i, fit, 100, np.random.default_rng(SEED), ("pinocchio",))
        assert pose.ok and pose.compared > 0, pose.failures


def test_right_angles_written_to_five_digits_are_in_the_family_within_the_files_rounding(tmp_path):
    """IRB-1400's URDF with π/2 written 1.5708 (3.7 µrad off): as written, the ⊥ and ∥ conditions miss
    their 1 µrad bound; within the precision the file writes them with, the chain is IRB-1400, the
    verdict says so, and the pose check allows the difference (and fails without it); written 1.56
    (10.8 mrad off, beyond its 5 mrad half-unit) it is no right angle and the chain is out."""
    exact = urdf_from_robot(ri.IRB1400)
    rounded = exact.replace("1.5707963267948966", "1.5708")
    info, fit = _classified(tmp_path, "r5.urdf", rounded)
    assert fit.in_family and info.rounding_max_rad == pytest.approx(1.5708 - math.pi / 2)
    assert info.rounding_max_rad > rb.GEOMETRY_ATOL_RAD and any("miss their bounds only by that rounding" in n
                                                                 for n in info.notes)
    dh = ("l1", "l2", "l3", "lambda1", "lambda4", "lambda6")
    assert [getattr(fit.robot, k) for k in dh] == [getattr(ri.IRB1400, k) for k in dh]
    assert fit.robot.joint_signs == (1.0,) * 6 and np.abs(fit.robot.joint_offsets).max() <= FK_ROT_ATOL
    src = vf.load(write(tmp_path, "r5.urdf", rounded))
    result = vf.VerifyResult(src, info, fit, (), 1, SEED)
    assert result.family_verdict == "in the paper's family within the file's rounding (3.7 µrad)"
    pose = vf.checks.pose_check(src, info, fit, 100, np.random.default_rng(SEED), ("pinocchio",))
    assert pose.ok, pose.failures
    without = dataclasses.replace(info, rounding_rad=0.0, rounding_max_rad=0.0)
    assert not vf.checks.pose_check(src, without, fit, 100, np.random.default_rng(SEED), ("pinocchio",)).ok
    _, rough = _classified(tmp_path, "r2.urdf", exact.replace("1.5707963267948966", "1.56"))
    assert not rough.in_family


def test_the_report_marks_a_failed_check_failed_and_a_not_judged_one_with_its_reason(kr6_urdf, tmp_path):
    from crosscheck.render import verify as rv
    from crosscheck.failures import Failure
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    checks = (vf.Check("pose", vf.Verdict.DISAGREES, 3, "off", failures=(Failure("tip pose off", "pose: lib"),)),
              vf.checks.not_judged("ik", "no LIN fits the limits"))
    result = vf.VerifyResult(src, info, fit, checks, 1, SEED)
    text = rv.markdown(result)
    assert "| pose | FAILED | 3 | off |" in text and "| ik | not judged | 0 |" in text
    assert "- FAILED: pose: lib: tip pose off" in text and "- Not judged: no LIN fits the limits" in text
    assert result.status is vf.Status.DISAGREES and "a check DISAGREES" in text
    only_skipped = vf.VerifyResult(src, info, fit, (checks[1],), 1, SEED)
    assert only_skipped.status is vf.Status.DISAGREES and not only_skipped.ok      # nothing judged: no pass
    agreed = vf.Check("pose", vf.Verdict.AGREES, 3, "agrees")
    assert vf.VerifyResult(src, info, fit, (agreed, checks[1]), 1, SEED).status is vf.Status.AGREES


def test_a_library_that_cannot_read_the_file_fails_the_pose_check_naming_it(kr6_urdf, tmp_path, monkeypatch):
    from crosscheck import libraries as lib
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    adapter = lib.get("pinocchio")

    def unreadable(*args):
        raise lib.UnreadableDescription("pinocchio", "no such frame")

    monkeypatch.setattr(type(adapter), "chain_providers", lambda self, *a: unreadable())
    pose = vf.checks.pose_check(src, info, fit, 20, np.random.default_rng(SEED), ("pinocchio",))
    assert pose.verdict is vf.Verdict.DISAGREES and pose.compared == 0
    assert [str(f) for f in pose.failures] == ["pose: pinocchio: could not read the file: no such frame"]
    both = vf.checks.pose_check(src, info, fit, 20, np.random.default_rng(SEED), ("pinocchio", "pytorch_kinematics"))
    assert both.verdict is vf.Verdict.DISAGREES and both.compared > 0 and "pinocchio" in str(both.failures[0])



def test_a_check_not_judged_neither_agrees_nor_fails():
    from crosscheck.failures import Failure
    from crosscheck.verify.checks import Verdict, judge, not_judged
    skipped = not_judged("ik", "no LIN fits the limits")
    assert (skipped.verdict, skipped.ok, skipped.judged, skipped.failures) == (Verdict.NOT_JUDGED, False, False, ())
    evidence = ("the scenarios that were designed",)
    with_evidence = not_judged("ik", "no LIN fits\n  the limits", {"zeros": 2}, data=evidence)
    assert (with_evidence.reason, with_evidence.figures, with_evidence.data) == ("no LIN fits the limits",
                                                                                 {"zeros": 2}, evidence)
    agreed = judge("pose", 3, "agrees", {}, ())
    assert (agreed.ok, agreed.judged) == (True, True)
    failed = judge("pose", 3, "FAILED", {}, (Failure("pose", "x"),))
    assert (failed.ok, failed.judged) == (False, True)


def test_the_report_shows_the_pose_witnesses_and_the_loci_evidence_each_check_measured(kr6_urdf, tmp_path):
    """verify.md's evidence tables hold what the checks measured: one row per pose witness with its
    errors and bounds, one row per locus with its witness [deg], each library's σmin/σmax there and
    the nearest random sample; the sign map is drawn for a robot of the family."""
    from crosscheck.render import verify as rv
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    rng = np.random.default_rng(SEED)
    pose = vf.checks.pose_check(src, info, fit, 20, rng, ("pinocchio", "pytorch_kinematics"))
    loci = vf.checks.loci_check(fit.robot, vf.checks.file_samples(info, 20, rng), ("pinocchio", "rtb"))
    text = rv.markdown(vf.VerifyResult(src, info, fit, (pose, loci), 20, SEED))
    lines = text.splitlines()
    head = lines.index("| witness | max \\|Δp\\| [mm] | bound [mm] | max \\|ΔR\\| | bound | Jacobian error / bound |")
    assert lines[head + 1] == "|---|---|---|---|---|---|"
    rows = lines[head + 2: head + 2 + len(pose.figures["witnesses"])]
    assert len(rows) >= 2 and lines[head + 2 + len(rows)] == ""
    for r, line in zip(pose.figures["witnesses"], rows):
        jr = f"{r['jacobian_ratio_max']:.3g}" if "jacobian_ratio_max" in r else "—"
        assert line == (f"| {r['witness']} | {r['position_max_mm']:.3g} | {r['position_bound_mm']:.3g} | "
                        f"{r['rotation_max']:.3g} | {r['rotation_bound']:.3g} | {jr} |")
    assert any("jacobian_ratio_max" in r for r in pose.figures["witnesses"])
    for locus in ("wrist", "elbow", "shoulder"):
        entry = loci.figures[locus]
        (line,) = [x for x in lines if x.startswith(f"| {locus} | ")]
        q = ", ".join(f"{math.degrees(x):.2f}" for x in entry["witness"])
        ratio = ", ".join(f"{n}: {r:.1e}" for n, r in entry["sigma_ratio"].items())
        assert line == f"| {locus} | yes | {q} | {ratio} | {entry['nearest_random_sample']:.3g} |"
    figures = rv.draw_figures(vf.VerifyResult(src, info, fit, (pose, loci), 20, SEED), tmp_path)
    assert list(figures.values()) == ["sign_map.png"] and (tmp_path / "sign_map.png").stat().st_size > 10_000


# -- the loci check: each locus witnessed rank-deficient, or why not ---------------------------------

#: A catalogue robot that reaches every locus within its limits.
KR16 = ri.robots.catalogue()["kuka_kr16_2"]


def _loci(robot, libraries, monkeypatch=None, witnesses=None, reach=None):
    """loci_check of `robot` on 30 seeded samples, its witnesses or reachability replaced if given."""
    if witnesses is not None:
        monkeypatch.setattr(vf.checks, "locus_witnesses", lambda r: witnesses)
    if reach is not None:
        monkeypatch.setattr(vf.checks.ri, "locus_reachability", lambda r: reach)
    lim = robot.limits_array
    q = np.random.default_rng(SEED).uniform(lim[:, 0], lim[:, 1], (30, 6))
    return vf.checks.loci_check(robot, q, libraries), q


def test_the_loci_check_witnesses_each_locus_by_each_library_with_a_jacobian():
    """On KR 16-2 every locus is reachable: each witness within the limits, σmin/σmax of each library's
    dimensionless ⁶J₆ there (OPW, FK only, skipped whatever its place), the nearest random sample per locus."""
    robot = KR16
    check, q = _loci(robot, ("opw", "pinocchio", "rtb"))
    witnesses = vf.checks.locus_witnesses(robot)
    nearest = np.abs(ri.singular_distances(robot, q)).min(axis=0)
    assert (check.name, check.verdict, check.compared, check.failures) == ("loci", vf.checks.Verdict.AGREES, 6, ())
    assert check.summary == ("reachable within the limits: wrist, elbow, shoulder; each witnessed rank-deficient by "
                             "2 libraries with a Jacobian (pinocchio, rtb)")
    for k, locus in enumerate(("wrist", "elbow", "shoulder")):
        entry = check.figures[locus]
        assert entry["reachable"] is True and entry["nearest_random_sample"] == float(nearest[k])
        assert entry["witness"] == witnesses[locus].tolist()
        assert list(entry["sigma_ratio"]) == ["pinocchio", "rtb"]
        for name, ratio in entry["sigma_ratio"].items():
            J = vf.checks.lib.get(name).reference_provider(robot).jacobian(witnesses[locus][None])
            sv = np.linalg.svd(ri.dimensionless_jacobian(robot, J), compute_uv=False)[0]
            assert ratio == float(sv[-1] / sv[0]) and ratio <= RANK_RTOL


def test_the_loci_check_uses_every_installed_library_when_none_is_named():
    check, _ = _loci(KR16, None)
    with_jacobian = [n for n in vf.checks.lib.available()
                     if vf.checks.lib.get(n).reference_provider(KR16).jacobian is not None]
    assert check.compared == 3 * len(with_jacobian) and check.summary.endswith(f"({', '.join(sorted(with_jacobian))})")


def test_the_loci_check_fails_a_reachable_locus_without_witness_a_witness_outside_and_a_full_rank(monkeypatch):
    robot = KR16
    real = vf.checks.locus_witnesses(robot)
    outside = real["elbow"].copy()
    outside[0] = robot.limits_array[0, 1] + 0.5                     # joint 1 beyond its upper limit
    off = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])                  # on no locus: full rank
    check, _ = _loci(robot, ("pinocchio",), monkeypatch, {"wrist": None, "elbow": outside, "shoulder": off})
    full = check.figures["shoulder"]["sigma_ratio"]["pinocchio"]
    expected = (
        Failure("reachable, but no configuration on it within the limits was found", "loci: wrist"),
        Failure(f"witness {np.round(outside, 6).tolist()} outside the limits", "loci: elbow"),
        Failure(f"pinocchio's ⁶J₆ has full rank at the witness (σmin/σmax = {full:.3g})", "loci: shoulder", full,
                RANK_RTOL),
    )
    assert full > RANK_RTOL and check.verdict is vf.checks.Verdict.DISAGREES and check.compared == 2
    assert check.failures == expected and check.summary == "; ".join(str(f) for f in expected)
    assert "witness" not in check.figures["wrist"] and check.figures["elbow"]["witness"] == outside.tolist()


def test_a_ratio_at_the_rank_bound_counts_as_rank_deficient(monkeypatch):
    """σmin/σmax ≤ RANK_RTOL is rank-deficient: a witness whose ratio is the bound itself passes."""
    check, _ = _loci(KR16, ("pinocchio",))
    at = check.figures["elbow"]["sigma_ratio"]["pinocchio"]
    monkeypatch.setattr(vf.checks, "RANK_RTOL", at)
    again, _ = _loci(KR16, ("pinocchio",))
    assert not [f for f in again.failures if f.where == "loci: elbow"]


def test_no_locus_within_the_limits_leaves_the_loci_check_not_judged(monkeypatch):
    reach = ri.locus_reachability(KR16)
    unreachable = {k: dict(v, reachable=False) for k, v in reach.items()}
    check, _ = _loci(KR16, ("pinocchio",), monkeypatch, reach=unreachable)
    assert (check.name, check.verdict, check.compared) == ("loci", vf.checks.Verdict.NOT_JUDGED, 0)
    assert check.reason == "no singular locus lies within the limits: there is no rank deficiency to witness"
    assert [check.figures[x]["reachable"] for x in ("wrist", "elbow", "shoulder")] == [False] * 3
    assert all("witness" not in check.figures[x] for x in ("wrist", "elbow", "shoulder"))


# -- what `crosscheck verify` prints ----------------------------------------------------------------

def _renamed(urdf: str, name: str) -> str:
    return re.sub(r'<robot\s+name="[^"]*"', f'<robot name="{name}"', urdf, count=1)


def test_the_text_output_names_the_file_its_joints_the_model_each_check_and_the_report(tmp_path, kr6_urdf):
    from crosscheck.verify.command import summary_lines
    path = write(tmp_path, "kr6.urdf", kr6_urdf)
    src = vf.load(path)
    info, fit = vf.classify_source(src)
    checks = (vf.Check("pose", vf.Verdict.AGREES, 3, "within its bounds"),
              vf.Check("ik", vf.Verdict.NOT_JUDGED, 0, "no LIN fits", reason="no LIN fits"))
    result = vf.VerifyResult(src, info, fit, checks, 20, SEED)
    r = fit.robot
    assert len(info.joint_names) == 6 and src.path is not None
    assert summary_lines(result, tmp_path / "rep") == [
        f"{src.name} (URDF {src.path}): joints {', '.join(info.joint_names)}",
        f"{result.family_verdict}: l1 = {r.l1:.6g}, l2 = {r.l2:.6g}, l3 = {r.l3:.6g}, lambda1 = {r.lambda1:.6g}, "
        f"lambda4 = {r.lambda4:.6g}, lambda6 = {r.lambda6:.6g} mm",
        "  pose       agrees      within its bounds",
        "  ik         not judged  no LIN fits",
        f"report: {tmp_path / 'rep'}"]


def test_the_text_output_cuts_a_long_name_and_a_long_joint_list_and_names_text_given_as_such(tmp_path, kr6_urdf):
    from crosscheck.limits import NAME_CHARS, NAMES_SHOWN
    from crosscheck.verify.command import _joints, summary_lines
    for length, shown in ((NAME_CHARS, "r" * NAME_CHARS), (NAME_CHARS + 1, "r" * (NAME_CHARS - 1) + "…")):
        src = vf.load(_renamed(kr6_urdf, "r" * length))                    # text: no path
        info, fit = vf.classify_source(src)
        first = summary_lines(vf.VerifyResult(src, info, fit, (), 20, SEED), None)[0]
        assert first == f"{shown} (URDF): joints {', '.join(info.joint_names)}", length
    names = [f"j{i}" for i in range(NAMES_SHOWN + 1)]
    assert _joints(names[:NAMES_SHOWN]) == ", ".join(names[:NAMES_SHOWN])
    assert _joints(names) == ", ".join(names[:NAMES_SHOWN]) + f", … ({NAMES_SHOWN + 1} in all)"


def test_the_text_output_of_a_robot_outside_the_family_gives_each_reason():
    from crosscheck.verify.command import summary_lines
    src = vf.load(KUKA / "kuka_kr210/urdf/kr210l150.xacro")           # a lateral offset
    info, fit = vf.classify_source(src)
    lines = summary_lines(vf.VerifyResult(src, info, fit, (), 20, SEED), None)
    assert not fit.in_family and fit.reasons
    assert lines[1:] == ["not in the paper's family:"] + [f"  - {reason}" for reason in fit.reasons]


def test_the_command_passes_each_option_to_the_step_that_reads_it_and_prints_its_json(tmp_path, monkeypatch,
                                                                                         capsys):
    """`crosscheck verify` = check_arguments → load → classify_source → the report folder (in the
    family, before any check) → run_checks → write_report; with --json, one JSON object (the result's,
    its report's path added, non-ASCII as written) on stdout, each failure as FAILED on stderr."""
    cm = importlib.import_module("crosscheck.verify.command")       # the package exports the function
    seen = {}
    failed = Failure("tip pose off", "pose: pinocchio")

    def checks(source, info, fit, n, seed, libraries):
        seen.update(source=source, info=info, n=n, seed=seed, libraries=libraries)
        check = vf.Check("pose", vf.Verdict.DISAGREES, 4, "θ' off", failures=(failed,))
        return vf.VerifyResult(source, info, fit, (check,), n, seed)

    def report(result, folder):
        seen["folder"] = folder
        return folder / "verify.md"

    monkeypatch.setattr(cm, "run_checks", checks)
    monkeypatch.setattr(cm, "write_report", report)
    opw = write(tmp_path, "opw_parameters_kr6r700sixx.yaml", KR6_OPW)
    limits = write(tmp_path, "lim.yaml", KR6_LIMITS)
    parser = vf.add_arguments(argparse.ArgumentParser(prog="crosscheck verify"))
    args = parser.parse_args([str(opw), "--n", "7", "--seed", "3", "--libraries", "pinocchio", "--limits", str(limits),
                              "--out", str(tmp_path / "rep"), "--json"])
    assert cm.command(args) == int(vf.Status.DISAGREES)
    out, err = capsys.readouterr()
    assert (seen["n"], seen["seed"], seen["libraries"]) == (7, 3, ("pinocchio",)) and seen["folder"] == tmp_path / "rep"
    assert np.allclose(np.degrees(seen["info"].upper), [170, 45, 156, 185, 120, 350])          # the limits file's
    obj = json.loads(out)
    assert out.count("\n") == 1 and "θ' off" in out                                            # ensure_ascii=False
    expected = checks(seen["source"], seen["info"], vf.classify_source(seen["source"])[1], 7, 3, None).to_json()
    assert obj == dict(expected, report=str(tmp_path / "rep" / "verify.md"))
    assert err == f"FAILED {failed}\n"


def test_the_command_reads_tip_base_xacro_arguments_packages_and_environment_names(tmp_path, kr6_urdf, monkeypatch):
    cm = importlib.import_module("crosscheck.verify.command")       # the package exports the function
    seen = {}

    def checks(source, info, fit, n, seed, libraries):
        seen.update(source=source, info=info)
        return vf.VerifyResult(source, info, fit, (vf.Check("pose", vf.Verdict.AGREES, 1, "ok"),), n, seed)

    monkeypatch.setattr(cm, "run_checks", checks)
    monkeypatch.setattr(cm, "write_report", lambda result, folder: folder / "verify.md")
    top = _packaged_kr6(tmp_path, kr6_urdf)
    monkeypatch.setenv("VERIFY_TEST_NAME", "env")
    code, out, err = run_cli([str(top), "--tip", "link_6", "--base", "base_link", "--xacro-arg", "name:=kr6",
                              "--package-path", str(tmp_path / "packages"), "--allow-env", "VERIFY_TEST_NAME",
                              "--out", str(tmp_path / "rep")])
    assert code == 0 and err == "" and out.splitlines()[-1] == f"report: {tmp_path / 'rep' / 'verify.md'}"
    assert seen["source"].name == "kr6_env" and (seen["info"].base, seen["info"].tip) == ("base_link", "link_6")


def test_the_command_names_each_reason_of_a_robot_outside_the_family_on_stderr_with_json_only(monkeypatch, capsys):
    cm = importlib.import_module("crosscheck.verify.command")       # the package exports the function
    path = str(KUKA / "kuka_kr210/urdf/kr210l150.xacro")
    reason = "lateral offset 0.976 mm between the J1–J2 plane and the wrist centre"
    monkeypatch.setattr(cm, "prepare_report_dir", lambda *a: pytest.fail("no report folder outside the family"))
    for argv, stderr in (([path, "--json"], f"not in the family: {reason}\n"), ([path], "")):
        code, out, err = run_cli(argv)
        assert (code, err) == (int(vf.Status.OUT_OF_FAMILY), stderr)
        if "--json" in argv:
            assert json.loads(out)["report"] is None and json.loads(out)["reasons"] == [reason]
        else:
            assert out.splitlines()[1:] == ["not in the paper's family:", f"  - {reason}"]


def test_run_checks_runs_each_check_in_order_with_its_arguments_each_a_named_step(tmp_path, kr6_urdf, monkeypatch):
    """pose, crosscheck, proofs, loci, ik, each with what it reads (n, a generator seeded with the seed,
    the libraries, the robot; loci the seed's own uniform samples), each a progress step named after the
    robot (cut at NAME_CHARS) with its verdict; outside the family none runs."""
    import contextlib
    from crosscheck import progress
    from crosscheck.compare import samples as smp
    from crosscheck.limits import NAME_CHARS
    calls, steps = [], []

    def fake(name):
        def run(*args):
            calls.append((name, args))
            if name == "pose":
                calls.append(("draw", args[4].random()))
            return vf.Check(name, vf.Verdict.AGREES, 1, f"{name} ok")
        return run

    for name in ("pose", "crosscheck", "proofs", "loci", "ik"):
        monkeypatch.setattr(vf.run, f"{name}_check", fake(name))

    @contextlib.contextmanager
    def step(what):
        s = type("S", (), {"verdict": None})()
        yield s
        steps.append((what, s.verdict))

    monkeypatch.setattr(progress, "step", step)
    for length, shown in ((NAME_CHARS, "r" * NAME_CHARS), (NAME_CHARS + 1, "r" * (NAME_CHARS - 1) + "…")):
        calls.clear(), steps.clear()
        src = vf.load(_renamed(kr6_urdf, "r" * length))
        info, fit = vf.classify_source(src)
        result = vf.run_checks(src, info, fit, 17, 5, ("pinocchio",))
        robot = fit.robot
        assert [c.name for c in result.checks] == ["pose", "crosscheck", "proofs", "loci", "ik"]
        assert (result.n, result.seed) == (17, 5)
        assert steps == [(f"verify {shown}: {n}", f"agrees: {n} ok") for n in ("pose", "crosscheck", "proofs", "loci", "ik")]
        (_, pose), (_, draw), (_, cross), (_, proofs), (_, loci), (_, ik) = calls
        assert pose[:4] == (src, info, fit, 17) and pose[5] == ("pinocchio",)
        assert draw == np.random.default_rng(5).random()
        assert cross == (robot, 17, 5, ("pinocchio",)) and proofs == (robot,) and ik == (robot,)
        assert loci[0] is robot and loci[2] == ("pinocchio",)
        assert np.array_equal(loci[1], smp.uniform_within_limits(robot, 17, np.random.default_rng(5)))
    calls.clear()
    src = vf.load(KUKA / "kuka_kr210/urdf/kr210l150.xacro")
    info, fit = vf.classify_source(src)
    outside = vf.run_checks(src, info, fit, 17, 5, None)
    assert (outside.checks, outside.n, outside.seed, calls) == ((), 17, 5, [])


@pytest.mark.parametrize("n, seed, error, message", [
    (0, 0, ValueError, "n must be in [1, 5000], got 0"), (5001, 0, ValueError, "n must be in [1, 5000], got 5001"),
    (1, -1, ValueError, "seed must be in [0, ∞], got -1"), (True, 0, TypeError, "n must be an int, got bool True"),
    (1.0, 0, TypeError, "n must be an int, got float 1.0")])
def test_check_arguments_refuses_n_and_seed_outside_their_ranges_by_their_messages(n, seed, error, message):
    with pytest.raises(error) as exc:
        vf.run.check_arguments(n, seed, None, None, None)
    assert str(exc.value) == message


def test_check_arguments_takes_the_ends_of_the_ranges_and_names_a_bad_tip_or_base():
    assert vf.run.check_arguments(1, 0, "a", "b", None) == (1, 0, None)
    assert vf.run.check_arguments(vf.MAX_N, 0, None, None, ["rtb"]) == (vf.MAX_N, 0, ("rtb",))
    for tip, base, message in ((3, None, "tip must be a link name (str) or None, got int 3"),
                               (None, b"x", "base must be a link name (str) or None, got bytes b'x'")):
        with pytest.raises(TypeError) as exc:
            vf.run.check_arguments(1, 0, tip, base, None)
        assert str(exc.value) == message


# -- the pose check: the file's tip pose by every library against base·T6·tool ------------------------

def test_the_pose_check_compares_each_witness_at_the_seeds_samples_with_its_bounds(kr6_urdf, tmp_path):
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    check = vf.checks.pose_check(src, info, fit, 12, np.random.default_rng(SEED), ("pinocchio", "pytorch_kinematics"))
    q = vf.checks.file_samples(info, 12, np.random.default_rng(SEED))
    pos_b, rot_b = vf.pose_bounds(fit.robot, fit, info.rounding_rad)
    witnesses, _ = vf.checks._urdf_witnesses(src, info, pos_b, rot_b, ("pinocchio", "pytorch_kinematics"))
    T_model = rb.vendor_flange_pose(fit.robot, q)
    assert check.ok and check.failures == ()
    assert {k: check.figures[k] for k in ("samples", "jacobian_samples", "model_position_bound_mm",
                                          "model_rotation_bound")} == {
        "samples": 12, "jacobian_samples": min(12, vf.checks.FLANGE_JACOBIAN_N), "model_position_bound_mm": pos_b,
        "model_rotation_bound": rot_b}
    rows = check.figures["witnesses"]
    assert [r["witness"] for r in rows] == [w.label for w in witnesses] and len(rows) >= 3
    for r, w in zip(rows, witnesses):
        dp = np.linalg.norm(w.fk(q)[:, :3, 3] - T_model[:, :3, 3], axis=1)
        dr = np.abs(w.fk(q)[:, :3, :3] - T_model[:, :3, :3]).max()
        assert (r["position_max_mm"], r["worst_sample"], r["rotation_max"]) == (float(dp.max()), int(np.argmax(dp)),
                                                                                  float(dr))
        assert (r["position_bound_mm"], r["rotation_bound"]) == (w.position_atol_mm, w.rotation_atol)
        assert ("jacobian_ratio_max" in r) == (w.jacobian is not None)
    with_jacobian = sum(w.jacobian is not None for w in witnesses)
    assert check.compared == 12 * len(witnesses) + 12 * with_jacobian
    assert check.summary.endswith(f"; 12 samples × {len(rows)} witnesses, body Jacobians at 12")


def test_the_pose_check_fails_each_witness_off_the_model_with_its_figures(kr6_urdf, tmp_path, monkeypatch):
    """A model 1 mm off (base·T6·tool shifted along x): every witness fails, with the largest distance,
    its bound and the sample where it is."""
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    real = rb.vendor_flange_pose

    def shifted(robot, q):
        T = real(robot, q)
        T[..., 0, 3] += 1.0
        return T

    monkeypatch.setattr(vf.checks.rb, "vendor_flange_pose", shifted)
    check = vf.checks.pose_check(src, info, fit, 8, np.random.default_rng(SEED), ("pinocchio",))
    q = vf.checks.file_samples(info, 8, np.random.default_rng(SEED))
    (row,) = check.figures["witnesses"]
    (failure,) = [f for f in check.failures if f.what.startswith("tip pose off")]
    assert check.verdict is vf.Verdict.DISAGREES and failure.where == "pose: pinocchio urdf"
    assert (failure.measured, failure.bound) == (row["position_max_mm"], row["position_bound_mm"])
    assert abs(failure.measured - 1.0) <= 1e-9 and failure.detail == f"at q = {np.round(q[row['worst_sample']], 6).tolist()}"
    assert failure.what == (f"tip pose off by {row['position_max_mm']:.3g} mm / {row['rotation_max']:.3g} (bounds "
                            f"{row['position_bound_mm']:.3g} mm / {row['rotation_bound']:.3g})")


def test_the_pose_check_without_a_library_that_reads_urdf_fails_saying_so(kr6_urdf, tmp_path):
    src = vf.load(write(tmp_path, "kr6.urdf", kr6_urdf))
    info, fit = vf.classify_source(src)
    n = vf.checks.FLANGE_JACOBIAN_N + 50                       # body Jacobians at FLANGE_JACOBIAN_N of them
    check = vf.checks.pose_check(src, info, fit, n, np.random.default_rng(SEED), ("opw",))
    assert (check.name, check.verdict, check.compared, check.summary) == ("pose", vf.Verdict.DISAGREES, 0,
                                                                         "no library reads this file")
    assert check.failures == (Failure("no library reads URDF chains", "pose"),)
    pos_b, rot_b = vf.pose_bounds(fit.robot, fit, info.rounding_rad)
    assert check.figures == {"samples": n, "jacobian_samples": vf.checks.FLANGE_JACOBIAN_N,
                             "model_position_bound_mm": pos_b, "model_rotation_bound": rot_b}
    from crosscheck.render import verify as rv
    assert rv.details(check) == ""                              # no evidence in verify.md, and its table
    assert rv.DETAILS["pose"](check) == "\n".join(POSE_TABLE_HEAD) + "\n"      # would be the head alone


# -- the crosscheck check: FK, ⁶J₆ and det (4.1) against the libraries --------------------------------

def _crosscheck_run(monkeypatch, corrupt=None):
    """compare.run as the crosscheck check calls it, its arguments recorded, its first record's ⁶J₆
    error replaced by `corrupt` if given."""
    from crosscheck.compare import engine as compare
    real, seen = compare.run, {}

    def run(robot, **kw):
        seen.update(kw, robot=robot)
        res = real(robot, **kw)
        if corrupt is not None:
            res.records[0].lin_max_mm = corrupt
        seen["result"] = res
        return res

    monkeypatch.setattr(compare, "run", run)
    return seen


def test_the_crosscheck_check_runs_the_engine_with_its_arguments_and_sums_each_library(monkeypatch):
    seen = _crosscheck_run(monkeypatch)
    check = vf.checks.crosscheck_check(KR16, 20, 5, ("pinocchio", "rtb"))
    res = seen["result"]
    assert (seen["robot"], seen["n_random"], seen["seed"], seen["libraries"], seen["n_base"]) == (
        KR16, 20, 5, ("pinocchio", "rtb"), vf.checks.N_BASE)
    assert check.ok and check.compared == sum(r.n for r in res.records) > 0 and check.data is res
    assert check.figures["records"] == len(res.records) and list(check.figures["libraries"]) == ["pinocchio", "rtb"]
    for name, d in check.figures["libraries"].items():
        mine = [r for r in res.records if r.library == name]
        assert d == {"records": len(mine), "fk_pos_max_mm": max(r.fk_pos_max_mm for r in mine),
                     "lin_max_mm": max(np.nan_to_num(r.lin_max_mm) for r in mine),
                     "ang_max": max(np.nan_to_num(r.ang_max) for r in mine),
                     "det_ratio_max": max(max(np.nan_to_num(r.det_lu_ratio_max), np.nan_to_num(r.det_sv_ratio_max))
                                          for r in mine)}
    assert check.summary == (f"FK, ⁶J₆ and det (4.1) against 2 libraries (pinocchio, rtb): {len(res.records)} records, "
                             f"{check.compared} comparisons, all agree" + "".join(
                                 f"; near-singular set {u.name} not judged: {u.reason}" for u in res.unbuilt))
    assert check.figures["not_judged_sets"] == {u.name: u.reason for u in res.unbuilt}


def test_the_crosscheck_check_fails_with_each_record_that_disagrees(monkeypatch):
    seen = _crosscheck_run(monkeypatch, corrupt=1e3)                 # 1 m off in a linear row of ⁶J₆
    check = vf.checks.crosscheck_check(KR16, 20, 5, ("pinocchio",))
    res = seen["result"]
    assert res.failures and check.verdict is vf.Verdict.DISAGREES and "comparisons, DISAGREEMENT" in check.summary
    assert check.failures == tuple(Failure(f.what, f"crosscheck: {f.where}", f.measured, f.bound) for f in res.failures)
    assert all(f.measured is not None and f.bound is not None for f in check.failures)


# -- the proofs check: the proofs for all lengths at the robot's lengths --------------------------------

def _proofs(monkeypatch, failures=(), verdicts=None):
    """The proofs check on a small symbolic result (`verdicts`, by default: two entries of (3.15) that
    hold, another claim that holds, and a misprint whose residual is a multiple of l3: it vanishes
    where l3 = 0)."""
    import types
    from crosscheck.paper import proofs
    l3 = proofs.LENGTHS[2]
    if verdicts is None:
        verdicts = [proofs.Verdict("J[1,1]", "(3.15)", proofs.HOLDS, "0"),
                    proofs.Verdict("J[1,2]", "(3.15)", proofs.HOLDS, "0"), proofs.Verdict("J[x]", "(3.14)", proofs.HOLDS, "0"),
                    proofs.Verdict("l3 misprint", "(2.2b)", proofs.MISPRINT, "l3*s3", residual_expr=l3 * proofs.s[2])]
    monkeypatch.setattr(vf.checks, "symbolic_proofs", lambda: types.SimpleNamespace(verdicts=verdicts,
                                                                                     failures=tuple(failures)))


def test_the_proofs_check_counts_what_holds_at_the_lengths_and_names_the_errata_that_vanish(monkeypatch):
    _proofs(monkeypatch)
    rx160 = ri.robots.catalogue()["staubli_rx160"]                     # l3 = 0: the misprint vanishes
    here = vf.checks.proofs_check(rx160)
    assert (here.name, here.verdict, here.compared) == ("proofs", vf.Verdict.AGREES, 4)
    assert here.figures == {"claims": 4, "hold": 4, "jacobian_entries_hold": 2, "errata_that_vanish_here": ["l3 misprint"]}
    assert here.summary == ("4 of 4 claims hold with these lengths (2 of the 36 entries of (3.15)), each proved for "
                            "all lengths and evaluated at these; errata that vanish here: l3 misprint")
    assert [v.claim for v in here.data] == ["J[1,1]", "J[1,2]", "J[x]", "l3 misprint"]
    there = vf.checks.proofs_check(KR16)
    assert there.figures == {"claims": 4, "hold": 3, "jacobian_entries_hold": 2, "errata_that_vanish_here": []}
    assert there.summary == ("3 of 4 claims hold with these lengths (2 of the 36 entries of (3.15)), each proved for "
                             "all lengths and evaluated at these")


def test_the_proofs_evidence_lists_each_claim_with_its_verdict_and_residual_at_the_lengths(monkeypatch):
    """Two misprints that vanish where l3 = 0 (both named), and a typographical erratum, which has no
    residual."""
    from crosscheck.paper import proofs
    from crosscheck.render import verify as rv
    l3 = proofs.LENGTHS[2]
    _proofs(monkeypatch, verdicts=[
        proofs.Verdict("J[1,1]", "(3.15)", proofs.HOLDS, "0"),
        proofs.Verdict("l3 misprint", "(2.2b)", proofs.MISPRINT, "l3*s3", residual_expr=l3 * proofs.s[2]),
        proofs.Verdict("l3 c3 misprint", "(3.14)", proofs.MISPRINT, "l3*c3", residual_expr=l3 * proofs.c[2]),
        proofs.Verdict("index", "(4.2)", proofs.TYPO, "")])
    check = vf.checks.proofs_check(ri.robots.catalogue()["staubli_rx160"])        # l3 = 0
    assert check.summary.endswith("; errata that vanish here: l3 misprint; l3 c3 misprint")
    assert rv.details(check).splitlines() == [
        "| equation | claim | verdict | residual |", "|---|---|---|---|",
        "| (3.15) | J[1,1] | holds | 0 |", "| (2.2b) | l3 misprint | holds | 0 |",
        "| (3.14) | l3 c3 misprint | holds | 0 |", "| (4.2) | index | typographical |  |"]
    assert rv.details(check).endswith("|\n")


def test_the_crosscheck_evidence_is_the_error_table_then_the_near_singular_table_of_its_run():
    from crosscheck.render import verify as rv
    from crosscheck.render.tables import errors_table, near_singular_table
    check = vf.checks.crosscheck_check(KR16, 20, 5, ("pinocchio",))
    text = rv.details(check)
    assert text == errors_table([check.data]) + "\n" + near_singular_table([check.data]) + "\n"
    errors, near, end = text.split("\n\n")                     # each table a block, a blank line after each
    assert errors.startswith("| robot | library | model path |") and near.startswith("| robot | set |")
    assert end == "" and any(rec.near for rec in check.data.records)


def test_the_proofs_check_fails_when_our_own_derivations_disagree(monkeypatch):
    _proofs(monkeypatch, [Failure("the two derivations of ⁶J₆ differ", "(3.12)–(3.15)", detail="entry (1, 1)")])
    check = vf.checks.proofs_check(KR16)
    assert check.verdict is vf.Verdict.DISAGREES and check.summary == ("1 of our own derivations disagree: no "
                                                                       "verdict stands")
    assert check.failures == (Failure("the two derivations of ⁶J₆ differ", "proofs: (3.12)–(3.15)", detail="entry (1, 1)"),)


def test_a_locus_angle_is_shifted_into_the_limits_by_the_fewest_turns_downward_first():
    shift, two_pi = vf.checks._shift_into, 2 * math.pi
    assert shift(3.0, -7.0, 7.0) == 3.0
    assert shift(8.0, -7.0, 7.0) == 8.0 - two_pi                       # one turn down before one up
    assert shift(-8.0, -7.0, 7.0) == -8.0 + two_pi
    assert shift(14.0, -7.0, 7.0) == 14.0 - 2 * two_pi and shift(-14.0, -7.0, 7.0) == -14.0 + 2 * two_pi
    assert shift(20.0, -7.0, 7.0) is None and shift(-20.0, -7.0, 7.0) is None   # three turns: not tried
    assert shift(1.0, -1.0, 1.0) == 1.0 and shift(-1.0, -1.0, 1.0) == -1.0        # the limits themselves
    assert shift(1.5, -1.0, 1.0) is None


def test_each_locus_witness_lies_on_its_locus_with_the_other_joints_at_mid_range():
    robot = KR16
    lim = robot.limits_array
    mid = lim.mean(axis=1)
    w = vf.checks.locus_witnesses(robot)
    reach = ri.locus_reachability(robot)
    assert set(w) == {"wrist", "elbow", "shoulder"}
    others = lambda q, joints: np.delete(q, joints).tolist() == np.delete(mid, joints).tolist()
    assert w["wrist"][4] == float(reach["wrist"]["theta5"][0]) and others(w["wrist"], [4])
    assert others(w["elbow"], [2]) and lim[2, 0] <= w["elbow"][2] <= lim[2, 1]
    assert min(abs(math.remainder(w["elbow"][2] - r, 2 * math.pi)) for r in reach["elbow"]["theta3_star"]) <= 1e-12
    assert others(w["shoulder"], [1, 2]) and lim[2, 0] <= w["shoulder"][2] <= lim[2, 1]
    roots = ri.singular_theta3_double_star(robot, w["shoulder"][1])
    assert min(abs(math.remainder(w["shoulder"][2] - r, 2 * math.pi)) for r in roots) <= 1e-12
    # the smallest θ'2 of the grid at which a root lies within θ'3's limits
    grid = np.linspace(lim[1, 0], lim[1, 1], vf.checks.WITNESS_GRID)
    first = next(t for t in grid if any(vf.checks._shift_into(float(r), lim[2, 0], lim[2, 1]) is not None
                                        for r in ri.singular_theta3_double_star(robot, t) if not math.isnan(r)))
    assert w["shoulder"][1] == first
    for q in w.values():
        assert np.abs(ri.singular_distances(robot, q)).min() <= 1e-9 and ri.within_limits(robot, q)
