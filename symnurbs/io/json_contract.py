"""The JSON contract of ``symnurbs interpolate … --format json`` (DESIGN.md).

    num = {"exact": "<the exact value in the notation of symnurbs check (^ for powers),
                      a string sympy.sympify parses>" | null,
           "decimal": "<correctly rounded to `digits` significant digits>"}

``exact`` is null only where the value was computed as a certified decimal, or,
with ``--irrational decimal``, where it is not known rational without its exact
form.  ``"warnings"`` lists what the construction should not hide (control points
far beyond the data: an ill-conditioned system), as ``symnurbs.io.advice`` finds it.
A value proven zero is ``{"exact": "0", "decimal": "0"}`` on every path (the
certified path decides a value its enclosures cannot separate from zero
exactly).  A value whose zero decision is out of reach is flagged, never
written as a proven 0: ``{"exact": null, "decimal": "0.000000000000",
"zero_not_proven": true, "abs_bound": "1e-200"}`` (|x| < abs_bound proven).
"""

from __future__ import annotations

import json
from json.encoder import encode_basestring_ascii as _string
from typing import Sequence

from ..construction.curve import Curve
from ..kernel.notation import power_text
from ..kernel.real import DeferredReal, Real, UndecidedZero, fraction_text, power_above, undecided_decimal
from .progress import Progress

__all__ = ["number", "curve_to_dict", "dumps"]


def number(value, digits: int, *, irrational: bool = True) -> dict:
    """One ``num`` object for a :class:`Real` or an exact SymPy number.

    ``irrational=False`` writes exact strings only of values known rational
    without building an exact form (a deferred value's form has Θ(n) terms of
    Θ(n) digits); the others get ``"exact": null`` and their certified decimal.

    Raises :class:`~symnurbs.errors.CertificationError` for a value whose digits
    cannot be certified (the CLI reports it and exits with status 2).
    """
    real = value if isinstance(value, Real) else Real.from_expr(value)
    try:
        decimal = real.decimal(digits)
    except UndecidedZero as error:  # flagged: the proven fixed-point zeros and the bound
        return {"exact": None, "decimal": undecided_decimal(error.bound, digits), "zero_not_proven": True,
                "abs_bound": f"1e{power_above(error.bound)}"}
    if irrational:
        exact = real.exact_text()
    elif isinstance(real, DeferredReal) and not real.is_built:
        exact = None
    else:
        exact = fraction_text(real.fraction) if real.is_rational else None
    exact = None if exact is None else power_text(exact)  # the one notation (kernel.notation): ^
    if exact is None and decimal == "0":
        exact = "0"  # a certified "0" comes only from a proven zero (a point interval)
    return {"exact": exact, "decimal": decimal}


def curve_to_dict(curve: Curve, digits: int = 15, *, irrational: bool = True, warnings: Sequence[str] = (),
                  progress: Progress | None = None) -> dict:
    """The whole construction as the documented JSON object.  ``irrational`` as
    for :func:`number`; ``warnings`` go to ``"warnings"``; ``progress`` counts
    every value written."""
    def num(v):
        if progress is not None:
            progress.tick()
        return number(v, digits, irrational=irrational)

    if progress is not None:
        order = curve.degree + 1
        spans = len(curve.span_values)
        n, dim = len(curve.points), curve.dimension
        progress.phase("certifying and writing values",
                       n * dim + n + len(curve.knot_values) + n + n * dim + spans * (2 + (dim + 1) * order))
    return {
        "degree": curve.degree,
        "dimension": curve.dimension,
        "parametrization": curve.parametrization,
        "knot_vector": curve.knot_vector,
        "weighting": curve.weighting,
        "warnings": list(warnings),
        "points": [[num(c) for c in q] for q in curve.points],
        "parameters": [num(h) for h in curve.parameter_values],
        "knots": [num(u) for u in curve.knot_values],
        "weights": [num(w) for w in curve.weight_values],
        "control_points": [[num(c) for c in p] for p in curve.control_points],
        "coordinates": [
            {
                "span": [num(a), num(b)],
                "numerators": [[num(c) for c in numerator] for numerator in piece.numerators],
                "denominator": [num(c) for c in piece.denominator],
            }
            for piece, (a, b) in zip(curve.coordinates(), curve.span_values)
        ],
    }


def dumps(document) -> str:
    """``json.dumps(document, indent=1)``, character for character, in 60 % of
    its time on long curves: with an indent, the standard library encodes in
    Python, one generator step per token (1 s for the 15.7 MB of 10,000 points;
    0.29 → 0.18 s at 2,000); here each ``num`` object, a dict of strings, is one string, and
    everything else the same recursion without generators.  Anything but
    dicts with string keys, lists, tuples, strings, ints, bools and None is
    left to ``json`` itself (re-indented to its depth)."""
    out: list[str] = []
    _encode(document, 0, out)
    return "".join(out)


def _encode(o, level: int, out: list) -> None:
    if isinstance(o, str):
        out.append(_string(o))
    elif o is None:
        out.append("null")
    elif o is True or o is False:
        out.append("true" if o else "false")
    elif type(o) is int:
        out.append(int.__repr__(o))
    elif type(o) is dict and all(type(k) is str for k in o):
        if not o:
            out.append("{}")
            return
        inner = "\n" + " " * (level + 1)
        if all(type(v) is str or v is None for v in o.values()):  # a num object: one string
            items = (f"{_string(k)}: {'null' if v is None else _string(v)}" for k, v in o.items())
            out.append("{" + inner + ("," + inner).join(items) + "\n" + " " * level + "}")
            return
        out.append("{")
        separator = inner
        for k, v in o.items():
            out.append(separator)
            out.append(_string(k))
            out.append(": ")
            _encode(v, level + 1, out)
            separator = "," + inner
        out.append("\n" + " " * level + "}")
    elif type(o) is list or type(o) is tuple:
        if not o:
            out.append("[]")
            return
        inner = "\n" + " " * (level + 1)
        out.append("[")
        separator = inner
        for v in o:
            out.append(separator)
            _encode(v, level + 1, out)
            separator = "," + inner
        out.append("\n" + " " * level + "]")
    else:  # floats and anything else: json's own text (strings hold no raw newline: re-indenting is safe)
        out.append(json.dumps(o, indent=1).replace("\n", "\n" + " " * level))
