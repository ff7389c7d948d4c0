"""ref_impl.accel (numba kernels) held equal to the NumPy reference; memory asserted, speed not."""
import tracemalloc
from pathlib import Path

import numpy as np

import ref_impl as ri
from ref_impl import accel
from ref_impl.tolerances import EPS, jacobian_atol, jacobian_det_atol

from helpers import random_q, worst


def test_accel_is_available_in_the_suite():
    assert accel.available()             # numba is part of the README's install


def test_kernels_cached_from_other_sources_are_compiled_afresh(monkeypatch):
    """numba keys its disk cache on accel.py alone; the kernels also compile in the (3.15) entries and
    the tolerances of other files.  When the digest of those sources differs from the one the cached
    kernels carry, every kernel's cache is emptied before the first kernel runs (spied, not done)."""
    kernels = [f for f in vars(accel).values() if isinstance(f, accel.numba.core.dispatcher.Dispatcher)]
    assert accel._entries in kernels and accel._jacobi_svd in kernels and len(kernels) > 20
    flushed, recompiled = [], []
    for f in kernels:
        monkeypatch.setattr(f._cache, "flush", lambda f=f: flushed.append(f))
    monkeypatch.setattr(accel._compiled_digest, "recompile", lambda: recompiled.append(True))
    for digest, stale in ((accel._SOURCES_DIGEST, False), (accel._SOURCES_DIGEST ^ 1, True)):
        flushed.clear(), recompiled.clear()
        monkeypatch.setattr(accel, "_SOURCES_DIGEST", digest)
        monkeypatch.setattr(accel, "_cache_checked", False)
        accel._require_numba()
        assert accel._cache_checked
        assert (sorted(map(id, flushed)), bool(recompiled)) == ((sorted(map(id, kernels)), True) if stale else ([], False))
        accel._require_numba()                                  # checked once per process
        assert len(flushed) == (len(kernels) if stale else 0)


def test_the_digest_covers_every_other_source_the_kernels_read():
    import ast
    tree = ast.parse(Path(accel.__file__).read_text())
    imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module}
    imported |= {a.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.level == 1
                 and node.module is None for a in node.names}
    assert {f"{m}.py" for m in imported} <= set(accel._COMPILED_IN), imported


def test_accel_jacobian_equals_the_numpy_closed_form(robot, rng):
    q = random_q(rng, robot)
    err = np.abs(accel.jacobian(robot, q) - ri.jacobian(robot, q))
    assert np.all(err <= jacobian_atol(robot)), worst(err)
    assert accel.jacobian(robot, q.reshape(10, -1, 6)).shape == (10, len(q) // 10, 6, 6)


def test_accel_det_equals_the_distance_form_4_1(robot, rng):
    q = random_q(rng, robot)
    bound = jacobian_det_atol(robot, ri.singular_factors(robot, q))
    err = np.abs(accel.jacobian_det(robot, q) - ri.jacobian_det(robot, q))
    assert np.all(err <= bound), worst(err / bound)


def test_accel_det_keeps_its_digits_at_the_elbow_locus_where_the_printed_form_cancels(robot, rng):
    # θ'3 = Θ'3* + ε: the distance form is accurate to a few u relative, the printed λ4C3 − l3S3 to
    # u/ε; the two compiled and NumPy distance forms agree to the few u of their five factors
    # — beside both zeros Z and Z − π and beside Z + 2π, where the nearest zero is Z + kπ, k ≠ 0
    eps = np.logspace(-12, -4, 50)
    zeros = list(ri.theta3_star_roots(robot)) + [ri.theta3_star_roots(robot)[0] + 2 * np.pi]
    for zero in zeros:
        q = random_q(rng, robot, len(eps))
        q[:, 2] = zero + eps
        q[:, 4] = 1.0                                             # away from the wrist locus
        ref = ri.jacobian_det(robot, q)
        shoulder = np.abs(ri.singular_factors(robot, q)[:, 2])
        far = shoulder > 1e-3 * robot.reach_mm                    # and from the shoulder locus
        rel = np.abs(accel.jacobian_det(robot, q) - ref)[far] / np.abs(ref[far])
        assert far.sum() >= 25 and rel.max() <= 32 * EPS, (zero, worst(rel))
        printed = np.abs(ri.jacobian_det_printed(robot, q) - ref)[far] / np.abs(ref[far])
        assert printed.max() > 1e3 * rel.max()                    # the witness can tell the two apart


def _peak_over_output(fn, n):
    tracemalloc.start()
    out = fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert out.nbytes == n * 36 * 8
    return peak / out.nbytes


def test_peak_memory_is_at_most_twice_the_output(rng):
    n = 200_000
    q = random_q(rng, ri.IRB1400, n)
    accel.jacobian(ri.IRB1400, q[:4])                   # compile first
    assert _peak_over_output(lambda: ri.jacobian(ri.IRB1400, q), n) <= 2.0
    assert _peak_over_output(lambda: accel.jacobian(ri.IRB1400, q), n) <= 2.0


def test_one_source_for_3_15():
    # the compiled (3.15) is numba's compilation of the very function NumPy evaluates
    from ref_impl.jacobian import closed_form_entries
    assert accel._entries.py_func is closed_form_entries


def test_ref_impl_imports_and_runs_without_numba():
    import subprocess
    import sys
    code = ("import sys; sys.modules['numba'] = None\n"
            "import numpy as np, ref_impl, ref_impl.accel as a\n"
            "assert not a.available()\n"
            "ref_impl.jacobian(ref_impl.IRB1400, np.zeros(6)); ref_impl.jacobian_det(ref_impl.IRB1400, np.zeros(6))\n"
            "try:\n    a.jacobian(ref_impl.IRB1400, np.zeros(6))\nexcept ModuleNotFoundError as e:\n"
            "    assert 'needs numba' in str(e)\nelse:\n    raise SystemExit('no error without numba')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
