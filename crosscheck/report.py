"""Writes reports/: the registry of reports (`REPORTS`, in order), each built as a typed result by its
domain module and rendered by its module of `crosscheck.render`.  Never edit the output.

`make(name, out_dir)` builds and renders one into a `Report` (its file, markdown, one-line verdict and
the suite's failed checks); `write_reports` writes them.  Claims of the paper that do not hold are
findings in the reports, not failures of the suite.

`build(names, jobs)` builds the typed results in `jobs` worker processes: each report is a task, and a
report made of independent parts (the public corpus, a robot each) is a task per part, joined in the
parent; the longest tasks start first.  Each task's result is the one a single process computes: a
report's randomness is seeded by the report itself, never by the order of the tasks.  Every build
and render runs on `BLAS_THREADS` BLAS thread (`blas_threads`), in this process and in each worker.
"""
from __future__ import annotations

import contextlib
import dataclasses
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

import ref_impl as ri

from .paper import section4
from .render import GENERATED, Report


def _build_proofs():
    from .paper import proofs
    return proofs.symbolic_proofs()


def _build_crosscheck():
    from .compare import suite
    return suite.build_crosscheck()


def _build_accuracy():
    from .paper import accuracy
    return accuracy.build_accuracy(ri.IRB1400)


def _build_singularities():
    from .paper import loci
    return loci.build_singularities()


def _build_ik():
    from .ik import scenarios
    return scenarios.build_ik()


def _build_ik_peers():
    from .ik import peers
    return peers.build_ik_peers()


def _build_robots():
    from .compare import suite
    return suite.build_robots()


def _build_public_robots():
    from .verify import corpus
    return corpus.build_public_robots()


def _corpus_parts() -> Sequence:
    from .verify import corpus
    return corpus.load_manifest()


def _corpus_shared():
    from .paper import proofs
    return proofs.symbolic_proofs()


def _corpus_part(entry, symbolic):
    from .paper import proofs
    from .verify import corpus
    proofs.adopt_symbolic_proofs(symbolic)          # verify's proofs check reads them; derived in the parent
    return corpus.verify_entry(entry)


def _corpus_join(rows):
    from .verify import corpus
    return corpus.public_robots(corpus.CORPUS, rows)


def _renderer(module: str) -> Callable[[object, Path], Report]:
    """`crosscheck.render.<module>.report`, imported when the report is written."""
    def write(result, out_dir: Path) -> Report:
        import importlib
        return importlib.import_module(f"crosscheck.render.{module}").report(result, out_dir)
    return write


@dataclass(frozen=True)
class Parts:
    """A report whose result is made of independent parts: `parts()` lists them, `build(part, shared)`
    builds one (in any process), `join(results)` makes the report's result of them, in the order listed;
    `shared()`, if given, is what every part reads and the parent computes once (else shared is None)."""

    parts: Callable[[], Sequence]
    build: Callable[[Any, Any], object]
    join: Callable[[list], object]
    shared: Callable[[], Any] | None = None


@dataclass(frozen=True)
class Maker:
    """How one report is made: `build()` → its typed result, `write(result, out_dir)` → Report.
    seconds: its build time in one process (measured: `crosscheck report --jobs 1`), only to start the
    longest builds first; parts: how to build it in parallel parts (`Parts`), if it can be."""

    build: Callable[[], object]
    write: Callable[[object, Path], Report]
    seconds: float = 1.0
    parts: Parts | None = None


#: The reports in order: name (for `--only`) → Maker.
REPORTS: dict[str, Maker] = {
    "paper_reproduction": Maker(section4.build_section4, _renderer("paper_reproduction"), 4.5),
    "proofs": Maker(_build_proofs, _renderer("proofs"), 6.9),
    "crosscheck": Maker(_build_crosscheck, _renderer("crosscheck"), 38.0),
    "accuracy": Maker(_build_accuracy, _renderer("accuracy"), 0.9),
    "singularities": Maker(_build_singularities, _renderer("singularities"), 1.4),
    "ik": Maker(_build_ik, _renderer("ik"), 6.1),
    "ik_peers": Maker(_build_ik_peers, _renderer("ik_peers"), 49.0),
    "robots": Maker(_build_robots, _renderer("robots"), 13.5),
    "public_robots": Maker(_build_public_robots, _renderer("public_robots"), 174.0,
                           Parts(_corpus_parts, _corpus_part, _corpus_join, _corpus_shared)),
}


def default_jobs() -> int:
    """Worker processes of `build`: one per core this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


#: BLAS threads of a process while it builds or renders reports.  Their matrices (6 × 6 and 4 × 4,
#: stacked over a few thousand samples) are far below OpenBLAS's threading thresholds, so more threads
#: gain nothing and compete with `build`'s worker processes; with one, no figure can depend on how many
#: cores a machine has (the environment section of each report names the count).
BLAS_THREADS = 1


@contextlib.contextmanager
def blas_threads(n: int = BLAS_THREADS) -> Iterator[None]:
    """Every BLAS library of this process on n threads inside the block: numpy's and scipy's own
    OpenBLAS (scipy.linalg is loaded first, so that its copy is limited too)."""
    import importlib
    import threadpoolctl
    importlib.import_module("scipy.linalg")
    with threadpoolctl.threadpool_limits(n, user_api="blas"):
        yield


def _task(name: str, part, shared=None) -> object:
    """One task of `build` (a worker process runs it): the report `name`, or one part of it."""
    maker = REPORTS[name]
    with blas_threads():
        return maker.build() if part is None else maker.parts.build(part, shared)


def build(names: Sequence[str] | None = None, jobs: int | None = None) -> dict[str, object]:
    """The typed results of the named reports (default: all), by name, in REPORTS's order, built in
    `jobs` worker processes (default `default_jobs()`; 1, or a single task: in this process, one after
    the other).  A task that raises stops the build with its exception."""
    names = list(REPORTS) if names is None else list(names)
    unknown = [n for n in names if n not in REPORTS]
    if unknown:
        raise ValueError(f"unknown reports {unknown}; reports: {', '.join(REPORTS)}")
    jobs = default_jobs() if jobs is None else jobs
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs must be an int ≥ 1, got {jobs!r}")
    from . import progress
    parts = {n: list(REPORTS[n].parts.parts()) for n in names if jobs > 1 and REPORTS[n].parts is not None}
    whole = sorted((n for n in names if n not in parts), key=lambda n: -REPORTS[n].seconds)
    tasks = [(n, None, None) for n in whole] + [(n, i, p) for n in parts for i, p in enumerate(parts[n])]
    jobs = min(jobs, len(tasks))
    if jobs <= 1:                               # one task, or one process: here, in REPORTS's order
        return {name: _task(name, None) for name in names}
    import concurrent.futures as cf
    import multiprocessing
    done: dict = {}
    with progress.step(f"build {len(names)} reports in {jobs} processes", total=len(tasks), unit="task") as step, \
            cf.ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_task, n, None): (n, None) for n in whole}
        try:
            for n in parts:                     # what the parts share: here, while the workers build
                with blas_threads():
                    shared = REPORTS[n].parts.shared() if REPORTS[n].parts.shared is not None else None
                futures |= {pool.submit(_task, n, p, shared): (n, i) for i, p in enumerate(parts[n])}
            for f in cf.as_completed(futures):
                done[futures[f]] = f.result()
                step.advance()
        except BaseException:
            for f in futures:
                f.cancel()
            raise
        step.verdict = f"{len(tasks)} tasks"
    results = {n: done[(n, None)] for n in whole}
    for n in parts:
        results[n] = REPORTS[n].parts.join([done[(n, i)] for i in range(len(parts[n]))])
    return {n: results[n] for n in names}


def make(name: str, out_dir: Path, result=None) -> Report:
    """Build (unless `result` is given) and render one report; figures go into out_dir/figures."""
    if name not in REPORTS:
        raise ValueError(f"unknown report {name!r}; reports: {', '.join(REPORTS)}")
    maker = REPORTS[name]
    with blas_threads():
        result = maker.build() if result is None else result
        return dataclasses.replace(maker.write(result, Path(out_dir)), result=result)


def write_index(out_dir: Path, reports: list[Report]) -> None:
    index = GENERATED + "# Reports\n\n" + "".join(f"- [{r.name}]({r.name}): {r.verdict}\n" for r in reports)
    (out_dir / "README.md").write_text(index, encoding="utf-8")


def write_reports(out_dir: Path, only: tuple[str, ...] | None = None, built: dict | None = None,
                  jobs: int | None = 1) -> list[Report]:
    """Write every report (or those named in `only`) into out_dir and, for a full run, the index;
    return the Reports.  built: typed results already built, by report name (the tests share them);
    the others are built in `jobs` processes (`build`; None: one per core).  Each report is a
    `progress.step` (a bar on a terminal, a line per report elsewhere)."""
    from . import progress
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(REPORTS) if only is None else list(only)
    built = dict(built or {})
    missing = [n for n in names if n not in built]
    if jobs != 1 and missing:
        built.update(build(missing, jobs))
    written = []
    for i, name in enumerate(names, start=1):
        with progress.step(f"[{i}/{len(names)}] {name}") as step:
            rep = make(name, out_dir, built.get(name))
            step.verdict = rep.verdict + (f" ({len(rep.failures)} FAILED)" if rep.failures else "")
        (out_dir / rep.name).write_text(rep.text, encoding="utf-8")
        written.append(rep)
    if only is None:
        write_index(out_dir, written)
        write_verdicts(out_dir, written)
    return written


VERDICTS_FILE = "verdicts.json"


def write_verdicts(out_dir: Path, reports: list[Report]) -> None:
    """reports/verdicts.json: every report's claim id → verdict (`crosscheck.verdicts`), the layer
    that is the same on every machine."""
    from . import verdicts
    layer = {r.name.removesuffix(".md"): verdicts.of(r.name.removesuffix(".md"), r.result) for r in reports}
    (out_dir / VERDICTS_FILE).write_text(verdicts.dumps(layer), encoding="utf-8")


README_BEGIN = "<!-- verify-example:begin -->\n```\n"
README_END = "```\n<!-- verify-example:end -->"
#: The corpus robot whose verify the README shows (a ROS-Industrial xacro, every check judged).
README_ROBOT = "kuka_kr6r700sixx"


def verify_example(corpus) -> str:
    """The README's example: the command and what it prints, for README_ROBOT of the public corpus
    (`crosscheck.verify.corpus.PublicRobotsResult`), with the file's path as the repository names it."""
    from .verify.command import summary_lines
    from .verify.output import default_out_dir
    row = next(r for r in corpus.rows if r.entry.id == README_ROBOT)
    path = str(row.entry.file.relative_to(corpus.root.parents[2]))
    result = dataclasses.replace(row.result, source=dataclasses.replace(row.result.source, path=path))
    tip = f" --tip {row.entry.tip}" if row.entry.tip else ""
    return "\n".join([f"$ crosscheck verify {path}{tip} --n {corpus.n}",
                      *summary_lines(result, default_out_dir(result) / "verify.md")]) + "\n"


def refresh_readme(readme: Path, corpus) -> bool:
    """Rewrite the README's verify example (`verify_example`) from the public corpus's run.
    Returns whether the file changed."""
    text = readme.read_text(encoding="utf-8")
    start, end = text.index(README_BEGIN) + len(README_BEGIN), text.index(README_END)
    new = text[:start] + verify_example(corpus) + text[end:]
    if new != text:
        readme.write_text(new, encoding="utf-8")
    return new != text


def main_table(result: section4.Section4Result | None = None) -> str:
    """The Section 4 table as the main command prints it."""
    from .render.paper_reproduction import claims_table
    return claims_table((result or section4.build_section4()).claims)
