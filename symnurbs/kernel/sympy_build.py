"""SymPy objects built from parts already known to be canonical.

SymPy's ``Add(...)`` and ``Mul(...)`` re-derive a canonical form from scratch:
``Mul.flatten`` collects and combines the powers of every factor, ``Add.flatten``
collects like terms and sorts them.  A :class:`~symnurbs.kernel.radicals.RootSum`
is canonical already -- one term per radicand class, the classes' radicals
pairwise distinct and free of one another -- so its SymPy value is assembled
directly, as ``Add.flatten`` itself assembles its result: the radical part of each
class is built once, by SymPy (``radical``, cached per class by
``RootBasis.sympy_root``, with what its terms need precomputed); a term is
``Mul(c, *part.args)``, the rational coefficient in front where ``Mul`` keeps it,
built slot by slot as ``Basic.__new__`` builds it (checked against SymPy's own
constructors at import); the terms are put in the order ``Basic.compare`` gives
them (a flat tuple key per term) and the rational term first.  A quotient of a sum
by one term, the shape of the coordinate functions' values, is assembled the same
way (``quotient``).  The result is the same object (``==``, same hash, same
``srepr``) that SymPy's normal construction gives; ``tests/test_sympy_native.py``
checks that on many values.  On a 50-point centroid-weight curve ``.exact`` of
every value costs 2-3 times its ``exact_text()`` (``python -m benchmarks --only
8``; 5.5-7 times before issue 20, 10-15 before issue 15).  Much of what remains is
Python's garbage collector walking the new objects, which strings do not have.
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy

__all__ = ["Radical", "radical", "order_key", "term", "root_sum", "quotient"]

_QUARTER = sympy.Rational(1, 4)
#: SymPy's Rational from coprime p and q > 0, without a gcd (SymPy >= 1.13).
_coprime = getattr(sympy.Rational, "from_coprime_ints", sympy.Rational)
#: Mul and Add from arguments already in canonical order (commutative).
_mul = sympy.Mul._from_args
_add = sympy.Add._from_args


class Radical(tuple):
    """s^(1/4) as SymPy evaluates it: the tuple (rational coefficient, radical
    part without a numeric factor, the part's :func:`order_key`), the part 1 when
    s is a rational fourth power; with what :func:`root_sum` needs of every term
    of its class, computed once: the coefficient as ints ``a``, ``b``, the
    arguments ``rest`` that follow c in a term ``Mul(c, *rest)`` and ``length``,
    that Mul's number of arguments, and ``bare``, the sort key of the term of
    coefficient 1 (the part itself)."""

    def __new__(cls, coefficient: sympy.Rational, part: sympy.Expr):
        key = order_key(part)
        self = super().__new__(cls, (coefficient, part, key))
        self.a, self.b = int(coefficient.p), int(coefficient.q)
        self.rest = part.args if part.is_Mul else (part,)
        self.length = 1 + len(self.rest)
        # A term c·part is Mul(c, *rest), ordered by (Mul, length, c, *rest); c = 1
        # leaves the part alone: a Mul(*rest) sorts after every Mul(c, *rest) of its
        # length (a number sorts before a Pow), a Pow before every Mul.
        head = (_MUL, len(self.rest)) if part.is_Mul else (key[0], 0)
        self.bare = (*head, _AFTER_NUMBERS, 0, 0, key)
        return self


def radical(s: Fraction) -> Radical:
    """s^(1/4) as SymPy evaluates it, split into (rational coefficient, radical
    part without a numeric factor, the part's :func:`order_key`), a
    :class:`Radical`; the radical part is 1 when s is a rational fourth power."""
    value = sympy.Pow(sympy.Rational(s.numerator, s.denominator), _QUARTER)
    return Radical(*value.as_coeff_Mul())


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


#: a rank above every number class's: Pow's (numbers come first in SymPy's order of classes)
_AFTER_NUMBERS = _rank(sympy.Pow)
_RATIONAL = _rank(sympy.Rational)


def _raw_term():
    """``term(p, q, rest)``: ``Mul(Rational(p, q), *rest)`` for coprime p, q > 1 (a
    plain ``Rational``, not an ``Integer`` nor ½) and canonical ``rest``, built as
    ``Basic.__new__`` builds objects (its three slots, and ``p``, ``q`` or
    ``is_commutative``), without the two calls of SymPy's own constructors per
    object (half the cost of a term).  Used only if a sample built so equals
    SymPy's in every slot; else SymPy's ``from_coprime_ints`` and ``_from_args``."""
    new, rational, mul = object.__new__, sympy.Rational, sympy.Mul
    r_assumptions, m_assumptions = rational.default_assumptions, mul.default_assumptions

    def raw(p: int, q: int, rest: tuple) -> sympy.Expr:
        c = new(rational)
        c._assumptions, c._mhash, c._args, c.p, c.q = r_assumptions, None, (), p, q
        m = new(mul)
        m._assumptions, m._mhash, m._args, m.is_commutative = m_assumptions, None, (c, *rest), True
        return m

    def safe(p: int, q: int, rest: tuple) -> sympy.Expr:
        return _mul((_coprime(p, q), *rest), True)

    rest = (sympy.sqrt(2), sympy.Pow(3, _QUARTER))
    ours, theirs = raw(-7**40, 10**30, rest), safe(-7**40, 10**30, rest)

    def slots(x):
        names = {n for cls in type(x).__mro__ for n in getattr(cls, "__slots__", ()) if n != "_mhash"}
        return sorted((n, getattr(x, n, None)) for n in names if n != "__weakref__")

    same = (slots(ours) == slots(theirs) and slots(ours.args[0]) == slots(theirs.args[0])
            and sympy.srepr(ours) == sympy.srepr(theirs) and hash(ours) == hash(theirs) and ours == theirs)
    return raw if same else safe


_term = _raw_term()


def root_sum(root, terms: dict[int, Fraction]) -> sympy.Expr:
    """Σ terms[k] · s_k^(1/4) (coefficients in lowest terms), where ``root(k)``
    gives :func:`radical` of s_k, and the radical parts of different k are
    distinct and free of one another (different radicand classes).

    The terms are ordered as SymPy's ``Basic.compare`` orders them (the order
    ``Add`` keeps its arguments in), so the ``Add`` is assembled directly.  The
    sort key of a term ``Mul(c, *rest)`` is flat: (Mul, its length, c's class,
    c.p, c.q, the part's :func:`order_key`).  ``Basic.compare`` orders Muls by
    their number of arguments, then compares the arguments in turn, c first;
    terms of one length have parts of one shape, ordered as their keys are.
    ``tests/test_sympy_native.py`` checks on many values that the result equals
    SymPy's own construction (and its ``srepr``)."""
    constant = None
    keys, made = [], []
    one = sympy.S.One
    for k, c in terms.items():
        entry = root(k)
        coefficient, part, key = entry
        n, d = c.numerator, c.denominator
        if coefficient is not one:  # n/d and a/b in lowest terms: only cross gcds, with the (small) a and b
            a, b = entry.a, entry.b
            g, h = math.gcd(n, b), math.gcd(a, d)
            n, d = (n // g) * (a // h), (d // h) * (b // g)
        if part is one:
            value = _coprime(n, d)
            constant = value if constant is None else constant + value
        elif d != 1 and (d != 2 or n != 1):  # a plain Rational (not an Integer, not S.Half)
            keys.append((_MUL, entry.length, _RATIONAL, n, d, key))
            made.append(_term(n, d, entry.rest))
        else:
            value = _coprime(n, d)
            if value is one:
                keys.append(entry.bare)
                made.append(part)
            else:
                keys.append((_MUL, entry.length, _rank(type(value)), n, d, key))
                made.append(_mul((value, *entry.rest), True))
    if not made:
        return sympy.S.Zero if constant is None else constant
    if len(made) == 1 and constant is None:
        return made[0]
    args = [made[i] for i in sorted(range(len(keys)), key=keys.__getitem__)]
    if constant is not None and constant is not sympy.S.Zero:
        args.insert(0, constant)  # Add keeps its number first
    return _add(args, True)


_reciprocals: dict = {}


def quotient(num: sympy.Expr, den: sympy.Expr) -> sympy.Expr:
    """``num / den`` as SymPy's division gives it, for the values of two canonical
    root sums, assembled directly in the common case: a sum ``num`` (an ``Add``)
    over one term ``c · part`` (a radical part of one class).  SymPy writes
    1/part as a rational times products of powers with exponents in (0, 1) (its
    own ``1 / part``, computed once per part), and keeps the sum as one opaque
    factor: ``Mul(r/c, *powers, num)``, the number first and the sum last, as
    ``Basic.compare`` orders the classes (Pow before Add).  Every other shape
    goes through SymPy's division; ``tests/test_sympy_native.py`` checks both
    against SymPy's own."""
    if not num.is_Add or den.is_Add or den.is_Rational:
        return num / den
    c, part = den.as_coeff_Mul()
    inverse = _reciprocals.get(part)
    if inverse is None:
        inverse = _reciprocals[part] = (sympy.S.One / part).as_coeff_Mul()
        if len(_reciprocals) > 4096:  # parts of one basis; bounded all the same
            _reciprocals.clear()
            _reciprocals[part] = inverse
    r, powers = inverse
    if powers.is_Rational or powers.is_Add:
        return num / den
    coefficient = r / c
    factors = powers.args if powers.is_Mul else (powers,)
    head = () if coefficient is sympy.S.One else (coefficient,)
    return _mul((*head, *factors, num), True)
