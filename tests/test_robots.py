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
