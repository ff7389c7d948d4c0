"""Mutation testing of ref_impl and of the cross-check's verdicts; writes benchmarks/mutation.md.

    nice python benchmarks/mutation.py [--max-children N] [--minutes M] [--resume] [--keep] [--skip-hand]
    nice python benchmarks/mutation.py --stage verify --recheck [--minutes M] [--skip-hand]

What it does, with nothing to do by hand:

1. runs mutmut (configured in pyproject.toml, [tool.mutmut]) in STAGES, each in its own copy of the
   tree (ref_impl, crosscheck, tests, pyproject.toml, README.md) under the work directory (default
   build/mutmut, git-ignored), with its own files mutated and its own tests:
   - "paper": ref_impl's kinematics, jacobian, singularities, ik (the front, its rules and the NumPy
     backend; not the compiled one), robots, the pose and scalar checks of the input gate; Section 4's
     claims, the engine's Record and its helpers, verify's chain extraction and family test; against
     their own tests (PAPER_TESTS), with our IK on NumPy (numba cannot compile mutmut's trampolines);
   - "verify": every other module of crosscheck that decides or renders a verdict: verify (loading,
     URDF and xacro reading, the checks, their orchestration, output and exit codes, the public
     corpus), the sample sets, the IK LINs and their feasibility, the library adapters, the reports'
     verdicts and the rendering of verify's and the corpus's reports; against [tool.mutmut]'s whole
     selection, with the compiled IK (no ref_impl function is mutated there);
   the fast tests, without those that read the session's report results (marker `reports`: minutes
   per mutant).  --keep keeps the work directory (and the hand mutants' results, for --skip-hand or
   --rerun-survivors), but mutmut 3.8 runs again every mutant it is given by name;
2. mutmut does not mutate decorated functions, so the properties that decide verdicts
   (Record.jac_ok, det_ok, near_ok, ok; Claim.ok; Printed.half_unit; verify's Check.ok and judged,
   VerifyResult.ok and status, the corpus's Expected.of, OpwComparison.agrees and CorpusRow.failures,
   the IK check's Feasibility.ok) and the named tolerances (module constants, also not mutated) get
   HAND_MUTANTS: each is applied to a fresh copy and the same fast tests are run, its subject's test
   files first; a tolerance loosened tenfold must be caught;
3. reads mutmut's results (`mutmut results --all true`, `mutmut show NAME`), attaches the verdict
   of VERDICTS to each surviving mutant (equivalent, with the reason), and writes the score, the
   command, the runtime and every surviving mutant to benchmarks/mutation.md.

Score = detected / (all − equivalent), detected = killed + timeout; a mutant that survives or that
no test reaches and has no verdict counts against it.  Exit status 1 if a survivor is unexplained.

--minutes M stops each stage's mutmut after M minutes (it runs the mutants whose tests take least
time first, so what is left is the mutants of the functions that the most tests reach); the mutants
it did not run are counted as "not run", per module, and left out of the score, which says so.
--resume goes on with those in the same work directory, by name, in the copy of the tree the stage
made (its tree.json names the commit, and so does mutation.md).

Every run also rewrites benchmarks/mutation-results.json (`RESULTS`, committed; --results names
another): per stage, the commit it copied, its time, the files and tests, each mutant's status (a letter)
and the diff of each one not detected.  The work directory goes with the checkout; the record does not:
a stage without a directory is rendered from it, and --resume recreates the stage's copy from its
commit (git archive) and runs only the mutants the record has not, so that a stage longer than one
sitting is finished over several.  --recheck --stage NAME runs again, in a copy of HEAD's tree (its
committed tests), the mutants the record has as not detected (survived, no tests, ...) and every mutant
of a function whose source differs from the recorded commit's (of a whole file, where it differs outside
its functions: those mutants are not the record's); the others keep their status, and the record names
the earlier commits whose results it keeps.
"""
from __future__ import annotations

import argparse
import ast
import collections
import contextlib
import fnmatch
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COPY = ("ref_impl", "crosscheck", "tests", "pyproject.toml", "README.md")

#: Test files added to the configured selection when they exist (other branches bring them):
#: fast unit tests of the mutated modules.
OPTIONAL_TESTS = ("tests/test_fuzz.py",)

#: The functions mutated (mutmut names: module.x_function, module.xǁClassǁmethod).  compare.py is
#: restricted to the code that decides verdicts; its runners (run, run_chain, providers) are not.
#: Stage "paper": the paper's formulas in ref_impl, Section 4's claims, the engine's verdicts and the
#: family test of verify, against their own tests (PAPER_TESTS).
PAPER_GLOBS = (
    "ref_impl.kinematics.*", "ref_impl.jacobian.*", "ref_impl.singularities.*", "ref_impl.ik.*",
    "ref_impl.robots.*", "crosscheck.paper.section4.*",
    # the input gate's pose and scalar checks
    *(f"ref_impl._validate.x_{f}__mutmut_*" for f in ("check_pose", "as_pose", "poses_array", "as_poses", "first_index",
                                                      "_indexed", "_rotation_defects", "positive_scalar",
                                                      "nonnegative_scalar", "integer", "check_bool")),
    "crosscheck.compare.engine.xǁRecordǁ*", "crosscheck.compare.engine.xǁCrosscheckResultǁ*",
    "crosscheck.compare.engine.x__slopes__mutmut_*", "crosscheck.compare.engine.x__sign_ok__mutmut_*",
    "crosscheck.compare.engine.x__near_singular__mutmut_*", "crosscheck.compare.engine.x__fk_and_entries__mutmut_*",
    "crosscheck.compare.engine.x_compare__mutmut_*",
    "crosscheck.verify.chain.*", "crosscheck.verify.classify.*",
)
PAPER_TESTS = (
    "tests/test_robot.py", "tests/test_validate.py", "tests/test_kinematics.py", "tests/test_jacobian.py",
    "tests/test_singularities.py", "tests/test_ik.py", "tests/test_ik_options.py", "tests/test_ik_section5.py",
    "tests/test_ik_rotations.py", "tests/test_ik_trajectories.py", "tests/test_ik_numpy.py", "tests/test_robots.py",
    "tests/test_section4.py", "tests/test_robots_independent.py", "tests/test_compare_engine.py",
    "tests/test_tolerances.py", "tests/test_verify.py", "tests/test_verify_chain.py", "tests/test_urdf.py",
)
#: Stage "verify": every other module that decides or renders a verdict of verify or of the corpus,
#: against [tool.mutmut]'s whole test selection.
VERIFY_GLOBS = (
    # verify: the five checks, their verdicts, loading, output and exit codes, the public corpus
    "crosscheck.verify.checks.*", "crosscheck.verify.run.*", "crosscheck.limits.*", "crosscheck.verify.load.*",
    "crosscheck.verify.xacro.*", "crosscheck.verify.corpus.*", "crosscheck.verify.output.*",
    "crosscheck.verify.command.*", "crosscheck.urdf.*",
    # what the checks are built on: the sample sets, the IK LINs, the library adapters
    "crosscheck.compare.samples.*", "crosscheck.ik.scenarios.*", "crosscheck.ik.feasibility.*", "crosscheck.libraries.*",
    # the verdicts of the reports and how verify's and the corpus's are rendered
    "crosscheck.verdicts.*", "crosscheck.report.*", "crosscheck.render.verify.*", "crosscheck.render.public_robots.*",
)


@dataclass(frozen=True)
class Stage:
    """One mutmut run of the mutation run, in its own work directory: the functions it mutates (globs
    of mutmut names; only their files are mutated), and the test files run against them (None:
    [tool.mutmut]'s whole selection)."""

    name: str
    globs: tuple[str, ...]
    tests: tuple[str, ...] | None = None

    @property
    def compiled_ik(self) -> bool:
        """Its tests may run the compiled IK: no ref_impl module is mutated, so numba compiles ref_impl's
        own functions, not mutmut's trampolines (which it cannot: tests/conftest.py runs NumPy there)."""
        return not any(g.startswith("ref_impl.") for g in self.globs)


#: The stages, in the order they run.  Apart, the paper's formulas are run against their own tests
#: only, not against every verify test that reaches them (minutes per mutant), and verify's modules
#: against tests that run the compiled IK.
STAGES = (Stage("paper", PAPER_GLOBS, PAPER_TESTS), Stage("verify", VERIFY_GLOBS))
SELECTION = tuple(g for stage in STAGES for g in stage.globs)


@dataclass(frozen=True)
class HandMutant:
    """A source edit mutmut cannot make: `old` (which must occur exactly once) replaced by `new`."""

    path: str
    old: str
    new: str
    what: str
    #: The subject's test files, run before the rest of the selection (pytest -x stops at the first failure).
    first: tuple[str, ...] = ()


HAND_MUTANTS = (
    # the verdict properties
    HandMutant("crosscheck/compare/engine.py", "self.lin_max_mm <= self.lin_atol_mm", "self.lin_max_mm <= 10 * self.lin_atol_mm",
               "Record.jac_ok: linear bound ×10"),
    HandMutant("crosscheck/compare/engine.py", "self.ang_max <= self.ang_atol)", "self.ang_max <= 10 * self.ang_atol)",
               "Record.jac_ok: angular bound ×10"),
    HandMutant("crosscheck/compare/engine.py", "self.lin_max_mm <= self.lin_atol_mm and", "self.lin_max_mm <= self.lin_atol_mm or",
               "Record.jac_ok: and → or"),
    HandMutant("crosscheck/compare/engine.py", "self.det_lu_ratio_max <= 1.0", "self.det_lu_ratio_max <= 10.0",
               "Record.det_ok: LU ratio threshold ×10"),
    HandMutant("crosscheck/compare/engine.py", "self.det_sv_ratio_max <= 1.0", "self.det_sv_ratio_max <= 10.0",
               "Record.det_ok: ∏σ ratio threshold ×10"),
    HandMutant("crosscheck/compare/engine.py", "(not self.has_det) or", "True or", "Record.det_ok: always true"),
    HandMutant("crosscheck/compare/engine.py", "return self.near is None or all(ok for _, ok in self.near.checks())",
               "return True", "Record.near_ok: always true"),
    HandMutant("crosscheck/compare/engine.py", "return all(ok for _, ok in self.checks())", "return True",
               "Record.ok: always true"),
    HandMutant("crosscheck/paper/section4.py", "        return self.holds\n", "        return True\n", "Claim.ok: always true"),
    HandMutant("crosscheck/paper/section4.py", "return HOLDS if self.holds else FAILS", "return HOLDS",
               "Claim.verdict: always holds"),
    HandMutant("crosscheck/paper/numbers.py", "Decimal(5).scaleb(exponent - 1)", "Decimal(5).scaleb(exponent)",
               "Printed.half_unit ×10 (the Section 4 agreement tolerance)"),
    # the named tolerances, each loosened tenfold
    HandMutant("ref_impl/tolerances.py", "CHAIN_REL = 48 * EPS", "CHAIN_REL = 480 * EPS",
               "CHAIN_REL ×10 (fk_atol_mm, FK_ROT_ATOL, jacobian_atol, float64_bounds)"),
    HandMutant("ref_impl/tolerances.py", "    return CHAIN_REL * robot.reach_mm\n", "    return 10 * CHAIN_REL * robot.reach_mm\n",
               "fk_atol_mm ×10"),
    HandMutant("ref_impl/tolerances.py", "    return np.array([[lin]] * 3 + [[ang]] * 3)",
               "    return 10 * np.array([[lin]] * 3 + [[ang]] * 3)", "fd_atol ×10"),
    HandMutant("ref_impl/tolerances.py", "    return 8 * EPS * (", "    return 80 * EPS * (", "factor_atol_mm ×10"),
    HandMutant("ref_impl/tolerances.py", "    return 4 * EPS * angle_scale", "    return 40 * EPS * angle_scale",
               "root_atol_rad ×10"),
    HandMutant("ref_impl/tolerances.py", "RANK_RTOL = 6 * CHAIN_REL", "RANK_RTOL = 60 * CHAIN_REL", "RANK_RTOL ×10"),
    HandMutant("ref_impl/tolerances.py", "RANK_RTOL = 6 * CHAIN_REL", "RANK_RTOL = 0.6 * CHAIN_REL", "RANK_RTOL ÷10"),
    HandMutant("ref_impl/tolerances.py", "    return abs(robot.l2) * (", "    return 10 * abs(robot.l2) * (",
               "jacobian_det_atol ×10"),
    HandMutant("ref_impl/tolerances.py", "    return shift * others.sum(-1)", "    return 10 * shift * others.sum(-1)",
               "sv_product_atol ×10"),
    HandMutant("ref_impl/tolerances.py", "    return np.sum(np.abs(np.swapaxes(adjugate(J), -1, -2)) * delta, axis=(-2, -1))",
               "    return 10 * np.sum(np.abs(np.swapaxes(adjugate(J), -1, -2)) * delta, axis=(-2, -1))",
               "det_rounding_bound ×10"),
    HandMutant("crosscheck/tolerances.py", "SLOPE_BAND = 1e-2", "SLOPE_BAND = 1e-1", "SLOPE_BAND ×10"),
    HandMutant("crosscheck/tolerances.py", "RESOLVED = 100.0", "RESOLVED = 1000.0", "RESOLVED ×10"),
    HandMutant("crosscheck/tolerances.py", "    jac = chain_jacobian_atol(reach_mm) + np.array(",
               "    jac = chain_jacobian_atol(reach_mm) + 10 * np.array(", "float32_origin_bounds (Jacobian) ×10"),
    HandMutant("crosscheck/tolerances.py", "    return Bounds(CHAIN_REL * reach_mm + move,",
               "    return Bounds(CHAIN_REL * reach_mm + 10 * move,", "float32_origin_bounds (FK) ×10"),
    HandMutant("crosscheck/tolerances.py", "    return Bounds(2 * fk_atol_mm(robot), 2 * FK_ROT_ATOL, 2 * jac + 2 * jac[3:4] * p_tool,",
               "    return Bounds(20 * fk_atol_mm(robot), 20 * FK_ROT_ATOL, 20 * jac + 20 * jac[3:4] * p_tool,",
               "vendor_flange_bounds ×10"),
    HandMutant("crosscheck/tolerances.py", "    return 16 * U * (1 + np.pi / np.asarray(eps))",
               "    return 160 * U * (1 + np.pi / np.asarray(eps))", "conditioning_bound ×10"),
    # the IK gates' and the catalogue's bounds (twins in tests/test_tolerances.py and the subject files)
    HandMutant("ref_impl/tolerances.py", "POSE_ORTHO_ATOL = 1e-9", "POSE_ORTHO_ATOL = 1e-8", "POSE_ORTHO_ATOL ×10"),
    HandMutant("ref_impl/tolerances.py", "STEP_RTOL = 1e-9", "STEP_RTOL = 1e-8", "STEP_RTOL ×10"),
    HandMutant("ref_impl/tolerances.py", "COLLINEAR_RTOL = 1e-12", "COLLINEAR_RTOL = 1e-13",
               "COLLINEAR_RTOL ÷10 (admits straighter arcs)"),
    HandMutant("ref_impl/tolerances.py", "IK_TOL_MM = 1e-6", "IK_TOL_MM = 1e-5", "IK_TOL_MM ×10"),
    HandMutant("ref_impl/tolerances.py", "IK_TOL_RAD = 1e-9", "IK_TOL_RAD = 1e-8", "IK_TOL_RAD ×10"),
    HandMutant("ref_impl/tolerances.py", "WRIST_DISTANCE_REL = 3 * CHAIN_REL", "WRIST_DISTANCE_REL = 30 * CHAIN_REL",
               "WRIST_DISTANCE_REL ×10"),
    HandMutant("ref_impl/tolerances.py", "RIGID_ATOL = 6 * CHAIN_REL", "RIGID_ATOL = 60 * CHAIN_REL", "RIGID_ATOL ×10"),
    HandMutant("ref_impl/robots.py", "GEOMETRY_ATOL = 1e-3", "GEOMETRY_ATOL = 1e-2", "GEOMETRY_ATOL ×10"),
    HandMutant("ref_impl/tolerances.py", "LIMIT_BOUND_RAD = 4 * math.pi", "LIMIT_BOUND_RAD = 8 * math.pi",
               "LIMIT_BOUND_RAD ×2"),
    HandMutant("ref_impl/tolerances.py", "REACH_MAX_MM = 1e50", "REACH_MAX_MM = 1e51", "REACH_MAX_MM ×10"),
    HandMutant("ref_impl/tolerances.py", "REACH_MIN_MM = 1e-50", "REACH_MIN_MM = 1e-51", "REACH_MIN_MM ÷10"),
    HandMutant("crosscheck/tolerances.py", "SLOPE_FIT_MAX_EPS = 1e-4", "SLOPE_FIT_MAX_EPS = 1e-3",
               "SLOPE_FIT_MAX_EPS ×10 (the slope fit's range)"),
    HandMutant("crosscheck/verify/checks.py", "TILT_GAIN = 2.5", "TILT_GAIN = 5.0", "TILT_GAIN ×2 (its former value)"),
    HandMutant("ref_impl/tolerances.py", "DAMPING_MAX = EPS ** -0.5", "DAMPING_MAX = 10 * EPS ** -0.5", "DAMPING_MAX ×10"),
    HandMutant("ref_impl/robots.py", "GEOMETRY_ATOL_RAD = 1e-6", "GEOMETRY_ATOL_RAD = 1e-5", "GEOMETRY_ATOL_RAD ×10"),
    # verify's verdicts: a check's, a verify's, the corpus's, and the IK check's feasible LINs
    HandMutant("crosscheck/verify/checks.py", "        return self.verdict is Verdict.AGREES\n",
               "        return self.verdict is not Verdict.DISAGREES\n", "Check.ok: a check not judged counts as agreeing",
               first=("tests/test_verify.py",)),
    HandMutant("crosscheck/verify/checks.py", "        return self.verdict is not Verdict.NOT_JUDGED\n",
               "        return True\n", "Check.judged: always true",
               first=("tests/test_verify.py",)),
    HandMutant("crosscheck/verify/run.py", "                and any(c.judged for c in self.checks))",
               "                and True)", "VerifyResult.ok: a verify that judged nothing agrees",
               first=("tests/test_verify.py",)),
    HandMutant("crosscheck/verify/run.py", "not any(c.verdict is Verdict.DISAGREES for c in self.checks)",
               "not any(c.verdict is Verdict.DISAGREES for c in self.checks[1:])",
               "VerifyResult.ok: the first check's disagreement ignored",
               first=("tests/test_verify.py",)),
    HandMutant("crosscheck/verify/run.py", "        return Status.AGREES if self.ok else Status.DISAGREES",
               "        return Status.AGREES", "VerifyResult.status: always exit 0 in the family",
               first=("tests/test_verify.py",)),
    HandMutant("crosscheck/verify/run.py", "        if not self.in_family:\n            return Status.OUT_OF_FAMILY",
               "        if False:\n            return Status.OUT_OF_FAMILY", "VerifyResult.status: out of the family not exit 3",
               first=("tests/test_verify.py",)),
    HandMutant("crosscheck/verify/corpus.py", "        if result.in_family != self.in_family:\n            return False",
               "        if False:\n            return False", "Expected.of: the family verdict not compared",
               first=("tests/test_public_robots.py",)),
    HandMutant("crosscheck/verify/corpus.py", "tuple(sorted(f.condition.value for f in result.fit.findings if not f.ok)) == \\\n            self.conditions",
               "True", "Expected.of: the failed conditions not compared",
               first=("tests/test_public_robots.py",)),
    HandMutant("crosscheck/verify/corpus.py", "self.position_max_mm <= self.bound_mm and",
               "self.position_max_mm <= 10 * self.bound_mm and", "OpwComparison.agrees: position bound ×10",
               first=("tests/test_public_robots.py",)),
    HandMutant("crosscheck/verify/corpus.py", "and self.rotation_max <= self.rotation_bound)",
               "and self.rotation_max <= 10 * self.rotation_bound)", "OpwComparison.agrees: rotation bound ×10",
               first=("tests/test_public_robots.py",)),
    HandMutant("crosscheck/verify/corpus.py", "        if not self.as_expected:\n",
               "        if False:\n", "CorpusRow.failures: an unexpected family verdict not a failure",
               first=("tests/test_public_robots.py",)),
    HandMutant("crosscheck/ik/scenarios.py", "        return self.limits.margin >= LIN_LIMIT_MARGIN and",
               "        return self.limits.margin >= 0 and", "Feasibility.ok: no margin to the limits",
               first=("tests/test_ik_feasibility.py",)),
    HandMutant("crosscheck/ik/scenarios.py", "and self.other_loci >= OTHER_LOCI_MIN\n",
               "and True\n", "Feasibility.ok: the other loci not kept away",
               first=("tests/test_ik_feasibility.py",)),
    HandMutant("crosscheck/ik/scenarios.py", "LIN_LIMIT_MARGIN = math.radians(0.5)", "LIN_LIMIT_MARGIN = math.radians(0.05)",
               "LIN_LIMIT_MARGIN ÷10",
               first=("tests/test_ik_feasibility.py",)),
    HandMutant("crosscheck/ik/scenarios.py", "OTHER_LOCI_MIN = 0.02", "OTHER_LOCI_MIN = 0.002", "OTHER_LOCI_MIN ÷10",
               first=("tests/test_ik_feasibility.py",)),
)

#: Verdicts on the mutants no test detects, keyed by "function: mutated line" (the function without
#: its mutant number, the added line of `mutmut show`), so that they survive renumbering.  A verdict
#: starts with "equivalent" (no test can tell the mutant from the original, or only at bit-for-bit
#: equal floats: "equivalent in practice"), "message" (only an error message's text changes) or
#: "survives" (a real gap, with what a killing test would need).
VERDICTS: dict[str, str] = {
    'crosscheck.compare.engine.x__fk_and_entries: lin_atol_mm=float(p.jac_atol[0, 0]), ang_atol=float(p.jac_atol[4, 0]),':
        'equivalent: every Bounds (crosscheck.tolerances) has equal linear rows and equal angular rows',
    'crosscheck.compare.engine.x__fk_and_entries: lin_atol_mm=float(p.jac_atol[1, 0]), ang_atol=float(p.jac_atol[3, 0]),':
        'equivalent: every Bounds (crosscheck.tolerances) has equal linear rows and equal angular rows',
    'crosscheck.compare.engine.x__near_singular: det_d_low = (np.abs(det41) + det41_atol) / robot.reach_mm ** 3':
        'equivalent in practice: det41_atol/reach³ (≈ 10⁻¹⁶) is three orders below 2·RANK_RTOL·σ_max⁶, so adding instead of subtracting it moves no sample across the rank-6 requirement',
    'crosscheck.compare.engine.x__near_singular: fit = (s.eps != 1) & near':
        'equivalent: ε = 0 has np.sign 0, so _slopes never puts it on either side of the fit',
    'crosscheck.compare.engine.x__near_singular: must_be_full = det_d_low / sv[:, 0] ** 5 >= 2 * RANK_RTOL * sv[:, 0]':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: rank = np.sum(sv > RANK_RTOL * sv[:, :1], axis=+1)':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1',
    'crosscheck.compare.engine.x__near_singular: rank = np.sum(sv > RANK_RTOL / sv[:, :1], axis=-1)':
        'equivalent: σ_max ≥ 1 (column 6 of the dimensionless ⁶J₆ is the unit vector e₆); the σ the rank reads are rounding-level at ε = 0 or above 2·RANK_RTOL·σ_max where rank 6 is required, so on the same side of RANK_RTOL/σ_max as of RANK_RTOL·σ_max',
    'crosscheck.compare.engine.x__near_singular: rank = np.sum(sv >= RANK_RTOL * sv[:, :1], axis=-1)':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: resolved = np.abs(det_lu) > RESOLVED * lu_atol':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: sv = np.linalg.svd(Jd, compute_uv=None)':
        'equivalent: compute_uv=None is falsy like False: numpy returns the singular values only',
    'crosscheck.compare.engine.x__sign_ok: ok &= bool(np.sign(det[plus][0]) / np.sign(det[minus][0]) == (-1) ** s.order)':
        'equivalent: the masks keep only |det| above its rounding bound, so both signs are ±1, for which a/b = a·b',
    'crosscheck.compare.engine.x_compare: T_ref, J_ref = reference if (reference is not None) and False else (ri.forward_kinematics(robot, s.q), ri.jacobian(robot, s.q))':
        'equivalent: the reference is recomputed instead of reused: the same values',
    'crosscheck.compare.engine.x_compare: rec.det_sv_ratio_max = float((np.abs(np.prod(sv, axis=+1) - np.abs(det41)) / sv_atol).max())':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1',
    'crosscheck.paper.section4.x_gripper_displacement: X = ri.gripper_pose(robot, np.stack([q, q - step]))':
        "equivalent: a step ±δ of one joint turns the gripper point about that joint's axis; the chord |R(±δ)p − p| is the same",
    'crosscheck.paper.section4.x_section4_claims: claims.append(_exact("rank_corrected", int(min(ri.jacobian_rank(robot, q4 + e5), ri.jacobian_rank(robot, q4 + e5))),':
        "equivalent: the rank at θ'5 = ±Δθ'5min is 6 on both sides (σ_min = 4·10⁻⁶ ≫ RANK_RTOL·σ_max), so the min over the two is either",
    'crosscheck.paper.section4.x_section4_claims: claims.append(_exact("rank_corrected", int(min(ri.jacobian_rank(robot, q4 - e5), ri.jacobian_rank(robot, q4 - e5))),':
        "equivalent: the rank at θ'5 = ±Δθ'5min is 6 on both sides (σ_min = 4·10⁻⁶ ≫ RANK_RTOL·σ_max), so the min over the two is either",
    'crosscheck.paper.section4.x_section4_claims: claims.append(_exact("rank_theta3_dstar", int(ri.jacobian_rank(robot, q6[1]))))':
        "equivalent: both Θ'3** roots lie on the shoulder locus; the rank is 5 at either",
    'crosscheck.paper.section4.x_section4_claims: delta = ri.minimal_increment(ENCODER_COUNTS, )':
        "equivalent: minimal_increment's default gear ratio, 100, is the paper's GEAR_RATIO",
    'crosscheck.paper.section4.x_section4_claims: moved3 = max(gripper_displacement(gripper, q6[0], 3, s * delta) for s in (1, +1))':
        'equivalent: the displacements for ±Δ are chords of the same rotation about one joint axis: equal',
    'crosscheck.paper.section4.x_section4_claims: moved5 = max(gripper_displacement(gripper, q4, 5, s * delta) for s in (1, +1))':
        'equivalent: the displacements for ±Δ are chords of the same rotation about one joint axis: equal',
    'crosscheck.paper.section4.x_section4_claims: zero_bound = abs(robot.l2 / f[0] * f[1]) * (factor_atol_mm(robot) + root_atol_rad() * math.hypot(robot.l3, robot.lambda4))':
        'equivalent: f[0] = S5 = sin 90° = 1 exactly at the Fig. 6 configuration',
    'crosscheck.paper.section4.x_section4_claims: zero_ok = abs(det_dstar) <= zero_bound and abs(det_lu) < lu_bound and p.value <= lu_bound':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.paper.section4.x_section4_claims: zero_ok = abs(det_dstar) <= zero_bound and abs(det_lu) <= lu_bound and p.value < lu_bound':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x__step: keep = sv >= options.sv_rtol * sv[0]':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x__step: lam = options.damping * (1 - (w / w0)) if w <= w0 else 0.0':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.trajectories.x_circ_trajectory: X[:, :3, 3] = center + np.einsum("NIJ,J->NI", rot, r0)':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.ik.trajectories.x_circ_trajectory: if ang(rm) >= sweep:':
        "equivalent: the mid point at the end's angle would be the end point, which makes the three points collinear (refused above)",
    'ref_impl.ik.trajectories.x_circ_trajectory: n = _steps(radius * sweep, 1.0, speed, None, dt)':
        'equivalent: with angular_speed None _steps does not read the angle',
    'ref_impl.ik.trajectories.x_circ_trajectory: raise ValueError("INTERNAL: THE MID POINT IS NOT BETWEEN START AND END ON THE ARC")':
        'equivalent (dead code): three points on a circle, oriented by the normal (b − a) × (c − a), have the mid point between start and end: this internal check cannot fire',
    'ref_impl.ik.trajectories.x_circ_trajectory: raise ValueError("XXinternal: the mid point is not between start and end on the arcXX")':
        'equivalent (dead code): three points on a circle, oriented by the normal (b − a) × (c − a), have the mid point between start and end: this internal check cannot fire',
    'ref_impl.ik.trajectories.x_circ_trajectory: raise ValueError(None)':
        'equivalent (dead code): three points on a circle, oriented by the normal (b − a) × (c − a), have the mid point between start and end: this internal check cannot fire',
    'ref_impl.ik.trajectories.x_joint_speed_check: solved = ~np.isnan(ratio[:, 1])':
        'equivalent: an unsolved via-point has a NaN row: every column is NaN',
    'ref_impl.ik.rotations.x_rotation_exp: axis = np.where(angle[..., None] > 0, w / np.where(angle > 0, angle, 2.0)[..., None], [0.0, 0.0, 1.0])':
        "equivalent: at angle 0 the rotation is the identity whatever the axis (np.where's other branch is computed but not used)",
    'ref_impl.ik.rotations.x_rotation_exp: axis = np.where(angle[..., None] > 0, w / np.where(angle >= 0, angle, 1.0)[..., None], [0.0, 0.0, 1.0])':
        "equivalent: at angle 0 the rotation is the identity whatever the axis (np.where's other branch is computed but not used)",
    'ref_impl.ik._numpy.x_solve: for it in range(options.max_iter + 2):':
        'equivalent: the loop breaks at it = max_iter, so the extra iteration never runs',
    'ref_impl.ik._numpy.x_solve: if ep < options.tol_mm and er <= options.tol_rad:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x_solve: if ep <= options.tol_mm and er < options.tol_rad:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x_solve: just_guarded = None':
        'equivalent: None is falsy like False',
    'ref_impl.jacobian.x_jacobian: flat = q.reshape(-2, N_JOINTS)':
        "equivalent: numpy's reshape takes any negative size as the one inferred dimension",
    'ref_impl.jacobian.x_jacobian_from_links: omega = np.einsum("...KR,...K->...R", R, u)':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.jacobian.x_jacobian_from_links: u_cross_d = np.stack([-d[..., 1], d[..., 0], np.zeros_like(d[..., 1])], axis=-1)':
        'equivalent: d[..., 0] and d[..., 1] have the same shape and dtype: zeros_like gives the same zeros',
    'ref_impl.jacobian.x_jacobian_from_links: v = np.einsum("...KR,...K->...R", R, np.cross(u, d))':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.jacobian.x_jacobian_from_links: v = np.einsum("...KR,...K->...R", R, u_cross_d)':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.robots.x__origin: T[:3, 3] = np.asarray(xyz, ) * MM_PER_M':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x__origin: T[:3, 3] = np.asarray(xyz, dtype=None) * MM_PER_M':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_vendor_flange_jacobian: J6 = jacobian(robot, theta_from_vendor(robot, q)) / np.asarray(robot.joint_signs)':
        'equivalent: the factor is ±1, and dividing by ±1 is multiplying by it',
    'ref_impl.robots.x_vendor_flange_jacobian: return np.concatenate([np.einsum("KI,...KJ->...IJ", R, v), np.einsum("ki,...kj->...ij", R, w)], axis=-2)':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.robots.x_vendor_flange_jacobian: return np.concatenate([np.einsum("ki,...kj->...ij", R, v), np.einsum("KI,...KJ->...IJ", R, w)], axis=-2)':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.robots.x_vendor_forward_kinematics: u = np.asarray(j.axis, ) / np.linalg.norm(j.axis)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_vendor_forward_kinematics: u = np.asarray(j.axis, dtype=None) / np.linalg.norm(j.axis)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.singularities.x__atan_decimal: if abs(step) < Decimal(10) ** (-_DIGITS + 5):':
        "equivalent: the double-double Θ'3* needs 32 digits; the series stopping one term earlier or later (at 10⁻³⁵ … 10⁻⁴⁷) changes none of them, and 1e-4 = 1E-4",
    'ref_impl.singularities.x__atan_decimal: if abs(step) < Decimal(10) ** (-_DIGITS - 6):':
        "equivalent: the double-double Θ'3* needs 32 digits; the series stopping one term earlier or later (at 10⁻³⁵ … 10⁻⁴⁷) changes none of them, and 1e-4 = 1E-4",
    'ref_impl.singularities.x__atan_decimal: if abs(step) < Decimal(11) ** (-_DIGITS - 5):':
        "equivalent: the double-double Θ'3* needs 32 digits; the series stopping one term earlier or later (at 10⁻³⁵ … 10⁻⁴⁷) changes none of them, and 1e-4 = 1E-4",
    'ref_impl.singularities.x__atan_decimal: if abs(step) <= Decimal(10) ** (-_DIGITS - 5):':
        "equivalent: the double-double Θ'3* needs 32 digits; the series stopping one term earlier or later (at 10⁻³⁵ … 10⁻⁴⁷) changes none of them, and 1e-4 = 1E-4",
    'ref_impl.singularities.x__atan_decimal: while abs(z) > Decimal("1E-4"):':
        "equivalent: the double-double Θ'3* needs 32 digits; the series stopping one term earlier or later (at 10⁻³⁵ … 10⁻⁴⁷) changes none of them, and 1e-4 = 1E-4",
    'ref_impl.singularities.x__atan_decimal: while abs(z) >= Decimal("1e-4"):':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.singularities.x_jacobian_rank: sv = np.linalg.svd(dimensionless_jacobian(robot, jacobian(robot, q)), compute_uv=None)':
        'equivalent: compute_uv=None is falsy like False: numpy returns the singular values only',
    'ref_impl.singularities.x_singular_theta3_double_star: if l3 >= 0:':
        'equivalent: at l₃ = 0 the two half-angle forms (−l₃ ± √D)/(λ₄ + K) and (K − λ₄)/(−l₃ ∓ √D) are equal and neither numerator cancels',
    'ref_impl.singularities.x_singular_theta3_double_star: root = np.sqrt(np.where(disc > 0, disc, np.nan))':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: sigma_min_at_zero_ok=bool(np.all(sv[zero, -1] < sigma_zero_bound)),':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: sign41_ok=_sign_ok(s, det41, near & (np.abs(det41) >= det41_atol)),':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: slope41_ok=bool(np.all(np.abs(slope41 - order) < SLOPE_BAND)),':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.x__near_singular: slope_lib_ok=bool(np.all(np.abs(slope_lib - order) < SLOPE_BAND)),':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'crosscheck.compare.engine.xǁCrosscheckResultǁ__post_init__: raise ValueError(None)':
        "message: only the error message's text changes (the ValueError is still raised)",
    'ref_impl._validate.x_first_index: return tuple(int(i) for i in np.argwhere(mask)[0]) if (mask.ndim) or True else ()':
        'equivalent: for a 0-d mask np.argwhere gives one empty index, so the tuple is () either way',
    'ref_impl.ik.section5.x__guards: if abs(off) <= delta3:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x__guards: if abs(off5) <= delta5:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x_outside_limits: outside = np.flatnonzero((theta < lim[:, 0]) | (theta >= lim[:, 1]))':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x_outside_limits: outside = np.flatnonzero((theta <= lim[:, 0]) | (theta > lim[:, 1]))':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.rotations.x__rotation_log_one: if cos <= ROTATION_LOG_NEAR_PI_COS:           # below −1 by rounding too: the batch\'s branch at π':
        'equivalent: at cos equal to the threshold the batch path it hands over to takes its regular branch '
        '(cos < threshold there), the same operations on the same values as this one\'s',
    'ref_impl.ik.rotations.x__rotation_log_one: s = np.linalg.norm(w, axis=None)':
        'equivalent on this machine: for a 3-vector, numpy\'s norm without an axis (a dot product) and with '
        'axis=-1 (a reduction of squares, as the batch) gave the same bits on 200 000 random vectors; the '
        'single path keeps the batch\'s form, so that no BLAS can make them differ',
    'ref_impl.ik.rotations.x__rotation_log_one: s = np.linalg.norm(w, )':
        'equivalent on this machine: the same as axis=None (see there)',
    'ref_impl.ik.rotations.x__rotation_log_one: return w * (np.arctan2(s, cos) / s if s > 0 else 2.0)':
        'equivalent: s = |w| = 0 means w = 0 (signs of zero kept by any finite factor), so w·2 = w·1',
    'ref_impl.ik.rotations.x_pose_error_unchecked: dp = np.einsum("...KI,...K->...I", R, T_target[..., :3, 3] - T[..., :3, 3])':
        'equivalent: einsum subscripts are labels; upper-case letters name the same contraction',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: axis *= np.where(np.sum(axis * w[near_pi], +1, keepdims=True) < 0, -1.0, 1.0)':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: axis *= np.where(np.sum(axis * w[near_pi], -1, keepdims=True) <= 0, -1.0, 1.0)':
        'equivalent: Σ axis·w = 0 only at exactly π, where u·π and −u·π are the same rotation',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: axis /= np.linalg.norm(axis, axis=+1, keepdims=True)':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: axis /= np.where(np.sum(axis * w[near_pi], -1, keepdims=True) < 0, -1.0, 1.0)':
        'equivalent: the factor is ±1, and dividing by ±1 is multiplying by it',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1) / 2, -1.0, 2.0)   # |cos| ≤ 1 up to rounding':
        'equivalent in practice: (tr R − 1)/2 leaves [−1, 1] only by rounding (≤ 2 u); arctan2 and the symmetric-part axis do not see that',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1) / 2, -1.0, None)   # |cos| ≤ 1 up to rounding':
        'equivalent in practice: (tr R − 1)/2 leaves [−1, 1] only by rounding (≤ 2 u); arctan2 and the symmetric-part axis do not see that',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1) / 2, -2.0, 1.0)   # |cos| ≤ 1 up to rounding':
        'equivalent in practice: (tr R − 1)/2 leaves [−1, 1] only by rounding (≤ 2 u); arctan2 and the symmetric-part axis do not see that',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1) / 2, None, 1.0)   # |cos| ≤ 1 up to rounding':
        'equivalent in practice: (tr R − 1)/2 leaves [−1, 1] only by rounding (≤ 2 u); arctan2 and the symmetric-part axis do not see that',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: k = np.argmax(np.diagonal(B, axis1=-2, axis2=-1), axis=+1)':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: near_pi = cos <= ROTATION_LOG_NEAR_PI_COS':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: scale = np.where(s > 0, angle / s, 2.0)':
        'equivalent: where s = 0 the skew part w is 0, so the scale multiplies zero (and next to π the symmetric part replaces it)',
    'ref_impl.ik.rotations.x_rotation_log_unchecked: with np.errstate(divide="ignore"):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.ik.rotations.x_rotation_log_unchecked: with np.errstate(invalid="ignore", ):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.ik.rotations.x_rotation_log_unchecked: with np.errstate(invalid="ignore", divide=None):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.ik.rotations.x_rotation_log_unchecked: with np.errstate(invalid=None, divide="ignore"):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.ik.trajectories.x__steps: if not ratio < MAX_VIA_POINTS:                   # also catches an overflow to inf':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x_wrist_centre_reach: return (lo - atol < da <= hi + atol) or (lo - atol <= db <= hi + atol), min(da, db), lo, hi':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x_wrist_centre_reach: return (lo - atol <= da < hi + atol) or (lo - atol <= db <= hi + atol), min(da, db), lo, hi':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x_wrist_centre_reach: return (lo - atol <= da <= hi + atol) or (lo - atol < db <= hi + atol), min(da, db), lo, hi':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik.section5.x_wrist_centre_reach: return (lo - atol <= da <= hi + atol) or (lo - atol <= db < hi + atol), min(da, db), lo, hi':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl._validate.x_check_pose: (~(np.abs(det - 1) < POSE_DET_ATOL),':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl._validate.x_check_pose: for bad, what in ((~(ortho < POSE_ORTHO_ATOL),              # NaN (from overflow) is refused too':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl._validate.x_check_pose: lambda i: f"rotation has det {det[i]:.6g}, not +1 (a mirror)" if (det[i] < 0) or True else':
        'equivalent (dead branch): a rotation within POSE_ORTHO_ATOL of orthonormal (checked first) has |det| within POSE_DET_ATOL of 1 (the derivation in tolerances.py), so the det check fires only for mirrors (det ≈ −1), where every variant of this test picks the mirror message',
    'ref_impl._validate.x_check_pose: lambda i: f"rotation has det {det[i]:.6g}, not +1 (a mirror)" if det[i] < 1 else':
        'equivalent (dead branch): a rotation within POSE_ORTHO_ATOL of orthonormal (checked first) has |det| within POSE_DET_ATOL of 1 (the derivation in tolerances.py), so the det check fires only for mirrors (det ≈ −1), where every variant of this test picks the mirror message',
    'ref_impl._validate.x_check_pose: lambda i: f"rotation has det {det[i]:.6g}, not +1 (a mirror)" if det[i] <= 0 else':
        'equivalent (dead branch): a rotation within POSE_ORTHO_ATOL of orthonormal (checked first) has |det| within POSE_DET_ATOL of 1 (the derivation in tolerances.py), so the det check fires only for mirrors (det ≈ −1), where every variant of this test picks the mirror message',
    'ref_impl._validate.x__rotation_defects: with np.errstate(invalid="ignore"):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl._validate.x__rotation_defects: with np.errstate(over="ignore", ):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl._validate.x__rotation_defects: with np.errstate(over="ignore", invalid=None):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl._validate.x__rotation_defects: with np.errstate(over=None, invalid="ignore"):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.ik.rotations.x_rotation_exp: with np.errstate(over=None):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.ik.rotations.x_rotation_log: P = np.zeros(R.shape[:-2] + (5, 4))':
        "equivalent: check_pose reads P's rotation block and row 3 only (and all entries for finiteness, where a fifth zero row is finite)",
    'ref_impl.ik._numpy.x_solve: bound_mm, bound_rad = 0.0, 1.0':
        'equivalent: bound_mm and bound_rad are read only once events[k] > 0, and the guard branch that increments events[k] sets both first',
    'ref_impl.ik._numpy.x_solve: bound_mm, bound_rad = 1.0, 0.0':
        'equivalent: bound_mm and bound_rad are read only once events[k] > 0, and the guard branch that increments events[k] sets both first',
    'ref_impl.ik._numpy.x_solve: if events[k] and ep < options.tol_mm + bound_mm and er <= options.tol_rad + bound_rad:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x_solve: if events[k] and ep <= options.tol_mm + bound_mm and er < options.tol_rad + bound_rad:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x_solve: if not big < options.max_step:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.ik._numpy.x_solve: state, detail = Status.MAX_ITERATIONS, "XXXX"':
        'equivalent: the initial message is replaced before any failure is reported',
    'ref_impl.jacobian.x_jacobian: for start in range(0, len(flat), ):':
        'equivalent: with step 1 each start begins a chunk of CHUNK rows; overlapping chunks write the same rows with the same values (more work, the same result)',
    'ref_impl.kinematics.x_dh_transform: off = np.abs(ca * ca + sa * sa - 1.0) >= RIGID_ATOL':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.kinematics.x_dh_transform: theta, d, a, ca, sa = _broadcast(names, [as_real_array(x, n, None) for x, n, u in':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("RAD", "mm", "mm", "1", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("XXradXX", "mm", "mm", "1", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("rad", "MM", "mm", "1", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("rad", "XXmmXX", "mm", "1", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("rad", "mm", "MM", "1", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("rad", "mm", "XXmmXX", "1", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("rad", "mm", "mm", "1", "XX1XX")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.kinematics.x_dh_transform: units = ("rad", "mm", "mm", "XX1XX", "1")':
        "message: the units only enter as_real_array's error message",
    'ref_impl.robots.x__angle_finding: ok = deviation < GEOMETRY_ATOL_RAD':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x__closest_points: if den < PARALLEL_RAD ** 2:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x__distance_finding: ok = abs(d) < GEOMETRY_ATOL':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_chain_geometry: axes.append(_unit(T[:3, :3] @ np.asarray(j.axis, )))':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_chain_geometry: axes.append(_unit(T[:3, :3] @ np.asarray(j.axis, dtype=None)))':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: "l2 and √(l3² + λ4²) nonzero" if l2 > GEOMETRY_ATOL and R >= GEOMETRY_ATOL else':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: "l2 and √(l3² + λ4²) nonzero" if l2 >= GEOMETRY_ATOL and R > GEOMETRY_ATOL else':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: P1, O1 = _closest_points(p[0], u[1], p[1], u[1])':
        "equivalent in practice: axes 1 and 2 are perpendicular here (to 1 µrad, checked above), so the foot on axis 2 of any point of axis 1 is the common normal's foot O₁, and P₁ moves only along z₀, which radial and arm project out",
    'ref_impl.robots.x_classify: _angle_finding(u, 3, 4, False), _angle_finding(u, 4, 5, None)]':
        "equivalent: None is falsy like False for _angle_finding's `parallel`",
    'ref_impl.robots.x_classify: _angle_finding(u, 3, 4, None), _angle_finding(u, 4, 5, False)]':
        "equivalent: None is falsy like False for _angle_finding's `parallel`",
    'ref_impl.robots.x_classify: arm = (O1 - P1) + ((O1 - P1) @ z0) * z0':
        'equivalent: O₁ − P₁ is the common normal of axes 1 and 2, so it is ⊥ z₀ and its z₀ component (added or subtracted) is 0',
    'ref_impl.robots.x_classify: axes = np.asarray(axes, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: axes = np.asarray(axes, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: elif np.linalg.norm(arm) >= GEOMETRY_ATOL:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: ez = np.array([0.0, 0.0, 2.0])':
        'equivalent: ez scaled by 2 keeps the sign of u₀·ez',
    'ref_impl.robots.x_classify: f"det ⁶J₆ ≡ 0: " + ("axes 2 and 3 coincide (l2 = 0)" if l2 < GEOMETRY_ATOL':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: findings += [_angle_finding(u, 0, 1, False), _angle_finding(u, 1, 2, True), _angle_finding(u, 2, 3, None),':
        "equivalent: None is falsy like False for _angle_finding's `parallel`",
    'ref_impl.robots.x_classify: findings += [_angle_finding(u, 0, 1, None), _angle_finding(u, 1, 2, True), _angle_finding(u, 2, 3, False),':
        "equivalent: None is falsy like False for _angle_finding's `parallel`",
    'ref_impl.robots.x_classify: findings.append(Finding(Condition.NON_DEGENERATE, l2 > GEOMETRY_ATOL and R >= GEOMETRY_ATOL, min(l2, R), "mm",':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: findings.append(Finding(Condition.NON_DEGENERATE, l2 >= GEOMETRY_ATOL and R > GEOMETRY_ATOL, min(l2, R), "mm",':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: flange = np.asarray(flange, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: flange = np.asarray(flange, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: if np.linalg.norm(radial) >= GEOMETRY_ATOL:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_classify: lam1, l1 = float(z0 @ (O1 + O0)), float(x0 @ (O1 - O0))':
        'equivalent: O₀ is on axis 1 level with the vendor base origin, so z₀·O₀ = 0 and z₀·(O₁ + O₀) = z₀·(O₁ − O₀)',
    'ref_impl.robots.x_classify: limits = np.asarray(limits, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: limits = np.asarray(limits, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: points = np.asarray(points, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_classify: points = np.asarray(points, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_opw_vendor_chain: lim = np.tile([-math.pi, math.pi], (N_JOINTS, 1)) if limits is None else np.asarray(limits, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_opw_vendor_chain: lim = np.tile([-math.pi, math.pi], (N_JOINTS, 1)) if limits is None else np.asarray(limits, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_robot_from_opw: if abs(params.b) * MM_PER_M >= GEOMETRY_ATOL:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.robots.x_robot_from_opw: joint_signs=tuple(signs), joint_offsets=tuple(x - 0.0 for x in offsets), tool=OPW_TOOL,':
        'equivalent: OPW_OFFSETS − OPW_SIGNS·offsets is never −0.0 (x − y = −0.0 needs x = −0.0; OPW_OFFSETS holds +0.0 and π/2), so x + 0.0 and x − 0.0 are both x',
    'ref_impl.robots.x_robot_from_opw: lim = np.tile([-math.pi, math.pi], (N_JOINTS, 1)) if limits is None else np.asarray(limits, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_robot_from_opw: lim = np.tile([-math.pi, math.pi], (N_JOINTS, 1)) if limits is None else np.asarray(limits, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.robots.x_robot_from_opw: lim = np.tile([-math.pi, math.pi], (N_JOINTS, 2)) if limits is None else np.asarray(limits, dtype=np.float64)':
        'equivalent: np.tile(…, (6, 2)) repeats [−π, π] along each row; columns 0 and 1, the only ones read, are the same',
    'ref_impl.robots.x_robot_from_opw: signs = np.asarray(OPW_SIGNS) / np.asarray(params.sign_corrections)':
        'equivalent: sign_corrections are ±1 (checked by OpwParameters), and dividing by ±1 is multiplying by it',
    'ref_impl.singularities.x__shifts_within: angles = np.asarray(angles, )':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.singularities.x__shifts_within: angles = np.asarray(angles, dtype=None)':
        'equivalent: without dtype=float64 an int input stays int only until np.sin/np.cos or a product with a float, which give the same float64 values (the argument is a real array)',
    'ref_impl.singularities.x__shifts_within: with np.errstate(invalid=None):':
        "equivalent: numpy's errstate only decides whether a RuntimeWarning is printed",
    'ref_impl.singularities.x__shoulder_breakpoints: return np.unique(np.clip(points, None, upper2))':
        'equivalent in practice: _solve_sinusoid returns base + 2πk with k from ceil((lower − base)/2π) and the loop bounded by upper, so every point is in [lower, upper] up to one rounding of the sum: the clip moves a breakpoint by at most an ulp',
    'ref_impl.singularities.x__shoulder_breakpoints: return np.unique(np.clip(points, lower2, None))':
        'equivalent in practice: _solve_sinusoid returns base + 2πk with k from ceil((lower − base)/2π) and the loop bounded by upper, so every point is in [lower, upper] up to one rounding of the sum: the clip moves a breakpoint by at most an ulp',
    'ref_impl.singularities.x__solve_sinusoid: if M == 0.0 or abs(C) >= M:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.singularities.x__solve_sinusoid: while base + 2 * math.pi * k < upper:':
        'equivalent in practice: the two comparisons differ only where two computed floats are bit-for-bit equal',
    'ref_impl.singularities.x_locus_reachability: at_point, between = inside[:n].any(+1), inside[n:].any(-1)':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1 (inside is (m, 2))',
    'ref_impl.singularities.x_locus_reachability: at_point, between = inside[:n].any(-1), inside[n:].any(+1)':
        'equivalent: on the 2-D arrays here axis=+1 is axis=-1 (inside is (m, 2))',
    'ref_impl.singularities.x_locus_reachability: wrist_zeros = np.pi * np.arange(math.ceil(lo5 / math.pi), math.floor(hi5 / math.pi) + 2)':
        'equivalent: the extra candidate (⌊hi5/π⌋ + 1)·π lies above hi5 and the filter on the next line removes it',
    'ref_impl.singularities.x_locus_reachability: wrist_zeros = wrist_zeros[(wrist_zeros >= lo5) | (wrist_zeros <= hi5)]':
        'equivalent in practice: the candidates kπ, ⌈lo5/π⌉ ≤ k ≤ ⌊hi5/π⌋, already lie in [lo5, hi5] (up to the rounding of kπ), so the filter keeps them all either way',
    # crosscheck.libraries
    'crosscheck.libraries.pinocchio.x_clik: J = pin.computeFrameJacobian(m.model, m.data, q, pin.LOCAL)':
        "equivalent: the DH model (model_from_dh) has two frames, and frame 6's id is 1, the value of pin.LOCAL; "
        "the reference frame's default is LOCAL",
    "crosscheck.render.verify.x_draw_figures: cross = next((c.data for c in result.checks if c.name == \"crosscheck\" or c.data is not None), None)":
        "equivalent: the checks run in the order pose, crosscheck, proofs, loci, ik (run_checks) and the pose "
        "check carries no data, so the first check with data is the crosscheck's",
    # crosscheck.verify.command
    'crosscheck.verify.command.x_command: out = sys.stdout if (stdout is None) and False else stdout':
        'equivalent: print(file=None) writes to sys.stdout, which the unmutated line picks for stdout=None '
        '(not so for stderr: print(file=None) would write there to stdout, and the tests catch it)',
    # crosscheck.verify.chain
    'crosscheck.verify.chain.x__bound: return 0.0 if (value is None) and False else value':
        'equivalent: a moving joint reaching this line has its bound (a revolute joint without both is refused before, a continuous one without both returns CONTINUOUS_RANGE_RAD above)',
    'crosscheck.verify.chain.x__bound: return 1.0 if value is None else value':
        'equivalent: a moving joint reaching this line has its bound (a revolute joint without both is refused before, a continuous one without both returns CONTINUOUS_RANGE_RAD above)',
    'crosscheck.verify.chain.x_snap_right_angles: snap = (j.rpy_half_unit >= 0) & (np.abs(change) <= j.rpy_half_unit) & (change != 0)':
        'equivalent: where the half unit is 0 (an angle not written), |change| ≤ 0 leaves only change = 0, which change != 0 excludes',
    # crosscheck.compare.samples
    'crosscheck.compare.samples.x_n_random_default: text = os.environ.get("CROSSCHECK_N", )':
        'equivalent: os.environ.get returns the variable\'s text whenever it is set; unset, None (the default default) and "" both take the `if not text` branch to DEFAULT_N_RANDOM',
    'crosscheck.compare.samples.x_n_random_default: text = os.environ.get("CROSSCHECK_N", None)':
        'equivalent: os.environ.get returns the variable\'s text whenever it is set; unset, None and "" both take the `if not text` branch to DEFAULT_N_RANDOM',
    # crosscheck.ik.scenarios
    'crosscheck.ik.scenarios.x_via_point_joint_distances: if not np.isnan(theta[1]):':
        'equivalent in practice: ik.solve_trajectory (numpy and numba backends) marks an unsolved via-point by a whole row of NaN and a solved one by six finite values, so theta[0] and theta[1] are NaN together on every TrajectoryResult; only a hand-made trajectory with a partly NaN row could tell them apart',
    'crosscheck.ik.scenarios.x_via_point_joint_distances: truth = np.asarray(nearest(robot, theta, T), )':
        "equivalent: as dtype=None: any numeric return of `nearest` is promoted to float64 by θ' − truth, so the distances are the same",
    'crosscheck.ik.scenarios.x_via_point_joint_distances: truth = np.asarray(nearest(robot, theta, T), dtype=None)':
        "equivalent: for every numeric return of `nearest` (list of floats, float32/int/bool array) θ' − truth is promoted to float64 by the subtraction with the float64 θ', so max|θ' − truth| is the same; only a non-numeric return (e.g. strings, which float64 would parse) differs",
    # crosscheck.libraries.opw
    'crosscheck.libraries.opw.x_nearest_continuation: dist = np.where(branches.exists, np.max(np.abs(np.nan_to_num(diff, )), axis=-1), np.inf)':
        "equivalent: NaN entries of diff come only from branches with a NaN (exists False), whose distance np.where replaces by inf anyway; an existing branch's diff is finite, which nan_to_num leaves as it is",
    'crosscheck.libraries.opw.x_nearest_continuation: found = np.isfinite(np.take_along_axis(dist, slot[..., None], )[..., 0])':
        "equivalent: numpy 2.4's take_along_axis defaults to axis=-1 (signature (arr, indices, axis=-1))",
    'crosscheck.libraries.opw.xǁSolverǁforward: flat = np.ascontiguousarray(theta.reshape(-2, 6))':
        "equivalent: numpy 2.4's reshape takes any negative size as the one unknown dimension: reshape(-2, 6) is reshape(-1, 6) ((3, 6) from 18 entries, checked)",
    # crosscheck.libraries.pinocchio
    'crosscheck.libraries.pinocchio.x_clik: J = pin.computeFrameJacobian(m.model, m.data, q, m.frame_id, )':
        'equivalent: the 4-argument overload of computeFrameJacobian is the LOCAL frame Jacobian (pinocchio 4.1; measured bit-identical on the URDF model)',
    'crosscheck.libraries.pinocchio.x_clik: if np.linalg.norm(err) <= eps:':
        'equivalent in practice: differs only where ‖log6‖ is bit-for-bit equal to eps',
    'crosscheck.libraries.pinocchio.x_path_ik: np.array([o[2] for o in out], ))':
        'equivalent: an array of Python ints is int64 by default (numpy 2.4, every platform)',
    'crosscheck.libraries.pinocchio.x_path_ik: np.array([o[2] for o in out], dtype=None))':
        'equivalent: an array of Python ints is int64 by default (numpy 2.4, every platform)',
    # crosscheck.libraries.pytorch_kinematics
    'crosscheck.libraries.pytorch_kinematics.x__fk_tensor: return c.chain.forward_kinematics_tensor(th, analytical_grad=None)[c.end_index]':
        "equivalent: forward_kinematics_tensor takes the analytical backward only `if th.requires_grad and analytical_grad`; None is falsy like False, so torch's own autograd runs either way",
    'crosscheck.libraries.pytorch_kinematics.x__tensor: return torch.as_tensor(np.atleast_2d(np.asarray(q, dtype=np.float64)), )':
        "equivalent: the array handed to torch.as_tensor is already float64 (np.asarray(q, dtype=np.float64)); without dtype torch keeps the array's dtype, which is DTYPE",
    'crosscheck.libraries.pytorch_kinematics.x__tensor: return torch.as_tensor(np.atleast_2d(np.asarray(q, dtype=np.float64)), dtype=None)':
        "equivalent: the array handed to torch.as_tensor is already float64 (np.asarray(q, dtype=np.float64)); dtype=None keeps the array's dtype, which is DTYPE",
    'crosscheck.libraries.pytorch_kinematics.x__transform: return pk.Transform3d(matrix=torch.tensor(pose_to_metres(T_mm), ).unsqueeze(0), dtype=DTYPE)':
        'equivalent: pose_to_metres returns a float64 ndarray (placements and tips are float64 arrays), and torch.tensor of a float64 ndarray without dtype is float64',
    'crosscheck.libraries.pytorch_kinematics.x__transform: return pk.Transform3d(matrix=torch.tensor(pose_to_metres(T_mm), dtype=DTYPE).unsqueeze(0), )':
        "equivalent: Transform3d(matrix=M) uses dtype only to build an identity (matrix None) or to convert pos/rot, neither given here; its dtype is M's (self.dtype = self._matrix.dtype), float64",
    'crosscheck.libraries.pytorch_kinematics.x__transform: return pk.Transform3d(matrix=torch.tensor(pose_to_metres(T_mm), dtype=DTYPE).unsqueeze(0), dtype=None)':
        "equivalent: Transform3d(matrix=M, dtype=...) uses dtype only to build an identity (matrix None) or to convert pos/rot, neither given here; its dtype is M's (self.dtype = self._matrix.dtype), float64",
    'crosscheck.libraries.pytorch_kinematics.x__transform: return pk.Transform3d(matrix=torch.tensor(pose_to_metres(T_mm), dtype=None).unsqueeze(0), dtype=DTYPE)':
        'equivalent: pose_to_metres returns a float64 ndarray (placements and tips are float64 arrays), and torch.tensor of a float64 ndarray is float64 with dtype=None',
    'crosscheck.libraries.pytorch_kinematics.x_chain_exact: return chain_from_placements(np.array(placements), np.tile([0.0, 0.0, 1.0], (7, 1)), fixed[6])':
        'equivalent: chain_from_placements zips the axes with the 6 placements, so a 7th axis is never read',
    'crosscheck.libraries.pytorch_kinematics.x_chain_exact: return chain_from_placements(np.array(placements), np.tile([0.0, 0.0, 2.0], (6, 1)), fixed[6])':
        'equivalent: pk.Joint normalises its axis (frame.py: self.axis / self.axis.norm()), and (0, 0, 2)/2 is (0, 0, 1) exactly',
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_placements: joint=pk.Joint("tip", offset=_transform(tip), dtype=DTYPE))':
        "equivalent: pk.Joint's joint_type defaults to 'fixed'",
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_placements: joint=pk.Joint("tip", offset=_transform(tip), joint_type="fixed", ))':
        "equivalent: a fixed joint's axis (float32 by pk.Joint's default dtype) is read only by Frame.get_transform, which pytorch-kinematics 0.10 never calls; Chain.axes and SerialChain._serial_dof_axes take the axes of moving joints only, and the tip's offset is the float64 _transform(tip)",
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_placements: joint=pk.Joint("tip", offset=_transform(tip), joint_type="fixed", dtype=None))':
        "equivalent: a fixed joint's axis (here float32 instead of float64) is read only by Frame.get_transform, which pytorch-kinematics 0.10 never calls; Chain.axes and SerialChain._serial_dof_axes take the axes of moving joints only, and the tip's offset is the float64 _transform(tip)",
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_placements: root = pk.Frame(f"{end_link}/root", link=pk.Link(f"{end_link}/root"), )':
        "equivalent: the root's joint is replaced by SerialChain.__init__ (frames[0].joint = Joint()), and pk.Frame without joint makes that same default Joint() for the inner Chain: fixed, no offset, its axis never read",
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_placements: root = pk.Frame(f"{end_link}/root", link=pk.Link(f"{end_link}/root"), joint=None)':
        "equivalent: the root's joint is replaced by SerialChain.__init__ (frames[0].joint = Joint()), and pk.Frame(joint=None) makes that same default Joint() for the inner Chain: fixed, no offset, its axis never read",
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_placements: root = pk.Frame(f"{end_link}/root", link=pk.Link(f"{end_link}/root"), joint=pk.Joint(dtype=None))':
        "equivalent: the root's joint is replaced by SerialChain.__init__ (frames[0].joint = Joint()); in the inner Chain it is fixed with no offset, so its (float32) axis is never read",
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_urdf: chain = pk.build_serial_chain_from_urdf(urdf_text.encode("UTF-8"), end_link)   # lxml wants bytes':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8", the same bytes',
    'crosscheck.libraries.pytorch_kinematics.x_chain_from_urdf: with contextlib.redirect_stdout(None), contextlib.redirect_stderr(notes):':
        "equivalent: the library's URDF parser writes its notes only to stderr (xml_reflection.core.on_error_stderr; no print or sys.stdout anywhere in pytorch_kinematics/urdf.py or urdf_parser_py), so the stdout redirect captures nothing either way and parser_notes is the same",
    'crosscheck.libraries.pytorch_kinematics.x_jacobian_autodiff: W = Rt @ T[:, :3, :4]':
        "equivalent in practice: W gets a fourth column Rt @ p that no entry read (W[:, i, j], i, j < 3) uses and no gradient reaches; the entries read are the same 3-term dot products of Rt's rows with R's columns",
    'crosscheck.libraries.pytorch_kinematics.x_jacobian_autodiff: return torch.cat([v, w], dim=+1).sum(dim=0)                           # (6,)':
        'equivalent: v and w are both (N, 3): dim +1 and dim -1 are the same (last) dimension',
    'crosscheck.libraries.pytorch_kinematics.x_jacobian_autodiff: v = (Rt @ T[:, :3, 3:5])[..., 0]':
        'equivalent: T is (N, 4, 4), so T[:, :3, 3:5] is T[:, :3, 3:4] (a slice stops at the end of the axis)',
    'crosscheck.libraries.pytorch_kinematics.x_jacobian_autodiff: w = 0.5 * torch.stack([W[:, 2, 1] - W[:, 1, 2], W[:, 0, 2] - W[:, 2, 0], W[:, 1, 0] - W[:, 0, 1]], +1)':
        'equivalent: torch.stack of three (N,) tensors: dim +1 and dim -1 are the same (last) dimension of the (N, 3) result',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: q = sol.solutions[:, 0, :].numpy().astype(None)':
        'equivalent: astype(None) is astype(float64), and the solutions are float64 already',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: q0 = torch.as_tensor(theta, )':
        "equivalent: theta comes float64 from path_inputs, and as_tensor keeps the array's dtype",
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: q0 = torch.as_tensor(theta, dtype=None)':
        "equivalent: theta comes float64 from path_inputs, and as_tensor keeps the array's dtype",
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: return PathIKStep(q, ok, np.full(len(theta), int(sol.iterations), ))':
        'equivalent: np.full with a Python int fill is int64 by default (numpy 2.4, every platform)',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: return PathIKStep(q, ok, np.full(len(theta), int(sol.iterations), dtype=None))':
        'equivalent: np.full with a Python int fill is int64 by default (numpy 2.4, every platform)',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: sol = solver.solve(pk.Transform3d(matrix=torch.as_tensor(M, ), dtype=DTYPE))':
        'equivalent: M is a float64 array (pose_to_metres), and as_tensor keeps its dtype',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: sol = solver.solve(pk.Transform3d(matrix=torch.as_tensor(M, dtype=DTYPE), ))':
        'equivalent: Transform3d given a matrix keeps the matrix and its dtype (self.dtype = self._matrix.dtype); the float32 default is read only without a matrix or for pos/rot',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: sol = solver.solve(pk.Transform3d(matrix=torch.as_tensor(M, dtype=DTYPE), dtype=None))':
        'equivalent: Transform3d given a matrix keeps the matrix and its dtype (self.dtype = self._matrix.dtype); its dtype argument is read only without a matrix or for pos/rot',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: sol = solver.solve(pk.Transform3d(matrix=torch.as_tensor(M, dtype=None), dtype=DTYPE))':
        'equivalent: M is a float64 array (pose_to_metres), and as_tensor keeps its dtype',
    'crosscheck.libraries.pytorch_kinematics.x_path_ik: solver.initial_config = q0.reshape(len(theta), 6).clone()':
        'equivalent: PseudoInverseIK.solve reshapes an initial_config of M·num_retries·DOF elements to (-1, DOF), so (m, 6) and (m, 1, 6) give the same start',
    'crosscheck.libraries.pytorch_kinematics.xǁPytorchKinematicsǁchain_providers: chains = [parsed, chain_from_placements(chain.placements, chain.axes, chain.tip, )]':
        "equivalent: the exact chain's end link is then named END_FRAME instead of the file's tip; chain_from_placements makes up every name from end_link alone (no collision is possible), and the chain is held only in the providers' closures, whose FK and Jacobians are identical: Provider exposes library, path, fk, jacobian and bounds, no name of the chain",
    # crosscheck.libraries.rtb
    'crosscheck.libraries.rtb.x_jacob0: J = np.stack([fn(qk) for qk in flat]) if len(flat) else np.zeros((0, 6, 7))':
        'equivalent: with no configuration the array is empty, and an empty array reshapes to (0, 6, 6) whatever its other axes',
    'crosscheck.libraries.rtb.x_jacob0: J = np.stack([fn(qk) for qk in flat]) if len(flat) else np.zeros((0, 7, 6))':
        'equivalent: with no configuration the array is empty, and an empty array reshapes to (0, 6, 6) whatever its other axes',
    'crosscheck.libraries.rtb.x_manipulability: w = np.atleast_1d(np.asarray(m.robot.manipulability(flat, axes="all"), dtype=np.float64))':
        'equivalent: "yoshikawa" is the default method of Robot.manipulability (roboticstoolbox 1.5.0)',
    'crosscheck.libraries.rtb.x_manipulability: w = np.atleast_1d(np.asarray(m.robot.manipulability(flat, method="YOSHIKAWA", axes="all"), dtype=np.float64))':
        'equivalent: the toolbox picks the method by method.lower().startswith("yoshi")',
    'crosscheck.libraries.rtb.x_manipulability: w = np.atleast_1d(np.asarray(m.robot.manipulability(flat, method="yoshikawa", ), dtype=np.float64))':
        'equivalent: "all" is the default axes of Robot.manipulability (roboticstoolbox 1.5.0)',
    'crosscheck.libraries.rtb.x_manipulability: w = np.atleast_1d(np.asarray(m.robot.manipulability(flat, method="yoshikawa", axes="all"), ))':
        'equivalent: the toolbox fills w = np.zeros(n), float64, so asarray keeps float64',
    'crosscheck.libraries.rtb.x_manipulability: w = np.atleast_1d(np.asarray(m.robot.manipulability(flat, method="yoshikawa", axes="all"), dtype=None))':
        'equivalent: the toolbox fills w = np.zeros(n), float64, so asarray keeps float64',
    'crosscheck.libraries.rtb.x_path_ik: q.append(np.asarray(sol.q, ))':
        'equivalent: sol.q is the float64 q of the search (q0 float64 from path_inputs, or a random float64 restart)',
    'crosscheck.libraries.rtb.x_path_ik: q.append(np.asarray(sol.q, dtype=None))':
        'equivalent: sol.q is the float64 q of the search (q0 float64 from path_inputs, or a random float64 restart)',
    'crosscheck.libraries.rtb.x_path_ik: return PathIKStep(np.array(q), np.array(ok), np.array(it, ))':
        'equivalent: an array of Python ints is int64 by default (numpy 2.4, every platform)',
    'crosscheck.libraries.rtb.x_path_ik: return PathIKStep(np.array(q), np.array(ok), np.array(it, dtype=None))':
        'equivalent: an array of Python ints is int64 by default (numpy 2.4, every platform)',
    # crosscheck.report
    'crosscheck.report.x_refresh_readme: readme.write_text(new, encoding="UTF-8")':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    'crosscheck.report.x_refresh_readme: start, end = text.index(README_BEGIN) + len(README_BEGIN), text.rindex(README_END)':
        'survives: index and rindex differ only for a README holding the end marker (with its ``` fence) twice; a killing test would need a README with two example blocks, a layout README.md does not have and refresh_readme does not define (it refreshes "the" example)',
    'crosscheck.report.x_refresh_readme: start, end = text.rindex(README_BEGIN) + len(README_BEGIN), text.index(README_END)':
        'survives: index and rindex differ only for a README holding the begin marker (with its ``` fence) twice; a killing test would need a README with two example blocks, a layout README.md does not have and refresh_readme does not define (it refreshes "the" example)',
    'crosscheck.report.x_refresh_readme: text = readme.read_text(encoding="UTF-8")':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    'crosscheck.report.x_write_index: (out_dir / "README.md").write_text(index, encoding="UTF-8")':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    'crosscheck.report.x_write_verdicts: (out_dir / VERDICTS_FILE).write_text(verdicts.dumps(layer), encoding="UTF-8")':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    # crosscheck.urdf
    'crosscheck.urdf.xǁSerialChainǁlink_matrices: following = np.concatenate([self.placements[1:], self.tip[None]], )':
        "equivalent: axis=0 is np.concatenate's default",
    'crosscheck.urdf.xǁSerialChainǁlink_matrices: q = np.asarray(q, )':
        "survives: as dtype=None: the same matrices for every numeric q (axis_angle_matrix converts θ to float64); only str/bool/complex q differ, which the original accepts and the mutant refuses (TypeError from ref_impl's gate); a killing test would pin the laxer behaviour",
    'crosscheck.urdf.xǁSerialChainǁlink_matrices: q = np.asarray(q, dtype=None)':
        "survives: for every numeric q (int, float32, float64, nested lists) ri.axis_angle_matrix converts θ to float64 itself, so the matrices are the same; the two differ only for non-numeric q (str, bool, complex), which the original converts ('0.5' → 0.5, True → 1.0, the imaginary part dropped with a ComplexWarning) and the mutant leaves to axis_angle_matrix's gate, which refuses them with TypeError. A killing test would have to require that a chain accepts strings or booleans as joint values, the laxer behaviour (reported as a finding: the original bypasses ref_impl's entry gate)",
    # crosscheck.verdicts
    'crosscheck.verdicts.x_dumps: return json.dumps(verdicts, ensure_ascii=None, indent=1, sort_keys=True) + "\\n"':
        'equivalent: json.dumps only tests ensure_ascii for truth (C encoder and Python encoder alike): None, like False, writes non-ASCII characters as they are',
    # crosscheck.verify.corpus
    'crosscheck.verify.corpus.x_compare_opw: chain = ur.serial_chain(model.path(info.base, info.tip), )':
        'equivalent: as the tip None above: the tip (default "") only names the link in an error that the accepted path cannot raise; the chain is the same',
    'crosscheck.verify.corpus.x_compare_opw: chain = ur.serial_chain(model.path(info.base, info.tip), None)':
        'equivalent: serial_chain uses its tip only in the ValueError "no moving joint between the root and {tip!r}"; compare_opw builds the chain from the path base → tip that classify_source already accepted (urdf_geometry refuses a chain without a moving joint with a VerifyInputError, so no VerifyResult exists for it), and the chain returned does not depend on the tip',
    'crosscheck.verify.corpus.x_compare_opw: return OpwComparison(result, "", dp, dr, *_opw_bounds(params, entry.opw.read_text(encoding="UTF-8"), departure), dh)':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    'crosscheck.verify.corpus.x_right_angle_departure: near = (j.rpy_half_unit >= 0) & (np.abs(change) <= 2 * j.rpy_half_unit)':
        'equivalent: a half unit is never negative, and where it is 0 (an angle written exactly, or absent) the second factor admits only change == 0, which adds 0 to the total',
    # crosscheck.verify.output
    'crosscheck.verify.output.x__earlier_report: obj = json.loads(report.read_text(encoding="UTF-8"))':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    'crosscheck.verify.output.x__file_mode: mask = os.umask(19)':
        "equivalent: the umask set here is a probe, put back at once to the value the call returns (the process's own); 0o023 instead of 0o022 could only be seen by a file another thread creates between the two os.umask calls",
    'crosscheck.verify.output.x__write: with os.fdopen(fd, "w", encoding="UTF-8") as f:':
        'equivalent: codec names are looked up case-insensitively: "UTF-8" is the codec "utf-8"',
    'crosscheck.verify.output.x_write_report: _write(out, REPORT_JSON, json.dumps(result.to_json(), indent=1, ensure_ascii=None) + "\\n")':
        'equivalent: ensure_ascii=None is falsy like False: JSONEncoder keeps non-ASCII characters as they are (with indent=1 the C encoder is not used, and the Python one only tests the truth of ensure_ascii)',
}

STATUS_DETECTED = {"killed", "timeout", "caught by type check"}
#: What `mutmut results` says of a mutant a stopped run did not finish: neither detected nor survived.
STATUS_NOT_RUN = {"not checked", "check was interrupted by user"}
#: run, and not detected: what --recheck runs again
STATUS_UNDETECTED = {"survived", "no tests", "suspicious", "segfault", "skipped"}
#: Verdict prefixes: "equivalent: why" (no test can tell), "message: ..." (the mutant changes only the
#: characters of an error message, which tests match by content, not byte for byte).
EQUIVALENT, MESSAGE = "equivalent", "message"


def _changed_lines(diff: str) -> tuple[list[str], list[str], list[str]]:
    """(removed, added, context before the first change) lines of a unified diff, without markers."""
    removed, added, before = [], [], []
    for ln in diff.splitlines():
        if ln.startswith(("---", "+++", "@@")):
            continue
        if ln.startswith("-"):
            removed.append(ln[1:])
        elif ln.startswith("+"):
            added.append(ln[1:])
        elif not removed and not added:
            before.append(ln[1:])
    return removed, added, before


def _inside_raise(line: str, before: list[str]) -> bool:
    """`line` is part of a raise statement: it contains `raise `, or it continues one whose
    parentheses are still open (the nearest `raise ` line above and the lines between)."""
    if "raise " in line:
        return True
    for i in range(len(before) - 1, -1, -1):
        if "raise " in before[i]:
            seg = "".join(before[i:])
            return seg.count("(") > seg.count(")")
    return False


#: Validation helpers whose string arguments (the argument's name, its unit, what was expected) only
#: enter the error message they raise.
MESSAGE_HELPERS = ("require_robot", "_require", "as_joint_array", "as_joint_vector", "as_real_array", "real_array",
                   "real_scalar", "finite_scalar", "positive_scalar", "nonnegative_scalar", "integer", "check_bool",
                   "as_pose", "as_poses", "poses_array", "check_pose", "check_rigid")
_STRING = re.compile(r"""[rfbu]{0,2}"[^"]*"|[rfbu]{0,2}'[^']*'""")


def _without_strings(line: str) -> str:
    """The line with every string literal (f-strings included) and None replaced by S, and a trailing
    S argument dropped, so that two lines differing only in a message's text compare equal."""
    out = _STRING.sub("S", line)
    out = re.sub(r"\bNone\b", "S", out)
    return re.sub(r",\s*S?\s*\)", ")", out).strip()


def message_text_only(diff: str) -> bool:
    """The mutant only alters what an error message says: a string (or f-string) inside a `raise`,
    or a string argument of a validation helper (MESSAGE_HELPERS) that only enters its message."""
    removed, added, before = _changed_lines(diff)
    if len(removed) != 1 or len(added) != 1 or removed[0] == added[0]:
        return False
    old, new = removed[0], added[0]
    if _without_strings(old) != _without_strings(new):
        return False
    return _inside_raise(old, before) or any(re.search(rf"\b{h}\(", old) for h in MESSAGE_HELPERS)


def verdict_of(m: "Mutant") -> str:
    """The verdict of a mutant that no test detects: VERDICTS by key, else the message rule, else ""."""
    if m.key in VERDICTS:
        return VERDICTS[m.key]
    if message_text_only(m.diff):
        return f"{MESSAGE}: only the characters of an error message change; tests match the message's content"
    return ""


@dataclass
class Mutant:
    name: str
    status: str
    function: str = ""
    module: str = ""
    diff: str = ""
    verdict: str = ""
    stage: str = ""

    @property
    def key(self) -> str:
        plus = [ln[1:].strip() for ln in self.diff.splitlines() if ln.startswith("+") and not ln.startswith("+++")]
        return f"{self.function}: {' | '.join(plus)}"


@dataclass
class Summary:
    mutants: list[Mutant] = field(default_factory=list)
    hand: list[tuple[HandMutant, str]] = field(default_factory=list)
    seconds_mutmut: float = 0.0
    #: the stages mutmut was stopped in by --minutes (the mutants it had not run are "not run")
    stopped_stages: list[str] = field(default_factory=list)
    #: per stage: the commit whose tree it copied ("+changes": with uncommitted changes), its mutmut time [s]
    commits: dict[str, str] = field(default_factory=dict)
    #: per stage: the earlier commits whose results of the mutants it did not run again it keeps (--recheck)
    same_as: dict[str, list[str]] = field(default_factory=dict)
    seconds: dict[str, float] = field(default_factory=dict)
    seconds_hand: float = 0.0
    #: per stage (its work directory's name), the test files run against its mutants
    tests: dict[str, list[str]] = field(default_factory=dict)


def _env(compiled_ik: bool = False) -> dict[str, str]:
    env = dict(os.environ)
    env.pop("MUTATION_COMPILED_IK", None)
    if compiled_ik:                        # tests/conftest.py: the stage's tests may run the compiled IK
        env["MUTATION_COMPILED_IK"] = "1"
    env.pop("PYTHONPATH", None)            # mutmut puts mutants/ first; nothing must shadow it
    # mutmut's timeout is a CPU-time limit ([tool.mutmut] timeout_*): one thread per run, so that a BLAS
    # or torch thread pool does not multiply a run's CPU time by the cores (--max-children runs share them)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(var, "1")
    return env


def _mutmut() -> list[str]:
    exe = Path(sys.executable).with_name("mutmut")
    if exe.exists():
        return [str(exe)]
    found = shutil.which("mutmut")
    if not found:
        raise SystemExit("mutmut is not installed: pip install mutmut==3.8.1")
    return [found]


def _module(name: str) -> str:
    """The module of a mutmut name or glob: "ref_impl.ik.x_lin__mutmut_3", "ref_impl.ik.*" → "ref_impl.ik"."""
    return re.sub(r"\.(?:x[_ǁ].*|\*)$", "", name)


def _config() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mutmut"]


def _check_selection(config: dict) -> None:
    """Every file mutmut mutates has a selected function glob (a package's glob, "ref_impl.ik.*",
    covers its modules), and every glob names a mutated file."""
    modules = {p.removesuffix(".py").removesuffix("/__init__").replace("/", ".") for p in config["only_mutate"]}
    globbed = {_module(g) for g in SELECTION}
    uncovered = {m for m in modules if not any(m == g or m.startswith(g + ".") for g in globbed)}
    if uncovered or globbed - modules:
        raise SystemExit(f"SELECTION and [tool.mutmut] only_mutate disagree: {sorted(uncovered | (globbed - modules))}")


def not_run_names(mutants: list[Mutant], statuses: frozenset[str] | set[str] = STATUS_NOT_RUN) -> list[str]:
    """The mutmut names (or globs, "function__mutmut_*", where every mutant of a function is left) of the
    mutants not run (or of those whose status is in `statuses`): few enough arguments for one command line."""
    left = collections.defaultdict(list)
    total = collections.Counter(m.function for m in mutants)
    for m in mutants:
        if m.status in statuses:
            left[m.function].append(m.name)
    return [f"{fn}__mutmut_*" if len(names) == total[fn] else name
            for fn, names in left.items() for name in (names[:1] if len(names) == total[fn] else names)]


def stage_record(work: Path, stage_dir: Path) -> tuple[float, bool, str]:
    """(mutmut seconds, stopped, commit copied) of a stage: its own timing.json and tree.json, else
    those an earlier version of this script kept for the whole work directory ("unknown" if none)."""
    name = stage_dir.name if stage_dir != work else "all"
    timing = next((f for f in (stage_dir / "timing.json", work / "timing.json") if f.exists()), None)
    t = json.loads(timing.read_text(encoding="utf-8")) if timing is not None else {}
    seconds = t.get("seconds", t.get("stages", {}).get(name, t.get("mutmut", 0.0)))
    tree = next((f for f in (stage_dir / "tree.json", work / "tree.json") if f.exists()), None)
    commit = json.loads(tree.read_text(encoding="utf-8"))["commit"] if tree is not None else "unknown"
    return seconds, t.get("stopped", False), commit


def same_mutants_as(stage_dir: Path) -> tuple[str, ...]:
    """The earlier commits whose results a stage's copy keeps (its tree.json; `StageRecord.same_mutants_as`)."""
    tree = stage_dir / "tree.json"
    return tuple(json.loads(tree.read_text(encoding="utf-8")).get("same_mutants_as", [])) if tree.exists() else ()


# -- the record that outlives the work directory -----------------------------------------------------

#: Every mutant's result, per stage, committed beside mutation.md: the work directory (build/, which git
#: ignores) goes with the checkout, this file does not.  A stage whose directory is gone is read from it
#: (mutation.md), and --resume goes on from it in a fresh copy of the commit the stage copied.
RESULTS = ROOT / "benchmarks" / "mutation-results.json"

#: mutmut's statuses (mutmut/stats.py), one letter each in RESULTS.
STATUS_CODE = {"killed": "k", "timeout": "t", "caught by type check": "c", "survived": "s", "no tests": "n",
               "suspicious": "u", "segfault": "f", "skipped": "x", "not checked": "-",
               "check was interrupted by user": "i"}
CODE_STATUS = {code: status for status, code in STATUS_CODE.items()}


@dataclass
class StageRecord:
    """One stage as RESULTS keeps it: the commit it copied, its mutmut time [s], whether it was stopped,
    the files it mutated and the tests it ran, each mutant's status (by mutmut name, in mutmut's order)
    and the diff of each one not detected."""

    commit: str
    seconds: float
    stopped: bool
    only_mutate: list[str]
    tests: list[str]
    status: dict[str, str]
    diffs: dict[str, str]
    #: earlier commits whose results it keeps: the mutants a --recheck did not run again (their functions'
    #: source the same there, `changed_functions`) keep the status those trees' tests gave them
    same_mutants_as: list[str] = field(default_factory=list)


def encode_status(status: dict[str, str]) -> dict[str, str]:
    """{mutant name: status} → {function: one letter per mutant 1, 2, … ("." for a number not there)}."""
    by_function: dict[str, dict[int, str]] = collections.defaultdict(dict)
    for name, st in status.items():
        function, number = name.rsplit("__mutmut_", 1)
        if st not in STATUS_CODE:
            raise SystemExit(f"{name}: mutmut status {st!r} has no code in STATUS_CODE")
        by_function[function][int(number)] = STATUS_CODE[st]
    return {fn: "".join(codes.get(i, ".") for i in range(1, max(codes) + 1)) for fn, codes in by_function.items()}


def decode_status(encoded: dict[str, str]) -> dict[str, str]:
    """The inverse of `encode_status`."""
    return {f"{fn}__mutmut_{i}": CODE_STATUS[code] for fn, codes in encoded.items()
            for i, code in enumerate(codes, start=1) if code != "."}


def load_records(path: Path) -> tuple[dict[str, StageRecord], dict | None]:
    """(stage name → StageRecord, the hand mutants' saved results or None) of RESULTS, empty if absent."""
    if not path.exists():
        return {}, None
    data = json.loads(path.read_text(encoding="utf-8"))
    stages = {name: StageRecord(st["commit"], st["seconds"], st["stopped"], st["only_mutate"], st["tests"],
                                decode_status(st["status"]), st["diffs"], st.get("same_mutants_as", []))
              for name, st in data["stages"].items()}
    return stages, data.get("hand")


def save_records(path: Path, stages: dict[str, StageRecord], hand: dict | None) -> None:
    data = {"about": "benchmarks/mutation.py's record of every mutant's result per stage, which its runs render "
                     "and --resume goes on from; status: one letter per mutant __mutmut_1, 2, …: "
                     + ", ".join(f"{c} {s}" for s, c in STATUS_CODE.items()),
            "stages": {name: {"commit": r.commit, "seconds": round(r.seconds, 1), "stopped": r.stopped,
                              "only_mutate": r.only_mutate, "tests": r.tests,
                              **({"same_mutants_as": r.same_mutants_as} if r.same_mutants_as else {}),
                              "status": encode_status(r.status),
                              "diffs": dict(sorted(r.diffs.items()))}
                       for name, r in sorted(stages.items())},
            "hand": hand}
    path.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def merged(fresh: list[Mutant], record: StageRecord | None, commit: str, same_as: tuple[str, ...] = ()
           ) -> list[Mutant]:
    """A stage's mutants as its work directory has them, each one it did not run (a resumed copy runs only
    those the record had not; a rechecked one, those no test had detected) given the record's status and
    diff, if the record is of the same commit or of one in `same_as` (`StageRecord.same_mutants_as`)."""
    if record is None or (record.commit != commit and record.commit not in same_as):
        return fresh
    for m in fresh:
        if m.status in STATUS_NOT_RUN and record.status.get(m.name, m.status) not in STATUS_NOT_RUN:
            m.status, m.diff = record.status[m.name], record.diffs.get(m.name, "")
            m.verdict = verdict_of(m) if m.status not in STATUS_DETECTED else ""
    return fresh


def recorded_mutants(name: str, record: StageRecord) -> list[Mutant]:
    """A stage's mutants from its record alone (its work directory is gone)."""
    out = []
    for mutant, st in record.status.items():
        function = mutant.rsplit("__mutmut_", 1)[0]
        m = Mutant(mutant, st, function, _module(function), record.diffs.get(mutant, ""), stage=name)
        if st not in STATUS_DETECTED | STATUS_NOT_RUN:
            m.verdict = verdict_of(m)
        out.append(m)
    return out


def recreate_stage(sdir: Path, record: StageRecord) -> None:
    """The stage's work directory afresh: the tree of the commit it copied (git archive), its files to
    mutate and its tests, as the record names them, and the earlier commits whose results it keeps
    (tree.json, for `merged`)."""
    if record.commit.endswith("+changes") or record.commit == "unknown":
        raise SystemExit(f"{sdir.name}: the record's run copied a tree with uncommitted changes "
                         f"({record.commit}): it cannot be resumed; run the stage afresh")
    if sdir.exists():
        shutil.rmtree(sdir)
    sdir.mkdir(parents=True)
    archive = subprocess.run(["git", "archive", "--format=tar", record.commit, "--", *COPY], cwd=ROOT,
                             capture_output=True)
    if archive.returncode != 0:
        raise SystemExit(f"{sdir.name}: git archive {record.commit} failed: {archive.stderr.decode()[-500:]}")
    subprocess.run(["tar", "-x", "-C", str(sdir)], input=archive.stdout, check=True)
    write_config(sdir, "only_mutate", record.only_mutate)
    write_config(sdir, "pytest_add_cli_args_test_selection", record.tests)
    (sdir / "tree.json").write_text(json.dumps({"commit": record.commit, "same_mutants_as": record.same_mutants_as}),
                                    encoding="utf-8")


def _functions(text: str, module: str) -> tuple[dict[str, str], str]:
    """({mutmut function name: its source, decorators included}, the rest of the file): the top-level
    functions (module.x_name) and the methods (module.xǁClassǁname) mutmut mutates, and every other
    line but the blank ones."""
    lines = text.splitlines(keepends=True)
    spans: dict[str, tuple[int, int]] = {}

    def first_line(node) -> int:
        return min([node.lineno, *(d.lineno for d in node.decorator_list)])

    for node in ast.parse(text).body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            spans[f"{module}.x_{node.name}"] = (first_line(node), node.end_lineno)
        elif isinstance(node, ast.ClassDef):
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    spans[f"{module}.xǁ{node.name}ǁ{item.name}"] = (first_line(item), item.end_lineno)
    inside = {i for a, b in spans.values() for i in range(a, b + 1)}
    return ({name: "".join(lines[a - 1:b]) for name, (a, b) in spans.items()},
            "".join(ln for i, ln in enumerate(lines, start=1) if i not in inside and ln.strip()))


def changed_functions(old: str, new: str, files: list[str]) -> set[str]:
    """The mutmut names of the functions of `files` whose source differs between commits `old` and
    `new`, as globs: "module.x_f" for a function, "module.*" for every function of a file that differs
    outside its functions (its imports, constants or classes' other lines reach every mutant)."""
    changed: set[str] = set()
    for f in files:
        texts = []
        for commit in (old, new):
            show = subprocess.run(["git", "show", f"{commit}:{f}"], cwd=ROOT, capture_output=True, text=True)
            if show.returncode != 0:
                raise SystemExit(f"--recheck: git show {commit}:{f} failed: {show.stderr.strip()[-300:]}")
            texts.append(show.stdout)
        if texts[0] == texts[1]:
            continue
        module = f.removesuffix(".py").removesuffix("/__init__").replace("/", ".")
        (fa, rest_a), (fb, rest_b) = (_functions(t, module) for t in texts)
        if rest_a != rest_b:
            changed.add(f"{module}.*")
        else:
            changed |= {name for name in fa.keys() | fb.keys() if fa.get(name) != fb.get(name)}
    return changed


def _of(mutant: str, functions: set[str]) -> bool:
    """Whether `mutant` is of one of `functions` (names or globs, `changed_functions`)."""
    function = mutant.rsplit("__mutmut_", 1)[0]
    return any(fnmatch.fnmatchcase(function, g) for g in functions)


def recheck_record(record: StageRecord, head: str) -> tuple[StageRecord, set[str]]:
    """(the record to recheck at commit `head`, the functions to run afresh): the same stage, copied
    from `head`; the mutants of a function whose source differs from the record's commit
    (`changed_functions`) are not the record's: they leave the record and all run again."""
    if head == "unknown":
        raise SystemExit("--recheck: no commit to copy (git rev-parse HEAD failed)")
    changed = changed_functions(record.commit, head, record.only_mutate)
    same = list(dict.fromkeys([*record.same_mutants_as, record.commit]))
    keep = [m for m in record.status if not _of(m, changed)]
    return StageRecord(head, record.seconds, record.stopped, record.only_mutate, record.tests,
                       {m: record.status[m] for m in keep}, {m: d for m, d in record.diffs.items() if m in keep},
                       [c for c in same if c != head]), changed


def _git(*args: str) -> str:
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True).stdout.strip()


def _head() -> str:
    """HEAD's commit (a copy made by `recreate_stage` is its tree, whatever the work tree holds)."""
    return _git("rev-parse", "--short", "HEAD") or "unknown"


def _commit() -> str:
    """The work tree's commit, with "+changes" if the work tree differs from it."""
    return _head() + ("+changes" if _git("status", "--porcelain", "--", *COPY) else "")


def copy_tree(dest: Path) -> None:
    dest.mkdir(parents=True, exist_ok=True)
    for name in COPY:
        src, dst = ROOT / name, dest / name
        if dst.is_dir():
            shutil.rmtree(dst)
        if src.is_dir():
            shutil.copytree(src, dst, ignore=shutil.ignore_patterns("__pycache__", ".pytest_cache", ".hypothesis"))
        else:
            shutil.copy2(src, dst)


def test_selection(config: dict) -> list[str]:
    """The configured test files, then OPTIONAL_TESTS."""
    files = list(config["pytest_add_cli_args_test_selection"])
    extra = [t for t in OPTIONAL_TESTS if (ROOT / t).exists()]
    missing = [t for t in files if not (ROOT / t).exists()]
    if missing:
        raise SystemExit(f"[tool.mutmut] selects test files that do not exist: {missing}")
    return files + [t for t in extra if t not in files]


def write_config(work: Path, key: str, values: list[str]) -> None:
    """Rewrite the list `key` of the copied pyproject's [tool.mutmut] with `values`."""
    path = work / "pyproject.toml"
    text = path.read_text(encoding="utf-8")
    new = f"{key} = [\n" + "".join(f'    "{v}",\n' for v in values) + "]"
    text, n = re.subn(rf"^{key} = \[[^\]]*\]", new, text, flags=re.M)
    if n != 1:
        raise SystemExit(f"could not find {key} in pyproject.toml")
    path.write_text(text, encoding="utf-8")


def stage_files(config: dict, stage: Stage) -> list[str]:
    """The files of [tool.mutmut] only_mutate that the stage's globs mutate."""
    globbed = {_module(g) for g in stage.globs}
    return [f for f in config["only_mutate"]
            if (m := f.removesuffix(".py").removesuffix("/__init__").replace("/", ".")) in globbed
            or any(m.startswith(g + ".") for g in globbed)]


def stage_tests(config: dict, stage: Stage) -> list[str]:
    files = test_selection(config) if stage.tests is None else [*stage.tests, *OPTIONAL_TESTS]
    missing = [t for t in files if not (ROOT / t).exists() and t not in OPTIONAL_TESTS]
    if missing:
        raise SystemExit(f"stage {stage.name} selects test files that do not exist: {missing}")
    return list(dict.fromkeys(t for t in files if (ROOT / t).exists()))


#: How long a stopped mutmut may take to stop its workers and save its results before it is killed [s]:
#: mutmut 3.8.1 goes on after SIGINT while its workers run (measured: more than 5 min), and it saves each
#: result as it comes, so waiting longer only runs mutants whose results the kill then loses.
STOP_GRACE_S = 30


#: How often the run looks for the orphans of its mutants [s] (`reap_orphans`).
REAP_EVERY_S = 15


def reap_orphans(group: int) -> int:
    """Kill the processes of process group `group` whose parent has gone (parent pid 1): the worker
    processes of a report build that a mutant started (crosscheck.report.build's pool) outlive the
    mutant's process when mutmut kills it at its time limit, and would go on taking the cores.
    Returns how many were killed."""
    killed = 0
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == 1 and int(fields[2]) == group:     # state ppid pgrp ...
            with contextlib.suppress(OSError):
                os.kill(int(stat.parent.name), signal.SIGKILL)
                killed += 1
    return killed


def run_mutmut(work: Path, max_children: int, minutes: float | None, names: list[str], compiled_ik: bool
               ) -> tuple[float, bool]:
    """(seconds, stopped): mutmut run on `names` (globs or mutant names) in `work`, stopped once `minutes`
    have passed or when this script is interrupted (SIGINT), after which the script goes on to write the
    record.  mutmut saves each mutant's result as it comes; on SIGINT mutmut 3.8.1 goes on while its
    workers run, so after STOP_GRACE_S it is killed with them, and only the mutants in flight are lost
    (not run).  The orphans of its mutants are reaped as it runs (`reap_orphans`)."""
    cmd = ["nice", *_mutmut(), "run", "--max-children", str(max_children), *names]
    start = time.monotonic()
    deadline = None if minutes is None else start + 60 * minutes
    stopped = False
    with open(work / "mutmut-run.log", "w", encoding="utf-8") as log:
        proc = subprocess.Popen(cmd, cwd=work, env=_env(compiled_ik), stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
        try:
            try:
                while (rc := proc.poll()) is None:
                    if deadline is not None and time.monotonic() >= deadline:
                        raise subprocess.TimeoutExpired(cmd, 60 * minutes)
                    time.sleep(REAP_EVERY_S if deadline is None else
                               max(0.0, min(REAP_EVERY_S, deadline - time.monotonic())))
                    reap_orphans(proc.pid)
            except (subprocess.TimeoutExpired, KeyboardInterrupt):    # --minutes, or Ctrl-C
                stopped = True
                proc.send_signal(signal.SIGINT)
                try:
                    rc = proc.wait(timeout=STOP_GRACE_S)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    rc = proc.wait()
        finally:
            if proc.poll() is None:            # interrupted from outside: take mutmut and its workers along
                os.killpg(proc.pid, signal.SIGKILL)
            reap_orphans(proc.pid)
    if rc != 0 and not stopped:
        tail = (work / "mutmut-run.log").read_text(encoding="utf-8", errors="replace").replace("\r", "\n")[-3000:]
        raise SystemExit(f"mutmut run failed (exit {rc}); the end of {work / 'mutmut-run.log'}:\n{tail}")
    return time.monotonic() - start, stopped


def stage_dirs(work: Path) -> list[tuple[Path, tuple[str, ...]]]:
    """(directory, globs) of each stage run in `work` (a run from before the stages: `work` itself)."""
    if (work / "mutants").is_dir():
        return [(work, SELECTION)]
    return [(work / st.name, st.globs) for st in STAGES if (work / st.name / "mutants").is_dir()]


def read_results(work: Path, globs: tuple[str, ...], diffs: bool = True, stage: str = "") -> list[Mutant]:
    """Every mutant of `globs` in the stage whose work directory `work` is (named `stage`): its status
    and, with diffs, each undetected one's diff and verdict."""
    out = subprocess.run([*_mutmut(), "results", "--all", "true"], cwd=work, env=_env(), capture_output=True,
                         text=True, check=True).stdout
    mutants = []
    for line in out.splitlines():
        m = re.fullmatch(r"\s+(\S+): (.+)", line)
        if m and any(fnmatch.fnmatch(m.group(1), g) for g in globs):
            name = m.group(1)
            function = name.rsplit("__mutmut_", 1)[0]
            module = _module(function)
            mutants.append(Mutant(name, m.group(2).strip(), function, module, stage=stage))
    if not mutants:
        raise SystemExit(f"no mutmut results for the selection in {work}:\n{out[-2000:]}")
    if not diffs:
        return mutants
    undetected = [mu for mu in mutants if mu.status not in STATUS_DETECTED | STATUS_NOT_RUN]
    diffs = _diffs(work, [mu.name for mu in undetected])
    for mu in undetected:
        mu.diff = diffs[mu.name]
        mu.verdict = verdict_of(mu)
    return mutants


_DIFF_SCRIPT = """
import json, sys
from pathlib import Path
from mutmut.mutation.diff_apply import get_diff_for_mutant
names = json.load(sys.stdin)
print(json.dumps({n: get_diff_for_mutant(n, path=Path(p)) for n, p in names}))
"""


def _diffs(work: Path, names: list[str]) -> dict[str, str]:
    """The unified diff of each mutant, in one process (mutmut's own diff function); `mutmut show`
    per mutant if that internal function is not there."""
    def source(name: str) -> str:                  # a module's file, or its package's __init__.py
        stem = _module(name).replace(".", "/")
        return stem + ".py" if (work / "mutants" / (stem + ".py")).exists() else stem + "/__init__.py"

    pairs = [(n, source(n)) for n in names]
    run = subprocess.run([sys.executable, "-c", _DIFF_SCRIPT], cwd=work, env=_env(), input=json.dumps(pairs),
                         capture_output=True, text=True)
    if run.returncode == 0:
        return json.loads(run.stdout)
    return {n: subprocess.run([*_mutmut(), "show", n], cwd=work, env=_env(), capture_output=True, text=True).stdout
            for n in names}


def _pytest_args(config: dict, files: list[str]) -> list[str]:
    return ["-x", "-q", *config.get("pytest_add_cli_args", []), *files]


def run_hand_mutants(work: Path, config: dict, files: list[str], known: dict | None = None
                     ) -> list[tuple[HandMutant, str]]:
    """Each hand mutant applied to a fresh copy of the tree and the tests run; known: results of an
    earlier run to keep, by mutant (a mutant not in it, or that survived there, is run again)."""
    results = []
    for i, hm in enumerate(HAND_MUTANTS):
        if known is not None and known.get(hm, "survived") != "survived":
            results.append((hm, known[hm]))
            continue
        tree = work / "hand" / f"m{i:02d}"
        if tree.exists():
            shutil.rmtree(tree)
        copy_tree(tree)
        path = tree / hm.path
        src = path.read_text(encoding="utf-8")
        if src.count(hm.old) != 1:
            results.append((hm, f"stale: the original text occurs {src.count(hm.old)} times"))
            continue
        path.write_text(src.replace(hm.old, hm.new), encoding="utf-8")
        env = _env() | {"PYTHONPATH": str(tree)}
        ordered = [*hm.first, *(f for f in files if f not in hm.first)]
        rc = subprocess.run(["nice", sys.executable, "-m", "pytest", *_pytest_args(config, ordered)], cwd=tree, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
        results.append((hm, {0: "survived", 1: "killed"}.get(rc, f"killed (pytest exit {rc})")))
        shutil.rmtree(tree)
    return results


def score(mutants: list[Mutant], hand: list[tuple[HandMutant, str]]) -> dict[str, int]:
    """Counts over mutmut's and the hand mutants: detected, equivalent, message, total (of the mutants
    that ran), and not_run (left out of total: a stopped run did not reach them)."""
    not_run = sum(m.status in STATUS_NOT_RUN for m in mutants)
    return {
        "detected": sum(m.status in STATUS_DETECTED for m in mutants) + sum(s.startswith("killed") for _, s in hand),
        "equivalent": sum(m.verdict.startswith(EQUIVALENT) for m in mutants),
        "message": sum(m.verdict.startswith(MESSAGE) for m in mutants),
        "total": len(mutants) - not_run + len(hand),
        "not_run": not_run,
    }


def percent(c: dict[str, int], strict: bool = False) -> float:
    """Detected over the non-equivalent mutants (strict: message-text mutants count as survivors)."""
    denominator = c["total"] - c["equivalent"] - (0 if strict else c["message"])
    return 100.0 * c["detected"] / max(denominator, 1)


def render(summary: Summary, command: str) -> str:
    mutants, hand = summary.mutants, summary.hand
    c = score(mutants, hand)
    version = subprocess.run([sys.executable, "-c", "import importlib.metadata as m; print(m.version('mutmut'))"],
                             capture_output=True, text=True).stdout.strip()
    lines = [
        "# Mutation score",
        "",
        "Generated by `benchmarks/mutation.py`; do not edit by hand.",
        "",
        f"**{percent(c):.1f} %** of the non-equivalent mutants are killed ({percent(c, strict=True):.1f} % if the "
        f"{c['message']} mutants that only change an error message's characters count as survivors): "
        f"{c['detected']} detected of {c['total']} mutants, {c['equivalent']} equivalent.  mutmut {version}; "
        f"runtime: mutmut {summary.seconds_mutmut / 60:.1f} min, hand mutants {summary.seconds_hand / 60:.1f} min.",
        "",
        *([f"**Not run: {c['not_run']} of the {len(mutants)} mutants.** mutmut was stopped (`--minutes`) in "
           + (", ".join(f"the {st} stage after {summary.seconds[st] / 60:.0f} min" for st in summary.stopped_stages)
              or f"a stage, {summary.seconds_mutmut / 60:.0f} min in all")
           + "; it runs first the mutants whose tests take least "
           "time, so those left are in the functions the most tests reach.  They are counted per module below "
           "and left out of every score.", ""] if c["not_run"] or summary.stopped_stages else []),
        f"Command: `{command}` (the mutmut and pytest settings are `[tool.mutmut]` in pyproject.toml).",
        "",
        "Tests run against each mutant (`pytest -x` with " + " ".join(f"`{a}`" for a in _config().get("pytest_add_cli_args", []))
        + "), per stage (one mutmut run each, `STAGES`):",
        "",
        *(f"- {name} (the tree of commit {summary.commits.get(name, 'unknown')}"
          + (f"; the mutants it did not run again keep the results of the trees of "
             f"{', '.join(summary.same_as[name])}, where their functions' source is the same"
             if summary.same_as.get(name) else "")
          + f", mutmut {summary.seconds.get(name, 0.0) / 60:.1f} min; its modules: "
          f"{', '.join(sorted({m.module for m in mutants if m.stage == name}))}): "
          + ", ".join(f"`{t}`" for t in tests) + "." for name, tests in summary.tests.items()),
        *(f"- {st.name}: **not run** in this work directory; its modules are not in the table below."
          for st in STAGES if st.name not in summary.tests and "all" not in summary.tests),
        "",
        "| module | mutants | killed | timeout | survived | no tests | equivalent | message | not run | score |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    by_module = collections.defaultdict(list)
    for m in mutants:
        by_module[m.module].append(m)
    for module in sorted(by_module):
        ms = by_module[module]
        st = collections.Counter(m.status for m in ms)
        k = score(ms, [])
        shown = f"{percent(k):.1f} %" if k["total"] else "—"
        lines.append(f"| {module} | {len(ms)} | {st['killed']} | {st['timeout']} | {st['survived']} | {st['no tests']} | "
                     f"{k['equivalent']} | {k['message']} | {k['not_run']} | {shown} |")
    killed_hand = sum(s.startswith("killed") for _, s in hand)
    lines += ["", f"## Hand mutants ({killed_hand} of {len(hand)} killed)", "",
              "mutmut does not mutate decorated functions (the verdict properties) nor module constants (the "
              "named tolerances); these edits are applied one at a time and the same tests run, the subject's own "
              "test files first (also where the selection above does not hold them).", "",
              "| file | hand mutants | killed |", "|---|---|---|"]
    per_file = collections.defaultdict(list)
    for hm, status in hand:
        per_file[hm.path].append(status.startswith("killed"))
    lines += [f"| {path} | {len(k)} | {sum(k)} |" for path, k in sorted(per_file.items())]
    lines += ["", "| file | mutant | tests run first | result |", "|---|---|---|---|"]
    lines += [f"| {hm.path} | {hm.what} | {', '.join(f'`{t}`' for t in hm.first) or '—'} | {status} |"
              for hm, status in hand]
    survivors = [m for m in mutants if m.status not in STATUS_DETECTED | STATUS_NOT_RUN
                 and not m.verdict.startswith(MESSAGE)]
    messages = [m for m in mutants if m.verdict.startswith(MESSAGE)]
    lines += ["", f"## Mutants not detected ({len(survivors)}, and {len(messages)} error-message texts)", ""]
    if not survivors:
        lines.append("None.")
    for function in sorted({m.function for m in survivors}):
        lines += [f"### `{function}`", ""]
        for m in (x for x in survivors if x.function == function):
            plus = [ln for ln in m.diff.splitlines() if ln.startswith(("+", "-")) and not ln.startswith(("+++", "---"))]
            verdict = m.verdict or "**unexplained**"
            lines += [f"- `{m.name}` ({m.status}): {verdict}", "", "  ```diff", *[f"  {ln}" for ln in plus], "  ```", ""]
    if messages:
        lines += ["### Error-message texts", "", "Only the characters of an error message change (XX…XX, case); the "
                  "tests match the message's content:", "", ", ".join(f"`{m.name}`" for m in messages), ""]
    used = {m.key for m in mutants if m.status not in STATUS_DETECTED}     # message and not-run ones too
    stale = sorted(set(VERDICTS) - used)
    if stale:
        lines += ["## Verdicts that matched no surviving mutant (killed now, or the code moved)", ""]
        lines += [f"- `{k}`" for k in stale]
    return "\n".join(lines).rstrip() + "\n"


def _saved_hand(data: dict) -> tuple[list[tuple[HandMutant, str]], float]:
    """The hand mutants' results of an earlier run (those still in HAND_MUTANTS) and its runtime [s]."""
    by_edit = {(hm.path, hm.old, hm.new): hm for hm in HAND_MUTANTS}
    return [(by_edit[(p, o, n)], st) for p, o, n, st in data["results"] if (p, o, n) in by_edit], data["seconds"]


def fold_stage(work: Path, d: Path, globs: tuple[str, ...], name: str, records: dict[str, StageRecord]
               ) -> list[Mutant]:
    """Stage `name`'s mutants as its work directory `d` has them, with what it did not run from the record,
    and the record of the stage (records[name]) rewritten from them."""
    mutmut_config = tomllib.loads((d / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mutmut"]
    seconds, stopped, commit = stage_record(work, d)
    same = same_mutants_as(d)
    mutants = merged(read_results(d, globs, stage=name), records.get(name), commit, same)
    stopped = stopped or any(m.status in STATUS_NOT_RUN for m in mutants)    # stopped, whoever stopped it
    records[name] = StageRecord(commit, seconds, stopped, mutmut_config["only_mutate"],
                                mutmut_config["pytest_add_cli_args_test_selection"],
                                {m.name: m.status for m in mutants}, {m.name: m.diff for m in mutants if m.diff},
                                list(same))
    return mutants


def main(argv: list[str] | None = None) -> int:
    global STAGES, SELECTION
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workdir", type=Path, default=ROOT / "build" / "mutmut")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "mutation.md")
    ap.add_argument("--results", type=Path, default=RESULTS, help="the record of every mutant's result, read and "
                    "rewritten (a stage without a work directory is taken from it; --resume goes on from it)")
    ap.add_argument("--max-children", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--minutes", type=float, help="stop mutmut after this many minutes; the mutants it did not run "
                    "are reported as not run and left out of the score")
    ap.add_argument("--keep", action="store_true", help="reuse the work directory (mutmut's stage still runs every "
                    "selected mutant again; the hand mutants' results are kept with --skip-hand or --rerun-survivors)")
    ap.add_argument("--resume", action="store_true", help="go on with the mutants a stopped run in --workdir did not "
                    "run (the tree must be the one it copied); implies --keep")
    ap.add_argument("--recheck", action="store_true", help="run again, in a copy of HEAD's tree (with its "
                    "committed tests), the mutants of each --stage that the record has as not detected, and all those of the "
                    "functions whose source differs from the recorded commit's; the others keep the record's status")
    ap.add_argument("--skip-hand", action="store_true",
                    help="do not run the hand mutants (reuse an earlier run's in --workdir, if any)")
    ap.add_argument("--stage", action="append", choices=[st.name for st in STAGES],
                    help="run only this stage (repeatable); the others keep what the work directory has of them")
    ap.add_argument("--only", nargs="+", metavar="GLOB", help="mutate only these of SELECTION (development)")
    ap.add_argument("--report-only", action="store_true", help="do not run mutmut: re-read its results in --workdir")
    ap.add_argument("--rerun-survivors", action="store_true",
                    help="of the hand mutants, run again only those that survived the earlier run in --workdir")
    args = ap.parse_args(argv)
    if args.minutes is not None and not args.minutes > 0:
        ap.error(f"--minutes must be a positive number of minutes, got {args.minutes:g}")
    config = _config()
    _check_selection(config)
    if args.only:                          # one stage: the tests of the stage each glob belongs to, or all
        own = [st for st in STAGES if any(fnmatch.fnmatch(g, x) or g == x for g in args.only for x in st.globs)]
        STAGES = (Stage("only", tuple(args.only), own[0].tests if len(own) == 1 else None),)
        SELECTION = tuple(args.only)
    work = args.workdir.resolve()
    summary = Summary()
    records, hand_record = load_records(args.results) if not args.only else ({}, None)
    if args.recheck and (args.resume or args.only or args.report_only or not args.stage):
        ap.error("--recheck goes with --stage, and without --resume, --only or --report-only")
    if not args.report_only:
        if work.exists() and not args.keep and not args.resume:
            shutil.rmtree(work)
        work.mkdir(parents=True, exist_ok=True)
        for stage in STAGES:
            if args.stage and stage.name not in args.stage:
                continue
            sdir = work / stage.name
            if args.recheck:
                if stage.name not in records:
                    raise SystemExit(f"--recheck: {args.results} has no record of stage {stage.name}")
                if (sdir / "mutants").is_dir():          # what its directory has, into the record first
                    fold_stage(work, sdir, stage.globs, stage.name, records)
                record, changed = recheck_record(records[stage.name], _head())
                records[stage.name] = record
                recreate_stage(sdir, record)
                before = record.seconds
                names = [*not_run_names(recorded_mutants(stage.name, record), STATUS_UNDETECTED),
                         *(g if g.endswith("*") else f"{g}__mutmut_*" for g in sorted(changed))]
            elif args.resume and (sdir / "mutants").is_dir():
                # the stage goes on in its own copy, whose commit its tree.json names (whatever the tree is now)
                before, _, commit = stage_record(work, sdir)
                names = not_run_names(merged(read_results(sdir, stage.globs, diffs=False),
                                             records.get(stage.name), commit, same_mutants_as(sdir)))
            elif args.resume and stage.name in records:
                # its directory is gone with an earlier checkout: a fresh copy of its commit, the rest by name
                recreate_stage(sdir, records[stage.name])
                before = records[stage.name].seconds
                names = not_run_names(recorded_mutants(stage.name, records[stage.name]))
            else:
                before = 0.0
                copy_tree(sdir)
                write_config(sdir, "only_mutate", stage_files(config, stage))
                write_config(sdir, "pytest_add_cli_args_test_selection", stage_tests(config, stage))
                (sdir / "tree.json").write_text(json.dumps({"commit": _commit()}), encoding="utf-8")
                names = list(stage.globs)
            took, stopped = run_mutmut(sdir, args.max_children, args.minutes, names, stage.compiled_ik) if names else (
                0.0, False)
            (sdir / "timing.json").write_text(json.dumps({"seconds": before + took, "stopped": stopped}),
                                              encoding="utf-8")
    dirs = {(d.name if d != work else "all"): (d, globs) for d, globs in stage_dirs(work)}
    for name in [*dirs, *(n for n in records if n not in dirs)]:
        if name in dirs:                                  # its work directory, what it did not run from the record
            d, globs = dirs[name]
            mutants = fold_stage(work, d, globs, name, records)
        else:                                             # the record alone: its directory went with a checkout
            mutants = recorded_mutants(name, records[name])
        r = records[name]
        summary.tests[name], summary.seconds[name], summary.commits[name], stopped = r.tests, r.seconds, r.commit, r.stopped
        summary.same_as[name] = r.same_mutants_as
        summary.mutants += mutants
        if stopped:
            summary.stopped_stages.append(name)
    summary.seconds_mutmut = sum(summary.seconds.values())
    files = test_selection(config)
    saved = work / "hand-results.json"
    earlier = json.loads(saved.read_text(encoding="utf-8")) if saved.exists() else hand_record
    if not args.skip_hand:
        known = dict(_saved_hand(earlier)[0]) if args.rerun_survivors and earlier else None
        start = time.monotonic()
        summary.hand = run_hand_mutants(work, config, files, known)
        summary.seconds_hand = time.monotonic() - start
        earlier = {"seconds": summary.seconds_hand,
                   "results": [[hm.path, hm.old, hm.new, st] for hm, st in summary.hand]}
        saved.write_text(json.dumps(earlier), encoding="utf-8")
    elif earlier:                                         # the hand mutants of an earlier run: work dir or record
        summary.hand, summary.seconds_hand = _saved_hand(earlier)
    if not args.only:
        save_records(args.results, records, earlier)
    command = "nice python benchmarks/mutation.py" + f" --max-children {args.max_children}" + "".join(
        f" --stage {name}" for name in args.stage or ()) + (
        f" --minutes {args.minutes:g}" if args.minutes else "") + (" --resume" if args.resume else "") + (
        " --keep" if args.keep and not args.resume else "") + (" --rerun-survivors" if args.rerun_survivors else "") + (
        " --recheck" if args.recheck else "") + (" --skip-hand" if args.skip_hand else "") + (
        " --report-only" if args.report_only else "")
    # --rerun-survivors: only the hand mutants that had survived ran again
    args.out.write_text(render(summary, command), encoding="utf-8")
    c = score(summary.mutants, summary.hand)
    unexplained = [m for m in summary.mutants if m.status not in STATUS_DETECTED | STATUS_NOT_RUN and not m.verdict]
    print(f"{c['detected']} of {c['total']} mutants detected, {c['equivalent']} equivalent, {c['message']} message "
          f"texts: {percent(c):.1f} % ({percent(c, strict=True):.1f} % strict); {len(unexplained)} unexplained; "
          f"{c['not_run']} not run; wrote {args.out}")
    return 1 if unexplained else 0


if __name__ == "__main__":
    raise SystemExit(main())
