"""The performance table of docs/performance.md (once in the README, hence the
names), rewritten by ``python -m benchmarks --write-readme`` (``make bench``)
between two marker comments."""

from __future__ import annotations

from pathlib import Path

BEGIN = "<!-- benchmarks: begin (written by `make bench`; edits here are overwritten) -->"
END = "<!-- benchmarks: end -->"
README = Path(__file__).resolve().parents[1] / "docs" / "performance.md"


class MarkersMissing(ValueError):
    """The README has no (or a broken) pair of benchmark markers."""


def block(machine: dict[str, str], table: str, footer: str, date: str, minutes: float) -> str:
    """What goes between the markers: the run, the machine it ran on, the table."""
    line = "; ".join(f"{k} {v}" for k, v in machine.items())
    return (f"Latest run: `make bench` on {date}, {minutes:.0f} min in all. Machine: {line}.\n\n"
            f"{table}\n\n{footer}\n")


def replace_between(text: str, content: str) -> str:
    """``text`` with everything between the markers replaced by ``content``."""
    start, end = text.find(BEGIN), text.find(END)
    if start < 0 or end < 0 or end < start or text.count(BEGIN) != 1 or text.count(END) != 1:
        raise MarkersMissing(f"expected one {BEGIN!r} followed by one {END!r}")
    return text[:start + len(BEGIN)] + "\n" + content + text[end:]


def write(content: str, path: Path = README) -> None:
    path.write_text(replace_between(path.read_text(encoding="utf-8"), content), encoding="utf-8")
