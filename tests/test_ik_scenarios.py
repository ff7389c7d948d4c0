"""Section 5's claim, tested on LINs designed for every catalogue robot: from, through and 1 mm
beside each zero of (4.1)'s factors it reaches within its limits, the singular home (Fig. 4) and
random LINs (crosscheck.ik.scenarios)."""
import dataclasses
import functools
import math
import re

import numpy as np
import pytest

import ref_impl as ri
from crosscheck import libraries as lib
from crosscheck.ik import scenarios as sc
from crosscheck.ik import truth
from crosscheck.ik.scenarios import GuardBranch, Locus, LocusZero, ScenarioKind
from crosscheck.paper.numbers import SECTION4
from ref_impl import ik
from ref_impl.ik import _numpy
from ref_impl import robots as rb
from ref_impl.tolerances import EPS, FK_ROT_ATOL, factor_atol_mm, fk_atol_mm, root_atol_rad

CATALOGUE = rb.catalogue()
DELTA = ri.minimal_increment(ik.IKOptions().encoder_counts, ik.IKOptions().gear_ratio)
#: The names IRB-1400's reports print.
IRB1400_NAMES = ("wrist: from the singular home (Fig. 4)", "wrist: through θ'5 = 0",
                 "shoulder: through Θ'3(1)** (Fig. 6)", "wrist: 1 mm beside θ'5 = 0",
                 "shoulder: 1 mm beside Θ'3(1)**") + tuple(f"random LIN {k}" for k in range(1, sc.N_RANDOM_LINS + 1))


@functools.lru_cache(maxsize=None)
def _scenarios(name: str) -> tuple:
    return tuple(sc.scenarios(CATALOGUE[name]))


def _by_name(name: str) -> dict:
    return {s.name: s for s in _scenarios(name)}


@pytest.fixture(scope="module")
def irb1400(built):
    """Every scenario of IRB-1400 by every method: the IK report's run (`sc.run_all(ri.IRB1400)`)."""
    return built["ik"].scenarios


# -- names, enums, zeros ---------------------------------------------------------------------

def test_locus_values_are_the_textbook_keys_of_locus_reachability():
    assert {l.value for l in Locus} == set(ri.locus_reachability(ri.IRB1400))
    assert [Locus.WRIST.factor, Locus.ELBOW.factor, Locus.SHOULDER.factor] == [
        ri.singularities.WRIST, ri.singularities.ELBOW, ri.singularities.SHOULDER]


def test_kinds_on_a_locus_and_kinds_the_suite_requires():
    assert {k for k in ScenarioKind if k.singular} == {ScenarioKind.HOME, ScenarioKind.FROM, ScenarioKind.THROUGH}
    assert {k for k in ScenarioKind if not k.required} == {ScenarioKind.BESIDE}


@pytest.mark.parametrize("zero, label, branch", [
    (LocusZero(Locus.WRIST, 0), "θ'5 = 0", GuardBranch.THETA5_ZERO),
    (LocusZero(Locus.WRIST, 1), "θ'5 = π", GuardBranch.THETA5_PI),
    (LocusZero(Locus.WRIST, -1), "θ'5 = −π", GuardBranch.THETA5_PI),
    (LocusZero(Locus.ELBOW, 0), "Θ'3*", GuardBranch.THETA3_STAR),
    (LocusZero(Locus.ELBOW, -1), "Θ'3* − π", GuardBranch.THETA3_STAR_PI),
    (LocusZero(Locus.ELBOW, 1), "Θ'3* + π", GuardBranch.THETA3_STAR_PI),
    (LocusZero(Locus.ELBOW, 2), "Θ'3* + 2π", GuardBranch.THETA3_STAR),
    (LocusZero(Locus.SHOULDER, 1), "Θ'3(1)**", GuardBranch.THETA3_DSTAR_1),
    (LocusZero(Locus.SHOULDER, 2), "Θ'3(2)**", GuardBranch.THETA3_DSTAR_2),
])
def test_zero_labels_and_guard_branches(zero, label, branch):
    assert zero.label == label and zero.branch is branch


@pytest.mark.parametrize("locus, root, error", [
    (Locus.SHOULDER, 0, ValueError), (Locus.SHOULDER, 3, ValueError), (Locus.WRIST, 2, ValueError),
    ("wrist", 0, TypeError), (Locus.ELBOW, 1.0, TypeError), (Locus.ELBOW, True, TypeError)])
def test_bad_zeros_are_rejected(locus, root, error):
    with pytest.raises(error):
        LocusZero(locus, root)


@pytest.mark.parametrize("bad, error", [(-1, ValueError), (1.5, TypeError), ("7", TypeError), (True, TypeError)])
def test_bad_seeds_are_rejected(bad, error):
    with pytest.raises(error, match="seed"):
        sc.scenarios(ri.IRB1400, seed=bad)


def test_zero_values_are_the_papers_roots():
    # Section 4's worked values for IRB-1400 (expectations, not inputs)
    theta2 = math.radians(45.0)
    assert math.degrees(LocusZero(Locus.ELBOW, 0).value(ri.IRB1400)) == pytest.approx(
        SECTION4["theta3_star"].value, abs=SECTION4["theta3_star"].half_unit)
    for root, key in ((1, "theta3_dstar_1"), (2, "theta3_dstar_2")):
        assert math.degrees(LocusZero(Locus.SHOULDER, root).value(ri.IRB1400, theta2)) == pytest.approx(
            SECTION4[key].value, abs=SECTION4[key].half_unit)


def test_zero_of_guard_names_the_nearest_zero_of_the_guards_family():
    r = CATALOGUE["fanuc_m10ia"]
    star = ri.singular_theta3_star(r)
    q = np.array([0.1, 0.2, star - math.pi + 1e-6, 0.3, math.pi - 1e-6, 0.0])
    assert sc.zero_of_guard(r, "theta5_star", q) == LocusZero(Locus.WRIST, 1)
    assert sc.zero_of_guard(r, "theta3_star-pi", q) == LocusZero(Locus.ELBOW, -1)
    assert sc.zero_of_guard(r, "theta3_star", q) in (LocusZero(Locus.ELBOW, 0), LocusZero(Locus.ELBOW, -2))
    q[2] = float(ri.singular_theta3_double_star(r, q[1])[1]) + 1e-6
    assert sc.zero_of_guard(r, "theta3_double_star", q) == LocusZero(Locus.SHOULDER, 2)
    with pytest.raises(ValueError, match="guard"):
        sc.zero_of_guard(r, "theta4_star", q)


@pytest.mark.parametrize("name", ["fanuc_m10ia", "abb_irb4600_60_205", "kuka_kr16_2"])
def test_guard_offsets_and_zero_of_guard_agree_with_apply_guards(name):
    # ref_impl.ik.apply_guards is the witness: it fires within Δθ'min of a zero and not beyond
    robot = CATALOGUE[name]
    zero6 = np.zeros(6)
    for z in sc.reachable_zeros(robot):
        q = sc.design(robot, z).q_s.copy()
        for factor, fires in ((0.5, True), (2.0, False)):
            p = q.copy()
            p[z.joint] += factor * DELTA
            column = z.locus.factor                   # guard_offsets are in the factors' order
            # offsets of a few additions of angles ≤ 2π: within root_atol_rad
            assert sc.guard_offsets(robot, p)[column] == pytest.approx(factor * DELTA, abs=root_atol_rad()), z.label
            corrected, names = ik.apply_guards(robot, p, zero6, zero6, DELTA, DELTA)
            assert (z.branch.logged_as in [str(getattr(n, "value", n)) for n in names]) == fires, (z.label, names)
            if fires:
                assert sc.zero_of_guard(robot, z.branch.logged_as, p) == z
                assert abs(z.offset(robot, corrected)) == pytest.approx(DELTA, abs=root_atol_rad())


def test_guard_offsets_are_taken_in_float64_and_infinite_where_the_shoulder_has_no_root(rng):
    robot = ri.IRB1400
    # θ'2 = −1.5 rad: (4.2) has no real Θ'3** for IRB-1400 there
    assert np.isnan(ri.singular_theta3_double_star(robot, -1.5)).all()
    q = np.array([0.1, -1.5, 0.3, 0.2, 0.4, 0.5])
    off = sc.guard_offsets(robot, q)
    assert off.dtype == np.float64 and off[Locus.SHOULDER.factor] == math.inf
    assert off[Locus.WRIST.factor] == abs(math.remainder(q[4], math.pi))
    # a float32 θ' is promoted first: its offsets are those of the same values in float64
    for q32 in rng.uniform(-2.0, 2.0, (5, 6)).astype(np.float32):
        assert np.array_equal(sc.guard_offsets(robot, q32), sc.guard_offsets(robot, q32.astype(np.float64))), q32


def test_irb1400_keeps_the_scenario_names_of_its_reports():
    names = [s.name for s in _scenarios("irb1400")]
    assert set(IRB1400_NAMES) <= set(names)
    assert names[0] == IRB1400_NAMES[0] and names[-sc.N_RANDOM_LINS:] == list(IRB1400_NAMES[-sc.N_RANDOM_LINS:])
    assert len(names) == len(set(names))


# -- the design, per robot -------------------------------------------------------------------

@pytest.mark.parametrize("name", list(CATALOGUE))
def test_reachable_zeros_are_those_of_locus_reachability(name):
    robot = CATALOGUE[name]
    reach = ri.locus_reachability(robot)
    zeros = sc.reachable_zeros(robot)
    wrist = sorted(z.value(robot) for z in zeros if z.locus is Locus.WRIST)
    assert wrist == sorted(reach["wrist"]["theta5"].tolist())
    elbow = sorted(z.root % 2 for z in zeros if z.locus is Locus.ELBOW)
    assert elbow == [i for i in (0, 1) if reach["elbow"]["within"][i]]
    assert sorted(z.root for z in zeros if z.locus is Locus.SHOULDER) == [
        i + 1 for i in (0, 1) if reach["shoulder"]["root_reachable"][i]]
    lo, hi = robot.limits[2]
    for z in zeros:
        if z.locus is Locus.ELBOW:
            assert lo <= z.value(robot) <= hi, z.label


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_every_reachable_zero_has_a_lin_of_every_kind(name):
    robot = CATALOGUE[name]
    scen = _scenarios(name)
    kinds = [s.kind for s in scen]
    assert kinds.count(ScenarioKind.HOME) == 1 and kinds.count(ScenarioKind.RANDOM) == sc.N_RANDOM_LINS
    for kind in (ScenarioKind.FROM, ScenarioKind.THROUGH, ScenarioKind.BESIDE):
        assert [s.zero for s in sc.of_kind(scen, kind)] == list(sc.reachable_zeros(robot)), kind
    assert [s.name for s in sc.singular_scenarios(scen)] == [
        s.name for s in scen if s.kind in (ScenarioKind.HOME, ScenarioKind.FROM, ScenarioKind.THROUGH)]
    assert all(s.locus is (None if s.zero is None else s.zero.locus) for s in scen)


def _on_zero(robot, zero, q):
    """|factor of (4.1)| at q and its rounding bound: the factor of a configuration put on a zero
    vanishes to the rounding of the factor plus the zero's own rounding times |∂factor/∂θ'| ≤ R."""
    R = math.hypot(robot.l3, robot.lambda4)
    f = abs(ri.singular_factors(robot, q)[zero.locus.factor])
    if zero.locus is Locus.WRIST:                     # |sin(fl(kπ))| ≤ u·kπ, plus sin's own rounding
        return f, EPS * math.pi * abs(zero.root) + EPS
    return f, factor_atol_mm(robot) + R * root_atol_rad()


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_singular_configurations_lie_on_their_zero_within_the_limits(name):
    robot = CATALOGUE[name]
    for s in sc.singular_scenarios(_scenarios(name)):
        q = s.singular_theta
        f, bound = _on_zero(robot, s.zero, q)
        assert f <= bound, (s.name, f, bound)
        assert abs(s.zero.offset(robot, q)) <= root_atol_rad(), s.name
        assert ri.within_limits(robot, q), s.name
        if s.kind in (ScenarioKind.HOME, ScenarioKind.FROM):
            assert np.array_equal(s.theta_start, q), s.name
        assert np.abs(s.singular_pose - ri.forward_kinematics(robot, q)).max() == 0.0
    home = _scenarios(name)[0]
    assert home.kind is ScenarioKind.HOME and ri.jacobian_det(robot, home.theta_start) == 0.0


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_a_through_lins_via_point_is_the_singular_pose(name):
    robot = CATALOGUE[name]
    for s in sc.of_kind(_scenarios(name), ScenarioKind.THROUGH):
        # the LIN starts at FK(θ'start), which solves its pose to the set-up tolerance; the
        # interpolation adds the FK's rounding
        T, Ts = s.poses[s.singular_via_point], s.singular_pose
        assert np.abs(T[:3, 3] - Ts[:3, 3]).max() <= sc.SETUP_TOL_MM + fk_atol_mm(robot), s.name
        assert np.abs(T[:3, :3] - Ts[:3, :3]).max() <= sc.SETUP_TOL_RAD + FK_ROT_ATOL, s.name
        assert 0 < s.singular_via_point < len(s.poses) - 1


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_lins_start_and_end_inside_the_limits_and_away_from_the_other_loci(name):
    robot = CATALOGUE[name]
    lim = robot.limits_array
    for zero in sc.reachable_zeros(robot):
        d = sc.design(robot, zero)
        for q in (d.theta_before, d.theta_after):
            assert np.all(q >= lim[:, 0] + sc.END_MARGIN) and np.all(q <= lim[:, 1] - sc.END_MARGIN), zero.label
            dist = np.abs(ri.singular_distances(robot, q))
            assert dist[zero.locus.factor] >= sc.ENDS_OFF_LOCUS_MIN, zero.label
        for q in (d.q_s, d.theta_before, d.theta_after):
            dist = np.abs(ri.singular_distances(robot, q))
            assert np.delete(dist, zero.locus.factor).min() >= sc.OTHER_LOCI_MIN, zero.label
    for s in _scenarios(name):
        if s.check_limits:
            assert ri.within_limits(robot, s.theta_start), s.name
        assert s.check_limits == (s.kind is not ScenarioKind.BESIDE), s.name
    for s in sc.of_kind(_scenarios(name), ScenarioKind.RANDOM):
        assert np.abs(ri.singular_distances(robot, s.theta_start)).min() >= sc.RANDOM_LOCI_MIN


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_lins_keep_the_orientation_and_beside_is_one_mm_off(name):
    robot = CATALOGUE[name]
    scen = {(s.kind, s.zero): s for s in _scenarios(name)}
    for zero in sc.reachable_zeros(robot):
        d = sc.design(robot, zero)
        through, beside = scen[(ScenarioKind.THROUGH, zero)], scen[(ScenarioKind.BESIDE, zero)]
        for s in (through, beside):
            # each LIN's start solves its pose to the set-up tolerance; its FK rounds within FK_ROT_ATOL
            R0 = ri.forward_kinematics(robot, s.theta_start)[:3, :3]
            assert np.abs(s.poses[:, :3, :3] - R0).max() <= sc.SETUP_TOL_RAD + FK_ROT_ATOL, s.name
        # both starts solve their poses to the set-up tolerance, and their FK rounds within fk_atol
        shift = beside.poses[:, :3, 3] - through.poses[:, :3, 3]
        assert np.abs(shift - sc.NEAR_OFFSET_MM * d.side).max() <= 2 * (sc.SETUP_TOL_MM + fk_atol_mm(robot)), zero.label
        assert np.linalg.norm(d.side) == pytest.approx(1.0) and np.linalg.norm(d.direction) == pytest.approx(1.0)


def _wrist_centre_and_shoulder(robot, q):
    """O4 = p6 − λ6 z6 and O1 = (l1C1, l1S1, λ1) [mm], from the FK alone."""
    T = ri.forward_kinematics(robot, q)
    return T[:3, 3] - robot.lambda6 * T[:3, 2], np.array([robot.l1 * math.cos(q[0]), robot.l1 * math.sin(q[0]), robot.lambda1])


@pytest.mark.parametrize("name", [n for n, r in CATALOGUE.items() if any(
    z.locus is Locus.ELBOW for z in sc.reachable_zeros(r))])
def test_elbow_lins_touch_the_boundary_of_the_workspace_from_inside(name):
    robot = CATALOGUE[name]
    R = math.hypot(robot.l3, robot.lambda4)
    for zero in (z for z in sc.reachable_zeros(robot) if z.locus is Locus.ELBOW):
        d = sc.design(robot, zero)
        O4, O1 = _wrist_centre_and_shoulder(robot, d.q_s)
        dist = np.linalg.norm(O4 - O1)
        stretched = abs(dist - (robot.l2 + R)) <= 2 * fk_atol_mm(robot)
        folded = abs(dist - abs(robot.l2 - R)) <= 2 * fk_atol_mm(robot)
        assert stretched != folded, (zero.label, dist)
        if stretched:                                 # the saddle-shaped part: O4 between z0 and O1
            assert 0 < math.hypot(O4[0], O4[1]) < robot.l1, zero.label
        T = ri.forward_kinematics(robot, d.q_s)
        for s in np.linspace(-d.half_length, d.half_length, 2 * d.half_length + 1):
            P = T.copy()
            P[:3, 3] += s * d.direction
            ok, why = ik.wrist_centre_reachable(robot, P)
            assert ok, (zero.label, s, why)


@pytest.mark.parametrize("name", ["irb1400", "fanuc_m10ia"])
def test_the_same_seed_gives_the_same_scenarios(name):
    a, b = _scenarios(name), sc.scenarios(CATALOGUE[name])
    assert [s.name for s in a] == [s.name for s in b]
    for x, y in zip(a, b):
        assert np.array_equal(x.theta_start, y.theta_start) and np.array_equal(x.poses, y.poses), x.name
    other = sc.scenarios(CATALOGUE[name], seed=sc.SCENARIO_SEED + 1)
    assert not np.array_equal(a[1].theta_start, other[1].theta_start)


# -- IRB-1400, every method --------------------------------------------------------------------

def test_records_cover_every_scenario_and_method(irb1400):
    assert [s.name for s in irb1400.scenarios] == [s.name for s in _scenarios("irb1400")]
    assert {(r.scenario, r.method) for r in irb1400} == {(s.name, m) for s in irb1400.scenarios for m in sc.METHODS}
    assert len(irb1400) == len(irb1400.scenarios) * len(sc.METHODS) == len(list(irb1400))
    for r in irb1400:
        s = irb1400.scenario(r.scenario)
        assert (r.kind, r.zero, r.locus) == (s.kind, s.zero, s.locus)


def test_guarded_passes_every_required_irb1400_lin_within_the_papers_bound(irb1400):
    assert irb1400.failures == () and irb1400.ok
    bound = sc.gripper_error_bound_mm(ri.IRB1400)
    for r in irb1400.singular():
        assert r.success and str(r.status) == str(sc.CONVERGED), (r.scenario, r.message)
        assert r.zero in r.guarded, r.scenario
        assert not r.limits_crossed
        assert r.max_gripper_error_mm <= bound
        assert r.max_gripper_error_mm <= SECTION4["gripper_bound_sum"].value      # 18.3·10⁻³ mm
        assert r.max_gripper_error_mm <= SECTION4["typical_accuracy"].value
    assert irb1400.worst_gripper_error_mm() == max(r.max_gripper_error_mm for r in irb1400.singular())


def test_gripper_bound_is_section_4s_bound_plus_the_acceptance_tolerances():
    # Δ(√(l3² + λ4²) + λ6 + λ7) + Δ(λ6 + λ7), from the parameters (a sum of rounded products:
    # within 8·EPS relative), plus the acceptance test's tol_mm + λ7·tol_rad
    r, lam7 = ri.IRB1400, sc.GRIPPER_LAMBDA7_MM
    extra = ik.IKOptions().tol_mm + lam7 * ik.IKOptions().tol_rad
    expected = DELTA * (math.hypot(r.l3, r.lambda4) + r.lambda6 + lam7) + DELTA * (r.lambda6 + lam7)
    assert sc.gripper_error_bound_mm(r) - extra == pytest.approx(expected, rel=8 * EPS)
    # the paper's 18.3·10⁻³ mm takes λ4 for √(l3² + λ4²): ours is the larger
    paper = SECTION4["gripper_bound_sum"]
    assert sc.gripper_error_bound_mm(r) >= paper.value - paper.half_unit
    assert DELTA * (r.lambda4 + r.lambda6 + lam7) + DELTA * (r.lambda6 + lam7) == pytest.approx(paper.value, abs=paper.half_unit)


def test_plain_solver_stops_where_the_jacobian_is_exactly_singular(irb1400):
    for name in ("wrist: from the singular home (Fig. 4)", "wrist: from θ'5 = 0"):
        r = irb1400.record(name, "plain")
        assert not r.success and r.status == sc.SINGULAR, (name, r.status)


def test_plain_solver_stops_on_the_through_lins(irb1400):
    # Section 5: without the corrections the iteration interrupts at the singular via-point, or at
    # the next one, whose iteration starts from the singular solution
    for r in irb1400.select(method="plain", kinds=[ScenarioKind.THROUGH]):
        k = irb1400.scenario(r.scenario).singular_via_point
        assert not r.success and r.trajectory.failed_index in (k, k + 1), (r.scenario, r.message)


def test_random_lins_succeed_for_every_method(irb1400):
    for r in irb1400.select(kinds=[ScenarioKind.RANDOM]):
        assert r.success, (r.scenario, r.method, r.message)
        assert r.guard_events == 0 and r.guarded == frozenset()


def test_near_singular_lins_demand_joint_speeds_above_the_limits(irb1400):
    # Section 5's last paragraphs: near a singular via-point the iteration converges, but the joint
    # increments exceed what the actuators can do in one time step
    beside = irb1400.select(method="guarded", kinds=[ScenarioKind.BESIDE])
    assert [r.zero for r in beside] == list(sc.reachable_zeros(ri.IRB1400))
    for r in beside:
        assert r.success and r.joint_speed_ratio > 1 and r.guard_events == 0, r.scenario


def test_trajectories_are_the_records_solutions(irb1400):
    traj = irb1400.trajectories([ScenarioKind.THROUGH])
    assert list(traj) == [s.name for s in sc.of_kind(irb1400.scenarios, ScenarioKind.THROUGH)]
    for name, (theta0, res) in traj.items():
        assert np.array_equal(theta0, irb1400.scenario(name).theta_start)
        assert res is irb1400.record(name).trajectory


def test_failures_mark_every_kind_of_injected_problem(irb1400):
    through = irb1400.select(method="guarded", kinds=[ScenarioKind.THROUGH])[0]
    beside = irb1400.select(method="guarded", kinds=[ScenarioKind.BESIDE])[0]
    bound = irb1400.gripper_bound_mm
    cases = {
        sc.FailureReason.STOPPED: dataclasses.replace(through, success=False, status=sc.ik_status("diverged")),
        sc.FailureReason.GUARD_NOT_FIRED: dataclasses.replace(through, guarded=frozenset()),
        # a small multiple of the bound: loosening it would be caught
        sc.FailureReason.GRIPPER_ERROR: dataclasses.replace(through, max_gripper_error_mm=1.01 * bound),
    }
    for reason, bad in cases.items():
        records = tuple(bad if r is through else r for r in irb1400.records)
        res = dataclasses.replace(irb1400, records=records)
        assert [(f.where, f.what) for f in res.failures] == [(f"ik {res.robot.name}: {through.scenario}", reason.value)]
        assert through.scenario in str(res.failures[0]) and "irb1400" in str(res.failures[0])
        assert not res.ok
    # a plain failure and a BESIDE failure are not the suite's
    records = tuple(dataclasses.replace(r, success=False) if r is beside or r.method == "plain" else r
                    for r in irb1400.records)
    assert dataclasses.replace(irb1400, records=records).failures == ()


def test_status_is_ref_impl_ik_status(irb1400):
    enum = getattr(ik, "Status", None)
    for r in irb1400:
        if enum is not None:
            assert isinstance(r.status, enum)
        assert str(r.status) in {str(x) for x in r.trajectory.status} | {"converged"}


def test_joint_distance_hook_measures_against_any_nearest_solution(irb1400):
    r = irb1400.record("wrist: through θ'5 = 0")
    s = irb1400.scenario(r.scenario)
    d = sc.via_point_joint_distances(ri.IRB1400, s, r.trajectory, lambda robot, theta, T: theta + 0.01)
    theta = r.trajectory.theta
    assert d.shape == (len(s.poses),) and np.array_equal(d, np.max(np.abs(theta - (theta + 0.01)), axis=1))
    assert np.all(sc.via_point_joint_distances(ri.IRB1400, s, r.trajectory, lambda robot, theta, T: theta) == 0)
    home = irb1400.record("wrist: from the singular home (Fig. 4)", "plain")
    assert np.all(np.isnan(sc.via_point_joint_distances(
        ri.IRB1400, irb1400.scenario(home.scenario), home.trajectory, lambda robot, theta, T: theta)))
    with pytest.raises(ValueError, match="shape"):
        sc.via_point_joint_distances(ri.IRB1400, s, r.trajectory, lambda robot, theta, T: theta[:3])
    with pytest.raises(ValueError, match="via-points"):
        sc.via_point_joint_distances(ri.IRB1400, irb1400.scenario("random LIN 1"), r.trajectory,
                                     lambda robot, theta, T: theta)
    calls = []
    sc.joint_distances(irb1400, lambda robot, theta, T: calls.append((robot, T)) or theta)
    assert len(calls) == sum(int(np.sum(~np.isnan(x.trajectory.theta[:, 0]))) for x in irb1400)


# -- a small run: the result's accessors, the joint-distance hook, the report's assembly ---------

#: IRB-1400's singular home, its two THROUGH LINs and one random LIN, by the guarded and the plain
#: iteration (the plain one stops on the first three): every accessor has records to choose between.
HOME, WRIST_THROUGH, SHOULDER_THROUGH, RANDOM_1 = SMALL_SCENARIOS = (
    "wrist: from the singular home (Fig. 4)", "wrist: through θ'5 = 0", "shoulder: through Θ'3(1)** (Fig. 6)",
    "random LIN 1")
SMALL_METHODS = (sc.GUARDED, "plain")


@pytest.fixture(scope="module")
def small() -> sc.IKScenariosResult:
    by_name = _by_name("irb1400")
    scen = tuple(by_name[n] for n in SMALL_SCENARIOS)
    methods = {m: sc.METHODS[m] for m in SMALL_METHODS}
    records = tuple(r for s in scen for r in sc.run_scenario(ri.IRB1400, s, methods))
    return sc.IKScenariosResult(ri.IRB1400, sc.SCENARIO_SEED, scen, records)


def _pairs(records) -> list:
    return [(r.scenario, r.method) for r in records]


def test_a_result_gives_each_record_by_scenario_and_method(small):
    assert list(small) == list(small.records) and len(small) == len(SMALL_SCENARIOS) * len(SMALL_METHODS)
    assert _pairs(small) == [(s, m) for s in SMALL_SCENARIOS for m in SMALL_METHODS]
    for name in SMALL_SCENARIOS:
        assert small.scenario(name) is _by_name("irb1400")[name]
        assert small.record(name).method == sc.GUARDED and small.record(name).scenario == name
        for m in SMALL_METHODS:
            assert (small.record(name, m).scenario, small.record(name, m).method) == (name, m)
    with pytest.raises(KeyError, match="no record of scenario 'random LIN 1' by method 'svd'"):
        small.record(RANDOM_1, "svd")
    with pytest.raises(KeyError, match="no scenario named 'random LIN 2'"):
        small.scenario("random LIN 2")


def test_select_keeps_the_records_of_a_method_kinds_and_locus_in_order(small):
    g, p = SMALL_METHODS
    assert _pairs(small.select()) == _pairs(small)
    assert _pairs(small.select(method=p)) == [(s, p) for s in SMALL_SCENARIOS]
    assert _pairs(small.select(kinds=[ScenarioKind.THROUGH])) == [
        (WRIST_THROUGH, g), (WRIST_THROUGH, p), (SHOULDER_THROUGH, g), (SHOULDER_THROUGH, p)]
    assert _pairs(small.select(method=g, kinds=(k for k in (ScenarioKind.HOME, ScenarioKind.RANDOM)))) == [
        (HOME, g), (RANDOM_1, g)]
    assert _pairs(small.select(locus=Locus.WRIST)) == [(HOME, g), (HOME, p), (WRIST_THROUGH, g), (WRIST_THROUGH, p)]
    assert _pairs(small.select(method=p, kinds=[ScenarioKind.THROUGH], locus=Locus.SHOULDER)) == [(SHOULDER_THROUGH, p)]
    assert small.select(kinds=[ScenarioKind.BESIDE]) == [] and small.select(locus=Locus.ELBOW) == []


def test_trajectories_are_the_start_and_the_solution_of_one_method_on_the_kinds(small):
    traj = small.trajectories([ScenarioKind.THROUGH])
    assert list(traj) == [WRIST_THROUGH, SHOULDER_THROUGH]
    for name, (theta0, res) in traj.items():
        assert theta0 is small.scenario(name).theta_start and res is small.record(name).trajectory
    plain = small.trajectories([ScenarioKind.HOME, ScenarioKind.RANDOM], method="plain")
    assert list(plain) == [HOME, RANDOM_1]
    for name, (theta0, res) in plain.items():
        assert theta0 is small.scenario(name).theta_start and res is small.record(name, "plain").trajectory


def test_worst_gripper_error_is_the_largest_over_the_solved_singular_records(small):
    guarded = [small.record(n).max_gripper_error_mm for n in (HOME, WRIST_THROUGH, SHOULDER_THROUGH)]
    assert small.worst_gripper_error_mm() == max(guarded)
    # the plain iteration stops at the home's first via-point: it has no gripper error, and the
    # worst is that of the via-points it solved before stopping on the THROUGH LINs
    assert math.isnan(small.record(HOME, "plain").max_gripper_error_mm)
    assert small.worst_gripper_error_mm("plain") == max(
        small.record(n, "plain").max_gripper_error_mm for n in (WRIST_THROUGH, SHOULDER_THROUGH))
    assert math.isnan(small.worst_gripper_error_mm("svd"))          # no record of that method


def test_via_point_joint_distances_are_the_largest_joint_difference_to_the_given_solution(small):
    s, r = small.scenario(SHOULDER_THROUGH), small.record(SHOULDER_THROUGH, "plain")
    theta = r.trajectory.theta
    solved = ~np.isnan(theta[:, 0])
    assert 0 < solved.sum() < len(theta)              # the plain iteration stopped on the way
    calls = []

    def start(robot, q, T):                           # the LIN's start as every via-point's solution
        calls.append((robot, q, T))
        return list(s.theta_start)
    d = sc.via_point_joint_distances(ri.IRB1400, s, r.trajectory, start)
    assert d.shape == (len(s.poses),) and np.isnan(d[~solved]).all()
    assert d[solved].tolist() == [max(abs(a - b) for a, b in zip(q, s.theta_start)) for q in theta[solved]]
    # the hook is asked once per solved via-point, with the robot, the solution and the pose
    assert len(calls) == solved.sum() and all(robot is ri.IRB1400 for robot, _, _ in calls)
    for (_, q, T), k in zip(calls, np.flatnonzero(solved)):
        assert np.array_equal(q, theta[k]) and np.array_equal(T, s.poses[k]), k
    with pytest.raises(ValueError, match=re.escape("nearest must return θ' of shape (6,), got (3,)")):
        sc.via_point_joint_distances(ri.IRB1400, s, r.trajectory, lambda robot, q, T: q[:3])
    other = small.scenario(RANDOM_1)
    with pytest.raises(ValueError, match=re.escape(
            f"trajectory has {len(theta)} via-points, scenario 'random LIN 1' {len(other.poses)}")):
        sc.via_point_joint_distances(ri.IRB1400, other, r.trajectory, start)


def test_joint_distances_measure_every_record_against_its_own_scenario(small):
    robots = []

    def shifted(robot, q, T):                         # a "nearest solution" 0.01 rad away in θ'6
        robots.append(robot)
        return q + np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.01])
    dist = sc.joint_distances(small, shifted)
    assert list(dist) == _pairs(small)
    assert robots and all(robot is ri.IRB1400 for robot in robots)
    for r in small:
        expected = sc.via_point_joint_distances(ri.IRB1400, small.scenario(r.scenario), r.trajectory, shifted)
        assert np.array_equal(dist[(r.scenario, r.method)], expected, equal_nan=True), (r.scenario, r.method)


def test_the_ik_report_is_the_run_and_opws_truth_of_each_record(monkeypatch, small):
    # build_ik runs every scenario by every method (the report's run): here run_all gives the small run
    assert "opw" in lib.available()                   # a required dependency of the suite
    asked = []
    monkeypatch.setattr(sc, "run_all", lambda robot: asked.append(robot) or small)
    report = sc.build_ik(ri.IRB1400)
    assert asked == [ri.IRB1400] and report.scenarios is small
    assert repr(report.truth) == repr(truth.truth_rows(small)) and len(report.truth) == len(small)
    assert report.failures == small.failures
    # without OPW the report has no truth, and the same run
    monkeypatch.setattr(lib, "available", lambda: tuple(n for n in lib.REGISTRY if n != "opw"))
    report = sc.build_ik(ri.IRB1400)
    assert report.scenarios is small and report.truth is None


# -- every branch of the guards, exercised -------------------------------------------------------

def _witness(branch: GuardBranch) -> tuple[str, LocusZero]:
    """The first catalogue robot with a reachable zero of `branch`, and that zero."""
    for name, robot in CATALOGUE.items():
        for z in sc.reachable_zeros(robot):
            if z.branch is branch:
                return name, z
    raise AssertionError(f"no catalogue robot reaches {branch}")


def _dropping(branch: GuardBranch):
    """apply_guards without `branch`: the joint it would correct is left as it was."""
    real = _numpy.apply_guards

    def guards(robot, theta, previous_increment, previous_motion, delta3, delta5):
        corrected, names = real(robot, theta, previous_increment, previous_motion, delta3, delta5)
        kept = []
        for n in names:
            z = sc.zero_of_guard(robot, n, theta)
            if z.branch is branch:
                corrected[z.joint] = theta[z.joint]
            else:
                kept.append(n)
        return corrected, kept
    return guards


def _solve_logging_jacobians(monkeypatch, robot, s):
    """The guarded record of s and the guard offsets of every θ' at which ⁶J₆ was evaluated."""
    seen = []
    real = _numpy.jacobian

    def jacobian(robot_, theta):
        seen.append(sc.guard_offsets(robot_, theta))
        return real(robot_, theta)
    monkeypatch.setattr(_numpy, "jacobian", jacobian)
    record, = sc.run_scenario(robot, s, {sc.GUARDED: sc.METHODS[sc.GUARDED]})
    monkeypatch.setattr(_numpy, "jacobian", real)
    return record, np.array(seen)


@pytest.mark.parametrize("branch", list(GuardBranch), ids=[b.name.lower() for b in GuardBranch])
def test_every_guard_branch_is_needed_on_some_catalogue_robot(monkeypatch, branch):
    name, zero = _witness(branch)
    robot, scen = CATALOGUE[name], _by_name(name)
    lins = [scen[sc.scenario_name(k, zero)] for k in (ScenarioKind.FROM, ScenarioKind.THROUGH)]
    column = zero.locus.factor                        # guard_offsets are in the factors' order
    for s in lins:
        record, offsets = _solve_logging_jacobians(monkeypatch, robot, s)
        assert record.success, (name, s.name, record.message)
        assert sc.zero_of_guard(robot, branch.logged_as, s.singular_theta) == zero
        assert zero in record.guarded, (name, s.name)
        # the guards' promise: ⁶J₆ is never evaluated within Δθ'min of a zero (up to the
        # correction's own rounding)
        assert offsets.min() >= DELTA - root_atol_rad(), (name, s.name, offsets.min(axis=0))
    monkeypatch.setattr(_numpy, "apply_guards", _dropping(branch))
    dropped = [_solve_logging_jacobians(monkeypatch, robot, s) for s in lins]
    assert any(not record.success for record, _ in dropped), (name, branch, [r.message for r, _ in dropped])
    assert all(zero not in record.guarded for record, _ in dropped)
    # without the branch, ⁶J₆ is evaluated (much) closer than Δθ'min to the zero
    assert min(off[:, column].min() for _, off in dropped) < DELTA / 2


def test_every_guard_branch_has_a_witness_in_the_catalogue():
    witnesses = {b: _witness(b) for b in GuardBranch}
    assert witnesses[GuardBranch.THETA5_PI][0] == "fanuc_m10ia"        # its θ'5 range is ±189.6°
    assert {z.branch for _, z in witnesses.values()} == set(GuardBranch)


# -- every catalogue robot (long) ----------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def _guarded_run(name: str) -> sc.IKScenariosResult:
    return sc.run_all(CATALOGUE[name], methods={sc.GUARDED: sc.METHODS[sc.GUARDED]})


@pytest.mark.slow
@pytest.mark.parametrize("name", list(CATALOGUE))
def test_guarded_passes_every_required_lin_of_every_robot(name):
    res = _guarded_run(name)
    assert res.failures == (), [str(f) for f in res.failures]
    bound = sc.gripper_error_bound_mm(CATALOGUE[name])
    for r in res.singular():
        assert r.success and not r.limits_crossed and r.max_gripper_error_mm <= bound, r.scenario
        assert r.zero in r.guarded, r.scenario
        # every via-point within the limits: the solver checked each; the record confirms it
        assert np.all(ri.within_limits(CATALOGUE[name], r.trajectory.theta)), r.scenario
    for r in res.select(kinds=[ScenarioKind.RANDOM]):
        assert r.success and r.guard_events == 0, r.scenario


@pytest.mark.slow
def test_every_guard_branch_fires_on_the_catalogue():
    fired = {z.branch for name in CATALOGUE for r in _guarded_run(name).singular() for z in r.guarded}
    assert fired == set(GuardBranch)


@pytest.mark.slow
def test_the_same_seed_gives_the_same_records():
    a, b = _guarded_run("fanuc_m10ia"), sc.run_all(CATALOGUE["fanuc_m10ia"], methods={sc.GUARDED: sc.METHODS[sc.GUARDED]})
    assert [repr(r) for r in a] == [repr(r) for r in b]      # repr: exact floats, NaN equal to NaN
    for x, y in zip(a, b):
        assert np.array_equal(x.trajectory.theta, y.trajectory.theta, equal_nan=True)
