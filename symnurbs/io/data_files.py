"""Reading data points from CSV or JSON text (used by the CLI; the math modules
never import this).

CSV: one point per line, coordinates separated by commas and/or whitespace, ``#``
starts a comment, numbers are decimals or fractions such as ``7/2``.  JSON: an
array of arrays of numbers or numeric strings; JSON numbers are read by their
decimal text, never through a float.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from ..errors import InputError

__all__ = ["read_points", "parse_points"]

_SEPARATORS = re.compile(r"[,\s;]+")


def read_points(source: str, *, stdin=None) -> list[list[str]]:
    """Read points from a file path, or from ``stdin`` when ``source`` is ``-``."""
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
    return parse_points(text, name=name)


def parse_points(text: str, *, name: str = "input") -> list[list]:
    """Parse CSV or JSON text into rows of number strings (conversion to exact
    numbers, and all checks on them, happen in :func:`symnurbs.points.as_points`)."""
    stripped = text.strip()
    if not stripped:
        raise InputError(f"no data points in {name}: it is empty")
    if stripped.startswith("["):
        return _parse_json(stripped, name)
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        rows.append([field for field in _SEPARATORS.split(line) if field])
    if not rows:
        raise InputError(f"no data points in {name}: only comments and blank lines")
    return rows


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
