"""Section 5's claim, tested on LINs through and near the singular configurations of IRB-1400."""
import numpy as np
import pytest

import ref_impl as ri
from crosscheck import ik_scenarios as sc
from crosscheck.paper import SECTION4
from ref_impl import ik
from ref_impl.tolerances import FK_ROT_ATOL, fk_atol_mm

SINGULAR = ("wrist: from the singular home (Fig. 4)", "wrist: through θ'5 = 0", "shoulder: through Θ'3(1)** (Fig. 6)")


@pytest.fixture(scope="module")
def records():
    return {(r.scenario, r.method): r for r in sc.run_all(ri.IRB1400)}


def test_scenarios_pass_through_the_singular_via_point():
    through = [s for s in sc.scenarios(ri.IRB1400) if s.singular_via_point is not None]
    assert [s.name for s in through] == list(SINGULAR[1:])
    for s in through:
        # the singular pose is a via-point of the LIN, to the start's IK tolerance (the LIN starts at
        # FK(θ'start), which solves the shifted pose to tol) and the interpolation's rounding
        T, Ts = s.poses[s.singular_via_point], s.singular_pose
        assert np.abs(T[:3, 3] - Ts[:3, 3]).max() <= ik.DEFAULTS["tol_mm"] + fk_atol_mm(ri.IRB1400), s.name
        assert np.abs(T[:3, :3] - Ts[:3, :3]).max() <= ik.DEFAULTS["tol_rad"] + FK_ROT_ATOL, s.name
    start = sc.scenarios(ri.IRB1400)[0]
    assert ri.jacobian_det(ri.IRB1400, start.theta_start) == 0.0


@pytest.mark.parametrize("scenario", SINGULAR)
def test_guarded_solver_passes_every_singular_lin(records, scenario):
    r = records[(scenario, "guarded")]
    assert r.success, r.message
    assert r.guard_events >= 1


def test_plain_solver_stops_where_the_jacobian_is_exactly_singular(records):
    r = records[(SINGULAR[0], "plain")]
    assert not r.success and r.status == "singular" and "LinAlgError" in r.message


@pytest.mark.parametrize("scenario", SINGULAR)
def test_guard_error_within_the_papers_bound_and_a_robots_accuracy(records, scenario):
    r = records[(scenario, "guarded")]
    delta = ri.minimal_increment()
    bound_mm, _ = ik.guard_error_bound(ri.IRB1400.with_gripper(sc.GRIPPER_LAMBDA7_MM), delta, delta)
    assert r.max_gripper_error_mm <= bound_mm
    assert r.max_gripper_error_mm <= SECTION4["gripper_bound_sum"].value
    assert r.max_gripper_error_mm <= SECTION4["typical_accuracy"].value


def test_random_lins_succeed_for_every_method(records):
    for (scenario, method), r in records.items():
        if scenario.startswith("random"):
            assert r.success, (scenario, method, r.message)
            assert r.guard_events == 0


def test_near_singular_lins_demand_joint_speeds_above_the_limits(records):
    # Section 5's last paragraphs: near a singular via-point the iteration converges, but the joint
    # increments exceed what the actuators can do in one time step
    for scenario in ("wrist: 1 mm beside θ'5 = 0", "shoulder: 1 mm beside Θ'3(1)**"):
        r = records[(scenario, "guarded")]
        assert r.success and r.joint_speed_ratio > 1 and r.guard_events == 0


def test_records_cover_every_scenario_and_method(records):
    names = {s.name for s in sc.scenarios(ri.IRB1400)}
    assert {k[0] for k in records} == names and {k[1] for k in records} == set(sc.METHODS)
    assert len(names) == 5 + sc.N_RANDOM_LINS
