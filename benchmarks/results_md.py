"""benchmarks/results.md, shared by the benchmarks: each writes its own section between its markers."""
from __future__ import annotations

from pathlib import Path

OUT = Path(__file__).resolve().parent / "results.md"


def write_section(text: str, begin: str, end: str, out: Path = OUT) -> None:
    """Replace the section of `out` between the markers `begin` and `end` by `text` (which holds
    them; append it if absent), keep the rest."""
    old = out.read_text(encoding="utf-8") if out.exists() else ""
    if begin in old and end in old:
        head, rest = old.split(begin, 1)
        tail = rest.split(end, 1)[1].lstrip("\n")
        new = head + text + ("\n" + tail if tail else "")
    else:
        new = old.rstrip("\n") + ("\n\n" if old else "") + text
    out.write_text(new, encoding="utf-8")
