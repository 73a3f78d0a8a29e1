"""Plain-text rendering of numbers, vectors, polynomials and matrices, in the
thesis's notation (points as [x; y], intervals ⟨a, b)), for terminals.

Numbers are written in the plain-math notation that ``symnurbs check`` reads
(:mod:`symnurbs.checking.formula`): ``7/2``, ``-1/6``, ``sqrt(2)``, ``2^(1/4)``,
``3/5*(1234/7)^(1/4) - 2*5^(1/4)``; decimals where only a certified decimal
exists or where decimals are asked for."""

from __future__ import annotations

from typing import Sequence

import sympy

from ..kernel.real import DeferredReal, Real, as_real, fraction_text

__all__ = ["show", "exact", "vector", "point", "polynomial", "matrix"]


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
    if isinstance(real, DeferredReal) and not real.is_built:
        return real.decimal(digits)
    if real.is_rational:
        return fraction_text(real.fraction)  # never str(): exact rationals of long curves pass 4300 digits
    return real.decimal(digits)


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
