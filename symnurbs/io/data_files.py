"""Reading data points from CSV or JSON text (used by the CLI; the math modules
never import this).

CSV: one point per line, coordinates separated by commas and/or whitespace, ``#``
starts a comment, numbers are decimals or fractions such as ``7/2``.  A first
line of column names (``x,y`` or ``x y z``, after any comments) is a header: it
is skipped, and :func:`read_table` returns the names.

Files as spreadsheets write them where the decimal separator is a comma (Czech,
German, French, ...): ``1,5;2`` is the point (3/2, 2).  A file in which any data
line has a ``;`` is read that way, the ``;`` (and whitespace) separating the
coordinates and every comma a decimal comma; ``decimal_comma=True`` (the CLI's
``--decimal-comma``) forces it, ``False`` forbids it.  A separator at the end or
start of a line (``1,2;``) or two with nothing between them is refused with its
line, as is a line with another number of coordinates than the first.

Consecutive repeated points are legal data, but worth a word: with uniform
parameters the curve passes the point twice in a row, with a loop or a cusp there
(chord-length and centripetal parameters refuse them: a zero chord).
:attr:`Table.notes` says so, and :func:`read_points` writes the notes to standard
error.

JSON: an array of arrays of numbers or numeric strings; JSON numbers are read by
their decimal text, never through a float.
"""

from __future__ import annotations

import contextlib
import contextvars
import json
import re
import sys
from fractions import Fraction
from pathlib import Path
from typing import NamedTuple

from ..errors import InputError
from ..kernel.real import to_fraction

__all__ = ["read_points", "parse_points", "read_table", "parse_table", "Table", "decimal_commas"]

_SEPARATORS = re.compile(r"\s*[,;]\s*|\s+")
_SEPARATORS_DECIMAL_COMMA = re.compile(r"\s*;\s*|\s+")
_NAME = re.compile(r"[A-Za-z_][\w.\-]*")
_NOT_NAMES = {"nan", "inf", "infinity"}
_DECIMAL_COMMA_NUMBER = re.compile(r"[+-]?(\d+(,\d*)?|,\d+)([eE][+-]?\d+)?(/[+-]?\d+)?")
#: The CLI's ``--decimal-comma``, in force while a command runs (see :func:`decimal_commas`).
_FORCED: contextvars.ContextVar[bool | None] = contextvars.ContextVar("decimal_comma", default=None)
#: Where :func:`read_points` puts its notes while a command runs (None: standard error at once).
_NOTES: contextvars.ContextVar[list | None] = contextvars.ContextVar("notes", default=None)
_STDERR = object()


class Table(NamedTuple):
    """Data points as read: ``columns``, the names of a CSV header line (``None``
    without one, and for JSON), ``rows``, one list of number strings per point
    (decimal commas already made points), and ``notes``, remarks on legal but
    noteworthy data (repeated consecutive points)."""

    columns: tuple[str, ...] | None
    rows: list[list]
    notes: tuple[str, ...] = ()


@contextlib.contextmanager
def decimal_commas(force: bool | None):
    """Within this block, read files with decimal commas (``True``), never
    (``False``) or as detected (``None``) unless a call says otherwise, and collect
    the notes of :func:`read_points` into the list it yields instead of printing
    them (the CLI prints them after a command that did not fail: a note beside an
    error would be noise).  The CLI's ``--decimal-comma`` sets it around a command."""
    notes: list[str] = []
    token, notes_token = _FORCED.set(force), _NOTES.set(notes)
    try:
        yield notes
    finally:
        _FORCED.reset(token)
        _NOTES.reset(notes_token)


def read_points(source: str, *, stdin=None, decimal_comma: bool | None = None, notes=_STDERR) -> list[list[str]]:
    """Read points from a file path, or from ``stdin`` when ``source`` is ``-``.
    The table's notes go to ``notes`` (a text stream; by default standard error,
    or the list of an enclosing :func:`decimal_commas`; ``None`` drops them), one
    line each, ``symnurbs: note: ...``."""
    table = read_table(source, stdin=stdin, decimal_comma=decimal_comma)
    collected = _NOTES.get()
    if notes is _STDERR and collected is not None:
        collected.extend(f"symnurbs: note: {note}" for note in table.notes)
        return table.rows
    stream = sys.stderr if notes is _STDERR else notes
    if stream is not None:
        for note in table.notes:
            print(f"symnurbs: note: {note}", file=stream)
    return table.rows


def read_table(source: str, *, stdin=None, decimal_comma: bool | None = None) -> Table:
    """Like :func:`read_points`, with the column names of a CSV header line and
    the notes."""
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
    return parse_table(text, name=name, decimal_comma=decimal_comma)


def parse_points(text: str, *, name: str = "input", decimal_comma: bool | None = None) -> list[list]:
    """Parse CSV or JSON text into rows of number strings (conversion to exact
    numbers, and the checks on the points as a whole, happen in
    :func:`symnurbs.construction.points.as_points`)."""
    return parse_table(text, name=name, decimal_comma=decimal_comma).rows


def _plural(count: int, word: str) -> str:
    return f"{count} {word}" if count == 1 else f"{count} {word}s"


def parse_table(text: str, *, name: str = "input", decimal_comma: bool | None = None) -> Table:
    r"""Parse CSV or JSON text into a :class:`Table`.  In CSV every field after the
    header must be a number; every error names its line.

    >>> parse_table("x;y\n1,5;2\n0;0,25\n").rows
    [['1.5', '2'], ['0', '0.25']]
    >>> parse_table("0 0\n1 2\n1 2\n3 0\n").notes[0][:59]
    'lines 2 and 3 of input are the same point (Q_1 = Q_2 = (1, '
    """
    stripped = text.strip()
    if not stripped:
        raise InputError(f"no data points in {name}: it is empty")
    if decimal_comma is None:
        decimal_comma = _FORCED.get()
    if stripped.startswith("["):
        rows = _parse_json(stripped, name, text[:len(text) - len(text.lstrip())].count("\n"))
        return Table(None, rows, _repeated_points(rows, None, name))
    lines = [(number, line.split("#", 1)[0].strip()) for number, line in enumerate(text.splitlines(), start=1)]
    lines = [(number, line) for number, line in lines if line]
    for number, line in lines:
        _check_ends(line, number, name)
    why = ""
    if decimal_comma is None:
        semicolon = next((number for number, line in lines if ";" in line), None)
        decimal_comma = semicolon is not None
        if decimal_comma:
            why = f" (read with decimal commas: line {semicolon} separates by ';')"
    elif decimal_comma:
        why = " (read with decimal commas, as --decimal-comma asks)"
    separators = _SEPARATORS_DECIMAL_COMMA if decimal_comma else _SEPARATORS
    columns = None
    header_line = None
    rows, row_lines = [], []
    for number, line in lines:
        _check_separators(line, number, name, decimal_comma)
        fields = separators.split(line)
        if not rows and columns is None and _is_header(fields):
            columns, header_line = tuple(_unquote(f) for f in fields), number
            continue
        if columns is not None and len(fields) != len(columns):
            raise InputError(
                f"line {number} of {name} has {_plural(len(fields), 'coordinate')}, but the header on line "
                f"{header_line} names {_plural(len(columns), 'column')} ({', '.join(columns)}){why}"
            )
        if not rows and len(fields) < 2:
            raise InputError(f"line {number} of {name} has {_plural(len(fields), 'coordinate')}: "
                             f"a point needs at least 2{why}")
        if rows and len(fields) != len(rows[0]):
            raise InputError(
                f"line {number} of {name} has {_plural(len(fields), 'coordinate')}, but the first point "
                f"(line {row_lines[0]}) has {len(rows[0])}{why}"
            )
        if decimal_comma:
            fields = [_decimal_point(field, j, len(rows), number, name, why) for j, field in enumerate(fields)]
        for j, field in enumerate(fields):
            try:
                to_fraction(field, what=f"coordinate {j} of Q_{len(rows)}")
            except InputError as error:
                raise InputError(f"line {number} of {name}: {error}") from None
        rows.append(fields)
        row_lines.append(number)
    if not rows:
        what = "only a header line" if columns is not None else "only comments and blank lines"
        raise InputError(f"no data points in {name}: {what}")
    return Table(columns, rows, _repeated_points(rows, row_lines, name))


def _check_ends(line: str, number: int, name: str) -> None:
    if line[-1] in ",;":
        raise InputError(f"line {number} of {name} ends with the separator {line[-1]!r}: "
                         f"a coordinate is missing after it (or remove the separator): {line!r}")
    if line[0] in ",;":
        raise InputError(f"line {number} of {name} starts with the separator {line[0]!r}: "
                         f"a coordinate is missing before it: {line!r}")


def _check_separators(line: str, number: int, name: str, decimal_comma: bool) -> None:
    hard = ";" if decimal_comma else ",;"
    double = re.search(rf"[{hard}]\s*[{hard}]", line)
    if double:
        raise InputError(f"line {number} of {name} has two separators with no coordinate between them "
                         f"({double.group()!r}): {line!r}")


def _decimal_point(field: str, j: int, i: int, number: int, name: str, why: str) -> str:
    if "," in field and not _DECIMAL_COMMA_NUMBER.fullmatch(field):
        raise InputError(f"line {number} of {name}: coordinate {j} of Q_{i} must be a decimal or a fraction "
                         f"such as 7/2, got {field!r}{why}")
    return field.replace(",", ".")


def _repeated_points(rows: list[list], row_lines: list[int] | None, name: str) -> tuple[str, ...]:
    """Notes on consecutive equal points (rows already checked, or left for
    ``as_points`` to refuse)."""
    try:
        values = [tuple(to_fraction(c) for c in row) for row in rows]
    except (InputError, TypeError):
        return ()
    notes = []
    for i in range(1, len(values)):
        if values[i] == values[i - 1]:
            where = (f"lines {row_lines[i - 1]} and {row_lines[i]} of {name}" if row_lines
                     else f"points {i - 1} and {i} of {name}")
            point = ", ".join(_short(c) for c in values[i])
            notes.append(f"{where} are the same point (Q_{i - 1} = Q_{i} = ({point})): with uniform parameters "
                         f"the curve passes it twice in a row, with a loop or a cusp there; chord-length and "
                         f"centripetal parameters refuse it (a zero chord)")
    return tuple(notes)


def _short(value: Fraction) -> str:
    return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"


def _unquote(field: str) -> str:
    if len(field) >= 2 and field[0] == field[-1] and field[0] in "\"'":
        return field[1:-1]
    return field


def _is_header(fields: list[str]) -> bool:
    """A line of column names: every field a name (a letter or ``_`` first,
    quoted or not), none of them a number or ``nan``/``inf``."""
    names = [_unquote(f) for f in fields]
    return all(_NAME.fullmatch(n) and n.lower() not in _NOT_NAMES for n in names)


def _parse_json(text: str, name: str, skipped: int = 0) -> list[list]:
    """The rows of a JSON array of arrays; an error names the line its point
    starts on (``skipped``: the blank lines before ``text``)."""
    try:
        data = json.loads(text, parse_float=str, parse_int=str, parse_constant=_reject_constant)
    except json.JSONDecodeError as error:
        raise InputError(f"broken JSON in {name}: {error.msg} at line {error.lineno + skipped}, "
                         f"column {error.colno}") from None
    if not isinstance(data, list) or not all(isinstance(row, list) for row in data):
        raise InputError(f"JSON in {name} must be an array of arrays of numbers, got {text[:60]!r}")
    lines = [line + skipped for line in _json_row_lines(text)]
    for i, (row, line) in enumerate(zip(data, lines)):
        where = f"line {line} of {name}"
        if i == 0 and len(row) < 2:
            raise InputError(f"{where} has {_plural(len(row), 'coordinate')}: a point needs at least 2")
        if len(row) != len(data[0]):
            raise InputError(f"{where} has {_plural(len(row), 'coordinate')}, but the first point "
                             f"(line {lines[0]}) has {len(data[0])}")
        for j, value in enumerate(row):
            if not isinstance(value, str):  # a JSON number arrives as its text; anything else is not a number
                raise InputError(f"{where}: coordinate {j} of Q_{i} must be a number, got {json.dumps(value)}")
            try:
                to_fraction(value, what=f"coordinate {j} of Q_{i}")
            except InputError as error:
                raise InputError(f"{where}: {error}") from None
    return data


def _json_row_lines(text: str) -> list[int]:
    """The line (1-based) on which each element of the outer JSON array starts:
    the '[' of each depth-1 array, strings skipped."""
    lines, depth, line, in_string, escaped = [], 0, 1, False, False
    for char in text:
        if char == "\n":
            line += 1
        if in_string:
            if escaped:
                escaped = False
            elif char == "\\":
                escaped = True
            elif char == '"':
                in_string = False
        elif char == '"':
            in_string = True
        elif char == "[":
            depth += 1
            if depth == 2:
                lines.append(line)
        elif char == "]":
            depth -= 1
    return lines


def _reject_constant(token: str):
    raise InputError(f"coordinates must be finite numbers, got {token} in JSON")
