"""The number domains (symnurbs/kernel/domain.py) and the generic banded solve
that is given one (construction/collocation.py): the same system solved in
every domain gives the same solution, exactly or enclosed."""

from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy

from symnurbs.construction.collocation import construct, solve_banded
from symnurbs.kernel.domain import EX, FRACTIONS, QQ, Intervals, RadicalNumbers, RootSums
from symnurbs.kernel.radical_field import RadicalField
from symnurbs.kernel.radicals import RootBasis


def _root_sums():
    basis = RootBasis()
    basis.classify(F(1))
    return RootSums(basis)


DOMAINS = {
    "QQ": lambda: QQ,
    "Fraction": lambda: FRACTIONS,
    "EX": lambda: EX,
    "RootSums": _root_sums,
    "RadicalNumbers": lambda: RadicalNumbers(RadicalField()),
}


@pytest.mark.parametrize("name", DOMAINS)
def test_exact_domains_decide_zero_exactly(name):
    domain = DOMAINS[name]()
    assert domain.is_zero(domain.zero) and not domain.is_zero(domain.one)
    third = domain.convert(F(1, 3))
    assert not domain.is_zero(third)
    assert domain.is_zero(domain.sub(domain.mul(third, 3), domain.one))  # scalars: RootSums are a Q-space
    assert domain.is_zero(domain.sub(domain.quo(domain.one, 3), third))
    assert domain.is_zero(domain.add(third, domain.convert(F(-1, 3))))
    assert domain.exact


def test_root_sums_and_radicals_hold_irrational_zeros():
    roots = _root_sums()
    w = roots.basis.root(F(2))  # 2^(1/4)
    assert not roots.is_zero(w) and roots.is_zero(w - w) and roots.is_zero(F(0))
    field = RadicalNumbers(RadicalField())
    r = field.field.root(F(8), 4)  # 8^(1/4) = 2^(3/4)
    s = field.field.root(F(2), 4)
    assert field.is_zero(r - s * s * s) and not field.is_zero(r - s)


def test_intervals_are_zero_only_at_the_point_zero():
    domain = Intervals(64)
    assert not domain.exact and domain.is_zero(domain.zero)
    third = domain.convert(F(1, 3))
    almost = third * domain.convert(3) - domain.one  # contains 0, but not the point 0
    assert almost.contains_zero() and not domain.is_zero(almost)
    assert domain.one.prec == 64


# a small banded system: N_{j,p}(h_i) of a cubic through 5 points, uniform H and U
H = [F(0), F(1, 4), F(1, 2), F(3, 4), F(1)]
U = [F(0)] * 4 + [F(1, 2)] + [F(1)] * 4
POINTS = [(F(0), F(0)), (F(1), F(2)), (F(3), F(3)), (F(5), F(2)), (F(6), F(0))]


def _rows_and_spans():
    from symnurbs.construction.basis import nonempty_spans
    from symnurbs.construction.collocation import locate_parameters

    spans = nonempty_spans(U)
    rows = locate_parameters(5, len(U), 3, spans, lambda r, j: (H[r] > U[j]) - (H[r] < U[j]))
    return rows, spans


def test_the_solve_agrees_in_every_domain():
    rows, spans = _rows_and_spans()
    exact = construct(H, U, [FRACTIONS.one] * 5, POINTS, 3, rows, spans, FRACTIONS)
    fast = construct([QQ.convert(h) for h in H], [QQ.convert(u) for u in U], [QQ.one] * 5,
                     [tuple(QQ.convert(c) for c in q) for q in POINTS], 3, rows, spans, QQ)
    assert [[F(str(x)) for x in row] for row in fast.homogeneous] == [list(row) for row in exact.homogeneous]
    symbolic = construct([sympy.Rational(h.numerator, h.denominator) for h in H],
                         [sympy.Rational(u.numerator, u.denominator) for u in U], [EX.one] * 5,
                         POINTS, 3, rows, spans, EX)
    assert [[F(str(x)) for x in row] for row in exact.homogeneous] == \
           [[F(str(x)) for x in row] for row in symbolic.homogeneous]
    assert exact.homogeneous[2][0] == 3  # the middle control point of data mirrored about x = 3
    domain = Intervals(80)
    enclosed = construct([domain.convert(h) for h in H], [domain.convert(u) for u in U], [domain.one] * 5,
                         POINTS, 3, rows, spans, domain)
    for row, boxes in zip(exact.homogeneous, enclosed.homogeneous):
        for x, box in zip(row, boxes):
            assert box.lo <= F(str(x)) <= box.hi


def test_a_zero_pivot_is_found_by_the_domain():
    from symnurbs.errors import SingularSystemError

    with pytest.raises(SingularSystemError, match="zero pivot in row 1"):
        solve_banded([(0, [F(1), F(1)]), (0, [F(1), F(1)])], [[F(1)], [F(2)]], FRACTIONS)
