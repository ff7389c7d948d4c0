"""Cost of Section 5's iterative IK per iteration and per via-point, every method, compiled
(`ref_impl.ik.solve_trajectory`, backend="numba") and NumPy (backend="numpy"), against the
analytic OPW IK per pose (py-opw-kinematics through `crosscheck.libraries.opw`) and one Pinocchio
`computeFrameJacobian` call from Python, all measured in this one run; ratios stated, and the
speed goals checked against them (reported, never asserted).

    nice .venv/bin/python benchmarks/bench_ik.py [--repeat 7] [--agreement]

--peers writes a second section (its own markers): time per via-point of our methods and of the
peers (crosscheck.ik.peers: Pinocchio's example CLIK, pytorch-kinematics PseudoInverseIK, Robotics
Toolbox ikine_LM Chan/Wampler/Sugihara, OPW with branch continuity) on the same singular LINs of
every catalogue robot that reports/ik_peers.md judges (the report itself has no timings):

    nice .venv/bin/python benchmarks/bench_ik.py --peers [--peers-repeat 3]

--agreement adds how closely the compiled solver follows the NumPy reference over every IK scenario
of every catalogue robot and seeded random LINs (tests/test_ik_numba.py's comparison, run for its
figures: a few minutes, the NumPy reference being the slow part).

Writes its own section of benchmarks/results.md, between the markers below, and leaves the rest of
the file (bench_jacobian.py's) as it is.  Timings are not part of reports/.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import time
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np
import pinocchio as pin

import ref_impl as ri
from scipy.spatial.transform import RigidTransform

from crosscheck.libraries import opw
from crosscheck.libraries import pinocchio as pa
from ref_impl import ik
from ref_impl.ik import _numba

from results_md import OUT, write_section
BEGIN, END = "<!-- bench_ik:begin -->", "<!-- bench_ik:end -->"
PEERS_BEGIN, PEERS_END = "<!-- bench_ik_peers:begin -->", "<!-- bench_ik_peers:end -->"
ROBOT = ri.IRB1400
SEED = 20261215
#: LIN parameters of Section 5's scenarios: 250 mm/s at a 4 ms step, 1 mm between via-points.
SPEED_MM_S, DT_S, LENGTH_MM = 250.0, 0.004, 80.0
#: Trajectories of the batched run (two cores).
BATCH = 64
#: The methods, as the IK report names them.
METHODS = {
    "plain": ("plain", {}), "guarded": ("guarded", {}), "guarded+dls": ("guarded+dls", {}),
    "guarded+svd": ("guarded+svd", {}), "dls": ("dls", {}), "dls-adaptive": ("dls", {"adaptive": True, "damping": 0.05}),
    "svd": ("svd", {}),
}
#: Calls per timed run of a compiled LIN (a call is ~0.1 ms: 200 of them outlast the scheduler's noise).
COMPILED_CALLS = 200
#: The speed goals of the guarded IK.
GOAL_PIN_RATIO, GOAL_GUARD_OVER_PLAIN = 10.0, 1.2


def per_call(fn, repeat: int, number: int) -> float:
    """Median over `repeat` runs of the mean time of `number` calls [s]."""
    fn()
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            fn()
        runs.append((time.perf_counter() - t) / number)
    return statistics.median(runs)


def regular_lin(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A LIN of LENGTH_MM (80 via-points) from a configuration at least 0.2 away from every
    singular manifold (`singular_distances`), in a random direction, constant orientation."""
    lim = ROBOT.limits_array
    while True:
        q = rng.uniform(0.6 * lim[:, 0], 0.6 * lim[:, 1])
        d = rng.normal(size=3)
        T1 = ri.forward_kinematics(ROBOT, q)
        T1[:3, 3] += LENGTH_MM * d / np.linalg.norm(d)
        poses = ik.lin_trajectory(ROBOT, q, T1, SPEED_MM_S, DT_S, frame="flange")
        res = ik.solve_trajectory(ROBOT, q, poses, method="plain")
        if res.success and np.abs(ri.singular_distances(ROBOT, res.theta)).min() > 0.2:
            return q, poses


def wrist_lin() -> tuple[np.ndarray, np.ndarray]:
    """The LIN of O₆ through the wrist-singular pose θ' = (0, 0.3, −0.2, 0, 0, 0) (via-point 40 of
    80; θ'₄ = θ'₆ = 0 throughout), where the θ'₅ guard fires."""
    q_singular = np.array([0.0, 0.3, -0.2, 0.0, 0.0, 0.0])
    Ts = ri.forward_kinematics(ROBOT, q_singular)
    d = LENGTH_MM / 2 * np.array([0.6, 0.0, -0.8])
    T0, T1 = Ts.copy(), Ts.copy()
    T0[:3, 3] -= d
    T1[:3, 3] += d
    start = ik.solve_trajectory(ROBOT, q_singular + [0, 0, 0, 0, 0.05, 0], T0[None], method="plain",
                                options=ik.IKOptions(max_iter=100))
    return start.theta[0], ik.lin_trajectory(ROBOT, start.theta[0], T1, SPEED_MM_S, DT_S, frame="flange")


@dataclass
class Row:
    method: str
    impl: str
    lin: str
    status: str
    n: int
    iterations: int
    seconds: float              # one solve_trajectory call over the LIN (or the batch)
    kernel: float = math.nan    # its compiled part alone (`_numba.Run.execute`), compiled rows only

    @property
    def per_via_point(self) -> float:
        return self.seconds / self.n

    @property
    def per_iteration(self) -> float:
        return self.seconds / self.iterations


def solve_rows(lins: dict, repeat: int) -> list[Row]:
    rows = []
    for lin, (theta0, poses) in lins.items():
        for label, (method, opts) in METHODS.items():
            options = ik.IKOptions(**opts)
            for impl, backend, number in (("compiled", "numba", COMPILED_CALLS), ("NumPy", "numpy", 1)):
                res = ik.solve_trajectory(ROBOT, theta0, poses, method, backend=backend, options=options)
                status = "all solved" if res.success else f"{res.status[res.failed_index]} at {res.failed_index}"
                t = per_call(lambda: ik.solve_trajectory(ROBOT, theta0, poses, method, backend=backend, options=options),
                             repeat, number)
                k = kernel_time(theta0, poses, method, opts, repeat) if impl == "compiled" else math.nan
                rows.append(Row(label, impl, lin, status, len(poses), int(res.iterations.sum()), t, k))
    return rows


def kernel_time(theta0, poses, method, opts, repeat: int, number: int = 0) -> float:
    """The compiled part of one call alone: `_numba.Run.execute` on arrays already checked (one
    trajectory θ'start (6,), poses (n, 4, 4), or a batch (m, 6), (m, n, 4, 4))."""
    options = ik.IKOptions(**opts)
    batch = theta0.ndim == 2
    run = _numba.Run(ROBOT, ik.Method(method), options, options.guard_increment(ROBOT),
                     theta0 if batch else theta0[None], poses if batch else poses[None])
    return per_call(run.execute, repeat, number or COMPILED_CALLS)


def batch_rows(rng: np.random.Generator, repeat: int) -> tuple[list[Row], int]:
    lins = [regular_lin(rng) for _ in range(BATCH)]
    n = min(len(p) for _, p in lins)
    theta0, poses = np.stack([t for t, _ in lins]), np.stack([p[:n] for _, p in lins])
    rows = []
    for label in ("plain", "guarded", "dls", "svd"):
        method, opts = METHODS[label]
        options = ik.IKOptions(**opts)
        res = ik.solve_trajectories(ROBOT, theta0, poses, method, backend="numba", options=options)
        status = "all solved" if all(r.success for r in res) else "not all solved"
        t = per_call(lambda: ik.solve_trajectories(ROBOT, theta0, poses, method, backend="numba", options=options),
                     repeat, 2)
        k = kernel_time(theta0, poses, method, opts, repeat, number=2)
        rows.append(Row(label, f"compiled, {BATCH} in parallel", "regular ×64", status, BATCH * n,
                        sum(int(r.iterations.sum()) for r in res), t, k))
    return rows, numba.get_num_threads()


def pinocchio_call(rng: np.random.Generator, repeat: int) -> float:
    model = pa.model_from_dh(ROBOT)
    lim = ROBOT.limits_array
    q = rng.uniform(lim[:, 0], lim[:, 1], size=(1000, 6))

    def loop():
        for qk in q:
            pin.computeFrameJacobian(model.model, model.data, qk, model.frame_id, pin.LOCAL)
    return per_call(loop, repeat, 1) / len(q)


def opw_per_pose(poses: np.ndarray, repeat: int) -> tuple[float, float]:
    """(all eight branches of the LIN's poses in one batched call, per pose; one `inverse` call of
    the library on one pose) [s]."""
    solver = opw.solver(ROBOT)
    batched = per_call(lambda: solver.inverse(poses), repeat, 20) / len(poses)
    one = RigidTransform.from_matrix(poses[0])
    single = per_call(lambda: solver.robot.inverse(one), repeat, 200)
    return batched, single


def fixed_cost(theta0: np.ndarray, poses: np.ndarray, repeat: int) -> tuple[float, float]:
    """One compiled guarded call on a single via-point [s]: `solve_trajectory` (validation,
    dispatch, result) and `ViaPointSolver` (robot, method and options checked once, before)."""
    step = ik.ViaPointSolver(ROBOT, "guarded", backend="numba")
    step(theta0, poses[0])                                          # compile (or load the cache) outside
    return (per_call(lambda: ik.solve_trajectory(ROBOT, theta0, poses[:1], backend="numba"), repeat, 200),
            per_call(lambda: step(theta0, poses[0]), repeat, 2000))


def agreement() -> list[str]:
    """Lines for results.md: tests/test_ik_numba.py's comparison over every scenario of every
    catalogue robot and its random LINs, with the worst |Δθ'| and its ratio to `ik_solution_atol`."""
    import sys
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
    import test_ik_numba as t
    from crosscheck.ik import scenarios as ik_scenarios
    from ref_impl import tolerances

    bounds: list[float] = []
    real = t.ik_solution_atol
    t.ik_solution_atol = lambda *a: bounds.append(real(*a)) or bounds[-1]
    n_traj = n_vp = 0
    worst = (0.0, math.nan, "")
    ratio = 0.0
    decided, differ = [], []
    try:
        for name, robot in t.CATALOGUE.items():
            cases = [(s.name, s.theta_start, s.poses, {"check_limits": s.check_limits})
                     for s in ik_scenarios.scenarios(robot)]
            cases += [(f"random LIN {i + 1}", q, p, {}) for i, (q, p) in
                      enumerate(t.random_lins(robot, np.random.default_rng(t.SEED + 3), 4))]
            for case, theta0, poses, kw in cases:
                for label in t.CONFIGS:
                    ref, acc = t._both(robot, theta0, poses, label, **kw)
                    bounds.clear()
                    k_end = t.assert_same_result(robot, theta0, poses, ref, acc)
                    n_traj += 1
                    if k_end < len(poses):
                        decided.append(case)
                        if ref.status[k_end] != acc.status[k_end]:
                            differ.append(f"{name} / {case} / {label}: via-point {k_end} {ref.status[k_end]} "
                                          f"(NumPy), {acc.status[k_end]} (compiled)")
                    solved = np.flatnonzero([s.solved for s in ref.status[:k_end]])
                    n_vp += len(solved)
                    if len(solved):
                        d = np.linalg.norm(acc.theta[solved] - ref.theta[solved], axis=1)
                        i = int(np.argmax(d))
                        if d[i] > worst[0]:
                            worst = (float(d[i]), bounds[i], f"{name} / {case} / {label}, via-point {solved[i]}")
                        ratio = max(ratio, float(np.max(d / np.array(bounds))))
    finally:
        t.ik_solution_atol = real
    lines = ["## Compiled against NumPy, via-point by via-point (--agreement)", "",
             f"tests/test_ik_numba.py's comparison on {n_traj} trajectories ({len(t.CATALOGUE)} catalogue robots × "
             f"their IK scenarios and 4 seeded random LINs × {len(t.CONFIGS)} methods), {n_vp} solved via-points: "
             "the same statuses, iterations, guards fired and messages, and θ' within `ik_solution_atol` "
             f"(‖J_s⁻¹‖₂-weighted residuals, ×2). Worst |Δθ'| = {worst[0]:.3g} rad ({worst[2]}; its bound "
             f"{worst[1]:.3g} rad); worst |Δθ'| / bound = {ratio:.3g}.", "",
             f"The unprotected plain solve is compared only up to the first via-point whose start has cond(J_s) > "
             f"ILL_CONDITIONED_COND = {tolerances.ILL_CONDITIONED_COND:.3g} (from there its increments are rounding's "
             f"choice): {len(decided)} trajectories, {len(decided) - len(differ)} of them with the same status at "
             "that via-point. Those that differ:", ""]
    return lines + ([f"- {d}" for d in differ] or ["- none"]) + [""]


def verdict(ok: bool) -> str:
    return "holds" if ok else "FAILS"


def render(rows, batch, threads, pin_t, opw_batched, opw_single, one_call, load, repeat, agree=None,
           via_point=math.nan) -> str:
    by = {(r.method, r.impl, r.lin): r for r in rows}
    us = lambda s: f"{s * 1e6:.2f}"
    lines = [BEGIN, "", "# Benchmark: Section 5's iterative IK (benchmarks/bench_ik.py)", "",
             f"IRB-1400, flange LINs of {LENGTH_MM:g} mm at {SPEED_MM_S:g} mm/s and a {DT_S * 1e3:g} ms step "
             f"({int(LENGTH_MM)} via-points, 1 mm apart, constant orientation): **regular** from a configuration "
             "at least 0.2 from every singular manifold (seeded), **wrist** through the wrist-singular pose "
             "θ' = (0, 0.3, −0.2, 0, 0, 0), where the θ'5 guard fires. Each figure is the median of "
             f"{repeat} runs; a compiled run is the mean of {COMPILED_CALLS} calls of `solve_trajectory` (validation, kernel "
             "and result included). Python "
             f"{platform.python_version()}, numpy {np.__version__}, numba {numba.__version__}, pin {pin.__version__}, "
             f"py-opw-kinematics {opw.VERSION}. **Shared machine**: 2 cores shared by 7 agents, run under `nice` "
             f"(niceness {os.nice(0)}), load average {load[0]:.2f} before and {load[1]:.2f} after: absolute "
             "times are noisy, ratios taken within this run are what to read.", "",
             "## Per method: one call over the LIN", "",
             "| LIN | method | implementation | result | iterations | µs per via-point | µs per iteration | "
             "kernel only: µs per via-point / per iteration | / guarded (same LIN and implementation) | "
             "/ one Pinocchio call |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows + batch:
        g = by.get(("guarded", r.impl, r.lin))
        rel = f"{r.seconds / g.seconds:.2f}" if g else "—"
        kern = "—" if math.isnan(r.kernel) else f"{us(r.kernel / r.n)} / {us(r.kernel / r.iterations)}"
        lines.append(f"| {r.lin} | {r.method} | {r.impl} | {r.status} | {r.iterations} | {us(r.per_via_point)} | "
                     f"{us(r.per_iteration)} | {kern} | {rel} | {r.per_via_point / pin_t:.1f} |")
    lines += ["", f"Batched rows: {BATCH} regular LINs (different seeded starts, {int(LENGTH_MM)} via-points each) "
              f"in one call, `prange` over the trajectories on {threads} threads.", "",
              "## One IK iteration (FK, pose error, ⁶J₆, increment, guards), per method", "",
              "From the regular LIN above: time over iterations (a guard step counts as one); compiled: the "
              "kernel alone, NumPy: the whole call.", "",
              "| method | compiled µs | NumPy µs | compiled / guarded | NumPy / guarded | NumPy / compiled |",
              "|---|---|---|---|---|---|"]
    for m in METHODS:
        c, n = by[(m, "compiled", "regular")], by[(m, "NumPy", "regular")]
        cg, ng = by[("guarded", "compiled", "regular")], by[("guarded", "NumPy", "regular")]
        ck, cgk = c.kernel / c.iterations, cg.kernel / cg.iterations
        lines.append(f"| {m} | {us(ck)} | {us(n.per_iteration)} | {ck / cgk:.2f} | "
                     f"{n.per_iteration / ng.per_iteration:.2f} | {n.per_iteration / ck:.0f} |")
    g_reg = by[("guarded", "compiled", "regular")]
    p_reg = by[("plain", "compiled", "regular")]
    g_wr, p_wr = by[("guarded", "compiled", "wrist")], by[("plain", "compiled", "wrist")]
    gn_reg, pn_reg = by[("guarded", "NumPy", "regular")], by[("plain", "NumPy", "regular")]
    marginal = g_reg.kernel / g_reg.n
    lines += ["", "## References, same run", "",
              "| what | µs | guarded compiled per via-point (regular) / this |", "|---|---|---|",
              f"| Pinocchio `computeFrameJacobian` (LOCAL), one call from Python | {us(pin_t)} | "
              f"{g_reg.per_via_point / pin_t:.1f} |",
              f"| OPW analytic IK, all 8 branches, per pose of one batched call (`reach`) | {us(opw_batched)} | "
              f"{g_reg.per_via_point / opw_batched:.2f} |",
              f"| OPW analytic IK, one `inverse` call on one pose | {us(opw_single)} | "
              f"{g_reg.per_via_point / opw_single:.2f} |",
              f"| compiled guarded `solve_trajectory` on a single via-point (the fixed cost of a call) | "
              f"{us(one_call)} | {g_reg.per_via_point / one_call:.3f} |",
              f"| compiled guarded `ViaPointSolver` call on a single via-point (robot, method, options checked once) | "
              f"{us(via_point)} | {g_reg.per_via_point / via_point:.2f} |",
              f"| compiled guarded, the kernel alone per via-point | {us(marginal)} | "
              f"{g_reg.per_via_point / marginal:.2f} |", ""]
    goal1 = g_reg.per_via_point / pin_t
    goal2 = g_reg.seconds / p_reg.seconds
    goal2k = g_reg.kernel / p_reg.kernel
    dls, svd = by[("dls", "compiled", "regular")], by[("svd", "compiled", "regular")]
    dls_w, svd_w = by[("dls", "compiled", "wrist")], by[("svd", "compiled", "wrist")]
    wrist_k = g_wr.kernel / p_wr.kernel
    lines += ["## Speed goals (figures of this run, never asserted in a test)", "",
              f"- One guarded via-point at most {GOAL_PIN_RATIO:g}× one Pinocchio `computeFrameJacobian` call: "
              f"{goal1:.1f}× within a LIN call ({g_reg.iterations / g_reg.n:.2f} iterations per via-point), "
              f"{marginal / pin_t:.1f}× for the kernel alone, {one_call / pin_t:.0f}× for a call on a single via-point "
              f"(Python validation and result building), {via_point / pin_t:.1f}× for a `ViaPointSolver` call on a "
              f"single via-point — **{verdict(goal1 <= GOAL_PIN_RATIO)}** per via-point of a LIN, "
              f"**{verdict(via_point / pin_t <= GOAL_PIN_RATIO)}** for a lone via-point by `ViaPointSolver`, "
              f"**{verdict(one_call / pin_t <= GOAL_PIN_RATIO)}** for a lone via-point by `solve_trajectory`.",
              f"- Guarded at most {GOAL_GUARD_OVER_PLAIN:g}× plain over the same LIN (compiled, kernel alone): "
              f"{goal2k:.2f}× on the regular LIN, {wrist_k:.2f}× on the wrist LIN — "
              f"**{verdict(max(goal2k, wrist_k) <= GOAL_GUARD_OVER_PLAIN)}**; whole calls {goal2:.2f}× and "
              f"{g_wr.seconds / p_wr.seconds:.2f}× — **{verdict(max(goal2, g_wr.seconds / p_wr.seconds) <= GOAL_GUARD_OVER_PLAIN)}** "
              f"(a call adds about {one_call * 1e6:.0f} µs of Python validation and result building, the noisier "
              f"part on a shared machine); NumPy: {gn_reg.seconds / pn_reg.seconds:.2f}× (regular), "
              f"{by[('guarded', 'NumPy', 'wrist')].seconds / by[('plain', 'NumPy', 'wrist')].seconds:.2f}× (wrist).",
              f"- Guarded cheaper per via-point than DLS and SVD (compiled, kernel alone): DLS / guarded = "
              f"{dls.kernel / g_reg.kernel:.2f}, SVD / guarded = {svd.kernel / g_reg.kernel:.2f} on the regular "
              f"LIN; {dls_w.kernel / g_wr.kernel:.2f} and {svd_w.kernel / g_wr.kernel:.2f} on the wrist LIN (whole "
              f"calls: {dls.seconds / g_reg.seconds:.2f}, {svd.seconds / g_reg.seconds:.2f}; "
              f"{dls_w.seconds / g_wr.seconds:.2f}, {svd_w.seconds / g_wr.seconds:.2f}) — "
              f"**{verdict(dls.kernel > g_reg.kernel and svd.kernel > g_reg.kernel)}** (regular), "
              f"**{verdict(dls_w.kernel > g_wr.kernel and svd_w.kernel > g_wr.kernel)}** (wrist).",
              ""] + (agree or []) + [END]
    return "\n".join(lines) + "\n"


@dataclass
class PeerTime:
    """One method on one robot's singular windows: via-points attempted (solved, plus the one each
    stopped window stopped at) and the median time of solving them all [s]."""

    robot: str
    method: str
    family: str
    attempted: int
    solved: int
    seconds: float

    @property
    def per_via_point(self) -> float:
        return self.seconds / self.attempted


def peer_rows(repeat: int) -> list[PeerTime]:
    """Every method of crosscheck.ik.peers on every catalogue robot's windows on and beside the loci
    (HOME, FROM, THROUGH, BESIDE: the report's windows without the random ones), solver calls only
    (no metrics), median of `repeat` runs."""
    from crosscheck.ik import peers as P
    from crosscheck.ik import scenarios as sc
    out = []
    for robot in ri.robots.catalogue().values():
        ws = [w for w in P.windows(robot) if w.kind is not sc.ScenarioKind.RANDOM]
        for label in P.OUR_METHODS:
            res = P.run_ours(robot, ws, label)
            solved = sum(int(sum(ik.Status(x).solved for x in r.status)) for r in res)
            attempted = solved + sum(not r.success for r in res)
            t = statistics.median(_timed(lambda: P.run_ours(robot, ws, label)) for _ in range(repeat))
            out.append(PeerTime(robot.name, label, "ours", attempted, solved, t))
        for peer in P.peers(robot):
            theta, _, stopped = P.run_peer(ws, peer)
            solved = sum(int(np.sum(~np.isnan(th[:, 0]))) for th in theta)
            attempted = solved + sum(s is not None for s in stopped)
            t = statistics.median(_timed(lambda: P.run_peer(ws, peer)) for _ in range(repeat))
            out.append(PeerTime(robot.name, peer.method, peer.library, attempted, solved, t))
    return out


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def render_peers(rows: list[PeerTime], pin_t: float, load, repeat: int) -> str:
    methods = list(dict.fromkeys(r.method for r in rows))
    robots = list(dict.fromkeys(r.robot for r in rows))
    fam = {r.method: r.family for r in rows}
    by = {(r.robot, r.method): r for r in rows}
    total = {m: (sum(r.seconds for r in rows if r.method == m), sum(r.attempted for r in rows if r.method == m),
                 sum(r.solved for r in rows if r.method == m)) for m in methods}
    g = total["guarded"][0] / total["guarded"][1]
    name = lambda m: m if fam[m] == "ours" else f"{m} ({fam[m]})"
    lines = [PEERS_BEGIN, "", "# Benchmark: the singular-LIN benchmark, time per via-point (benchmarks/bench_ik.py --peers)", "",
             "The windows of reports/ik_peers.md on and beside the loci (the singular home, from, through and 1 mm "
             "beside each reachable zero; not the random LINs) of every catalogue robot, each method warm-started "
             "along them with its own singularity handling and our tolerances (crosscheck.ik.peers); solver calls "
             "only, the records' metrics not included. A via-point is attempted when solved or where the LIN stops "
             "(a failing via-point costs the most: iteration caps, restarts). Ours run one compiled call per window, so "
             "a method that stops early spreads a call's fixed cost (the References table above) over fewer via-points (plain, DLS); "
             "PseudoInverseIK solves the windows' k-th via-points in one batched call, the others loop in Python "
             "over the windows. Median of "
             f"{repeat} runs, wall clock; Python {platform.python_version()}, numpy {np.__version__}, numba "
             f"{numba.__version__}, pin {pin.__version__}. **Shared machine** (2 cores, 7 agents, `nice` {os.nice(0)}, "
             f"load {load[0]:.2f} before, {load[1]:.2f} after): read the ratios.", "",
             "## All robots", "",
             "| method | via-points attempted (solved) | µs per via-point | / guarded | / one Pinocchio "
             "`computeFrameJacobian` call |", "|---|---|---|---|---|"]
    for m in methods:
        sec, att, sol = total[m]
        lines.append(f"| {name(m)} | {att} ({sol}) | {sec / att * 1e6:.1f} | {sec / att / g:.2f} | "
                     f"{sec / att / pin_t:.1f} |")
    lines += ["", f"One Pinocchio `computeFrameJacobian` (LOCAL) call from Python, same run: {pin_t * 1e6:.2f} µs.", "",
              "## Per robot: µs per via-point (via-points attempted)", "",
              "| robot | " + " | ".join(name(m) for m in methods) + " |", "|---" * (len(methods) + 1) + "|"]
    for rb in robots:
        lines.append(f"| {rb} | " + " | ".join(f"{by[rb, m].per_via_point * 1e6:.0f} ({by[rb, m].attempted})"
                                              for m in methods) + " |")
    return "\n".join(lines + ["", PEERS_END]) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--out", type=Path, default=OUT, help="the results file (default benchmarks/results.md)")
    parser.add_argument("--agreement", action="store_true", help="add the compiled/NumPy agreement (minutes)")
    parser.add_argument("--peers", action="store_true",
                        help="only the singular-LIN benchmark against the peers (its own section; about a minute per repeat)")
    parser.add_argument("--peers-repeat", type=int, default=3)
    args = parser.parse_args()
    if args.peers:
        from crosscheck.libraries.pytorch_kinematics import TORCH_THREADS   # the adapter pins torch to it
        load0 = os.getloadavg()[0]
        ik.solve_trajectory(ROBOT, *regular_lin(np.random.default_rng(SEED)), backend="numba")   # compile outside
        pin_t = pinocchio_call(np.random.default_rng(SEED), args.repeat)
        rows = peer_rows(args.peers_repeat)
        text = render_peers(rows, pin_t, (load0, os.getloadavg()[0]), args.peers_repeat)
        text = text.replace("(crosscheck.ik.peers);", f"(crosscheck.ik.peers; torch on {TORCH_THREADS} thread);")
        print(text)
        write_section(text, PEERS_BEGIN, PEERS_END, args.out)
        return
    repeat = args.repeat
    load0 = os.getloadavg()[0]
    rng = np.random.default_rng(SEED)
    lins = {"regular": regular_lin(rng), "wrist": wrist_lin()}
    ik.solve_trajectory(ROBOT, *lins["regular"], backend="numba")    # compile (or load the cache) outside the timing
    rows = solve_rows(lins, repeat)
    batch, threads = batch_rows(rng, repeat)
    pin_t = pinocchio_call(rng, repeat)
    opw_batched, opw_single = opw_per_pose(lins["regular"][1], repeat)
    one_call, via_point = fixed_cost(*lins["regular"], repeat)
    load1 = os.getloadavg()[0]
    agree = agreement() if args.agreement else None
    text = render(rows, batch, threads, pin_t, opw_batched, opw_single, one_call, (load0, load1), repeat, agree,
                  via_point)
    print(text)
    write_section(text, BEGIN, END, args.out)


if __name__ == "__main__":
    main()
