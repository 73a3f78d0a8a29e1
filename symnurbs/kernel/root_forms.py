"""Lazy sums of roots: chord-length and centripetal parameters and centroid knots
as small expression graphs over the roots d^(1/2), d^(1/4) of rationals, with
exact order and rationality decided without SymPy.

The formulas of the parameter and knot vectors (partial sums of chord lengths
over their total, averages of parameters) run unchanged on :data:`FORMS`, the
:class:`~symnurbs.kernel.arithmetic.Arithmetic` of this module: every operation
makes one node (a partial sum is the previous one plus a root), so a whole
vector costs O(n) nodes, where the expanded SymPy values have Θ(n²) terms.
Exact questions expand only the values they are asked about:

- :class:`FormOrder` compares two values exactly: the difference expands into
  Q-combinations of roots over at most a few positive denominators (the totals);
  with one denominator the sign is that of a Q-linear combination of fourth roots
  (:class:`~symnurbs.kernel.radicals.RootSum`, canonical, so zero is decided
  exactly), with two the denominators are multiplied through in
  :class:`~symnurbs.kernel.radical_field.RadicalField`;
- :func:`rational_values` gives the values as ``Fraction``\\ s when all the roots
  of a vector lie in one class (r_k = t_k^4·s: then every quotient of its sums is
  rational, and, for the parameters, only then).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable, Sequence

from .arithmetic import Arithmetic
from .interval import Interval, ladder
from .radical_field import FieldTooLarge, RadicalField
from .radicals import RootBasis, RootSum

__all__ = ["Form", "FORMS", "FormOrder", "rational_values", "enclose_forms", "Undecided"]


class Undecided(ArithmeticError):
    """The order of two forms is beyond this module (a nested quotient, or the
    field arithmetic's budget): the caller decides another way."""


class Form:
    """A node of the graph: a rational, a root, a sum, a rational multiple or a quotient."""

    __slots__ = ()

    def __add__(self, other):
        other = _lift(other)
        if other is NotImplemented:
            return NotImplemented
        if type(self) is Const and type(other) is Const:
            return Const(self.value + other.value)
        if type(other) is Const and not other.value:
            return self
        if type(self) is Const and not self.value:
            return other
        if type(other) is Root:
            if type(self) is _Prefix:
                return self.extend(other)
            if type(self) is Root:
                return _Prefix([self], 1).extend(other)
        return _Add(self, other)

    __radd__ = __add__

    def __neg__(self):
        return self * -1

    def __sub__(self, other):
        other = _lift(other)
        if other is NotImplemented:
            return NotImplemented
        return self + other * -1

    def __rsub__(self, other):
        return _lift(other) - self

    def __mul__(self, q):
        if type(q) is Const:
            q = q.value
        if not isinstance(q, (int, Fraction)):
            return NotImplemented
        if type(self) is Const:
            return Const(self.value * q)
        return _Scale(self, Fraction(q))

    __rmul__ = __mul__

    def __truediv__(self, other):
        if type(other) is Const:
            other = other.value
        if isinstance(other, (int, Fraction)):
            if not other:
                raise ZeroDivisionError("form divided by zero")
            return self * (1 / Fraction(other))
        if isinstance(other, Form):
            return _Quot(self, other)
        return NotImplemented

    def rational(self) -> Fraction | None:
        """The value when the node is a rational constant, else None (a sum of
        roots may still be rational: :func:`rational_values` decides that)."""
        return self.value if type(self) is Const else None


class Const(Form):
    __slots__ = ("value",)

    def __init__(self, value):
        self.value = Fraction(value)

    def __repr__(self) -> str:
        return f"Const({self.value})"


class Root(Form):
    """d^(1/index) for a rational d > 0 and index 2 or 4."""

    __slots__ = ("radicand", "index")

    def __init__(self, radicand: Fraction, index: int):
        self.radicand, self.index = Fraction(radicand), index

    def key(self) -> Fraction:
        """The radicand of the same number as a fourth root."""
        return self.radicand ** (4 // self.index)


class _Prefix(Form):
    """The partial sum of the first ``count`` roots of a shared list: a running
    sum S_1, S_2, ... of n roots is n such nodes over one list, and a
    difference of partial sums telescopes (:meth:`FormOrder.compare` expands
    only the roots between the smallest and the largest count)."""

    __slots__ = ("roots", "count")

    def __init__(self, roots: list, count: int):
        self.roots, self.count = roots, count

    def extend(self, root: Root) -> Form:
        roots = self.roots
        if self.count == len(roots):
            roots.append(root)
            return _Prefix(roots, self.count + 1)
        if roots[self.count] is root:
            return _Prefix(roots, self.count + 1)
        return _Add(self, root)


class _Add(Form):
    __slots__ = ("a", "b")

    def __init__(self, a, b):
        self.a, self.b = a, b


class _Scale(Form):
    __slots__ = ("a", "q")

    def __init__(self, a, q):
        self.a, self.q = a, q


class _Quot(Form):
    __slots__ = ("a", "b")

    def __init__(self, a, b):
        self.a, self.b = a, b


def _lift(value):
    if isinstance(value, Form):
        return value
    if isinstance(value, (int, Fraction)):
        return Const(value)
    return NotImplemented


def _root(q: Fraction, index: int) -> Form:
    q = Fraction(q)
    if q < 0:
        raise ValueError(f"radicand must not be negative, got {q}")
    return Root(q, index) if q else Const(0)


#: The arithmetic whose numbers are forms: ``parameter_vector(points, "chord", arithmetic=FORMS)``.
FORMS = Arithmetic(constant=Const, sqrt=lambda q: _root(q, 2), root4=lambda q: _root(q, 4))


# -- evaluation --------------------------------------------------------------------


def _evaluate(forms: Sequence[Form], leaf: Callable[[Form], object]) -> list:
    """The value of every form, each node evaluated once (iteratively: a partial
    sum of n roots is a chain n nodes deep); ``leaf`` gives constants and roots."""
    memo: dict[int, object] = {}
    for top in forms:
        stack = [top]
        while stack:
            node = stack[-1]
            if id(node) in memo:
                stack.pop()
                continue
            t = type(node)
            if t is Const or t is Root:
                memo[id(node)] = leaf(node)
                stack.pop()
                continue
            if t is _Prefix:
                children = _prefix_children(node, memo)
            else:
                children = (node.a,) if t is _Scale else (node.a, node.b)
            pending = [c for c in children if id(c) not in memo]
            if pending:
                stack.extend(pending)
                continue
            stack.pop()
            if t is _Prefix:
                memo[id(node)] = _prefix_value(node, memo)
            elif t is _Add:
                memo[id(node)] = memo[id(node.a)] + memo[id(node.b)]
            elif t is _Scale:  # by integers: exact in any number type, no enclosure of 1/3
                q = node.q
                value = memo[id(node.a)] * q.numerator
                memo[id(node)] = value / q.denominator if q.denominator != 1 else value
            else:
                memo[id(node)] = memo[id(node.a)] / memo[id(node.b)]
    return [memo[id(f)] for f in forms]


def _prefix_children(node: _Prefix, memo: dict) -> tuple:
    """The roots a partial sum still needs: the partial sums of one list are
    evaluated as one running sum (memoised under ("sums", id(list))), so each
    root is asked for once."""
    done = memo.get(("sums", id(node.roots)), ())
    return tuple(r for r in node.roots[len(done):node.count] if id(r) not in memo)


def _prefix_value(node: _Prefix, memo: dict):
    roots = node.roots
    done = memo.setdefault(("sums", id(roots)), [])
    while len(done) < node.count:
        value = memo[id(roots[len(done)])]
        done.append(value if not done else done[-1] + value)
    return done[node.count - 1]


def enclose_forms(forms: Sequence[Form], prec: int) -> list[Interval]:
    """Rigorous enclosures of the forms at ``prec`` bits, by their own formulas."""

    def leaf(node):
        if type(node) is Const:
            return Interval.enclose(node.value, prec)
        root = Interval.enclose(node.radicand, prec).sqrt()
        return root if node.index == 2 else root.sqrt()

    return _evaluate(forms, leaf)


class _Mixed(Exception):
    pass


class _Graded:
    """c · σ^e, σ the fourth root of one class representative s (e in Z)."""

    __slots__ = ("c", "e")

    def __init__(self, c: Fraction, e: int):
        self.c, self.e = c, e

    def __add__(self, other):
        if not other.c:
            return self
        if not self.c:
            return other
        if self.e != other.e:
            raise _Mixed
        return _Graded(self.c + other.c, self.e)

    def __mul__(self, q):
        return _Graded(self.c * q, self.e)

    def __truediv__(self, other):
        if isinstance(other, int):
            return _Graded(self.c / other, self.e)
        return _Graded(self.c / other.c, self.e - other.e)


def rational_values(forms: Sequence[Form]) -> tuple[Fraction, ...] | None:
    """The forms' values as ``Fraction``\\ s when the roots among them all lie in
    one class of fourth roots (so that every quotient of homogeneous sums is
    rational), else None.  Linear in the size of the graph."""
    roots: list[Root] = []
    seen: set[int] = set()
    lists: dict[int, tuple[list, int]] = {}  # the partial sums' lists: the longest count used
    for top in forms:
        stack = [top]
        while stack:
            node = stack.pop()
            if id(node) in seen:
                continue
            seen.add(id(node))
            t = type(node)
            if t is Root:
                roots.append(node)
            elif t is _Scale:
                stack.append(node.a)
            elif t is _Prefix:
                _, count = lists.get(id(node.roots), (None, 0))
                lists[id(node.roots)] = (node.roots, max(count, node.count))
            elif t is not Const:
                stack.extend((node.a, node.b))
    for shared, count in lists.values():  # the roots of the partial sums
        for node in shared[:count]:
            if id(node) not in seen:
                seen.add(id(node))
                roots.append(node)
    if not roots:
        return tuple(f.value for f in forms)
    basis = RootBasis()
    basis.classify(Fraction(1))
    first, _ = basis.classify(roots[0].key())
    factors: dict[int, Fraction] = {}
    for root in roots:
        k, t = basis.classify(root.key())
        if k != first:
            return None
        factors[id(root)] = t
    rational_class = basis.representatives[first] == 1

    def leaf(node):
        if type(node) is Const:
            return _Graded(node.value, 0)
        return _Graded(factors[id(node)], 0 if rational_class else 1)

    try:
        values = _evaluate(forms, leaf)
    except (_Mixed, ZeroDivisionError):
        return None
    if any(v.c and v.e for v in values):
        return None
    return tuple(v.c for v in values)


# -- exact order ---------------------------------------------------------------------


class FormOrder:
    """Exact comparison of forms (one instance per construction: it keeps the
    classes of the roots met and the expanded denominators)."""

    def __init__(self):
        self.basis = RootBasis()
        self.basis.classify(Fraction(1))
        self._one = self.basis.root(Fraction(1))
        self._roots: dict[int, RootSum] = {}  # by the id of the Root node ...
        self._keep: list[Root] = []  # ... kept alive here
        self._denominators: dict[int, tuple[Form, RootSum]] = {}
        self._signs: dict[int, int] = {}

    def compare(self, a: Form, b: Form) -> int:
        """-1, 0 or +1 as a < b, a = b or a > b; :class:`Undecided` when it cannot tell."""
        groups = self._expand(_lift(a) - _lift(b))
        plain = groups.pop(None, None)
        if plain is None:
            plain = self.basis.zero()
        if not groups:
            return self._sign_of_sum(plain)
        if len(groups) == 1:
            (key, numerator), = groups.items()
            q = plain.rational_value()
            if q is not None:  # (q·D + N) / D
                sign = self._denominator_sign(key)
                return sign * self._sign_of_sum(self._denominator(key) * q + numerator if q else numerator)
        return self._sign_in_field(plain, groups)

    # expansion into {denominator: numerator}
    def _expand(self, form: Form) -> dict:
        """{denominator key or None: the numerator as a RootSum}.  Partial sums
        are collected per list first and expanded by suffix sums of their
        coefficients, so a difference of nearby partial sums costs the roots
        between them only."""
        linear: dict = {}
        prefixes: dict = {}
        stack = [(form, Fraction(1), None)]
        while stack:
            node, c, group = stack.pop()
            t = type(node)
            if t is _Prefix:
                key = (group, id(node.roots))
                entry = prefixes.get(key)
                if entry is None:
                    entry = prefixes[key] = (node.roots, {})
                counts = entry[1]
                counts[node.count] = counts.get(node.count, 0) + c
            elif t is _Add:
                stack.append((node.a, c, group))
                stack.append((node.b, c, group))
            elif t is _Scale:
                stack.append((node.a, c * node.q, group))
            elif t is _Quot:
                if group is not None:
                    raise Undecided("a quotient inside a quotient")
                key = id(node.b)
                if key not in self._denominators:
                    self._denominators[key] = (node.b, None)
                stack.append((node.a, c, key))
            elif t is Root:
                terms = linear.setdefault(group, {})
                terms[node] = terms.get(node, 0) + c
            else:
                terms = linear.setdefault(group, {})
                terms[None] = terms.get(None, 0) + c * node.value
        for (group, _), (roots, counts) in prefixes.items():
            terms = linear.setdefault(group, {})
            running = 0
            ordered = sorted(counts, reverse=True)
            for a, b in zip(ordered, ordered[1:] + [0]):
                running += counts[a]  # the coefficient of roots[b:a]
                if running:
                    for root in roots[b:a]:
                        terms[root] = terms.get(root, 0) + running
        return {group: self._root_sum(terms) for group, terms in linear.items()}

    def _root_sum(self, terms: dict) -> RootSum:
        total = self.basis.zero()
        by_class: dict[int, Fraction] = {}
        for k, c in terms.items():
            if not c:
                continue
            if k is None:
                root = self._one
            else:
                root = self._roots.get(id(k))
                if root is None:
                    root = self._roots[id(k)] = self.basis.root(k.key())
                    self._keep.append(k)
            (cls, t), = root.terms.items()
            by_class[cls] = by_class.get(cls, 0) + c * t
        if by_class:
            total = RootSum(self.basis, by_class)
        return total

    def _denominator(self, key: int) -> RootSum:
        node, value = self._denominators[key]
        if value is None:
            groups = self._expand(node)
            if set(groups) - {None}:
                raise Undecided("a quotient in a denominator")
            value = groups.get(None, self.basis.zero())
            if value.is_zero():
                raise ZeroDivisionError("a denominator of the vector is zero")
            self._denominators[key] = (node, value)
        return value

    def _denominator_sign(self, key: int) -> int:
        """The sign of a denominator (a total: one enclosure of its graph tells,
        without expanding it)."""
        sign = self._signs.get(key)
        if sign is None:
            sign = enclose_forms([self._denominators[key][0]], 128)[0].sign()
            if not sign:
                sign = self._sign_of_sum(self._denominator(key))
            self._signs[key] = sign
        return sign

    @staticmethod
    def _refine(enclose: Callable[[int], Interval]) -> int:
        for prec in ladder(128):
            sign = enclose(prec).sign()
            if sign is not None:
                return sign
        raise Undecided("a nonzero difference the enclosures cannot sign")

    def _sign_of_sum(self, value: RootSum) -> int:
        if value.is_zero():
            return 0
        return self._refine(value.enclose)

    def _sign_in_field(self, plain: RootSum, groups: dict) -> int:
        """Σ N_g/D_g + N_0 over two or more positive denominators: zero exactly when
        N_0·Π D + Σ N_g·Π_{h≠g} D_h is, in the field of the fourth roots of the primes."""
        dens = {key: self._denominator(key) for key in groups}
        field = RadicalField()
        try:
            lifted = {key: self._in_field(field, d) for key, d in dens.items()}
            total = self._in_field(field, plain)
            for d in lifted.values():
                total = total * d
            for key, numerator in groups.items():
                term = self._in_field(field, numerator)
                for other, d in lifted.items():
                    if other != key:
                        term = term * d
                total = total + term
        except FieldTooLarge as error:
            raise Undecided(str(error)) from None
        if total.is_zero():
            return 0

        def enclose(prec):
            value = plain.enclose(prec)
            for key, numerator in groups.items():
                value = value + numerator.enclose(prec) / dens[key].enclose(prec)
            return value

        return self._refine(enclose)

    def _in_field(self, field: RadicalField, value: RootSum):
        total = field.constant(Fraction(0))
        reps = self.basis.representatives
        for k, n in value.numerators.items():
            total = total + field.root(reps[k], 4) * n
        return total * Fraction(1, value.denominator)
