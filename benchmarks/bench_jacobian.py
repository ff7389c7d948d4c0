"""Speed of ⁶J₆ and det ⁶J₆ on a batch of random IRB-1400 configurations, against the memory floor
(filling an (N, 6, 6) float64 array), a Python loop over Pinocchio's computeFrameJacobian(LOCAL)
and pytorch-kinematics' batched jacobian(), all measured in this one run; and the cost of one
iteration of each IK method of Section 5, as ratios to the guarded Newton step.

    .venv/bin/python benchmarks/bench_jacobian.py [--n 1000000] [--repeat 5]

Prints one table and writes it to benchmarks/results.md (timings are not part of reports/,
which must be byte-identical between runs).  Speed is measured here, never asserted in a test.
"""
from __future__ import annotations

import argparse
import platform
import statistics
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pinocchio as pin
import torch

import ref_impl as ri
from crosscheck.libraries import pinocchio as pa
from crosscheck.libraries import pytorch_kinematics as pka
from crosscheck.samples import DEFAULT_SEED, uniform_within_limits
from ref_impl import accel, ik

OUT = Path(__file__).resolve().parent / "results.md"


def median_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
        del result
    return statistics.median(times)


def peak_ratio(fn, out_bytes: int) -> float:
    """Peak traced allocation during fn, over the output size."""
    tracemalloc.start()
    result = fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    del result
    return peak / out_bytes


def pinocchio_loop(model: pa.Model, q: np.ndarray) -> np.ndarray:
    out = np.empty((len(q), 6, 6))
    for k, qk in enumerate(q):
        out[k] = pin.computeFrameJacobian(model.model, model.data, qk, model.frame_id, pin.LOCAL)
    return out


def fill(n: int) -> np.ndarray:
    a = np.empty((n, 6, 6))
    a.fill(0.0)
    return a


def ik_iteration_costs(repeat: int, n_iter: int = 2000) -> list[tuple[str, float]]:
    """Seconds per iteration of each method at regular configurations (FK, error, J, step)."""
    robot = ri.IRB1400
    rng = np.random.default_rng(DEFAULT_SEED)
    q = uniform_within_limits(robot, n_iter, rng)
    target = ri.forward_kinematics(robot, q + rng.uniform(-1e-3, 1e-3, q.shape))
    delta = ri.minimal_increment()
    opts = ik.DEFAULTS
    out = []
    for label, method, extra in (("guarded", "guarded", {}), ("plain", "plain", {}), ("dls", "dls", {}),
                                 ("dls-adaptive", "dls", {"adaptive": True, "damping": 0.05}), ("svd", "svd", {})):
        o = opts | extra

        def run():
            for k in range(n_iter):
                theta = q[k]
                if method == "guarded":
                    theta, _ = ik.apply_guards(robot, theta, np.zeros(6), np.zeros(6), delta, delta)
                e = ik.pose_error(ri.forward_kinematics(robot, theta), target[k])
                ik._step(robot, method, ri.jacobian(robot, theta), e, o)
        out.append((label, median_time(run, repeat) / n_iter))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10 ** 6)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    n, repeat = args.n, args.repeat
    robot = ri.IRB1400
    q = uniform_within_limits(robot, n, np.random.default_rng(DEFAULT_SEED))
    out_bytes = n * 36 * 8
    model = pa.model_from_dh(robot)
    chain = pka.chain_exact(robot).chain
    th = torch.as_tensor(q)
    accel.jacobian(robot, q[:8]), accel.jacobian_det(robot, q[:8])        # compile outside the timing
    J = ri.jacobian(robot, q)

    rows = {
        "memory floor: np.empty((N,6,6)).fill": median_time(lambda: fill(n), repeat),
        "ref_impl.jacobian (NumPy, chunked)": median_time(lambda: ri.jacobian(robot, q), repeat),
        "ref_impl.accel.jacobian (numba, 2 threads)": median_time(lambda: accel.jacobian(robot, q), repeat),
        "pinocchio computeFrameJacobian, Python loop": median_time(lambda: pinocchio_loop(model, q), max(1, repeat // 2)),
        "pytorch_kinematics jacobian(), batched": median_time(lambda: chain.jacobian(th), 1),
        "ref_impl.jacobian_det (4.1, NumPy)": median_time(lambda: ri.jacobian_det(robot, q), repeat),
        "ref_impl.accel.jacobian_det (4.1, numba)": median_time(lambda: accel.jacobian_det(robot, q), repeat),
        "numpy.linalg.det of the batch of J": median_time(lambda: np.linalg.det(J), repeat),
    }
    floor = rows["memory floor: np.empty((N,6,6)).fill"]
    pin_t = rows["pinocchio computeFrameJacobian, Python loop"]
    pk_t = rows["pytorch_kinematics jacobian(), batched"]
    lu_t = rows["numpy.linalg.det of the batch of J"]
    peaks = {"ref_impl.jacobian (NumPy, chunked)": peak_ratio(lambda: ri.jacobian(robot, q), out_bytes),
             "ref_impl.accel.jacobian (numba, 2 threads)": peak_ratio(lambda: accel.jacobian(robot, q), out_bytes)}
    lines = [f"# Benchmark: N = {n} random IRB-1400 configurations, float64, median of {repeat}",
             "", f"Python {platform.python_version()}, numpy {np.__version__}, pin {pin.__version__}, "
             f"torch {torch.__version__}; {torch.get_num_threads()} torch threads", "",
             "| method | N | median [s] | × floor | Pinocchio loop / this | pytorch-kinematics / this | numpy det / this | peak memory / output |",
             "|---|---|---|---|---|---|---|---|"]
    for name, t in rows.items():
        lines.append(f"| {name} | {n} | {t:.4f} | {t / floor:.2f} | {pin_t / t:.2f} | {pk_t / t:.2f} | "
                     f"{lu_t / t:.2f} | {peaks.get(name, float('nan')):.2f} |")
    lines += ["", "## One IK iteration (FK, pose error, ⁶J₆, increment), per method", "",
              "| method | µs per iteration | / guarded |", "|---|---|---|"]
    costs = ik_iteration_costs(max(1, repeat // 2))
    base = dict(costs)["guarded"]
    lines += [f"| {m} | {t * 1e6:.1f} | {t / base:.2f} |" for m, t in costs]
    text = "\n".join(lines) + "\n"
    print(text)
    OUT.write_text(text, encoding="utf-8")


if __name__ == "__main__":
    main()
