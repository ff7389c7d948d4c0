"""crosscheck.ik.feasibility and the LINs it admits: OPW's analytic branches followed from a LIN's
start describe every path an iteration may take (so LIN_LIMIT_MARGIN bounds what the guarded
iteration can add), a margin is signed and names its joint and via-point, and a LIN about a zero is
judged only if it is feasible on every such path."""
import dataclasses
import functools
import math

import numpy as np
import pytest

from crosscheck.ik import feasibility as fz
from crosscheck.ik import scenarios as sc
from crosscheck.ik.scenarios import Locus, ScenarioKind
from crosscheck.verify import corpus
from crosscheck import verify as vf
from ref_impl import ik
from ref_impl import robots as rb

CATALOGUE = rb.catalogue()
#: Catalogue robots with both elbow zeros and tight limits, and the public robot on whose elbow LIN the
#: nearest-branch rule alone lost the branch the iteration takes (θ'6 left its limit on it).
ELBOW_ROBOTS = ("fanuc_m10ia", "fanuc_lrmate200ic")
PUBLIC_ELBOW_ROBOT = "fanuc_m16ib20"


@functools.lru_cache(maxsize=None)
def _public_robot(rid: str):
    (entry,) = [e for e in corpus.load_manifest() if e.id == rid]
    source = vf.load(entry.file, package_paths=entry.package_paths)
    return vf.classify_source(source, entry.base, entry.tip)[1].robot


def _robot(name: str):
    return CATALOGUE[name] if name in CATALOGUE else _public_robot(name)


def _judged(robot) -> list:
    return [s for s in sc.plan(robot).scenarios if s.kind.required]


def _departure(robot, s) -> float:
    """max over via-points of the guarded iteration's distance [rad] (max over joints) to the nearest
    of the analytic paths `feasibility.follow` gives for the scenario (the singular via-point of a
    THROUGH LIN, fixed by the design, excluded)."""
    paths = fz.follow(s.theta_start, fz.branches(robot, s.poses), sc.following(s))
    res = ik.solve_trajectory(robot, s.theta_start, s.poses, method="guarded")
    assert res.success, (s.name, res.message)
    d = np.min([np.max(np.abs(res.theta - p.theta), axis=1) for p in paths], axis=0)
    if s.singular_via_point is not None:
        d[s.singular_via_point] = 0.0
    return float(d.max())


@pytest.mark.parametrize("name", ELBOW_ROBOTS + (PUBLIC_ELBOW_ROBOT,))
def test_the_guarded_iteration_stays_within_the_margin_of_an_analytic_path(name):
    """LIN_LIMIT_MARGIN's derivation: on every judged LIN the iteration's θ' is, at every via-point,
    within LIN_LIMIT_MARGIN of one of the paths the feasibility test follows."""
    robot = _robot(name)
    worst = {s.name: _departure(robot, s) for s in _judged(robot)}
    assert max(worst.values()) < sc.LIN_LIMIT_MARGIN, worst


def test_an_elbow_lin_is_followed_on_both_elbow_branches_each_keeping_its_bit():
    robot = CATALOGUE["fanuc_m10ia"]
    s = {x.name: x for x in _judged(robot)}["elbow: from Θ'3*"]
    paths = fz.follow(s.theta_start, fz.branches(robot, s.poses), sc.following(s))
    assert len(paths) == 2 and all(p.reachable for p in paths)
    B = fz.branches(robot, s.poses)
    for p in paths:        # the slot of each via-point: the branch it equals
        slots = [int(np.argmin(np.max(np.abs(np.remainder(B[k] - p.theta[k] + np.pi, 2 * np.pi) - np.pi), axis=1)))
                 for k in range(len(s.poses))]
        elbow = {int(fz.opw.SLOT_LABELS[k, fz.opw.ELBOW_BIT]) for k in slots}
        assert len(elbow) == 1
    assert not np.allclose(paths[0].theta, paths[1].theta)


def test_a_margin_is_signed_and_names_the_joint_and_via_point():
    robot = CATALOGUE["irb1400"]
    s = {x.name: x for x in _judged(robot)}["random LIN 1"]
    m = sc.limit_margin(robot, s)
    assert m.margin >= sc.LIN_LIMIT_MARGIN and sc.feasible(robot, s)
    path = fz.follow(s.theta_start, fz.branches(robot, s.poses))[0].theta
    j = m.joint
    k = m.via_point
    q = s.theta_start if k < 0 else path[k]
    lo, hi = robot.limits[j]
    assert min(q[j] - lo, hi - q[j]) == pytest.approx(m.margin, abs=0)
    # the same LIN with that joint's limit moved inside the path by 0.1 rad: outside by 0.1 rad, there
    limits = list(robot.limits)
    limits[j] = (lo, q[j] - 0.1) if hi - q[j] == m.margin else (q[j] + 0.1, hi)
    tight = dataclasses.replace(robot, limits=tuple(limits))
    mt = sc.limit_margin(tight, s)
    assert mt.margin == pytest.approx(-0.1, abs=1e-12) and (mt.joint, mt.via_point) == (j, k)
    assert not sc.feasible(tight, s) and fz.JOINT_NAMES[j] in mt.where()


def test_a_through_lins_margin_takes_the_designed_configuration_at_its_singular_via_point():
    """At the via-point on θ'5 = 0 OPW determines only θ'4 + θ'6: the margin of IRB-1400's THROUGH LIN
    is that of its start and of the path that takes the configuration it was designed through there
    and OPW's continuous branches elsewhere (`scenarios.following`), computed here from the joint values."""
    robot = CATALOGUE["irb1400"]
    s = {x.name: x for x in _judged(robot)}["wrist: through θ'5 = 0"]
    how = sc.following(s)
    k = s.singular_via_point
    assert how.skip == {k} and set(how.fixed) == {k}
    (path,) = fz.follow(s.theta_start, fz.branches(robot, s.poses), how)
    assert np.array_equal(path.theta[k], s.singular_theta)
    q = np.vstack([s.theta_start, path.theta])       # row 0: the start (via_point −1)
    lim = robot.limits_array
    m = np.minimum(q - lim[:, 0], lim[:, 1] - q)
    row, joint = np.unravel_index(int(np.argmin(m)), m.shape)
    expected = fz.LimitMargin(float(m[row, joint]), int(row) - 1, int(joint))
    assert fz.lin_margin(robot, s.theta_start, s.poses, how) == expected
    assert sc.limit_margin(robot, s) == expected and expected.margin >= sc.LIN_LIMIT_MARGIN


def test_a_pose_out_of_reach_makes_the_lin_infeasible():
    robot = CATALOGUE["irb1400"]
    s = {x.name: x for x in _judged(robot)}["random LIN 1"]
    far = s.poses.copy()
    far[-3:, :3, 3] *= 10.0                           # ten times the reach
    m = fz.lin_margin(robot, s.theta_start, far)
    assert m.margin == -math.inf and m.unreachable_at == len(far) - 3 and "out of reach" in m.where()


@pytest.mark.parametrize("name", ELBOW_ROBOTS)
def test_every_judged_catalogue_lin_is_feasible(name):
    robot = CATALOGUE[name]
    assert all(sc.feasible(robot, s) for s in _judged(robot))


def test_a_zero_without_a_feasible_lin_is_left_out_with_the_reason():
    """IRB 1600 reaches Θ'3(2)** only with θ'2 within 1.5° of its upper limit, closer than END_MARGIN:
    no LIN is designed about it, the message says where it lies; the other zeros keep their LINs."""
    robot = _public_robot("abb_irb1600_6_12")
    p = sc.plan(robot)
    assert [(u.zero.locus, u.zero.root) for u in p.undesigned] == [(Locus.SHOULDER, 2)]
    reason = p.undesigned[0].reason
    assert "[61.5°, 63.0°]" in reason and "FREE_JOINT_MARGIN" in reason and "END_MARGIN" in reason
    assert {s.zero for s in p.scenarios if s.kind is ScenarioKind.THROUGH} == \
        {z for z in sc.reachable_zeros(robot) if z != p.undesigned[0].zero}
    with pytest.raises(sc.DesignError, match=r"Θ'3\(2\)\*\*"):
        sc.scenarios(robot)


def test_a_zero_reached_only_near_a_limit_gets_its_lin_from_the_second_stage():
    """IRB 4400L reaches Θ'3(2)** only for θ'2 in [−95°, −82.5°] (its lower limit −95°): no draw
    FREE_JOINT_MARGIN inside the limits lies there, the second stage draws θ'2 in that band, and the
    LINs it gives keep LIN_LIMIT_MARGIN inside the limits on OPW's branches."""
    robot = _public_robot("abb_irb4400l_30_243")
    zero = next(z for z in sc.reachable_zeros(robot) if (z.locus, z.root) == (Locus.SHOULDER, 2))
    d = sc.design(robot, zero)
    lo = robot.limits[1][0]
    assert lo + sc.END_MARGIN <= d.q_s[1] < lo + sc.FREE_JOINT_MARGIN
    assert math.radians(-95.0) <= d.q_s[1] <= math.radians(-82.5)
    through = [s for s in sc.plan(robot).scenarios if s.zero == zero]
    assert {s.kind for s in through} >= {ScenarioKind.FROM, ScenarioKind.THROUGH}
    assert all(sc.feasible(robot, s) for s in through if s.kind is not ScenarioKind.BESIDE)


@pytest.mark.parametrize("margin, other, ok", [
    (sc.LIN_LIMIT_MARGIN, sc.OTHER_LOCI_MIN, True),            # exactly at both bounds: feasible
    (0.5 * sc.LIN_LIMIT_MARGIN, 1.0, False),                    # inside the limits, but within the margin
    (math.radians(0.25), 1.0, False),                           # 0.25°: half of LIN_LIMIT_MARGIN = 0.5°
    (1.0, 0.01, False),                                         # half of OTHER_LOCI_MIN = 0.02 from another locus
    (1.0, -math.inf, False),                                    # no via-point to measure
])
def test_a_lin_is_feasible_only_with_the_margin_to_the_limits_and_to_the_other_loci(margin, other, ok):
    assert sc.Feasibility(fz.LimitMargin(margin, 3, 1), other).ok is ok


@pytest.mark.parametrize("margin, text", [
    (fz.LimitMargin(0.1, -1, 0), "θ'1 at the start"), (fz.LimitMargin(-0.2, 0, 5), "θ'6 at via-point 0"),
    (fz.LimitMargin(0.05, 17, 2), "θ'3 at via-point 17"),
    (fz.LimitMargin(-math.inf, 4, 0, 4), "via-point 4 is out of reach"),
    (fz.LimitMargin(-math.inf, 0, 0, 0), "via-point 0 is out of reach"),
])
def test_a_limit_margin_says_which_joint_and_which_via_point_or_where_the_lin_leaves_the_reach(margin, text):
    assert margin.where() == text
