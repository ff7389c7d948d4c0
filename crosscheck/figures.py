"""PNG figures of the reports (matplotlib, Agg, no metadata so that reruns write the same bytes)."""
from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend is chosen first)
import numpy as np  # noqa: E402

import ref_impl as ri  # noqa: E402

from .accuracy import U, conditioning_bound  # noqa: E402


def _save(fig, path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90, metadata={"Software": None}, bbox_inches="tight")
    plt.close(fig)
    return path.name


def accuracy_plot(rows, path: Path) -> str:
    """Relative error [u] of every way of computing det against ε, per factor, with the bound."""
    factors = list(dict.fromkeys(r.factor for r in rows))
    fig, axes = plt.subplots(1, len(factors), figsize=(5 * len(factors), 4), sharey=True)
    for ax, factor in zip(np.atleast_1d(axes), factors):
        sel = [r for r in rows if r.factor == factor]
        eps = np.array([r.eps for r in sel])
        for way in sel[0].ways:
            ax.loglog(eps, [max(r.ways[way], 1e-2) for r in sel], marker="o", ms=3, label=way)
        ax.loglog(eps, conditioning_bound(eps) / U, "k--", label="16u(1 + π/ε)")
        ax.set_title(f"{factor} factor")
        ax.set_xlabel("ε [rad]")
        ax.grid(True, which="major", alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("relative error of det [u]")
    np.atleast_1d(axes)[-1].legend(fontsize=7)
    return _save(fig, path)


def near_singular_plot(result, path: Path) -> str:
    """|det| (4.1) and each library's LU det, σ_min, and the largest Jacobian entry error against ε,
    per near-singular set."""
    sets = list(dict.fromkeys(r.sample_set for r in result.records if r.near))
    fig, axes = plt.subplots(3, len(sets), figsize=(3.2 * len(sets), 9), squeeze=False)
    for k, name in enumerate(sets):
        recs = [r for r in result.records if r.sample_set == name]
        eps = np.array(recs[0].near.eps)
        ax, ax2, ax3 = axes[0, k], axes[1, k], axes[2, k]
        ax.loglog(eps, recs[0].near.abs_det41, "k-", lw=2, label="(4.1)")
        for r in recs:
            ax.loglog(eps, np.maximum(r.near.abs_det_lu, 1e-30), marker=".", lw=0.8, label=f"{r.library[:5]} {r.path}")
            ax2.loglog(eps, np.maximum(r.near.sigma_min, 1e-30), marker=".", lw=0.8)
            ax3.loglog(eps, np.maximum(r.near.lin_err_max, 1e-18), marker=".", lw=0.8)
        ax.set_title(name, fontsize=9)
        ax3.set_xlabel("ε [rad]")
        if k == 0:
            ax.set_ylabel("median |det ⁶J₆| [mm³]")
            ax2.set_ylabel("median σ_min (dimensionless J)")
            ax3.set_ylabel("max |J − ⁶J₆(3.15)|, linear rows [mm]")
    axes[0, -1].legend(fontsize=6)
    return _save(fig, path)


def _joint_points(robot: ri.Robot, q: np.ndarray) -> np.ndarray:
    """Origins O0 … O6 and O7 of the chain at q, (8, 3) [mm]."""
    A = ri.link_matrices(robot, q)
    T = np.eye(4)
    pts = [T[:3, 3]]
    for i in range(6):
        T = T @ A[i]
        pts.append(T[:3, 3].copy())
    pts.append((T @ ri.gripper_matrix(robot))[:3, 3])
    return np.array(pts)


def stick_figures(robot: ri.Robot, path: Path) -> str:
    """The robot in each singular configuration of Figs. 4–6, with the aligned axes or points."""
    theta2 = math.radians(45.0)
    configs = {
        "Fig. 4: θ'5 = 0 (z3 and z6 collinear)": np.zeros(6),
        "Fig. 5: θ'3 = Θ'3* (O1, O2, O4 on a line)": np.array([0, 0, ri.singular_theta3_star(robot), 0, 0.5, 0]),
        "Fig. 6: θ'3 = Θ'3(1)** (O4 on the z0 axis)":
            np.array([0, theta2, ri.singular_theta3_double_star(robot, theta2)[0], 0, math.pi / 2, 0]),
    }
    fig = plt.figure(figsize=(15, 5))
    for k, (title, q) in enumerate(configs.items()):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        p = _joint_points(robot, q)
        ax.plot(p[:, 0], p[:, 1], p[:, 2], "-o", color="tab:blue", lw=3, ms=4)
        for i, name in enumerate(["O0", "O1", "O2", "O3", "O4", "O5", "O6", "O7"]):
            if name not in ("O5",):
                ax.text(*p[i], name, fontsize=7)
        if k == 0:                                    # z3 and z6 axes through O4
            A = ri.link_matrices(robot, q)
            T = A[0] @ A[1] @ A[2]
            z3 = T[:3, 2]
            line = np.array([p[4] - 300 * z3, p[4] + 400 * z3])
            ax.plot(*line.T, "r--", lw=1.5, label="z3 = z6")
        elif k == 1:
            line = np.array([p[1] - 0.3 * (p[4] - p[1]), p[1] + 1.2 * (p[4] - p[1])])
            ax.plot(*line.T, "r--", lw=1.5, label="O1 O2 O4")
        else:
            ax.plot([0, 0], [0, 0], [0, 1.3 * p[:, 2].max()], "r--", lw=1.5, label="z0 axis")
        ax.scatter([0], [0], [0], color="k")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x0 [mm]")
        ax.set_ylabel("y0 [mm]")
        ax.set_zlabel("z0 [mm]")
        ax.legend(fontsize=7, loc="upper left")
        ax.view_init(elev=15, azim=-60)
        lim = np.abs(p).max() * 1.1
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_zlim(0, 2 * lim)
    return _save(fig, path)


def sign_map(robot: ri.Robot, path: Path, n: int = 361) -> str:
    """sign(det ⁶J₆) over the (θ'2, θ'3) plane (θ'5 = 90°, others 0), the loci and the joint limits."""
    t2 = np.linspace(-math.pi, math.pi, n)
    t3 = np.linspace(-math.pi, math.pi, n)
    G2, G3 = np.meshgrid(t2, t3)
    q = np.zeros(G2.shape + (6,))
    q[..., 1], q[..., 2], q[..., 4] = G2, G3, math.pi / 2
    sign = np.sign(ri.jacobian_det(robot, q))
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.pcolormesh(np.degrees(t2), np.degrees(t3), sign, cmap="coolwarm", shading="auto", vmin=-1, vmax=1)
    for z in ri.theta3_star_roots(robot):
        ax.axhline(math.degrees(z), color="k", lw=1.2, ls="--")
    roots = ri.singular_theta3_double_star(robot, t2)
    for k in (0, 1):
        ax.plot(np.degrees(t2), np.degrees(roots[:, k]), "k.", ms=1.5)
    lim = np.degrees(robot.limits_array)
    ax.add_patch(plt.Rectangle((lim[1, 0], lim[2, 0]), lim[1, 1] - lim[1, 0], lim[2, 1] - lim[2, 0],
                               fill=False, ec="lime", lw=2, label="joint limits"))
    ax.set_xlabel("θ'2 [deg]")
    ax.set_ylabel("θ'3 [deg]")
    ax.set_title(f"sign det ⁶J₆ of {robot.name} (red +, blue −); dashed Θ'3*, dotted Θ'3**", fontsize=8)
    ax.legend(fontsize=7, loc="lower left")
    return _save(fig, path)


def joint_trajectories(records_by_scenario: dict, path: Path) -> str:
    """θ' against via-point for the guarded solution of each singular LIN."""
    fig, axes = plt.subplots(1, len(records_by_scenario), figsize=(5 * len(records_by_scenario), 3.6), squeeze=False)
    for ax, (name, (theta0, result)) in zip(axes[0], records_by_scenario.items()):
        path_q = np.vstack([theta0[None], result.theta])
        for j in range(6):
            ax.plot(np.degrees(path_q[:, j]), label=f"θ'{j + 1}")
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("via-point")
        ax.set_ylabel("[deg]")
    axes[0, -1].legend(fontsize=7)
    return _save(fig, path)
