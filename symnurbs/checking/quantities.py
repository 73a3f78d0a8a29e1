"""Quantities of a construction, named by id (the scheme of :mod:`symnurbs.verify`).

A :class:`Construction` is what the quantities are quantities *of* (data points
and the methods of chapter 2); :func:`quantity` turns an id such as
``N[4,2]@[1/3,1/2]`` or ``matrix[chord][4][6]`` into a :class:`Quantity`: a
number, or the exact pieces of a function on the nonempty spans it covers.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from fractions import Fraction
from functools import lru_cache
from typing import Callable, Sequence

import sympy

from ..construction import thesis
from ..construction.basis import u as U, basis_functions
from ..construction.build import interpolate
from ..construction.curve import Curve
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.points import as_points
from ..construction.weights import centroid
from ..errors import QuantityError, SymnurbsError
from ..kernel.notation import SHORT, plain, power_text as caret_powers, simplified, value_text
from ..kernel.order import compare
from ..kernel.real import Real, fraction_of, fraction_text, to_fraction, to_sympy
from .verdicts import as_real, decimal_text, exact_text_of, exact_sign, round_decimals

__all__ = ["Construction", "Piece", "Quantity", "quantity", "quantity_ids"]

_AXES = "xyz"


# -- constructions ---------------------------------------------------------------------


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


# -- quantities ------------------------------------------------------------------------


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
        """The value: exact where rational, else a certified decimal (15 decimals,
        or 15 significant digits below 1, so that a tiny nonzero value never shows as
        0); for a function its exact form on each span."""
        if self.value is not None:
            if self.value.fraction is not None:
                return fraction_text(self.value.fraction)
            box = self.value.enclosure(128)
            if max(abs(box.lo), abs(box.hi)) < 1 and not self.value.is_zero():
                return self.value.decimal(15)
            return round_decimals(self.value, 15)
        return correct_form(self.pieces)

    def exact_text(self) -> str | None:
        """The exact SymPy value of a number, where it is short enough to read."""
        return None if self.value is None else exact_text_of(self.value, self.show_exact)

    def short_exact(self, points: int | None = None) -> str | None:
        """The exact value in the notation where one exists and is short
        (:data:`~symnurbs.kernel.notation.SHORT`): the SymPy form, or for a control
        point of a curve through at most :data:`EXACT_POINTS` points the
        construction's own (``interpolate --exact``), whose cost is the whole curve's."""
        text = self.exact_text()
        if text is not None and self.value.fraction is None and len(text) <= 2 * SHORT:
            text = plain(simplified(self.value.exact))  # a quotient of radicals as a reader writes it
        points = self.context.get("size") if points is None else points
        if text is None and self.value is not None and points is not None and points <= EXACT_POINTS:
            try:
                text = self.value.exact_text()
                if text is not None and len(text) <= 2 * SHORT:
                    shorter = plain(simplified(self.value.exact))
                    text = shorter if len(shorter) < len(text) else text
            except SymnurbsError:
                text = None
        text = None if text is None else caret_powers(text)
        return text if text is not None and len(text) <= SHORT else None

    def value_text(self, points: int | None = None) -> str:
        """The value as the notation shows it: ``7/2``, ``sqrt(2)*13345^(1/4)/6 ≈
        2.533339483988875`` or ``≈ 1.885149690367868``; a function's exact form."""
        if self.value is None:  # a function: ≈ when a coefficient is written as a decimal
            form = self.text()
            return f"≈ {form}" if re.search(r"\d\.\d", form) else form
        return value_text(self.short_exact(points), self.text())


#: Largest construction (points) whose control points' exact forms are built to be
#: shown (the whole curve's exact form, Θ(n²) terms).
EXACT_POINTS = 12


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
    return Quantity(qid, "number", f"{g['c']}-coordinate of the data point Q_{i}", as_real(curve.points[i][d]))


def _q_parameter(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.parameters), "parameter index", qid)
    return Quantity(qid, "number", f"parameter h_{i} ({curve.parametrization} parametrization)",
                    as_real(curve.parameters[i]))


def _q_knot(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.knots), "knot index", qid)
    return Quantity(qid, "number", f"knot u_{i} ({curve.knot_vector} knot vector{label})", as_real(curve.knots[i]))


def _centroid(construction: Construction, curve: Curve) -> tuple[Fraction, ...]:
    if construction.centroid is not None:
        return construction.centroid
    return centroid(as_points(curve.points))


def _q_centroid(qid, construction, curve, g, label, name):
    d = _axis(g["c"], curve, qid)
    return Quantity(qid, "number", f"{g['c']}-coordinate of the centroid T (eq. (13))",
                    Real.rational(_centroid(construction, curve)[d]))


def weight_expr(point, t) -> sympy.Expr:
    """sqrt(|Q_i T|) = (|Q_i T|^2)^(1/4), Def. 13."""
    squared = sum(((to_sympy(Fraction(c)) - to_sympy(Fraction(s))) ** 2 for c, s in zip(point, t)), sympy.S.Zero)
    return sympy.Pow(squared, sympy.Rational(1, 4))


def _q_weight(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.points), "weight index", qid)
    if construction.centroid is not None or curve.weighting == "centroid":
        value = Real.from_expr(weight_expr(as_points(curve.points)[i], _centroid(construction, curve)))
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
        curve.rational_matrix[r][c], show_exact=False, context={"size": size},
    )


def _q_control(qid, construction, curve, g, label, name):
    i = _index(g["i"], len(curve.points), "control point index", qid)
    d = _axis(g["c"], curve, qid)
    return Quantity(qid, "number", f"{g['c']}-coordinate of the control point P_{i}, "
                    f"{curve.parametrization} parametrization", curve.control_points[i][d], show_exact=False,
                    context={"size": len(curve.points)})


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
        return fraction_of(knot) == value
    return compare(knot, to_sympy(value)) == 0


@lru_cache(maxsize=32)
def _basis_pieces(knots: tuple, degree: int) -> tuple[tuple[Piece, ...], ...]:
    """Per basis function N_{i,degree}, its piece on every nonempty span."""
    functions = basis_functions(knots, degree)
    one = (Real.rational(1),)
    out = []
    for f in functions:
        last = len(f.pieces) - 1
        out.append(tuple(Piece(span, s == last, tuple(as_real(c) for c in coefficients), one)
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
    weight = as_real(curve.weights[i])
    coordinates = curve.coordinates()
    last = len(curve.spans) - 1
    pieces = []
    for s in _spans(curve, g, qid):
        (a, b), shape = functions[i].pieces[s]
        numerator = tuple(as_real(curve.weights[i] * c) for c in shape)
        rational_shape = tuple(fraction_of(c) for c in shape) if all(c.is_Rational for c in shape) else None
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
                    f"on {show_span(piece)}", value, show_exact=False)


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


def name_of(qid: str) -> tuple[str, str | None]:
    match = _NAME.match(qid.replace(" ", ""))
    name = match["name"]
    return ("Q" if name == "data.Q" else "x(u)" if name.endswith("(u)") else name), match["param"]


# -- text of exact pieces --------------------------------------------------------------


def show_span(piece: Piece) -> str:
    a, b = piece.span
    return f"⟨{a}, {b}{'⟩' if piece.closed else ')'}"


def power_text(k: int) -> str:
    return "1" if k == 0 else "u" if k == 1 else f"u^{k}"


def number_text(x: Real) -> str:
    if x.fraction is not None:
        return str(x.exact)
    return decimal_text(x, 6)


def piece_text(piece: Piece) -> str:
    num = _polynomial_text(piece.numerator)
    one = piece.denominator[0].fraction == 1 and all(exact_sign(c) == 0 for c in piece.denominator[1:])
    if num == "0" or one and piece.denominator[0].fraction == 1:
        return num
    return f"({num}) / ({_polynomial_text(piece.denominator)})"


def _polynomial_text(coefficients: Sequence[Real], digits: int = 2) -> str:
    """Descending powers, exact rationals, irrationals rounded to ``digits`` decimals
    (the thesis's 2, with trailing zeros kept)."""
    terms = []
    for k in range(len(coefficients) - 1, -1, -1):
        c = coefficients[k]
        if exact_sign(c) == 0:
            continue
        text = str(c.fraction) if c.fraction is not None else round_decimals(c, digits)
        negative = text.startswith("-")
        body = text.lstrip("-")
        if k and body == "1":
            body = ""
        elif k and "/" in body:
            body = f"({body})"
        terms.append(("-" if negative else "+", body + ("" if k == 0 else power_text(k)) or "1"))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return out + "".join(f" {sign} {body}" for sign, body in terms[1:])


def correct_form(pieces: Sequence[Piece]) -> str:
    texts = [_piece_form(p) for p in pieces]
    if len(set(texts)) == 1:
        return texts[0]
    return "; ".join(f"{t} on {show_span(p)}" for t, p in zip(texts, pieces))


def _piece_form(piece: Piece) -> str:
    rational = all(c.fraction is not None for c in piece.numerator) and len(piece.denominator) == 1
    if rational:
        return _rational_form(tuple(c.fraction for c in piece.numerator))
    return piece_text(piece)


@lru_cache(maxsize=1024)
def _rational_form(coefficients: tuple[Fraction, ...]) -> str:
    """An exact polynomial, expanded, and factored too where that shows a power
    or several factors, as the thesis writes 2(3u - 1)^2."""
    text = _polynomial_text(tuple(Real.rational(c) for c in coefficients))
    if sum(1 for c in coefficients if c) > 1:
        factored = sympy.factor(sympy.Add(*[to_sympy(c) * U**k for k, c in enumerate(coefficients)]))
        factors = [f for f in sympy.Mul.make_args(factored) if f.has(U)]
        if any(f.is_Pow for f in factors) or len(factors) > 1:
            return f"{text} = {plain_text(factored)}"
    return text


def plain_text(expr: sympy.Expr) -> str:
    """A SymPy expression in the claims' plain-math notation (2*(3*u - 1)**2 -> 2(3u - 1)^2)."""
    text = sympy.sstr(expr).replace("**", "^")
    return re.sub(r"(?<=[\d)])\*(?=[(u])|(?<=u)\*(?=\()", "", text)
