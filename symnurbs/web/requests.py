"""The explorer's request bodies, read strictly (no Starlette here: plain Python).

A body is JSON text.  Numbers are kept as the text they were written in (JSON's
``3.25`` is the string ``"3.25"``, read later by the library's exact input parsing,
:func:`symnurbs.kernel.real.to_fraction`), so a coordinate never passes through a
float and no user string reaches ``eval``.  Everything else is checked here, each
problem a :class:`~symnurbs.errors.SymnurbsError` naming the field and the value:

* the body is one JSON object with only the fields of its endpoint;
* ``points``: 2 to :data:`MAX_POINTS` points, each a list of numbers or number
  strings, every number at most :data:`MAX_NUMBER_CHARS` characters with a decimal
  exponent of at most :data:`MAX_EXPONENT` (``1e999999`` would be a million-digit
  integer);
* ``degree``: a JSON integer from 1 to :data:`MAX_DEGREE`;
* ``parametrization``, ``knots``, ``weights``: a method name, or (knots, weights)
  a list of exact numbers.

The library itself then rejects what only the construction can see (a zero chord,
a degree too high for the points, Schoenberg–Whitney), with its own error classes.
"""

from __future__ import annotations

import json
import re
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import DegreeError, InputError, KnotVectorError, MethodError, QuantityError, WeightError

__all__ = ["MAX_POINTS", "MAX_DEGREE", "MAX_NUMBER_CHARS", "MAX_EXPONENT", "MAX_BODY_BYTES", "MAX_CSV_BYTES",
           "read_body", "number_text", "curve_input", "explain_input", "compare_input", "CURVE_FIELDS", "field_of"]

#: The documented limits of the web app (the library itself has none of these).
MAX_POINTS = 2000
MAX_DEGREE = 15
MAX_NUMBER_CHARS = 64
MAX_EXPONENT = 40
MAX_BODY_BYTES = 1_000_000
MAX_CSV_BYTES = 500_000

CURVE_FIELDS = ("points", "degree", "parametrization", "knots", "weights")
_NUMBER = re.compile(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?(/[+-]?\d+)?\s*")


class _JsonInt(str):
    """A JSON integer, kept as its text."""


class _JsonFloat(str):
    """A JSON number with a fraction or an exponent, kept as its text."""


def _no_constant(token: str):
    raise InputError(f"numbers must be finite, got {token} in the JSON body")


def read_body(raw: bytes) -> dict:
    """The JSON object of a request body (numbers as their text)."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError("the request body must be UTF-8 JSON text") from None
    if not text.strip():
        raise InputError("the request body is empty; send a JSON object such as {\"points\": [[\"1\", \"2\"], …]}")
    try:
        data = json.loads(text, parse_int=_JsonInt, parse_float=_JsonFloat, parse_constant=_no_constant)
    except json.JSONDecodeError as error:
        raise InputError(f"broken JSON in the request body: {error.msg} at line {error.lineno}, "
                         f"column {error.colno}") from None
    except RecursionError:
        raise InputError("the JSON body is nested too deeply") from None
    if not isinstance(data, dict):
        raise InputError(f"the request body must be a JSON object, got {_kind(data)}")
    return data


def _kind(value) -> str:
    if isinstance(value, _JsonInt | _JsonFloat):
        return f"the number {value}"
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    if isinstance(value, str):
        return f"the string {value[:40]!r}"
    return {list: "an array", dict: "an object"}.get(type(value), type(value).__name__)


def _only(body: dict, allowed: tuple[str, ...]) -> None:
    extra = [key for key in body if key not in allowed]
    if extra:
        raise InputError(f"unknown field {extra[0]!r} in the request body; the fields are {', '.join(allowed)}")


def number_text(value, what: str) -> str:
    """One exact number as text, checked for size (the library converts it)."""
    if isinstance(value, bool) or not isinstance(value, str):
        raise InputError(f"{what} must be a number or a string such as \"7/2\", got {_kind(value)}")
    text = str(value).strip()
    if len(text) > MAX_NUMBER_CHARS:
        raise InputError(f"{what} has {len(text)} characters, more than the limit of {MAX_NUMBER_CHARS}: "
                         f"{text[:24]}…")
    match = _NUMBER.fullmatch(text)
    if match is None:
        raise InputError(f"{what} must be a decimal or a fraction such as 7/2, got {text!r}")
    exponent = match.group(3)
    if exponent and abs(int(exponent[1:])) > MAX_EXPONENT:
        raise InputError(f"{what} has the exponent {exponent[1:]}, beyond the limit of ±{MAX_EXPONENT}: {text!r}")
    return text


def _points(value) -> list[list[str]]:
    if not isinstance(value, list):
        raise InputError(f"points must be an array of points such as [[\"1\", \"2\"], [\"3\", \"2\"]], got {_kind(value)}")
    if len(value) > MAX_POINTS:
        raise InputError(f"{len(value)} points are more than the limit of {MAX_POINTS}")
    if len(value) < 2:
        raise InputError(f"points must hold at least 2 points, got {len(value)}")
    rows = []
    for i, q in enumerate(value):
        if not isinstance(q, list):
            raise InputError(f"point Q_{i} must be an array of coordinates, got {_kind(q)}")
        if not 1 <= len(q) <= 3:
            raise InputError(f"point Q_{i} has {len(q)} coordinates; the explorer takes 2-D and 3-D points")
        rows.append([number_text(c, f"coordinate {j} of Q_{i}") for j, c in enumerate(q)])
    return rows


def _degree(value) -> int:
    if not isinstance(value, _JsonInt):
        raise DegreeError(f"degree must be a JSON integer, got {_kind(value)}")
    if len(value) > 4 or not 1 <= int(value) <= MAX_DEGREE:
        raise DegreeError(f"degree must be from 1 to {MAX_DEGREE} (the web app's limit), got {value}")
    return int(value)


def _method(value, name: str, methods: tuple[str, ...], error, *, explicit: bool, what: str):
    if isinstance(value, str) and not isinstance(value, _JsonInt | _JsonFloat):
        if value not in methods:
            raise error(f"{name} must be one of {', '.join(methods)}" + (" or a list of exact numbers" if explicit else "")
                        + f", got {value!r}")
        return value
    if explicit and isinstance(value, list):
        if not 1 <= len(value) <= MAX_POINTS + MAX_DEGREE + 1:
            raise error(f"{name} must list between 1 and {MAX_POINTS + MAX_DEGREE + 1} numbers, got {len(value)}")
        try:
            return [number_text(v, f"{what}_{i}") for i, v in enumerate(value)]
        except InputError as problem:
            raise error(f"{name}: {problem}") from None
    raise error(f"{name} must be one of {', '.join(methods)}" + (" or a list of exact numbers" if explicit else "")
                + f", got {_kind(value)}")


def curve_input(body: dict, extra: tuple[str, ...] = ()) -> dict:
    """The arguments of :func:`symnurbs.interpolate` from a body of ``/api/curve``:
    ``{"points", "degree", "parametrization", "knots", "weights"}`` (defaults 3,
    uniform, uniform, centroid)."""
    _only(body, CURVE_FIELDS + extra)
    if "points" not in body:
        raise InputError("the request body has no field 'points'")
    return {
        "points": _points(body["points"]),
        "degree": _degree(body.get("degree", _JsonInt("3"))),
        "parametrization": _method(body.get("parametrization", "uniform"), "parametrization", PARAMETRIZATIONS,
                                   MethodError, explicit=False, what="h"),
        "knots": _method(body.get("knots", "uniform"), "knots", KNOT_METHODS, KnotVectorError, explicit=True, what="u"),
        "weights": _method(body.get("weights", "centroid"), "weights", WEIGHTINGS, WeightError, explicit=True,
                           what="w"),
    }


def explain_input(body: dict) -> dict:
    """``/api/explain``: the curve's fields and ``id``, a quantity id of ``symnurbs check --list``."""
    args = curve_input(body, ("id",))
    qid = body.get("id")
    if not isinstance(qid, str) or isinstance(qid, _JsonInt | _JsonFloat) or not qid.strip():
        raise QuantityError(f"id must be a quantity id such as 'w[4]' or 'P[2].x', got {_kind(qid)}")
    if len(qid) > 200:
        raise QuantityError(f"id has {len(qid)} characters; quantity ids are short, such as 'N[4,2]@[1/3,1/2]'")
    args["id"] = qid
    return args


def compare_input(body: dict) -> dict:
    """``/api/compare``: ``points``, ``degree`` and ``weights`` (centroid or unit),
    as ``symnurbs compare`` takes them."""
    _only(body, ("points", "degree", "weights", "parametrization", "knots"))
    args = curve_input(body)
    if not isinstance(args["weights"], str):
        raise WeightError("compare takes the weights centroid or unit, not a list")
    return {"points": args["points"], "degree": args["degree"], "weights": args["weights"]}


def field_of(kind: str) -> str:
    """The control of the page that an error of class ``kind`` belongs to."""
    return {"DegreeError": "degree", "MethodError": "parametrization", "ParameterError": "parametrization",
            "KnotVectorError": "knots", "SingularSystemError": "knots", "WeightError": "weights",
            "QuantityError": "id"}.get(kind, "points")
