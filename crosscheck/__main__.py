"""Command line of the verification suite: ``python -m crosscheck`` or the ``crosscheck`` script.

  report      regenerate reports/ (and the README's Section 4 table); prints the Section 4 table
  crosscheck  compare ref_impl with Pinocchio and pytorch-kinematics; exit 1 naming any disagreement
  prove       SymPy proofs of the printed closed forms, and the errata
  ik          Section 5's guarded iteration against plain, DLS and SVD on LIN motions
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import ref_impl as ri

from . import report, samples

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "reports"
ROBOTS = ri.robots.catalogue()


def _cmd_report(args) -> int:
    print(report.main_table(), end="")
    for name, verdict in report.write_reports(args.out):
        print(f"wrote {args.out.name}/{name}: {verdict}")
    if args.out == DEFAULT_OUT and (ROOT / "README.md").exists() and report.refresh_readme(ROOT / "README.md"):
        print("refreshed the Section 4 table in README.md")
    for f in report.FAILED_CHECKS:
        print(f"FAILED {f}", file=sys.stderr)
    return 1 if report.FAILED_CHECKS else 0


def _cmd_crosscheck(args) -> int:
    from . import compare, render
    from . import arms as era
    libraries = tuple(x for x in args.libraries.split(",") if x)
    results = [compare.run(ROBOTS[args.robot], n_random=args.n, seed=args.seed, libraries=libraries)]
    for arm in args.arm:
        if arm not in era.ARMS:
            raise SystemExit(f"--arm must be one of {sorted(era.ARMS)}, got {arm!r}")
        results.append(compare.run_chain(arm, era.urdf_text(arm), era.ARMS[arm], n_random=args.n,
                                         seed=args.seed, libraries=libraries))
    print(render.errors_table(results))
    print(render.near_singular_table(results[:1]))
    failures = [f for res in results for f in res.failures()]
    for f in failures:
        print(f"FAILED {f}", file=sys.stderr)
    return 1 if failures else 0


def _cmd_prove(args) -> int:
    from . import proofs
    robot = None if args.robot == "symbolic" else ROBOTS[args.robot]
    verdicts = proofs.run_all(robot)
    for v in verdicts:
        print(f"{v.verdict:14s} {v.equation:14s} {v.claim}" + (f"   [residual {v.residual}]" if v.residual not in ("", "0") else ""))
    err = proofs.errata(verdicts)
    print(f"{len(verdicts) - len(err)} of {len(verdicts)} claims hold; errata: "
          f"{sum(v.verdict == proofs.MISPRINT for v in err)} misprints, {sum(v.verdict == proofs.TYPO for v in err)} "
          f"typographical, {sum(v.verdict == proofs.NOTE for v in err)} incomplete")
    return 0


def _cmd_ik(args) -> int:
    from . import ik_scenarios as sc
    records = sc.run_all(ROBOTS[args.robot])
    print(sc.render_markdown(records), end="")
    bad = [r for r in records if r.method == "guarded" and not r.success]
    for r in bad:
        print(f"FAILED guarded on {r.scenario}: {r.message}", file=sys.stderr)
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="crosscheck", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("report", help="print the Section 4 table and regenerate reports/")
    rep.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default: reports/)")
    cc = sub.add_parser("crosscheck", help="compare ref_impl's Jacobians with Pinocchio and pytorch-kinematics")
    cc.add_argument("--robot", choices=sorted(ROBOTS), default="irb1400")
    cc.add_argument("--n", type=int, default=None,
                    help=f"random configurations (default {samples.DEFAULT_N_RANDOM}, or $CROSSCHECK_N; up to 10**6)")
    cc.add_argument("--seed", type=int, default=samples.DEFAULT_SEED)
    cc.add_argument("--libraries", default="pinocchio,pytorch_kinematics", help="comma-separated")
    cc.add_argument("--arm", action="append", default=[],
                    help="also an example-robot-data arm by the general method (repeatable): ur3_limited, ur5, ...")
    pr = sub.add_parser("prove", help="run the SymPy proofs of the closed forms and list the errata")
    pr.add_argument("--robot", choices=["symbolic"] + sorted(ROBOTS), default="symbolic",
                    help="symbolic lengths (default) or a robot's exact values")
    ikp = sub.add_parser("ik", help="Section 5: the guarded IK against the baselines on singular and random LINs")
    ikp.add_argument("--robot", choices=sorted(ROBOTS), default="irb1400")
    args = parser.parse_args(argv)
    if getattr(args, "n", None) is not None and args.n < 1:
        parser.error(f"--n must be ≥ 1, got {args.n}")
    return {"report": _cmd_report, "crosscheck": _cmd_crosscheck, "prove": _cmd_prove, "ik": _cmd_ik}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
