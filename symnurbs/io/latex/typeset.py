"""The LaTeX of single numbers and polynomials: exact values as fractions and reduced
radicals, certified decimals to k places with every digit proven."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Literal, Sequence

import sympy

from ...errors import LatexError
from ...kernel.real import Real, enclose_expr, fraction_of
from ...kernel.real import as_real as _as_real
from .layout import LINE, Constants, Named, width

#: (the thesis's precision).
FALLBACK_DIGITS = 2
INTERVALS = ("half-open", "thesis", "iso")
FORMS = ("factored", "expanded")
Intervals = Literal["half-open", "thesis", "iso"]
Form = Literal["factored", "expanded"]

AXES = ("x", "y", "z")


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
    prefix: str = ""  # the magnitude as prefix + sum of terms + suffix, to break across lines
    terms: tuple = ()
    suffix: str = ""

    def parts(self) -> tuple[str, list, str]:
        return (self.prefix, list(self.terms), self.suffix) if self.terms else ("", [(False, self.body)], "")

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


class Symbolic:
    """A coefficient that is a linear form in the weight symbols w_j (the option
    ``symbolic_weights``), with the interface of :class:`Real` the writer uses."""

    is_rational = False
    is_exact = True
    fraction = None

    def __init__(self, expr: sympy.Expr):
        self.exact = sympy.expand(expr)

    def is_zero(self) -> bool:
        return self.exact == 0


def as_real(value):
    """A :class:`Real`, or a :class:`Symbolic` for an expression in symbols."""
    if isinstance(value, Symbolic):
        return value
    if isinstance(value, sympy.Basic) and _has_symbols(value):
        return Symbolic(value)
    if isinstance(value, sympy.Basic) and not value.is_Rational:
        return _expression_real(value)
    return _as_real(value, decide_zero=False)


@functools.lru_cache(maxsize=8192)
def _expression_real(expr: sympy.Expr) -> Real:
    """An exact irrational SymPy number as a :class:`Real` whose enclosures are
    remembered: a document rounds the same coefficient in several formulas and
    fitting attempts."""
    return Real(exact=expr, enclose=lambda prec: _enclose(expr, prec))


@functools.lru_cache(maxsize=1 << 16)
def _has_symbols(expr: sympy.Basic) -> bool:
    """``bool(expr.free_symbols)``, each shared subexpression visited once (the
    exact coefficients of centroid knots share their parts many times over)."""
    return expr.is_Symbol or any(_has_symbols(a) for a in expr.args)


@functools.lru_cache(maxsize=1 << 16)
def _enclose(expr: sympy.Expr, prec: int):
    """:func:`~symnurbs.kernel.real.enclose_expr`, each shared subexpression
    enclosed once per precision."""
    return enclose_expr(expr, prec, part=_enclose)


def remembered(enclose):
    """``enclose`` (prec -> Interval) with its enclosures remembered."""
    return functools.lru_cache(maxsize=64)(enclose)


def _linear_num(expr: sympy.Expr) -> _Num:
    """Σ c_j w_j with rational c_j, over their common denominator."""
    coefficients = expr.as_coefficients_dict()
    items = []
    for symbol, c in coefficients.items():
        if not (c.is_Rational and symbol.is_Symbol):
            raise LatexError(f"expected a linear form in the weights with rational coefficients, got {expr}")
        items.append((fraction_of(c), symbol))
    if not items:
        return _rational_num(Fraction(0))
    items.sort(key=lambda t: (len(t[1].name), t[1].name))
    q = math.lcm(*(c.denominator for c, _ in items))
    ints = [(int(c * q), sympy.latex(w)) for c, w in items]
    negative = ints[0][0] < 0
    parts = []
    for a, w in ints:
        a = -a if negative else a
        parts.append((a < 0, w if abs(a) == 1 else f"{abs(a)}{w}"))
    body = parts[0][1] + "".join(f" {'-' if n else '+'} {t}" for n, t in parts[1:])
    if q > 1:
        return _Num(negative, rf"\frac{{{body}}}{{{q}}}", prefix=rf"\frac{{1}}{{{q}}}\left(", terms=tuple(parts),
                    suffix=r"\right)")
    return _Num(negative, body, times=r" \cdot " if len(parts) > 1 else "", grouped=len(parts) > 1, terms=tuple(parts))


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


@functools.lru_cache(maxsize=8192)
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
            powers.append((int(f.base), fraction_of(f.exp)))
        index = math.lcm(*(e.denominator for _, e in powers)) if powers else 1
        radicand = math.prod(b ** int(e * index) for b, e in powers)
        outside, r, k = _reduce_root(radicand, index)
        key = (k, r)
        terms[key] = terms.get(key, Fraction(0)) + fraction_of(c) * outside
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
    terms = tuple((s == "-", t) for s, t in parts)
    if q > 1:
        return _Num(negative, rf"\frac{{{body}}}{{{q}}}", prefix=rf"\frac{{1}}{{{q}}}\left(", terms=terms, suffix=r"\right)")
    return _Num(negative, body, times=r" \cdot ", grouped=len(parts) > 1, terms=terms)


def _exact_num(expr: sympy.Expr, writer=None) -> _Num:
    if expr.is_Rational:
        return _rational_num(fraction_of(expr))
    terms = _radical_terms(expr)
    if terms is not None:
        if not terms:
            return _rational_num(Fraction(0))
        if len(terms) == 1 and terms[0][2] == 1:
            return _rational_num(terms[0][0])
        return _radical_num(terms)
    negative = _leading_minus(expr)
    magnitude = -expr if negative else expr
    if writer is not None and writer.constants is not None:
        magnitude = writer.shrink(magnitude, writer.name_limit)
    terms = tuple(_signed(_tex(t)) for t in _terms(magnitude)) if magnitude.is_Add else ()
    return _Num(negative, _tex(magnitude), times=r" \cdot ", grouped=magnitude.is_Add, terms=terms)


#: The most nodes of an exact expression that a document writes exactly; a longer one
#: (the coefficients of basis functions on centroid knots of chord or centripetal
#: parameters reach thousands) is written as its certified decimal, marked \doteq.
EXACT_NODES = 150


def _short(expr: sympy.Expr, limit: int = EXACT_NODES) -> bool:
    """Whether ``expr`` has at most ``limit`` nodes."""
    return _size(expr) <= limit


@functools.lru_cache(maxsize=1 << 16)
def _size(expr: sympy.Basic) -> int:
    """The nodes of ``expr`` as a tree, counted up to :data:`EXACT_NODES` + 1."""
    total = 1
    for a in expr.args:
        total += _size(a)
        if total > EXACT_NODES:
            return EXACT_NODES + 1
    return total


def _writable(expr: sympy.Expr) -> bool:
    """Whether a document writes ``expr`` exactly: a rational combination of
    radicals (its terms break across lines), or a short expression."""
    return _radical_terms(expr) is not None or _short(expr)


def _leading_minus(expr: sympy.Expr) -> bool:
    """Whether ``expr`` prints with a leading minus (the first term of a sum in
    :func:`_tex`'s order); ``could_extract_minus_sign`` orders the terms of a sum
    numerically, seconds on a long one."""
    first = sympy.Add.make_args(expr)[0]
    return first.as_coeff_Mul()[0].is_negative is True


@functools.lru_cache(maxsize=8192)
def _tex(expr: sympy.Expr) -> str:
    """sympy.latex, remembered: fitting a formula asks for the same subexpressions often.
    The terms of a sum stay in SymPy's canonical order (``order="none"``): ordering
    them as ``as_ordered_terms`` does evaluates every term numerically, which on the
    nested radicals of centroid knots took most of the time of a document."""
    return sympy.latex(expr, order="none")


@functools.lru_cache(maxsize=8192)
def _terms(expr: sympy.Expr) -> tuple:
    """The terms of a sum, in the order :func:`_tex` prints them."""
    return sympy.Add.make_args(expr)


@functools.lru_cache(maxsize=8192)
def _width(expr: sympy.Expr) -> float:
    return width(_tex(expr))


def _signed(tex: str) -> tuple[bool, str]:
    return (True, tex[1:].lstrip()) if tex.startswith("-") else (False, tex)


def _round_places(real: Real, places: int) -> int:
    """round(x·10^places), to nearest with ties to even, every digit proven
    (:meth:`Real.decimal_places`)."""
    if real.is_rational:
        return round(real.fraction * 10**places)
    if real.is_zero():
        return 0
    return int(real.decimal_places(places).replace(".", ""))


def _decimal_num(real: Real, places: int, decimal_comma: bool) -> _Num:
    m = _round_places(real, places)
    digits = str(abs(m)).rjust(places + 1, "0")
    body = digits if places == 0 else digits[:-places] + ("{,}" if decimal_comma else ".") + digits[-places:]
    return _Num(m < 0, body, zero=m == 0)


class Writer:
    """The options of one export, and whether it has rounded any number."""

    def __init__(self, digits, decimal_comma, intervals="half-open", form="factored", constants=None,
                 name_limit=math.inf):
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
        #: named constants (None: every number written out) and the width from which a number is named
        self.constants: Constants | None = constants
        self.name_limit = name_limit
        self.width = 0.0  # of the last cases written

    @property
    def relation(self) -> str:
        return r"\doteq" if self.rounded else "="

    def num(self, value, name: str | None = None) -> _Num:
        """A number; with named constants, one wider than ``name_limit`` is named
        (``name`` or the next ``\\gamma_{n}``) and defined in ``constants``."""
        real = as_real(value)
        exact = True
        if isinstance(real, Symbolic):
            n = _linear_num(real.exact)
        elif real.is_rational:
            n = _rational_num(real.fraction)
        elif self.digits is None and real.is_exact and _writable(real.exact):
            n = _exact_num(real.exact, self)
        else:
            self.rounded, exact = True, False
            places = FALLBACK_DIGITS if self.digits is None else self.digits
            n = _decimal_num(real, places, self.decimal_comma)
        if self.constants is None or n.zero or n.one or width(n.body) <= max(self.name_limit, 30.0):
            return n
        prefix, terms, suffix = n.parts()
        named = self.constants.define(n.body, name, prefix, terms, suffix, exact)
        return _Num(n.negative, named, times=" ")

    def shrink(self, expr: sympy.Expr, limit: float) -> sympy.Expr:
        """``expr`` with subexpressions named until its LaTeX is at most ``limit`` pt
        wide: a sum is named (its terms defined below), other nodes shrink their parts."""
        if expr.is_Atom or _width(expr) <= max(limit, 30.0):
            return expr
        if expr.is_Add:
            terms = [_signed(_tex(self.shrink(t, LINE - 60.0))) for t in _terms(expr)]
            return Named(self.constants.define(expr, None, "", terms))
        return expr.func(*[self.shrink(a, limit / 2) for a in expr.args])

    def number(self, value) -> str:
        return self.num(value).text()

    def decimal(self, value) -> str:
        """``value`` rounded to the writer's places even when it is rational (a
        rational exactly, ties to even: no enclosure can separate 7.125 from the
        tie between 7.12 and 7.13)."""
        places = FALLBACK_DIGITS if self.digits is None else self.digits
        self.rounded = True
        return _decimal_num(as_real(value), places, self.decimal_comma).text()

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
    def polynomial(self, coefficients: Sequence, *, factored: bool | None = None, names=None) -> str:
        """Descending powers of u; in the thesis's form a power of one linear
        factor is written factored."""
        factored = self.factored if factored is None else factored
        reals = [as_real(c) for c in coefficients]
        if factored:
            power = _linear_power(reals)
            if power is not None:
                c, linear, k = power
                return self._times(_rational_num(c), f"({self.polynomial(linear, factored=False)})^{_exponent(k)}")
        terms = []
        for k in range(len(reals) - 1, -1, -1):
            if reals[k].is_zero():
                continue
            num = self.num(reals[k], None if names is None else names(k))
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
        w = as_real(weight)
        if w.is_rational and w.fraction == 1:
            return self.polynomial(coefficients)
        reals = [as_real(c) for c in coefficients]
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

    def quotient(self, numerator: str, denominator: Sequence, names=None) -> str:
        den = [as_real(c) for c in denominator]
        if den[0].is_rational and den[0].fraction == 1 and all(c.is_zero() for c in den[1:]):
            return numerator
        # \dfrac: in the rows of `cases` a plain \frac is set in the small text style
        return rf"\dfrac{{{numerator}}}{{{self.polynomial(den, factored=False, names=names)}}}"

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
        head = width(f"{name} {self.relation}") + 6.0
        if len(lines) == 1:
            self.width = head + width(rf"{lines[0][0]}, \quad u \in {lines[0][1]}")
        else:
            self.width = (head + 12.0 + max(width(t) + 5.0 for t, _ in lines) + 11.0
                          + max(width(rf"u \in {where}") for _, where in lines))
        if len(lines) == 1:
            text, where = lines[0]
            return rf"{name} {self.relation} {text}, \quad u \in {where}"
        body = r" \\ ".join(rf"{text}, & u \in {where}" for text, where in lines)
        return rf"{name} {self.relation} \begin{{cases}} {body} \end{{cases}}"


def _product(c: Fraction, w: Real) -> Real:
    if isinstance(w, Symbolic):
        return Symbolic(sympy.Rational(c.numerator, c.denominator) * w.exact)
    if w.is_rational:
        return Real.rational(c * w.fraction)
    if w.is_exact:
        return as_real(sympy.Rational(c.numerator, c.denominator) * w.exact)
    return Real.certified(lambda prec: w.enclosure(prec) * c)


def _product_real(c: Real, w: Real) -> Real:
    if isinstance(c, Symbolic) or isinstance(w, Symbolic):
        return Symbolic(c.exact * w.exact)
    if c.is_rational:
        return _product(c.fraction, w)
    if c.is_exact and w.is_exact:
        return as_real(sympy.expand(c.exact * w.exact))
    return Real.certified(lambda prec: c.enclosure(prec) * w.enclosure(prec))


def _degree(reals: Sequence[Real]) -> int:
    return max((k for k, c in enumerate(reals) if not c.is_zero()), default=-1)


def _power(k: int) -> str:
    return "" if k == 0 else ("u" if k == 1 else f"u^{_exponent(k)}")


def _exponent(k: int) -> str:
    return str(k) if k < 10 else f"{{{k}}}"


def _linear_power(reals: Sequence[Real]) -> tuple[Fraction, tuple[int, int], int] | None:
    """(c, (b, a), k) when the rational polynomial is c·(a·u + b)^k with k ≥ 2 and
    b ≠ 0 (a·u + b integer and primitive, a > 0): the polynomial equals its leading
    coefficient times (u - r)^k, r = -c_{k-1} / (k·c_k), exactly (no factoring:
    ``sympy.factor_list`` took most of the time of a document of 40 points)."""
    if not all(c.is_rational for c in reals):
        return None
    return _power_of_linear(tuple(c.fraction for c in reals))


@functools.lru_cache(maxsize=8192)
def _power_of_linear(cs: tuple) -> tuple[Fraction, tuple[int, int], int] | None:
    cs = list(cs)
    while cs and cs[-1] == 0:
        cs.pop()
    k = len(cs) - 1
    if k < 2:
        return None
    lead = cs[k]
    r = -cs[k - 1] / (k * lead)
    if r == 0 or any(cs[j] != lead * math.comb(k, j) * (-r) ** (k - j) for j in range(k + 1)):
        return None
    a, b = r.denominator, -r.numerator  # u - r = (a·u + b) / a
    return lead / Fraction(a) ** k, (b, a), k
