"""Checking a claimed number or formula against the exact construction.

A student who derived N_{4,2} by hand, a teacher grading a worksheet, an author
checking a printed table: each names a quantity of a construction by an id and
gives a claim; :func:`check` returns a :class:`Check` with a verdict, the exact
value or form, where the claim differs, and -- when a wrong printed value is
reproduced by a rounded intermediate -- which one.

**Ids** (the scheme of the thesis transcription ``symnurbs/data/thesis_printed.json``;
indices are 0-based as in the thesis; ``[param]`` is optional and names the
parametrization, ``uniform``, ``chord`` or ``centripetal``, default: the
construction's own)::

    Q[i].x   data.Q[i].x     data point coordinate (.x .y .z)
    H[param][i]              parameter h_i (Def. 10-12)
    U[param][i]              knot u_i (Def. 7-9)
    T.x                      centroid coordinate (eq. (13))
    w[i]                     weight w_i (Def. 13)
    w[i].formula             the weight's formula sqrt(sqrt((T.x-x_i)^2+(T.y-y_i)^2)) written out
    N[i,k]@[a,b]             basis function N_{i,k} on the spans covering [a,b] (eq. (1)-(2))
    R[i,p]@[a,b]             rational basis function R_{i,p} there (eq. (3)), p = degree
    R[i,p]@[a,b].num.u^k     one coefficient of its numerator w_i N_{i,p} (.den.u^k: denominator)
    matrix[param][r][c]      collocation matrix entry R_{c,p}(h_r) (row r = parameter index,
                             column c = basis index), as in section 3.5
    P[param][i].x            control point coordinate (Table 1)
    x(u)@[a,b]               coordinate function x(u) (y(u), z(u)) on a span (eq. (20)-(21))
    x(u)@[a,b].u^k           coefficient of u^k of its numerator Σ N_i w_i P_i (.den.u^k:
                             of its denominator Σ N_i w_i, the thesis's normalisation)

A span ``[a,b]`` must start and end at knots (``@2`` names the third nonempty
span by index instead, for irrational knots).

**Verdicts.**  A number printed with k decimals is ``exact``, ``correctly
rounded`` (|exact - printed| <= 1/2·10^-k), a ``last-digit slip`` (within
10^-k, e.g. truncated) or ``wrong``, decided from exact values or rigorous
interval enclosures, never from floats.  ``decimals`` gives the precision of the
context when trailing zeros were dropped (the thesis prints 1,3 for 1.30): a
number is then read with max(its own decimals, decimals).  A formula without
printed decimals is ``exact`` (equal to the exact one) or ``wrong``, with the
spans and coefficients where it differs and the correct form.  A formula with
printed decimals (the R_{i,3} of section 3.4, x(u) of (20)) is compared
coefficient by coefficient in the thesis's normalisation, with a verdict per
printed number; its verdict is the worst of them.

>>> c = check("N[4,2]@[1/3,1/2]", "-36u^2-30u-11/2")
>>> c.verdict, c.computed
('wrong', '-36u^2 + 30u - 11/2')
>>> check("w[8]", "2,21").verdict
'last-digit slip'
>>> check("U[4]", "1/6").verdict
'exact'
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field, replace
from fractions import Fraction
from functools import lru_cache
from importlib import resources
from typing import Callable, Iterable, Sequence

import sympy

from . import thesis
from ._interval import Interval, PrecisionTooLow
from .basis import U, basis_functions
from .compare import compare
from .curve import Curve, interpolate
from .errors import CertificationError, FormulaSyntaxError, QuantityError, SymnurbsError
from .formula import Formula, Neg, Node, Number, Power, Product, Sum, Var, parse
from .numbers import Real, enclose_expr, to_fraction, to_sympy
from .parametrization import PARAMETRIZATIONS
from .points import as_points
from .weights import centroid

__all__ = [
    "VERDICTS",
    "Construction",
    "Alternative",
    "Quantity",
    "Coefficient",
    "Check",
    "quantity",
    "quantity_ids",
    "check",
    "judge_number",
    "round_decimals",
    "thesis_alternatives",
    "rounded_alternatives",
    "printed_values",
]

EXACT, ROUNDED, SLIP, WRONG, UNDEFINED = "exact", "correctly rounded", "last-digit slip", "wrong", "undefined"
#: The verdicts, from best to worst (``undefined``: the thesis never defines the quantity).
VERDICTS = (EXACT, ROUNDED, SLIP, WRONG, UNDEFINED)
_RANK = {v: i for i, v in enumerate(VERDICTS)}
_AXES = "xyz"


def _worst(verdicts: Iterable[str]) -> str:
    return max(verdicts, key=_RANK.__getitem__, default=EXACT)


# -- constructions ---------------------------------------------------------------


@dataclass(frozen=True)
class Construction:
    """What the quantities are quantities *of*: data points and the methods of
    chapter 2, as for :func:`symnurbs.interpolate`.

    ``parameter_values`` replaces the parameter vector of a named
    parametrization (``(("chord", (0, 11/100, ...)),)``) -- the thesis's rounded
    (16)-(17); ``centroid`` replaces T for T and the weights' values w_i
    (not for the curve, whose weights stay those of ``weights``).
    """

    points: tuple[tuple[Fraction, ...], ...]
    degree: int = 3
    parametrization: str = "uniform"
    knots: str | tuple = "uniform"
    weights: str | tuple = "centroid"
    parameter_values: tuple[tuple[str, tuple[Fraction, ...]], ...] = ()
    centroid: tuple[Fraction, ...] | None = None

    @classmethod
    def of(cls, points, degree: int = 3, parametrization="uniform", knots="uniform", weights="centroid"):
        """A construction from user data (numbers or strings such as ``"7/2"``);
        explicit parametrizations, knots or weights are sequences of numbers."""
        qs = as_points(points)
        values = ()
        if not isinstance(parametrization, str):
            values = (("explicit", tuple(to_fraction(h, what="parameter") for h in parametrization)),)
            parametrization = "explicit"
        if not isinstance(knots, str):
            knots = tuple(to_fraction(u, what="knot") for u in knots)
        if not isinstance(weights, str):
            weights = tuple(to_fraction(w, what="weight") for w in weights)
        construction = cls(qs, degree, parametrization, knots, weights, values)
        construction.curve()  # bad data fails here, with the core's message
        return construction

    @classmethod
    def thesis(cls) -> Construction:
        """The example of chapter 3: nine points, degree 3, uniform knots, centroid
        weights; the uniform parametrization unless an id names another."""
        return cls(thesis.POINTS, thesis.DEGREE)

    def evolve(self, **changes) -> Construction:
        return replace(self, **changes)

    def curve(self, parametrization: str | None = None) -> Curve:
        """The curve of one parametrization (default: this construction's); cached."""
        return _curve(self, parametrization or self.parametrization)

    def names(self) -> tuple[str, ...]:
        own = dict(self.parameter_values)
        return tuple(dict.fromkeys((self.parametrization, *PARAMETRIZATIONS, *own)))


@lru_cache(maxsize=64)
def _curve(construction: Construction, name: str) -> Curve:
    values = dict(construction.parameter_values)
    if name in values:
        parametrization = list(values[name])
    elif name in PARAMETRIZATIONS:
        parametrization = name
    else:
        raise QuantityError(
            f"unknown parametrization {name!r} in the id; expected one of {', '.join(construction.names())}"
        )
    weights = construction.weights if isinstance(construction.weights, str) else list(construction.weights)
    knots = construction.knots if isinstance(construction.knots, str) else list(construction.knots)
    return interpolate(construction.points, construction.degree, parametrization=parametrization,
                       knots=knots, weights=weights)


@dataclass(frozen=True)
class Alternative:
    """A construction with a rounded intermediate, what it means in words, and
    the quantities it can explain: their names (``"w"``, ``"R"``, ``"matrix"``,
    ``"P"``, ``"x(u)"``, ...) and, if not all, their parametrizations.  An
    alternative never explains the intermediate it replaces (the rounded
    weights do not "explain" a printed weight)."""

    label: str
    construction: Construction
    affects: frozenset[str]
    parametrizations: frozenset[str] | None = None

    def applies(self, name: str, parametrization: str) -> bool:
        return name in self.affects and (self.parametrizations is None or parametrization in self.parametrizations)


_DOWNSTREAM_OF_WEIGHTS = frozenset({"R", "matrix", "P", "x(u)"})
_DOWNSTREAM_OF_PARAMETERS = frozenset({"matrix", "P", "x(u)", "U", "N", "R"})


def _decimal_tuple(values: Sequence[str]) -> tuple[Fraction, ...]:
    return tuple(Fraction(v) for v in values)


@lru_cache(maxsize=1)
def printed_values() -> dict[str, str]:
    """The printed value of every item of the thesis transcription, by id."""
    return {item["id"]: item["printed"] for item in load_transcription()["items"]}


@lru_cache(maxsize=1)
def load_transcription() -> dict:
    """``symnurbs/data/thesis_printed.json``: every number and formula the thesis prints."""
    text = resources.files("symnurbs").joinpath("data/thesis_printed.json").read_text(encoding="utf-8")
    return json.loads(text)


def thesis_alternatives() -> tuple[Alternative, ...]:
    """The thesis's own rounded intermediates, as printed: T of 3.4, the weights of
    3.4, the parameters (16)-(17), and weights and parameters together."""
    printed = printed_values()
    base = Construction.thesis()
    t = (Fraction(printed["T.x"]), Fraction(printed["T.y"]))
    ws = _decimal_tuple([printed[f"w[{i}]"] for i in range(len(base.points))])
    hs = tuple(
        (name, _decimal_tuple([printed[f"H[{name}][{i}]"] for i in range(len(base.points))]))
        for name in ("chord", "centripetal")
    )
    shown_t = f"[{printed['T.x']}; {printed['T.y']}]"
    rounded_h = frozenset(name for name, _ in hs)
    return (
        Alternative(f"T as printed in 3.4 ({shown_t})", base.evolve(centroid=t), frozenset({"w"})),
        Alternative("the weights as printed in 3.4", base.evolve(weights=ws), _DOWNSTREAM_OF_WEIGHTS),
        Alternative("the parameters as printed in (16)–(17)", base.evolve(parameter_values=hs),
                    _DOWNSTREAM_OF_PARAMETERS, rounded_h),
        Alternative("the weights of 3.4 and the parameters of (16)–(17) as printed",
                    base.evolve(weights=ws, parameter_values=hs), _DOWNSTREAM_OF_WEIGHTS, rounded_h),
    )


def rounded_alternatives(construction: Construction, decimals: int) -> tuple[Alternative, ...]:
    """Intermediates rounded to ``decimals`` decimals: T, the weights, the
    parameters, and weights with parameters."""
    curve = construction.curve()
    k = decimals
    t = tuple(_round_fraction(Fraction(c.p, c.q), k) for c in curve.centroid)
    ws = tuple(Fraction(round_decimals(Real.from_expr(w), k)) for w in curve.weights)
    hs = []
    for name in construction.names():
        try:
            params = construction.curve(name).parameters
        except SymnurbsError:
            continue
        if not all(h.is_Rational for h in params):
            hs.append((name, tuple(Fraction(round_decimals(Real.from_expr(h), k)) for h in params)))
    hs = tuple(hs)
    out = []
    if curve.weighting == "centroid" and t != tuple(Fraction(c.p, c.q) for c in curve.centroid):
        out.append(Alternative(f"T rounded to {k} decimals", construction.evolve(centroid=t), frozenset({"w"})))
    if not all(w.is_Rational for w in curve.weights):
        out.append(Alternative(f"the weights rounded to {k} decimals", construction.evolve(weights=ws),
                               _DOWNSTREAM_OF_WEIGHTS))
    if hs:
        names = frozenset(name for name, _ in hs)
        out.append(Alternative(f"the parameters rounded to {k} decimals", construction.evolve(parameter_values=hs),
                               _DOWNSTREAM_OF_PARAMETERS, names))
        out.append(Alternative(f"the weights and the parameters rounded to {k} decimals",
                               construction.evolve(weights=ws, parameter_values=hs), _DOWNSTREAM_OF_WEIGHTS, names))
    return tuple(out)


# -- exact numbers: signs, rounding, affine maps ------------------------------------


def _as_real(value) -> Real:
    if isinstance(value, Real):
        return value
    if isinstance(value, (int, Fraction)):
        return Real.rational(value)
    return Real.from_expr(sympy.sympify(value))


#: Working precisions, in bits, for every enclosure: one fixed sequence, so that a
#: certified curve computes its construction once per precision for all checks.
_PRECISIONS = tuple(128 << k for k in range(8))


def _enclosures(x: Real):
    for prec in _PRECISIONS:
        try:
            yield x.enclosure(prec)
        except PrecisionTooLow:
            continue


def _sign(x: Real) -> int:
    """-1, 0 or +1, decided rigorously (intervals, then the exact value)."""
    if x.fraction is not None:
        return (x.fraction > 0) - (x.fraction < 0)
    if x.is_zero():
        return 0
    for i, interval in enumerate(_enclosures(x)):
        sign = interval.sign()
        if sign is not None:
            return sign
        if i == 2 and x.is_exact:
            break
    exact = x.exact
    if exact is not None and (sympy.expand(exact) == 0 or exact.equals(0)):
        return 0
    raise CertificationError(f"cannot decide the sign of {x!r}")


def _is_rational(c) -> bool:
    return isinstance(c, (int, Fraction)) or getattr(c, "is_Rational", False)


def _as_fraction(c) -> Fraction:
    return Fraction(c) if isinstance(c, (int, Fraction)) else Fraction(int(c.p), int(c.q))


def _enclose_constant(c, prec: int) -> Interval:
    if _is_rational(c):
        return Interval.enclose(_as_fraction(c), prec)
    return enclose_expr(c, prec)


def _sympy_constant(c) -> sympy.Expr:
    return to_sympy(c) if isinstance(c, (int, Fraction)) else c


def _affine(e: Real, a, b) -> Real:
    """(e - b) / a for exact constants a != 0 and b (Fractions or SymPy numbers)."""
    if e.fraction is not None and _is_rational(a) and _is_rational(b):
        return Real.rational((e.fraction - _as_fraction(b)) / _as_fraction(a))
    exact = (lambda: (e.exact - _sympy_constant(b)) / _sympy_constant(a)) if e.is_exact else None

    def enclose(prec):
        return (e.enclosure(prec) - _enclose_constant(b, prec)) / _enclose_constant(a, prec)

    return Real(exact_fn=exact, enclose=enclose)


def _combination(terms: Sequence[tuple]) -> Real:
    """Σ c·x for exact constants c (Fractions or SymPy numbers) and Reals x."""
    if all(_is_rational(c) and x.fraction is not None for c, x in terms):
        return Real.rational(sum((_as_fraction(c) * x.fraction for c, x in terms), Fraction(0)))
    exact = None
    if all(x.is_exact for _, x in terms):
        exact = lambda: sympy.Add(*[_sympy_constant(c) * x.exact for c, x in terms])  # noqa: E731

    def enclose(prec):
        total = Interval.enclose(0, prec)
        for c, x in terms:
            if c:
                total = total + _enclose_constant(c, prec) * x.enclosure(prec)
        return total

    return Real(exact_fn=exact, enclose=enclose)


def _difference(a: Real, b) -> Real:
    return _combination([(1, a), (-1, _as_real(b))])


def _round_fraction(x: Fraction, k: int) -> Fraction:
    return Fraction(round(x * 10**k), 10**k)  # half to even, exactly


def _fixed(x: Fraction, k: int) -> str:
    """A multiple of 10^-k written with exactly k decimals."""
    scaled = x * 10**k
    assert scaled.denominator == 1
    n = int(scaled)
    sign = "-" if n < 0 else ""
    digits = str(abs(n)).rjust(k + 1, "0")
    return sign + (digits[:-k] + "." + digits[-k:] if k else digits)


def round_decimals(value, decimals: int) -> str:
    """``value`` correctly rounded to ``decimals`` decimals (half to even), every
    digit proven.

    >>> round_decimals(sympy.sqrt(2), 3), round_decimals(Fraction(1, 8), 2)
    ('1.414', '0.12')
    """
    x = _as_real(value)
    if x.fraction is not None:
        return _fixed(_round_fraction(x.fraction, decimals), decimals)
    for interval in _enclosures(x):
        lo, hi = _round_fraction(interval.lo, decimals), _round_fraction(interval.hi, decimals)
        if lo == hi:
            return _fixed(lo, decimals)
    raise CertificationError(f"cannot round {x!r} to {decimals} decimals: it is too close to a rounding tie")


def _truncate(x: Real, k: int) -> Fraction | None:
    """x cut (towards zero) to k decimals, or None if that cannot be decided."""
    scale = 10**k
    cut = lambda q: Fraction(int(q * scale), scale)  # noqa: E731  int() truncates towards zero
    if x.fraction is not None:
        return cut(x.fraction)
    for interval in _enclosures(x):
        if cut(interval.lo) == cut(interval.hi):
            return cut(interval.lo)
    return None


def _classify(x: Real, printed: Fraction, k: int) -> str:
    """The verdict of ``printed`` (k decimals) for the exact value x."""
    step = Fraction(1, 10**k)
    half = step / 2
    if x.fraction is not None:
        diff = abs(x.fraction - printed)
        return EXACT if diff == 0 else ROUNDED if diff <= half else SLIP if diff <= step else WRONG
    for interval in _enclosures(x):
        lo, hi = interval.lo - printed, interval.hi - printed
        low = lo if lo > 0 else -hi if hi < 0 else Fraction(0)
        high = max(abs(lo), abs(hi))
        if high <= half:
            return ROUNDED
        if low > half and high <= step:
            return SLIP
        if low > step:
            return WRONG
    raise CertificationError(f"cannot decide how {printed} compares with {x!r}: it is too close to a boundary")


def judge_number(value, printed: str | Fraction, decimals: int | None = None) -> str:
    """The verdict of a printed number for an exact ``value`` (a :class:`Real`, a
    SymPy number or a Fraction).  ``printed`` is text such as ``"2,53"``; its
    decimals count, or ``decimals`` if that is larger.

    >>> judge_number(sympy.Rational(1, 8), "0.125"), judge_number(sympy.sqrt(2), "1.41")
    ('exact', 'correctly rounded')
    >>> judge_number(sympy.sqrt(2), "1.42"), judge_number(sympy.sqrt(2), "1,40")
    ('last-digit slip', 'wrong')
    """
    if isinstance(printed, Fraction):
        number, k = printed, 0
    else:
        literal = _single_number(parse(printed))
        if literal is None:
            raise FormulaSyntaxError(f"expected one printed number, got {printed!r}")
        number, k = literal
    return _classify(_as_real(value), number, max(k, decimals or 0))


def _single_number(formula: Formula) -> tuple[Fraction, int] | None:
    """(signed value, decimals) if the formula is one printed number."""
    node, sign = formula.tree, 1
    while isinstance(node, Neg):
        node, sign = node.operand, -sign
    if isinstance(node, Number):
        return sign * node.value, node.decimals
    return None


# -- quantities --------------------------------------------------------------------


@dataclass(frozen=True)
class Piece:
    """One nonempty span of a piecewise quantity: numerator and denominator
    coefficients (ascending powers of u; denominator ``(1,)`` for a polynomial).
    ``scale``·``shape`` is a known factorisation of the numerator (R_{i,p}:
    w_i times the rational N_{i,p}), used when a printed number multiplies a
    whole polynomial."""

    span: tuple[sympy.Expr, sympy.Expr]
    closed: bool
    numerator: tuple[Real, ...]
    denominator: tuple[Real, ...]
    scale: Real | None = None
    shape: tuple[Fraction, ...] | None = None


@dataclass(frozen=True)
class Quantity:
    """A named quantity of a construction: a number (``value``), a piecewise
    function (``pieces``), or the written-out weight formula."""

    id: str
    kind: str  # "number" | "function" | "weight formula"
    description: str
    value: Real | None = None
    pieces: tuple[Piece, ...] = ()
    family: Callable | None = None  # for functions: () -> ((id, Piece), ...) a misplaced claim may be
    context: dict = field(default_factory=dict)
    show_exact: bool = True  # print the exact SymPy form (false where it is a page long)

    def text(self) -> str:
        """The value: exact where rational, else a certified decimal (15 decimals);
        for a function its exact form on each span."""
        if self.value is not None:
            return str(self.value.fraction) if self.value.fraction is not None else round_decimals(self.value, 15)
        return _correct_form(self.pieces)

    def exact_text(self) -> str | None:
        """The exact SymPy value of a number, where it is short enough to read."""
        return None if self.value is None else _exact_text(self.value, self.show_exact)


_NAME = re.compile(r"^(?P<name>data\.Q|Q|H|U|T|w|N|R|matrix|P|[xyz]\(u\))(?:\[(?P<param>[A-Za-z_]+)\])?(?P<rest>.*)$")
_RATIONAL = r"-?\d+(?:/\d+)?"
_SPAN = rf"@(?:\[(?P<a>{_RATIONAL}),(?P<b>{_RATIONAL})\]|(?P<s>\d+))"
_COEFF = r"(?:\.(?P<part>num|den))?\.u\^(?P<k>\d+)"
_FORMS = {
    "Q": re.compile(r"^\[(?P<i>\d+)\]\.(?P<c>[xyz])$"),
    "H": re.compile(r"^\[(?P<i>\d+)\]$"),
    "U": re.compile(r"^\[(?P<i>\d+)\]$"),
    "T": re.compile(r"^\.(?P<c>[xyz])$"),
    "w": re.compile(r"^\[(?P<i>\d+)\](?P<formula>\.formula)?$"),
    "N": re.compile(rf"^\[(?P<i>\d+),(?P<k>\d+)\]{_SPAN}$"),
    "R": re.compile(rf"^\[(?P<i>\d+),(?P<p>\d+)\]{_SPAN}(?:\.(?P<part>num|den)\.u\^(?P<e>\d+))?$"),
    "matrix": re.compile(r"^\[(?P<r>\d+)\]\[(?P<c>\d+)\]$"),
    "P": re.compile(r"^\[(?P<i>\d+)\]\.(?P<c>[xyz])$"),
    "x(u)": re.compile(rf"^{_SPAN}(?:{_COEFF})?$"),
}


def quantity(qid: str, construction: Construction | None = None) -> Quantity:
    """Look a quantity up by its id (see the module docstring for the scheme).

    >>> quantity("U[4]").value
    Real(1/6)
    >>> quantity("N[5,2]@[1/3,1/2]").pieces[0].numerator
    (Real(2), Real(-12), Real(18))
    """
    construction = construction or Construction.thesis()
    text = qid.replace(" ", "")
    match = _NAME.match(text)
    if not match:
        raise QuantityError(f"unknown quantity id {qid!r}; ids look like N[4,2]@[1/3,1/2], w[8], "
                            "matrix[chord][4][6], P[uniform][1].y or y(u)@[1/3,1/2].u^2")
    name = match["name"]
    key = "Q" if name == "data.Q" else "x(u)" if name.endswith("(u)") else name
    form = _FORMS[key].match(match["rest"])
    if not form:
        raise QuantityError(f"malformed quantity id {qid!r}: after {name} expected {_EXPECTED[key]}")
    curve = construction.curve(match["param"])
    label = "" if match["param"] is None else f", {match['param']} parametrization"
    g = {k: v for k, v in form.groupdict().items() if v is not None}
    return _LOOKUP[key](qid, construction, curve, g, label, name)


_EXPECTED = {
    "Q": "[i].x", "H": "[i]", "U": "[i]", "T": ".x", "w": "[i] or [i].formula", "N": "[i,k]@[a,b]",
    "R": "[i,p]@[a,b] (optionally .num.u^k or .den.u^k)", "matrix": "[row][column]", "P": "[i].x",
    "x(u)": "@[a,b] (optionally .u^k or .den.u^k)",
}


def _index(value: str, size: int, what: str, qid: str) -> int:
    i = int(value)
    if not 0 <= i < size:
        raise QuantityError(f"{qid}: {what} {i} is out of range 0..{size - 1}")
    return i


def _axis(c: str, curve: Curve, qid: str) -> int:
    d = _AXES.index(c)
    if d >= curve.dimension:
        raise QuantityError(f"{qid}: the data are {curve.dimension}-dimensional, there is no .{c}")
    return d


def _q_point(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.points), "point index", qid)
    d = _axis(g["c"], curve, qid)
    return Quantity(qid, "number", f"{g['c']}-coordinate of the data point Q_{i}", _as_real(curve.points[i][d]))


def _q_parameter(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.parameters), "parameter index", qid)
    return Quantity(qid, "number", f"parameter h_{i} ({curve.parametrization} parametrization)",
                    _as_real(curve.parameters[i]))


def _q_knot(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.knots), "knot index", qid)
    return Quantity(qid, "number", f"knot u_{i} ({curve.knot_vector} knot vector{label})", _as_real(curve.knots[i]))


def _centroid(construction: Construction, curve: Curve) -> tuple[Fraction, ...]:
    if construction.centroid is not None:
        return construction.centroid
    return centroid(as_points(curve.points))


def _q_centroid(qid, construction, curve, g, label, name):
    d = _axis(g["c"], curve, qid)
    return Quantity(qid, "number", f"{g['c']}-coordinate of the centroid T (eq. (13))",
                    Real.rational(_centroid(construction, curve)[d]))


def _weight_expr(point, t) -> sympy.Expr:
    """sqrt(|Q_i T|) = (|Q_i T|^2)^(1/4), Def. 13."""
    squared = sum(((to_sympy(Fraction(c)) - to_sympy(Fraction(s))) ** 2 for c, s in zip(point, t)), sympy.S.Zero)
    return sympy.Pow(squared, sympy.Rational(1, 4))


def _q_weight(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.points), "weight index", qid)
    if construction.centroid is not None or curve.weighting == "centroid":
        value = Real.from_expr(_weight_expr(as_points(curve.points)[i], _centroid(construction, curve)))
    else:
        value = Real.from_expr(curve.weights[i])
    if g.get("formula"):
        if curve.weighting != "centroid":
            raise QuantityError(f"{qid}: the weights are {curve.weighting}, not centroid weights")
        context = {"index": i, "points": as_points(curve.points), "centroid": _centroid(construction, curve)}
        return Quantity(qid, "weight formula", f"formula sqrt(|Q_{i}T|) of the centroid weight w_{i} (eq. (14))",
                        value, context=context)
    return Quantity(qid, "number", f"weight w_{i} ({curve.weighting} weights, Def. 13)", value)


def _q_matrix(qid, construction, curve, g, label, name):
    size = len(curve.points)
    r = _index(g["r"], size, "row", qid)
    c = _index(g["c"], size, "column", qid)
    return Quantity(
        qid, "number",
        f"collocation matrix entry R_{{{c},{curve.degree}}}(h_{r}), {curve.parametrization} parametrization",
        curve.rational_matrix[r][c], show_exact=False,
    )


def _q_control(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.points), "control point index", qid)
    d = _axis(g["c"], curve, qid)
    return Quantity(qid, "number", f"{g['c']}-coordinate of the control point P_{i}, "
                    f"{curve.parametrization} parametrization", curve.control_points[i][d], show_exact=False)


def _spans(curve: Curve, g: dict, qid: str) -> list[int]:
    """Indices of the nonempty spans covering [a, b] (or the one span @s)."""
    spans = curve.spans
    if "s" in g:
        return [_index(g["s"], len(spans), "span index", qid)]
    a, b = (Fraction(g[x]) for x in "ab")
    if a >= b:
        raise QuantityError(f"{qid}: the span [{a}, {b}] is empty")
    starts = [s for s, (lo, _) in enumerate(spans) if _equal(lo, a)]
    ends = [s for s, (_, hi) in enumerate(spans) if _equal(hi, b)]
    if not starts or not ends:
        knots = ", ".join(str(u) for u in dict.fromkeys(curve.knots))
        raise QuantityError(f"{qid}: [{a}, {b}] does not start and end at knots; the knots are {knots}")
    return list(range(starts[0], ends[0] + 1))


def _equal(knot: sympy.Expr, value: Fraction) -> bool:
    if knot.is_Rational:
        return Fraction(int(knot.p), int(knot.q)) == value
    return compare(knot, to_sympy(value)) == 0


@lru_cache(maxsize=32)
def _basis_pieces(knots: tuple, degree: int) -> tuple[tuple[Piece, ...], ...]:
    """Per basis function N_{i,degree}, its piece on every nonempty span."""
    functions = basis_functions(knots, degree)
    one = (Real.rational(1),)
    out = []
    for f in functions:
        last = len(f.pieces) - 1
        out.append(tuple(Piece(span, s == last, tuple(_as_real(c) for c in coefficients), one)
                         for s, (span, coefficients) in enumerate(f.pieces)))
    return tuple(out)


def _q_basis(qid, construction, curve, g, label, name):
    i, k = int(g["i"]), int(g["k"])
    if k > curve.degree:
        raise QuantityError(f"{qid}: degree {k} is above the curve's degree {curve.degree}")
    table = _basis_pieces(curve.knots, k)
    i = _index(str(i), len(table), f"index of N_{{i,{k}}}", qid)
    pieces = tuple(table[i][s] for s in _spans(curve, g, qid))

    def family():
        return tuple((f"N[{j},{k}]@{_span_id(piece.span)}", piece) for j, row in enumerate(table) for piece in row)

    return Quantity(qid, "function", f"B-spline basis function N_{{{i},{k}}}", pieces=pieces, family=family)


@lru_cache(maxsize=32)
def _basis(knots: tuple, degree: int):
    return basis_functions(knots, degree)


def _span_id(span) -> str:
    return f"[{span[0]},{span[1]}]"


def _q_rational(qid, construction, curve, g, label, name):
    i, p = int(g["i"]), int(g["p"])
    if p != curve.degree:
        raise QuantityError(f"{qid}: R_{{i,p}} is defined for the curve's degree p = {curve.degree}, got {p}")
    size = len(curve.points)
    i = _index(str(i), size, "index of R_{i,p}", qid)
    functions = _basis(curve.knots, p)
    weight = _as_real(curve.weights[i])
    coordinates = curve.coordinates()
    last = len(curve.spans) - 1
    pieces = []
    for s in _spans(curve, g, qid):
        (a, b), shape = functions[i].pieces[s]
        numerator = tuple(_as_real(curve.weights[i] * c) for c in shape)
        rational_shape = tuple(Fraction(int(c.p), int(c.q)) for c in shape) if all(c.is_Rational for c in shape) else None
        pieces.append(Piece((a, b), s == last, numerator, coordinates[s].denominator, weight, rational_shape))
    description = f"rational basis function R_{{{i},{p}}} (numerator w_{i}·N_{{{i},{p}}}, denominator Σ_j w_j N_{{j,{p}}})"
    quantity_ = Quantity(qid, "function", description, pieces=tuple(pieces))
    return _coefficient_of(quantity_, g, qid)


def _q_coordinate(qid, construction, curve, g, label, name):
    d = _axis(name[0], curve, qid)
    coordinates = curve.coordinates()
    last = len(curve.spans) - 1
    pieces = tuple(
        Piece(coordinates[s].span, s == last, coordinates[s].numerators[d], coordinates[s].denominator)
        for s in _spans(curve, g, qid)
    )
    description = (f"coordinate function {name} of the curve ({curve.parametrization} parametrization, "
                   f"{curve.knot_vector} knots), numerator Σ N_i w_i P_i.{name[0]}, denominator Σ N_i w_i")
    if "k" in g:
        g = {**g, "e": g["k"], "part": g.get("part", "num")}
    return _coefficient_of(Quantity(qid, "function", description, pieces=pieces), g, qid)


def _coefficient_of(q: Quantity, g: dict, qid: str) -> Quantity:
    if "e" not in g:
        return q
    if len(q.pieces) != 1:
        raise QuantityError(f"{qid}: a coefficient needs a single span, [a, b] covers {len(q.pieces)}")
    piece, e = q.pieces[0], int(g["e"])
    coefficients = piece.numerator if g["part"] == "num" else piece.denominator
    value = coefficients[e] if e < len(coefficients) else Real.rational(0)
    part = "numerator" if g["part"] == "num" else "denominator"
    return Quantity(qid, "number", f"coefficient of u^{e} in the {part} of the {q.description} "
                    f"on {_show_span(piece)}", value, show_exact=False)


_LOOKUP = {
    "Q": _q_point, "H": _q_parameter, "U": _q_knot, "T": _q_centroid, "w": _q_weight, "N": _q_basis,
    "R": _q_rational, "matrix": _q_matrix, "P": _q_control, "x(u)": _q_coordinate,
}


def quantity_ids(construction: Construction | None = None, parametrization: str | None = None) -> list[str]:
    """Every id of the scheme for one construction (one parametrization)."""
    construction = construction or Construction.thesis()
    curve = construction.curve(parametrization)
    n, p, dim = len(curve.points) - 1, curve.degree, curve.dimension
    tag = "" if parametrization is None else f"[{parametrization}]"
    spans = [_span_id(s) for s in curve.spans] if all(u.is_Rational for u in curve.knots) \
        else [str(s) for s in range(len(curve.spans))]
    ids = [f"Q[{i}].{c}" for i in range(n + 1) for c in _AXES[:dim]]
    ids += [f"H{tag}[{i}]" for i in range(n + 1)] + [f"U{tag}[{i}]" for i in range(len(curve.knots))]
    ids += [f"T.{c}" for c in _AXES[:dim]] + [f"w[{i}]" for i in range(n + 1)]
    ids += [f"N{tag}[{i},{k}]@{s}" for k in range(p + 1) for i in range(len(curve.knots) - k - 1) for s in spans]
    ids += [f"R{tag}[{i},{p}]@{s}" for i in range(n + 1) for s in spans]
    ids += [f"matrix{tag}[{r}][{c}]" for r in range(n + 1) for c in range(n + 1)]
    ids += [f"P{tag}[{i}].{c}" for i in range(n + 1) for c in _AXES[:dim]]
    ids += [f"{c}(u){tag}@{s}" for c in _AXES[:dim] for s in spans]
    return ids


# -- checks ------------------------------------------------------------------------


@dataclass(frozen=True)
class Coefficient:
    """One printed number inside a formula (or the number itself), judged."""

    where: str  # "numerator u^2 on ⟨1/3, 1/2)", "value", ...
    printed: str
    computed: Real | None
    decimals: int
    verdict: str
    correction: str | None = None
    explanations: tuple[str, ...] = ()
    position: int | None = None  # where the number stands in the claim

    def computed_text(self) -> str:
        if self.computed is None:
            return "—"
        return _decimal_text(self.computed, self.decimals + 3)


@dataclass(frozen=True)
class Check:
    """The outcome of checking one claim against one quantity."""

    id: str
    quantity: str
    claim: str
    verdict: str
    computed: str  # the exact value or form (certified decimals where irrational)
    correction: str | None = None  # what should have been printed
    exact: str | None = None
    differences: tuple[str, ...] = ()
    coefficients: tuple[Coefficient, ...] = ()
    explanations: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {
            "id": self.id, "quantity": self.quantity, "claim": self.claim, "verdict": self.verdict,
            "computed": self.computed, "correction": self.correction, "exact": self.exact,
            "differences": list(self.differences),
            "coefficients": [
                {"where": c.where, "printed": c.printed, "computed": c.computed_text(), "decimals": c.decimals,
                 "verdict": c.verdict, "correction": c.correction, "explanations": list(c.explanations)}
                for c in self.coefficients
            ],
            "explanations": list(self.explanations),
        }

    def __str__(self) -> str:
        lines = [f"{self.id}: {self.quantity}", f"  claimed:  {self.claim}", f"  exact:    {self.computed}"]
        if self.exact and self.exact != self.computed and len(self.exact) <= 120:
            lines.append(f"            = {self.exact}")
        lines.append(f"  verdict:  {self.verdict}")
        if self.correction and self.verdict not in (EXACT, ROUNDED):
            lines.append(f"  correct:  {self.correction}")
        lines += [f"  - {d}" for d in self.differences]
        for c in self.coefficients:
            if c.where == "value":
                continue
            if c.verdict not in (EXACT, ROUNDED) or len(self.coefficients) > 1:
                lines.append(f"  · {c.where}: printed {c.printed}, exact {c.computed_text()}: {c.verdict}")
                lines += [f"      {e}" for e in c.explanations]
        lines += [f"  ! {e}" for e in self.explanations]
        return "\n".join(lines)


def check(
    qid: str,
    claim: str,
    *,
    construction: Construction | None = None,
    decimals: int | None = None,
    alternatives: Sequence[Alternative] | None = None,
) -> Check:
    """Check ``claim`` (plain math or LaTeX) for the quantity ``qid``.

    ``decimals``: the precision of the context when trailing zeros were dropped
    (the thesis prints its weights to 2 decimals, 1,3 meaning 1.30); integers
    standing alone as coefficients are then read as rounded too.
    ``alternatives``: constructions with rounded intermediates tried when a
    printed number is not correct; default: the thesis's own printed
    intermediates for the thesis, otherwise intermediates rounded to the claim's
    decimals; ``()`` tries none.
    """
    construction = construction or Construction.thesis()
    q = quantity(qid, construction)
    formula = parse(claim)
    result = _judge(q, formula, decimals)
    if result.verdict in (SLIP, WRONG) and q.kind != "weight formula":
        result = _with_slip_kinds(result)
        if alternatives is None:
            alternatives = _default_alternatives(construction, formula, decimals)
        name, param = _name_of(qid)
        tried = [a for a in alternatives if a.applies(name, param or construction.parametrization)]
        result = _explain(result, qid, formula, decimals, tried)
    return result


def _name_of(qid: str) -> tuple[str, str | None]:
    match = _NAME.match(qid.replace(" ", ""))
    name = match["name"]
    return ("Q" if name == "data.Q" else "x(u)" if name.endswith("(u)") else name), match["param"]


def _with_slip_kinds(result: Check) -> Check:
    """Name the typical misprint behind each incorrect printed number: in the
    differences of a number, in the explanations of a number inside a formula."""
    if len(result.coefficients) == 1 and result.coefficients[0].where == "value":
        return replace(result, differences=result.differences + _slip_kinds(result.coefficients[0]))
    coefficients = tuple(replace(c, explanations=c.explanations + _slip_kinds(c)) for c in result.coefficients)
    return replace(result, coefficients=coefficients)


def _slip_kinds(c: Coefficient) -> tuple[str, ...]:
    """Typical misprints of one printed number: truncation instead of rounding,
    a shifted decimal point, two swapped digits, a lost minus sign."""
    if c.verdict not in (SLIP, WRONG) or c.computed is None:
        return ()
    notes = []
    printed = Fraction(c.printed.replace(",", "."))
    if c.verdict == SLIP and printed == _truncate(c.computed, c.decimals):
        notes.append(f"the exact value truncated, not rounded, to {c.decimals} decimals")
    for factor, places in ((Fraction(1, 10), 1), (Fraction(10), -1)):
        k = c.decimals + places
        if printed != 0 and k >= 0 and _classify(c.computed, printed * factor, k) in (EXACT, ROUNDED):
            notes.append(f"the digits of {round_decimals(c.computed, k)} with the decimal point shifted by one place")
    if printed != 0 and _classify(c.computed, -printed, c.decimals) in (EXACT, ROUNDED):
        notes.append("the sign is wrong")
    correct, shown = round_decimals(c.computed, c.decimals), c.printed.replace(",", ".")
    if len(correct) == len(shown) and correct != shown:
        where = [j for j, (x, y) in enumerate(zip(correct, shown)) if x != y]
        if len(where) == 2 and where[1] == where[0] + 1 and correct[where[0]] == shown[where[1]] \
                and correct[where[1]] == shown[where[0]]:
            notes.append(f"two adjacent digits swapped ({shown} for {correct})")
    return tuple(notes)


def _default_alternatives(construction, formula, decimals) -> tuple[Alternative, ...]:
    if construction == Construction.thesis():
        return thesis_alternatives()
    k = max([n.decimals for n in formula.numbers] + [decimals or 0])
    return rounded_alternatives(construction, k) if k else ()


def _judge(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    if q.kind == "number":
        return _judge_number(q, formula, decimals)
    if q.kind == "weight formula":
        return _judge_weight_formula(q, formula, decimals)
    return _judge_function(q, formula, decimals)


def _explain(result: Check, qid, formula, decimals, alternatives) -> Check:
    """Recompute with each rounded intermediate; report those that reproduce
    the printed value (and, if none does, which were tried)."""
    notes = list(result.explanations)
    coefficients = list(result.coefficients)
    single = len(coefficients) == 1 and coefficients[0].where == "value"
    for alternative in alternatives:
        try:
            other = _judge(quantity(qid, alternative.construction), formula, decimals)
        except SymnurbsError:
            continue
        if len(other.coefficients) != len(coefficients):
            continue
        for j, (mine, theirs) in enumerate(zip(coefficients, other.coefficients)):
            if single:
                break
            if mine.verdict in (SLIP, WRONG) and theirs.verdict in (EXACT, ROUNDED):
                how = "exactly" if theirs.verdict == EXACT else f"correctly rounded from {theirs.computed_text()}"
                note = f"reproduced ({how}) with {alternative.label}"
                coefficients[j] = replace(mine, explanations=mine.explanations + (note,))
        if result.verdict in (SLIP, WRONG) and other.verdict in (EXACT, ROUNDED):
            how = "exactly" if other.verdict == EXACT else "correctly rounded"
            notes.append(f"the printed value is reproduced ({how}) with {alternative.label}")
    if result.coefficients and not single:
        bad = [c for c in coefficients if c.verdict in (SLIP, WRONG)]
        unexplained = [c for c in bad if not any(e.startswith("reproduced") for e in c.explanations)]
        if not unexplained and not any("the printed value is reproduced" in n for n in notes):
            notes.append("every incorrect printed number is reproduced by a rounded intermediate (see the numbers)")
    explained = any("reproduced" in n for n in notes) or any(
        e.startswith("reproduced") for c in coefficients for e in c.explanations)
    if alternatives and not explained:
        notes.append("not reproduced with " + ", nor with ".join(a.label for a in alternatives))
    return replace(result, coefficients=tuple(coefficients), explanations=tuple(dict.fromkeys(notes)))


# numbers


def _judge_number(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    if not formula.is_constant:
        raise QuantityError(f"{q.id} is a number, but the claim {formula.text!r} contains u")
    x = q.value
    single = _single_number(formula)
    exact = _exact_text(x, q.show_exact)
    if single is not None:
        number, own = single
        k = max(own, decimals or 0)
        verdict = _classify(x, number, k)
        correction = _styled(round_decimals(x, k), formula.text) if verdict != EXACT else None
        computed = _decimal_text(x, k + 3)
        coefficient = Coefficient("value", formula.text, x, k, verdict, correction, position=1)
        differences = ()
        if own and k > own and verdict in (SLIP, WRONG) and _classify(x, number, own) in (EXACT, ROUNDED):
            differences = (f"read with its own {own} decimal{'s' if own != 1 else ''} it would be correctly "
                           f"rounded; the context prints {k} decimals, dropping trailing zeros",)
        return Check(q.id, q.description, formula.text, verdict, computed, correction, exact,
                     differences=differences, coefficients=(coefficient,))
    claimed = _as_real(formula.expr)
    equal = _sign(_difference(x, claimed)) == 0
    verdict = EXACT if equal else WRONG
    differences = () if equal else (f"the claim's value is {_decimal_text(claimed, 12)}",)
    computed = exact or _decimal_text(x, 15)
    return Check(q.id, q.description, formula.text, verdict, computed, None if equal else computed, exact,
                 differences=differences)


def _exact_text(x: Real, show: bool = True) -> str | None:
    """The exact value as SymPy prints it (rationals always; irrational values
    only where ``show``: a control point's exact form runs to a page)."""
    if x.fraction is not None:
        return str(x.fraction)
    if not show or not x.is_exact:
        return None
    return sympy.sstr(x.exact)


def _decimal_text(x: Real, k: int) -> str:
    if x.fraction is not None and (x.fraction * 10**k).denominator == 1:
        text = _fixed(x.fraction, k)
        return text.rstrip("0").rstrip(".") if "." in text else text
    return round_decimals(x, k)


def _styled(text: str, like: str) -> str:
    """Write ``text`` with a decimal comma if the claim used one."""
    return text.replace(".", ",") if "," in like and "." not in like else text


# the weight formula of Def. 13


def _judge_weight_formula(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    """Is the claim sqrt(|Q_i T|) -- with the exact T (exact), with T rounded to
    the claim's decimals (correctly rounded), or something else (wrong)?"""
    if not formula.is_constant:
        raise QuantityError(f"{q.id} is a number formula, but the claim {formula.text!r} contains u")
    i, points, t = q.context["index"], q.context["points"], q.context["centroid"]
    k = max([n.decimals for n in formula.numbers] + [decimals or 0])
    t_rounded = tuple(_round_fraction(c, k) for c in t)
    claimed = formula.expr
    exact_formula = _weight_expr(points[i], t)
    computed = f"sqrt(sqrt({_squares(points[i], t, None)})) = {_decimal_text(q.value, 6)}"
    if compare(claimed, exact_formula) == 0:
        return Check(q.id, q.description, formula.text, EXACT, computed, exact=sympy.sstr(exact_formula))
    if compare(claimed, _weight_expr(points[i], t_rounded)) == 0:
        note = f"the formula of Def. 13 with T rounded to {k} decimals, T ≐ [{'; '.join(_fixed(c, k) for c in t_rounded)}]"
        return Check(q.id, q.description, formula.text, ROUNDED, computed, exact=sympy.sstr(exact_formula),
                     differences=(note,))
    differences = []
    for j, other in enumerate(points):
        if j != i and compare(claimed, _weight_expr(other, t_rounded)) == 0:
            shown = "; ".join(str(c) for c in other)
            mine = "; ".join(str(c) for c in points[i])
            differences.append(f"it is the formula of w_{j}: it uses Q_{j} = [{shown}] instead of Q_{i} = [{mine}]")
    correction = f"sqrt(sqrt({_squares(points[i], t_rounded, k)}))"
    differences.append(f"the value of the claim is {_decimal_text(_as_real(claimed), 6)}")
    return Check(q.id, q.description, formula.text, WRONG, computed, correction, sympy.sstr(exact_formula),
                 differences=tuple(differences))


def _squares(point, t, k) -> str:
    show = (lambda c: str(c)) if k is None else (lambda c: _fixed(c, k))  # noqa: E731
    return " + ".join(f"({show(s)} - {c})^2" for c, s in zip(point, t))


# piecewise functions


def _judge_function(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    printed = _printed_numbers(formula, decimals)
    if not printed:
        return _judge_exact_function(q, formula)
    return _judge_printed_function(q, formula, printed, decimals)


def _printed_numbers(formula: Formula, decimals: int | None) -> list[Number]:
    """The numbers of the claim that are rounded values: those with a decimal
    separator, and -- when the context has ``decimals`` -- integers standing alone
    as a coefficient of the numerator or the denominator."""
    chosen = {id(n) for n in formula.numbers if n.has_separator}
    if decimals is not None:
        for part in formula.parts():
            if part is not None:
                chosen |= {id(n) for n in _outer_numbers(part, True)}
    return [n for n in formula.numbers if id(n) in chosen]


def _outer_numbers(node: Node, top: bool) -> list[Number]:
    """Numbers standing alone as a coefficient: a term of the part, or a factor of
    a term without division (the 2 of 2(3u-1)^3, not the 3 inside it)."""
    if isinstance(node, Number):
        return [node]
    if isinstance(node, Neg):
        return _outer_numbers(node.operand, top)
    if isinstance(node, Sum):
        return [n for _, t in node.terms for n in _outer_numbers(t, top)] if top else []
    if isinstance(node, Product) and not node.has_division:
        return [n for _, f in node.factors for n in _outer_numbers(f, False)]
    return []


def _poly(expr: sympy.Expr) -> list[sympy.Expr] | None:
    """Ascending coefficients of a polynomial in u, or None (the SymPy path, for
    claims with roots)."""
    try:
        poly = sympy.Poly(sympy.expand(expr), U)
    except sympy.PolynomialError:
        return None
    if any(c.has(U) for c in poly.all_coeffs()):
        return None
    return list(reversed(poly.all_coeffs()))


class _NotPolynomial(Exception):
    """The node divides by an expression in u."""


class _Irrational(Exception):
    """The node has a root or a fractional power: use the SymPy path."""


class _Nonlinear(Exception):
    """A printed number multiplies or divides another printed number."""

    def __init__(self, key):
        super().__init__(key)
        self.key = key


def _linear(node: Node, keys: dict) -> list[dict]:
    """Ascending u-coefficients of ``node``, each an affine form in the printed
    numbers: ``{None: constant, key: slope}`` with exact Fractions.  ``keys`` maps
    ``id(Number)`` to the key of each printed number; other numbers are exact.
    Plain Fraction arithmetic: SymPy is far slower for these small polynomials."""
    if isinstance(node, Number):
        key = keys.get(id(node))
        return [{key: Fraction(1)}] if key is not None else [{None: node.value}]
    if isinstance(node, Neg):
        return [_scale(a, -1) for a in _linear(node.operand, keys)]
    if isinstance(node, Sum):
        out: list[dict] = []
        for sign, term in node.terms:
            p = _linear(term, keys)
            out += [{} for _ in range(len(p) - len(out))]
            out = [_add(out[k], p[k], sign) if k < len(p) else out[k] for k in range(len(out))]
        return out
    if isinstance(node, Product):
        out = [{None: Fraction(1)}]
        for op, factor in node.factors:
            p = _linear(factor, keys)
            out = _multiply(out, p) if op == "*" else _divide(out, p)
        return out
    if isinstance(node, Power):
        exponent = _linear(node.exponent, {})
        if len(exponent) > 1 or set(exponent[0]) - {None}:
            raise _Irrational()
        e = exponent[0].get(None, Fraction(0))
        if e.denominator != 1:
            raise _Irrational()
        base = _linear(node.base, keys)
        if e < 0:
            return _divide([{None: Fraction(1)}], _power_of(base, int(-e)))
        return _power_of(base, int(e))
    if isinstance(node, Var):
        return [{}, {None: Fraction(1)}]
    raise _Irrational()


def _scale(a: dict, c) -> dict:
    return {k: v * c for k, v in a.items() if v * c != 0}


def _add(a: dict, b: dict, sign: int = 1) -> dict:
    out = dict(a)
    for k, v in b.items():
        total = out.get(k, 0) + sign * v
        if total:
            out[k] = total
        else:
            out.pop(k, None)
    return out


def _times(a: dict, b: dict) -> dict:
    sa, sb = set(a) - {None}, set(b) - {None}
    if sa and sb:
        raise _Nonlinear(min(sa | sb))
    ca, cb = a.get(None, 0), b.get(None, 0)
    out = {k: v * cb for k, v in a.items() if k is not None and v * cb}
    out.update({k: v * ca for k, v in b.items() if k is not None and v * ca})
    if ca * cb:
        out[None] = Fraction(ca * cb)
    return out


def _multiply(p: list[dict], q: list[dict]) -> list[dict]:
    out = [{} for _ in range(len(p) + len(q) - 1)]
    for i, a in enumerate(p):
        if not a:
            continue
        for j, b in enumerate(q):
            if b:
                out[i + j] = _add(out[i + j], _times(a, b))
    return out


def _trim(p: list[dict]) -> list[dict]:
    while len(p) > 1 and not p[-1]:
        p = p[:-1]
    return p


def _divide(p: list[dict], q: list[dict]) -> list[dict]:
    q = _trim(q)
    if len(q) > 1:
        raise _NotPolynomial()
    slopes = set(q[0]) - {None}
    if slopes:
        raise _Nonlinear(min(slopes))
    return [_scale(a, 1 / q[0][None]) for a in p]


def _power_of(p: list[dict], e: int) -> list[dict]:
    out = [{None: Fraction(1)}]
    for _ in range(e):
        out = _multiply(out, p)
    return out


def _constants(node: Node) -> list | None:
    """Exact rational coefficients of a claim part without printed numbers, or
    None when it needs SymPy (roots) or is not a polynomial."""
    try:
        return [a.get(None, Fraction(0)) for a in _trim(_linear(node, {}))]
    except (_Irrational, _NotPolynomial):
        return None


def _show_span(piece: Piece) -> str:
    a, b = piece.span
    return f"⟨{a}, {b}{'⟩' if piece.closed else ')'}"


def _judge_exact_function(q: Quantity, formula: Formula) -> Check:
    """A claim without printed decimals: equal as a function on every span?"""
    num_node, den_node = formula.parts()
    cn = _constants(num_node)
    cd = [Fraction(1)] if den_node is None else _constants(den_node)
    if cn is None or cd is None:
        num, den = sympy.fraction(sympy.together(formula.expr))
        cn, cd = _poly(num), _poly(den)
    if cn is None or cd is None:
        raise FormulaSyntaxError(f"the claim {formula.text!r} is not a rational function of u")
    by_message: dict[str, list[str]] = {}
    spans_wrong = []
    for piece in q.pieces:
        diff = _cross(cn, cd, piece)
        if all(_sign(d) == 0 for d in diff):
            continue
        spans_wrong.append(piece)
        by_message.setdefault(_where_differs(cn, cd, piece), []).append(_show_span(piece))
    differences = [f"on {', '.join(spans)}: {message}" for message, spans in by_message.items()]
    verdict = WRONG if spans_wrong else EXACT
    computed = _correct_form(q.pieces)
    if spans_wrong and len(spans_wrong) < len(q.pieces):
        good = [_show_span(p) for p in q.pieces if p not in spans_wrong]
        differences.append(f"equal on {', '.join(good)}")
    if spans_wrong and q.family is not None and any(c != 0 for c in cn):
        twins = [name for name, piece in q.family() if all(_sign(d) == 0 for d in _cross(cn, cd, piece))]
        if twins:
            differences.append("the claim is exactly " + ", ".join(twins))
    return Check(q.id, q.description, formula.text, verdict, computed, None if verdict == EXACT else computed,
                 differences=tuple(differences))


def _cross(cn, cd, piece: Piece) -> list[Real]:
    """Coefficients of claim_num·exact_den − claim_den·exact_num."""
    size = max(len(cn) + len(piece.denominator), len(cd) + len(piece.numerator)) - 1
    out = []
    for k in range(size):
        terms = [(cn[i], piece.denominator[k - i]) for i in range(len(cn)) if 0 <= k - i < len(piece.denominator)]
        terms += [(-cd[i], piece.numerator[k - i]) for i in range(len(cd)) if 0 <= k - i < len(piece.numerator)]
        out.append(_combination(terms))
    return out


def _where_differs(cn, cd, piece: Piece) -> str:
    polynomial = len(piece.denominator) == 1 and len(cd) == 1
    if not polynomial:
        return f"the rational functions differ; exact: {_piece_text(piece)}"
    parts = []
    for k in range(max(len(cn), len(piece.numerator)) - 1, -1, -1):
        claimed = cn[k] if k < len(cn) else 0
        exact = piece.numerator[k] if k < len(piece.numerator) else Real.rational(0)
        c = _as_real(claimed / cd[0] if _is_rational(cd[0]) else _sympy_constant(claimed) / cd[0])
        if _sign(_difference(c, exact)) != 0:
            parts.append(f"coefficient of {_power(k)}: claimed {_number_text(c)}, exact {_number_text(exact)}")
    return "; ".join(parts)


def _power(k: int) -> str:
    return "1" if k == 0 else "u" if k == 1 else f"u^{k}"


def _number_text(x: Real) -> str:
    if x.fraction is not None:
        return str(x.exact)
    return _decimal_text(x, 6)


def _piece_text(piece: Piece) -> str:
    num = _polynomial_text(piece.numerator)
    one = piece.denominator[0].fraction == 1 and all(_sign(c) == 0 for c in piece.denominator[1:])
    if num == "0" or one and piece.denominator[0].fraction == 1:
        return num
    return f"({num}) / ({_polynomial_text(piece.denominator)})"


def _polynomial_text(coefficients: Sequence[Real], digits: int = 2) -> str:
    """Descending powers, exact rationals, irrationals rounded to ``digits`` decimals
    (the thesis's 2, with trailing zeros kept)."""
    terms = []
    for k in range(len(coefficients) - 1, -1, -1):
        c = coefficients[k]
        if _sign(c) == 0:
            continue
        text = str(c.fraction) if c.fraction is not None else round_decimals(c, digits)
        negative = text.startswith("-")
        body = text.lstrip("-")
        if k and body == "1":
            body = ""
        elif k and "/" in body:
            body = f"({body})"
        terms.append(("-" if negative else "+", body + ("" if k == 0 else _power(k)) or "1"))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return out + "".join(f" {sign} {body}" for sign, body in terms[1:])


def _correct_form(pieces: Sequence[Piece]) -> str:
    texts = [_piece_form(p) for p in pieces]
    if len(set(texts)) == 1:
        return texts[0]
    return "; ".join(f"{t} on {_show_span(p)}" for t, p in zip(texts, pieces))


def _piece_form(piece: Piece) -> str:
    rational = all(c.fraction is not None for c in piece.numerator) and len(piece.denominator) == 1
    if rational:
        return _rational_form(tuple(c.fraction for c in piece.numerator))
    return _piece_text(piece)


@lru_cache(maxsize=1024)
def _rational_form(coefficients: tuple[Fraction, ...]) -> str:
    """An exact polynomial, expanded, and factored too where that shows a power
    or several factors, as the thesis writes 2(3u - 1)^2."""
    text = _polynomial_text(tuple(Real.rational(c) for c in coefficients))
    if sum(1 for c in coefficients if c) > 1:
        factored = sympy.factor(sympy.Add(*[to_sympy(c) * U**k for k, c in enumerate(coefficients)]))
        factors = [f for f in sympy.Mul.make_args(factored) if f.has(U)]
        if any(f.is_Pow for f in factors) or len(factors) > 1:
            return f"{text} = {_plain(factored)}"
    return text


def _plain(expr: sympy.Expr) -> str:
    """A SymPy expression in the claims' plain-math notation (2*(3*u - 1)**2 -> 2(3u - 1)^2)."""
    text = sympy.sstr(expr).replace("**", "^")
    return re.sub(r"(?<=[\d)])\*(?=[(u])|(?<=u)\*(?=\()", "", text)


# claims with printed decimals: coefficient by coefficient


@dataclass
class _Slot:
    """A printed number of the claim and the exact value it stands for: the
    signed printed number ``sign``·number is compared with ``target``."""

    number: Number
    where: str
    target: Real | None
    sign: int = 1


def _judge_printed_function(q: Quantity, formula: Formula, printed: list[Number], decimals: int | None) -> Check:
    num_node, den_node = formula.parts()
    coefficients, differences = [], []
    for piece in q.pieces:
        numerator, scale = piece.numerator, piece.scale
        if den_node is None:  # a polynomial claim: the quantity must be one (a constant denominator)
            numerator, scale = _over_constant(piece, formula)
        where = _show_span(piece) if len(q.pieces) > 1 else ""
        slots, notes = _match_part(formula, num_node, numerator, printed, "numerator", where, scale, piece.shape)
        if den_node is not None:
            more, more_notes = _match_part(formula, den_node, piece.denominator, printed, "denominator", where)
            slots, notes = slots + more, notes + more_notes
        differences += notes
        coefficients += [_judge_slot(slot, decimals) for slot in slots]
    verdict = _worst([c.verdict for c in coefficients] + ([WRONG] if differences else []))
    correction = _corrected_text(formula, coefficients) if verdict not in (EXACT, ROUNDED) else None
    return Check(q.id, q.description, formula.text, verdict, _correct_form(q.pieces), correction,
                 differences=tuple(differences), coefficients=tuple(coefficients))


def _over_constant(piece: Piece, formula: Formula):
    """The numerator divided by a constant denominator (1 for unit weights, as Σ N_i = 1)."""
    if all(_sign(c) == 0 for c in piece.numerator):
        return piece.numerator, piece.scale
    if any(_sign(c) != 0 for c in piece.denominator[1:]):
        raise FormulaSyntaxError(
            "to compare coefficient by coefficient, write the claim as (numerator)/(denominator) "
            f"with the denominator Σ N_i w_i, as the thesis does; got {formula.text!r}"
        )
    c = piece.denominator[0]
    if c.fraction == 1:
        return piece.numerator, piece.scale
    scale = None if piece.scale is None else _quotient(piece.scale, c)
    return tuple(_quotient(x, c) for x in piece.numerator), scale


def _quotient(x: Real, c: Real) -> Real:
    """x / c for a nonzero c."""
    if x.fraction is not None and c.fraction is not None:
        return Real.rational(x.fraction / c.fraction)
    exact = (lambda: x.exact / c.exact) if x.is_exact and c.is_exact else None
    return Real(exact_fn=exact, enclose=lambda prec: x.enclosure(prec) / c.enclosure(prec))


def _judge_slot(slot: _Slot, decimals: int | None) -> Coefficient:
    n = slot.number
    k = max(n.decimals, decimals or 0)
    shown = ("-" if slot.sign < 0 else "") + n.text
    if slot.target is None:
        return Coefficient(slot.where, shown, None, k, WRONG, position=n.position)
    verdict = _classify(slot.target, slot.sign * n.value, k)
    correction = None
    if verdict in (SLIP, WRONG):  # the coefficient as it should be printed
        correction = _styled(round_decimals(slot.target, k), n.text)
    return Coefficient(slot.where, shown, slot.target, k, verdict, correction, position=n.position)


def _match_part(formula, node, exact, printed, part, where, scale=None, shape=None):
    """Pair each printed number of one part (numerator or denominator) with the
    exact value it stands for; exact coefficients of the claim are compared
    exactly (``notes`` lists those that differ)."""
    mine = [n for n in printed if any(n is m for m in _numbers_in(node))]
    forms, numbers = _affine_forms(formula, node, mine, part)
    uses: dict = {}
    for k, (slopes, _) in enumerate(forms):
        for key in slopes:
            uses.setdefault(key, []).append(k)
    at = f" on {where}" if where else ""
    value = lambda k: exact[k] if k < len(exact) else Real.rational(0)  # noqa: E731
    slots, notes = [], []
    for k in range(max(len(forms), len(exact))):
        slopes, b = forms[k] if k < len(forms) else ({}, 0)
        if len(slopes) > 1:
            shown = ", ".join(numbers[key].text for key in slopes)
            raise FormulaSyntaxError(f"the printed numbers {shown} share one coefficient of the claim "
                                     f"{formula.text!r}; give one printed number per coefficient")
        if slopes:
            (key, a), = slopes.items()
            if len(uses[key]) > 1:
                continue  # a factor of a whole polynomial: below
            label = f"{part} {_power(k)}{at}"
            if a in (1, -1) and _is_zero(b):
                slots.append(_Slot(numbers[key], label, value(k), int(a)))
            else:
                slots.append(_Slot(numbers[key], label, _affine(value(k), a, b)))
        elif _sign(_difference(value(k), b)) != 0:
            notes.append(f"{part} {_power(k)}{at}: claimed {_plain(_sympy_constant(b))}, "
                         f"exact {_number_text(value(k))}")
    for key, ks in uses.items():
        if len(ks) > 1:
            slots.append(_scaled_slot(numbers[key], key, forms, exact, scale, shape, part, at, notes, formula.text))
    return slots, notes


def _affine_forms(formula: Formula, node: Node, mine: list[Number], part: str):
    """Per coefficient of u^k, (slopes {key: a}, constant b): the coefficient is
    Σ a·(printed number) + b.  Exact Fractions, or SymPy numbers for claims with
    roots."""
    keys = {id(n): j for j, n in enumerate(mine)}
    numbers = {j: n for j, n in enumerate(mine)}
    try:
        linear = _trim(_linear(node, keys))
        return [({k: v for k, v in a.items() if k is not None}, a.get(None, Fraction(0))) for a in linear], numbers
    except _NotPolynomial:
        raise FormulaSyntaxError(f"the {part} of the claim {formula.text!r} is not a polynomial in u") from None
    except _Nonlinear as error:
        raise FormulaSyntaxError(f"the printed number {numbers[error.key].text} enters the claim {formula.text!r} "
                                 "nonlinearly; a printed number may only multiply or be added") from None
    except _Irrational:
        pass
    symbols = {id(n): sympy.Dummy(f"d{j}") for j, n in enumerate(mine)}
    expr = formula.build(lambda n: symbols.get(id(n)) or to_sympy(n.value), node)
    coefficients = _poly(expr)
    if coefficients is None:
        raise FormulaSyntaxError(f"the {part} of the claim {formula.text!r} is not a polynomial in u")
    dummies = {symbols[id(n)]: n for n in mine}
    return [_affine_form(c, dummies, formula.text) for c in coefficients], dummies


def _is_zero(c) -> bool:
    return c == 0 if _is_rational(c) else sympy.expand(c) == 0


def _numbers_in(node: Node) -> list[Number]:
    if isinstance(node, Number):
        return [node]
    if isinstance(node, Sum):
        return [n for _, t in node.terms for n in _numbers_in(t)]
    if isinstance(node, Product):
        return [n for _, f in node.factors for n in _numbers_in(f)]
    if isinstance(node, Power):
        return _numbers_in(node.base) + _numbers_in(node.exponent)
    if isinstance(node, Var):
        return []
    return _numbers_in(node.operand)


def _affine_form(c: sympy.Expr, dummies: dict, text: str) -> tuple[dict, sympy.Expr]:
    """c = Σ a_d·d + b with constants a_d != 0 and b; refuse anything else (the
    SymPy path)."""
    c = sympy.expand(c)
    slopes = {}
    for d in dummies:
        slope = sympy.expand(sympy.diff(c, d))
        if slope == 0:
            continue
        if slope.free_symbols & set(dummies):
            raise FormulaSyntaxError(f"the printed number {dummies[d].text} enters the claim {text!r} "
                                     "nonlinearly; a printed number may only multiply or be added")
        slopes[d] = slope
    return slopes, sympy.expand(c.subs({d: 0 for d in dummies}))


def _scaled_slot(number, key, forms, exact, scale, shape, part, at, notes, text) -> _Slot:
    """A printed number times a whole polynomial, as in 2,12(378u^3 - 162u^2 + 18u):
    the part is (d + β)·A(u) and the exact one scale·shape(u); with
    shape = ρ·A the number stands for scale·ρ − β."""
    a_poly = [form[0].get(key, 0) for form in forms]
    b_poly = [form[1] for form in forms]
    where = f"{part}: the factor {number.text}{at}"
    lead = max(k for k, c in enumerate(a_poly) if not _is_zero(c))
    beta = b_poly[lead] / a_poly[lead]
    if any(not _is_zero(b - beta * a) for a, b in zip(a_poly, b_poly)):
        raise FormulaSyntaxError(f"the printed number {number.text} must multiply one whole polynomial "
                                 f"in the claim {text!r}")
    if shape is None:
        if not all(c.fraction is not None for c in exact):
            raise FormulaSyntaxError(
                f"the printed number {number.text} multiplies a whole polynomial; for this quantity write "
                "the polynomial expanded, one printed number per coefficient"
            )
        shape, scale = tuple(c.fraction for c in exact), Real.rational(1)
    convert = (lambda c: c) if _is_rational(a_poly[lead]) else to_sympy  # noqa: E731
    size = max(len(shape), len(a_poly))
    s_poly = [convert(shape[k]) if k < len(shape) else 0 for k in range(size)]
    a_poly += [0] * (size - len(a_poly))
    rho = s_poly[lead] / a_poly[lead]
    if _is_zero(rho) or any(not _is_zero(s - rho * a) for s, a in zip(s_poly, a_poly)):
        shown = _plain(sympy.Add(*[to_sympy(Fraction(c)) * U**k for k, c in enumerate(shape)]))
        notes.append(f"{part}{at}: the polynomial multiplied by {number.text} is not proportional to the "
                     f"exact one, {shown} times a constant")
        return _Slot(number, where, None)
    target = scale if rho == 1 and _is_zero(beta) else _affine(scale, 1 / rho, beta / rho)
    return _Slot(number, where, target)


def _corrected_text(formula: Formula, coefficients: Sequence[Coefficient]) -> str | None:
    """The claim with each incorrectly printed number replaced by its correct
    rounding (numbers that are right stay as printed)."""
    fixes = {c.position: _literal(c) for c in coefficients
             if c.correction is not None and c.verdict in (SLIP, WRONG) and c.position is not None}
    if not fixes:
        return None
    out, last = [], 0
    for number in formula.numbers:
        if number.position not in fixes:
            continue
        start = number.position - 1
        end = start + _source_length(formula.text, start, number)
        fix = fixes[number.position]
        if "{,}" in formula.text[start:end]:  # keep LaTeX's decimal comma
            fix = fix.replace(",", "{,}")
        out += [formula.text[last:start], fix]
        last = end
    out.append(formula.text[last:])
    return "".join(out)


def _literal(c: Coefficient) -> str:
    """The text that replaces the printed number so that the coefficient reads
    ``c.correction`` (the number may stand after a minus sign)."""
    signed = c.correction
    if c.printed.startswith("-"):
        return signed[1:] if signed.startswith("-") else f"(-{signed})"
    return f"({signed})" if signed.startswith("-") else signed


def _source_length(text: str, start: int, number: Number) -> int:
    """Length of the number in the source text ({,} counts three characters)."""
    if text.startswith(number.text, start):
        return len(number.text)
    return len(number.text.replace(",", "{,}"))
