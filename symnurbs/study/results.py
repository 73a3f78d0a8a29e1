"""The results file of a study: one SQLite database, readable by any SQLite reader.

Table ``results``: one row per (dataset, method, degree, weights) -- the primary
key, so no row can be there twice -- with the columns of :data:`COLUMNS`:
``dataset``, ``method`` (1-9, Table 2's numbering), ``knots``, ``parametrization``,
``degree``, ``weights``, ``points`` (how many), ``status`` (``ok`` or the cause),
``error`` (the full message), one column per metric of ``symnurbs compare``
(REAL; ``inflection_excess`` INTEGER; NULL where there is no value), ``seconds``
(the method's build and measurement time), ``symnurbs_version`` and ``options``
(the study's options as JSON).  Table ``study`` holds key/value facts (the corpus,
the first command line).

The rows of one task (a data set × all methods) are written in one transaction as
soon as the task finishes, so a study killed at any moment leaves whole tasks only;
:meth:`Results.done` tells a resumed study which tasks to skip.
"""

from __future__ import annotations

import sqlite3
from pathlib import Path
from typing import Iterable

from ..errors import InputError
from .tasks import METRIC_KEYS

__all__ = ["COLUMNS", "Results"]

COLUMNS: tuple[tuple[str, str], ...] = (
    ("dataset", "TEXT NOT NULL"), ("method", "INTEGER NOT NULL"), ("knots", "TEXT"),
    ("parametrization", "TEXT"), ("degree", "INTEGER NOT NULL"), ("weights", "TEXT NOT NULL"),
    ("points", "INTEGER"), ("status", "TEXT NOT NULL"), ("error", "TEXT"),
    *((key, "INTEGER" if key == "inflection_excess" else "REAL") for key in METRIC_KEYS),
    ("seconds", "REAL"), ("symnurbs_version", "TEXT"), ("options", "TEXT"),
)
_NAMES = tuple(name for name, _ in COLUMNS)
_SCHEMA = (
    "CREATE TABLE IF NOT EXISTS results ("
    + ", ".join(f"{name} {kind}" for name, kind in COLUMNS)
    + ", PRIMARY KEY (dataset, method, degree, weights))"
)


class Results:
    """A study's results file, opened for writing (``create``) or for reading."""

    def __init__(self, path: str | Path, *, create: bool = False, resume: bool = False):
        self.path = Path(path)
        exists = self.path.exists()
        if create and exists and not resume:
            raise InputError(f"the results file {str(self.path)!r} exists: add --resume to go on with it, "
                             "or choose another --out")
        if not create and not exists:
            raise InputError(f"no results file {str(self.path)!r}")
        try:
            self.connection = sqlite3.connect(str(self.path))
            self.connection.execute(_SCHEMA)
            self.connection.execute("CREATE TABLE IF NOT EXISTS study (key TEXT PRIMARY KEY, value TEXT)")
            self.connection.commit()
        except sqlite3.DatabaseError as error:
            raise InputError(f"{str(self.path)!r} is not a study's results file: {error}") from None

    def close(self) -> None:
        self.connection.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def set_fact(self, key: str, value: str, *, replace: bool = False) -> None:
        verb = "INSERT OR REPLACE" if replace else "INSERT OR IGNORE"
        with self.connection:
            self.connection.execute(f"{verb} INTO study VALUES (?, ?)", (key, value))

    def facts(self) -> dict[str, str]:
        return dict(self.connection.execute("SELECT key, value FROM study"))

    def write(self, rows: Iterable[dict]) -> int:
        """Insert the rows of one task in one transaction; the number written."""
        rows = list(rows)
        marks = ", ".join("?" for _ in _NAMES)
        with self.connection:
            self.connection.executemany(f"INSERT INTO results ({', '.join(_NAMES)}) VALUES ({marks})",
                                        [tuple(row[name] for name in _NAMES) for row in rows])
        return len(rows)

    def done(self) -> set[tuple]:
        """The (dataset, method, degree, weights) keys already written."""
        return set(self.connection.execute("SELECT dataset, method, degree, weights FROM results"))

    def count(self) -> int:
        return self.connection.execute("SELECT COUNT(*) FROM results").fetchone()[0]

    def rows(self) -> list[dict]:
        """Every row, as dicts keyed by column name, in key order."""
        cursor = self.connection.execute(
            f"SELECT {', '.join(_NAMES)} FROM results ORDER BY degree, weights, dataset, method")
        return [dict(zip(_NAMES, values)) for values in cursor]
