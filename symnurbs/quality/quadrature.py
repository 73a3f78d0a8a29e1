"""Tanh–sinh quadrature of fixed-point integrands, bit for bit ``mpmath.quad``.

The metrics integrate span polynomials evaluated in fixed point
(:mod:`symnurbs.quality.numeric_form`).  ``mpmath.quad(f, [lo, hi], error=True)``
spends most of its time outside the integrand: it maps every node to [lo, hi]
as mpf objects, the integrand turns each node back into a fixed-point integer,
and its result into an mpf again.  :func:`tanh_sinh` runs the same rule with the
same nodes, the same sums and the same error estimate, so that value and error
are the very numbers ``mpmath.quad`` returns, but

* the nodes of each interval are mapped once, on raw mpf tuples, and kept as
  fixed-point integers (the metrics integrate over [0, 1] on every span, and over
  the same pieces for the speed, the bending and the distances);
* the integrand takes the fixed-point node and returns ``(mantissa, exponent)``
  of its value, rounded once to the working precision as ``mpf((m, e))`` would be;
* the step sums are ``mpf_sum`` of exact products, as ``mpmath.fdot`` does.

``tests/test_quality_quadrature.py`` holds it against ``mpmath.quad`` on the
metrics' own integrands.
"""

from __future__ import annotations

from typing import Callable

from mpmath import mp, mpf
from mpmath.libmp import finf, from_int, from_man_exp, fzero, mpf_add, mpf_div, mpf_mul, mpf_shift, mpf_sub, mpf_sum, to_int

__all__ = ["tanh_sinh", "fixed_nodes"]

_NODES: dict = {}
_SEEN: set = set()


def fixed_nodes(lo: mpf, hi: mpf, degree: int, prec: int, fix: int) -> list[tuple[int, tuple]]:
    """The tanh–sinh nodes of ``degree`` on [lo, hi] at ``prec`` (as ``mpmath.quad``
    makes them: the standard nodes mapped by x → (hi+lo)/2 + (hi−lo)/2·x at prec+20
    bits), as (fixed-point node, raw weight) pairs; cached."""
    key = (lo._mpf_, hi._mpf_, degree, prec, fix)
    nodes = _NODES.get(key)
    if nodes is None:
        rule = mp._tanh_sinh
        work = prec + 20
        orig = mp.prec
        try:
            mp.prec = work
            if (degree, prec) not in rule.standard_cache:
                rule.standard_cache[degree, prec] = rule.calc_nodes(degree, prec)
            standard = rule.standard_cache[degree, prec]
            a, b = lo._mpf_, hi._mpf_
            if (lo, hi) == (-1, 1):
                nodes = [(to_int(mpf_shift(x._mpf_, fix)), w._mpf_) for x, w in standard]
            else:  # C = (b − a)/2, D = (b + a)/2, (x, w) → (D + C·x, C·w), as mpf operations round them
                two = from_int(2)
                c = mpf_div(mpf_sub(b, a, work, "n"), two, work, "n")
                d = mpf_div(mpf_add(b, a, work, "n"), two, work, "n")
                nodes = [(to_int(mpf_shift(mpf_add(d, mpf_mul(c, x._mpf_, work, "n"), work, "n"), fix)),
                          mpf_mul(c, w._mpf_, work, "n")) for x, w in standard]
        finally:
            mp.prec = orig
        # kept from the second use of an interval on (as mpmath does): [0, 1] and the
        # speed's extrema recur, the distance's pieces mostly not; bounded in memory
        if key in _SEEN:
            if len(_NODES) > 512:
                _NODES.clear()
            _NODES[key] = nodes
        else:
            if len(_SEEN) > 8192:
                _SEEN.clear()
            _SEEN.add(key)
    return nodes


def tanh_sinh(integrand: Callable[[int], tuple[int, int] | None], lo: mpf, hi: mpf, fix: int) -> tuple[mpf, mpf]:
    """∫_lo^hi as ``mpmath.quad(f, [lo, hi], error=True)`` at the current precision,
    for f(x) = m·2^e with ``(m, e) = integrand(x·2^fix as an integer)`` (``None``:
    +∞).  Returns (value, error estimate), the same mpf numbers."""
    rule = mp._tanh_sinh
    prec = mp.prec
    epsilon = mp.eps / 8
    max_degree = rule.guess_degree(prec)
    lo, hi = mp.convert(lo), mp.convert(hi)
    try:
        mp.prec = prec + 20
        work = mp.prec
        total = err = mp.zero
        if lo != hi:
            results = []
            for degree in range(1, max_degree + 1):
                products = []
                for x, w in fixed_nodes(lo, hi, degree, prec, fix):
                    value = integrand(x)
                    products.append(mpf_mul(w, finf if value is None else from_man_exp(value[0], value[1], work, "n")))
                h = mpf(2) ** (-degree)
                s = results[-1] / (h * 2) if results else mp.zero
                s += mp.make_mpf(mpf_sum(products, work, "n") if products else fzero)
                results.append(h * s)
                if degree > 1:
                    err = rule.estimate_error(results, prec, epsilon)
                    if err <= epsilon:
                        break
            total += results[-1]
            err = mp.zero + err
    finally:
        mp.prec = prec
    return +total, err
