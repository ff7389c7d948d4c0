"""Shared fixtures: one seeded generator, robots with readable ids, and session-scoped results that
several test files (and the report test) share.  Plain helpers are in helpers.py."""
from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator

import numpy as np
import pytest
from hypothesis import settings

from helpers import ROBOTS, SEED

settings.register_profile("suite", derandomize=True, deadline=None, max_examples=200)
settings.load_profile("suite")

if os.environ.get("MUTANT_UNDER_TEST"):
    # Under mutmut (benchmarks/mutation.py) the mutated functions are its trampolines, which numba
    # cannot compile: where ref_impl is mutated (a stage without MUTATION_COMPILED_IK), verify's ik
    # check and the peers' benchmark run our IK on the NumPy backend (tests that ask for the compiled
    # one by name stop at their input checks, before anything is compiled).
    from crosscheck.ik import peers as _peers
    from crosscheck.paper import proofs as _proofs
    from crosscheck.verify import checks as _checks
    if os.environ.get("MUTATION_COMPILED_IK") != "1":
        _checks.IK_BACKEND = _peers.IK_BACKEND = "numpy"
    # The SymPy proofs (about 10 s, cached per process) are derived here, once, in the process mutmut
    # forks each mutant's run from, not again in every run whose tests reach a verify's proofs check.
    # Of the mutated code they read only what the errata's figures are computed with (Section 4's
    # gripper displacements, ref_impl's FK and minimal increment), which tests/test_section4.py checks.
    _proofs.symbolic_proofs()


def pytest_addoption(parser):
    parser.addoption("--run-slow", action="store_true", default=False,
                     help="also run the tests marked slow (the whole suite; CI runs it: bash .ci/run)")


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: long integration tests, run with --run-slow (bash .ci/run passes it)")
    config.addinivalue_line("markers", "reports: reads the session's report results (`built`); set by this file, "
                                       "the mutation run deselects them (-m 'not reports')")


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(SEED)


@pytest.fixture
def ascii_locale():
    """The C locale (LANG=C) inside the test: a file read or written without an explicit encoding is
    then ASCII, so that a test of a file holding θ', λ or ε sees a missing encoding="utf-8" (in Python's
    UTF-8 mode every file is UTF-8 whatever the locale, and the test passes without seeing it)."""
    import locale
    before = locale.setlocale(locale.LC_CTYPE)
    locale.setlocale(locale.LC_CTYPE, "C")
    try:
        yield
    finally:
        locale.setlocale(locale.LC_CTYPE, before)


@pytest.fixture(params=list(ROBOTS), ids=list(ROBOTS))
def robot(request):
    return ROBOTS[request.param]


class Built:
    """The reports' typed results (crosscheck.report.REPORTS), each built once per session on first
    use: the tests of a module read the same result that the report-determinism test renders."""

    def __init__(self) -> None:
        self._cache: dict = {}

    def __getitem__(self, name: str):
        from crosscheck import report
        if name not in self._cache:              # a report of parts (the corpus) on every core
            self._cache.update(report.build([name]))
        return self._cache[name]

    def all(self) -> dict:
        from crosscheck import report
        missing = [name for name in report.REPORTS if name not in self._cache]
        if missing:
            self._cache.update(report.build(missing))
        return {name: self._cache[name] for name in report.REPORTS}


@pytest.fixture(scope="session")
def built() -> Built:
    return Built()


@pytest.hookimpl(tryfirst=True)             # before xdist reads the groups into the node ids
def pytest_collection_modifyitems(config, items):
    """The fast tier is the default: tests marked slow are skipped unless --run-slow is given.
    Under pytest-xdist (.ci/run runs the suite with `-n auto --dist loadgroup`): the modules that
    read the session's `built` results form one group, so that each report is built once, not once
    per worker; a module whose tests share a module-scoped fixture stays on one worker, so that the
    fixture is built once; every other test goes wherever a worker is free.  While mutmut runs a
    mutant, the fastest test files come first (`_fastest_files_first`)."""
    def shared_scopes(item) -> set:
        info = getattr(item, "_fixtureinfo", None)
        defs = info.name2fixturedefs.values() if info is not None else ()
        return {d[-1].scope for d in defs if d}

    if not config.getoption("--run-slow"):
        skip = pytest.mark.skip(reason="slow: run with --run-slow (bash .ci/run does)")
        for item in items:
            if "slow" in item.keywords:
                item.add_marker(skip)
    module_of = {item: item.nodeid.split("::")[0] for item in items}
    built = {module_of[item] for item in items if "built" in getattr(item, "fixturenames", ())}
    grouped = {module_of[item] for item in items if shared_scopes(item) & {"module", "class", "package"}}
    for item in items:
        if "built" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.reports)
        module = module_of[item]
        if module in built or module in grouped:
            item.add_marker(pytest.mark.xdist_group("built" if module in built else module))
    if "__mutmut_" in os.environ.get("MUTANT_UNDER_TEST", ""):
        _fastest_files_first(items)


#: While mutmut records which tests reach which function (MUTANT_UNDER_TEST=stats): per fixture shared
#: by several tests (scope module, class, package or session), the functions its setup reached.
_SHARED_REACH: dict = {}


def _recording() -> bool:
    return os.environ.get("MUTANT_UNDER_TEST") == "stats"


@contextlib.contextmanager
def _recorded_apart(store: dict, key) -> Iterator[None]:
    """What mutmut records inside the block, stored under `key` and kept out of the current test's
    record (which gets back what it had before)."""
    from mutmut.state import state
    reached = state()._stats
    before = set(reached)
    reached.clear()
    try:
        yield
    finally:
        store[key] = set(reached)
        reached.update(before)


@pytest.hookimpl(hookwrapper=True)
def pytest_fixture_setup(fixturedef, request):
    """mutmut gives a test the functions reached during its own setup, call and teardown, so what a
    shared fixture's setup reaches counts for the first test that uses it only, and a mutant of a
    function that only such a fixture calls would run that one test.  Recorded here per fixture and
    given to every test that uses it (`pytest_runtest_teardown`)."""
    if not _recording() or fixturedef.scope == "function":
        yield
        return
    with _recorded_apart(_SHARED_REACH, fixturedef):
        yield


#: The same per test module, for what importing it reached (module-level data such as the corpus's entries).
_IMPORT_REACH: dict[str, set] = {}


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    """What importing a test module reaches would count for the first test of the session only (mutmut
    clears its record at each test's teardown): recorded here and given to each test of the module."""
    if not _recording() or not isinstance(collector, pytest.Module):
        yield
        return
    with _recorded_apart(_IMPORT_REACH, collector.nodeid):
        yield


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_teardown(item, nextitem):
    """Before mutmut files this test's functions: add those its shared fixtures' setup
    (`pytest_fixture_setup`) and its module's import (`pytest_make_collect_report`) reached."""
    if not _recording():
        return
    from mutmut.state import state
    reached = state()._stats
    reached.update(_IMPORT_REACH.get(item.nodeid.split("::")[0], ()))
    info = getattr(item, "_fixtureinfo", None)
    for defs in (info.name2fixturedefs.values() if info is not None else ()):
        if defs and defs[-1] in _SHARED_REACH:
            reached.update(_SHARED_REACH[defs[-1]])


#: mutmut's record of the clean run (test → seconds), in the directory it runs each mutant's tests from.
MUTMUT_STATS = "mutmut-stats.json"


def _fastest_files_first(items) -> None:
    """While mutmut runs a mutant (benchmarks/mutation.py): the test files in order of their clean-run
    time, fastest first, each file's tests together and in their own order (module fixtures are built
    once), so that `pytest -x` meets a test that kills the mutant as early as it can.  Which tests run,
    and so each verdict, is mutmut's choice; only their order changes."""
    if not os.path.exists(MUTMUT_STATS):
        return
    import json
    with open(MUTMUT_STATS, encoding="utf-8") as f:
        seconds = json.load(f).get("duration_by_test", {})
    per_file: dict[str, float] = {}
    for item in items:
        path = item.nodeid.split("::")[0]
        per_file[path] = per_file.get(path, 0.0) + seconds.get(item.nodeid, 0.0)
    order = {path: i for i, path in enumerate(sorted(per_file, key=lambda p: (per_file[p], p)))}
    items.sort(key=lambda item: order[item.nodeid.split("::")[0]])    # stable: a file's own order kept
