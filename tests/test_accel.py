"""ref_impl.accel (numba kernels) held equal to the NumPy reference; memory asserted, speed not."""
import tracemalloc

import numpy as np

import ref_impl as ri
from ref_impl import accel
from ref_impl.tolerances import jacobian_atol, jacobian_det_atol

from helpers import random_q, worst


def test_accel_is_available_in_the_suite():
    assert accel.available()             # numba is part of the README's install


def test_accel_jacobian_equals_the_numpy_closed_form(robot, rng):
    q = random_q(rng, robot)
    err = np.abs(accel.jacobian(robot, q) - ri.jacobian(robot, q))
    assert np.all(err <= jacobian_atol(robot)), worst(err)
    assert accel.jacobian(robot, q.reshape(10, -1, 6)).shape == (10, len(q) // 10, 6, 6)


def test_accel_det_equals_the_printed_4_1(robot, rng):
    q = random_q(rng, robot)
    bound = jacobian_det_atol(robot, ri.singular_factors(robot, q))
    err = np.abs(accel.jacobian_det(robot, q) - ri.jacobian_det_printed(robot, q))
    assert np.all(err <= bound), worst(err / bound)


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
