"""Command line of the verification suite: ``python -m crosscheck`` or the ``crosscheck`` script.

  report      regenerate the reports (default ./reports); prints the Section 4 table
  crosscheck  compare ref_impl with every installed library; exit 1 naming any disagreement
  prove       SymPy proofs of the printed closed forms, and the errata
  ik          Section 5's guarded iteration against plain, DLS and SVD on LIN motions
  verify      is the robot of a URDF, xacro or OPW parameter file in the paper's family? every check

Exit status: 0 all checks agree; 1 a check of the suite failed (each printed as FAILED …); 2 bad
usage, bad input or a missing extra (one line, `crosscheck: error: …`); 3 (verify) the robot is
not in the paper's family (the reasons printed).  Claims of the paper that do not
hold are findings in the reports, not failures.  `--help` and `--version` need numpy only.
"""
from __future__ import annotations

import argparse
import importlib.metadata
import importlib.util
import os
import sys
import time
from pathlib import Path

import ref_impl as ri

from .compare import arms
from . import defaults, libraries
from . import verify as verify_cmd
from .report import REPORTS

ROBOTS = ri.robots.catalogue()
DISTRIBUTION = "szkodny-dk-verify"
#: What each subcommand needs beyond numpy, and the extra that installs it.
NEEDS = {
    "report": ("crosscheck", ("pinocchio", "pytorch_kinematics", "sympy", "mpmath", "matplotlib", "example_robot_data")),
    "crosscheck": ("crosscheck", ("example_robot_data",)),
    "prove": ("crosscheck", ("sympy",)),
    "ik": ("crosscheck", ()),
    "verify": ("crosscheck", ("pinocchio", "sympy", "matplotlib", "xacro", "defusedxml", "yaml")),
}
MAX_N = defaults.MAX_N
DEFAULT_N_RANDOM = defaults.DEFAULT_N
DEFAULT_SEED = defaults.DEFAULT_SEED


def _version() -> str:
    try:
        return importlib.metadata.version(DISTRIBUTION)
    except importlib.metadata.PackageNotFoundError:       # run from a source tree without installing
        return "unknown (not installed)"


def _require(parser: argparse.ArgumentParser, command: str, extra_modules: tuple[str, ...] = ()) -> None:
    """Exit 2 with one line naming the extra to install when a module the command needs is missing."""
    extra, modules = NEEDS[command]
    missing = [m for m in modules + extra_modules if importlib.util.find_spec(m) is None]
    if missing:
        parser.exit(2, f"crosscheck: error: `{command}` needs {', '.join(missing)}: "
                       f"pip install '{DISTRIBUTION}[{extra}]'\n")


def _report_failures(failures) -> int:
    for f in failures:
        print(f"FAILED {f}", file=sys.stderr)
    return 1 if failures else 0


def _cmd_report(args) -> int:
    from . import report
    from .paper import section4
    result = section4.build_section4()
    print(report.main_table(result), end="")
    start = time.perf_counter()
    written = report.write_reports(args.out, only=tuple(args.only) or None, jobs=args.jobs)
    for rep in written:
        print(f"wrote {args.out}/{rep.name}: {rep.verdict}")
    if args.update_readme is not None:
        corpus = next((rep.result for rep in written if rep.name == "public_robots.md"), None)
        if corpus is None:
            print(f"{args.update_readme} left as it is: its example comes from the public_robots report", file=sys.stderr)
        elif report.refresh_readme(args.update_readme, corpus):
            print(f"refreshed the verify example in {args.update_readme}")
    print(f"{len(written)} reports in {time.perf_counter() - start:.0f} s", file=sys.stderr)
    return _report_failures([f for rep in written for f in rep.failures])


def _cmd_crosscheck(args) -> int:
    from .compare import engine as compare
    from . import progress
    from .render import tables
    selected = args.libraries or libraries.available()
    if args.arm and not any(libraries.Capability.URDF in libraries.get(n).capabilities for n in selected):
        print(f"crosscheck: error: --arm needs a library that reads URDF chains; none of {', '.join(selected)} does "
              f"(those that do: {', '.join(n for n in libraries.available() if libraries.Capability.URDF in libraries.get(n).capabilities)})",
              file=sys.stderr)
        return 2
    results = []
    with progress.step(f"cross-check {args.robot}") as step:
        results.append(compare.run(ROBOTS[args.robot], n_random=args.n, seed=args.seed, libraries=args.libraries))
        step.verdict = f"{len({f.where for f in results[0].failures})} of {len(results[0].records)} records disagree"
    for arm in args.arm:
        with progress.step(f"cross-check {arm} (general method)") as step:
            results.append(compare.run_chain(arm, arms.urdf_text(arm), arms.ARMS[arm], n_random=args.n,
                                             seed=args.seed, libraries=args.libraries))
            step.verdict = f"{len({f.where for f in results[-1].failures})} of {len(results[-1].records)} records disagree"
    print(tables.errors_table(results))
    print(tables.near_singular_table(results[:1]))
    n = sum(res.n_comparisons for res in results)
    print(f"{n} sample comparisons in {sum(len(res.records) for res in results)} records "
          f"({', '.join(results[0].libraries)})", file=sys.stderr)
    return _report_failures([f for res in results for f in res.failures])


def _cmd_prove(args) -> int:
    from . import progress
    from .paper import proofs
    with progress.step(f"proofs ({args.robot})") as step:
        result = proofs.build_proofs(None if args.robot == "symbolic" else ROBOTS[args.robot])
        step.verdict = f"{len(result.verdicts)} verdicts, {len(result.errata)} errata"
    for v in result.verdicts:
        print(f"{v.verdict:14s} {v.equation:14s} {v.claim}" + (f"   [residual {v.residual}]" if v.residual not in ("", "0") else ""))
    err = result.errata
    print(f"{len(result.verdicts) - len(err)} of {len(result.verdicts)} claims hold; errata: "
          f"{result.count(proofs.MISPRINT)} misprints, {result.count(proofs.TYPO)} typographical, "
          f"{result.count(proofs.NOTE)} incomplete")
    return _report_failures(list(result.failures))


def _cmd_ik(args) -> int:
    from .ik import scenarios as sc
    from .render.ik import scenario_table
    from . import progress
    with progress.step(f"Section 5 scenarios on {args.robot}") as step:
        result = sc.run_all(ROBOTS[args.robot])
        step.verdict = f"{len(result.failures)} failures in {len(result.records)} runs"
    print(scenario_table(result), end="")
    return _report_failures(list(result.failures))


def _libraries(text: str) -> tuple[str, ...]:
    """--libraries: comma-separated registry names, at least one (argparse turns ValueError into exit 2)."""
    try:
        return libraries.check_names(tuple(x.strip() for x in text.split(",") if x.strip()))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _n_default() -> int | None:
    """$CROSSCHECK_N, checked like --n (None: the library default)."""
    text = os.environ.get("CROSSCHECK_N", "")
    return verify_cmd.int_option("CROSSCHECK_N", 1, MAX_N)(text) if text else None


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="crosscheck", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("report", help="print the Section 4 table and regenerate the reports")
    rep.add_argument("--out", type=Path, default=Path("reports"), help="output folder (default: ./reports)")
    rep.add_argument("--only", action="append", default=[], metavar="NAME",
                     choices=list(REPORTS),
                     help="regenerate only this report (repeatable; the index is left as it is): %(choices)s")
    rep.add_argument("--update-readme", nargs="?", type=Path, const=Path("README.md"), default=None, metavar="PATH",
                     help="also refresh the verify example in this README (default path: ./README.md)")
    rep.add_argument("--jobs", type=verify_cmd.int_option("--jobs", 1, None), default=None, metavar="N",
                     help="worker processes that build the reports (default: one per core; 1: this process alone)")
    cc = sub.add_parser("crosscheck", help="compare ref_impl's Jacobians with every installed library")
    cc.add_argument("--robot", choices=sorted(ROBOTS), default="irb1400")
    cc.add_argument("--n", type=verify_cmd.int_option("--n", 1, MAX_N), default=None,
                    help=f"random configurations, 1 … {MAX_N} (default {DEFAULT_N_RANDOM}, or $CROSSCHECK_N)")
    cc.add_argument("--seed", type=verify_cmd.int_option("--seed", 0, None), default=DEFAULT_SEED, help="seed ≥ 0 (default %(default)s)")
    cc.add_argument("--libraries", type=_libraries, default=None,
                    help=f"comma-separated, among: {', '.join(libraries.names())} (default: every installed one)")
    cc.add_argument("--arm", action="append", default=[], choices=sorted(arms.ARMS),
                    help="also an example-robot-data arm by the general method (repeatable): %(choices)s")
    pr = sub.add_parser("prove", help="run the SymPy proofs of the closed forms and list the errata")
    pr.add_argument("--robot", choices=["symbolic"] + sorted(ROBOTS), default="symbolic",
                    help="symbolic lengths (default) or a robot's exact values")
    ikp = sub.add_parser("ik", help="Section 5: the guarded IK against the baselines on singular and random LINs")
    ikp.add_argument("--robot", choices=sorted(ROBOTS), default="irb1400")
    vp = sub.add_parser("verify", help="is the robot of a URDF, xacro or OPW file in the paper's family? "
                                       "every check, a report in ./verify-<name>/")
    verify_cmd.add_arguments(vp)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command == "crosscheck":
        if args.n is None:
            try:
                args.n = _n_default()
            except argparse.ArgumentTypeError as exc:
                parser.error(str(exc))
        wanted = args.libraries or libraries.available() or libraries.names()    # none installed: name them all
        _require(parser, args.command, tuple(libraries.REQUIRES[n] for n in wanted))
    else:
        _require(parser, args.command)
    return {"report": _cmd_report, "crosscheck": _cmd_crosscheck, "prove": _cmd_prove, "ik": _cmd_ik,
            "verify": verify_cmd.command}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
