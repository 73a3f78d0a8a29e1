"""The one notation of every plain-text writer of symnurbs (``symnurbs thesis``,
``interpolate``, ``check``, ``explain``, Markdown, the ``exact`` strings of JSON).

The rules, after the thesis:

* powers with ``^`` (``2^(1/4)``, ``u^3``), never Python's ``**``: the notation
  ``symnurbs check`` reads, and ``sympy.sympify`` parses it too;
* subscripts as the thesis writes them: one character bare (``P_1``, ``h_r``),
  anything longer in braces (``N_{10,0}``, ``P_{12}``, ``Q_{j-1}``);
* a decimal that is not the exact value is marked ``≈`` (once: never ``= ≈``);
* the exact value beside its decimal wherever one exists and is short
  (:data:`SHORT` characters): ``sqrt(2)*13345^(1/4)/6 ≈ 2.53334``; a rational
  alone (``7/2``);
* quotients of radicals simplified (:func:`ratio`): the common denominator of the
  coefficients multiplied out, ``15*sqrt(5)/(sqrt(257) + 4*sqrt(17) + …)``;
* sums written out up to three terms (``l_1``, ``l_1 + l_2``,
  ``l_1 + l_2 + l_3``), longer ones ``l_1 + … + l_6``;
* a quotient by 1 is not written (``x(u) = N(u)``, not ``N(u) / (1)``);
* tables at a fixed number of decimal places, as the thesis prints Table 1
  (:func:`symnurbs.io.text.fixed`), and matrices with their row and column labels
  (:func:`matrix`).

The module is in the kernel so that checking (layer 3) and io (layer 4) share it.
LaTeX has its own writer (:mod:`symnurbs.io.latex`); :func:`latex_value` gives the
``\\approx`` of this notation there.
"""

from __future__ import annotations

import re
from fractions import Fraction
from functools import reduce
from typing import Sequence


__all__ = ["APPROX", "SHORT", "power_text", "plain", "sub", "subscripts", "approx", "value_text", "equation",
           "is_rational_text", "sum_text", "ratio", "simplified", "quotient", "matrix", "latex_value", "tidy"]

#: The mark of a decimal that is not the exact value (the thesis writes ≐).
APPROX = "≈"
#: Longest exact form written beside its decimal in text; longer ones give the decimal only.
SHORT = 400

_RATIONAL = re.compile(r"^-?\d+(?:/\d+)?$")
_DECIMAL = re.compile(r"^-?\d+(?:\.\d+)?(?:e[-+]?\d+)?$")


def power_text(text: str) -> str:
    """Python's ``**`` as ``^`` (SymPy's printers write ``**``; ``^`` is the notation).

    >>> power_text("sqrt(2)*13345**(1/4)/6")
    'sqrt(2)*13345^(1/4)/6'
    """
    return text.replace("**", "^")


def plain(expr) -> str:
    """A SymPy value (or anything SymPy prints) in the notation: ``sstr`` with ``^``."""
    import sympy

    return power_text(sympy.sstr(expr))


def sub(symbol: str, *indices) -> str:
    """``symbol`` with the thesis's subscript: ``sub("P", 1)`` is ``P_1``,
    ``sub("N", 10, 0)`` is ``N_{10,0}``, ``sub("Q", "j-1")`` is ``Q_{j-1}``.

    >>> sub("P", 1), sub("N", 10, 0), sub("P", 12), sub("h", "r")
    ('P_1', 'N_{10,0}', 'P_{12}', 'h_r')
    """
    index = ",".join(str(i) for i in indices)
    return f"{symbol}_{index}" if len(index) == 1 else f"{symbol}_{{{index}}}"


# Subscripts without braces that the thesis braces: N_10,0 N_c,3 R_r,c N_0..3,3; P_10; h_(i-p).
_BARE_PAIR = re.compile(r"(?<![A-Za-z0-9_{])([A-Za-z])_([0-9a-z]+(?:\.\.[0-9a-z]+)?(?:,[0-9a-z]+)+)(?![0-9a-z{])")
_BARE_LONG = re.compile(r"(?<![A-Za-z0-9_{])([A-Za-z])_(\d{2,})(?![0-9])")
_PAREN = re.compile(r"(?<![A-Za-z0-9_{])([A-Za-z])_\(([^()]+)\)")


def subscripts(text: str) -> str:
    """Text with every subscript in the thesis's form (see :func:`sub`).

    >>> subscripts("N_10,0(u), N_c,3(h_r), P_12, h_(i-p), Q_1")
    'N_{10,0}(u), N_{c,3}(h_r), P_{12}, h_{i-p}, Q_1'
    """
    text = _PAREN.sub(r"\1_{\2}", text)
    text = _BARE_PAIR.sub(r"\1_{\2}", text)
    return _BARE_LONG.sub(r"\1_{\2}", text)


def tidy(text: str) -> str:
    """Generated text in the notation: ``^`` for powers, the thesis's subscripts,
    one ≈ where ``= ≈`` was written.  For text a program wrote, never for a claim
    a user typed.

    >>> tidy("b_4 = ≈ -1.678, w_1 = 6505**(1/4), N_10,0")
    'b_4 ≈ -1.678, w_1 = 6505^(1/4), N_{10,0}'
    """
    text = power_text(text).replace(f"= {APPROX} ", f"{APPROX} ")
    return subscripts(text)


def approx(decimal: str) -> str:
    """``≈ 1.49981``."""
    return f"{APPROX} {decimal}"


def is_rational_text(text: str | None) -> bool:
    """Whether ``text`` is an integer or a fraction (``7``, ``-1/6``)."""
    return text is not None and bool(_RATIONAL.match(text))


def _decimal_is(decimal: str, exact: str) -> bool:
    """Whether the decimal text is the rational ``exact`` itself."""
    if not _DECIMAL.match(decimal) or not is_rational_text(exact):
        return False
    return Fraction(decimal) == Fraction(exact)


def value_text(exact: str | None, decimal: str | None, *, limit: int = SHORT) -> str:
    """A value as the notation shows it: a rational alone; a short exact form
    with its decimal beside it (``sqrt(2) ≈ 1.41421``); else ``≈ decimal``.

    >>> value_text("7/2", "3.5"), value_text("2**(1/2)", "1.41421"), value_text(None, "1.41421")
    ('7/2', '2^(1/2) ≈ 1.41421', '≈ 1.41421')
    """
    if exact is not None:
        exact = power_text(exact)
        if is_rational_text(exact) or decimal is None:
            return exact
        if len(exact) <= limit:
            return exact if _decimal_is(decimal, exact) else f"{exact} {APPROX} {decimal}"
    if decimal is None:
        return "?"
    return approx(decimal)


def equation(left: str, exact: str | None, decimal: str | None, *, limit: int = SHORT) -> str:
    """``left = exact ≈ decimal``, ``left = 7/2`` or ``left ≈ decimal``.

    >>> equation("b_4", None, "-1.678"), equation("u_4", "1/6", "0.166667")
    ('b_4 ≈ -1.678', 'u_4 = 1/6')
    """
    shown = value_text(exact, decimal, limit=limit)
    return f"{left} {shown}" if shown.startswith(APPROX) else f"{left} = {shown}"


def sum_text(symbol: str, first: int, last: int) -> str:
    """``symbol_first + … + symbol_last``, written out up to three terms; the
    index advances (``l_1 + l_2``, never ``l_1 + … + l_1``).

    >>> sum_text("l", 1, 1), sum_text("l", 1, 3), sum_text("d", 1, 7), sum_text("h", 2, 1)
    ('l_1', 'l_1 + l_2 + l_3', 'd_1 + … + d_7', '0')
    """
    if last < first:
        return "0"
    if last - first < 3:
        return " + ".join(sub(symbol, i) for i in range(first, last + 1))
    return f"{sub(symbol, first)} + … + {sub(symbol, last)}"


def quotient(numerator: str, denominator: str) -> str:
    """``(N) / (D)``, or ``N`` alone when the denominator is 1.

    >>> quotient("3u + 1", "1"), quotient("3u + 1", "2u + 1")
    ('3u + 1', '(3u + 1) / (2u + 1)')
    """
    if denominator.strip() == "1":
        return numerator
    return f"({numerator}) / ({denominator})"


def matrix(cells: Sequence[Sequence[str]], rows: Sequence[str], columns: Sequence[str], *, corner: str = "",
           indent: int = 4) -> str:
    """A matrix of texts with its row labels on the left and its column labels
    above, every column right-aligned.

    >>> print(matrix([["1", "0"], ["1/2", "1/2"]], ["h_0", "h_1"], ["N_0", "N_1"]))
             N_0  N_1
        h_0    1    0
        h_1  1/2  1/2
    """
    label = max([len(corner)] + [len(r) for r in rows])
    width = max([len(c) for row in cells for c in row] + [len(c) for c in columns])
    head = " " * indent + corner.rjust(label) + "  " + "  ".join(c.rjust(width) for c in columns)
    body = [" " * indent + r.rjust(label) + "  " + "  ".join(c.rjust(width) for c in row) for r, row in zip(rows, cells)]
    return "\n".join([head.rstrip() if not corner else head, *body])


def ratio(a, b) -> sympy.Expr:
    """a / b for Q-combinations of radicals, simplified as a reader would: both
    multiplied by the common denominator of their coefficients and divided by the
    coefficients' gcd, so that ``sqrt(157)/(4*(5*sqrt(2)/4 + …))`` reads
    ``sqrt(157)/(5*sqrt(2) + …)``."""
    import sympy

    a, b = sympy.expand(a), sympy.expand(b)
    coefficients = [t.as_coeff_Mul()[0] for t in sympy.Add.make_args(a) + sympy.Add.make_args(b)]
    if not all(c.is_Rational and c != 0 for c in coefficients):
        return a / b
    scale = reduce(sympy.ilcm, [int(c.q) for c in coefficients], 1)
    common = reduce(sympy.igcd, [int(c.p) * scale // int(c.q) for c in coefficients], 0)
    return sympy.expand(a * scale / common) / sympy.expand(b * scale / common)


def simplified(x) -> sympy.Expr:
    """``x`` as :func:`ratio` writes a quotient (rationals as they are)."""
    import sympy

    x = sympy.sympify(x)
    if x.is_Rational:
        return x
    return ratio(*sympy.fraction(sympy.together(x)))


def latex_value(exact_latex: str | None, decimal: str | None) -> str:
    """The LaTeX of the same rule: ``exact \\approx decimal``, or ``\\approx decimal``."""
    if exact_latex is None:
        return rf"\approx {decimal}"
    if decimal is None:
        return exact_latex
    return rf"{exact_latex} \approx {decimal}"
