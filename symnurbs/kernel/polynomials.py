"""Dense univariate polynomials as tuples of coefficients in ascending powers of u.

The routines are generic: coefficients may be ``Fraction``s, intervals, exact
SymPy numbers or anything else with ring operations.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

Poly = tuple


def add(a: Poly, b: Poly) -> Poly:
    if len(a) < len(b):
        a, b = b, a
    return tuple(x + y for x, y in zip(a, b)) + tuple(a[len(b):])


def mul_linear(a: Poly, c0: Any, c1: Any) -> Poly:
    """a(u) · (c0 + c1 u)."""
    out = [x * c0 for x in a] + [a[-1] * c1]
    for k in range(len(a) - 1):
        out[k + 1] = out[k + 1] + a[k] * c1
    return tuple(out)


def linear_combination(polys: Sequence[Poly], coefficients: Sequence[Any], zero: Any) -> Poly:
    """Σ_i coefficients[i] · polys[i]."""
    size = max(len(p) for p in polys)
    out = [zero] * size
    for poly, c in zip(polys, coefficients):
        for k, x in enumerate(poly):
            out[k] = out[k] + x * c
    return tuple(out)


def evaluate(a: Poly, u: Any) -> Any:
    """Horner's rule."""
    result = a[-1]
    for x in reversed(a[:-1]):
        result = result * u + x
    return result


def derivative(a: Poly) -> Poly:
    if len(a) == 1:
        return (a[0] * 0,)
    return tuple(a[k] * k for k in range(1, len(a)))


def sub(a: Poly, b: Poly) -> Poly:
    return add(a, tuple(-y for y in b))


def mul(a: Poly, b: Poly) -> Poly:
    out = [a[0] * 0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] = out[i + j] + x * y
    return tuple(out)


def taylor_shift(a: Poly, start: Any) -> Poly:
    """The coefficients of a(start + t) in powers of t (Horner's scheme applied
    repeatedly: synthetic division by u − start)."""
    c = list(a)
    n = len(c) - 1
    for i in range(n):
        for j in range(n - 1, i - 1, -1):
            c[j] = c[j] + c[j + 1] * start
    return tuple(c)


def local(a: Poly, start: Any, width: Any) -> Poly:
    """q(t) = a(start + width·t): a span's polynomial in its local parameter t ∈ [0, 1]
    (better conditioned than the global powers of u on short spans)."""
    return tuple(c * width**k for k, c in enumerate(taylor_shift(a, start)))


def quotient_derivative(num: Poly, den: Poly, x: Any, order: int) -> Any:
    """The ``order``-th derivative of num/den at x, from num = den·f by Leibniz:
    f^(k) = (num^(k) - Σ_{j=1}^{k} C(k,j) den^(j) f^(k-j)) / den, in the
    coefficients' own arithmetic (exact, intervals, …; den(x) != 0)."""
    nums, dens = [tuple(num)], [tuple(den)]
    for _ in range(order):
        nums.append(derivative(nums[-1]))
        dens.append(derivative(dens[-1]))
    n_at = [evaluate(a, x) for a in nums]
    d_at = [evaluate(a, x) for a in dens]
    values: list = []
    for k in range(order + 1):
        acc = n_at[k]
        for j in range(1, k + 1):
            acc = acc - d_at[j] * values[k - j] * math.comb(k, j)
        values.append(acc / d_at[0])
    return values[order]
