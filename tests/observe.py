"""Public observables for tests that guard an internal fast path.

A test that must show "the whole curve's exact form is never built" or "one
construction per precision" watches a public function of the package instead of
a curve's private state: :func:`forbid` makes the function raise, :func:`record`
counts its calls.  The function is replaced wherever the package holds it (its
own module and every module that imported it by name), so the watch does not
depend on how the package imports it.
"""

from __future__ import annotations

import sys
from typing import Any, Callable

import pytest


def _holders(original) -> list[tuple[Any, str]]:
    """(module, name) of every loaded symnurbs module attribute that is ``original``."""
    out = []
    for name, module in list(sys.modules.items()):
        if module is None or not (name == "symnurbs" or name.startswith("symnurbs.")):
            continue
        for attr, value in list(vars(module).items()):
            if value is original:
                out.append((module, attr))
    return out


def replace(monkeypatch, original: Callable, replacement: Callable) -> None:
    """Replace ``original`` by ``replacement`` in every symnurbs module holding it."""
    holders = _holders(original)
    assert holders, f"{original!r} is held by no symnurbs module"
    for module, attr in holders:
        monkeypatch.setattr(module, attr, replacement)


class Forbidden(AssertionError):
    """A forbidden function was called."""


def forbid(monkeypatch, original: Callable, what: str) -> None:
    """Make every call of ``original`` fail the test with ``what``."""

    def refuse(*args, **kwargs):
        raise Forbidden(f"{what} ({original.__module__}.{original.__qualname__} was called)")

    replace(monkeypatch, original, refuse)


def record(monkeypatch, original: Callable) -> list[tuple[tuple, dict]]:
    """Let ``original`` run, and return the list that receives each call's (args, kwargs)."""
    calls: list[tuple[tuple, dict]] = []

    def recorded(*args, **kwargs):
        calls.append((args, kwargs))
        return original(*args, **kwargs)

    replace(monkeypatch, original, recorded)
    return calls


def forbid_exact_decisions(monkeypatch) -> None:
    """From now on no value may be decided by an exact computation: neither one
    value's own zero test (:mod:`symnurbs.construction.exact_decision`) nor the
    whole curve's exact form (the RootSum construction of a deferred curve, any
    :class:`~symnurbs.kernel.radical_field.RadicalField` arithmetic).  Values
    that come out exact must then be fixed by the construction itself."""
    from symnurbs.construction.exact_decision import derivative_is_zero, is_zero_exactly
    from symnurbs.construction.exact_solve import root_sum_construction
    from symnurbs.kernel.radical_field import RadicalField

    forbid(monkeypatch, is_zero_exactly, "a value's own exact zero test ran")
    forbid(monkeypatch, derivative_is_zero, "a derivative's exact zero test ran")
    forbid(monkeypatch, root_sum_construction, "the whole curve's exact RootSum form was built")

    def no_field(self, *args, **kwargs):
        raise Forbidden("exact RadicalField arithmetic ran")

    monkeypatch.setattr(RadicalField, "__init__", no_field)


def public_values(curve) -> dict[tuple, Any]:
    """{where: value} of every public value :func:`public_value` reads."""
    out = {}
    for i, (P, WP) in enumerate(zip(curve.control_points, curve.homogeneous_control_points)):
        for d, (x, wx) in enumerate(zip(P, WP)):
            out[("control point", i, d)], out[("homogeneous", i, d)] = x, wx
    for s, piece in enumerate(curve.coordinates()):
        for e, x in enumerate(piece.denominator):
            out[("denominator", s, None, e)] = x
        for d, num in enumerate(piece.numerators):
            for e, x in enumerate(num):
                out[("numerator", s, d, e)] = x
    return out


def fixed_by_construction(values: dict) -> set:
    """The keys of ``values`` (public values of one curve) that the construction
    fixes: known to 400 bits with no construction run at all (no interval
    solve, no exact zero test, no exact form of the whole curve).  A value the
    curve computes needs a construction at 400 bits plus its guard."""
    from symnurbs.construction.collocation import solve_and_combine

    out = set()
    with pytest.MonkeyPatch.context() as patch:
        forbid_exact_decisions(patch)
        forbid(patch, solve_and_combine, "a construction ran")
        for where, value in values.items():
            try:
                value.enclosure(400)
            except Forbidden:
                continue
            out.add(where)
    return out


def public_value(curve, where: tuple):
    """The public :class:`~symnurbs.Real` at ``where``: ("control point", i, d),
    ("homogeneous", i, d), ("numerator", s, d, e) or ("denominator", s, None, e),
    read from ``curve.control_points``, ``homogeneous_control_points`` and
    ``coordinates()``."""
    kind = where[0]
    if kind == "control point":
        return curve.control_points[where[1]][where[2]]
    if kind == "homogeneous":
        return curve.homogeneous_control_points[where[1]][where[2]]
    s, d, e = where[1:]
    piece = curve.coordinates()[s]
    return piece.denominator[e] if kind == "denominator" else piece.numerators[d][e]


def assert_zeros_decided_per_value(monkeypatch, build: Callable[[], Any], truth: dict) -> int:
    """Every public value's ``is_zero()`` equals ``truth`` ({where: zero?}, from the
    whole curve's exact construction), with nothing fixed by the construction
    (``zeros.forced_value`` answers None, the clamped ends aside) and the whole
    curve's exact form forbidden: each value that its enclosures cannot separate
    from zero is decided by its own exact test.  ``build()`` makes the curve under
    these rules.  Returns how many zeros were decided."""
    from symnurbs.construction import collocation
    from symnurbs.construction.zeros import forced_value
    from symnurbs.construction.exact_solve import root_sum_construction
    from symnurbs.kernel.interval import Interval

    construct = collocation.construct

    def intervals_only(hs, us, ws, *args):
        if not isinstance(ws[0], Interval):
            raise AssertionError("the whole curve's exact construction ran")
        return construct(hs, us, ws, *args)

    with monkeypatch.context() as patch:
        replace(patch, forced_value, lambda numbers, where: None)
        forbid(patch, root_sum_construction, "the whole curve's exact RootSum form was built")
        replace(patch, construct, intervals_only)
        curve = build()
        for where, zero in truth.items():
            assert zero_decision(public_value(curve, where)) is zero, where
    return sum(truth.values())


def zero_decision(value) -> bool | None:
    """Whether a public value is proven zero (True), proven nonzero (False), or
    neither (None), as ``Real.is_zero()`` says."""
    return value.is_zero()


def same_refusal(reference_error: ValueError) -> tuple[type, str]:
    """The symnurbs error and message pattern for input that the mpmath reference
    (tests/reference.py) refuses with ``reference_error``: the same problem,
    naming the same value."""
    import re

    from symnurbs.errors import DegenerateDataError, SingularSystemError

    text = str(reference_error)
    weight = re.match(r"zero centroid weight: point Q_(\d+) is the centroid", text)
    if weight:
        return DegenerateDataError, rf"^zero weight: Q_{weight[1]} = \[[^]]*\] is the centroid T of the data"
    singular = re.search(r"Schoenberg-Whitney condition fails: h_(\d+) = ", text)
    if singular:
        i = singular[1]
        return SingularSystemError, rf"Schoenberg–Whitney condition u_{i} < h_{i} < u_\d+ fails for i = {i}: "
    raise AssertionError(f"no known symnurbs refusal for the reference's {text!r}")
