"""Mutation testing of ref_impl and of the cross-check's verdicts; writes benchmarks/mutation.md.

    nice python benchmarks/mutation.py [--max-children N] [--keep] [--skip-hand]

What it does, with nothing to do by hand:

1. copies the tree (ref_impl, crosscheck, tests, pyproject.toml, README.md) into a work directory
   (default build/mutmut, git-ignored; --keep reuses it and mutmut's cache of results);
2. runs mutmut (configured in pyproject.toml, [tool.mutmut]: the files, the fast test selection)
   on the functions in SELECTION: ref_impl's kinematics, jacobian, singularities, ik, robots, and
   the verdict code of crosscheck (compare.py's Record and its helpers, section4.py);
3. mutmut does not mutate decorated functions, so the properties that decide verdicts
   (Record.jac_ok, det_ok, near_ok, ok; Claim.ok; Printed.half_unit) and the named tolerances
   (module constants, also not mutated) get HAND_MUTANTS: each is applied to a fresh copy and the
   same fast tests are run; a tolerance loosened tenfold must be caught;
4. reads mutmut's results (`mutmut results --all true`, `mutmut show NAME`), attaches the verdict
   of VERDICTS to each surviving mutant (equivalent, with the reason), and writes the score, the
   command, the runtime and every surviving mutant to benchmarks/mutation.md.

Score = detected / (all − equivalent), detected = killed + timeout; a mutant that survives or that
no test reaches and has no verdict counts against it.  Exit status 1 if a survivor is unexplained.
"""
from __future__ import annotations

import argparse
import collections
import fnmatch
import json
import os
import re
import shutil
import subprocess
import sys
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COPY = ("ref_impl", "crosscheck", "tests", "pyproject.toml", "README.md")

#: Test files added to the configured selection when they exist (other branches bring them):
#: fast unit tests of the mutated modules.  Every tests/test_mutants_*.py is added too.
OPTIONAL_TESTS = ("tests/test_ik_validation.py", "tests/test_fuzz.py")

#: The functions mutated (mutmut names: module.x_function, module.xǁClassǁmethod).  compare.py is
#: restricted to the code that decides verdicts; its runners (run, run_chain, providers) are not.
SELECTION = (
    "ref_impl.kinematics.*", "ref_impl.jacobian.*", "ref_impl.singularities.*", "ref_impl.ik.*",
    "ref_impl.robots.*", "crosscheck.section4.*",
    "crosscheck.compare.xǁRecordǁ*", "crosscheck.compare.xǁCrosscheckResultǁ*",
    "crosscheck.compare.x__slopes__mutmut_*", "crosscheck.compare.x__sign_ok__mutmut_*",
    "crosscheck.compare.x__near_singular__mutmut_*", "crosscheck.compare.x__fk_and_entries__mutmut_*",
    "crosscheck.compare.x_compare__mutmut_*",
)


@dataclass(frozen=True)
class HandMutant:
    """A source edit mutmut cannot make: `old` (which must occur exactly once) replaced by `new`."""

    path: str
    old: str
    new: str
    what: str


HAND_MUTANTS = (
    # the verdict properties
    HandMutant("crosscheck/compare.py", "self.lin_max_mm <= self.lin_atol_mm", "self.lin_max_mm <= 10 * self.lin_atol_mm",
               "Record.jac_ok: linear bound ×10"),
    HandMutant("crosscheck/compare.py", "self.ang_max <= self.ang_atol)", "self.ang_max <= 10 * self.ang_atol)",
               "Record.jac_ok: angular bound ×10"),
    HandMutant("crosscheck/compare.py", "self.lin_max_mm <= self.lin_atol_mm and", "self.lin_max_mm <= self.lin_atol_mm or",
               "Record.jac_ok: and → or"),
    HandMutant("crosscheck/compare.py", "self.det_lu_ratio_max <= 1.0", "self.det_lu_ratio_max <= 10.0",
               "Record.det_ok: LU ratio threshold ×10"),
    HandMutant("crosscheck/compare.py", "self.det_sv_ratio_max <= 1.0", "self.det_sv_ratio_max <= 10.0",
               "Record.det_ok: ∏σ ratio threshold ×10"),
    HandMutant("crosscheck/compare.py", "(not self.has_det) or", "True or", "Record.det_ok: always true"),
    HandMutant("crosscheck/compare.py", 'return all(v for k, v in self.near.items() if k.endswith("_ok"))', "return True",
               "Record.near_ok: always true"),
    HandMutant("crosscheck/compare.py", "return self.fk_ok and self.jac_ok and self.det_ok and self.near_ok",
               "return self.fk_ok and self.jac_ok and self.det_ok", "Record.ok: ignores near_ok"),
    HandMutant("crosscheck/compare.py", "return self.fk_ok and self.jac_ok and self.det_ok and self.near_ok",
               "return self.fk_ok and self.jac_ok and self.near_ok", "Record.ok: ignores det_ok"),
    HandMutant("crosscheck/compare.py", "return self.fk_ok and self.jac_ok and self.det_ok and self.near_ok",
               "return self.fk_ok and self.det_ok and self.near_ok", "Record.ok: ignores jac_ok"),
    HandMutant("crosscheck/section4.py", "return self.verdict == HOLDS", "return True", "Claim.ok: always true"),
    HandMutant("crosscheck/paper.py", "Decimal(5).scaleb(exponent - 1)", "Decimal(5).scaleb(exponent)",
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
)

#: Verdicts on surviving mutants that no test can kill, keyed by "function: mutated line" (the
#: function without its mutant number, the line as `mutmut show` prints it after "+").
VERDICTS: dict[str, str] = {}

STATUS_DETECTED = {"killed", "timeout", "caught by type check"}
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


def message_text_only(diff: str) -> bool:
    """The mutant only alters the text of a string in a `raise` (XX…XX around it, or its case)."""
    removed, added, before = _changed_lines(diff)
    if len(removed) != 1 or len(added) != 1:
        return False
    old, new = removed[0], added[0]
    text_only = ("XX" in new and new.replace("XX", "") == old) or (new != old and new.lower() == old.lower())
    return text_only and _inside_raise(old, before)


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

    @property
    def key(self) -> str:
        plus = [ln[1:].strip() for ln in self.diff.splitlines() if ln.startswith("+") and not ln.startswith("+++")]
        return f"{self.function}: {' | '.join(plus)}"


@dataclass
class Summary:
    mutants: list[Mutant] = field(default_factory=list)
    hand: list[tuple[HandMutant, str]] = field(default_factory=list)
    seconds_mutmut: float = 0.0
    seconds_hand: float = 0.0
    tests: list[str] = field(default_factory=list)


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)            # mutmut puts mutants/ first; nothing must shadow it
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
    """Every file mutmut mutates has a selected function glob, and every glob names a mutated file."""
    modules = {p.removesuffix(".py").replace("/", ".") for p in config["only_mutate"]}
    globbed = {_module(g) for g in SELECTION}
    if modules != globbed:
        raise SystemExit(f"SELECTION and [tool.mutmut] only_mutate disagree: {sorted(modules ^ globbed)}")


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
    """The configured test files, then every existing tests/test_mutants_*.py and OPTIONAL_TESTS."""
    files = list(config["pytest_add_cli_args_test_selection"])
    extra = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "tests").glob("test_mutants_*.py"))
    extra += [t for t in OPTIONAL_TESTS if (ROOT / t).exists()]
    missing = [t for t in files if not (ROOT / t).exists()]
    if missing:
        raise SystemExit(f"[tool.mutmut] selects test files that do not exist: {missing}")
    return files + [t for t in extra if t not in files]


def write_selection(work: Path, files: list[str]) -> None:
    """Rewrite the copied pyproject's pytest_add_cli_args_test_selection with `files`."""
    path = work / "pyproject.toml"
    text = path.read_text(encoding="utf-8")
    new = "pytest_add_cli_args_test_selection = [\n" + "".join(f'    "{f}",\n' for f in files) + "]"
    text, n = re.subn(r"pytest_add_cli_args_test_selection = \[[^\]]*\]", new, text)
    if n != 1:
        raise SystemExit("could not find pytest_add_cli_args_test_selection in pyproject.toml")
    path.write_text(text, encoding="utf-8")


def run_mutmut(work: Path, max_children: int) -> float:
    cmd = ["nice", *_mutmut(), "run", "--max-children", str(max_children), *SELECTION]
    start = time.monotonic()
    with open(work / "mutmut-run.log", "w", encoding="utf-8") as log:
        rc = subprocess.run(cmd, cwd=work, env=_env(), stdout=log, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        tail = (work / "mutmut-run.log").read_text(encoding="utf-8", errors="replace").replace("\r", "\n")[-3000:]
        raise SystemExit(f"mutmut run failed (exit {rc}); the end of {work / 'mutmut-run.log'}:\n{tail}")
    return time.monotonic() - start


def read_results(work: Path) -> list[Mutant]:
    out = subprocess.run([*_mutmut(), "results", "--all", "true"], cwd=work, env=_env(), capture_output=True,
                         text=True, check=True).stdout
    mutants = []
    for line in out.splitlines():
        m = re.fullmatch(r"\s+(\S+): (.+)", line)
        if m and any(fnmatch.fnmatch(m.group(1), g) for g in SELECTION):
            name = m.group(1)
            function = name.rsplit("__mutmut_", 1)[0]
            module = _module(function)
            mutants.append(Mutant(name, m.group(2).strip(), function, module))
    if not mutants:
        raise SystemExit(f"no mutmut results for the selection in {work}:\n{out[-2000:]}")
    undetected = [mu for mu in mutants if mu.status not in STATUS_DETECTED]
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
    pairs = [(n, _module(n).replace(".", "/") + ".py") for n in names]
    run = subprocess.run([sys.executable, "-c", _DIFF_SCRIPT], cwd=work, env=_env(), input=json.dumps(pairs),
                         capture_output=True, text=True)
    if run.returncode == 0:
        return json.loads(run.stdout)
    return {n: subprocess.run([*_mutmut(), "show", n], cwd=work, env=_env(), capture_output=True, text=True).stdout
            for n in names}


def _pytest_args(config: dict, files: list[str]) -> list[str]:
    return ["-x", "-q", *config.get("pytest_add_cli_args", []), *files]


def run_hand_mutants(work: Path, config: dict, files: list[str]) -> list[tuple[HandMutant, str]]:
    results = []
    for i, hm in enumerate(HAND_MUTANTS):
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
        rc = subprocess.run(["nice", sys.executable, "-m", "pytest", *_pytest_args(config, files)], cwd=tree, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
        results.append((hm, {0: "survived", 1: "killed"}.get(rc, f"killed (pytest exit {rc})")))
        shutil.rmtree(tree)
    return results


def score(mutants: list[Mutant], hand: list[tuple[HandMutant, str]]) -> dict[str, int]:
    """Counts over mutmut's and the hand mutants: detected, equivalent, message, total."""
    return {
        "detected": sum(m.status in STATUS_DETECTED for m in mutants) + sum(s.startswith("killed") for _, s in hand),
        "equivalent": sum(m.verdict.startswith(EQUIVALENT) for m in mutants),
        "message": sum(m.verdict.startswith(MESSAGE) for m in mutants),
        "total": len(mutants) + len(hand),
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
        f"Command: `{command}` (the mutmut and pytest settings are `[tool.mutmut]` in pyproject.toml).",
        "",
        "Tests run against each mutant (`pytest -x` with " + " ".join(f"`{a}`" for a in _config().get("pytest_add_cli_args", []))
        + "): " + ", ".join(f"`{t}`" for t in summary.tests) + ".",
        "",
        "| module | mutants | killed | timeout | survived | no tests | equivalent | message | score |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    by_module = collections.defaultdict(list)
    for m in mutants:
        by_module[m.module].append(m)
    for module in sorted(by_module):
        ms = by_module[module]
        st = collections.Counter(m.status for m in ms)
        k = score(ms, [])
        lines.append(f"| {module} | {len(ms)} | {st['killed']} | {st['timeout']} | {st['survived']} | {st['no tests']} | "
                     f"{k['equivalent']} | {k['message']} | {percent(k):.1f} % |")
    killed_hand = sum(s.startswith("killed") for _, s in hand)
    lines += ["", f"## Hand mutants ({killed_hand} of {len(hand)} killed)", "",
              "mutmut does not mutate decorated functions (the verdict properties) nor module constants (the "
              "named tolerances); these edits are applied one at a time and the same tests run.", "",
              "| file | mutant | result |", "|---|---|---|"]
    lines += [f"| {hm.path} | {hm.what} | {status} |" for hm, status in hand]
    survivors = [m for m in mutants if m.status not in STATUS_DETECTED and not m.verdict.startswith(MESSAGE)]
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
    used = {m.key for m in survivors}
    stale = sorted(set(VERDICTS) - used)
    if stale:
        lines += ["## Verdicts that matched no surviving mutant (killed now, or the code moved)", ""]
        lines += [f"- `{k}`" for k in stale]
    return "\n".join(lines).rstrip() + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workdir", type=Path, default=ROOT / "build" / "mutmut")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "mutation.md")
    ap.add_argument("--max-children", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--keep", action="store_true", help="reuse the work directory and mutmut's cached results")
    ap.add_argument("--skip-hand", action="store_true", help="skip the hand mutants (quicker, for development)")
    ap.add_argument("--only", nargs="+", metavar="GLOB", help="mutate only these of SELECTION (development)")
    ap.add_argument("--report-only", action="store_true", help="re-read the results in --workdir, run nothing")
    args = ap.parse_args(argv)
    config = _config()
    _check_selection(config)
    global SELECTION
    if args.only:
        SELECTION = tuple(args.only)
    work = args.workdir.resolve()
    files = test_selection(config)
    summary = Summary(tests=files)
    if not args.report_only:
        if work.exists() and not args.keep:
            shutil.rmtree(work)
        copy_tree(work)
        write_selection(work, files)
        summary.seconds_mutmut = run_mutmut(work, args.max_children)
    summary.mutants = read_results(work)
    if not (args.skip_hand or args.report_only):
        start = time.monotonic()
        summary.hand = run_hand_mutants(work, config, files)
        summary.seconds_hand = time.monotonic() - start
    command = "nice python benchmarks/mutation.py" + (f" --max-children {args.max_children}")
    args.out.write_text(render(summary, command), encoding="utf-8")
    c = score(summary.mutants, summary.hand)
    unexplained = [m for m in summary.mutants if m.status not in STATUS_DETECTED and not m.verdict]
    print(f"{c['detected']} of {c['total']} mutants detected, {c['equivalent']} equivalent, {c['message']} message "
          f"texts: {percent(c):.1f} % ({percent(c, strict=True):.1f} % strict); {len(unexplained)} unexplained; "
          f"wrote {args.out}")
    return 1 if unexplained else 0


if __name__ == "__main__":
    raise SystemExit(main())
