"""Verified floating point (symnurbs.kernel.verified_float): enclosures of the
control points of rational bands with fourth-root weights, from a float solve,
one double-double refinement and a rigorous residual bound.

- The enclosures contain the exact control points of tests/reference.py (dense
  mpmath solve at 40 digits, its own Cox–de Boor basis, knots and weights) and of
  tests/banded_reference.py on longer curves; the decimals they certify are those
  of the interval path, digit for digit.
- The residual bound holds against the residual computed exactly (Fractions,
  weights at 200 digits) on an adversarial system (control points near 10^27
  beside data near 1, and data 10^12 + i/3: cancellation), and fails there once
  a rounding term is dropped (a planted bug).
- A value whose enclosure straddles a rounding boundary, and every value without
  NumPy, take the interval path and get the same digits.
"""

from fractions import Fraction

import mpmath
import pytest

np = pytest.importorskip("numpy")
pytest.importorskip("scipy")

import banded_reference  # noqa: E402
import reference  # noqa: E402
import symnurbs  # noqa: E402
from symnurbs.kernel import verified_float  # noqa: E402
from symnurbs.kernel.decimal_text import format_decimal, round_significant  # noqa: E402
from symnurbs.kernel.real import DeferredReal  # noqa: E402
from symnurbs.kernel.verified_float import VerifiedControlPoints, certified_digits, fourth_root  # noqa: E402


@pytest.fixture(autouse=True)
def every_size(monkeypatch):
    """The float path at every size (by default it leaves small systems to the interval path)."""
    monkeypatch.setattr(verified_float, "MIN_ROWS", 0)


def test_small_systems_take_the_interval_path(monkeypatch):
    monkeypatch.setattr(verified_float, "MIN_ROWS", 100)
    curve = symnurbs.interpolate(wave(99), 3, "uniform", "average", "centroid")
    assert curve.control_points[5][1].decimal(15) == interval_path(curve)[11]
    assert curve._data.verified._done is False  # never computed


def wave(n):
    """The benchmark's data: x_i = i, y_i = (7 i² mod 13)/3."""
    return [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(n)]


def lifted(n):
    """Data far from the origin with non-binary fractions: x_i = 10^12 + i/3."""
    return [(Fraction(10**12) + Fraction(i, 3), Fraction((5 * i * i) % 11, 7)) for i in range(n)]


def enclosure(curve):
    box = curve._data.verified.enclosure()
    assert box is not None
    return box


def contains(box, i, d, exact) -> bool:
    ph, pl, z = box
    with mpmath.workdps(60):
        centre = mpmath.mpf(float(ph[i, d])) + mpmath.mpf(float(pl[i, d]))
        return centre - mpmath.mpf(float(z[i, d])) <= exact <= centre + mpmath.mpf(float(z[i, d]))


def interval_path(curve):
    """Every control point's 15 digits through the interval path alone."""
    return [DeferredReal.decimal(c, 15) if type(c).__name__ == "DeferredValue" else c.decimal(15)
            for p in curve.control_points for c in p]


@pytest.mark.parametrize("data, knots", [(wave(9), "uniform"), (wave(40), "uniform"), (wave(40), "average"),
                                         (lifted(25), "average"), (lifted(25), "uniform")])
def test_enclosures_contain_the_reference(data, knots):
    curve = symnurbs.interpolate(data, 3, "uniform", knots, "centroid")
    box = enclosure(curve)
    expected = reference.reference_curve(data, 3, "uniform", knots, "centroid", dps=40)["control_points"]
    with mpmath.workdps(60):
        for i, point in enumerate(expected):
            for d, x in enumerate(point):
                assert contains(box, i, d, mpmath.mpf(x)), (i, d)
    ph, pl, z = box
    inner = np.abs(z[1:-1]) / np.abs(ph[1:-1])
    assert np.all(inner < 1e-17)  # tight: far below the 15 digits asked for


def test_long_curve_against_the_banded_reference():
    data = wave(300)
    curve = symnurbs.interpolate(data, 3, "uniform", "average", "centroid")
    box = enclosure(curve)
    expected = banded_reference.banded_curve(data, 3, "uniform", "average", "centroid", dps=40)["control_points"]
    with mpmath.workdps(60):
        assert all(contains(box, i, d, mpmath.mpf(x)) for i, point in enumerate(expected) for d, x in enumerate(point))


@pytest.mark.parametrize("n, knots", [(60, "uniform"), (400, "average")])
def test_decimals_equal_the_interval_path(n, knots):
    fast = symnurbs.interpolate(wave(n), 3, "uniform", knots, "centroid")
    slow = symnurbs.interpolate(wave(n), 3, "uniform", knots, "centroid")
    digits = [c.decimal(15) for p in fast.control_points for c in p]
    assert digits == interval_path(slow)
    assert fast._data._certified._cache == {}  # the interval path never ran for the fast curve


# -- the residual bound against the exact residual -------------------------------------


def exact_residuals(band, radicands, points, ph, pl):
    """Σ_k N_rk·w_k·(Q_r − P̃_k) per row and coordinate, at 200 digits (N, Q, P̃ exact)."""
    with mpmath.workdps(200):
        w = [mpmath.root(mpmath.mpf(r.numerator) / r.denominator, 4) for r in radicands]
        out = []
        for r, (lo, values) in enumerate(band):
            row = []
            for d, q in enumerate(points[r]):
                acc = mpmath.mpf(0)
                for k, n in enumerate(values):
                    p = Fraction(float(ph[lo + k, d])) + Fraction(float(pl[lo + k, d]))
                    acc += mpmath.mpf(n.numerator) / n.denominator * w[lo + k] * (
                        mpmath.mpf((q - p).numerator) / (q - p).denominator)
                row.append(acc)
            out.append(row)
        return out


def residual_check(curve):
    """(worst ratio |exact − computed| / bound, the residual was computed) on the refined candidate."""
    data = curve._data
    band, radicands, points = data._band, data.radicands, data.points
    inputs, ph, pl = verified_float.prepare(band, radicands, points)
    res, bound = inputs.residual(ph, pl)
    exact = exact_residuals(band, radicands, points, ph, pl)
    with mpmath.workdps(200):
        return max(abs(exact[r][d] - mpmath.mpf(float(res[r, d]))) / mpmath.mpf(float(bound[r, d]))
                   for r in range(len(band)) for d in range(len(points[0])))


ADVERSARIAL = [(wave(400), "uniform"), (lifted(30), "average")]


@pytest.mark.parametrize("data, knots", ADVERSARIAL)
def test_the_residual_bound_holds(data, knots):
    curve = symnurbs.interpolate(data, 3, "uniform", knots, "centroid")
    assert max(abs(float(c.enclosure(80).lo)) for p in curve.control_points[1:-1] for c in p) > (
        1e26 if knots == "uniform" else 1e11)  # the large values the cancellation comes from
    assert residual_check(curve) <= 1


def test_a_dropped_input_rounding_is_caught(monkeypatch):
    """Planted: the rounding of the exact inputs to double-doubles left out of the bound."""
    real = verified_float.double_double
    monkeypatch.setattr(verified_float, "double_double", lambda x: real(x)[:2] + (0.0,))
    curve = symnurbs.interpolate(lifted(30), 3, "uniform", "average", "centroid")
    assert residual_check(curve) > 1


def synthetic(seed):
    """A banded system of exact float entries and data near 2^40 with a candidate
    whose residual, terms near 2^40, sums to about 1e-3: only the summation rounds."""
    rng = np.random.default_rng(seed)
    size, width = 40, 4
    cols = np.clip(np.arange(size) - 1, 0, size - width)[:, None] + np.arange(width)[None, :]
    ch = rng.uniform(0.25, 1.0, (size, width))
    ch[np.arange(size), np.argmax(cols == np.arange(size)[:, None], axis=1)] += 3.0
    zero = np.zeros_like(ch)
    qh = np.round(rng.uniform(-1, 1, (size, 1)) * 2**40)
    inputs = verified_float._Inputs(cols, ch, zero, zero, qh, 0 * qh, 0 * qh, verified_float._Band(cols, ch))
    ph = inputs.solver.solve(rng.uniform(-1, 1, (size, 1)) * 1e-3 + ch.sum(axis=1)[:, None] * qh)
    res, bound = inputs.residual(ph, 0 * ph)
    worst = 0
    for r in range(size):
        exact = sum(Fraction(float(ch[r, j])) * (Fraction(float(qh[r, 0])) - Fraction(float(ph[cols[r, j], 0])))
                    for j in range(width))
        worst = max(worst, abs(exact - Fraction(float(res[r, 0]))) / Fraction(float(bound[r, 0])))
    return worst


def test_the_summation_bound_holds_and_a_dropped_one_is_caught(monkeypatch):
    """Planted: Sum2's error term (γ²·Σ|p|) left out of the bound."""
    assert all(0 < synthetic(seed) <= 1 for seed in range(4))
    real = verified_float.sum2
    monkeypatch.setattr(verified_float, "sum2", lambda columns: (real(columns)[0], 0 * real(columns)[1]))
    assert all(synthetic(seed) > 1 for seed in range(4))


# -- pieces --------------------------------------------------------------------------


def test_fourth_roots_enclose():
    for r in (Fraction(2), Fraction(21589, 900), Fraction(1, 10**40), Fraction(10**50 + 1, 3)):
        hi, lo, err = fourth_root(r)
        with mpmath.workdps(80):
            exact = mpmath.root(mpmath.mpf(r.numerator) / r.denominator, 4)
            assert abs(exact - mpmath.mpf(hi) - mpmath.mpf(lo)) <= err
            assert err <= abs(hi) * 2.0**-100


def test_certified_digits_refuses_a_straddle():
    tie = 0.1234567890123455  # the double nearest the boundary between …345 and …346 at 15 digits
    exact = Fraction(tie)
    assert certified_digits(tie, 0.0, 1e-30, 15) == reference_digits(exact)
    boundary = Fraction(1234567890123455, 10**16)
    gap = float(abs(exact - boundary))
    assert certified_digits(tie, 0.0, 2 * gap, 15) is None  # the interval reaches across the boundary
    assert certified_digits(1.0, 0.0, 0.5, 15) is None  # around zero
    assert certified_digits(0.0, 0.0, 0.0, 15) is None


def test_certified_digits_below_a_decade():
    """0.99999999999999997 rounds to 1.00000000000000, but 0.99999999999999937 to
    0.999999999999999: the cell of 10^14·10^-14 ends at 1 − 5e-16, not 1 − 5e-15."""
    assert certified_digits(1.0, -3e-17, 1e-17, 15) == "1.00000000000000"
    assert certified_digits(1.0, -3e-17, 6e-16, 15) is None
    assert certified_digits(-1.0, 3e-17, 6e-16, 15) is None


def test_certified_digits_agree_with_exact_rounding():
    """Whatever it certifies, both ends of the interval round to (exactly, with
    Fractions and round_significant); and it certifies the clear cases."""
    rng = np.random.default_rng(7)
    certified = 0
    for _ in range(3000):
        hi = float(rng.choice([-1, 1]) * 10.0 ** rng.uniform(-30, 30))
        lo = hi * float(rng.uniform(-1, 1)) * 2.0**-53
        radius = abs(hi) * 10.0 ** float(rng.uniform(-32, -12))
        digits = int(rng.integers(1, 20))
        text = certified_digits(hi, lo, radius, digits)
        centre = Fraction(hi) + Fraction(lo)
        ends = [format_decimal(round_significant(centre + t * Fraction(radius), digits), digits) for t in (-1, 1)]
        if text is not None:
            certified += 1
            assert ends == [text, text]
        elif radius < abs(hi) * 10.0 ** (-digits - 3) and ends[0] == ends[1]:
            near = [format_decimal(round_significant(centre + t * Fraction(radius) * 10**3, digits), digits)
                    for t in (-1, 1)]
            assert near[0] != near[1]  # refused only within a thousand radii of a boundary
    assert certified > 1500


def reference_digits(x: Fraction) -> str:
    with mpmath.workdps(60):
        return mpmath.nstr(mpmath.mpf(x.numerator) / x.denominator, 15, strip_zeros=False)


def test_a_straddling_value_takes_the_interval_path(monkeypatch):
    """One enclosure widened across a rounding boundary: that value alone falls
    back, and every digit still equals the interval path's."""
    fast = symnurbs.interpolate(wave(30), 3, "uniform", "uniform", "centroid")
    enclosure(fast)
    ph, pl, z = fast._data.verified._lists
    z[7][1] = abs(ph[7][1]) * 1e-13
    asked = []
    real = VerifiedControlPoints.decimal

    def spy(self, i, d, digits):
        text = real(self, i, d, digits)
        asked.append(text is None)
        return text

    monkeypatch.setattr(VerifiedControlPoints, "decimal", spy)
    digits = [c.decimal(15) for p in fast.control_points for c in p]
    assert sum(asked) == 1
    assert fast._data._certified._cache != {}  # the interval path ran, for that value
    assert digits == interval_path(symnurbs.interpolate(wave(30), 3, "uniform", "uniform", "centroid"))


def refuse(monkeypatch, package):
    import builtins

    real_import = builtins.__import__

    def refusing(name, *args, **kwargs):
        if name == package or name.startswith(package + "."):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", refusing)


def test_without_numpy_the_interval_path_answers(monkeypatch):
    monkeypatch.setattr(verified_float, "_np", None)  # not imported yet
    refuse(monkeypatch, "numpy")
    curve = symnurbs.interpolate(wave(30), 3, "uniform", "uniform", "centroid")
    assert curve._data.verified.enclosure() is None
    digits = [c.decimal(15) for p in curve.control_points for c in p]
    assert curve._data._certified._cache != {}
    assert verified_float._np is False  # looked for once, not found
    monkeypatch.undo()
    monkeypatch.setattr(verified_float, "_np", None)
    monkeypatch.setattr(verified_float, "MIN_ROWS", 0)
    fast = symnurbs.interpolate(wave(30), 3, "uniform", "uniform", "centroid")
    assert digits == [c.decimal(15) for p in fast.control_points for c in p]
    assert fast._data._certified._cache == {}


def test_without_scipy_the_own_banded_lu_solves(monkeypatch):
    refuse(monkeypatch, "scipy")
    monkeypatch.setattr(verified_float, "_SCIPY_ROWS", 0)  # SciPy would be asked at any size
    curve = symnurbs.interpolate(wave(60), 3, "uniform", "average", "centroid")
    digits = [c.decimal(15) for p in curve.control_points for c in p]
    monkeypatch.undo()
    assert curve._data._certified._cache == {}
    monkeypatch.setattr(verified_float, "MIN_ROWS", 0)
    assert digits == interval_path(symnurbs.interpolate(wave(60), 3, "uniform", "average", "centroid"))


def test_enclosures_of_control_points_come_from_the_float_path_where_tight_enough():
    data = wave(40)
    curve = symnurbs.interpolate(data, 3, "uniform", "average", "centroid")
    expected = reference.reference_curve(data, 3, "uniform", "average", "centroid", dps=40)["control_points"]
    value = curve.control_points[17][1]
    box = value.enclosure(80)
    assert curve._data._certified._cache == {}  # no interval construction
    assert box.prec == 80
    assert Fraction(box.hi - box.lo) <= abs(box.lo) * Fraction(1, 2**80)
    with mpmath.workdps(60):
        lo, hi = (mpmath.mpf(x.numerator) / x.denominator for x in (box.lo, box.hi))
        assert lo <= mpmath.mpf(expected[17][1]) <= hi
    finer = value.enclosure(400)  # beyond a double-double: the interval path
    assert curve._data._certified._cache != {} and finer.prec >= 400
