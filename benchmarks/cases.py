"""The seven cases of issue #7, each timed side by side with its peer.

Every case is a function ``case(sizes, repeat) -> list[Result]``.  "Exact
objects" means what a user of the library gets: ``curve.control_points`` and
``curve.coordinates()`` for every span, as :class:`symnurbs.Real` values in
their internal exact representation.  Converting them to SymPy strings is
output and is timed separately (a note says how long it took).
"""

from __future__ import annotations

import subprocess
import sys
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import sympy

import symnurbs
from symnurbs import thesis

from .harness import Result, alternate, timed

U = sympy.Symbol("u", real=True)


@dataclass(frozen=True)
class Sizes:
    """Problem sizes: the issue's, or toy ones for the smoke test."""

    interior_knots: int = 100
    spline_points: tuple[int, int] = (9, 50)
    growth: tuple[int, int] = (200, 800)
    samples: int = 10**6
    geomdl_points: int = 400
    cold: bool = True
    boundary_points: int = 50
    #: seconds each fast contender keeps running (see harness.alternate); 0 at toy sizes
    min_seconds: float = 1.0
    #: issue 15: irrational H and U against geomdl, growth in processes of their own, exact text
    irrational_points: int = 400
    uniform_growth: tuple[int, int] = (3_200, 12_800)
    chord_growth: tuple[int, int] = (800, 3_200)
    text_points: int = 50
    #: seconds a size measured in a process of its own may take (benchmarks.growth)
    timeout: float = 600.0
    #: issue 20: the commands end to end (benchmarks.commands)
    command_points: tuple[int, ...] = (9, 50, 400, 2_000, 10_000)
    command_growth: tuple[int, int] = (2_000, 10_000)
    unit_limit: int = 2_000
    #: issue 20, item 6: the moonshot against SciPy (benchmarks.commands.case_14)
    moonshot_points: tuple[int, ...] = (400, 12_800, 100_000)


FULL = Sizes()
TINY = Sizes(interior_knots=6, spline_points=(5, 8), growth=(6, 12), samples=1000, geomdl_points=12, cold=False,
             boundary_points=8, min_seconds=0.0, irrational_points=12, uniform_growth=(6, 24),
             chord_growth=(6, 24), text_points=8, timeout=120.0, command_points=(6, 12),
             command_growth=(6, 12), unit_limit=6, moonshot_points=(12,))


# -- data ----------------------------------------------------------------------


def points(n: int) -> list[tuple[Fraction, Fraction]]:
    """n rational points with increasing x (so that ``interpolating_spline``
    takes them too): x_i = i, y_i = (7 i^2 mod 13) / 3."""
    return [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(n)]


def flat_points(n: int) -> list[tuple[Fraction, Fraction]]:
    """The same points ten times flatter, y_i = (7 i^2 mod 13) / 30: centroid knots
    with chord-length parameters satisfy Schoenberg–Whitney on them (on
    :func:`points` they do not at 50 and 400 points)."""
    return [(x, y / 10) for x, y in points(n)]


def thesis_knots() -> list:
    return [0, 0, 0, 0] + [sympy.Rational(i, 6) for i in range(1, 6)] + [1, 1, 1, 1]


def clamped_uniform(interior: int) -> list:
    return [0] * 4 + [sympy.Rational(i, interior + 1) for i in range(1, interior + 1)] + [1] * 4


def exact_objects(curve) -> tuple:
    """What 'producing the exact curve' means here: every control point and the
    coordinate functions on every span, as exact values."""
    return curve.control_points, curve.coordinates()


def every_value(curve):
    control, pieces = exact_objects(curve)
    yield from (c for p in control for c in p)
    for piece in pieces:
        yield from (c for num in piece.numerators for c in num)
        yield from piece.denominator


def materialize(curve) -> int:
    """Force the canonical exact form (a rational, or a Q-combination of the
    fourth-root weights in canonical form) of every value; returns how many are
    irrational."""
    return sum(not value.is_rational for value in every_value(curve))


def certify(curve, digits: int) -> list[str]:
    return [value.decimal(digits) for value in every_value(curve)]


def speedup(ours: float, peer: float) -> float:
    return peer / ours if ours else float("inf")


def _result(case, ours, peer, at_least, notes=()):
    """A row comparing with a peer; ``at_least`` is the required speed-up (None:
    no target, reported for information)."""
    s = speedup(ours, peer)
    if at_least is None:
        target, met = "(info)", None
    else:
        target = f"≥ {at_least:g}× faster" if at_least >= 1 else f"≤ {1 / at_least:g}× slower"
        met = s >= at_least
    return Result(case, ours, peer, f"{s:.3g}× faster" if s >= 1 else f"{1 / s:.3g}× slower",
                  target, met, tuple(notes))


# -- 1. basis functions ------------------------------------------------------------


def _agrees_with_sympy(ours, theirs) -> bool:
    """Equal to SymPy's piece on the interior of every nonempty span of each
    function's support (SymPy's closed intervals differ only at the knots)."""
    for f, pw in zip(ours, theirs):
        for (a, b), coefficients in f.pieces:
            if not (f.support()[0] <= a and b <= f.support()[1]):
                continue
            mid = (a + b) / 2
            branch = next(expr for expr, cond in pw.args if bool(cond.subs(U, mid)))
            if sympy.expand(branch - sum(c * U**k for k, c in enumerate(coefficients))) != 0:
                return False
    return True


def basis_case(name: str, knots: list, repeat: int, min_seconds: float) -> Result:
    times = alternate({
        "ours": lambda: symnurbs.basis_functions(knots, 3),
        "peer": lambda: sympy.bspline_basis_set(3, knots, U),
    }, repeat, min_seconds)
    equal = _agrees_with_sympy(symnurbs.basis_functions(knots, 3), sympy.bspline_basis_set(3, knots, U))
    result = _result(name, times["ours"], times["peer"], 100,
                     [f"equal to bspline_basis_set on every interior span: {'yes' if equal else 'NO'}"])
    return Result(**{**result.__dict__, "met": result.met and equal})


def case_1(sizes: Sizes, repeat: int) -> list[Result]:
    return [
        basis_case("1a basis p=3, thesis U vs bspline_basis_set", thesis_knots(), repeat, sizes.min_seconds),
        basis_case(f"1b basis p=3, {sizes.interior_knots} interior knots vs bspline_basis_set",
                   clamped_uniform(sizes.interior_knots), repeat, sizes.min_seconds),
    ]


# -- 2. interpolation vs interpolating_spline ----------------------------------------


def case_2(sizes: Sizes, repeat: int) -> list[Result]:
    results = []
    for n in sizes.spline_points:
        data = points(n)
        xs = [sympy.Rational(x.numerator, x.denominator) for x, _ in data]
        ys = [sympy.Rational(y.numerator, y.denominator) for _, y in data]
        times = alternate({
            "ours": lambda: exact_objects(symnurbs.interpolate(data, 3)),
            "materialized": lambda: materialize(symnurbs.interpolate(data, 3)),
            "peer": lambda: sympy.interpolating_spline(3, U, xs, ys),
        }, repeat, sizes.min_seconds)
        target = 40 if n == sizes.spline_points[1] else None
        results.append(_result(f"2 interpolate {n} pts, exact objects vs interpolating_spline",
                               times["ours"], times["peer"], target))
        results.append(_result(f"2 interpolate {n} pts, all values materialized vs interpolating_spline",
                               times["materialized"], times["peer"], target))
    return results


# -- 3. the nine thesis curves, certified ------------------------------------------------


def nine_curves(digits: int = 30) -> int:
    count = 0
    for knots, parametrization in thesis.METHODS.values():
        count += len(certify(thesis.curve(parametrization, knots), digits))
    return count


def case_3(sizes: Sizes, repeat: int) -> list[Result]:
    knots = thesis_knots()
    times = alternate({
        "ours": nine_curves,
        "peer": lambda: sympy.bspline_basis_set(3, knots, U),
    }, repeat, sizes.min_seconds)
    count = nine_curves()
    return [_result("3 nine thesis curves, 30 certified digits vs bspline_basis_set, thesis U",
                    times["ours"], times["peer"], 1, [f"{count} numbers certified"])]


# -- 4. growth ------------------------------------------------------------------------


def case_4(sizes: Sizes, repeat: int) -> list[Result]:
    small, large = sizes.growth
    results = []
    for label, weights, work in [
        ("unit w, exact objects", "unit", exact_objects),
        ("centroid w, exact objects", "centroid", exact_objects),
        ("centroid w, + 15 certified digits of all", "centroid", lambda c: certify(c, 15)),
    ]:
        data = {n: points(n) for n in (small, large)}
        times = alternate({
            n: (lambda n=n: work(symnurbs.interpolate(data[n], 3, weights=weights))) for n in (small, large)
        }, repeat, sizes.min_seconds)
        growth = times[large] / times[small]
        results.append(Result(
            f"4 growth {large}/{small} pts, {label} vs itself at {small}",
            times[large], times[small], f"t({large})/t({small}) = {growth:.3g}", "≤ 5", growth <= 5,
        ))
    bits = {n: answer_bits(symnurbs.interpolate(points(n), 3, weights="unit")) for n in (small, large)}
    curve = symnurbs.interpolate(points(small), 3, weights="unit")
    values = list(every_value(curve))
    t, _ = timed(lambda: [sympy.sstr(v.exact) for v in values])
    results[0] = Result(**{**results[0].__dict__, "notes": (
        f"the exact answer (unit w) has {bits[small]:,} bits at {small} points and {bits[large]:,} at "
        f"{large}: it grows {bits[large] / bits[small]:.3g}×, so no exact method that writes it down "
        "reaches ≤ 5",
        f"output, not included above: sympy.sstr of all {len(values)} exact values at {small} points "
        f"(unit w) takes {t:.2f} s",)})
    return results


def answer_bits(curve) -> int:
    """The size of a fully rational curve's exact answer: the bits of every
    numerator and denominator of its control points and coordinate functions."""
    total = 0
    for value in every_value(curve):
        q = value.exact
        total += abs(int(q.p)).bit_length() + int(q.q).bit_length()
    return total


# -- 5. compiled numeric evaluation vs scipy ------------------------------------------------


def case_5(sizes: Sizes, repeat: int) -> list[Result]:
    import numpy as np
    from scipy.interpolate import BSpline

    from symnurbs.io.numeric import evaluator

    curve = thesis.curve("uniform", "uniform")
    setup, f = timed(lambda: evaluator(curve))
    knots = np.array([float(u) for u in curve.knots])
    homogeneous = np.array([[float(c) for c in wp] + [float(symnurbs.Real.from_expr(w))]
                            for wp, w in zip(curve.homogeneous_control_points, curve.weights)])
    spline = BSpline(knots, homogeneous, curve.degree)

    def peer(u):
        values = spline(u)
        return values[:, :-1] / values[:, -1:]

    results = []
    for label, u in [("sorted", np.linspace(0.0, 1.0, sizes.samples)),
                     ("random order", np.random.default_rng(7).random(sizes.samples))]:
        times = alternate({"ours": lambda: f(u), "peer": lambda: peer(u)}, repeat, sizes.min_seconds)
        a, b = f(u), peer(u)
        error = float(np.max(np.max(np.abs(a - b), axis=1) / np.max(np.abs(b), axis=1)))
        r = _result(f"5 numeric.evaluator, {sizes.samples:.0e} {label} u vs scipy BSpline",
                    times["ours"], times["peer"], 1 / 3,
                    [f"max relative difference {error:.1e} (target 1e-12); one-off float conversion {setup * 1e3:.0f} ms"])
        results.append(Result(**{**r.__dict__, "met": r.met and error <= 1e-12}))
    return results


# -- 6. cold processes -----------------------------------------------------------------


def _command() -> list[str]:
    script = Path(sys.executable).with_name("symnurbs")
    if script.exists():
        return [str(script), "thesis"]
    return [sys.executable, "-c", "import sys; from symnurbs.cli import main; sys.exit(main(['thesis']))"]


def case_6(sizes: Sizes, repeat: int) -> list[Result]:
    if not sizes.cold:
        return []
    run = lambda argv: subprocess.run(argv, stdout=subprocess.DEVNULL, check=True)  # noqa: E731
    times = alternate({
        "ours": lambda: run(_command()),
        "peer": lambda: run([sys.executable, "-c", "import sympy"]),
    }, repeat, sizes.min_seconds)
    return [_result("6 `symnurbs thesis` cold vs `python -c 'import sympy'`",
                    times["ours"], times["peer"], 1 / 5)]


# -- 7. exact vs float: geomdl ---------------------------------------------------------------


def case_7(sizes: Sizes, repeat: int) -> list[Result]:
    from geomdl import fitting

    n = sizes.geomdl_points
    data = points(n)
    floats = [[float(x), float(y)] for x, y in data]
    times = alternate({
        "ours": lambda: exact_objects(symnurbs.interpolate(data, 3)),
        "unit": lambda: exact_objects(symnurbs.interpolate(data, 3, weights="unit")),
        "peer": lambda: fitting.interpolate_curve(floats, 3),
    }, repeat, sizes.min_seconds)
    return [
        _result(f"7 interpolate {n} pts, exact objects vs geomdl interpolate_curve",
                times["ours"], times["peer"], 1),
        _result(f"7 interpolate {n} pts, unit w vs geomdl interpolate_curve",
                times["unit"], times["peer"], 1),
    ]


# -- 8. the SymPy boundary: .exact vs exact_text() (issue 12, item 4) ---------------------------------


def case_8(sizes: Sizes, repeat: int) -> list[Result]:
    """``.exact`` (SymPy objects) against ``exact_text()`` (strings) of every value
    of an n-point centroid-weight curve, side by side.  The canonical fourth-root
    sums are built once, outside the timing; each round converts them afresh
    (new Real objects, so nothing is cached but the one SymPy radical per class)."""
    n = sizes.boundary_points
    curve = symnurbs.interpolate(points(n), 3)
    # the values' canonical forms (RootSum numerator, denominator or None): internals, read here only;
    # values the construction fixes without a solve (C(0) = Q_0, symmetries) have none and are left out
    made = [v._value() if hasattr(v, "_value") else v for v in every_value(curve)]
    forms = [m._ratio for m in made if not m.is_rational and m._ratio is not None]

    def fresh():
        return [symnurbs.Real.from_root_sum(num) if den is None else symnurbs.Real.quotient(num, den)
                for num, den in forms]

    times = alternate({"exact": lambda: [v.exact for v in fresh()],
                       "text": lambda: [v.exact_text() for v in fresh()]}, repeat, sizes.min_seconds)
    ratio = times["exact"] / times["text"]
    sample = fresh()[:: max(1, len(forms) // 25)]
    equal = all(v.exact == sympy.sympify(v.exact_text()) for v in sample)
    return [Result(f"8 .exact vs exact_text() of all {len(forms)} irrational values, {n} pts centroid w",
                   times["exact"], times["text"], f".exact = {ratio:.3g}× exact_text()", "≤ 3×",
                   ratio <= 3 and equal,
                   (f"equal to sympify(exact_text()) on {len(sample)} values: {'yes' if equal else 'NO'}",))]


# -- 9. irrational H and U, every value certified, vs geomdl (issue 15, target 1) ------------------


def case_9(sizes: Sizes, repeat: int) -> list[Result]:
    """Chord-length and centripetal parameters, averaging and centroid knots:
    every control point and coordinate-function coefficient certified to 15
    digits, against geomdl's float ``interpolate_curve`` with the same
    parametrization (geomdl's knots are always averaging)."""
    from geomdl import fitting

    n = sizes.irrational_points
    results = []
    for parametrization, knots, make in [("chord", "average", points), ("chord", "centroid", flat_points),
                                          ("centripetal", "average", points)]:
        data = make(n)
        floats = [[float(x), float(y)] for x, y in data]
        centripetal = parametrization == "centripetal"
        times = alternate({
            "ours": lambda: certify(symnurbs.interpolate(data, 3, parametrization, knots), 15),
            "peer": lambda: fitting.interpolate_curve(floats, 3, centripetal=centripetal),
        }, repeat, sizes.min_seconds)
        count = len(certify(symnurbs.interpolate(data, 3, parametrization, knots), 15))
        notes = [f"{count:,} values certified"] + (
            ["points (i, (7i² mod 13)/30): on (i, (7i² mod 13)/3) chord H and centroid U break "
             "Schoenberg–Whitney at 400 points"] if make is flat_points else [])
        results.append(_result(f"9 {n} pts, {parametrization} H, {knots} U, 15 digits of all vs geomdl "
                               f"interpolate_curve ({parametrization})", times["ours"], times["peer"], 1, notes))
    return results


# -- 11. the written exact answer vs interpolating_spline (issue 15, target 3) ------------------------


def case_11(sizes: Sizes, repeat: int) -> list[Result]:
    """``exact_text()`` of every control point and coefficient of a centroid-weight
    curve, from the points to the strings, against ``interpolating_spline``."""
    n = sizes.text_points
    data = points(n)
    xs = [sympy.Rational(x.numerator, x.denominator) for x, _ in data]
    ys = [sympy.Rational(y.numerator, y.denominator) for _, y in data]

    def ours():
        return [v.exact_text() for v in every_value(symnurbs.interpolate(data, 3))]

    times = alternate({"ours": ours, "peer": lambda: sympy.interpolating_spline(3, U, xs, ys)},
                      repeat, sizes.min_seconds)
    text = ours()
    return [_result(f"11 interpolate {n} pts, exact_text() of every value vs interpolating_spline",
                    times["ours"], times["peer"], 40,
                    [f"{len(text):,} values, {sum(map(len, text)):,} characters"])]


from .growth import case_10, case_12  # noqa: E402  (growth measures in processes of its own)
from .commands import case_13, case_14  # noqa: E402  (the commands as cold subprocesses; the moonshot)

CASES = (case_1, case_2, case_3, case_4, case_5, case_6, case_7, case_8, case_9, case_10, case_11, case_12,
         case_13, case_14)
