r"""LaTeX of the whole construction, in the notation of the thesis's chapter 3.

Every function returns a LaTeX string ready to paste into a math environment
(:func:`control_point_table` a ``tabular``, :func:`document` a whole document):

* :func:`parameter_vector`, :func:`knot_vector`, :func:`weights` -- vectors as
  ``H = \left(0; \frac{1}{8}; \dots\right)`` (eq. (15)–(18));
* :func:`basis_function`, :func:`rational_basis_function` -- N_{i,k} and R_{i,p}
  as ``cases`` (sections 3.3 and 3.4);
* :func:`matrix`, :func:`collocation_matrix`, :func:`collocation_system` --
  ``pmatrix`` (section 3.5); :func:`control_point_table` -- Table 1 as ``tabular``;
* :func:`coordinate_function`, :func:`coordinate_functions` -- x(u), y(u) as
  ``cases`` (eq. (20)–(21));
* :func:`document`, :func:`thesis_document` -- a standalone document whose
  sections mirror chapter 3 (it compiles with pdflatex, needing only amsmath).

The core objects (``Curve``, ``SpanFunction``, ``BasisFunction``,
``RationalBasisFunction``, ``Real``) delegate their ``_latex`` printer hook and
Jupyter's ``_repr_latex_`` to :func:`to_latex`, so ``sympy.latex(obj)`` works.

Numbers.  With ``digits=None`` (the default) every number that has an exact value
is typeset exactly: rationals as ``\frac``, the fourth-root weights and their
Q-linear combinations as ``\sqrt[4]{\cdot}`` radicals.  Numbers known only as
certified decimals (downstream of chord-length or centripetal parameters, or of
centroid knots) are typeset with :data:`FALLBACK_DIGITS` decimal places.  With
``digits=k`` rationals stay exact (the thesis too writes ``\frac{2}{3}`` among its
decimals) and every irrational number is a decimal with ``k`` **decimal places**
(not significant digits: the thesis rounds to 2 places, ``2,53`` and ``69,12``),
correctly rounded (to nearest, ties to even) and certified: the value's interval
enclosure is narrowed until both of its ends round to the same decimal.  Trailing
zeros are kept, since each shown digit is proven.  A formula containing a
rounded number is written with ``\doteq`` instead of ``=``, as the thesis does.
``decimal_comma=True`` typesets ``2{,}53`` (Czech and European style) and then
separates interval ends by ``;``, as the thesis's eq. (20) does.

Forms.  ``form="factored"`` writes the thesis's form: a rational polynomial that is
a constant times a power of one linear factor as ``\frac{1}{6}(6u - 1)^3``, other
polynomials expanded in descending powers (``-108u^3 + 72u^2 - 12u + \frac{2}{3}``),
a linear one with a negative slope as ``2 - 6u``, and R_{i,p} as w_i·N_{i,p} over
the common denominator Σ_j w_j N_{j,p} (section 3.4).  ``form="expanded"`` expands
everything.

Intervals.  ``intervals="half-open"`` (default) writes the knot spans ⟨a, b) with the
last one closed ⟨a, b⟩ -- the convention the computation uses; ``"thesis"``
writes every span ⟨a, b⟩ as the thesis prints it; ``"iso"`` writes [a, b) and
[a, b].

>>> from symnurbs import basis_functions
>>> N = basis_functions([0, 0, 0, 0, 1, 1, 1, 1], 3)
>>> print(basis_function(N[0]))
N_{0,3}(u) = -(u - 1)^3, \quad u \in \langle 0, 1 \rangle
>>> number(sympy.sqrt(2), digits=3, decimal_comma=True)
'1{,}414'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Literal, Mapping, Sequence

import sympy

from ._interval import Interval, PrecisionTooLow
from .basis import U, BasisFunction, basis_functions
from .curve import Curve, SpanFunction
from .errors import CertificationError, LatexError
from .numbers import MAX_PRECISION, Real, enclose_expr, precisions
from .rational import RationalBasisFunction

__all__ = [
    "FALLBACK_DIGITS",
    "INTERVALS",
    "FORMS",
    "number",
    "point",
    "vector",
    "interval",
    "polynomial",
    "parameter_vector",
    "knot_vector",
    "weights",
    "basis_function",
    "rational_basis_function",
    "matrix",
    "collocation_matrix",
    "collocation_system",
    "control_point_table",
    "coordinate_function",
    "coordinate_functions",
    "span_function",
    "to_latex",
    "display",
    "document",
    "thesis_document",
]

#: Decimal places of numbers that have no exact value when ``digits=None``
#: (the thesis's precision).
FALLBACK_DIGITS = 2
INTERVALS = ("half-open", "thesis", "iso")
FORMS = ("factored", "expanded")
Intervals = Literal["half-open", "thesis", "iso"]
Form = Literal["factored", "expanded"]

_AXES = ("x", "y", "z")


# -- numbers ------------------------------------------------------------------


@dataclass(frozen=True)
class _Num:
    """A typeset number: its sign apart from its magnitude ``body``, and how the
    magnitude multiplies a following factor (juxtaposed, or with ``\\cdot`` after a
    radical so that no reader -- SymPy's LaTeX parser included -- takes the factor
    for a function argument)."""

    negative: bool
    body: str
    times: str = ""
    grouped: bool = False  # body is a sum
    one: bool = False  # magnitude exactly 1
    zero: bool = False  # exactly zero, or rounded to zero

    def text(self) -> str:
        if self.negative:
            return "-" + (rf"\left({self.body}\right)" if self.grouped else self.body)
        return self.body

    def times_factor(self, factor: str) -> str:
        """The magnitude times ``factor``."""
        if self.one:
            return factor
        body = rf"\left({self.body}\right)" if self.grouped else self.body
        return body + self.times + factor


def _as_real(value) -> Real:
    if isinstance(value, Real):
        return value
    if isinstance(value, bool):
        raise TypeError(f"expected a number, got the boolean {value!r}")
    if isinstance(value, (int, Fraction)):
        return Real.rational(value)
    if isinstance(value, sympy.Basic):
        if value.is_Rational:
            return Real.rational(Fraction(int(value.p), int(value.q)))
        # Not Real.from_expr: its SymPy zero test of a long expression (a basis
        # coefficient on irrational knots) can take seconds; rounding needs none.
        return Real(exact=value, enclose=lambda prec: enclose_expr(value, prec))
    raise TypeError(f"expected a number (Real, int, Fraction or SymPy number), got {type(value).__name__}")


def _rational_num(q: Fraction) -> _Num:
    a = abs(q)
    body = str(a.numerator) if a.denominator == 1 else rf"\frac{{{a.numerator}}}{{{a.denominator}}}"
    return _Num(q < 0, body, one=a == 1, zero=q == 0)


def _root(index: int, radicand: int) -> str:
    return rf"\sqrt{{{radicand}}}" if index == 2 else rf"\sqrt[{index}]{{{radicand}}}"


def _reduce_root(radicand: int, index: int) -> tuple[int, int, int]:
    """(c, r, k) with radicand^(1/index) = c·r^(1/k), r free of k-th powers."""
    outside, factors = 1, sympy.factorint(radicand)
    while True:
        g = math.gcd(index, *factors.values()) if factors else index
        index //= g
        factors = {p: e // g for p, e in factors.items()}
        if index == 1:
            return outside * math.prod(p**e for p, e in factors.items()), 1, 1
        for p, e in list(factors.items()):
            outside *= p ** (e // index)
            factors[p] = e % index
        factors = {p: e for p, e in factors.items() if e}
        if not factors:
            return outside, 1, 1
        if math.gcd(index, *factors.values()) == 1:
            return outside, math.prod(p**e for p, e in factors.items()), index


def _radical_terms(expr: sympy.Expr) -> list[tuple[Fraction, int, int]] | None:
    """``expr`` as Σ c_j·r_j^(1/k_j) (rational c_j, integers r_j), or ``None``
    when it is not such a combination (a quotient of sums, say)."""
    terms: dict[tuple[int, int], Fraction] = {}
    for term in sympy.Add.make_args(expr):
        c, rest = term.as_coeff_Mul()
        if not c.is_Rational:
            return None
        powers = []
        for f in sympy.Mul.make_args(rest):
            if f == 1:
                continue
            if not (f.is_Pow and f.base.is_Integer and f.base > 0 and f.exp.is_Rational and f.exp > 0):
                return None
            powers.append((int(f.base), Fraction(int(f.exp.p), int(f.exp.q))))
        index = math.lcm(*(e.denominator for _, e in powers)) if powers else 1
        radicand = math.prod(b ** int(e * index) for b, e in powers)
        outside, r, k = _reduce_root(radicand, index)
        key = (k, r)
        terms[key] = terms.get(key, Fraction(0)) + Fraction(int(c.p), int(c.q)) * outside
    result = [(c, k, r) for (k, r), c in terms.items() if c]
    result.sort(key=lambda t: (t[1] == 1, t[1], t[2]))  # radicals first, the rational part last
    return result


def _radical_num(terms: list[tuple[Fraction, int, int]]) -> _Num:
    q = math.lcm(*(c.denominator for c, _, _ in terms))
    numerators = [(int(c * q), k, r) for c, k, r in terms]
    negative = numerators[0][0] < 0
    parts = []
    for a, k, r in numerators:
        a = -a if negative else a
        text = str(abs(a)) if r == 1 else (_root(k, r) if abs(a) == 1 else f"{abs(a)}{_root(k, r)}")
        parts.append(("-" if a < 0 else "+", text))
    body = parts[0][1] + "".join(f" {s} {t}" for s, t in parts[1:])
    if q > 1:
        return _Num(negative, rf"\frac{{{body}}}{{{q}}}")
    return _Num(negative, body, times=r" \cdot ", grouped=len(parts) > 1)


def _exact_num(expr: sympy.Expr) -> _Num:
    if expr.is_Rational:
        return _rational_num(Fraction(int(expr.p), int(expr.q)))
    terms = _radical_terms(expr)
    if terms is not None:
        if not terms:
            return _rational_num(Fraction(0))
        if len(terms) == 1 and terms[0][2] == 1:
            return _rational_num(terms[0][0])
        return _radical_num(terms)
    negative = expr.could_extract_minus_sign()
    magnitude = -expr if negative else expr
    return _Num(negative, sympy.latex(magnitude), times=r" \cdot ", grouped=magnitude.is_Add)


def _round_places(real: Real, places: int) -> int:
    """round(x·10^places), to nearest with ties to even, certified from the
    enclosures of x: both ends of the interval must round alike."""
    scale = 10**places
    if real.is_rational:
        return round(real.fraction * scale)
    if real.is_zero():
        return 0
    for prec in precisions(places + 10):
        try:
            enclosure = real.enclosure(prec)
        except PrecisionTooLow:
            continue
        lo, hi = round(enclosure.lo * scale), round(enclosure.hi * scale)
        if lo == hi:
            return lo
    raise CertificationError(
        f"could not certify {places} decimal places within {MAX_PRECISION} bits: "
        "the value cannot be separated from a rounding tie"
    )


def _decimal_num(real: Real, places: int, decimal_comma: bool) -> _Num:
    m = _round_places(real, places)
    digits = str(abs(m)).rjust(places + 1, "0")
    body = digits if places == 0 else digits[:-places] + ("{,}" if decimal_comma else ".") + digits[-places:]
    return _Num(m < 0, body, zero=m == 0)


class _Writer:
    """The options of one export, and whether it has rounded any number."""

    def __init__(self, digits, decimal_comma, intervals="half-open", form="factored"):
        if digits is not None and (not isinstance(digits, int) or isinstance(digits, bool) or not 0 <= digits <= 1000):
            raise LatexError(f"digits must be None or a number of decimal places from 0 to 1000, got {digits!r}")
        if intervals not in INTERVALS:
            raise LatexError(f"unknown interval notation {intervals!r}; expected one of {', '.join(INTERVALS)}")
        if form not in FORMS:
            raise LatexError(f"unknown form {form!r}; expected one of {', '.join(FORMS)}")
        self.digits = digits
        self.decimal_comma = bool(decimal_comma)
        self.intervals = intervals
        self.factored = form == "factored"
        self.rounded = False

    @property
    def relation(self) -> str:
        return r"\doteq" if self.rounded else "="

    def num(self, value) -> _Num:
        real = _as_real(value)
        if real.is_rational:
            return _rational_num(real.fraction)
        if self.digits is None and real.is_exact:
            return _exact_num(real.exact)
        self.rounded = True
        places = FALLBACK_DIGITS if self.digits is None else self.digits
        return _decimal_num(real, places, self.decimal_comma)

    def number(self, value) -> str:
        return self.num(value).text()

    def point(self, values) -> str:
        return r"\left[" + "; ".join(self.number(v) for v in values) + r"\right]"

    def vector(self, values) -> str:
        return r"\left(" + "; ".join(self.number(v) for v in values) + r"\right)"

    def interval(self, a, b, closed: bool) -> str:
        sep = "; " if self.decimal_comma else ", "
        left, right = self.number(a), self.number(b)
        if self.intervals == "iso":
            return f"[{left}{sep}{right}{']' if closed else ')'}"
        end = r" \rangle" if closed or self.intervals == "thesis" else ")"
        return rf"\langle {left}{sep}{right}{end}"

    # -- polynomials ------------------------------------------------------
    def polynomial(self, coefficients: Sequence, *, factored: bool | None = None) -> str:
        """Descending powers of u; in the thesis's form a power of one linear
        factor is written factored."""
        factored = self.factored if factored is None else factored
        reals = [_as_real(c) for c in coefficients]
        if factored:
            power = _linear_power(reals)
            if power is not None:
                c, linear, k = power
                return self._times(_rational_num(c), f"({self.polynomial(linear, factored=False)})^{_exponent(k)}")
        terms = []
        for k in range(len(reals) - 1, -1, -1):
            if reals[k].is_zero():
                continue
            num = self.num(reals[k])
            if num.zero:
                continue  # rounded to zero: the formula already says \doteq
            if k == 0:
                terms.append((num.negative, rf"\left({num.body}\right)" if num.grouped and num.negative else num.body))
            else:
                terms.append((num.negative, num.times_factor(_power(k))))
        if not terms:
            return "0"
        if factored and len(terms) == 2 and terms[0][0] and not terms[1][0] and len(reals) >= 2 and _degree(reals) == 1:
            terms.reverse()  # the thesis writes 2 - 6u, not -6u + 2
        out = ("-" if terms[0][0] else "") + terms[0][1]
        return out + "".join(f" {'-' if neg else '+'} {body}" for neg, body in terms[1:])

    def _times(self, num: _Num, factor: str) -> str:
        return ("-" if num.negative else "") + num.times_factor(factor)

    def weighted(self, weight, coefficients: Sequence) -> str:
        """w·N as the thesis writes the numerators of R_{i,p} in 3.4: the weight
        merged into the constant of a factored or one-term N, else w(N)."""
        w = _as_real(weight)
        if w.is_rational and w.fraction == 1:
            return self.polynomial(coefficients)
        reals = [_as_real(c) for c in coefficients]
        if self.factored and all(c.is_rational for c in reals):
            power = _linear_power(reals)
            if power is not None:
                c, linear, k = power
                factor = f"({self.polynomial(linear, factored=False)})^{_exponent(k)}"
                return self._times(self.num(_product(c, w)), factor)
            nonzero = [k for k, c in enumerate(reals) if not c.is_zero()]
            if len(nonzero) == 1:
                k = nonzero[0]
                return self._times(self.num(_product(reals[k].fraction, w)), _power(k))
        if not self.factored:
            return self.polynomial([_product_real(c, w) for c in reals])
        return self._times(self.num(w), f"({self.polynomial(reals)})")

    def quotient(self, numerator: str, denominator: Sequence) -> str:
        den = [_as_real(c) for c in denominator]
        if den[0].is_rational and den[0].fraction == 1 and all(c.is_zero() for c in den[1:]):
            return numerator
        # \dfrac: in the rows of `cases` a plain \frac is set in the small text style
        return rf"\dfrac{{{numerator}}}{{{self.polynomial(den, factored=False)}}}"

    # -- piecewise functions ------------------------------------------------
    def cases(self, name: str, rows: list[tuple[object, str, object, object]]) -> str:
        """``rows`` of (key, text, a, b) per span, in order; consecutive rows with an
        equal, non-None key are merged into one interval, as the thesis merges zeros.
        The interval holding the last span is the closed one."""
        merged: list[list] = []
        for key, text, a, b in rows:
            if merged and key is not None and merged[-1][0] == key:
                merged[-1][3] = b
            else:
                merged.append([key, text, a, b])
        lines = [(text, self.interval(a, b, closed=i == len(merged) - 1)) for i, (_, text, a, b) in enumerate(merged)]
        if len(lines) == 1:
            text, where = lines[0]
            return rf"{name} {self.relation} {text}, \quad u \in {where}"
        body = r" \\ ".join(rf"{text}, & u \in {where}" for text, where in lines)
        return rf"{name} {self.relation} \begin{{cases}} {body} \end{{cases}}"


def _product(c: Fraction, w: Real) -> Real:
    if w.is_rational:
        return Real.rational(c * w.fraction)
    if w.is_exact:
        return _as_real(sympy.Rational(c.numerator, c.denominator) * w.exact)
    return Real.certified(lambda prec: w.enclosure(prec) * c)


def _product_real(c: Real, w: Real) -> Real:
    if c.is_rational:
        return _product(c.fraction, w)
    if c.is_exact and w.is_exact:
        return _as_real(sympy.expand(c.exact * w.exact))
    return Real.certified(lambda prec: c.enclosure(prec) * w.enclosure(prec))


def _degree(reals: Sequence[Real]) -> int:
    return max((k for k, c in enumerate(reals) if not c.is_zero()), default=-1)


def _power(k: int) -> str:
    return "" if k == 0 else ("u" if k == 1 else f"u^{_exponent(k)}")


def _exponent(k: int) -> str:
    return str(k) if k < 10 else f"{{{k}}}"


def _linear_power(reals: Sequence[Real]) -> tuple[Fraction, tuple[int, int], int] | None:
    """(c, (b, a), k) when the rational polynomial is c·(a·u + b)^k with k ≥ 2 and
    b ≠ 0 (``sympy.factor_list``: integer, primitive a·u + b with a > 0)."""
    if not all(c.is_rational for c in reals):
        return None
    expr = sympy.Add(*[sympy.Rational(c.fraction.numerator, c.fraction.denominator) * U**k for k, c in enumerate(reals)])
    if expr == 0:
        return None
    c, factors = sympy.factor_list(expr, U)
    if len(factors) != 1:
        return None
    base, k = factors[0]
    poly = sympy.Poly(base, U)
    if poly.degree() != 1 or k < 2 or poly.eval(0) == 0:
        return None
    a, b = (int(x) for x in poly.all_coeffs())
    return Fraction(int(c.p), int(c.q)), (b, a), k


# -- public functions -----------------------------------------------------------


def number(value, *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""One number: exact (``\frac{1}{6}``, ``\frac{\sqrt[4]{53380}}{6}``) or a
    certified decimal with ``digits`` decimal places.

    >>> number(Fraction(-3, 2)), number(sympy.sqrt(2) / 2), number(sympy.sqrt(2), digits=2)
    ('-\\frac{3}{2}', '\\frac{\\sqrt{2}}{2}', '1.41')
    """
    return _Writer(digits, decimal_comma).number(value)


def point(values: Sequence, *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A point as the thesis writes it, ``[x; y]``."""
    return _Writer(digits, decimal_comma).point(values)


def vector(values: Sequence, *, name: str | None = None, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A vector ``(a; b; c)``, as ``name = (…)`` when ``name`` is given.

    >>> vector([0, Fraction(1, 2), 1], name="U")
    'U = \\left(0; \\frac{1}{2}; 1\\right)'
    """
    w = _Writer(digits, decimal_comma)
    text = w.vector(values)
    return text if name is None else f"{name} {w.relation} {text}"


def interval(a, b, *, closed: bool = False, intervals: Intervals = "half-open",
             digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A knot span: ``\langle a, b)``, or closed ``\langle a, b \rangle`` when
    ``closed`` (the last span) or ``intervals="thesis"``; ``[a, b)`` with ``"iso"``."""
    return _Writer(digits, decimal_comma, intervals).interval(a, b, closed)


def polynomial(coefficients: Sequence, *, form: Form = "factored", digits: int | None = None,
               decimal_comma: bool = False) -> str:
    r"""A polynomial in u from its coefficients in ascending powers.

    >>> polynomial([Fraction(-1, 6), Fraction(3, 1), -18, 36])
    '\\frac{1}{6}(6u - 1)^3'
    >>> polynomial([Fraction(-1, 6), Fraction(3, 1), -18, 36], form="expanded")
    '36u^3 - 18u^2 + 3u - \\frac{1}{6}'
    """
    return _Writer(digits, decimal_comma, form=form).polynomial(coefficients)


def parameter_vector(curve: Curve, *, name: str = "H", digits: int | None = None, decimal_comma: bool = False) -> str:
    """The parameter vector H (thesis Def. 10–12, eq. (15)–(17))."""
    return vector(curve.parameters, name=name, digits=digits, decimal_comma=decimal_comma)


def knot_vector(curve: Curve, *, name: str = "U", digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""The knot vector U (thesis Def. 7–9, eq. (18)):
    ``U = \left(0; 0; 0; 0; \frac{1}{6}; \dots; 1\right)``."""
    return vector(curve.knots, name=name, digits=digits, decimal_comma=decimal_comma)


def weights(curve: Curve, *, name: str = "w", digits: int | None = None, decimal_comma: bool = False) -> str:
    """The weights w_i of the control points (thesis Def. 13, eq. (14))."""
    return vector(curve.weights, name=name, digits=digits, decimal_comma=decimal_comma)


def basis_function(function: BasisFunction, *, form: Form = "factored", intervals: Intervals = "half-open",
                   digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""N_{i,k}(u) as ``cases``, one row per nonempty span, consecutive equal pieces
    (zeros) merged as in the thesis's section 3.3 (Cox–de Boor, eq. (1)–(2))."""
    w = _Writer(digits, decimal_comma, intervals, form)
    rows = [(coefficients, w.polynomial(coefficients), a, b) for (a, b), coefficients in function.pieces]
    return w.cases(f"N_{{{function.index},{function.degree}}}(u)", rows)


def rational_basis_function(function: RationalBasisFunction, *, form: Form = "factored",
                            intervals: Intervals = "half-open", digits: int | None = None,
                            decimal_comma: bool = False) -> str:
    r"""R_{i,p}(u) = w_i N_{i,p}(u) / Σ_j w_j N_{j,p}(u) as ``cases`` (thesis Def. 5,
    eq. (3), written as in section 3.4)."""
    pieces = [
        (span, None if all(c == 0 for c in num) else [c / function.weight for c in num], den)
        for span, num, den in function.pieces
    ]  # N_{i,p} = numerator / w_i on each span (w_i ≠ 0)
    w = _Writer(digits, decimal_comma, intervals, form)
    return _rational_cases(w, function.index, function.degree, function.weight, pieces)


def _rational_cases(w: _Writer, index: int, degree: int, weight, pieces) -> str:
    """``pieces`` of (span, N_{i,p} coefficients or None where zero, denominator)."""
    rows = [
        ("zero", "0", a, b) if n is None else (None, w.quotient(w.weighted(weight, n), den), a, b)
        for (a, b), n, den in pieces
    ]
    return w.cases(f"R_{{{index},{degree}}}(u)", rows)


def _certified_rational_bases(curve: Curve, **options) -> list[str]:
    """The R_{i,p} of a curve on irrational knots, with the denominators
    Σ_j w_j N_{j,p} summed in interval arithmetic: expanding them in SymPy, as
    :func:`~symnurbs.rational.rational_basis_functions` does, takes too long there."""
    functions = basis_functions(curve.knots, curve.degree)
    ws = [_as_real(x) for x in curve.weights]
    coefficients = [[[_as_real(c) for c in cs] for _, cs in f.pieces] for f in functions]

    def denominator(s: int, k: int) -> Real:
        return Real.certified(lambda prec: sum(
            (w.enclosure(prec) * cs[s][k].enclosure(prec) for w, cs in zip(ws, coefficients)
             if not cs[s][k].is_zero()),
            Interval.enclose(0, prec)))

    spans = functions[0].spans
    dens = [tuple(denominator(s, k) for k in range(curve.degree + 1)) for s in range(len(spans))]
    out = []
    for f, weight in zip(functions, curve.weights):
        pieces = [(span, None if all(c == 0 for c in cs) else cs, dens[s]) for s, (span, cs) in enumerate(f.pieces)]
        out.append(_rational_cases(_Writer(**options), f.index, f.degree, weight, pieces))
    return out


def matrix(rows: Sequence[Sequence], *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A ``pmatrix`` (amsmath allows 10 columns unless ``MaxMatrixCols`` is raised;
    :func:`document` raises it)."""
    w = _Writer(digits, decimal_comma)
    return _pmatrix([[w.number(v) for v in row] for row in rows])


def _pmatrix(cells: Sequence[Sequence[str]]) -> str:
    body = r" \\ ".join(" & ".join(row) for row in cells)
    return rf"\begin{{pmatrix}} {body} \end{{pmatrix}}"


def collocation_matrix(curve: Curve, *, kind: Literal["rational", "basis"] = "rational",
                       digits: int | None = None, decimal_comma: bool = False) -> str:
    """R(H) = [R_{j,p}(h_i)], the matrix of the system (5) (section 3.5), or
    N(H) = [N_{j,p}(h_i)] with ``kind="basis"``."""
    if kind not in ("rational", "basis"):
        raise LatexError(f"unknown collocation matrix {kind!r}; expected rational or basis")
    rows = curve.rational_matrix if kind == "rational" else curve.basis_matrix
    return matrix(rows, digits=digits, decimal_comma=decimal_comma)


def collocation_system(curve: Curve, *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""The system (5) as section 3.5 prints it: R(H)·(P_i) = (Q_i)."""
    w = _Writer(digits, decimal_comma)
    left = _pmatrix([[w.number(v) for v in row] for row in curve.rational_matrix])
    unknowns = _pmatrix([[rf"\mathbf{{P}}_{{{i}}}"] for i in range(len(curve.points))])
    right = _pmatrix([[w.point(q)] for q in curve.points])
    return rf"{left} \cdot {unknowns} {w.relation} {right}"


def control_point_table(curves: Curve | Mapping[str, Curve], *, digits: int | None = None,
                        decimal_comma: bool = False) -> str:
    r"""Table 1 of the thesis as a ``tabular``: a row per control point P_i, a
    column per curve (``curves`` maps column headings, as plain text, to curves)."""
    columns = {"": curves} if isinstance(curves, Curve) else dict(curves)
    w = _Writer(digits, decimal_comma)
    size = len(next(iter(columns.values())).points)
    head = " & ".join([""] + [_escape(name) for name in columns]) + r" \\ \hline"
    lines = [
        " & ".join([rf"$\mathbf{{P}}_{{{i}}}$"] + [f"${w.point(c.control_points[i])}$" for c in columns.values()]) + r" \\"
        for i in range(size)
    ]
    spec = "c|" + "c" * len(columns)
    return "\n".join([rf"\begin{{tabular}}{{{spec}}}", head, *lines, r"\end{tabular}"])


def _escape(text: str) -> str:
    special = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
               "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
    return "".join(special.get(ch, ch) for ch in text)


def coordinate_function(curve: Curve, axis: int = 0, *, intervals: Intervals = "half-open",
                        digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""x(u) (axis 0), y(u), z(u) as ``cases`` of quotients Σ N_{i,p} w_i P_i /
    Σ N_{i,p} w_i, one row per span (eq. (20)–(21))."""
    if not isinstance(axis, int) or not 0 <= axis < curve.dimension:
        raise LatexError(f"axis must be from 0 to {curve.dimension - 1}, got {axis!r}")
    w = _Writer(digits, decimal_comma, intervals, "expanded")
    pieces = curve.coordinates()
    rows = [(None, w.quotient(w.polynomial(p.numerators[axis]), p.denominator), *p.span) for p in pieces]
    return w.cases(f"{_axis(axis, curve.dimension)}(u)", rows)


def _axis(axis: int, dimension: int) -> str:
    return _AXES[axis] if dimension <= 3 else f"x_{{{axis + 1}}}"


def coordinate_functions(curve: Curve, *, intervals: Intervals = "half-open", digits: int | None = None,
                         decimal_comma: bool = False) -> str:
    r"""x(u), y(u) (, z(u)) in one ``aligned`` block."""
    lines = []
    for axis in range(curve.dimension):
        text = coordinate_function(curve, axis, intervals=intervals, digits=digits, decimal_comma=decimal_comma)
        name, _, rest = text.partition(" ")
        lines.append(f"{name} &{rest}")
    return r"\begin{aligned} " + r" \\ ".join(lines) + r" \end{aligned}"


def span_function(function: SpanFunction, *, intervals: Intervals = "half-open", digits: int | None = None,
                  decimal_comma: bool = False) -> str:
    r"""The coordinate functions on one span: ``\left(x(u); y(u)\right) = …, u ∈ ⟨a, b)``
    (the span is written closed only with ``intervals="thesis"``)."""
    w = _Writer(digits, decimal_comma, intervals, "expanded")
    values = [w.quotient(w.polynomial(num), function.denominator) for num in function.numerators]
    names = "; ".join(f"{_axis(d, len(values))}(u)" for d in range(len(values)))
    a, b = function.span
    return rf"\left({names}\right) {w.relation} \left({'; '.join(values)}\right), \quad u \in {w.interval(a, b, False)}"


def to_latex(obj, **options) -> str:
    """The LaTeX of a symnurbs object, the target of the ``_latex`` and
    ``_repr_latex_`` hooks: a curve's coordinate functions, a span's, a basis
    function, a rational basis function or a number, with the ``options`` of the
    function that writes it.  A curve's coordinate functions default to
    :data:`FALLBACK_DIGITS` decimal places for irrational coefficients, as the
    thesis's (20)–(21) (their exact radicals run to pages); pass ``digits=None``
    for them exact."""
    if isinstance(obj, Curve):
        return coordinate_functions(obj, **{"digits": FALLBACK_DIGITS, **options})
    if isinstance(obj, SpanFunction):
        return span_function(obj, **options)
    if isinstance(obj, BasisFunction):
        return basis_function(obj, **options)
    if isinstance(obj, RationalBasisFunction):
        return rational_basis_function(obj, **options)
    return number(obj, **options)


def display(obj) -> str:
    """``$$…$$`` math for Jupyter's ``_repr_latex_``."""
    return f"$${to_latex(obj)}$$"


# -- the standalone document ---------------------------------------------------

_PREAMBLE = r"""\documentclass[a4paper,11pt]{article}
\usepackage{amsmath}
\setlength{\textwidth}{16cm}
\setlength{\oddsidemargin}{0cm}
\setlength{\evensidemargin}{0cm}
\setlength{\textheight}{24cm}
\setlength{\topmargin}{-1.5cm}
\setcounter{MaxMatrixCols}{%d}
\allowdisplaybreaks
"""

#: The thesis's subscripts of H for its three parametrizations (eq. (15)–(17)).
_THESIS_LABELS = {"uniform": "u", "chord": "t", "centripetal": "d"}


def document(curves: Curve | Mapping[str, Curve], *, title: str = "Simple clamped interpolating NURBS curve",
             digits: int | None = 2, matrix_digits: int | None = None, decimal_comma: bool = False,
             intervals: Intervals = "half-open", form: Form = "factored") -> str:
    r"""A standalone LaTeX document of the whole construction, its sections
    mirroring the thesis's chapter 3: parameter vectors (3.1), knot vector (3.2),
    basis functions (3.3), weights and rational basis (3.4), collocation matrices
    (3.5), control points (Table 1), analytic expression (3.6).  It needs only
    amsmath and compiles with pdflatex.

    ``curves`` is one curve or a mapping from names to curves of one degree
    through the same points (the thesis's three parametrizations).  Unlike the
    formula functions, ``digits`` defaults to the thesis's 2 decimal places;
    ``matrix_digits`` (default: ``digits``) are the places in the collocation
    matrices, where the thesis uses 3.
    """
    named = {"": curves} if isinstance(curves, Curve) else dict(curves)
    if not named:
        raise LatexError("a document needs at least one curve")
    first = next(iter(named.values()))
    for name, c in named.items():
        if c.points != first.points or c.degree != first.degree:
            raise LatexError(f"the curves of one document must share points and degree; {name!r} does not")
    doc = _Document(named, _by_knots(named), dict(digits=digits, decimal_comma=decimal_comma),
                    intervals, form, digits if matrix_digits is None else matrix_digits)
    parts = [
        _PREAMBLE % max(10, len(first.points)),
        r"\begin{document}",
        rf"\section*{{{_escape(title)}}}",
        *doc.introduction(),
        *doc.parameters(),
        *doc.knots(),
        *doc.bases(),
        *doc.weights(),
        *doc.collocation(),
        *doc.control_points(),
        *doc.analytic(),
        r"\end{document}",
        "",
    ]
    return "\n".join(parts)


@dataclass
class _Document:
    """The sections of :func:`document`, one method each."""

    named: dict
    groups: list  # (names, curve) per distinct knot vector and weights
    opts: dict
    intervals: str
    form: str
    matrix_digits: int | None

    @property
    def first(self) -> Curve:
        return next(iter(self.named.values()))

    @property
    def fopts(self) -> dict:
        return dict(self.opts, intervals=self.intervals, form=self.form)

    def _writer(self) -> _Writer:
        return _Writer(self.opts["digits"], self.opts["decimal_comma"])

    def _group_heading(self, names) -> list[str]:
        if len(self.groups) == 1:
            return []
        return [rf"\subsection*{{{_escape(', '.join(names))}}}"]

    def _heading(self, name) -> list[str]:
        return [rf"\subsection*{{{_escape(name)}}}"] if name and len(self.named) > 1 else []

    def introduction(self) -> list[str]:
        c, w = self.first, self._writer()
        points = ", ".join(rf"$\mathbf{{Q}}_{{{i}}} = {w.point(q)}$" for i, q in enumerate(c.points))
        return [
            f"A simple clamped interpolating NURBS curve of degree ${c.degree}$ through the "
            f"${len(c.points)}$ data points {points}.",
            "",
            _numbers_note(self.opts["digits"], self.matrix_digits),
        ]

    def parameters(self) -> list[str]:
        out = [r"\section{Parameter vectors}" if len(self.named) > 1 else r"\section{Parameter vector}",
               "Thesis section 3.1, Def.~10--12."]
        for name, c in self.named.items():
            label = _THESIS_LABELS.get(name) or (r"\text{" + _escape(name) + "}" if name else "")
            symbol = f"H_{{{label}}}" if label else "H"
            out.append(rf"\[ {parameter_vector(c, name=symbol, **self.opts)} \qquad \text{{({_escape(c.parametrization)})}} \]")
        return out

    def knots(self) -> list[str]:
        out = [r"\section{Knot vector}", "Thesis section 3.2, Def.~7--9."]
        for names, c in self.groups:
            out += self._group_heading(names)
            out.append(rf"\[ {knot_vector(c, **self.opts)} \qquad \text{{({_escape(c.knot_vector)})}} \]")
        return out

    def bases(self) -> list[str]:
        out = [r"\section{Basis functions}",
               r"B-spline basis functions $N_{i,k}$ by the Cox--de Boor formulas (1)--(2), thesis section 3.3, "
               "on each nonempty knot span."]
        for names, c in self.groups:
            out += self._group_heading(names)
            for k, functions in basis_functions(c.knots, c.degree, lower=True).items():
                out.append(rf"\subsubsection*{{Degree {k}}}" if len(self.groups) > 1 else rf"\subsection*{{Degree {k}}}")
                out += [rf"\[ {basis_function(f, **self.fopts)} \]" for f in functions]
        return out

    def weights(self) -> list[str]:
        c, w = self.first, self._writer()
        size = len(c.points)
        digits, comma = self.opts["digits"], self.opts["decimal_comma"]
        out = [r"\section{Weights and rational basis functions}", "Thesis section 3.4, Def.~5 and 13, eq. (13)--(14).",
               rf"\[ \mathbf{{T}} = \frac{{1}}{{{size}}} \sum_{{i=0}}^{{{size - 1}}} \mathbf{{Q}}_i = "
               rf"{w.point(c.centroid)}{_approx(c.centroid, digits, comma)} \]"]
        for names, g in self.groups:
            out += self._group_heading(names)
            lines = [_weight_line(i, x, g.weighting, digits, comma) for i, x in enumerate(g.weights)]
            out += [r"\begin{align*}", r" \\ ".join(lines), r"\end{align*}"]
            if all(u.is_Rational for u in g.knots):
                bases = [rational_basis_function(r, **self.fopts) for r in g.rational_basis()]
            else:
                bases = _certified_rational_bases(g, **self.fopts)
            out += [rf"\[ {text} \]" for text in bases]
        return out

    def collocation(self) -> list[str]:
        p = self.first.degree
        out = [r"\section{Collocation matrices}",
               rf"The system (5), $\sum_{{j}} R_{{j,{p}}}(h_i)\,\mathbf{{P}}_j = \mathbf{{Q}}_i$, thesis section 3.5."]
        opts = dict(self.opts, digits=self.matrix_digits)
        for name, c in self.named.items():
            out += self._heading(name) + [rf"\[ {collocation_system(c, **opts)} \]"]
        return out

    def control_points(self) -> list[str]:
        return [r"\section{Control points}", "As Table 1 of the thesis.", r"\begin{center}",
                control_point_table(self.named, **self.opts), r"\end{center}"]

    def analytic(self) -> list[str]:
        c = self.first
        out = [r"\section{Analytic expression}",
               rf"Thesis section 3.6, eq. (19)--(21): $\mathbf{{C}}(u) = \sum_{{i=0}}^{{{len(c.points) - 1}}} "
               rf"R_{{i,{c.degree}}}(u)\,\mathbf{{P}}_i$."]
        for name, curve in self.named.items():
            out += self._heading(name)
            out += [rf"\[ {coordinate_function(curve, d, intervals=self.intervals, **self.opts)} \]"
                    for d in range(curve.dimension)]
        return out


def _by_knots(named: Mapping[str, Curve]) -> list[tuple[list[str], Curve]]:
    """Curves grouped by equal knot vectors and weights, so that bases they share
    are written once."""
    groups: list[tuple[list[str], Curve]] = []
    for name, c in named.items():
        for names, other in groups:
            if other.knots == c.knots and other.weights == c.weights:
                names.append(name)
                break
        else:
            groups.append(([name], c))
    return groups


def _approx(values, digits, decimal_comma) -> str:
    """`` \\doteq [7.28; 3.33]`` for values that are not all integers."""
    if all(_as_real(v).fraction is not None and _as_real(v).fraction.denominator == 1 for v in values):
        return ""
    places = FALLBACK_DIGITS if digits is None else digits
    return r" \doteq " + _Writer(places, decimal_comma).point([Real.certified(_as_real(v).enclosure) for v in values])


def _weight_line(i: int, weight, weighting: str, digits, decimal_comma) -> str:
    exact = _Writer(None, decimal_comma).number(weight)
    rhs = rf"\sqrt{{|\mathbf{{Q}}_{{{i}}}\mathbf{{T}}|}} = {exact}" if weighting == "centroid" else exact
    real = _as_real(weight)
    if not real.is_rational:
        places = FALLBACK_DIGITS if digits is None else digits
        rhs += r" \doteq " + _Writer(places, decimal_comma).number(Real.certified(real.enclosure))
    return rf"w_{{{i}}} &= {rhs}"


def _numbers_note(digits, matrix_digits) -> str:
    if digits is None:
        text = (r"Every number is exact where it has an exact value; a number known only as a certified "
                rf"decimal is rounded to {FALLBACK_DIGITS} decimal places (marked $\doteq$).")
    else:
        text = (r"Rational numbers are exact; every other number is rounded correctly to "
                rf"{digits} decimal places, each digit certified by interval arithmetic (marked $\doteq$).")
    if matrix_digits != digits:
        text += f" The collocation matrices show {_places_text(matrix_digits)}."
    return text


def _places_text(digits) -> str:
    return "exact values where they exist" if digits is None else f"{digits} decimal places"


def thesis_document(*, digits: int | None = 2, matrix_digits: int | None = 3, decimal_comma: bool = False,
                    intervals: Intervals = "half-open", form: Form = "factored") -> str:
    """The thesis's chapter 3 as a standalone document: nine points, degree 3,
    uniform knots, centroid weights, the uniform, chord-length and centripetal
    parametrizations; 2 decimal places, 3 in the matrices, as the thesis prints."""
    from . import thesis

    return document(thesis.curves(), title="Construction of a simple interpolating NURBS curve (thesis, chapter 3)",
                    digits=digits, matrix_digits=matrix_digits, decimal_comma=decimal_comma,
                    intervals=intervals, form=form)
