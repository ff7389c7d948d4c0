"""crosscheck.libraries: the registry and the protocol every adapter satisfies, the error naming a
library that cannot read a description, and the PATH_IK of Pinocchio (the CLIK of its example) and of
pytorch-kinematics (PseudoInverseIK) with the settings they are run and reported with (crosscheck)."""
import inspect
import re

import numpy as np
import pinocchio as pin
import pytest
import pytorch_kinematics as pk

import ref_impl as ri
from crosscheck import libraries
from crosscheck.compare import samples
from crosscheck.ik import peers as P
from crosscheck.libraries import Capability, Library
from crosscheck.libraries import pinocchio as pa
from crosscheck.libraries import pytorch_kinematics as pka
from crosscheck.defaults import DEFAULT_SEED
from crosscheck.tolerances import float32_origin_bounds, float64_bounds
from crosscheck.units import MM_PER_M, pose_to_metres
from crosscheck.urdf import END_FRAME, parse_serial_chain, urdf_from_robot
from ref_impl.tolerances import FK_ROT_ATOL, fk_atol_mm

IRB = ri.IRB1400
#: A regular configuration of IRB-1400 (every factor of (4.1) far from 0) and a step to a nearby pose.
Q_REGULAR = np.array([0.3, -0.4, 0.5, 0.7, -0.9, 0.4])
STEP = np.array([0.01, -0.02, 0.015, -0.01, 0.02, 0.01])


def test_crosscheck_registry_lists_the_installed_libraries():
    assert set(libraries.available()) <= set(libraries.names())
    # Pinocchio and pytorch-kinematics are required dependencies of the suite: never skipped
    assert {"pinocchio", "pytorch_kinematics"} <= set(libraries.available())


@pytest.mark.parametrize("name", libraries.available())
def test_crosscheck_every_adapter_satisfies_the_protocol(name):
    adapter = libraries.get(name)
    assert isinstance(adapter, Library) and adapter.name == name and libraries.get(name) is adapter
    assert adapter.version() and all(v for v in adapter.versions().values())
    assert Capability.FK in adapter.capabilities
    provs = adapter.providers(ri.IRB1400)
    assert provs and all(p.library == name for p in provs)
    q = np.zeros((2, 6))
    for p in provs:
        assert p.fk(q).shape == (2, 4, 4)
        assert p.bounds.fk_atol_mm > 0 and p.jac_atol.shape == (6, 1)
        if p.jacobian is not None:
            assert p.jacobian(q).shape == (2, 6, 6)
    ref = adapter.reference_provider(ri.IRB1400)
    assert not ref.bounds.float32_origins
    if Capability.URDF in adapter.capabilities:
        urdf = urdf_from_robot(ri.IRB1400)
        assert adapter.chain_providers(urdf, END_FRAME, parse_serial_chain(urdf, END_FRAME))


def test_crosscheck_registry_rejects_bad_names():
    with pytest.raises(ValueError, match="unknown library 'kdl'"):
        libraries.get("kdl")
    with pytest.raises(TypeError, match="library name"):
        libraries.get(None)
    with pytest.raises(ValueError, match="at least one library"):
        libraries.check_names(())
    with pytest.raises(ValueError, match="must not repeat"):
        libraries.check_names(("pinocchio", "pinocchio"))
    with pytest.raises(TypeError, match="sequence of library names"):
        libraries.check_names("pinocchio")
    with pytest.raises(ValueError, match="libraries must be among"):
        libraries.check_names(("pinocchio", ""))


def test_crosscheck_an_uninstalled_library_names_its_package(monkeypatch):
    monkeypatch.setitem(libraries.REGISTRY, "ghost", "crosscheck.libraries.ghost")
    monkeypatch.setitem(libraries.REQUIRES, "ghost", "a_package_that_is_not_installed")
    assert "ghost" not in libraries.available()
    with pytest.raises(ModuleNotFoundError, match="a_package_that_is_not_installed"):
        libraries.get("ghost")


@pytest.mark.parametrize("end_link", ["link6", "root", "tool0"])
def test_crosscheck_pytorch_kinematics_float64_chain_takes_any_end_link_name(end_link):
    """The frames the float64 chain makes up never take the file's tip name (Kawasaki's tip is link6)."""
    from crosscheck.libraries import pytorch_kinematics as pka
    urdf = urdf_from_robot(ri.IRB1400).replace('"link', '"body').replace('"frame6"', f'"{end_link}"')
    chain = parse_serial_chain(urdf, end_link)
    c = pka.chain_from_placements(chain.placements, chain.axes, chain.tip, end_link)
    q = np.random.default_rng(DEFAULT_SEED).uniform(-1, 1, (20, 6))
    both_float64 = 2 * float64_bounds(chain.reach_mm).fk_atol_mm
    assert np.abs(pka.forward_kinematics(c, q) - chain.forward_kinematics(q))[:, :3, 3].max() <= both_float64


def _rotation_error(R, R_req) -> float:
    """|vee(skew(R_reqᵀR))|: sin of the angle between them (accurate near 0, unlike acos)."""
    W = R_req.T @ R
    return float(np.linalg.norm([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2)


def test_crosscheck_an_unreadable_description_names_the_library_and_its_message_on_one_line():
    exc = libraries.UnreadableDescription("pinocchio", "Error in\n  joint 'j1':\tbad axis ")
    assert (exc.library, exc.message) == ("pinocchio", "Error in joint 'j1': bad axis")
    assert str(exc) == "pinocchio could not read the description: Error in joint 'j1': bad axis"
    silent = libraries.UnreadableDescription("pinocchio", " \n")       # a library that says nothing
    assert silent.message == "no message"
    assert str(silent) == "pinocchio could not read the description: no message"


def test_crosscheck_pytorch_kinematics_names_itself_and_its_parsers_error_for_a_tip_it_cannot_find():
    urdf = urdf_from_robot(IRB)
    with pytest.raises(libraries.UnreadableDescription) as info:
        pka.LIBRARY.chain_providers(urdf, "no_such_link", parse_serial_chain(urdf, END_FRAME))
    assert (info.value.library, info.value.message) == ("pytorch_kinematics", "KeyError: 'no_such_link'")
    assert str(info.value) == "pytorch_kinematics could not read the description: KeyError: 'no_such_link'"


def test_crosscheck_pytorch_kinematics_builds_both_chains_of_a_robot(rng):
    """The library's URDF parser (float32 origins) and the exact float64 build, each within its bound."""
    parsed = parse_serial_chain(urdf_from_robot(IRB), END_FRAME)
    bounds = {"urdf": float32_origin_bounds(parsed.rpy, parsed.xyz, IRB.reach_mm),
              "exact": float64_bounds(IRB.reach_mm)}
    q = samples.uniform_within_limits(IRB, 20, rng)
    built = pka.chains(IRB)
    assert [c.path for c in built] == ["urdf", "exact"]
    for c in built:
        err = np.abs(pka.forward_kinematics(c, q) - ri.forward_kinematics(IRB, q))
        assert err[:, :3, 3].max() <= bounds[c.path].fk_atol_mm, c.path
        assert err[:, :3, :3].max() <= bounds[c.path].fk_rot_atol, c.path


# -- Pinocchio's CLIK -------------------------------------------------------------------------------

#: A damping far above every eigenvalue of JJᵀ (m and rad: at most about (reach in m)² + 1 ≈ 4 for
#: IRB-1400): the damped step becomes a short gradient step, DT·Jᵀerr/damp.
HEAVY_DAMP = 1e3


def _log6_norm(m: pa.Model, q, T_mm) -> float:
    """‖log6(oMf⁻¹·oMdes)‖ [m, rad]: the error the CLIK loop drives below eps."""
    Tm = pose_to_metres(T_mm)
    pin.framesForwardKinematics(m.model, m.data, np.asarray(q, dtype=np.float64))
    return float(np.linalg.norm(pin.log(m.data.oMf[m.frame_id].actInv(pin.SE3(Tm[:3, :3], Tm[:3, 3]))).vector))


def test_crosscheck_pinocchio_clik_takes_integer_angles_and_answers_in_float64():
    q, ok, iterations = pa.clik(pa.model_from_dh(IRB), [0] * 6, ri.forward_kinematics(IRB, np.zeros(6)))
    assert (ok, iterations) == (True, 0)
    assert q.dtype == np.float64 and np.array_equal(q, np.zeros(6))


def test_crosscheck_pinocchio_clik_drives_the_tip_frame_of_the_urdf_model_too():
    """The loop's Jacobian is the one of `m`'s frame: on the URDF model frame 6 is not Pinocchio's frame 1."""
    m = pa.models(IRB)[1]
    assert m.path == "urdf" and m.frame_id != pa.model_from_dh(IRB).frame_id
    T = ri.forward_kinematics(IRB, Q_REGULAR + STEP)
    q, ok, iterations = pa.clik(m, Q_REGULAR, T)
    assert ok and 0 < iterations < pa.CLIK_IT_MAX
    X = ri.forward_kinematics(IRB, q)
    # ‖log6‖ < eps [m, rad]: the position within eps metres and the angle within eps, ×2 for first order
    assert np.linalg.norm(X[:3, 3] - T[:3, 3]) <= 2 * pa.CLIK_EPS * MM_PER_M
    assert _rotation_error(X[:3, :3], T[:3, :3]) <= 2 * pa.CLIK_EPS


def test_crosscheck_pinocchio_clik_damped_step_goes_downhill_and_shortens_with_the_damping():
    m = pa.model_from_dh(IRB)
    T = ri.forward_kinematics(IRB, Q_REGULAR + STEP)
    before = _log6_norm(m, Q_REGULAR, T)
    lengths = []
    for damp in (pa.CLIK_DAMP, HEAVY_DAMP):
        q, ok, iterations = pa.clik(m, Q_REGULAR, T, it_max=1, damp=damp)
        assert (ok, iterations) == (False, 1)
        assert _log6_norm(m, q, T) < before, f"damp = {damp:g}: the step moved away from the target"
        lengths.append(np.linalg.norm(q - Q_REGULAR))
    assert lengths[1] < lengths[0]


def test_crosscheck_pinocchio_path_ik_reports_a_via_point_already_reached_as_solved_in_no_iterations():
    peer, = pa.path_ik(IRB, P.TOL_MM, P.TOL_RAD)
    starts = np.stack([Q_REGULAR, Q_REGULAR + 0.2])
    T = ri.forward_kinematics(IRB, np.stack([Q_REGULAR, Q_REGULAR + 0.2 + STEP]))
    step = peer.solve(starts, T)
    assert step.success.dtype == bool and step.success.tolist() == [True, True]
    assert step.iterations.dtype == np.int64 and step.iterations[0] == 0 and step.iterations[1] > 0
    np.testing.assert_array_equal(step.theta[0], Q_REGULAR)


@pytest.mark.parametrize("tol_mm, tol_rad", [(P.TOL_MM, 1.0), (1.0, pa.CLIK_EPS)], ids=["mm_decides", "rad_decides"])
def test_crosscheck_pinocchio_path_ik_prints_the_examples_constants_and_the_callers_tolerance(tol_mm, tol_rad):
    peer, = pa.path_ik(IRB, tol_mm, tol_rad)
    assert (peer.library, peer.method, peer.iterative) == ("pinocchio", "CLIK", True)
    eps = min(tol_mm / MM_PER_M, tol_rad)           # ‖log6‖ [m, rad] < eps bounds both errors
    for piece in ("Pinocchio's examples/inverse-kinematics.py", f"damp = {pa.CLIK_DAMP:g}", f"DT = {pa.CLIK_DT:g}",
                  f"IT_MAX = {pa.CLIK_IT_MAX}", f"‖log6‖ < {eps:.2g}", f"the example's eps = {pa.CLIK_EPS:g}"):
        assert piece in peer.settings, piece


# -- pytorch-kinematics' PseudoInverseIK -------------------------------------------------------------

#: The defaults of pytorch-kinematics' IK solvers, read from the library itself.
PK_DEFAULTS = {k: v.default for k, v in inspect.signature(pk.InverseKinematics.__init__).parameters.items()
               if v.default is not inspect.Parameter.empty}


@pytest.mark.parametrize("tol_mm, tol_rad", [(P.TOL_MM, PK_DEFAULTS["rot_tolerance"]),
                                             (PK_DEFAULTS["pos_tolerance"] * MM_PER_M, P.TOL_RAD)],
                         ids=["tight_mm", "tight_rad"])
def test_crosscheck_pytorch_kinematics_path_ik_stops_at_the_callers_tolerances_not_the_librarys(tol_mm, tol_rad):
    """Each tolerance is the caller's: a tight one with the library's default for the other still holds."""
    peer, = pka.path_ik(IRB, tol_mm, tol_rad)
    T = ri.forward_kinematics(IRB, Q_REGULAR + STEP)
    step = peer.solve(Q_REGULAR[None], T[None])
    assert step.success.dtype == bool and step.success.tolist() == [True]
    X = ri.forward_kinematics(IRB, step.theta[0])          # judged by our FK
    # its translation error < pos_tolerance exactly, plus both FKs' rounding; its rotation error
    # (from quaternions) to first order, ×2, plus both FKs' rotation rounding
    assert np.linalg.norm(X[:3, 3] - T[:3, 3]) <= tol_mm + 2 * fk_atol_mm(IRB)
    assert _rotation_error(X[:3, :3], T[:3, :3]) <= 2 * tol_rad + 2 * FK_ROT_ATOL


def test_crosscheck_pytorch_kinematics_path_ik_prints_the_librarys_own_defaults():
    peer, = pka.path_ik(IRB, P.TOL_MM, P.TOL_RAD)
    assert (peer.library, peer.method, peer.iterative) == ("pytorch_kinematics", "PseudoInverseIK", True)
    text = re.fullmatch(r"PseudoInverseIK, the library's defaults \((\d+) iterations, lr (\S+), regularisation (\S+), "
                        r"lm_damping (\S+)·‖dx‖²\), pos_tolerance (\S+) m, rot_tolerance (\S+) rad, "
                        r"one retry warm-started from the previous solution", peer.settings)
    assert text, peer.settings
    assert int(text[1]) == PK_DEFAULTS["max_iterations"] and float(text[2]) == PK_DEFAULTS["lr"]
    assert float(text[3]) == PK_DEFAULTS["regularlization"] and float(text[4]) == PK_DEFAULTS["lm_damping"]
    assert (text[5], text[6]) == (f"{P.TOL_MM / MM_PER_M:.2g}", f"{P.TOL_RAD:.2g}")


# -- pytorch-kinematics' chains, providers and autodiff ----------------------------------------------

#: IRB-1400's URDF with oblique joint axes (unit vectors whose entries float32 cannot hold exactly).
OBLIQUE_AXES = ("0 0.6 0.8", "0.48 0.6 0.64", "1 2 2", "0 0 1", "-0.36 0.48 0.8", "0.6 0 -0.8")


def _oblique_urdf(end_link: str = END_FRAME) -> str:
    head, *tails = urdf_from_robot(IRB).split('<axis xyz="0 0 1"/>')        # after joints 1 … 6
    assert len(tails) == len(OBLIQUE_AXES)
    urdf = head + "".join(f'<axis xyz="{axis}"/>{tail}' for axis, tail in zip(OBLIQUE_AXES, tails))
    return urdf.replace(f'"{END_FRAME}"', f'"{end_link}"')


@pytest.mark.parametrize("end_link", [END_FRAME, "tool0"])
def test_crosscheck_pytorch_kinematics_exact_chain_numbers_its_joints_and_frames_as_the_paper(end_link):
    """Joint i is "joint{i}" (the names the URDF of a `Robot` gives them, so a dict of joint values
    means the same to both chains), frame i is the one joint i moves, named after the end link, and the
    end link hangs on a fixed joint "tip"; every frame's link carries the frame's name."""
    chain = parse_serial_chain(_oblique_urdf(end_link), end_link)
    c = pka.chain_from_placements(chain.placements, chain.axes, chain.tip, end_link)
    assert c.path == "exact" and pka.chain_exact(IRB).path == "exact"
    joints = [f"joint{i}" for i in range(1, 7)]
    assert c.chain.get_joint_parameter_names() == joints == pka.chain_from_urdf(urdf_from_robot(IRB)).chain.get_joint_parameter_names()
    frames = [f"{end_link}/root"] + [f"{end_link}/moving{i}" for i in range(1, 7)] + [end_link]
    assert c.chain.get_frame_names(exclude_fixed=False) == frames
    assert c.chain.get_link_names() == frames
    assert c.chain.find_link(end_link) is c.chain.find_frame(end_link).link
    tip = c.chain.find_joint("tip")
    assert tip is c.chain.find_frame(end_link).joint and tip.joint_type == "fixed"
    assert c.end_index == c.chain.frame_to_idx[end_link]


def test_crosscheck_pytorch_kinematics_exact_chain_keeps_oblique_axes_in_float64(rng):
    """The exact build's joint axes stay float64 (float32 would round 0.6 and 0.8 by ~1e-8)."""
    chain = parse_serial_chain(_oblique_urdf(), END_FRAME)
    assert not np.all(np.isin(chain.axes, (-1.0, 0.0, 1.0)))
    c = pka.chain_from_placements(chain.placements, chain.axes, chain.tip)
    q = rng.uniform(-np.pi, np.pi, (20, 6))
    both_float64 = 2 * float64_bounds(chain.reach_mm).fk_atol_mm
    assert np.abs(pka.forward_kinematics(c, q) - chain.forward_kinematics(q))[:, :3, 3].max() <= both_float64
    J = pka.jacobian_library(c, q)              # against the general method (3.12)–(3.13): both float64
    assert np.all(np.abs(J - chain.jacobian(q)) <= 2 * float64_bounds(chain.reach_mm).jac_atol)


def test_crosscheck_pytorch_kinematics_providers_are_both_jacobians_of_both_chains(rng):
    """Four providers, named chain/method, each with its Jacobian (none left out) within its bound."""
    provs = pka.LIBRARY.providers(IRB)
    assert [p.path for p in provs] == ["urdf/jacobian()", "urdf/autodiff", "exact/jacobian()", "exact/autodiff"]
    assert [p.bounds.float32_origins for p in provs] == [True, True, False, False]
    q = samples.uniform_within_limits(IRB, 10, rng)
    J_ref = ri.jacobian(IRB, q)
    for p in provs:
        assert np.all(np.abs(p.jacobian(q) - J_ref) <= p.jac_atol), p.path
    urdf = urdf_from_robot(IRB)
    chained = pka.LIBRARY.chain_providers(urdf, END_FRAME, parse_serial_chain(urdf, END_FRAME))
    assert [p.path for p in chained] == [p.path for p in provs]
    for p in chained:
        assert np.all(np.abs(p.jacobian(q) - J_ref) <= p.jac_atol), p.path


def test_crosscheck_pytorch_kinematics_takes_joint_values_of_any_real_dtype():
    """The adapter's entries turn ints, float32 and long double (joint values, axes) into float64
    before torch sees them."""
    c = pka.chain_exact(IRB)
    q = np.array([[0.5, -0.25, 0.75, 1.0, -0.5, 0.125]])        # exact in float32 and long double
    T = pka.forward_kinematics(c, q)
    for same in (q.astype(np.float32), q.astype(np.longdouble), q.tolist()):
        np.testing.assert_array_equal(pka.forward_kinematics(c, same), T)
    np.testing.assert_array_equal(pka.jacobian_autodiff(c, q.astype(np.longdouble)), pka.jacobian_autodiff(c, q))
    np.testing.assert_array_equal(pka.forward_kinematics(c, [[0, 1, 0, 0, 1, 0]]),
                                  pka.forward_kinematics(c, [[0.0, 1.0, 0.0, 0.0, 1.0, 0.0]]))
    chain = parse_serial_chain(urdf_from_robot(IRB), END_FRAME)         # its axes are all z: ints say the same
    whole = pka.chain_from_placements(chain.placements, np.tile([0, 0, 1], (6, 1)), chain.tip)
    np.testing.assert_array_equal(pka.forward_kinematics(whole, q),
                                  pka.forward_kinematics(pka.chain_from_placements(chain.placements, chain.axes, chain.tip), q))


def test_crosscheck_pytorch_kinematics_autodiff_differentiates_the_fk_itself(rng):
    """The autodiff Jacobian goes through torch's own autograd of the FK (`analytical_grad=False`),
    not the library's analytical backward (the geometric Jacobian `jacobian()` also uses): so the FK
    it differentiates is twice differentiable.  Joint 1 turns about z₀ through the origin, so
    ∂²p_x/∂θ'₁² = −p_x and ∂²p_y/∂θ'₁² = −p_y."""
    import torch
    c = pka.chain_exact(IRB)
    th = pka._tensor(samples.uniform_within_limits(IRB, 5, rng)).requires_grad_(True)
    atol_m = float64_bounds(IRB.reach_mm).fk_atol_mm / MM_PER_M
    for k in (0, 1):
        p = pka._fk_tensor(c, th)[:, :3, 3]                                 # [m]
        first, = torch.autograd.grad(p[:, k].sum(), th, create_graph=True)
        second, = torch.autograd.grad(first[:, 0].sum(), th)
        assert (second[:, 0] + p[:, k]).abs().max().item() <= atol_m


def test_crosscheck_pytorch_kinematics_keeps_what_its_parser_prints_as_notes(capsys):
    """A URDF tag the parser does not model: its line goes to `parser_notes[end link]`, not the terminal."""
    urdf = urdf_from_robot(IRB).replace('<axis xyz="0 0 1"/>', '<axis xyz="0 0 1"/><calibration_tag/>', 1)
    pka.chain_from_urdf(urdf, END_FRAME)
    assert pka.parser_notes[END_FRAME] == 'Unknown tag "calibration_tag" in /robot[@name=\'irb1400\']/joint[@name=\'joint1\']\n'
    assert capsys.readouterr() == ("", "")
    pka.chain_from_urdf(urdf_from_robot(IRB), END_FRAME)
    assert pka.parser_notes[END_FRAME] == ""


# -- the gates every PATH_IK shares ------------------------------------------------------------------

def test_crosscheck_path_ik_inputs_name_the_argument_its_shape_and_unit():
    T = ri.forward_kinematics(IRB, np.zeros((1, 6)))
    theta, T_out = libraries.path_inputs([[0] * 6], T)
    assert theta.dtype == T_out.dtype == np.float64 and np.array_equal(T_out, T)
    with pytest.raises(TypeError, match=r"^theta_prev must be a real array of shape \(\.\.\., 6\) \[rad\], got dtype <U1"):
        libraries.path_inputs([["a"] * 6], T)
    with pytest.raises(TypeError, match=r"^T6 must be a real array of shape \(m, 4, 4\) \[mm\], got dtype <U4 \(str\)$"):
        libraries.path_inputs(np.zeros((1, 6)), "pose")
    bad = T.copy()
    bad[0, 1, 2] = np.nan
    with pytest.raises(ValueError, match=r"^T6 must be finite \[mm\], got nan at index \(0, 1, 2\)$"):
        libraries.path_inputs(np.zeros((1, 6)), bad)
    with pytest.raises(TypeError, match=r"^tol_mm must be a real number \[mm\], got str 'a'$"):
        libraries.path_tolerances("a", 1.0)
    with pytest.raises(TypeError, match=r"^tol_rad must be a real number \[rad\], got NoneType None$"):
        libraries.path_tolerances(1.0, None)
    assert libraries.path_tolerances(1, 2) == (1.0, 2.0)
