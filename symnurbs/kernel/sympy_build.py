"""SymPy objects built from parts already known to be canonical.

SymPy's ``Add(...)`` and ``Mul(...)`` re-derive a canonical form from scratch:
``Mul.flatten`` collects and combines the powers of every factor, ``Add.flatten``
collects like terms and sorts them.  A :class:`~symnurbs.kernel.radicals.RootSum`
is canonical already -- one term per radicand class, the classes' radicals
pairwise distinct and free of one another -- so its SymPy value is assembled
directly, as ``Add.flatten`` itself assembles its result: the radical part of each
class is built once, by SymPy (``radical``, cached per class by
``RootBasis.sympy_root``); a term is ``Mul._from_args((c, *part.args))``, the
rational coefficient in front where ``Mul`` keeps it; the terms are put in the
order ``Basic.compare`` gives them (``order_key`` computes the same order with
plain tuples) and the rational term first.  The result is the same object
(``==``, same hash, same ``srepr``) that SymPy's normal construction gives;
``tests/test_sympy_native.py`` checks that on many values.  On a 50-point
centroid-weight curve ``.exact`` of every value costs 2-3 times its
``exact_text()`` instead of 10-15 times (``python -m benchmarks --only 8``).
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy

__all__ = ["radical", "order_key", "term", "root_sum"]

_QUARTER = sympy.Rational(1, 4)
#: SymPy's Rational from coprime p and q > 0, without a gcd (SymPy >= 1.13).
_coprime = getattr(sympy.Rational, "from_coprime_ints", sympy.Rational)
#: Mul and Add from arguments already in canonical order (commutative).
_mul = sympy.Mul._from_args
_add = sympy.Add._from_args


def radical(s: Fraction) -> tuple[sympy.Rational, sympy.Expr, tuple]:
    """s^(1/4) as SymPy evaluates it, split into (rational coefficient, radical
    part without a numeric factor, the part's :func:`order_key`); the radical
    part is 1 when s is a rational fourth power."""
    value = sympy.Pow(sympy.Rational(s.numerator, s.denominator), _QUARTER)
    coefficient, part = value.as_coeff_Mul()
    return coefficient, part, order_key(part)


def _rank(cls: type, ranks: dict = {}) -> tuple:
    """Where ``Basic.compare`` puts a class: by its index in SymPy's
    ``ordering_of_classes``, unlisted classes after them by name."""
    rank = ranks.get(cls)
    if rank is None:
        from sympy.core.basic import ordering_of_classes

        name = cls.__name__
        rank = ranks[cls] = (ordering_of_classes.index(name), "") if name in ordering_of_classes \
            else (len(ordering_of_classes) + 1, name)
    return rank


_MUL = _rank(sympy.Mul)


def order_key(x) -> tuple:
    """A sort key ordering SymPy objects as ``Basic.compare`` does (class, then
    the length of the hashable content, then its elements in turn) -- for the
    rationals and products of powers of rationals met here."""
    content = x._hashable_content()
    return (_rank(type(x)), len(content),
            tuple(order_key(e) if isinstance(e, sympy.Basic) else e for e in content))


def _number_key(c: sympy.Rational) -> tuple:
    """:func:`order_key` of a SymPy rational (an ``Integer``'s hashable content is
    (p,), a ``Rational``'s (p, q))."""
    if c.q == 1:
        return (_rank(type(c)), 1, (c.p,))
    return (_rank(type(c)), 2, (c.p, c.q))


def term(c: sympy.Rational, part: sympy.Expr, part_key: tuple) -> tuple[tuple, sympy.Expr]:
    """(order key, c · part) for a rational c != 0 and a radical part without
    numeric factor, in the form ``Mul`` gives it (the rational in front)."""
    if c is sympy.S.One:
        return part_key, part
    head = _number_key(c)
    if part.is_Mul:
        return (_MUL, 1 + len(part.args), (head, *part_key[2])), _mul((c, *part.args), True)
    return (_MUL, 2, (head, part_key)), _mul((c, part), True)


def root_sum(root, terms: dict[int, Fraction]) -> sympy.Expr:
    """Σ terms[k] · s_k^(1/4) (coefficients in lowest terms), where ``root(k)``
    gives :func:`radical` of s_k, and the radical parts of different k are
    distinct and free of one another (different radicand classes).

    The terms are ordered by :func:`order_key`, which orders them as SymPy's
    ``Basic.compare`` does (the order ``Add`` keeps its arguments in), so the
    ``Add`` is assembled directly; ``tests/test_sympy_native.py`` checks on many
    values that the result equals SymPy's own construction."""
    constant = None
    keyed = []
    for k, c in terms.items():
        coefficient, part, part_key = root(k)
        n, d = c.numerator, c.denominator
        if coefficient is sympy.S.One:
            value = _coprime(n, d)
        else:  # n/d and a/b in lowest terms: only cross gcds, with the (small) a and b
            a, b = int(coefficient.p), int(coefficient.q)
            g, h = math.gcd(n, b), math.gcd(a, d)
            value = _coprime((n // g) * (a // h), (d // h) * (b // g))
        if part is sympy.S.One:
            constant = value if constant is None else constant + value
        else:
            keyed.append(term(value, part, part_key))
    if not keyed:
        return sympy.S.Zero if constant is None else constant
    if len(keyed) == 1 and constant is None:
        return keyed[0][1]
    keyed.sort(key=lambda pair: pair[0])
    args = [t for _, t in keyed]
    if constant is not None and constant is not sympy.S.Zero:
        args.insert(0, constant)  # Add keeps its number first
    return _add(args, True)
