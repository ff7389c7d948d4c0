"""Robotics Toolbox (roboticstoolbox-python) against ref_impl: a DHRobot of every catalogue robot,
FK, jacobe against ⁶J₆ (3.15), jacob0 against the base-frame form, manipulability against |det| (4.1)
(crosscheck)."""
import dataclasses
import sys

import numpy as np
import pytest
import roboticstoolbox

import ref_impl as ri
from crosscheck.compare import engine as compare, samples
from crosscheck.ik import truth as ik_truth
from crosscheck import libraries as lib
from crosscheck.libraries import Capability, rtb
from crosscheck.ik import peers as P
from crosscheck.units import metres
from ref_impl import robots as rb
from ref_impl.tolerances import EPS, FK_ROT_ATOL, det_rounding_bound, jacobian_det_atol

from helpers import worst

from helpers import catalogue_params

CATALOGUE = rb.catalogue()
NAMES = list(CATALOGUE)
SIZES = {name: (samples.DEFAULT_N_RANDOM, samples.DEFAULT_N_BASE) if name == "irb1400" else (300, 2) for name in NAMES}


def _sets(name):
    n_random, n_base = SIZES[name]
    return ik_truth.sample_sets(CATALOGUE[name], n_random, samples.DEFAULT_SEED, n_base)


def base_frame_jacobian_atol(robot: ri.Robot) -> np.ndarray:
    """(6, 1) bound on |⁰J_lib − diag(R₆, R₆) ⁶J₆| entries, both evaluated in float64.  Each side is a
    rotation (entries within FK_ROT_ATOL, |R| ≤ 1) of a body Jacobian within the float64 entry bound
    (|entries| ≤ scale = reach [mm] or 1): a 3-term dot product moves by ≤ 3·FK_ROT_ATOL·scale +
    3·jac_atol + 3·(3·EPS)·scale; two such sides."""
    p = lib.get("rtb").reference_provider(robot)
    scale = np.array([[robot.reach_mm]] * 3 + [[1.0]] * 3)
    return 2 * (3 * (FK_ROT_ATOL + 3 * EPS) * scale + 3 * p.jac_atol)


def test_crosscheck_rtb_is_registered_as_an_fk_and_jacobian_library():
    assert "rtb" in lib.available()
    adapter = lib.get("rtb")
    assert isinstance(adapter, lib.Library)
    assert adapter.capabilities == {Capability.FK, Capability.JACOBIAN, Capability.PATH_IK}
    assert adapter.version() == adapter.versions()["roboticstoolbox-python"] == "1.5.0"
    assert [p.path for p in adapter.providers(ri.IRB1400)] == ["dh/jacobe", "ets/jacobe"]
    assert adapter.chain_providers("<robot/>", "tool0", None) == []
    assert "robot_descriptions" not in sys.modules         # the downloading loader is never imported


def test_crosscheck_rtb_dh_table_is_the_papers():
    m = rtb.dh_robot(ri.IRB1400)
    # the paper's IRB-1400 (Section 4) in metres, standard DH, θ2 = θ'2 + 90°
    assert [L.d for L in m.links] == [0.475, 0.0, 0.0, 0.72, 0.0, 0.085]
    assert [L.a for L in m.links] == [0.15, 0.6, 0.12, 0.0, 0.0, 0.0]
    assert np.allclose(np.degrees([L.alpha for L in m.links]), [90, 0, 90, -90, 90, 0], rtol=0, atol=1e-12)
    assert np.allclose(np.degrees([L.offset for L in m.links]), [0, 90, 0, 0, 0, 0], rtol=0, atol=1e-12)
    assert not m.mdh


@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_rtb_fk_jacobe_and_det_on_random_and_near_singular_sets(name):
    robot = CATALOGUE[name]
    for p in lib.get("rtb").providers(robot):
        for s in _sets(name):
            T, T_ref = p.fk(s.q), ri.forward_kinematics(robot, s.q)
            pos, rot = np.abs(T[:, :3, 3] - T_ref[:, :3, 3]), np.abs(T[:, :3, :3] - T_ref[:, :3, :3])
            assert pos.max() <= p.fk_atol_mm, f"{p.path}/{s.name}: {worst(pos)} mm"
            assert rot.max() <= p.fk_rot_atol, f"{p.path}/{s.name}: {worst(rot)}"
            J = p.jacobian(s.q)
            err = np.abs(J - ri.jacobian(robot, s.q))
            assert np.all(err <= p.jac_atol), f"{p.path}/{s.name}: {worst(err / p.jac_atol)} of the bound"
            det41 = ri.jacobian_det(robot, s.q)
            atol = det_rounding_bound(J, p.jac_atol) + jacobian_det_atol(robot, ri.singular_factors(robot, s.q))
            ratio = np.abs(np.abs(np.linalg.det(J)) - np.abs(det41)) / atol
            assert ratio.max() <= 1.0, f"{p.path}/{s.name}: |det| {worst(ratio)} of the bound"


@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_rtb_jacob0_is_the_base_frame_form(name):
    robot = CATALOGUE[name]
    atol = base_frame_jacobian_atol(robot)
    for m in rtb.models(robot):
        for s in _sets(name)[:4]:
            R = ri.forward_kinematics(robot, s.q)[:, :3, :3]
            J6 = ri.jacobian(robot, s.q)
            J0_ref = np.concatenate([R @ J6[:, :3], R @ J6[:, 3:]], axis=1)
            err = np.abs(rtb.jacob0(m, s.q) - J0_ref)
            assert np.all(err <= atol), f"{m.path}/{s.name}: {worst(err / atol)} of the bound"


@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_rtb_manipulability_is_abs_det(name):
    robot = CATALOGUE[name]
    m = rtb.models(robot)[1]                              # manipulability takes ⁰J from the ETS path
    atol_entries = base_frame_jacobian_atol(robot) / 2    # one side: the toolbox's ⁰J against the exact one
    for s in _sets(name):
        w = rtb.manipulability(m, s.q)
        det41 = ri.jacobian_det(robot, s.q)
        atol = (det_rounding_bound(rtb.jacob0(m, s.q), atol_entries)
                + jacobian_det_atol(robot, ri.singular_factors(robot, s.q)))
        ratio = np.abs(w - np.abs(det41)) / atol
        assert ratio.max() <= 1.0, f"{s.name}: {worst(ratio)} of the bound"


@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_rtb_in_the_engine(name):
    n_random, n_base = SIZES[name]
    result = compare.run(CATALOGUE[name], n_random=n_random, n_base=n_base, libraries=("rtb",))
    assert {r.path for r in result.records} == {"dh/jacobe", "ets/jacobe"}
    assert {r.sample_set for r in result.records} >= {"random", "wrist", "elbow(1)", "elbow(2)", "shoulder(1)",
                                                      "shoulder(2)", "wrist+elbow(1)", "wrist+shoulder(1)"}
    assert result.ok, result.failures


def _wrong(robot: ri.Robot, link: int, **changes):
    m = rtb.dh_robot(robot)
    for k, v in changes.items():
        setattr(m.links[link], k, v(getattr(m.links[link], k)))
    return m


#: Wrong DH models: a link's twist with the wrong sign, a length with the wrong sign, θ2's 90° lost.
WRONG = {
    "alpha4 = +90°": (3, {"alpha": lambda a: -a}),
    "a3 = −l3": (2, {"a": lambda a: -a}),
    "d6 = −λ6": (5, {"d": lambda d: -d}),
    "no θ2 offset": (1, {"offset": lambda o: 0.0}),
}


@pytest.mark.parametrize("wrong", list(WRONG))
@pytest.mark.parametrize("name", catalogue_params(NAMES))
def test_crosscheck_rtb_wrong_dh_model_is_caught(name, wrong, rng):
    robot = CATALOGUE[name]
    link, changes = WRONG[wrong]
    bad = rtb.Model("dh", _wrong(robot, link, **changes))
    if wrong == "a3 = −l3" and robot.l3 == 0.0:
        assert bad.robot.links[2].a == 0.0                # −0 = 0: no change where l3 = 0 (Stäubli RX160)
        return
    q = samples.uniform_within_limits(robot, 50, rng)
    p = lib.get("rtb").reference_provider(robot)
    fk_err = np.abs(rtb.forward_kinematics(bad, q) - ri.forward_kinematics(robot, q))
    jac_err = np.abs(rtb.jacobe(bad, q) - ri.jacobian(robot, q))
    assert fk_err[:, :3, 3].max() > p.fk_atol_mm or fk_err[:, :3, :3].max() > p.fk_rot_atol
    assert np.any(jac_err > p.jac_atol)


def test_crosscheck_rtb_batched_shapes(rng):
    m = rtb.models(ri.IRB1400)[0]
    q = samples.uniform_within_limits(ri.IRB1400, 6, rng).reshape(2, 3, 6)
    assert rtb.forward_kinematics(m, q).shape == (2, 3, 4, 4)
    assert rtb.jacobe(m, q).shape == rtb.jacob0(m, q).shape == (2, 3, 6, 6)
    assert rtb.manipulability(m, q).shape == (2, 3)
    assert rtb.manipulability(m, q[0, 0]).shape == ()
    np.testing.assert_array_equal(rtb.jacobe(m, q)[1, 2], rtb.jacobe(m, q[1, 2]))
    for model in rtb.models(ri.IRB1400):                       # no configuration: an empty stack of each
        assert rtb.jacob0(model, np.zeros((0, 6))).shape == rtb.jacobe(model, np.zeros((0, 6))).shape == (0, 6, 6)


def test_crosscheck_rtb_each_model_path_calls_its_own_jacob0(monkeypatch):
    """The "dh" model's base-frame Jacobian is DHRobot.jacob0, the "ets" model's ETS.jacob0: each
    record exercises the implementation its path names."""
    calls = []
    for m in rtb.models(ri.IRB1400):
        own = m.robot.jacob0 if m.path == "dh" else m.ets.jacob0
        monkeypatch.setattr(m.robot if m.path == "dh" else m.ets, "jacob0",
                            lambda qk, own=own, path=m.path: calls.append(path) or own(qk))
        rtb.jacob0(m, np.zeros((2, 6)))
    assert calls == [m.path for m in rtb.models(ri.IRB1400) for _ in range(2)] and set(calls) == {"dh", "ets"}


def test_crosscheck_rtb_rejects_bad_input():
    m = rtb.models(ri.IRB1400)[0]
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 6\)"):
        rtb.forward_kinematics(m, np.zeros(7))
    with pytest.raises(TypeError, match="q must be a real array"):
        rtb.jacobe(m, "q")
    with pytest.raises(ValueError, match="q must be finite"):
        rtb.manipulability(m, [0, np.inf, 0, 0, 0, 0])
    with pytest.raises(TypeError, match="Robotics Toolbox DH model"):
        rtb.dh_robot(dataclasses.asdict(ri.IRB1400))
    with pytest.raises(ValueError, match="path must be one of"):
        rtb.Model("urdf", m.robot)


#: A regular configuration of IRB-1400 (every factor of (4.1) far from 0) and a step to a nearby pose.
Q_REGULAR = np.array([0.3, -0.4, 0.5, 0.7, -0.9, 0.4])
STEP = np.array([0.01, -0.02, 0.015, -0.01, 0.02, 0.01])


def _tol_E(tol_mm, tol_rad) -> float:
    """½|e|² < ½·min(tol_mm [→ m], tol_rad)² ⇔ |e| < min(...): both errors within their tolerance."""
    return 0.5 * min(float(metres(tol_mm)), tol_rad) ** 2


@pytest.mark.parametrize("tol_mm, tol_rad", [(P.TOL_MM, 1.0), (1.0, 1e-6)], ids=["mm_decides", "rad_decides"])
def test_crosscheck_rtb_path_ik_hands_its_documented_settings_to_ikine_LM(monkeypatch, tol_mm, tol_rad):
    calls = []
    own = roboticstoolbox.ETS.ikine_LM

    def spy(self, Tep, **kwargs):
        calls.append(kwargs)
        return own(self, Tep, **kwargs)

    monkeypatch.setattr(roboticstoolbox.ETS, "ikine_LM", spy)
    T = ri.forward_kinematics(ri.IRB1400, Q_REGULAR + STEP)
    for peer in rtb.path_ik(ri.IRB1400, tol_mm, tol_rad):
        assert peer.solve(Q_REGULAR[None], T[None]).success.tolist() == [True], peer.method
    assert [(c["method"], c["k"]) for c in calls] == list(rtb.LM_GAINS.items())
    for c in calls:
        assert np.array_equal(c["q0"], Q_REGULAR)                      # warm-started from the previous solution
        assert (c["ilimit"], c["slimit"], c["seed"]) == (rtb.LM_ILIMIT, rtb.LM_SLIMIT, rtb.LM_SEED)
        assert c["tol"] == _tol_E(tol_mm, tol_rad)


def test_crosscheck_rtb_path_ik_gives_up_on_an_unreachable_pose_the_same_way_every_time():
    """Every search runs its ilimit iterations, the restarts are seeded: the same answer twice."""
    robot = ri.IRB1400
    far = ri.forward_kinematics(robot, Q_REGULAR)
    far[:3, 3] = [2 * robot.reach_mm, 0.0, 0.0]                      # beyond the reach
    for peer in rtb.path_ik(robot, P.TOL_MM, P.TOL_RAD):
        first, again = (peer.solve(Q_REGULAR[None], far[None]) for _ in range(2))
        assert first.success.dtype == bool and first.success.tolist() == [False], peer.method
        assert first.iterations.dtype == np.int64 and first.iterations.tolist() == [rtb.LM_SLIMIT * rtb.LM_ILIMIT]
        np.testing.assert_array_equal(first.theta, again.theta, err_msg=peer.method)


def test_crosscheck_rtb_path_ik_prints_each_methods_settings():
    peers = rtb.path_ik(ri.IRB1400, P.TOL_MM, P.TOL_RAD)
    assert [p.method for p in peers] == [f"ikine_LM {method}" for method in rtb.LM_GAINS]
    for peer, (method, k) in zip(peers, rtb.LM_GAINS.items()):
        assert peer.library == "rtb" and peer.iterative
        for piece in (f"method {method!r}", f"k = {k:g}", f"ilimit {rtb.LM_ILIMIT}", f"slimit {rtb.LM_SLIMIT}",
                      f"seed {rtb.LM_SEED}", "joint limits enforced",
                      f"E = ½|e|² < {_tol_E(P.TOL_MM, P.TOL_RAD):.2g}"):
            assert piece in peer.settings, (peer.method, piece)
