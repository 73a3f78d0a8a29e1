"""Certified control points of long rational bands by verified floating point (NumPy).

On a rational path with fourth-root weights (uniform or averaging knots on
uniform parameters, centroid weights) the control points P solve

    A·P = b,   A = N·diag(w),   b_r = W(h_r)·Q_r = Σ_k A_rk·Q_r,

with N the rational collocation band and w_k = r_k^(1/4).  A is banded, totally
nonnegative and nonsingular (N is a B-spline collocation matrix under
Schoenberg–Whitney, scaled by positive columns), so its inverse has the
checkerboard sign pattern and |A⁻¹| = (D·A·D)⁻¹ with D = diag((−1)^i), as in
:mod:`symnurbs.kernel.verified_band`.  :class:`VerifiedControlPoints` encloses P
in IEEE double arithmetic, vectorised in NumPy:

1. the exact inputs as double-doubles with rigorous error bounds: N_rk and Q_r
   (Fractions: hi correctly rounded, lo the correctly rounded remainder, error
   ≤ u·|lo|), w_k = (a/b)^(1/4) from the integer fourth root
   t = ⌊(a·b³·2^(4s))^(1/4)⌋ (w_k ∈ [t, t+1]/(b·2^s) exactly), u = 2^-53;
2. a pilot solve of A·P = b in plain floats (LAPACK's banded solver from 5,000
   rows when SciPy is present, else a banded LU without pivoting, which a TN
   matrix needs none of) — a solution beyond the range of the analysis stops
   here —, then one step of iterative refinement with the residual in
   double-double;
3. the residual r_r = Σ_k A_rk·(Q_r − P̃_k) of the refined P̃ = ph + pl: the
   differences by TwoSum, the products by TwoProduct (Dekker–Veltkamp
   splitting), the sum by Ogita–Rump–Oishi's Sum2, whose error is ≤ u·|s| +
   γ_(m−1)²·Σ|p_i| (γ_k = k·u/(1 − k·u); "Accurate sum and dot product",
   SIAM J. Sci. Comput. 26 (2005), Prop. 4.5), plus the rounding of the inputs
   and of the few products kept to working precision (|fl(x) − x| ≤ u·|fl(x)|);
   every bound is itself computed from non-negative floats and enlarged by the
   factor 1 + 2^-40 (≥ the (1 + u)^k of its own ≤ 100 roundings) and an absolute
   2^-1000 per term (any underflow);
4. |P − P̃| ≤ |A⁻¹|·m ≤ ẑ, with ẑ = |A⁻¹·D·2m| from the float solve and proven by
   D·A·D·ẑ ≥ m row by row, its lower end bounded through γ_k of the float dot
   product and the errors of the entries (step 3 of verified_band);
5. a decimal is certified when the whole of [ph + pl − ẑ, ph + pl + ẑ] lies
   strictly inside one rounding cell (exact integer arithmetic).

The values it cannot certify (an enclosure across a rounding boundary or around
zero, magnitudes outside [2^-300, 2^300], a failed proof) are left to the
interval path: :meth:`VerifiedControlPoints.decimal` returns None.  Without
NumPy the class reports nothing and every value takes that path.  The radius
is about Skeel's componentwise condition times u², so a double-double certifies
15 digits while the solve loses fewer than about 50 bits: averaging knots at any
length measured (10⁵ points), uniform knots on uneven sites only up to about a
thousand points (their control points grow exponentially: docs/performance.md,
case 14).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

from mpmath.libmp import from_float, mpf_add, mpf_sub, round_ceiling, round_floor

from .decimal_text import format_decimal
from .interval import Interval

#: NumPy (the `fast` extra), imported on first use so that importing symnurbs stays
#: light: None before, False where it is not installed.
_np = None

__all__ = ["VerifiedControlPoints", "available", "prepare", "certified_digits", "MAX_DIGITS", "MIN_ROWS"]

#: The unit roundoff of IEEE double, round to nearest.
UNIT = 2.0**-53
#: Veltkamp's splitting constant 2^27 + 1.
_SPLIT = 134217729.0
#: The factor every computed bound is enlarged by, and the absolute slack per term.
_SAFE, _TINY = 1.0 + 2.0**-40, 2.0**-1000
#: Magnitudes the error analysis admits (no overflow, no underflow of a product's parts).
_LOW, _HIGH = 2.0**-300, 2.0**300
#: Bits of the weights' integer fourth roots.
_ROOT_BITS = 112
#: Smaller systems are left to the interval path (fast there; importing NumPy is not).
MIN_ROWS = 100
#: Systems from this many rows on are solved by SciPy's LAPACK band solver when SciPy is installed.
_SCIPY_ROWS = 5000
#: Decimals asked for beyond this many digits go to the interval path.
MAX_DIGITS = 24


def available() -> bool:
    """Whether NumPy is importable (the verified float path can run at all)."""
    global _np
    if _np is None:
        try:
            import numpy
        except ImportError:
            _np = False
        else:
            _np = numpy
    return _np is not False


def gamma(k: int) -> float:
    """γ_k = k·u / (1 − k·u), rounded up (a float a little above)."""
    return (k * UNIT / (1 - k * UNIT)) * _SAFE


# -- error-free transformations (vectorised) -------------------------------------


def two_sum(a, b):
    """s + e = a + b exactly, s = fl(a + b) (Knuth)."""
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def _split(a):
    c = _SPLIT * a
    hi = c - (c - a)
    return hi, a - hi


def two_product(a, b):
    """p + e = a·b exactly, p = fl(a·b) (Dekker), barring underflow and overflow."""
    p = a * b
    ah, al = _split(a)
    bh, bl = _split(b)
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def sum2(columns):
    """Ogita–Rump–Oishi Sum2 of the arrays ``columns`` (summed elementwise):
    (res, bound) with |res − Σ| ≤ bound, where bound = (u·|res| + γ_(m−1)²·Σ|p|)/(1 − u)."""
    s = columns[0]
    q = _np.zeros_like(s)
    magnitude = _np.abs(s)
    for p in columns[1:]:
        s, e = two_sum(s, p)
        q = q + e
        magnitude = magnitude + _np.abs(p)
    res = s + q
    g = gamma(len(columns) - 1)
    bound = (UNIT * _np.abs(res) + (g * g) * magnitude) * (_SAFE / (1 - UNIT))
    return res, bound


# -- exact inputs as double-doubles with error bounds (Python integers) -----------


def double_double(x: Fraction) -> tuple[float, float, float]:
    """(hi, lo, err): hi = fl(x), lo = fl(x − hi), |x − hi − lo| ≤ err.

    Raises OverflowError beyond the double range."""
    num, den = x.numerator, x.denominator
    hi = num / den  # CPython's int true division rounds correctly
    m, k = hi.as_integer_ratio()
    rest = num * k - m * den
    if rest == 0:
        return hi, 0.0, 0.0
    lo = rest / (den * k)
    return hi, lo, abs(lo) * UNIT * _SAFE + _TINY


def fourth_root(r: Fraction) -> tuple[float, float, float]:
    """(hi, lo, err) with |r^(1/4) − hi − lo| ≤ err, from the integer fourth root:
    t = ⌊(a·b³·2^(4s))^(1/4)⌋ gives r^(1/4) = (a·b³)^(1/4)/b ∈ [t, t+1]/(b·2^s)."""
    a, b = r.numerator, r.denominator
    m = a * b**3
    s = _ROOT_BITS - m.bit_length() // 4
    t = math.isqrt(math.isqrt(m << (4 * s) if s >= 0 else m >> (-4 * s)))
    scale = Fraction(1, 2 ** (s + 1)) if s + 1 >= 0 else Fraction(2 ** (-s - 1))
    hi, lo, err = double_double(Fraction(2 * t + 1, b) * scale)  # the midpoint of [t, t+1]/(b·2^s)
    radius = float(scale / b)  # correctly rounded: within a factor 1 ± u of the true radius
    return hi, lo, err + radius * (1 + 2 * UNIT) * _SAFE


# -- the banded float solve -------------------------------------------------------


class _Band:
    """A·X ≈ B in floating point for the banded A (rows (first column, values)):
    SciPy's ``solve_banded`` when importable, else an LU without pivoting."""

    def __init__(self, cols, values):
        self.size, width = values.shape
        offsets = cols - _np.arange(self.size)[:, None]
        self.lower = int(max(0, -offsets.min()))
        self.upper = int(max(0, offsets.max()))
        rows = _np.broadcast_to(_np.arange(self.size)[:, None], cols.shape)
        self.ab = _np.zeros((self.lower + self.upper + 1, self.size))
        self.ab[self.upper + rows - cols, cols] = values
        solve_banded = None
        if self.size >= _SCIPY_ROWS:  # below, importing SciPy costs more than the solves in Python
            try:
                from scipy.linalg import solve_banded
            except ImportError:
                pass
        self._scipy = solve_banded
        self._lu = None

    def solve(self, rhs):
        if self._scipy is not None:
            try:
                return self._scipy((self.lower, self.upper), self.ab, rhs, check_finite=False)
            except (ValueError, ArithmeticError) as error:  # numpy.linalg.LinAlgError is a ValueError
                raise _Unverified(f"the float solve failed: {error}") from None
        return self._lu_solve(rhs)

    def _factor(self):
        """LU without pivoting in Python floats, on the band (row r: columns r−lower..r+upper)."""
        lower, upper, n = self.lower, self.upper, self.size
        dense = [[float(self.ab[upper + r - c, c]) if 0 <= c < n else 0.0
                  for c in range(r - lower, r + upper + 1)] for r in range(n)]
        width = lower + upper + 1
        multipliers = [[] for _ in range(n)]
        for k in range(n):
            pivot_row = dense[k]
            pivot = pivot_row[lower]
            if pivot == 0:
                raise ZeroDivisionError(f"zero pivot in row {k}")
            for r in range(k + 1, min(n, k + lower + 1)):
                row = dense[r]
                shift = r - k  # column c sits at c − r + lower in row r
                entry = row[lower - shift]
                if entry:
                    f = entry / pivot
                    multipliers[r].append((k, f))
                    for j in range(lower + 1, width):
                        if j - shift >= 0:
                            row[j - shift] -= f * pivot_row[j]
                    row[lower - shift] = 0.0
        self._lu = (dense, multipliers)

    def _lu_solve(self, rhs):
        if self._lu is None:
            self._factor()
        dense, multipliers = self._lu
        lower, n = self.lower, self.size
        out = _np.empty_like(rhs)
        for d in range(rhs.shape[1]):
            y = [float(v) for v in rhs[:, d]]
            for r in range(n):
                acc = y[r]
                for k, f in multipliers[r]:
                    acc -= f * y[k]
                y[r] = acc
            for k in range(n - 1, -1, -1):
                row = dense[k]
                acc = y[k]
                for j in range(lower + 1, len(row)):
                    c = k - lower + j
                    if c < n and row[j]:
                        acc -= row[j] * y[c]
                y[k] = acc / row[lower]
            out[:, d] = y
        return out


# -- the verified solve ---------------------------------------------------------------


class VerifiedControlPoints:
    """Enclosures of the control points P of A·P = b (module docstring) for the
    rational band ``band`` (rows (first column, Fractions)), the weights'
    fourth powers ``radicands`` and the data ``points``; computed once, on the
    first :meth:`decimal` or :meth:`enclosure`."""

    def __init__(self, band: Sequence, radicands: Sequence[Fraction], points: Sequence[Sequence[Fraction]]):
        self._inputs = (band, radicands, points)
        self._rows = len(band)
        self._result = None
        self._done = False

    def enclosure(self):
        """(ph, pl, z) NumPy arrays of shape (rows, dimension) with every P_i,d in
        [ph + pl − z, ph + pl + z] (z = inf where unproven), or None (no NumPy,
        inputs out of range, the proof failed)."""
        if not self._done:
            self._done = True
            if available():
                try:
                    self._result = _enclose(*self._inputs)
                    self._lists = tuple(a.tolist() for a in self._result)  # Python floats index faster
                except (OverflowError, ZeroDivisionError, _Unverified):
                    self._result = None
            self._inputs = None
        return self._result

    def decimal(self, i: int, d: int, digits: int) -> str | None:
        """P_i,d correctly rounded to ``digits`` significant digits where the
        enclosure proves them, else None (the caller's interval path decides)."""
        if not 1 <= digits <= MAX_DIGITS or self._rows < MIN_ROWS:
            return None
        box = self.enclosure()
        if box is None:
            return None
        ph, pl, z = self._lists
        return certified_digits(ph[i][d], pl[i][d], z[i][d], digits)


    def interval(self, i: int, d: int, prec: int) -> Interval | None:
        """P_i,d as an :class:`Interval` where its enclosure is within 2^-prec of
        its magnitude (else None: the caller's interval path is tighter)."""
        if self._rows < MIN_ROWS or self.enclosure() is None:
            return None
        ph, pl, z = self._lists
        hi, lo, radius = ph[i][d], pl[i][d], z[i][d]
        if not (math.isfinite(radius) and radius <= abs(hi) * 2.0**-prec):
            return None
        centre = mpf_add(from_float(hi), from_float(lo), 0)  # exact
        return Interval((mpf_sub(centre, from_float(radius), prec + 64, round_floor),
                         mpf_add(centre, from_float(radius), prec + 64, round_ceiling)), prec)


class _Unverified(ArithmeticError):
    """The float path cannot prove this system (out of range, or the bound failed)."""


def certified_digits(hi: float, lo: float, radius: float, digits: int) -> str | None:
    """The ``digits``-digit rounding of every x in [hi + lo − radius, hi + lo + radius],
    or None when that interval is not strictly inside one rounding cell (or
    reaches zero).  Exact integer arithmetic on the binary floats."""
    if not (hi and math.isfinite(hi) and math.isfinite(lo) and math.isfinite(radius)) or radius * 4 >= abs(hi):
        return None
    (mh, eh), (ml, el), (mr, er) = _binary(hi), _binary(lo), _binary(radius)
    e = min(eh, el, er)
    centre = (mh << (eh - e)) + (ml << (el - e))
    sign, centre = (-1, -centre) if centre < 0 else (1, centre)
    low, high = centre - (mr << (er - e)), centre + (mr << (er - e))  # all times 2^e
    if low <= 0:
        return None
    top = 10**digits
    k = math.floor(math.log10(abs(hi))) - digits + 1  # the exponent of the last digit, to within one
    for _ in range(3):
        a, b = (1 << max(e, 0)) * 10 ** max(-k, 0), (1 << max(-e, 0)) * 10 ** max(k, 0)  # 2^e / 10^k = a/b
        mantissa = (2 * centre * a + b) // (2 * b)  # the rounding of the centre, halves up
        if mantissa < top // 10:
            k -= 1
        elif mantissa >= top:
            k += 1
        else:
            break
    else:  # pragma: no cover - log10 is never off by more than one
        return None
    index_low, rest_low = divmod(2 * low * a + b, 2 * b)
    index_high = (2 * high * a + b) // (2 * b)
    if not (index_low == index_high == mantissa and rest_low):
        return None  # across a boundary (M ± 1/2)·10^k, or on one
    if mantissa == top // 10 and not 20 * low * a > (2 * top - 1) * b:
        return None  # below a decade the cell ends at (M − 1/20)·10^k: finer digits there
    return format_decimal((sign, mantissa, k), digits)


def _binary(x: float) -> tuple[int, int]:
    """(m, e) with x = m·2^e exactly."""
    num, den = x.as_integer_ratio()
    return num, 1 - den.bit_length()


def _dd_array(values):
    """Fractions → three float arrays (hi, lo, err) of the same shape as the nested list."""
    triples = [double_double(v) for v in values]
    out = _np.array(triples, dtype=float).reshape(len(values), 3)
    return out[:, 0], out[:, 1], out[:, 2]


def _check_range(*arrays):
    for a in arrays:
        m = _np.abs(a)
        if not _np.all(_np.isfinite(a)) or _np.any((m != 0) & ((m < _LOW) | (m > _HIGH))):
            raise _Unverified("a value outside the range of the float error analysis")


def _enclose(band, radicands, points):
    with _np.errstate(all="ignore"):  # an overflow to inf or a nan fails the range checks, never the proof
        inputs, ph, pl = prepare(band, radicands, points)
        r1, bound = inputs.residual(ph, pl)
        m = (_np.abs(r1) + bound) * _SAFE
        return ph, pl, inputs.bound(m)


def prepare(band, radicands, points):
    """(the enclosed system, ph, pl): the inputs as double-doubles with their
    error bounds, and the candidate P̃ = ph + pl of a float solve refined once."""
    size = len(band)
    width = len(band[0][1])
    if any(len(values) != width for _, values in band) or len(radicands) != size or len(points) != size:
        raise _Unverified("rows of unequal length")
    dim = len(points[0])
    first = _np.array([lo for lo, _ in band], dtype=_np.int64)
    cols = first[:, None] + _np.arange(width)[None, :]
    if cols.min() < 0 or cols.max() >= size:
        raise _Unverified("a band entry outside the matrix")

    # a pilot solve in plain floats (N and Q correctly rounded, w to float accuracy): a
    # solution beyond the range of the analysis is refused before the costly conversions
    entries = [v for _, values in band for v in values]
    coordinates = [c for q in points for c in q]
    pilot = _np.array([float(v) for v in entries]).reshape(size, width) * _np.array(
        [float(r) ** 0.25 for r in radicands])[cols]
    solver = _Band(cols, pilot)
    p0 = solver.solve(pilot.sum(axis=1)[:, None] * _np.array([float(c) for c in coordinates]).reshape(size, dim))
    _check_range(p0)

    nh, nl, en = (a.reshape(size, width) for a in _dd_array(entries))
    wh, wl, ew = _np.array([fourth_root(r) for r in radicands], dtype=float).T
    qh, ql, eq = (a.reshape(size, dim) for a in _dd_array(coordinates))
    _check_range(nh, wh, qh)

    # c = N_rk·w_k as ch + cl, |c − (ch + cl)| ≤ ec
    whc, wlc, ewc = wh[cols], wl[cols], ew[cols]
    t1, t2 = two_product(nh, whc)
    t3, t4, t5 = nh * wlc, nl * whc, nl * wlc
    ch, cl = t1, ((t2 + t3) + t4) + t5
    absn, absw = _np.abs(nh) + _np.abs(nl), _np.abs(whc) + _np.abs(wlc)
    ec = (absn * ewc + absw * en + en * ewc + UNIT * (_np.abs(t3) + _np.abs(t4) + _np.abs(t5))
          + gamma(3) * (_np.abs(t2) + _np.abs(t3) + _np.abs(t4) + _np.abs(t5)) + 8 * _TINY) * _SAFE
    inputs = _Inputs(cols, ch, cl, ec, qh, ql, eq, solver)  # the pilot's factors serve the refinement and the bound
    r0, _ = inputs.residual(p0, _np.zeros_like(p0))
    ph, pl = two_sum(p0, inputs.solver.solve(r0))  # one step of refinement: P̃ = ph + pl exactly
    small = _np.abs(ph) < _LOW  # the candidate is ours to choose: tiny parts become exact zeros
    ph, pl = _np.where(small, 0.0, ph), _np.where(small, 0.0, pl)
    pl = _np.where(_np.abs(pl) < _np.abs(ph) * 2.0**-120, 0.0, pl)
    _check_range(ph)
    return inputs, ph, pl


class _Inputs:
    """The enclosed system, row r: Σ_k c_rk·(Q_r − P_k) = 0 over the band's columns."""

    def __init__(self, cols, ch, cl, ec, qh, ql, eq, solver):
        self.cols, self.ch, self.cl, self.ec = cols, ch, cl, ec
        self.solver = solver
        self.qh, self.ql, self.eq = qh, ql, eq
        size = len(cols)
        self.signs = _np.where((cols + _np.arange(size)[:, None]) % 2 == 0, 1.0, -1.0)

    def residual(self, ph, pl):
        """(res, bound), arrays (rows, dimension): |Σ_k c_rk·(Q_r − ph_k − pl_k) − res| ≤ bound."""
        cols, ch, cl, ec = self.cols, self.ch, self.cl, self.ec
        res = _np.empty_like(ph)
        out = _np.empty_like(ph)
        for d in range(ph.shape[1]):
            s1, e1 = two_sum(self.qh[:, d][:, None], -ph[cols, d])
            s2, e2 = two_sum(self.ql[:, d][:, None], -pl[cols, d])
            dh, dl = s1, (e1 + s2) + e2
            ed = (gamma(2) * (_np.abs(e1) + _np.abs(s2) + _np.abs(e2)) + self.eq[:, d][:, None] + 4 * _TINY) * _SAFE
            p1, p2 = two_product(ch, dh)
            p3, p4, p5 = ch * dl, cl * dh, cl * dl
            terms = [t[:, j] for j in range(cols.shape[1]) for t in (p1, p2, p3, p4, p5)]
            res[:, d], summed = sum2(terms)
            products = (ec * (_np.abs(dh) + _np.abs(dl)) + (_np.abs(ch) + _np.abs(cl)) * ed + ec * ed
                        + UNIT * (_np.abs(p3) + _np.abs(p4) + _np.abs(p5)) + 16 * _TINY)
            out[:, d] = (summed + products.sum(axis=1)) * _SAFE
        return res, out

    def bound(self, m, rounds: int = 3):
        """ẑ ≥ |A⁻¹|·m per column, proven by D·A·D·ẑ ≥ m (the lower end of the
        float product, its rounding γ_k and the entries' errors bounded)."""
        alternate = _np.where(_np.arange(len(m)) % 2 == 0, 1.0, -1.0)[:, None]
        if not _np.all(_np.isfinite(m)):
            raise _Unverified("a residual bound is not finite")
        z = _np.zeros_like(m)
        target = m
        for _ in range(rounds + 1):
            z = z + _np.abs(self.solver.solve(alternate * (2 * target)))
            deficit = self._deficit(z, m)
            if not _np.any(deficit > 0):
                return z
            target = deficit
        raise _Unverified("could not prove the error bound of the float solve")

    def _deficit(self, z, m):
        """max(0, (m + err)·safe − S) per row and column, S the float value of
        (D·A·D·z)_r: zero everywhere proves D·A·D·z ≥ m."""
        cols, ch = self.cols, self.ch
        k = cols.shape[1]
        out = _np.empty_like(m)
        for d in range(m.shape[1]):
            zc = z[cols, d]
            s = (self.signs * ch * zc).sum(axis=1)
            err = (gamma(k) * (_np.abs(ch) * zc).sum(axis=1) + ((_np.abs(self.cl) + self.ec) * zc).sum(axis=1)
                   + k * _TINY) * _SAFE
            need = (m[:, d] + err) * _SAFE
            if not (_np.all(_np.isfinite(s)) and _np.all(_np.isfinite(need))):
                raise _Unverified("the bound's check is not finite")
            out[:, d] = _np.where(s >= need, 0.0, need - s + need * 2.0**-30)
        return out
