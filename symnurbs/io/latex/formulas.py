"""LaTeX formulas of the construction: vectors, N_{i,k}, R_{i,p}, matrices, the system (5)
and the coordinate functions x(u), y(u), in the thesis's notation."""

from __future__ import annotations

from typing import Literal, Mapping, Sequence

from ...construction.basis import BasisFunction, basis_functions
from ...construction.curve import Curve, SpanFunction
from ...construction.rational_basis import RationalBasisFunction
from ...errors import LatexError
from ...kernel.interval import Interval
from ...kernel.real import Real
import sympy

from ...errors import UnsupportedCurveError
from .certified import certified_basis_functions
from .fit import Fitted, fit_all, fit_vector
from .symbolic import SymbolicRational, symbolic_rational_basis
from .symbolic import symbolic_weights as symbolic_weights_of
from .layout import LINE, width
from .typeset import AXES, FALLBACK_DIGITS, Form, Intervals, Writer, as_real, remembered

__all__ = [
    "number", "point", "vector", "interval", "polynomial", "parameter_vector", "knot_vector", "weights", "basis_function",
    "rational_basis_function",
    "coordinate_function", "coordinate_functions", "span_function", "to_latex", "display", "certified_rational_bases",
    "escape", "basis_build", "rational_build", "coordinate_build", "weight_rows",
]

# -- public functions -----------------------------------------------------------


def number(value, *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""One number: exact (``\frac{1}{6}``, ``\frac{\sqrt[4]{53380}}{6}``) or a
    certified decimal with ``digits`` decimal places.

    >>> from fractions import Fraction
    >>> import sympy
    >>> number(Fraction(-3, 2)), number(sympy.sqrt(2) / 2), number(sympy.sqrt(2), digits=2)
    ('-\\frac{3}{2}', '\\frac{\\sqrt{2}}{2}', '1.41')
    """
    return Writer(digits, decimal_comma).number(value)


def point(values: Sequence, *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A point as the thesis writes it, ``[x; y]``."""
    return Writer(digits, decimal_comma).point(values)


def vector(values: Sequence, *, name: str | None = None, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A vector ``(a; b; c)``, as ``name = (…)`` when ``name`` is given; broken
    across lines (and long entries named) when it is wider than the page.

    >>> from fractions import Fraction
    >>> vector([0, Fraction(1, 2), 1], name="U")
    'U = \\left(0; \\frac{1}{2}; 1\\right)'
    """
    return fit_vector(values, name, dict(digits=digits, decimal_comma=decimal_comma)).combined()


def interval(a, b, *, closed: bool = False, intervals: Intervals = "half-open",
             digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A knot span: ``\langle a, b)``, or closed ``\langle a, b \rangle`` when
    ``closed`` (the last span) or ``intervals="thesis"``; ``[a, b)`` with ``"iso"``."""
    return Writer(digits, decimal_comma, intervals).interval(a, b, closed)


def polynomial(coefficients: Sequence, *, form: Form = "factored", digits: int | None = None,
               decimal_comma: bool = False) -> str:
    r"""A polynomial in u from its coefficients in ascending powers.

    >>> from fractions import Fraction
    >>> polynomial([Fraction(-1, 6), Fraction(3, 1), -18, 36])
    '\\frac{1}{6}(6u - 1)^3'
    >>> polynomial([Fraction(-1, 6), Fraction(3, 1), -18, 36], form="expanded")
    '36u^3 - 18u^2 + 3u - \\frac{1}{6}'
    """
    return Writer(digits, decimal_comma, form=form).polynomial(coefficients)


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
    return fit_all([basis_build(function)], dict(digits=digits, decimal_comma=decimal_comma, intervals=intervals,
                                                 form=form)).combined()


def basis_build(function: BasisFunction):
    """The builder of N_{i,k} for :func:`~.fit.fit_all`."""
    def build(w: Writer):
        rows = [(None if any(isinstance(c, Real) for c in coefficients) else coefficients,  # certified: no merging
                 w.polynomial(coefficients), a, b) for (a, b), coefficients in function.pieces]
        return w.cases(f"N_{{{function.index},{function.degree}}}(u)", rows), w.width
    return build


def rational_basis_function(function: RationalBasisFunction, *, form: Form = "factored",
                            intervals: Intervals = "half-open", digits: int | None = None,
                            decimal_comma: bool = False, symbolic_weights: bool = False) -> str:
    r"""R_{i,p}(u) = w_i N_{i,p}(u) / Σ_j w_j N_{j,p}(u) as ``cases`` (thesis Def. 5,
    eq. (3), written as in section 3.4); the coefficients d_{s,k} of the denominator
    on span s named below when the formula would not fit.  ``symbolic_weights=True``
    writes the weights as the symbols w_j (the knots must be rational; the values of
    the w_j are a curve's, see :func:`coordinate_functions`)."""
    if symbolic_weights:
        function = _symbolic_rational(function)
    return fit_all([rational_build(function)], dict(digits=digits, decimal_comma=decimal_comma,
                                                    intervals=intervals, form=form)).combined()


def _symbolic_rational(function):
    """The R_{i,p} of ``function`` with symbolic weights: its knots rebuilt from its
    spans (clamped, simple interior knots) and checked against its numerators."""
    if isinstance(function, SymbolicRational):
        return function
    spans = [span for span, _, _ in function.pieces]
    p = function.degree
    knots = [spans[0][0]] * (p + 1) + [b for _, b in spans[:-1]] + [spans[-1][1]] * (p + 1)
    if not all(sympy.sympify(u).is_Rational for u in knots):
        raise UnsupportedCurveError(f"symbolic weights need rational knots; R_{{{function.index},{p}}} has irrational ones")
    symbolic = symbolic_rational_basis(knots, p)
    if function.index >= len(symbolic):
        raise LatexError(f"cannot rebuild the knots of R_{{{function.index},{p}}} from its spans")
    result = symbolic[function.index]
    for (_, num, _), (_, snum, _) in zip(function.pieces, result.pieces):
        padded = list(snum) + [0] * (len(num) - len(snum))
        if any(sympy.expand(sympy.sympify(a) - function.weight * (b / result.weight)) != 0 for a, b in zip(num, padded)):
            raise LatexError(f"R_{{{function.index},{p}}} has repeated interior knots; write "
                             "symnurbs.latex.symbolic.symbolic_rational_basis(knots, degree) instead")
    return result


def weight_rows(weights: Sequence, digits: int | None, decimal_comma: bool) -> list[str]:
    r"""``w_i &= exact \doteq decimal``: each weight defined once, exactly and to
    ``digits`` places (:data:`FALLBACK_DIGITS` when ``None``)."""
    rows = []
    for i, value in enumerate(weights):
        text = rf"w_{{{i}}} &= {Writer(None, decimal_comma).number(value)}"
        real = as_real(value)
        if not real.is_rational:
            places = FALLBACK_DIGITS if digits is None else digits
            text += r" \doteq " + Writer(places, decimal_comma).number(Real.certified(real.enclosure))
        rows.append(text)
    return rows


def rational_build(function: RationalBasisFunction):
    """The builder of R_{i,p} for :func:`~.fit.fit_all`."""
    pieces = [
        (span, None if all(c == 0 for c in num) else [c / function.weight for c in num], den)
        for span, num, den in function.pieces
    ]  # N_{i,p} = numerator / w_i on each span (w_i ≠ 0)
    return lambda w: _rational_cases(w, function.index, function.degree, function.weight, pieces)


def _rational_cases(w: Writer, index: int, degree: int, weight, pieces) -> tuple[str, float]:
    """``pieces`` of (span, N_{i,p} coefficients or None where zero, denominator)."""
    rows = [
        ("zero", "0", a, b) if n is None else
        (None, w.quotient(w.weighted(weight, n), den, names=_names("d", s)), a, b)
        for s, ((a, b), n, den) in enumerate(pieces)
    ]
    return w.cases(f"R_{{{index},{degree}}}(u)", rows), w.width


def _names(letter: str, span: int):
    return lambda k: f"{letter}_{{{span},{k}}}"


def certified_rational_bases(curve: Curve, start: int = 0, **options) -> Fitted:
    """The R_{i,p} of a curve on irrational knots, with the denominators
    Σ_j w_j N_{j,p} summed in interval arithmetic: expanding them in SymPy, as
    :func:`~symnurbs.rational.rational_basis_functions` does, takes too long there."""
    functions = certified_basis_functions(curve.knots, curve.degree)
    ws = [as_real(x) for x in curve.weights]
    coefficients = [[[as_real(c) for c in cs] for _, cs in f.pieces] for f in functions]

    def denominator(s: int, k: int) -> Real:
        return Real.certified(remembered(lambda prec: sum(
            (w.enclosure(prec) * cs[s][k].enclosure(prec) for w, cs in zip(ws, coefficients)
             if not cs[s][k].is_zero()),
            Interval.enclose(0, prec))))

    spans = functions[0].spans
    dens = [tuple(denominator(s, k) for k in range(curve.degree + 1)) for s in range(len(spans))]
    builds = []
    for f, weight in zip(functions, curve.weights):
        pieces = [(span, None if all(c == 0 for c in cs) else cs, dens[s]) for s, (span, cs) in enumerate(f.pieces)]
        builds.append(lambda w, f=f, weight=weight, pieces=pieces: _rational_cases(w, f.index, f.degree, weight, pieces))
    return fit_all(builds, options, start=start)


def escape(text: str) -> str:
    special = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
               "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
    return "".join(special.get(ch, ch) for ch in text)


def coordinate_function(curve: Curve, axis: int = 0, *, intervals: Intervals = "half-open",
                        digits: int | None = None, decimal_comma: bool = False, symbolic_weights: bool = False) -> str:
    r"""x(u) (axis 0), y(u), z(u) as ``cases`` of quotients Σ N_{i,p} w_i P_i /
    Σ N_{i,p} w_i, one row per span (eq. (20)–(21)).  When the formula would be
    wider than the page its coefficients are named -- a_{s,k}, b_{s,k}, c_{s,k} of
    the numerators of x, y, z on span s, d_{s,k} of the denominator -- and defined
    below it.  ``symbolic_weights=True`` writes the coefficients as linear forms in
    the symbols w_i (:mod:`~symnurbs.io.latex.symbolic`; rational parameters and
    knots only) and defines each w_i below, exactly and to ``digits`` places."""
    _check_axis(curve, axis)
    symbolic = symbolic_weights_of(curve) if symbolic_weights else None
    fitted = fit_all([coordinate_build(curve, axis, symbolic)], dict(digits=digits, decimal_comma=decimal_comma,
                                                                     intervals=intervals, form="expanded"))
    if symbolic is not None:
        fitted.extra = tuple(weight_rows(curve.weights, digits, decimal_comma))
    return fitted.combined()


def _check_axis(curve: Curve, axis) -> None:
    if not isinstance(axis, int) or not 0 <= axis < curve.dimension:
        raise LatexError(f"axis must be from 0 to {curve.dimension - 1}, got {axis!r}")


_LETTERS = "abcefghjklmnopqrstvxyz"  # numerator coefficients; d is the denominator's


def coordinate_build(curve: Curve, axis: int, symbolic=None):
    """The builder of x(u) (axis 0), y(u), … for :func:`~.fit.fit_all` (with the
    weights as symbols when ``symbolic`` is the curve's :class:`SymbolicCurve`)."""
    if symbolic is None:
        pieces = [(p.span, p.numerators[axis], p.denominator) for p in curve.coordinates()]
    else:
        pieces = [(span, nums[axis], den) for span, nums, den in symbolic.coordinates]

    def build(w: Writer):
        rows = [(None, w.quotient(w.polynomial(num, names=_names(_LETTERS[axis], s)), den,
                                  names=_names("d", s)), *span)
                for s, (span, num, den) in enumerate(pieces)]
        return w.cases(f"{_axis(axis, curve.dimension)}(u)", rows), w.width
    return build


def _axis(axis: int, dimension: int) -> str:
    return AXES[axis] if dimension <= 3 else f"x_{{{axis + 1}}}"


def coordinate_functions(curve: Curve, *, intervals: Intervals = "half-open", digits: int | None = None,
                         decimal_comma: bool = False, symbolic_weights: bool = False) -> str:
    r"""x(u), y(u) (, z(u)) in one ``aligned`` block (coefficients named as in
    :func:`coordinate_function` when they would not fit; ``symbolic_weights`` as there)."""
    symbolic = symbolic_weights_of(curve) if symbolic_weights else None
    fitted = fit_all([coordinate_build(curve, d, symbolic) for d in range(curve.dimension)],
                     dict(digits=digits, decimal_comma=decimal_comma, intervals=intervals, form="expanded"))
    if symbolic is not None:
        fitted.extra = tuple(weight_rows(curve.weights, digits, decimal_comma))
    lines = []
    for text in fitted.texts:
        name, _, rest = text.partition(" ")
        lines.append(f"{name} &{rest}")
    fitted.texts = [r"\begin{aligned} " + r" \\ ".join(lines) + r" \end{aligned}"]
    return fitted.combined()


def span_function(function: SpanFunction, *, intervals: Intervals = "half-open", digits: int | None = None,
                  decimal_comma: bool = False) -> str:
    r"""The coordinate functions on one span: ``\left(x(u); y(u)\right) = …, u ∈ ⟨a, b)``
    (the span is written closed only with ``intervals="thesis"``); one line per
    coordinate, and coefficients named, when that would not fit."""
    def build(w: Writer):
        values = [w.quotient(w.polynomial(num, names=lambda k, d=d: f"{_LETTERS[d]}_{{{k}}}"),
                             function.denominator, names=lambda k: f"d_{{{k}}}")
                  for d, num in enumerate(function.numerators)]
        names = "; ".join(f"{_axis(d, len(values))}(u)" for d in range(len(values)))
        a, b = function.span
        where = w.interval(a, b, False)
        text = rf"\left({names}\right) {w.relation} \left({'; '.join(values)}\right), \quad u \in {where}"
        if width(text) <= LINE:
            return text, width(text)
        rows = [rf"{_axis(d, len(values))}(u) &{w.relation} {v}" for d, v in enumerate(values)]
        rows[-1] += rf", \quad u \in {where}"
        return r"\begin{aligned} " + r" \\ ".join(rows) + r" \end{aligned}", max(width(r) for r in rows)
    return fit_all([build], dict(digits=digits, decimal_comma=decimal_comma, intervals=intervals,
                                 form="expanded")).combined()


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
