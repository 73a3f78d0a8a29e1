"""Starting data for the explorer: the thesis's points, the data sets shipped in
``docs/data/`` of a source checkout, or a CSV/JSON file given to ``symnurbs serve``."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..construction import thesis
from ..construction.points import as_points
from ..io.data_files import read_table

__all__ = ["Source", "data_sets", "DATA_DIRECTORY"]

#: ``docs/data`` beside the package in a source checkout (absent in a wheel).
DATA_DIRECTORY = Path(__file__).resolve().parents[2] / "docs" / "data"


@dataclass(frozen=True)
class Source:
    """A named set of points, each coordinate an exact number string."""

    name: str
    title: str
    points: list

    @classmethod
    def thesis(cls) -> Source:
        return cls("thesis", "the thesis's 9 points (chapter 3)", [[_text(c) for c in q] for q in thesis.POINTS])

    @classmethod
    def from_file(cls, path: str, title: str | None = None) -> Source:
        """The points of a CSV or JSON file, checked as the library checks points
        (a bad file raises :class:`~symnurbs.errors.InputError` with its message)."""
        rows = read_table(path).rows
        as_points(rows)
        return cls(Path(path).name, title or Path(path).name, [[str(c) for c in row] for row in rows])


def _text(value) -> str:
    return str(value)


def data_sets() -> list[Source]:
    """The CSV files of ``docs/data`` (none outside a source checkout)."""
    if not DATA_DIRECTORY.is_dir():
        return []
    out = []
    for path in sorted(DATA_DIRECTORY.glob("*.csv")):
        try:
            out.append(Source.from_file(str(path), f"docs/data/{path.name}"))
        except ValueError:
            continue
    return out
