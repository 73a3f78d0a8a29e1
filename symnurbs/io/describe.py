"""The plain-text accounts of one construction that ``symnurbs interpolate`` prints:
:func:`describe` (readable, ``interpolate``'s default text) and :func:`exact_values`
(``interpolate --exact``: every value on a line ``ID = VALUE`` in the notation
``symnurbs check`` reads), and the lines of vectors, weights and coordinate
functions that ``symnurbs thesis`` shares with them.  Every number is written by
:mod:`symnurbs.io.text`.
"""

from __future__ import annotations

from ..construction.curve import Curve
from ..kernel.notation import sub
from . import text
from .progress import Progress, ticking

__all__ = ["describe", "exact_values", "coordinate_lines", "weight_lines", "vector_relation"]

_AXES = "xyzw"


def describe(curve: Curve, digits: int, progress: Progress | None = None) -> str:
    """A readable account of one construction (``progress`` counts its values)."""
    if progress is not None:
        progress.phase("certifying and writing values", _value_count(curve))
    d = digits
    out = [
        f"{curve!r}",
        "",
        "data points Q_i:",
        *[f"  {sub('Q', i)} = {text.point(q, d)}" for i, q in enumerate(ticking(curve.points, progress))],
        f"parameter vector H ({curve.parametrization}) {vector_relation(curve.parameter_values, d)}",
        f"knot vector U ({curve.knot_vector}) {vector_relation(curve.knot_values, d)}",
        *weight_lines(curve, d),
        "control points P_i:",
        *[f"  {sub('P', i)} {vector_relation(p, d, text.point)}"
          for i, p in enumerate(ticking(curve.control_points, progress))],
        "coordinate functions on each span:",
        *coordinate_lines(curve, d, progress),
        "",
    ]
    return "\n".join(out)


def exact_values(curve: Curve, digits: int, progress: Progress | None = None) -> str:
    """Every value of one construction on a line ``ID = VALUE``: the ids of
    ``symnurbs check``, the exact value in its plain-math notation, so that
    ``symnurbs check --data FILE [the same options] ID VALUE`` says ``exact``.  A
    value that exists only as a certified decimal is ``ID ≈ DECIMAL``."""
    axes = "xyz" if curve.dimension <= 3 else [f"c{k}" for k in range(curve.dimension)]
    out = [
        f"# {curve!r}",
        "# ID = VALUE: exact, in the notation of `symnurbs check ID VALUE` (with --data FILE and the same options)",
    ]
    if not curve.is_exact:
        out.append(
            f"# H or U is irrational: control points and coordinate coefficients exist only as certified decimals, "
            f"written ID ≈ DECIMAL ({digits} significant digits, every one proven); the library's "
            "curve.exact_control_points() builds exact control points"
        )

    if progress is not None:
        n, dim, order = len(curve.points), curve.dimension, curve.degree + 1
        progress.phase("writing exact values", n * dim + n + len(curve.knot_values) + dim + n + n * dim
                       + len(curve.span_values) * (dim + 1) * order)

    def line(name: str, value) -> str:
        if progress is not None:
            progress.tick()
        exact = text.exact(value)
        return f"{name} = {exact}" if exact is not None else f"{name} ≈ {text.show(value, digits)}"

    out += [line(f"Q[{i}].{axes[d]}", c) for i, q in enumerate(curve.points) for d, c in enumerate(q)]
    out += [line(f"H[{i}]", h) for i, h in enumerate(curve.parameter_values)]
    out += [line(f"U[{i}]", u) for i, u in enumerate(curve.knot_values)]
    out += [line(f"T.{axes[d]}", c) for d, c in enumerate(curve.centroid)]
    out += [line(f"w[{i}]", w) for i, w in enumerate(curve.weight_values)]
    out += [line(f"P[{i}].{axes[d]}", c) for i, p in enumerate(curve.control_points) for d, c in enumerate(p)]
    for s, (piece, (a, b)) in enumerate(zip(curve.coordinates(), curve.span_values)):
        where = f"@[{text.exact(a)},{text.exact(b)}]" if a.is_rational and b.is_rational else f"@{s}"
        for d, numerator in enumerate(piece.numerators):
            out += [line(f"{axes[d]}(u){where}.u^{k}", c) for k, c in enumerate(numerator)]
        out += [line(f"x(u){where}.den.u^{k}", c) for k, c in enumerate(piece.denominator)]
    out.append("")
    return "\n".join(out)


def _value_count(curve: Curve) -> int:
    """Points, control points and spans: the units a long account is counted in."""
    return 2 * len(curve.points) + len(curve.span_values)


def coordinate_lines(curve: Curve, digits: int, progress: Progress | None = None) -> list[str]:
    """``x(u) = N(u) / D(u),  u ∈ ⟨a, b)``: one line per nonempty span and coordinate
    (``≈`` where a coefficient is written as a decimal)."""
    lines = []
    spans = curve.coordinates()
    for s, (piece, (a, b)) in enumerate(ticking(zip(spans, curve.span_values), progress)):
        where = text.interval(a, b, closed=s == len(spans) - 1)
        for axis, num in zip(_AXES if curve.dimension <= 4 else [f"x{k}" for k in range(curve.dimension)], piece.numerators):
            relation = "=" if all(text.shown_exact(c) for c in (*num, *piece.denominator)) else "≈"
            lines.append(f"  {axis}(u) {relation} {text.quotient(num, piece.denominator, digits)},  u ∈ {where}")
    return lines


def weight_lines(curve: Curve, digits: int) -> list[str]:
    """The weights: one vector when rational, else one a line, exact with the decimal beside it."""
    weights = curve.weight_values
    if all(text.shown_exact(w) for w in weights):
        return [f"weights w ({curve.weighting}) = {text.vector(weights, digits)}"]
    return [f"weights w_i ({curve.weighting}):",
            *[f"  {sub('w', i)} = {text.value(w, digits)}" for i, w in enumerate(weights)]]


def vector_relation(values, digits: int, write=text.vector) -> str:
    """``= (exact; …)``, or ``≈ (…)`` when an entry is written as a decimal."""
    return f"{'=' if all(text.shown_exact(v) for v in values) else '≈'} {write(values, digits)}"
