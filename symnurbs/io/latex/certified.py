"""The basis functions N_{i,k} on irrational knots, for documents: Cox–de Boor on
each span in interval arithmetic (certified coefficients), not in SymPy.

On the knots of chord or centripetal parameters (sums of square roots, nested ones
for centripetal) the exact expansion of :func:`symnurbs.construction.basis.basis_functions`
spends most of its time in SymPy's assumption queries -- 47 s for 8 points at
degree 5 -- and produces coefficients of thousands of nodes that a document writes
as decimals anyway.  Here each coefficient is a certified :class:`Real` whose
enclosure at a precision comes from one interval Cox–de Boor pass over the spans
at that precision (remembered), the knots enclosed from their exact values.
Zero pieces (outside a function's support) are exact zeros.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy

from ...construction.basis import nonempty_spans
from ...kernel.interval import Interval
from ...kernel.real import Real
from .typeset import as_real

__all__ = ["CertifiedBasisFunction", "certified_basis_functions"]


@dataclass(frozen=True)
class CertifiedBasisFunction:
    """N_{index,degree} with :class:`BasisFunction`'s ``pieces``: (span, coefficients
    ascending in u) per nonempty span; a zero piece is a tuple of exact zeros."""

    index: int
    degree: int
    pieces: tuple

    @property
    def spans(self) -> tuple:
        return tuple(span for span, _ in self.pieces)


def certified_basis_functions(knots, degree: int, *, lower: bool = False):
    """As :func:`~symnurbs.construction.basis.basis_functions`: the N_{i,degree}, or
    with ``lower=True`` a dict ``{k: (N_{0,k}, …)}`` for k = 0 … degree."""
    knots = tuple(sympy.sympify(u) for u in knots)
    spans = nonempty_spans(knots)
    boxes = [as_real(u) for u in knots]

    @functools.lru_cache(maxsize=16)
    def table(prec: int) -> dict:
        ends = [b.enclosure(prec) for b in boxes]
        return _cox_de_boor(knots, ends, spans, degree, prec)

    def coefficient(key, s: int, j: int) -> Real:
        return Real.certified(lambda prec: table(prec)[key][s][j])

    structure = _cox_de_boor(knots, [None] * len(knots), spans, degree, None)  # which pieces are zero
    out = {}
    for k in range(degree + 1) if lower else (degree,):
        functions = []
        for i in range(len(knots) - k - 1):
            pieces = []
            for s, j in enumerate(spans):
                span = (knots[j], knots[j + 1])
                if structure[(i, k)][s] is None:
                    pieces.append((span, (sympy.S.Zero,) * (k + 1)))
                else:
                    pieces.append((span, [coefficient((i, k), s, c) for c in range(k + 1)]))
            functions.append(CertifiedBasisFunction(i, k, tuple(pieces)))
        out[k] = tuple(functions)
    return out if lower else out[degree]


def _cox_de_boor(knots, ends, spans, degree: int, prec):
    """{(i, k): per span, the coefficients of N_{i,k} (Intervals at ``prec``), or
    ``None`` where it is zero}; with ``prec=None`` only which pieces are zero."""
    count = len(knots)

    def linear(a, b):  # (u - a) / (b - a), ascending coefficients
        if prec is None:
            return True
        d = ends[b] - ends[a]
        return [-ends[a] / d, Interval.enclose(1, prec) / d]

    def times(poly, line):
        if prec is None:
            return True
        out = [Interval.enclose(0, prec) for _ in range(len(poly) + 1)]
        for k, c in enumerate(poly):
            out[k] = out[k] + c * line[0]
            out[k + 1] = out[k + 1] + c * line[1]
        return out

    def plus(p, q):
        if p is None:
            return q
        if q is None or prec is None:
            return p
        return [x + y for x, y in zip(p, q)]

    one = True if prec is None else [Interval.enclose(1, prec)]
    result = {(i, 0): [one if i == j else None for j in spans] for i in range(count - 1)}
    for k in range(1, degree + 1):
        for i in range(count - k - 1):
            rising = knots[i + k] != knots[i]
            falling = knots[i + k + 1] != knots[i + 1]
            left = linear(i, i + k) if rising else None
            right = None
            if falling and prec is not None:  # (u_{i+k+1} - u) / (u_{i+k+1} - u_{i+1})
                d = ends[i + k + 1] - ends[i + 1]
                right = [ends[i + k + 1] / d, -Interval.enclose(1, prec) / d]
            pieces = []
            for s in range(len(spans)):
                a = result[(i, k - 1)][s] if rising else None
                b = result[(i + 1, k - 1)][s] if falling else None
                pieces.append(plus(None if a is None else times(a, left), None if b is None else times(b, right)))
            result[(i, k)] = pieces
    return result
