"""The standalone LaTeX document of a construction, its sections mirroring the thesis's
chapter 3."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Mapping, Sequence

from ...construction.basis import basis_functions
from ...construction.curve import Curve
from ...errors import LatexError
from ...kernel.real import Real
from .breaking import display
from .certified import certified_basis_functions
from .derivations import derivations_section
from .fit import Fitted, fit_all, fit_vector, rows_of, where
from .formulas import (
    basis_build,
    certified_rational_bases,
    coordinate_build,
    escape,
    rational_build,
)
from .layout import DEFINED, LINE, width
from .matrices import fit_system, fit_tables
from .symbolic import symbolic_rational_basis
from .symbolic import symbolic_weights as symbolic_weights_of
from .typeset import EXACT_NODES, FALLBACK_DIGITS, Form, Intervals, Writer, as_real

__all__ = ["document", "thesis_document"]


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
\setlength{\jot}{6pt}
"""

#: The thesis's subscripts of H for its three parametrizations (eq. (15)–(17)).
_THESIS_LABELS = {"uniform": "u", "chord": "t", "centripetal": "d"}


def document(curves: Curve | Mapping[str, Curve], *, title: str = "Simple clamped interpolating NURBS curve",
             digits: int | None = 2, matrix_digits: int | None = None, decimal_comma: bool = False,
             intervals: Intervals = "half-open", form: Form = "factored", symbolic_weights: bool = False,
             derivations: Sequence = ()) -> str:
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

    ``symbolic_weights=True`` writes R_{i,p}, the control points (as w_i·P_i) and
    x(u), y(u) with the weights as the symbols w_0 … w_n, each defined once in the
    weights section (exactly and to ``digits`` places).  Curves with irrational
    parameters or knots keep their numbers (the document says which): their
    coefficients would not be rational (:mod:`~symnurbs.io.latex.symbolic`).

    ``derivations`` (:class:`~symnurbs.checking.explain.Derivation`\ s, from
    :func:`symnurbs.explain` of the same construction) are appended as a last
    section, their formulas broken to fit the page (:mod:`.derivations`).
    """
    named = {"": curves} if isinstance(curves, Curve) else dict(curves)
    if not named:
        raise LatexError("a document needs at least one curve")
    first = next(iter(named.values()))
    for name, c in named.items():
        if c.points != first.points or c.degree != first.degree:
            raise LatexError(f"the curves of one document must share points and degree; {name!r} does not")
    doc = _Document(named, _by_knots(named), dict(digits=digits, decimal_comma=decimal_comma),
                    intervals, form, digits if matrix_digits is None else matrix_digits, bool(symbolic_weights))
    token = DEFINED.set({})
    try:
        return _written(doc, first, title, derivations, digits, matrix_digits, intervals, form, symbolic_weights,
                        decimal_comma)
    finally:
        DEFINED.reset(token)


def _written(doc, first, title, derivations, digits, matrix_digits, intervals, form, symbolic_weights,
             decimal_comma) -> str:
    parts = [
        _PREAMBLE % max(10, len(first.points)),
        r"\begin{document}",
        rf"\section*{{{escape(title)}}}",
        *doc.introduction(),
        *doc.parameters(),
        *doc.knots(),
        *doc.bases(),
        *doc.weights(),
        *doc.collocation(),
        *doc.control_points(),
        *doc.analytic(),
        *derivations_section(list(derivations), decimal_comma=decimal_comma, notes=_derivation_notes(
            digits, matrix_digits, intervals, form, symbolic_weights) if derivations else ()),
        r"\end{document}",
        "",
    ]
    text = "\n".join(parts)
    zeros = _ZERO_NOTE if _ROUNDED_ZERO.search(text) else ""
    return text.replace(_ZEROS, zeros, 1)


#: Where the numbers note says how to read a rounded zero, if the document has one.
_ZEROS = "%<zeros>"
_ROUNDED_ZERO = re.compile(r"(?<![\d.,}])0(?:\.|\{,\})0+(?!\d)")
_ZERO_NOTE = (r" An exact $0$ is zero; a rounded $0.00$ is a value that rounds to zero at the places shown "
              "(it may be small but not zero).")


@dataclass
class _Document:
    """The sections of :func:`document`, one method each."""

    named: dict
    groups: list  # (names, curve) per distinct knot vector and weights
    opts: dict
    intervals: str
    form: str
    matrix_digits: int | None
    symbolic: bool = False
    count: int = 0  # the last \gamma_{n} named so far: constants are numbered through the document

    def shown(self, fitted: Fitted) -> Fitted:
        self.count = max(self.count, fitted.count)
        if fitted.constants is not None:
            DEFINED.get().update(fitted.constants.names)
        return fitted

    @property
    def first(self) -> Curve:
        return next(iter(self.named.values()))

    @property
    def fopts(self) -> dict:
        return dict(self.opts, intervals=self.intervals, form=self.form)

    def _vector(self, values, symbol: str, label: str) -> list[str]:
        tag = rf" \qquad \text{{({label})}}"
        fitted = self.shown(fit_vector(values, symbol, self.opts, reserve=width(tag), start=self.count))
        return [rf"\[ {fitted.texts[0]}{tag} \]", *_where(fitted)]

    def _writer(self) -> Writer:
        return Writer(self.opts["digits"], self.opts["decimal_comma"])

    def _group_heading(self, names) -> list[str]:
        if len(self.groups) == 1:
            return []
        return [rf"\subsection*{{{escape(', '.join(names))}}}"]

    def _heading(self, name) -> list[str]:
        return [rf"\subsection*{{{escape(name)}}}"] if name and len(self.named) > 1 else []

    def introduction(self) -> list[str]:
        c, w = self.first, self._writer()
        points = [rf"\mathbf{{Q}}_{{{i}}} = {w.point(q)}" for i, q in enumerate(c.points)]
        rows = rows_of(points, r", \quad ", LINE, LINE)  # inline math would not break inside [x; y]
        out = [
            f"A simple clamped interpolating NURBS curve of degree ${c.degree}$ through the "
            f"${len(c.points)}$ data points",
            r"\begin{gather*}", " \\\\\n".join(rows) + ".", r"\end{gather*}",
            "",
            _numbers_note(self.opts["digits"], self.matrix_digits,
                          any(not all(u.is_Rational for u in g.knots) for _, g in self.groups)) + _ZEROS,
        ]
        if self.symbolic:
            out[-1] += (r" The weights are written as the symbols $w_0, \dots, w_{" + str(len(c.points) - 1)
                        + "}$, each defined once in section 4.")
            numeric = [name or "the curve" for name, curve in self.named.items() if not _rational_path(curve)]
            if numeric:
                out[-1] += (f" The control points and coordinate functions of {escape(', '.join(numeric))} keep "
                            "their numbers: their parameters or knots are irrational, and so would be the "
                            "coefficients of the weights.")
        return out

    def parameters(self) -> list[str]:
        out = [r"\section{Parameter vectors}" if len(self.named) > 1 else r"\section{Parameter vector}",
               "Thesis section 3.1, Def.~10--12."]
        for name, c in self.named.items():
            label = _THESIS_LABELS.get(name) or (r"\text{" + escape(name) + "}" if name else "")
            symbol = f"H_{{{label}}}" if label else "H"
            out += self._vector(c.parameters, symbol, escape(c.parametrization))
        return out

    def knots(self) -> list[str]:
        out = [r"\section{Knot vector}", "Thesis section 3.2, Def.~7--9."]
        for names, c in self.groups:
            out += self._group_heading(names)
            out += self._vector(c.knots, "U", escape(c.knot_vector))
        return out

    def bases(self) -> list[str]:
        out = [r"\section{Basis functions}",
               r"B-spline basis functions $N_{i,k}$ by the Cox--de Boor formulas (1)--(2), thesis section 3.3, "
               "on each nonempty knot span."]
        for names, c in self.groups:
            out += self._group_heading(names)
            exact = all(u.is_Rational for u in c.knots)  # else in interval arithmetic (.certified)
            for k, functions in (basis_functions if exact else certified_basis_functions)(c.knots, c.degree,
                                                                                           lower=True).items():
                out.append(rf"\subsubsection*{{Degree {k}}}" if len(self.groups) > 1 else rf"\subsection*{{Degree {k}}}")
                out += _displays(self.shown(fit_all([basis_build(f) for f in functions], self.fopts, start=self.count)))
        return out

    def weights(self) -> list[str]:
        c, w = self.first, self._writer()
        size = len(c.points)
        digits, comma = self.opts["digits"], self.opts["decimal_comma"]
        out = [r"\section{Weights and rational basis functions}", "Thesis section 3.4, Def.~5 and 13, eq. (13)--(14).",
               display(rf"\mathbf{{T}} = \frac{{1}}{{{size}}} \sum_{{i=0}}^{{{size - 1}}} \mathbf{{Q}}_i = "
                       rf"{w.point(c.centroid)}{_approx(c.centroid, digits, comma)}")]
        for names, g in self.groups:
            out += self._group_heading(names)
            lines = [_weight_line(i, x, g.weighting, digits, comma) for i, x in enumerate(g.weights)]
            out += [r"\begin{align*}", r" \\ ".join(lines), r"\end{align*}"]
            if self.symbolic and all(u.is_Rational for u in g.knots):
                functions = symbolic_rational_basis(g.knots, g.degree)
                bases = fit_all([rational_build(r) for r in functions], self.fopts, start=self.count)
            elif all(u.is_Rational for u in g.knots):
                bases = fit_all([rational_build(r) for r in g.rational_basis()], self.fopts, start=self.count)
            else:
                bases = certified_rational_bases(g, start=self.count, **self.fopts)
            out += _displays(self.shown(bases))
        return out

    def collocation(self) -> list[str]:
        p = self.first.degree
        out = [r"\section{Collocation matrices}",
               rf"The system (5), $\sum_{{j}} R_{{j,{p}}}(h_i)\,\mathbf{{P}}_j = \mathbf{{Q}}_i$, thesis section 3.5."]
        opts = dict(self.opts, digits=self.matrix_digits)
        for name, c in self.named.items():
            fitted = self.shown(fit_system(c, opts, start=self.count))
            out += self._heading(name) + _displays(Fitted(fitted.texts[0], fitted.constants, fitted.relation))
        return out

    def control_points(self) -> list[str]:
        out = [r"\section{Control points}", "As Table 1 of the thesis."]
        symbolic = {n: c for n, c in self.named.items() if self.symbolic and _rational_path(c)}
        numeric = {n: c for n, c in self.named.items() if n not in symbolic}
        for part, sym in ((symbolic, True), (numeric, False)):
            if not part:
                continue
            if sym:
                out.append(r"The homogeneous control points $w_i\mathbf{P}_i$, linear in the weights.")
            for fitted in fit_tables(part, self.opts, start=self.count, symbolic_weights=sym):
                self.shown(fitted)
                out += [r"\begin{center}", fitted.texts[0], r"\end{center}", *_where(fitted)]
        return out

    def analytic(self) -> list[str]:
        c = self.first
        out = [r"\section{Analytic expression}",
               rf"Thesis section 3.6, eq. (19)--(21): $\mathbf{{C}}(u) = \sum_{{i=0}}^{{{len(c.points) - 1}}} "
               rf"R_{{i,{c.degree}}}(u)\,\mathbf{{P}}_i$."]
        for name, curve in self.named.items():
            out += self._heading(name)
            symbolic = symbolic_weights_of(curve) if self.symbolic and _rational_path(curve) else None
            out += _displays(self.shown(fit_all([coordinate_build(curve, d, symbolic) for d in range(curve.dimension)],
                                                dict(self.opts, intervals=self.intervals, form="expanded"),
                                                start=self.count)))
        return out


def _rational_path(curve: Curve) -> bool:
    return all(h.is_Rational for h in curve.parameters) and all(u.is_Rational for u in curve.knots)


def _displays(fitted: Fitted) -> list[str]:
    """Each formula as a display, then the definitions of its named constants; a
    formula that naming could not fit (short numbers, many of them) broken into the
    rows of an ``align*`` (:func:`.breaking.display`)."""
    out = []
    for text in fitted.texts:
        if _too_tall(text):
            out.append(_case_rows(text))
        elif not fitted.fits:
            out.append(display(text))
        else:
            out.append(rf"\[ {text} \]")
    return out + _where(fitted)


#: The height (pt) from which a ``cases`` is written a case a row: a display cannot
#: break across pages, and the text is 24 cm (683 pt) high.
_PAGE = 560.0
_CASE_ROWS = re.compile(r"\\\\(?:\[[^\]]*\])?")


def _cases_body(text: str) -> tuple[str, list[str]] | None:
    head, found, rest = text.partition(r"\begin{cases}")
    if not found or r"\begin{cases}" in rest:
        return None
    return head, [row.strip() for row in _CASE_ROWS.split(rest.rsplit(r"\end{cases}", 1)[0])]


def _too_tall(text: str) -> bool:
    """Whether the ``cases`` of ``text`` is taller than :data:`_PAGE` (an estimate:
    a row of displayed fractions 30 pt, another 15 pt)."""
    parts = _cases_body(text)
    return parts is not None and sum(30.0 if r"\dfrac" in row else 15.0 for row in parts[1]) > _PAGE


def _case_rows(text: str) -> str:
    r"""``f(u) = \begin{cases} …`` as an ``align*`` of one case a row, which may
    break across pages."""
    head, rows = _cases_body(text)
    rows = [re.sub(r",?\s*&", r", \\quad", row, count=1) for row in rows]
    lines = [f"& {head}{rows[0]};"] + [rf"&\qquad {row};" for row in rows[1:-1]] + [rf"&\qquad {rows[-1]}"]
    return "\\begin{align*}\n" + " \\\\\n".join(lines) + "\n\\end{align*}"


def _where(fitted: Fitted) -> list[str]:
    text = where(fitted)
    return [text] if text else []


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
    if all(as_real(v).fraction is not None and as_real(v).fraction.denominator == 1 for v in values):
        return ""
    places = FALLBACK_DIGITS if digits is None else digits
    w = Writer(places, decimal_comma)
    return r" \doteq \left[" + "; ".join(w.decimal(v) for v in values) + r"\right]"


def _weight_line(i: int, weight, weighting: str, digits, decimal_comma) -> str:
    exact = Writer(None, decimal_comma).number(weight)
    rhs = rf"\sqrt{{|\mathbf{{Q}}_{{{i}}}\mathbf{{T}}|}} = {exact}" if weighting == "centroid" else exact
    real = as_real(weight)
    if not real.is_rational:
        places = FALLBACK_DIGITS if digits is None else digits
        rhs += r" \doteq " + Writer(places, decimal_comma).number(Real.certified(real.enclosure))
    return rf"w_{{{i}}} &= {rhs}"


def _numbers_note(digits, matrix_digits, irrational_knots: bool = False) -> str:
    if digits is None:
        text = (r"Every number is exact where it has an exact value; a number known only as a certified "
                rf"decimal, or whose exact expression has more than {EXACT_NODES} nodes, is rounded to "
                rf"{FALLBACK_DIGITS} decimal places (marked $\doteq$).")
        if irrational_knots:
            text += (" The knots are irrational: the basis functions are computed in interval arithmetic, "
                     "their coefficients certified decimals.")
    else:
        text = (r"Rational numbers are exact; every other number is rounded correctly to "
                rf"{digits} decimal places, each digit certified by interval arithmetic (marked $\doteq$).")
    if matrix_digits != digits:
        text += f" The collocation matrices show {_places_text(matrix_digits)}."
    return text


def _places_text(digits) -> str:
    return "exact values where they exist" if digits is None else f"{digits} decimal places"


def _derivation_notes(digits, matrix_digits, intervals, form, symbolic) -> list[str]:
    """What the derivations write otherwise than the sections above."""
    notes = []
    if digits is not None or matrix_digits is not None:
        notes.append("The sections above round irrational numbers; the derivations do not.")
    if intervals != "half-open":
        notes.append(r"The sections above write the spans " + (r"$\langle a, b\rangle$" if intervals == "thesis"
                                                                 else "$[a, b)$") + ".")
    if form == "factored":
        notes.append("The derivations expand every polynomial.")
    if symbolic:
        notes.append("They use the weights' values, not the symbols $w_i$.")
    return notes


def thesis_document(*, digits: int | None = 2, matrix_digits: int | None = 3, decimal_comma: bool = False,
                    intervals: Intervals = "half-open", form: Form = "factored", symbolic_weights: bool = False,
                    derivations: Sequence = ()) -> str:
    """The thesis's chapter 3 as a standalone document: nine points, degree 3,
    uniform knots, centroid weights, the uniform, chord-length and centripetal
    parametrizations; 2 decimal places, 3 in the matrices, as the thesis prints."""
    from ...construction import thesis

    return document(thesis.curves(), title="Construction of a simple interpolating NURBS curve (thesis, chapter 3)",
                    digits=digits, matrix_digits=matrix_digits, decimal_comma=decimal_comma,
                    intervals=intervals, form=form, symbolic_weights=symbolic_weights, derivations=derivations)
