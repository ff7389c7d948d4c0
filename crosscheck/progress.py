"""Progress of the suite's long steps: a tqdm bar on a terminal, one line per finished step elsewhere.

    from crosscheck import progress

    with progress.step("cross-check irb1400", total=len(providers), unit="provider") as s:
        for p in providers:
            ...
            s.advance()
        s.verdict = "48 of 48 comparisons agree"

    for name in progress.track(reports, "reports", unit="report"):
        ...

Where it goes (`mode()`), always to stderr so that stdout stays the commands' result:

- `Mode.BAR` when stderr is a terminal and the environment variable CI is not set: a step that runs
  longer than `BAR_DELAY_S` shows a tqdm bar (counts, rate, time left when `total` is known; the
  elapsed time otherwise, refreshed every `TICK_S` also while no item finishes); when it ends the
  bar is replaced by the step's one-line summary.  Shorter steps leave nothing.
- `Mode.LINES` otherwise (redirected, piped, CI, or tqdm not installed): one line per finished step, written when it ends:
  what, how long, verdict, e.g. ``crosscheck.md — 54.2 s — 1032 of 1032 comparisons agree``.
- `Mode.OFF`: nothing.

The environment variable CROSSCHECK_PROGRESS = bar | lines | off overrides the choice.  A step
that raises is reported as failed (with the exception) and the exception propagates unchanged.
"""
from __future__ import annotations

import enum
import os
import sys
import threading
import time
from typing import IO, Iterable, Iterator, TypeVar

try:                                                   # the bar needs tqdm; without it a terminal gets lines
    from tqdm import tqdm
except ImportError:                                    # pragma: no cover - tqdm is in the crosscheck extra
    tqdm = None

#: A step shows its bar only after running this long [s]: shorter steps would only flicker.
BAR_DELAY_S = 2.0
#: How often a shown bar is redrawn while no item finishes [s] (its elapsed time keeps moving).
TICK_S = 0.5
#: The environment variable that overrides the automatic choice of `Mode`.
ENV_MODE = "CROSSCHECK_PROGRESS"
#: Separator of the parts of a summary line.
SEP = " — "

T = TypeVar("T")


class Mode(enum.Enum):
    """Where progress goes."""

    BAR = "bar"          # a tqdm bar for every step over BAR_DELAY_S, then its summary line
    LINES = "lines"      # one summary line per finished step
    OFF = "off"          # nothing


def mode(stream: IO[str] | None = None) -> Mode:
    """The mode for `stream` (default: sys.stderr): $CROSSCHECK_PROGRESS if set, else BAR on a
    terminal outside CI, LINES otherwise."""
    forced = os.environ.get(ENV_MODE, "")
    if forced:
        try:
            return Mode(forced.strip().lower())
        except ValueError:
            raise ValueError(f"{ENV_MODE} must be one of {', '.join(m.value for m in Mode)}, got {forced!r}") from None
    stream = sys.stderr if stream is None else stream
    isatty = getattr(stream, "isatty", None)
    terminal = bool(isatty()) if callable(isatty) else False
    return Mode.BAR if terminal and not os.environ.get("CI") and tqdm is not None else Mode.LINES


def format_seconds(seconds: float) -> str:
    """A duration as a reader wants it: "0.4 s", "12.3 s", "2 min 05 s", "1 h 02 min"."""
    if seconds < 60:
        return f"{seconds:.1f} s"
    m, s = divmod(int(round(seconds)), 60)
    if m < 60:
        return f"{m} min {s:02d} s"
    h, m = divmod(m, 60)
    return f"{h} h {m:02d} min"


def format_line(what: str, seconds: float, verdict: str | None = None) -> str:
    """The summary line of a finished step: what, how long, verdict ("done" if none was given)."""
    return SEP.join([what, format_seconds(seconds), verdict or "done"])


class Step:
    """One step of a command; use as a context manager (`step(...)` builds one).

    advance(n) counts finished items; `verdict` (str) set inside the block goes into the summary
    line; `elapsed` is the time since the block was entered [s]."""

    def __init__(self, what: str, total: int | None = None, *, unit: str = "it", stream: IO[str] | None = None,
                 mode: Mode | None = None, delay: float = BAR_DELAY_S) -> None:
        if not isinstance(what, str) or not what.strip():
            raise TypeError(f"what must be a non-empty str naming the step, got {what!r}")
        if total is not None and (isinstance(total, bool) or not isinstance(total, int) or total < 0):
            raise ValueError(f"total must be None or an int ≥ 0 (items in the step), got {total!r}")
        if not isinstance(unit, str) or not unit:
            raise TypeError(f"unit must be a non-empty str, got {unit!r}")
        if mode is not None and not isinstance(mode, Mode):
            raise TypeError(f"mode must be a progress.Mode or None, got {mode!r}")
        if isinstance(delay, bool) or not isinstance(delay, (int, float)) or not delay >= 0:
            raise ValueError(f"delay must be a number of seconds ≥ 0, got {delay!r}")
        self.what, self.total, self.unit, self.delay = what, total, unit, float(delay)
        self.done = 0
        self.verdict: str | None = None
        self._stream = stream
        self._mode = mode
        self._start: float | None = None
        self._end: float | None = None
        self._bar: tqdm | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._ticker: threading.Thread | None = None

    # -- the public side -----------------------------------------------------------------------------
    @property
    def elapsed(self) -> float:
        """Seconds since the step started (until it ended, once it has)."""
        if self._start is None:
            return 0.0
        return (self._end if self._end is not None else time.perf_counter()) - self._start

    @property
    def shown(self) -> bool:
        """Whether a bar was shown for this step (BAR mode, longer than `delay`)."""
        return self._bar is not None

    def advance(self, n: int = 1) -> None:
        """Count n more finished items."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"n must be an int ≥ 0, got {n!r}")
        with self._lock:
            self.done += n
            if self._bar is not None:
                self._bar.update(n)
            elif self._mode is Mode.BAR and self.elapsed >= self.delay:
                self._show()

    # -- the context manager -------------------------------------------------------------------------
    def __enter__(self) -> "Step":
        if self._start is not None:
            raise RuntimeError(f"step {self.what!r} was already started; build a new one")
        self._stream = sys.stderr if self._stream is None else self._stream
        self._mode = mode(self._stream) if self._mode is None else self._mode
        if self._mode is Mode.BAR and tqdm is None:
            raise ModuleNotFoundError("progress bars need the package 'tqdm': pip install 'szkodny-dk-verify[crosscheck]'")
        self._start = time.perf_counter()
        if self._mode is Mode.BAR:
            if self.delay == 0:
                self._show()
            self._ticker = threading.Thread(target=self._tick, name=f"progress: {self.what}", daemon=True)
            self._ticker.start()
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self._end = time.perf_counter()
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join()
        if exc_type is not None:
            if issubclass(exc_type, GeneratorExit):
                self.verdict = f"stopped after {self.done}" + (f" of {self.total}" if self.total is not None else "")
            elif issubclass(exc_type, KeyboardInterrupt):
                self.verdict = "interrupted"
            else:
                self.verdict = f"failed: {exc_type.__name__}: {exc}"
        line = format_line(self.what, self.elapsed, self.verdict)
        with self._lock:
            if self._bar is not None:
                self._bar.close()
                tqdm.write(line, file=self._stream)
            elif self._mode is Mode.LINES:
                self._stream.write(line + "\n")
                self._stream.flush()
        return None                                    # exceptions propagate

    # -- BAR mode ------------------------------------------------------------------------------------
    def _show(self) -> None:
        """Create the bar (the lock is held or no other thread runs yet)."""
        fmt = "{desc}: running, {elapsed} elapsed" if self.total is None and self.done == 0 else None
        # created undisplayed (a huge delay), its clock (time.time) moved back to the step's start, then drawn
        # and the items done so far counted in (smoothing 0: the rate is items / elapsed since the start)
        bar = tqdm(total=self.total, desc=self.what, unit=self.unit, file=self._stream, leave=False,
                   dynamic_ncols=True, bar_format=fmt, mininterval=TICK_S, smoothing=0, delay=float("inf"))
        bar.delay = 0.0
        bar.start_t -= self.elapsed
        bar.n = bar.last_print_n = self.done
        bar.refresh()
        self._bar = bar

    def _tick(self) -> None:
        while not self._stop.wait(TICK_S if self._bar is not None else max(min(self.delay - self.elapsed, TICK_S), 0.01)):
            with self._lock:
                if self._bar is None:
                    if self.elapsed >= self.delay:
                        self._show()
                else:
                    self._bar.refresh()


def step(what: str, total: int | None = None, *, unit: str = "it", stream: IO[str] | None = None,
         mode: Mode | None = None, delay: float = BAR_DELAY_S) -> Step:
    """A step of a command, as a context manager: ``with progress.step("proofs") as s: ...``.

    what: names the step in the bar and the summary line; total: items, if known (advance() counts
    them); stream: default sys.stderr; mode: default `mode(stream)`; delay: seconds before a bar
    appears (BAR mode)."""
    return Step(what, total, unit=unit, stream=stream, mode=mode, delay=delay)


def track(iterable: Iterable[T], what: str, total: int | None = None, *, verdict: str | None = None,
          unit: str = "it", stream: IO[str] | None = None, mode: Mode | None = None,
          delay: float = BAR_DELAY_S) -> Iterator[T]:
    """Iterate over `iterable` as one step, one item at a time (counted when the next is asked for).

    total defaults to len(iterable) where it has one; verdict, if given, goes into the summary line."""
    if total is None and hasattr(iterable, "__len__"):
        total = len(iterable)                          # type: ignore[arg-type]
    with step(what, total, unit=unit, stream=stream, mode=mode, delay=delay) as s:
        for item in iterable:
            yield item
            s.advance()
        s.verdict = verdict
