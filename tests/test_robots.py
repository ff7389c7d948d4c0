"""ref_impl.robots: the catalogue, the joint map and the family checks (numpy only)."""
import dataclasses
import math

import numpy as np
import pytest

import ref_impl as ri
from ref_impl import robots as rb
from ref_impl.tolerances import FK_ROT_ATOL, fk_atol_mm

from helpers import worst

CATALOGUE = rb.catalogue()
VENDOR = [c.name for c in rb.VENDOR_CHAINS]


def test_catalogue_covers_the_family():
    vendors = {name.split("_")[0] for name in CATALOGUE}
    assert len(CATALOGUE) >= 9 and {"abb", "kuka", "fanuc", "staubli"} <= vendors
    assert CATALOGUE["irb1400"] is ri.IRB1400
    assert any(r.l3 == 0 for n, r in CATALOGUE.items() if n != "irb1400")        # a real l3 = 0 robot
    assert any(r.l3 < 0 for r in CATALOGUE.values())                              # and a real l3 < 0
    assert all(r.source for r in CATALOGUE.values())


@pytest.mark.parametrize("name", VENDOR)
def test_entry_reproduces_the_vendor_chain(name, rng):
    chain = rb.vendor_chain(name)
    robot = CATALOGUE[name]
    lo, hi = np.array([j.lower for j in chain.joints]), np.array([j.upper for j in chain.joints])
    q = rng.uniform(lo, hi, size=(2000, 6))
    T = rb.vendor_flange_pose(robot, q)
    T_ref = rb.vendor_forward_kinematics(chain, q)
    pos, rot = np.abs(T[:, :3, 3] - T_ref[:, :3, 3]), np.abs(T[:, :3, :3] - T_ref[:, :3, :3])
    assert pos.max() <= 2 * fk_atol_mm(robot), worst(pos)        # two chains, each within fk_atol
    assert rot.max() <= 2 * FK_ROT_ATOL, worst(rot)


@pytest.mark.parametrize("name", VENDOR)
def test_joint_map_round_trip_and_limits(name, rng):
    robot = CATALOGUE[name]
    chain = rb.vendor_chain(name)
    q = rng.uniform(-3, 3, size=(100, 6))
    assert np.allclose(rb.vendor_from_theta(robot, rb.theta_from_vendor(robot, q)), q, rtol=0, atol=8 * np.finfo(float).eps * math.pi)
    lo, hi = np.array([j.lower for j in chain.joints]), np.array([j.upper for j in chain.joints])
    inside = rng.uniform(lo, hi, size=(100, 6))
    assert np.all(ri.within_limits(robot, rb.theta_from_vendor(robot, inside)))
    assert set(robot.joint_signs) <= {1.0, -1.0}


def _chain_with(name, index, **changes):
    chain = rb.vendor_chain(name)
    joints = list(chain.joints)
    joints[index] = dataclasses.replace(joints[index], **changes)
    return dataclasses.replace(chain, joints=tuple(joints))


@pytest.mark.parametrize("chain, message", [
    (_chain_with("abb_irb2400", 3, xyz=(0.258, 0.05, 0.135)), "lateral offset"),
    (_chain_with("abb_irb2400", 4, xyz=(0.497, 0, 0.02)), "wrist axes 4 and 5 do not meet"),
    (_chain_with("abb_irb2400", 2, axis=(0, 0.8, 0.6)), "axes 2 and 3 are not parallel"),
    (_chain_with("abb_irb2400", 1, kind="prismatic"), "six revolute joints"),
])
def test_chains_outside_the_family_are_rejected(chain, message):
    with pytest.raises(ValueError, match=message):
        rb.from_vendor_chain(chain)


def test_irb1400_ranges_and_abb_sign_convention():
    # ABB's axis 3 turns against the paper's θ'3 (the IRB 2400 of the same convention has sign −1),
    # so ABB's published axis-3 range +65°/−70° is θ'3 ∈ [−65°, 70°] in the paper's frames, not the
    # printed −70° ≤ θ'3 ≤ 65°; the reachability of the loci is the same under both readings
    assert CATALOGUE["abb_irb2400"].joint_signs[2] == -1.0
    for lo, hi in ((-70, 65), (-65, 70)):
        robot = dataclasses.replace(ri.IRB1400, limits=tuple(
            (math.radians(lo), math.radians(hi)) if i == 2 else ri.IRB1400.limits[i] for i in range(6)))
        reach = ri.locus_reachability(robot)
        assert (reach["wrist"]["reachable"], reach["elbow"]["reachable"], reach["shoulder"]["reachable"]) == \
               (True, False, True)
        assert reach["shoulder"]["root_reachable"].tolist() == [True, False]


def test_unknown_vendor_chain():
    with pytest.raises(ValueError, match="no vendor chain named"):
        rb.vendor_chain("abb_irb9999")


# -- the classification reports every failed condition, with its measured quantity -----------------

def _findings(chain):
    return {f.condition: f for f in rb.classify_vendor_chain(chain).findings}


def test_every_failed_condition_is_reported_with_its_quantity():
    chain = _chain_with("abb_irb2400", 3, xyz=(0.258, 0.04, 0.135))            # a 40 mm lateral offset …
    joints = list(chain.joints)
    joints[5] = dataclasses.replace(joints[5], xyz=(0.085, 0, 0.01))           # … and axis 6 off the centre
    fit = rb.classify_vendor_chain(dataclasses.replace(chain, joints=tuple(joints)))
    assert not fit.in_family and fit.robot is None
    assert fit.reasons == ("wrist axis 6 misses the wrist centre by 10.0 mm",
                           "lateral offset 40.0 mm between the J1–J2 plane and the wrist centre")
    with pytest.raises(ValueError, match="misses the wrist centre by 10.0 mm; lateral offset 40.0 mm"):
        rb.from_vendor_chain(dataclasses.replace(chain, joints=tuple(joints)))


@pytest.mark.parametrize("factor, inside", [(0.5, True), (2.0, False)])
def test_distance_bound_decides_the_lateral_offset(factor, inside):
    offset_m = factor * rb.GEOMETRY_ATOL / rb.MM_PER_M
    fit = rb.classify_vendor_chain(_chain_with("abb_irb2400", 3, xyz=(0.258, offset_m, 0.135)))
    assert fit.in_family is inside
    assert _findings(_chain_with("abb_irb2400", 3, xyz=(0.258, offset_m, 0.135)))[
        rb.Condition.NO_LATERAL_OFFSET].measured == pytest.approx(factor * rb.GEOMETRY_ATOL, rel=1e-6)


@pytest.mark.parametrize("factor, inside", [(0.5, True), (2.0, False)])
def test_angle_bound_decides_perpendicular(factor, inside):
    tilt = factor * rb.GEOMETRY_ATOL_RAD                                        # joint 5's axis tilted in x–y
    chain = _chain_with("abb_irb2400", 4, axis=(math.sin(tilt), math.cos(tilt), 0.0))
    f = _findings(chain)[rb.Condition.J4_PERP_J5]
    assert f.ok is inside and f.deviation == pytest.approx(tilt, rel=1e-6)
    assert rb.classify_vendor_chain(chain).in_family is inside


def test_seven_joints_and_mimic_joints_are_named():
    chain = rb.vendor_chain("abb_irb2400")
    fit = rb.classify(chain.name, *rb.chain_geometry(chain)[:2], rb.chain_geometry(chain)[2],
                      [(-1, 1)] * 6, coupled=[None, None, "j2", None, None, None], labels=[f"j{i}" for i in range(1, 7)])
    assert fit.reasons == ("joint 3 (j3) mimics 'j2': a coupled angle, not a free axis; the family has six "
                           "independent joints",)
    points, axes, flange = rb.chain_geometry(chain)
    seven = rb.classify("x", np.vstack([points, points[-1:]]), np.vstack([axes, axes[-1:]]), flange, [(-1, 1)] * 7)
    assert seven.reasons == ("7 moving joints between base and tip (7 revolute): the paper's family has six "
                             "revolute joints",)


def test_degenerate_chains_are_outside():
    chain = rb.vendor_chain("abb_irb2400")
    joints = list(chain.joints)
    joints[3] = dataclasses.replace(joints[3], xyz=(0.0, 0, 0.0))
    joints[4] = dataclasses.replace(joints[4], xyz=(0.0, 0, 0.0))               # wrist centre on axis 3
    fit = rb.classify_vendor_chain(dataclasses.replace(chain, joints=tuple(joints)))
    assert fit.reasons == ("det ⁶J₆ ≡ 0: the wrist centre lies on axis 3 (l3 = λ4 = 0)",)


def test_wrong_argument_types_name_the_function():
    for f in (rb.theta_from_vendor, rb.vendor_from_theta, rb.vendor_flange_pose, rb.vendor_flange_jacobian):
        with pytest.raises(TypeError, match=f"{f.__name__}: robot must be a Robot, got NoneType"):
            f(None, np.zeros(6))
    with pytest.raises(TypeError, match="chain_geometry: chain must be a VendorChain"):
        rb.from_vendor_chain("abb_irb2400")


# -- OPW parameter sets --------------------------------------------------------------------------

def _random_opw(rng, b=0.0):
    g = rng.uniform(-1, 1, 7)
    g[2] = b
    return rb.OpwParameters(*g, offsets=rng.uniform(-3, 3, 6), sign_corrections=rng.choice([-1.0, 1.0], 6))


def test_opw_direct_map_reproduces_the_opw_closed_form(rng):
    for _ in range(20):
        params = _random_opw(rng)
        robot = rb.robot_from_opw(params)
        q = rng.uniform(-math.pi, math.pi, size=(200, 6))
        err = np.abs(rb.vendor_flange_pose(robot, q) - rb.opw_forward_kinematics(params, q))
        assert err[:, :3, 3].max() <= 2 * fk_atol_mm(robot), worst(err[:, :3, 3])
        assert err[:, :3, :3].max() <= 2 * FK_ROT_ATOL


def test_opw_zero_geometry_is_the_opw_closed_form_and_derives_the_direct_map(rng):
    params = rb.OpwParameters(0.15, -0.12, 0.0, 0.475, 0.6, 0.72, 0.085, offsets=(0.1, -0.2, 0.3, 0, 0.5, -0.6),
                              sign_corrections=(1, -1, 1, -1, 1, -1))
    chain = rb.opw_vendor_chain(params)
    q = rng.uniform(-math.pi, math.pi, size=(200, 6))
    err = np.abs(rb.vendor_forward_kinematics(chain, q) - rb.opw_forward_kinematics(params, q))
    assert err.max() <= 2 * fk_atol_mm(ri.IRB1400)
    derived, direct = rb.from_vendor_chain(chain), rb.robot_from_opw(params)
    assert (derived.l1, derived.l2, derived.l3, derived.lambda1, derived.lambda4, derived.lambda6) == pytest.approx(
        (150.0, 600.0, 120.0, 475.0, 720.0, 85.0))                               # IRB-1400's table, from OPW
    assert derived.joint_signs == direct.joint_signs
    # θ'1 and θ'6 offsets: the derivation puts them into base and tool (x0 towards the wrist centre), the
    # direct map into the joint map; θ'2 … θ'5 are fixed by the geometry
    assert np.allclose(derived.joint_offsets[1:5], direct.joint_offsets[1:5], rtol=0,
                       atol=8 * np.finfo(float).eps * math.pi)
    err = np.abs(rb.vendor_flange_pose(derived, q) - rb.vendor_flange_pose(direct, q))
    assert err[:, :3, 3].max() <= 2 * fk_atol_mm(derived) and err[:, :3, :3].max() <= 2 * FK_ROT_ATOL


def test_opw_with_b_is_outside(rng):
    params = _random_opw(rng, b=0.04)
    with pytest.raises(ValueError, match="lateral offset 40.0 mm"):
        rb.robot_from_opw(params)
    fit = rb.classify_vendor_chain(rb.opw_vendor_chain(params))
    assert [f.condition for f in fit.findings if not f.ok] == [rb.Condition.NO_LATERAL_OFFSET]


@pytest.mark.parametrize("kwargs, message", [
    ({"a1": math.nan}, "a1 must be a finite number"),
    ({"c4": "0.1"}, "c4 must be a finite number"),
    ({"offsets": (0,) * 5}, "offsets must be 6 finite numbers"),
    ({"sign_corrections": (1, 1, 0, 1, 1, 1)}, "must each be \\+1 or -1"),
])
def test_opw_parameters_are_validated(kwargs, message):
    base = dict(a1=0.1, a2=0.0, b=0.0, c1=0.4, c2=0.3, c3=0.3, c4=0.1)
    with pytest.raises(ValueError, match=message):
        rb.OpwParameters(**(base | kwargs))
