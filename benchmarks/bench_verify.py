"""Wall time of `crosscheck verify FILE` as a user runs it (a new process, the default n), per check,
on public robot descriptions of tests/data/public_robots/: a URDF, a xacro and an OPW parameter
file; with --corpus, the time per robot of the public corpus (`crosscheck.verify.corpus.verify_entry`
at CORPUS_N, one process, as `crosscheck report --jobs 1` builds it) and the corpus report on every
core (`crosscheck report --only public_robots`).  Ratios are taken within the run: each check's share
of its verify, the corpus on every core against one process.

    nice .venv/bin/python benchmarks/bench_verify.py [--repeat 3] [--corpus]

The per-check times are read off the progress lines verify writes to stderr (CROSSCHECK_PROGRESS=lines:
``verify NAME: CHECK — 4.8 s — verdict``).  Writes its own section of benchmarks/results.md, between
the markers below, and leaves the rest of the file as it is.  Timings are not part of reports/.
"""
from __future__ import annotations

import argparse
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from results_md import OUT, write_section
BEGIN, END = "<!-- bench_verify:begin -->", "<!-- bench_verify:end -->"
CORPUS = Path("tests/data/public_robots")
#: The descriptions timed (paths under the repository root, extra arguments).
FILES = (
    (CORPUS / "DENSORobot__denso_robot_ros/denso_robot_descriptions/vs060_description/vs060.urdf", ()),
    (CORPUS / "ros-industrial__kuka_experimental/kuka_kr6_support/urdf/kr6r700sixx.xacro", ()),
    (CORPUS / "ros-industrial__fanuc/fanuc_m10ia_support/config/opw_parameters_m10ia.yaml", ()),
)
CHECKS = ("pose", "crosscheck", "proofs", "loci", "ik")
#: `crosscheck verify`'s target on two cores [s] (a goal, reported, never asserted).
GOAL_S = 30.0
_STEP = re.compile(r"^verify .*?: (\w+) — ([0-9.]+) s — ")


def run_verify(path: Path, extra: tuple[str, ...]) -> tuple[float, dict[str, float], int]:
    """(wall time [s], time per check [s], exit status) of one verify in a new process."""
    env = {**os.environ, "CROSSCHECK_PROGRESS": "lines"}
    with tempfile.TemporaryDirectory() as out:
        t = time.perf_counter()
        run = subprocess.run([sys.executable, "-m", "crosscheck", "verify", str(path), *extra, "--out", out],
                             cwd=ROOT, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t
    checks = {m.group(1): float(m.group(2)) for line in run.stderr.splitlines() if (m := _STEP.match(line))}
    return wall, checks, run.returncode


def corpus_times() -> list[tuple[str, float]]:
    """(robot id, seconds) of every corpus row, built one after the other in this process."""
    os.environ["CROSSCHECK_PROGRESS"] = "off"
    sys.path.insert(0, str(ROOT))
    from crosscheck.verify import corpus
    out = []
    for entry in corpus.load_manifest():
        t = time.perf_counter()
        corpus.verify_entry(entry)
        out.append((entry.id, time.perf_counter() - t))
    return out


def corpus_report_s(jobs: int) -> float:
    """Wall time of `crosscheck report --only public_robots --jobs jobs` in a new process [s]."""
    with tempfile.TemporaryDirectory() as out:
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "crosscheck", "report", "--only", "public_robots", "--out", out,
                        "--jobs", str(jobs)], cwd=ROOT, check=True, capture_output=True,
                       env={**os.environ, "CROSSCHECK_PROGRESS": "off"})
        return time.perf_counter() - t


def render(rows, corpus, load, repeat: int) -> str:
    import numpy as np
    lines = [BEGIN, "", "# Benchmark: crosscheck verify (benchmarks/bench_verify.py)", "",
             f"Each verify a new process with the default n, as a user runs it (imports, numba's compile and the "
             f"symbolic proofs included); the median of {repeat} runs. Python {platform.python_version()}, numpy "
             f"{np.__version__}, {os.cpu_count()} cores, `nice` {os.nice(0)}, load average {load[0]:.2f} before and "
             f"{load[1]:.2f} after. Goal: ≤ {GOAL_S:g} s per verify on two cores.", "",
             "| file | exit | wall [s] | " + " | ".join(f"{c} [s] (share)" for c in CHECKS) + " | goal |",
             "|---|---|---|" + "---|" * len(CHECKS) + "---|"]
    for path, status, wall, checks in rows:
        shares = " | ".join(f"{checks[c]:.1f} ({checks[c] / wall:.0%})" if c in checks else "—" for c in CHECKS)
        lines.append(f"| `{path.name}` | {status} | {wall:.1f} | {shares} | "
                     f"{'met' if wall <= GOAL_S else 'NOT met'} |")
    if corpus:
        times, jobs, parallel = corpus
        t = sorted(x for _, x in times)
        slowest = sorted(times, key=lambda x: -x[1])[:5]
        lines += ["", "## Benchmark: crosscheck verify on the public corpus", "",
                  f"Every robot of tests/data/public_robots/ (and its package's OPW file) at CORPUS_N, one after the "
                  f"other in one process: {len(t)} robots in {sum(t):.0f} s; per robot median {statistics.median(t):.2f} s, "
                  f"max {t[-1]:.1f} s (the first robot also pays the process's imports, numba's compile and the symbolic "
                  f"proofs). Slowest: " + ", ".join(f"{i} {x:.1f} s" for i, x in slowest) + ".", "",
                  f"`crosscheck report --only public_robots --jobs {jobs}` (a task per robot): {parallel:.0f} s wall, "
                  f"{parallel / sum(t):.2f} of the one-process sum."]
    return "\n".join(lines + ["", END]) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per file (the median is shown)")
    parser.add_argument("--corpus", action="store_true", help="also time the corpus report in one and in every process")
    parser.add_argument("--out", type=Path, default=OUT, help="the results file (default benchmarks/results.md)")
    args = parser.parse_args()
    load0 = os.getloadavg()[0]
    rows = []
    for path, extra in FILES:
        runs = [run_verify(path, extra) for _ in range(args.repeat)]
        k = sorted(range(len(runs)), key=lambda i: runs[i][0])[len(runs) // 2]        # the median run
        wall, checks, status = runs[k]
        rows.append((path, status, statistics.median(r[0] for r in runs), checks))
        print(f"{path.name}: {wall:.1f} s, exit {status}, {checks}", file=sys.stderr)
    corpus = None
    if args.corpus:
        jobs = os.cpu_count() or 1
        corpus = (corpus_times(), jobs, corpus_report_s(jobs))
        print(f"corpus: {sum(x for _, x in corpus[0]):.0f} s in one process, {corpus[2]:.0f} s on {jobs}", file=sys.stderr)
    text = render(rows, corpus, (load0, os.getloadavg()[0]), args.repeat)
    write_section(text, BEGIN, END, args.out)
    print(text)


if __name__ == "__main__":
    main()
