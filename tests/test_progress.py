"""crosscheck.progress: a bar on a terminal for steps over BAR_DELAY_S, one line per finished step
elsewhere (what, how long, verdict), nothing when off; failures are reported and propagate."""
from __future__ import annotations

import io
import re
import time

import pytest

from crosscheck import progress
from crosscheck.progress import Mode

LINE = re.compile(r"^(?P<what>.+) — (?P<time>\d+\.\d s|\d+ min \d\d s|\d+ h \d\d min) — (?P<verdict>.+)$")


class Terminal(io.StringIO):
    """A stream that says it is a terminal."""

    def isatty(self) -> bool:
        return True


@pytest.fixture(autouse=True)
def no_override(monkeypatch):
    monkeypatch.delenv(progress.ENV_MODE, raising=False)
    monkeypatch.delenv("CI", raising=False)


# -- which mode ----------------------------------------------------------------------------------------

def test_mode_is_bar_on_a_terminal_and_lines_when_redirected():
    assert progress.mode(Terminal()) is Mode.BAR
    assert progress.mode(io.StringIO()) is Mode.LINES


def test_mode_is_lines_under_ci_even_on_a_terminal(monkeypatch):
    monkeypatch.setenv("CI", "true")
    assert progress.mode(Terminal()) is Mode.LINES


@pytest.mark.parametrize("value, expected", [("bar", Mode.BAR), ("LINES", Mode.LINES), ("off", Mode.OFF)])
def test_the_environment_overrides_the_mode(monkeypatch, value, expected):
    monkeypatch.setenv(progress.ENV_MODE, value)
    assert progress.mode(io.StringIO()) is expected


def test_a_bad_override_is_an_error_naming_the_variable(monkeypatch):
    monkeypatch.setenv(progress.ENV_MODE, "loud")
    with pytest.raises(ValueError, match="CROSSCHECK_PROGRESS must be one of bar, lines, off, got 'loud'"):
        progress.mode(io.StringIO())


def test_the_default_stream_is_stderr_at_call_time(capsys):
    with progress.step("to stderr", mode=Mode.LINES):
        pass
    out, err = capsys.readouterr()
    assert out == "" and LINE.match(err.strip()).group("what") == "to stderr"


# -- LINES -------------------------------------------------------------------------------------------

def test_lines_mode_writes_one_line_per_finished_step_with_what_time_and_verdict():
    out = io.StringIO()
    with progress.step("cross-check irb1400", total=3, stream=out, mode=Mode.LINES) as s:
        assert out.getvalue() == ""                   # nothing before the step ends
        for _ in range(3):
            s.advance()
        s.verdict = "48 of 48 comparisons agree"
    with progress.step("proofs", stream=out, mode=Mode.LINES):
        time.sleep(0.11)
    lines = out.getvalue().splitlines()
    assert len(lines) == 2
    first, second = (LINE.match(x) for x in lines)
    assert first["what"] == "cross-check irb1400" and first["verdict"] == "48 of 48 comparisons agree"
    assert second["what"] == "proofs" and second["verdict"] == "done"
    assert float(second["time"].split()[0]) >= 0.1
    assert s.done == 3


def test_a_failing_step_is_reported_and_its_exception_propagates():
    out = io.StringIO()
    with pytest.raises(KeyError, match="boom"):
        with progress.step("ik irb1400", stream=out, mode=Mode.LINES):
            raise KeyError("boom")
    m = LINE.match(out.getvalue().strip())
    assert m["what"] == "ik irb1400" and m["verdict"] == "failed: KeyError: 'boom'"


def test_an_interrupted_step_says_so():
    out = io.StringIO()
    with pytest.raises(KeyboardInterrupt):
        with progress.step("report", stream=out, mode=Mode.LINES):
            raise KeyboardInterrupt
    assert LINE.match(out.getvalue().strip())["verdict"] == "interrupted"


def test_track_yields_every_item_and_counts_them():
    out = io.StringIO()
    items = list(progress.track(["a", "b", "c"], "reports", verdict="3 written", stream=out, mode=Mode.LINES))
    assert items == ["a", "b", "c"]
    assert LINE.match(out.getvalue().strip())["verdict"] == "3 written"


def test_track_stopped_early_says_how_far_it_got():
    out = io.StringIO()
    gen = progress.track(range(10), "samples", stream=out, mode=Mode.LINES)
    for k in gen:
        if k == 3:
            break
    gen.close()
    assert LINE.match(out.getvalue().strip())["verdict"] == "stopped after 3 of 10"


def test_off_mode_writes_nothing():
    out = io.StringIO()
    with progress.step("quiet", total=2, stream=out, mode=Mode.OFF, delay=0) as s:
        s.advance(2)
    assert out.getvalue() == ""


# -- BAR ---------------------------------------------------------------------------------------------

def test_a_short_step_on_a_terminal_leaves_nothing():
    out = Terminal()
    with progress.step("quick", total=5, stream=out, mode=Mode.BAR) as s:
        s.advance(5)
    assert out.getvalue() == "" and not s.shown


def test_a_long_step_on_a_terminal_shows_a_bar_then_its_summary_line():
    out = Terminal()
    with progress.step("crosscheck", total=4, unit="provider", stream=out, mode=Mode.BAR, delay=0.05) as s:
        for _ in range(4):
            time.sleep(0.04)
            s.advance()
        s.verdict = "all agree"
    text = out.getvalue()
    assert s.shown
    assert "crosscheck:" in text and "/4" in text and "provider" in text      # tqdm's bar was drawn
    last = text.replace("\r", "\n").strip().splitlines()[-1]
    assert LINE.match(last)["verdict"] == "all agree"


def test_a_bar_appears_during_a_long_call_that_counts_nothing():
    """A single long computation (no advance) still shows its elapsed time once past the delay."""
    out = Terminal()
    with progress.step("proofs", stream=out, mode=Mode.BAR, delay=0.05) as s:
        time.sleep(0.05 + 3 * progress.TICK_S)
    assert s.shown
    assert "proofs: running" in out.getvalue() and "elapsed" in out.getvalue()


# -- formatting and bad input --------------------------------------------------------------------------

@pytest.mark.parametrize("seconds, text", [(0.04, "0.0 s"), (12.34, "12.3 s"), (59.94, "59.9 s"),
                                           (125.0, "2 min 05 s"), (3725.0, "1 h 02 min")])
def test_durations_read_naturally(seconds, text):
    assert progress.format_seconds(seconds) == text


def test_format_line():
    assert progress.format_line("ik", 2.04, "5 of 5 LINs pass") == "ik — 2.0 s — 5 of 5 LINs pass"
    assert progress.format_line("ik", 2.04) == "ik — 2.0 s — done"


@pytest.mark.parametrize("kwargs, error, match", [
    ({"what": ""}, TypeError, "what must be a non-empty str"),
    ({"what": 3}, TypeError, "what must be a non-empty str"),
    ({"what": "x", "total": -1}, ValueError, "total must be None or an int ≥ 0"),
    ({"what": "x", "total": 2.5}, ValueError, "total must be None or an int ≥ 0"),
    ({"what": "x", "mode": "bar"}, TypeError, "mode must be a progress.Mode"),
    ({"what": "x", "delay": -1}, ValueError, "delay must be a number of seconds ≥ 0"),
])
def test_bad_arguments_are_named(kwargs, error, match):
    with pytest.raises(error, match=match):
        progress.step(**kwargs)


def test_advance_rejects_a_negative_count_and_a_step_runs_once():
    s = progress.step("x", stream=io.StringIO(), mode=Mode.LINES)
    with s:
        with pytest.raises(ValueError, match="n must be an int ≥ 0"):
            s.advance(-1)
    with pytest.raises(RuntimeError, match="already started"):
        with s:
            pass


def test_without_tqdm_a_terminal_gets_lines_and_a_forced_bar_names_the_package(monkeypatch):
    monkeypatch.setattr(progress, "tqdm", None)
    assert progress.mode(Terminal()) is Mode.LINES
    out = Terminal()
    with progress.step("no tqdm", stream=out):
        pass
    assert LINE.match(out.getvalue().strip())["what"] == "no tqdm"
    with pytest.raises(ModuleNotFoundError, match="'tqdm'"):
        with progress.step("forced", stream=out, mode=Mode.BAR):
            pass
