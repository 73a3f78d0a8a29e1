"""Reading a claim coefficient by coefficient (:mod:`symnurbs.verify`).

A claimed polynomial part (a numerator or a denominator) is evaluated exactly
into its coefficients of u, each an affine form in the claim's *printed* numbers
(those with decimals, and in a rounded context the integers standing alone as
coefficients).  Each printed number is then paired with the exact value it
stands for: one coefficient, or -- for a number multiplying a whole polynomial, as
in 2,12(378u^3 - 162u^2 + 18u) -- the known factor of the exact part.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..construction.basis import u as U
from ..errors import FormulaSyntaxError
from ..kernel.real import Real, to_sympy
from .formula import Formula, Neg, Node, Number, Power, Product, Sum, Var
from .quantities import Piece, number_text, plain_text, power_text
from .verdicts import (
    affine_form,
    combination,
    difference,
    is_rational,
    exact_quotient,
    exact_sign,
    sympy_constant,
)


def single_number(formula: Formula) -> tuple[Fraction, int] | None:
    """(signed value, decimals) if the formula is one printed number."""
    node, sign = formula.tree, 1
    while isinstance(node, Neg):
        node, sign = node.operand, -sign
    if isinstance(node, Number):
        return sign * node.value, node.decimals
    return None


def printed_numbers(formula: Formula, decimals: int | None) -> list[Number]:
    """The numbers of the claim that are rounded values: those with a decimal
    separator, and -- when the context has ``decimals`` -- integers standing alone
    as a coefficient of the numerator or the denominator."""
    chosen = {id(n) for n in formula.numbers if n.has_separator}
    if decimals is not None:
        for part in formula.parts():
            if part is not None:
                chosen |= {id(n) for n in _outer_numbers(part, True)}
    return [n for n in formula.numbers if id(n) in chosen]


def _outer_numbers(node: Node, top: bool) -> list[Number]:
    """Numbers standing alone as a coefficient: a term of the part, or a factor of
    a term without division (the 2 of 2(3u-1)^3, not the 3 inside it)."""
    if isinstance(node, Number):
        return [node]
    if isinstance(node, Neg):
        return _outer_numbers(node.operand, top)
    if isinstance(node, Sum):
        return [n for _, t in node.terms for n in _outer_numbers(t, top)] if top else []
    if isinstance(node, Product) and not node.has_division:
        return [n for _, f in node.factors for n in _outer_numbers(f, False)]
    return []


# -- exact coefficients of a claim part ------------------------------------------------


def claimed_poly(expr: sympy.Expr) -> list[sympy.Expr] | None:
    """Ascending coefficients of a polynomial in u, or None (the SymPy path, for
    claims with roots)."""
    try:
        poly = sympy.Poly(sympy.expand(expr), U)
    except sympy.PolynomialError:
        return None
    if any(c.has(U) for c in poly.all_coeffs()):
        return None
    return list(reversed(poly.all_coeffs()))


class _NotPolynomial(Exception):
    """The node divides by an expression in u."""


class _Irrational(Exception):
    """The node has a root or a fractional power: use the SymPy path."""


class _Nonlinear(Exception):
    """A printed number multiplies or divides another printed number."""

    def __init__(self, key):
        super().__init__(key)
        self.key = key


def _linear(node: Node, keys: dict) -> list[dict]:
    """Ascending u-coefficients of ``node``, each an affine form in the printed
    numbers: ``{None: constant, key: slope}`` with exact Fractions.  ``keys`` maps
    ``id(Number)`` to the key of each printed number; other numbers are exact.
    Plain Fraction arithmetic: SymPy is far slower for these small polynomials."""
    if isinstance(node, Number):
        key = keys.get(id(node))
        return [{key: Fraction(1)}] if key is not None else [{None: node.value}]
    if isinstance(node, Neg):
        return [_scale(a, -1) for a in _linear(node.operand, keys)]
    if isinstance(node, Sum):
        out: list[dict] = []
        for sign, term in node.terms:
            p = _linear(term, keys)
            out += [{} for _ in range(len(p) - len(out))]
            out = [_add(out[k], p[k], sign) if k < len(p) else out[k] for k in range(len(out))]
        return out
    if isinstance(node, Product):
        out = [{None: Fraction(1)}]
        for op, factor in node.factors:
            p = _linear(factor, keys)
            out = _multiply(out, p) if op == "*" else _divide(out, p)
        return out
    if isinstance(node, Power):
        exponent = _linear(node.exponent, {})
        if len(exponent) > 1 or set(exponent[0]) - {None}:
            raise _Irrational()
        e = exponent[0].get(None, Fraction(0))
        if e.denominator != 1:
            raise _Irrational()
        base = _linear(node.base, keys)
        if e < 0:
            return _divide([{None: Fraction(1)}], _power_of(base, int(-e)))
        return _power_of(base, int(e))
    if isinstance(node, Var):
        return [{}, {None: Fraction(1)}]
    raise _Irrational()


def _scale(a: dict, c) -> dict:
    return {k: v * c for k, v in a.items() if v * c != 0}


def _add(a: dict, b: dict, sign: int = 1) -> dict:
    out = dict(a)
    for k, v in b.items():
        total = out.get(k, 0) + sign * v
        if total:
            out[k] = total
        else:
            out.pop(k, None)
    return out


def _times(a: dict, b: dict) -> dict:
    sa, sb = set(a) - {None}, set(b) - {None}
    if sa and sb:
        raise _Nonlinear(min(sa | sb))
    ca, cb = a.get(None, 0), b.get(None, 0)
    out = {k: v * cb for k, v in a.items() if k is not None and v * cb}
    out.update({k: v * ca for k, v in b.items() if k is not None and v * ca})
    if ca * cb:
        out[None] = Fraction(ca * cb)
    return out


def _multiply(p: list[dict], q: list[dict]) -> list[dict]:
    out = [{} for _ in range(len(p) + len(q) - 1)]
    for i, a in enumerate(p):
        if not a:
            continue
        for j, b in enumerate(q):
            if b:
                out[i + j] = _add(out[i + j], _times(a, b))
    return out


def _trim(p: list[dict]) -> list[dict]:
    while len(p) > 1 and not p[-1]:
        p = p[:-1]
    return p


def _divide(p: list[dict], q: list[dict]) -> list[dict]:
    q = _trim(q)
    if len(q) > 1:
        raise _NotPolynomial()
    slopes = set(q[0]) - {None}
    if slopes:
        raise _Nonlinear(min(slopes))
    return [_scale(a, 1 / q[0][None]) for a in p]


def _power_of(p: list[dict], e: int) -> list[dict]:
    out = [{None: Fraction(1)}]
    for _ in range(e):
        out = _multiply(out, p)
    return out


def claim_constants(node: Node) -> list | None:
    """Exact rational coefficients of a claim part without printed numbers, or
    None when it needs SymPy (roots) or is not a polynomial."""
    try:
        return [a.get(None, Fraction(0)) for a in _trim(_linear(node, {}))]
    except (_Irrational, _NotPolynomial):
        return None


def cross(cn, cd, piece: Piece) -> list[Real]:
    """Coefficients of claim_num·exact_den − claim_den·exact_num."""
    size = max(len(cn) + len(piece.denominator), len(cd) + len(piece.numerator)) - 1
    out = []
    for k in range(size):
        terms = [(cn[i], piece.denominator[k - i]) for i in range(len(cn)) if 0 <= k - i < len(piece.denominator)]
        terms += [(-cd[i], piece.numerator[k - i]) for i in range(len(cd)) if 0 <= k - i < len(piece.numerator)]
        out.append(combination(terms))
    return out


# -- printed numbers and what they stand for -------------------------------------------


@dataclass
class Slot:
    """A printed number of the claim and the exact value it stands for: the
    signed printed number ``sign``·number is compared with ``target``."""

    number: Number
    where: str
    target: Real | None
    sign: int = 1


def over_constant(piece: Piece, formula: Formula):
    """The numerator divided by a constant denominator (1 for unit weights, as Σ N_i = 1)."""
    if all(exact_sign(c) == 0 for c in piece.numerator):
        return piece.numerator, piece.scale
    if any(exact_sign(c) != 0 for c in piece.denominator[1:]):
        raise FormulaSyntaxError(
            "to compare coefficient by coefficient, write the claim as (numerator)/(denominator) "
            f"with the denominator Σ N_i w_i, as the thesis does; got {formula.text!r}"
        )
    c = piece.denominator[0]
    if c.fraction == 1:
        return piece.numerator, piece.scale
    scale = None if piece.scale is None else exact_quotient(piece.scale, c)
    return tuple(exact_quotient(x, c) for x in piece.numerator), scale


def match_part(formula, node, exact, printed, part, where, scale=None, shape=None):
    """Pair each printed number of one part (numerator or denominator) with the
    exact value it stands for; exact coefficients of the claim are compared
    exactly (``notes`` lists those that differ)."""
    mine = [n for n in printed if any(n is m for m in _numbers_in(node))]
    forms, numbers = _affine_forms(formula, node, mine, part)
    uses: dict = {}
    for k, (slopes, _) in enumerate(forms):
        for key in slopes:
            uses.setdefault(key, []).append(k)
    at = f" on {where}" if where else ""
    value = lambda k: exact[k] if k < len(exact) else Real.rational(0)  # noqa: E731
    slots, notes = [], []
    for k in range(max(len(forms), len(exact))):
        slopes, b = forms[k] if k < len(forms) else ({}, 0)
        if len(slopes) > 1:
            shown = ", ".join(numbers[key].text for key in slopes)
            raise FormulaSyntaxError(f"the printed numbers {shown} share one coefficient of the claim "
                                     f"{formula.text!r}; give one printed number per coefficient")
        if slopes:
            (key, a), = slopes.items()
            if len(uses[key]) > 1:
                continue  # a factor of a whole polynomial: below
            label = f"{part} {power_text(k)}{at}"
            if a in (1, -1) and _is_zero(b):
                slots.append(Slot(numbers[key], label, value(k), int(a)))
            else:
                slots.append(Slot(numbers[key], label, affine_form(value(k), a, b)))
        elif exact_sign(difference(value(k), b)) != 0:
            notes.append(f"{part} {power_text(k)}{at}: claimed {plain_text(sympy_constant(b))}, "
                         f"exact {number_text(value(k))}")
    for key, ks in uses.items():
        if len(ks) > 1:
            slots.append(_scaled_slot(numbers[key], key, forms, exact, scale, shape, part, at, notes, formula.text))
    return slots, notes


def _affine_forms(formula: Formula, node: Node, mine: list[Number], part: str):
    """Per coefficient of u^k, (slopes {key: a}, constant b): the coefficient is
    Σ a·(printed number) + b.  Exact Fractions, or SymPy numbers for claims with
    roots."""
    keys = {id(n): j for j, n in enumerate(mine)}
    numbers = {j: n for j, n in enumerate(mine)}
    try:
        linear = _trim(_linear(node, keys))
        return [({k: v for k, v in a.items() if k is not None}, a.get(None, Fraction(0))) for a in linear], numbers
    except _NotPolynomial:
        raise FormulaSyntaxError(f"the {part} of the claim {formula.text!r} is not a polynomial in u") from None
    except _Nonlinear as error:
        raise FormulaSyntaxError(f"the printed number {numbers[error.key].text} enters the claim {formula.text!r} "
                                 "nonlinearly; a printed number may only multiply or be added") from None
    except _Irrational:
        pass
    symbols = {id(n): sympy.Dummy(f"d{j}") for j, n in enumerate(mine)}
    expr = formula.build(lambda n: symbols.get(id(n)) or to_sympy(n.value), node)
    coefficients = claimed_poly(expr)
    if coefficients is None:
        raise FormulaSyntaxError(f"the {part} of the claim {formula.text!r} is not a polynomial in u")
    dummies = {symbols[id(n)]: n for n in mine}
    return [_affine_form(c, dummies, formula.text) for c in coefficients], dummies


def _is_zero(c) -> bool:
    return c == 0 if is_rational(c) else sympy.expand(c) == 0


def _numbers_in(node: Node) -> list[Number]:
    if isinstance(node, Number):
        return [node]
    if isinstance(node, Sum):
        return [n for _, t in node.terms for n in _numbers_in(t)]
    if isinstance(node, Product):
        return [n for _, f in node.factors for n in _numbers_in(f)]
    if isinstance(node, Power):
        return _numbers_in(node.base) + _numbers_in(node.exponent)
    if isinstance(node, Var):
        return []
    return _numbers_in(node.operand)


def _affine_form(c: sympy.Expr, dummies: dict, text: str) -> tuple[dict, sympy.Expr]:
    """c = Σ a_d·d + b with constants a_d != 0 and b; refuse anything else (the
    SymPy path)."""
    c = sympy.expand(c)
    slopes = {}
    for d in dummies:
        slope = sympy.expand(sympy.diff(c, d))
        if slope == 0:
            continue
        if slope.free_symbols & set(dummies):
            raise FormulaSyntaxError(f"the printed number {dummies[d].text} enters the claim {text!r} "
                                     "nonlinearly; a printed number may only multiply or be added")
        slopes[d] = slope
    return slopes, sympy.expand(c.subs({d: 0 for d in dummies}))


def _scaled_slot(number, key, forms, exact, scale, shape, part, at, notes, text) -> Slot:
    """A printed number times a whole polynomial, as in 2,12(378u^3 - 162u^2 + 18u):
    the part is (d + β)·A(u) and the exact one scale·shape(u); with
    shape = ρ·A the number stands for scale·ρ − β."""
    a_poly = [form[0].get(key, 0) for form in forms]
    b_poly = [form[1] for form in forms]
    where = f"{part}: the factor {number.text}{at}"
    lead = max(k for k, c in enumerate(a_poly) if not _is_zero(c))
    beta = b_poly[lead] / a_poly[lead]
    if any(not _is_zero(b - beta * a) for a, b in zip(a_poly, b_poly)):
        raise FormulaSyntaxError(f"the printed number {number.text} must multiply one whole polynomial "
                                 f"in the claim {text!r}")
    if shape is None:
        if not all(c.fraction is not None for c in exact):
            raise FormulaSyntaxError(
                f"the printed number {number.text} multiplies a whole polynomial; for this quantity write "
                "the polynomial expanded, one printed number per coefficient"
            )
        shape, scale = tuple(c.fraction for c in exact), Real.rational(1)
    convert = (lambda c: c) if is_rational(a_poly[lead]) else to_sympy  # noqa: E731
    size = max(len(shape), len(a_poly))
    s_poly = [convert(shape[k]) if k < len(shape) else 0 for k in range(size)]
    a_poly += [0] * (size - len(a_poly))
    rho = s_poly[lead] / a_poly[lead]
    if _is_zero(rho) or any(not _is_zero(s - rho * a) for s, a in zip(s_poly, a_poly)):
        shown = plain_text(sympy.Add(*[to_sympy(Fraction(c)) * U**k for k, c in enumerate(shape)]))
        notes.append(f"{part}{at}: the polynomial multiplied by {number.text} is not proportional to the "
                     f"exact one, {shown} times a constant")
        return Slot(number, where, None)
    target = scale if rho == 1 and _is_zero(beta) else affine_form(scale, 1 / rho, beta / rho)
    return Slot(number, where, target)
