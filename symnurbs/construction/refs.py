"""Where a derived value of a curve sits: :class:`ValueRef`.

Every value the number back-ends (:mod:`~symnurbs.construction.values`) deliver
has one place in the construction -- a control point, a coefficient of a
span's numerator or denominator, a derivative at a point, an entry of N(H) or
R(H) -- and the zero decision (:mod:`~symnurbs.construction.zeros`), the
value's own exact test (:mod:`~symnurbs.construction.exact_decision`) and the
messages about a value all name it by that place.
"""

from __future__ import annotations

from typing import Any, Literal, NamedTuple

__all__ = ["ValueRef", "as_ref", "KINDS"]

Kind = Literal["control point", "homogeneous", "numerator", "denominator", "derivative", "basis", "rational"]

#: The kinds of values, as :attr:`ValueRef.kind` names them.
KINDS = ("control point", "homogeneous", "numerator", "denominator", "derivative", "basis", "rational")

_COORDINATES = "xyz"
_new = tuple.__new__


class ValueRef(NamedTuple):
    """The place of one derived value (an immutable named tuple: a curve makes
    one per value, so it is as cheap as a tuple).  Made by the class methods:

    * ``control_point(i, d)`` -- P_i's coordinate d; ``homogeneous(i, d)`` -- of w_i·P_i;
    * ``numerator(s, d, e)`` / ``denominator(s, e)`` -- the u^e coefficient of
      coordinate d's numerator / of the denominator on the s-th nonempty span;
    * ``derivative(s, d, x, order)`` -- coordinate d of C^(order)(x), x on span s;
    * ``entry(kind, r, c)`` -- N_{c,p}(h_r) (kind "basis") or R_{c,p}(h_r) ("rational").
    """

    kind: Kind
    #: i of a control point, s of a span's coefficient or derivative, r of a matrix entry
    index: int
    #: d, the coordinate (None for a denominator and for matrix entries)
    coordinate: int | None = None
    #: e, the power of u of a coefficient, or c, the column of a matrix entry
    power: int | None = None
    #: x and the order of a derivative
    at: Any = None
    order: int = 0

    # (the class methods fill all six fields through tuple.__new__: a curve makes
    # one ValueRef per value, and this is twice as fast as the keyword constructor)
    @classmethod
    def control_point(cls, i: int, d: int) -> ValueRef:
        return _new(cls, ("control point", i, d, None, None, 0))

    @classmethod
    def homogeneous(cls, i: int, d: int) -> ValueRef:
        return _new(cls, ("homogeneous", i, d, None, None, 0))

    @classmethod
    def numerator(cls, s: int, d: int, e: int) -> ValueRef:
        return _new(cls, ("numerator", s, d, e, None, 0))

    @classmethod
    def denominator(cls, s: int, e: int) -> ValueRef:
        return _new(cls, ("denominator", s, None, e, None, 0))

    @classmethod
    def coefficient(cls, s: int, d: int | None, e: int) -> ValueRef:
        """The numerator's coefficient for a coordinate d, the denominator's for d None."""
        return _new(cls, ("denominator", s, None, e, None, 0) if d is None else ("numerator", s, d, e, None, 0))

    @classmethod
    def derivative(cls, s: int, d: int, x, order: int) -> ValueRef:
        return _new(cls, ("derivative", s, d, None, x, order))

    @classmethod
    def entry(cls, kind: Literal["basis", "rational"], r: int, c: int) -> ValueRef:
        return _new(cls, (kind, r, None, c, None, 0))

    @property
    def is_point(self) -> bool:
        """A control point or a homogeneous control point."""
        return self.kind in ("control point", "homogeneous")

    @property
    def is_coefficient(self) -> bool:
        """A coefficient of a span's numerator or denominator."""
        return self.kind in ("numerator", "denominator")

    def with_coordinate(self, d: int) -> ValueRef:
        """The same value of coordinate d."""
        return self._replace(coordinate=d)

    def describe(self) -> str:
        """The value in words, for a message: ``P_3.y``, ``the u^2 coefficient of
        the numerator of x(u) on span 4``, …"""
        kind, d = self.kind, self.coordinate
        if kind == "control point":
            return f"P_{self.index}.{_coordinate(d)}"
        if kind == "homogeneous":
            return f"w_{self.index}·P_{self.index}.{_coordinate(d)}"
        if kind in ("numerator", "denominator"):
            which = "the denominator" if d is None else f"the numerator of {_coordinate(d)}(u)"
            return f"the u^{self.power} coefficient of {which} on span {self.index}"
        if kind == "derivative":
            return f"{_coordinate(d)}^({self.order})({self.at}) on span {self.index}"
        return f"{'N' if kind == 'basis' else 'R'}_{self.power},p(h_{self.index})"


def _coordinate(d: int) -> str:
    return _COORDINATES[d] if d < len(_COORDINATES) else f"x_{d}"


def as_ref(where: ValueRef | tuple) -> ValueRef:
    """``where`` as a :class:`ValueRef`; a tuple (kind, *indices) in the order of
    the class methods, ("denominator", s, None, e) for a denominator, is read once
    here (the form tests enumerate values in)."""
    if isinstance(where, ValueRef):
        return where
    kind, *indices = where
    if kind in ("control point", "homogeneous"):
        i, d = indices
        return ValueRef(kind, i, d)
    if kind in ("numerator", "denominator"):
        s, d, e = indices
        return ValueRef.coefficient(s, d, e)
    if kind == "derivative":
        s, d, x, order = indices
        return ValueRef.derivative(s, d, x, order)
    if kind in ("basis", "rational"):
        r, c = indices
        return ValueRef.entry(kind, r, c)
    raise ValueError(f"no value of kind {kind!r}; expected one of {', '.join(KINDS)}")
