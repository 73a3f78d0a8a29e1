"""Exact text and shared enclosures of lazy root forms (:mod:`.root_forms`): the
chord-length and centripetal parameters and the averaging and centroid knots as
their writers need them, without SymPy.

:func:`form_texts` writes each form in canonical parts: a Q-combination of
fourth roots (:class:`~symnurbs.kernel.radicals.RootSum`, equal roots and roots
of one class merged) plus, for each total a partial sum is divided by, one
numerator over that total: ``(3*2**(1/4) + 5**(1/4))/(2*2**(1/4) + 4*5**(1/4))``.
The partial sums of a vector are one running sum (O(number of classes) per
step), so writing a whole vector costs its text and little more; SymPy's printer
took seconds on the same values (their expanded trees have Θ(n²) nodes).

:class:`FormEnclosures` encloses all the forms of a vector at once per precision
(each node once), so certifying the decimals of n values costs O(n) per
precision instead of O(n) per value.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Sequence

from .decimal_text import fraction_text
from .interval import Interval
from .radicals import RootBasis, RootSum
from .root_forms import Const, Form, Root, _Add, _evaluate, _Prefix, _Quot, _Scale, enclose_forms

__all__ = ["form_texts", "FormEnclosures"]


class _Nested(ArithmeticError):
    """A quotient by a value that is itself a quotient: written from the graph."""


class _Grouped:
    """plain + Σ_g numerator_g / denominator_g, every part a RootSum; a
    denominator is known by the id of its RootSum (kept alive by the memo)."""

    __slots__ = ("plain", "groups")

    def __init__(self, plain: RootSum, groups: dict):
        self.plain, self.groups = plain, groups

    def __add__(self, other: _Grouped) -> _Grouped:
        groups = dict(self.groups)
        for key, (den, num) in other.groups.items():
            if key in groups:
                groups[key] = (den, groups[key][1] + num)
            else:
                groups[key] = (den, num)
        return _Grouped(self.plain + other.plain, groups)

    def __mul__(self, q) -> _Grouped:
        return _Grouped(self.plain * q, {k: (d, n * q) for k, (d, n) in self.groups.items()})

    def __truediv__(self, other) -> _Grouped:
        if isinstance(other, (int, Fraction)):
            return self * (1 / Fraction(other))
        if other.groups:
            raise _Nested("a quotient by a quotient")
        den = other.plain
        q = den.rational_value()
        if q is not None:
            if not q:
                raise ZeroDivisionError("a form divided by zero")
            return self * (1 / q)
        if self.groups:
            raise _Nested("a quotient of a quotient")
        return _Grouped(self.plain * 0, {id(den): (den, self.plain)})

    def text(self) -> str:
        parts = [] if self.plain.is_zero() else [self.plain.to_text()]
        for den, num in self.groups.values():
            if num.is_zero():
                continue
            ratio = num.ratio_to(den)
            if ratio is not None:
                parts.append(fraction_text(ratio))
            else:
                parts.append(f"({num.to_text()})/({den.to_text()})")
        return " + ".join(parts).replace(" + -", " - ") if parts else "0"


def form_texts(forms: Sequence[Form]) -> list[str]:
    """Each form as a string ``sympy.sympify`` parses to its exact value (``**``
    for powers; with ``^`` for ``**`` also the notation ``symnurbs check``
    reads), in canonical parts where the form is a sum of quotients by totals,
    else written from the graph as it is."""
    basis = RootBasis()
    basis.classify(Fraction(1))
    roots: dict[Fraction, RootSum] = {}

    def leaf(node):
        if type(node) is Const:
            return _Grouped(basis.constant(node.value), {})
        key = node.key()
        value = roots.get(key)
        if value is None:
            value = roots[key] = basis.root(key)
        return _Grouped(value, {})

    try:
        return [v.text() for v in _evaluate(forms, leaf)]
    except _Nested:
        return [graph_text(f) for f in forms]


def graph_text(form: Form) -> str:
    """The form written node by node (no merging): exact, sympify-able."""
    t = type(form)
    if t is Const:
        return fraction_text(form.value)
    if t is Root:
        return f"({fraction_text(form.radicand)})**(1/{form.index})"
    if t is _Prefix:
        return "(" + " + ".join(graph_text(r) for r in form.roots[:form.count]) + ")"
    if t is _Add:
        return f"({graph_text(form.a)} + {graph_text(form.b)})"
    if t is _Scale:
        return f"({fraction_text(form.q)})*{graph_text(form.a)}"
    if t is _Quot:
        return f"{graph_text(form.a)}/{graph_text(form.b)}"
    raise TypeError(f"not a form: {form!r}")


class FormEnclosures:
    """Enclosures of every form of a vector at a precision, computed together
    once per precision (the graph's nodes each once) and kept."""

    def __init__(self, forms: Sequence[Form]):
        self.forms = tuple(forms)
        self._by_prec: dict[int, list[Interval]] = {}

    def at(self, prec: int) -> list[Interval]:
        boxes = self._by_prec.get(prec)
        if boxes is None:
            boxes = self._by_prec[prec] = enclose_forms(self.forms, prec)
        return boxes
