"""The analytic OPW solver (py-opw-kinematics) against ref_impl: its parameter map, FK on every
catalogue robot, the adapter's gates, and that a wrong map is caught (crosscheck)."""
import dataclasses
import math

import numpy as np
import pytest

import ref_impl as ri
from crosscheck.compare import engine as compare, samples
from crosscheck.ik import truth as ik_truth
from crosscheck import libraries as lib
from crosscheck.libraries import Capability, opw
from ref_impl import robots as rb

from helpers import worst

from helpers import catalogue_params

CATALOGUE = rb.catalogue()
NAMES = list(CATALOGUE)
#: Sample sizes: the paper's robot at the cross-check's default, the vendor robots smaller.
SIZES = {name: (samples.DEFAULT_N_RANDOM, samples.DEFAULT_N_BASE) if name == "irb1400" else (500, 4) for name in NAMES}


def _sets(name):
    n_random, n_base = SIZES[name]
    return ik_truth.sample_sets(CATALOGUE[name], n_random, samples.DEFAULT_SEED, n_base)


def _fk_errors(fk, robot, q):
    T, T_ref = fk(q), ri.forward_kinematics(robot, q)
    return np.abs(T[:, :3, 3] - T_ref[:, :3, 3]), np.abs(T[:, :3, :3] - T_ref[:, :3, :3])


def test_crosscheck_opw_is_registered_as_an_fk_and_ik_library():
    assert "opw" in lib.available()
    adapter = lib.get("opw")
    assert isinstance(adapter, lib.Library)
    assert adapter.capabilities == {Capability.FK, Capability.IK, Capability.PATH_IK}          # no Jacobian of its own
    assert adapter.version() == adapter.versions()["py-opw-kinematics"] == "1.3.0"
    providers = adapter.providers(ri.IRB1400)
    assert [(p.library, p.path, p.jacobian) for p in providers] == [("opw", "parameters", None)]
    assert adapter.reference_provider(ri.IRB1400).path == "parameters"
    assert adapter.chain_providers("<robot/>", "tool0", None) == []
    T6 = ri.forward_kinematics(ri.IRB1400, np.zeros((2, 6)))
    np.testing.assert_array_equal(adapter.inverse_kinematics(ri.IRB1400, T6).theta,
                                  opw.inverse_kinematics(ri.IRB1400, T6).theta)


def test_crosscheck_opw_parameter_map_of_the_paper_robot():
    # the paper's IRB-1400 lengths (Section 4) as expectations: a1 = l1, a2 = −l3, c1 = λ1, ...
    p = opw.parameters(ri.IRB1400)
    assert (p.a1, p.a2, p.b, p.c1, p.c2, p.c3, p.c4) == (150.0, -120.0, 0.0, 475.0, 600.0, 720.0, 85.0)
    assert p.signs == (1.0, -1.0, -1.0, 1.0, -1.0, 1.0)
    assert p.offsets == (0.0, 0.0, -math.pi / 2, 0.0, 0.0, math.pi)


def test_crosscheck_opw_raw_angle_convention(rng):
    # raw = sign·θ' − offset: the model with the joint map at θ' is the bare model at the raw angles
    robot = ri.IRB1400
    q = samples.uniform_within_limits(robot, 300, rng)
    bare = opw.Solver(dataclasses.replace(opw.parameters(robot), signs=(1.0,) * 6, offsets=(0.0,) * 6))
    err = np.abs(opw.solver(robot).forward(q) - bare.forward(opw.raw_from_theta(q)))
    assert err[:, :3, 3].max() <= opw.LIBRARY.providers(robot)[0].fk_atol_mm, worst(err[:, :3, 3])
    assert err[:, :3, :3].max() <= opw.LIBRARY.providers(robot)[0].fk_rot_atol, worst(err[:, :3, :3])


@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_opw_fk_on_random_and_near_singular_sets(name):
    robot = CATALOGUE[name]
    p = lib.get("opw").providers(robot)[0]
    for s in _sets(name):
        pos, rot = _fk_errors(p.fk, robot, s.q)
        assert pos.max() <= p.fk_atol_mm, f"{s.name}: {worst(pos)} mm > {p.fk_atol_mm:.3g}"
        assert rot.max() <= p.fk_rot_atol, f"{s.name}: {worst(rot)} > {p.fk_rot_atol:.3g}"


#: Wrong parameter maps, each a plausible slip: the sign of a₂, a forgotten sign or offset of the
#: joint map, the Rz(π) of the flange left out, c₃ and c₂ swapped, the wrist length along −z.
MUTATIONS = {
    "a2=+l3": lambda p: dataclasses.replace(p, a2=-p.a2),
    "theta2 unsigned": lambda p: dataclasses.replace(p, signs=(1.0, 1.0) + p.signs[2:]),
    "theta3 offset +pi/2": lambda p: dataclasses.replace(p, offsets=p.offsets[:2] + (math.pi / 2,) + p.offsets[3:]),
    "theta5 unsigned": lambda p: dataclasses.replace(p, signs=p.signs[:4] + (1.0, 1.0)),
    "no flange Rz(pi)": lambda p: dataclasses.replace(p, offsets=p.offsets[:5] + (0.0,)),
    "c2<->c3": lambda p: dataclasses.replace(p, c2=p.c3, c3=p.c2),
    "c4=-lambda6": lambda p: dataclasses.replace(p, c4=-p.c4),
}


@pytest.mark.parametrize("mutation", list(MUTATIONS))
@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_opw_wrong_parameter_map_is_caught(name, mutation, rng):
    robot = CATALOGUE[name]
    right = opw.parameters(robot)
    wrong = MUTATIONS[mutation](right)
    if wrong == right:
        # a no-op only where the robot makes it one: a₂ = −l₃ = +l₃ for l₃ = 0 (Stäubli RX160)
        assert mutation == "a2=+l3" and robot.l3 == 0.0
        return
    p = lib.get("opw").providers(robot)[0]
    pos, rot = _fk_errors(opw.Solver(wrong).forward, robot, samples.uniform_within_limits(robot, 50, rng))
    assert pos.max() > p.fk_atol_mm or rot.max() > p.fk_rot_atol


def test_crosscheck_opw_batched_shapes(rng):
    robot = ri.IRB1400
    q = samples.uniform_within_limits(robot, 6, rng).reshape(2, 3, 6)
    T = opw.forward_kinematics(robot, q)
    assert T.shape == (2, 3, 4, 4)
    assert np.array_equal(T[1, 2], opw.forward_kinematics(robot, q[1, 2]))
    single = opw.inverse_kinematics(robot, T[0, 0])
    assert single.theta.shape == (8, 6) and single.labels.shape == (8, 3) and single.exists.shape == (8,)
    batch = opw.inverse_kinematics(robot, T)
    assert batch.theta.shape == (2, 3, 8, 6) and batch.sigma_min.shape == (2, 3, 8)
    np.testing.assert_array_equal(batch.theta[0, 0], single.theta)


def test_crosscheck_opw_branch_slots_carry_opw_labels():
    # slot s = 4·wrist + 2·shoulder + elbow, bits listed (shoulder, elbow, wrist)
    assert opw.SLOT_LABELS.tolist() == [[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0],
                                        [0, 0, 1], [0, 1, 1], [1, 0, 1], [1, 1, 1]]


def test_crosscheck_opw_rejects_bad_input():
    robot = ri.IRB1400
    T = ri.forward_kinematics(robot, np.zeros(6))
    with pytest.raises(ValueError, match=r"theta must have shape \(\.\.\., 6\)"):
        opw.forward_kinematics(robot, np.zeros(5))
    with pytest.raises(TypeError, match="theta must be a real array"):
        opw.forward_kinematics(robot, ["a"] * 6)
    with pytest.raises(ValueError, match="theta must be finite"):
        opw.forward_kinematics(robot, [0, 0, np.nan, 0, 0, 0])
    with pytest.raises(ValueError, match=r"^theta must have shape \(\.\.\., 6\) \[rad\], got \(5,\)$"):
        opw.raw_from_theta(np.zeros(5))
    with pytest.raises(ValueError, match=r"T6 must have shape \(\.\.\., 4, 4\)"):
        opw.inverse_kinematics(robot, np.eye(3))
    with pytest.raises(TypeError, match="T6 must be a real array"):
        opw.inverse_kinematics(robot, "pose")
    with pytest.raises(ValueError, match="T6 must be finite"):
        opw.inverse_kinematics(robot, np.where(np.eye(4) == 1, np.inf, T))
    bad_row = T.copy()
    bad_row[3, 0] = 1.0
    with pytest.raises(ValueError, match=r"T6 must have last row \[0, 0, 0, 1\]"):
        opw.inverse_kinematics(robot, bad_row)
    scaled = T.copy()
    scaled[:3, :3] *= 1.001                                  # not a rotation: scipy would project it silently
    with pytest.raises(ValueError, match="T6 must hold rotations"):
        opw.inverse_kinematics(robot, scaled)
    mirrored = T.copy()
    mirrored[:3, 0] *= -1                                    # orthogonal, det −1
    with pytest.raises(ValueError, match="T6 must hold rotations"):
        opw.inverse_kinematics(robot, mirrored)
    with pytest.raises(TypeError, match="OPW parameter map"):
        opw.parameters("irb1400")
    with pytest.raises(TypeError, match="params must be opw.Parameters"):
        opw.Solver({"a1": 1.0})


def test_crosscheck_opw_rotation_gate_passes_computed_poses(rng):
    # the gate's bound is derived from the FK's rounding: every float64 pose passes it
    for robot in CATALOGUE.values():
        T = ri.forward_kinematics(robot, samples.uniform_within_limits(robot, 2000, rng))
        assert opw.as_poses(T).shape == T.shape


@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_opw_sigma_min_agrees_with_the_jacobian(name):
    # the one view OPW gives of its Jacobian: σ_min at each branch against σ_min of (3.15) there
    robot = CATALOGUE[name]
    for s in _sets(name)[:3]:
        w = ik_truth.sigma_min_witness(robot, s)
        assert w.n > 0 and w.ratio_max <= 1.0, w


@pytest.mark.parametrize("name", ["irb1400", "kuka_kr16_2", "staubli_rx160"])
def test_crosscheck_opw_and_rtb_in_the_engine(name):
    n_random, n_base = (None, samples.DEFAULT_N_BASE) if name == "irb1400" else (300, 2)
    result = compare.run(CATALOGUE[name], n_random=n_random, n_base=n_base, libraries=("opw", "rtb"))
    assert {(r.library, r.path) for r in result.records} == {("opw", "parameters"), ("rtb", "dh/jacobe"),
                                                             ("rtb", "ets/jacobe")}
    assert result.ok, result.failures
    opw_records = [r for r in result.records if r.library == "opw"]
    assert opw_records and all(r.fk_ok and np.isfinite(r.fk_pos_max_mm) for r in opw_records)
    assert all([name for name, _ in r.checks()] == ["fk"] for r in opw_records)     # FK only: no vacuous J pass


def test_crosscheck_opw_path_ik_says_what_it_does_and_counts_no_iterations():
    peer, = opw.path_ik(ri.IRB1400, 1.0, 1.0)
    assert (peer.library, peer.method, peer.iterative) == ("opw", "analytic, nearest branch", False)
    assert peer.settings == ("every analytic branch (Robot.reach), the one nearest the previous solution "
                             "(max joint distance modulo 2π), joint limits not applied")
    q = np.array([[0.3, -0.4, 0.5, 0.7, -0.9, 0.4], [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]])
    step = peer.solve(q, ri.forward_kinematics(ri.IRB1400, q))
    assert step.success.tolist() == [True, True]
    assert step.iterations.dtype == np.int64 and step.iterations.tolist() == [0, 0]


def test_crosscheck_opw_continuity_names_theta_prev_and_the_branch_shapes_in_its_errors():
    b = opw.inverse_kinematics(ri.IRB1400, ri.forward_kinematics(ri.IRB1400, np.zeros((1, 6))))
    with pytest.raises(ValueError, match=r"^theta_prev must have shape \(\.\.\., 6\) \[rad\], got \(1, 5\)$"):
        opw.nearest_continuation(np.zeros((1, 5)), b)
    with pytest.raises(TypeError, match=r"^theta_prev must be a real array of shape \(\.\.\., 6\) \[rad\]"):
        opw.nearest_continuation("zero", b)
    with pytest.raises(ValueError, match=r"^branches \(1, 8, 6\) must hold 8 branches per row of theta_prev \(2, 6\)$"):
        opw.nearest_continuation(np.zeros((2, 6)), b)
