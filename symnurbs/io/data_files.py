"""Reading data points from CSV or JSON text (used by the CLI; the math modules
never import this).

CSV: one point per line, coordinates separated by commas and/or whitespace, ``#``
starts a comment, numbers are decimals or fractions such as ``7/2``.  A first
line of column names (``x,y`` or ``x y z``, after any comments) is a header: it
is skipped, and :func:`read_table` returns the names.  JSON: an
array of arrays of numbers or numeric strings; JSON numbers are read by their
decimal text, never through a float.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import NamedTuple

from ..errors import InputError
from ..kernel.real import to_fraction

__all__ = ["read_points", "parse_points", "read_table", "parse_table", "Table"]

_SEPARATORS = re.compile(r"[,\s;]+")
_NAME = re.compile(r"[A-Za-z_][\w.\-]*")
_NOT_NAMES = {"nan", "inf", "infinity"}


class Table(NamedTuple):
    """Data points as read: ``columns``, the names of a CSV header line (``None``
    without one, and for JSON), and ``rows``, one list of number strings per point."""

    columns: tuple[str, ...] | None
    rows: list[list]


def read_points(source: str, *, stdin=None) -> list[list[str]]:
    """Read points from a file path, or from ``stdin`` when ``source`` is ``-``."""
    return read_table(source, stdin=stdin).rows


def read_table(source: str, *, stdin=None) -> Table:
    """Like :func:`read_points`, with the column names of a CSV header line."""
    if source == "-":
        text = (stdin.read() if stdin is not None else "")
        name = "standard input"
    else:
        path = Path(source)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise InputError(f"cannot read {source!r}: no such file") from None
        except IsADirectoryError:
            raise InputError(f"cannot read {source!r}: it is a directory") from None
        except (OSError, UnicodeDecodeError) as error:
            raise InputError(f"cannot read {source!r}: {error}") from None
        name = repr(source)
    return parse_table(text, name=name)


def parse_points(text: str, *, name: str = "input") -> list[list]:
    """Parse CSV or JSON text into rows of number strings (conversion to exact
    numbers, and the checks on the points as a whole, happen in
    :func:`symnurbs.construction.points.as_points`)."""
    return parse_table(text, name=name).rows


def parse_table(text: str, *, name: str = "input") -> Table:
    """Parse CSV or JSON text into a :class:`Table`.  In CSV every field after the
    header must be a number; the error names its line."""
    stripped = text.strip()
    if not stripped:
        raise InputError(f"no data points in {name}: it is empty")
    if stripped.startswith("["):
        return Table(None, _parse_json(stripped, name))
    columns = None
    header_line = None
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [field for field in _SEPARATORS.split(line) if field]
        if not rows and columns is None and _is_header(fields):
            columns, header_line = tuple(_unquote(f) for f in fields), number
            continue
        if columns is not None and len(fields) != len(columns):
            raise InputError(
                f"line {number} of {name} has {len(fields)} coordinates, but the header on line "
                f"{header_line} names {len(columns)} columns ({', '.join(columns)})"
            )
        for j, field in enumerate(fields):
            try:
                to_fraction(field, what=f"coordinate {j} of Q_{len(rows)}")
            except InputError as error:
                raise InputError(f"line {number} of {name}: {error}") from None
        rows.append(fields)
    if not rows:
        what = "only a header line" if columns is not None else "only comments and blank lines"
        raise InputError(f"no data points in {name}: {what}")
    return Table(columns, rows)


def _unquote(field: str) -> str:
    if len(field) >= 2 and field[0] == field[-1] and field[0] in "\"'":
        return field[1:-1]
    return field


def _is_header(fields: list[str]) -> bool:
    """A line of column names: every field a name (a letter or ``_`` first,
    quoted or not), none of them a number or ``nan``/``inf``."""
    names = [_unquote(f) for f in fields]
    return all(_NAME.fullmatch(n) and n.lower() not in _NOT_NAMES for n in names)


def _parse_json(text: str, name: str) -> list[list]:
    try:
        data = json.loads(text, parse_float=str, parse_int=str, parse_constant=_reject_constant)
    except json.JSONDecodeError as error:
        raise InputError(f"broken JSON in {name}: {error.msg} at line {error.lineno}, column {error.colno}") from None
    if not isinstance(data, list) or not all(isinstance(row, list) for row in data):
        raise InputError(f"JSON in {name} must be an array of arrays of numbers, got {text[:60]!r}")
    return data


def _reject_constant(token: str):
    raise InputError(f"coordinates must be finite numbers, got {token} in JSON")
