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
from .typeset import AXES, FALLBACK_DIGITS, Form, Intervals, Writer, as_real

__all__ = [
    "number", "point", "vector", "interval", "polynomial", "parameter_vector", "knot_vector", "weights", "basis_function",
    "rational_basis_function", "matrix", "collocation_matrix", "collocation_system", "control_point_table",
    "coordinate_function", "coordinate_functions", "span_function", "to_latex", "display", "certified_rational_bases",
    "escape",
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
    r"""A vector ``(a; b; c)``, as ``name = (…)`` when ``name`` is given.

    >>> from fractions import Fraction
    >>> vector([0, Fraction(1, 2), 1], name="U")
    'U = \\left(0; \\frac{1}{2}; 1\\right)'
    """
    w = Writer(digits, decimal_comma)
    text = w.vector(values)
    return text if name is None else f"{name} {w.relation} {text}"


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
    w = Writer(digits, decimal_comma, intervals, form)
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
    w = Writer(digits, decimal_comma, intervals, form)
    return _rational_cases(w, function.index, function.degree, function.weight, pieces)


def _rational_cases(w: Writer, index: int, degree: int, weight, pieces) -> str:
    """``pieces`` of (span, N_{i,p} coefficients or None where zero, denominator)."""
    rows = [
        ("zero", "0", a, b) if n is None else (None, w.quotient(w.weighted(weight, n), den), a, b)
        for (a, b), n, den in pieces
    ]
    return w.cases(f"R_{{{index},{degree}}}(u)", rows)


def certified_rational_bases(curve: Curve, **options) -> list[str]:
    """The R_{i,p} of a curve on irrational knots, with the denominators
    Σ_j w_j N_{j,p} summed in interval arithmetic: expanding them in SymPy, as
    :func:`~symnurbs.rational.rational_basis_functions` does, takes too long there."""
    functions = basis_functions(curve.knots, curve.degree)
    ws = [as_real(x) for x in curve.weights]
    coefficients = [[[as_real(c) for c in cs] for _, cs in f.pieces] for f in functions]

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
        out.append(_rational_cases(Writer(**options), f.index, f.degree, weight, pieces))
    return out


def matrix(rows: Sequence[Sequence], *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""A ``pmatrix`` (amsmath allows 10 columns unless ``MaxMatrixCols`` is raised;
    :func:`document` raises it)."""
    w = Writer(digits, decimal_comma)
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
    w = Writer(digits, decimal_comma)
    left = _pmatrix([[w.number(v) for v in row] for row in curve.rational_matrix])
    unknowns = _pmatrix([[rf"\mathbf{{P}}_{{{i}}}"] for i in range(len(curve.points))])
    right = _pmatrix([[w.point(q)] for q in curve.points])
    return rf"{left} \cdot {unknowns} {w.relation} {right}"


def control_point_table(curves: Curve | Mapping[str, Curve], *, digits: int | None = None,
                        decimal_comma: bool = False) -> str:
    r"""Table 1 of the thesis as a ``tabular``: a row per control point P_i, a
    column per curve (``curves`` maps column headings, as plain text, to curves)."""
    columns = {"": curves} if isinstance(curves, Curve) else dict(curves)
    w = Writer(digits, decimal_comma)
    size = len(next(iter(columns.values())).points)
    head = " & ".join([""] + [escape(name) for name in columns]) + r" \\ \hline"
    lines = [
        " & ".join([rf"$\mathbf{{P}}_{{{i}}}$"] + [f"${w.point(c.control_points[i])}$" for c in columns.values()]) + r" \\"
        for i in range(size)
    ]
    spec = "c|" + "c" * len(columns)
    return "\n".join([rf"\begin{{tabular}}{{{spec}}}", head, *lines, r"\end{tabular}"])


def escape(text: str) -> str:
    special = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
               "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
    return "".join(special.get(ch, ch) for ch in text)


def coordinate_function(curve: Curve, axis: int = 0, *, intervals: Intervals = "half-open",
                        digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""x(u) (axis 0), y(u), z(u) as ``cases`` of quotients Σ N_{i,p} w_i P_i /
    Σ N_{i,p} w_i, one row per span (eq. (20)–(21))."""
    if not isinstance(axis, int) or not 0 <= axis < curve.dimension:
        raise LatexError(f"axis must be from 0 to {curve.dimension - 1}, got {axis!r}")
    w = Writer(digits, decimal_comma, intervals, "expanded")
    pieces = curve.coordinates()
    rows = [(None, w.quotient(w.polynomial(p.numerators[axis]), p.denominator), *p.span) for p in pieces]
    return w.cases(f"{_axis(axis, curve.dimension)}(u)", rows)


def _axis(axis: int, dimension: int) -> str:
    return AXES[axis] if dimension <= 3 else f"x_{{{axis + 1}}}"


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
    w = Writer(digits, decimal_comma, intervals, "expanded")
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
