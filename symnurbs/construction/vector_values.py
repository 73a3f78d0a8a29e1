"""H, U and w as :class:`Real` values: what every writer reads (``curve.parameter_values``,
``curve.knot_values``, ``curve.weight_values``).

``curve.parameters``, ``curve.knots`` and ``curve.weights`` are exact SymPy
numbers; on chord-length or centripetal parameters and centroid knots they have
Θ(n²) terms, and enclosing or printing them through SymPy took minutes on long
curves.  These values are the same numbers, read from the lazy forms the
construction already has (:mod:`symnurbs.kernel.root_forms`): a rational value is
``Real.rational``; an irrational one certifies its decimals from enclosures of
the whole vector computed once per precision, writes its exact text from the
canonical parts (:func:`symnurbs.kernel.form_text.form_texts`, no SymPy), and
builds ``.exact`` (SymPy) only when asked, from the SymPy vector itself.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable, Sequence

import sympy

from ..kernel.form_text import FormEnclosures, form_texts
from ..kernel.interval import Interval
from ..kernel.radicals import RootBasis
from ..kernel.real import Real

__all__ = ["vector_values", "weight_values"]


def vector_values(forms: Sequence, rational: Sequence[Fraction] | None,
                  exact: Callable[[], Sequence[sympy.Expr]]) -> tuple[Real, ...]:
    """One :class:`Real` per form: ``rational`` gives the values where the whole
    vector is rational; ``exact()`` the SymPy vector (built on first use of any
    value's ``.exact``)."""
    if rational is not None:
        return tuple(Real.rational(q) for q in rational)
    boxes = FormEnclosures(forms)
    texts: list[str] = []

    def text(i: int) -> str:
        if not texts:
            texts.extend(form_texts(forms))
        return texts[i]

    out = []
    for i, form in enumerate(forms):
        q = form.rational()
        if q is not None:
            out.append(Real.rational(q))
            continue
        out.append(Real(
            exact_fn=lambda i=i: exact()[i],
            enclose=lambda prec, i=i: boxes.at(prec)[i],
            text_fn=lambda i=i: text(i),
            zero=False,  # a partial sum of positive roots over a positive total
        ))
    return tuple(out)


def weight_values(radicands: Sequence[Fraction], exact: Callable[[], Sequence[sympy.Expr]]) -> tuple[Real, ...]:
    """w_i = r_i^(1/4) as :class:`Real`\\ s: rational where r_i is a fourth power of
    a rational, else enclosed by two square roots and written as a canonical
    fourth root (``53380**(1/4)/6``)."""
    basis: list[RootBasis] = []

    def text(r: Fraction) -> str:
        if not basis:
            basis.append(RootBasis())
            basis[0].classify(Fraction(1))
        return basis[0].root(r).to_text()

    out = []
    for i, r in enumerate(radicands):
        num, den = _fourth_root(r.numerator), _fourth_root(r.denominator)
        if num is not None and den is not None:
            out.append(Real.rational(Fraction(num, den)))
            continue
        out.append(Real(
            exact_fn=lambda i=i: exact()[i],
            enclose=lambda prec, r=r: Interval.enclose(r, prec).sqrt().sqrt(),
            text_fn=lambda r=r: text(r),
            zero=False,
        ))
    return tuple(out)


def _fourth_root(n: int) -> int | None:
    root, exact = sympy.integer_nthroot(n, 4)
    return int(root) if exact else None
