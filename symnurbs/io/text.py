"""Plain-text rendering of numbers, vectors, polynomials and matrices, in the
thesis's notation (points as [x; y], intervals ⟨a, b)), for terminals.

Numbers are written in the plain-math notation that ``symnurbs check`` reads
(:mod:`symnurbs.checking.formula`): ``7/2``, ``-1/6``, ``sqrt(2)``, ``2^(1/4)``,
``3/5*(1234/7)^(1/4) - 2*5^(1/4)``; decimals where only a certified decimal
exists or where decimals are asked for."""

from __future__ import annotations

from typing import Sequence

import sympy

from ..kernel import notation
from ..kernel.real import DeferredReal, Real, UndecidedZero, as_real, fraction_text, undecided_text

__all__ = ["show", "exact", "vector", "point", "polynomial", "matrix", "fixed", "fixed_point", "labelled_matrix",
           "quotient", "shown_exact", "value"]


def exact(value) -> str | None:
    """The exact value in the plain-math notation of ``symnurbs check`` (``^`` for
    powers, ``sqrt``), or None where only a certified decimal exists.  Built from
    :meth:`Real.exact_text` (sympify-able text, made without SymPy's printer for
    fourth-root sums), whose only Python-specific token is ``**``."""
    real = as_real(value, decide_zero=False)
    text = real.exact_text()
    return None if text is None else text.replace("**", "^")


def show(value, digits: int) -> str:
    """Exact where the value is rational, else its certified decimal.

    A deferred value whose exact form is not built yet is written as its
    certified decimal (or ``0`` when proven zero): asking whether it is rational
    would build the exact form of the whole curve (Θ(n²) terms), which a
    readable account of a long curve must not cost.  ``--exact`` and
    :func:`exact` write the exact forms."""
    real = value if isinstance(value, Real) else Real.from_expr(value)
    try:
        if isinstance(real, DeferredReal) and not real.is_built:
            return real.decimal(digits)
        if real.is_rational:
            return fraction_text(real.fraction)  # never str(): exact rationals of long curves pass 4300 digits
        return real.decimal(digits)
    except UndecidedZero as error:  # flagged, with the digits its bound proves
        return undecided_text(error, digits)


def shown_exact(value) -> bool:
    """Whether :func:`show` writes ``value`` exactly (a rational, or a proven zero),
    not as a decimal (which the writer then marks ≈)."""
    real = value if isinstance(value, Real) else Real.from_expr(value)
    if isinstance(real, DeferredReal) and not real.is_built:
        return bool(real.is_zero())
    return real.is_rational


def value(value, digits: int) -> str:
    """A value in the notation: a rational alone, else its exact form where short
    (:data:`~symnurbs.kernel.notation.SHORT`) with the certified decimal beside it,
    else ``≈`` the decimal.  For values whose exact form is cheap (weights, knots);
    :func:`show` never builds one."""
    real = value if isinstance(value, Real) else Real.from_expr(value)
    if real.is_rational:
        return fraction_text(real.fraction)  # never str(): exact rationals of long curves pass 4300 digits
    return notation.value_text(exact(real), real.decimal(digits))


def vector(values: Sequence, digits: int) -> str:
    return "(" + "; ".join(show(v, digits) for v in values) + ")"


def point(values: Sequence, digits: int) -> str:
    return "[" + "; ".join(show(v, digits) for v in values) + "]"


def polynomial(coefficients: Sequence, digits: int, variable: str = "u") -> str:
    """Descending powers, as the thesis prints them: 36u^3 - 12u + 2/3."""
    terms = []
    for k in range(len(coefficients) - 1, -1, -1):
        c = coefficients[k]
        real = c if isinstance(c, Real) else Real.from_expr(sympy.sympify(c))
        text = show(real, digits)  # "0" only for a proven zero; no separate zero test (it cost the
        if text == "0":            # exact decisions of is_zero() on every coefficient: 17x at 400 points)
            continue
        negative = text.startswith("-")
        body = text[1:] if negative else text
        if k > 0 and body == "1":
            body = ""
        if k > 0 and "/" in body:
            body = f"({body})"
        power = "" if k == 0 else (variable if k == 1 else f"{variable}^{k}")
        terms.append(("-" if negative else "+", body + power or "1"))
    if not terms:
        return "0"
    first_sign, first = terms[0]
    out = ("-" if first_sign == "-" else "") + first
    for sign, body in terms[1:]:
        out += f" {sign} {body}"
    return out


def interval(a, b, *, closed: bool) -> str:
    return f"⟨{show(a, 6)}, {show(b, 6)}{'⟩' if closed else ')'}"


def matrix(rows: Sequence[Sequence], digits: int) -> str:
    cells = [[show(v, digits) for v in row] for row in rows]
    width = max(len(c) for row in cells for c in row)
    return "\n".join("  ".join(c.rjust(width) for c in row) for row in cells)


def _real(value) -> Real:
    return value if isinstance(value, Real) else Real.from_expr(sympy.sympify(value))


def fixed(value, places: int) -> str:
    """A table entry at a fixed number of decimal places (as the thesis prints
    Table 1 and the matrices (3.5)): an integer or proven zero as it is (exact),
    anything else correctly rounded to ``places`` places, every digit certified."""
    real = _real(value)
    if real.fraction is not None and real.fraction.denominator == 1:
        return str(real.fraction.numerator)
    if real.is_zero():
        return "0"
    return real.decimal_places(places)


def fixed_point(values: Sequence, places: int) -> str:
    return "[" + "; ".join(fixed(v, places) for v in values) + "]"


def labelled_matrix(rows: Sequence[Sequence], places: int, row_labels: Sequence[str],
                    column_labels: Sequence[str], corner: str = "", indent: int = 4) -> str:
    """A matrix at ``places`` fixed decimal places with its row and column labels."""
    cells = [[fixed(v, places) for v in row] for row in rows]
    return notation.matrix(cells, row_labels, column_labels, corner=corner, indent=indent)


def quotient(numerator: Sequence, denominator: Sequence, digits: int) -> str:
    """N(u) / D(u) as polynomials, or N(u) alone when D is 1 (unit weights).

    The denominator is shared by every coordinate of a span: its text is kept
    for the next call with the same sequence (the same object; values are
    immutable), so a span's D(u) is written once, not once per axis."""
    global _last_denominator
    last = _last_denominator
    if last is not None and last[0] is denominator and last[1] == digits:
        below = last[2]
    else:
        below = polynomial(denominator, digits)
        _last_denominator = (denominator, digits, below)
    return notation.quotient(polynomial(numerator, digits), below)


#: (the denominator sequence, digits, its text) of the last :func:`quotient`
_last_denominator: tuple | None = None
