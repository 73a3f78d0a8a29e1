"""Independent, deliberately naive, high-precision reference for symnurbs tests.

This module recomputes a *simple clamped interpolating NURBS curve* (thesis of
D. Halas, 2015, Definitions 3, 5, 6 and 7-13) with nothing but ``mpmath`` and
the standard library.  It never imports ``symnurbs``: the package is checked
against this file, not the other way round.  Every step is the textbook
definition, evaluated pointwise, without any clever reformulation:

* basis functions by the plain recursive Cox-de Boor formula, evaluated at a
  point (no piecewise-polynomial algebra);
* rational basis ``R_{i,p}(h) = N_{i,p}(h) w_i / sum_j N_{j,p}(h) w_j`` and the
  dense collocation system ``R(H) P = Q`` solved with ``mpmath.lu_solve``,
  one solve per coordinate;
* the per-span polynomial coefficients of the numerators and of the
  denominator are recovered by *sampling* the pointwise formulas at ``p+1``
  Chebyshev points strictly inside the span and solving a Vandermonde system.

Precision
---------
All work is done with ``mpmath.mp`` at a raised working precision
(``dps + 30`` decimal digits to start with).  After the computation the
condition numbers of the collocation matrix and of the Vandermonde matrices
are measured; if the digits they may destroy are not covered by the guard
digits, the whole computation is repeated at a higher precision.  Results are
finally rounded to ``dps`` significant decimal digits; they are ``mpmath.mpf``
values.  The global ``mp.dps`` is left untouched, so callers that do further
arithmetic on the results should raise it themselves
(``with mp.workdps(60): ...``).

Conventions (the reading of the thesis implemented here)
---------------------------------------------------------
``n + 1`` data points ``Q_0..Q_n`` (dimension >= 2), degree ``p >= 1`` with
``n >= p``, knot vector ``u_0..u_m`` with ``m = n + p + 1``, clamped:
``u_0 = ... = u_p = 0`` and ``u_{m-p} = ... = u_m = 1``.  The interior knots are
``u_{p+1} .. u_{m-p-1} = u_n``, i.e. there are ``n - p`` of them.

Parametrizations (Def. 10-12):
    ``"uniform"``      h_i = i / n;
    ``"chord"``        h_0 = 0, h_i = sum_{j=1}^{i} |Q_j - Q_{j-1}| / total;
    ``"centripetal"``  the same with the square roots of the distances.
    (``|.|`` is the Euclidean distance.)

Knot vectors (Def. 7-9):
    ``"uniform"``   u_i = (i - p) / (m - 2p),  i = p+1 .. m-p-1  (eq. 6;
                    m - 2p = n - p + 1);
    ``"average"``   u_{j+p} = (1/p) sum_{i=j}^{j+p-1} h_i,  j = 1 .. n-p
                    (eq. 7, the NURBS Book eq. 9.8);
    ``"centroid"``  centroids of consecutive groups of p + 2 points
                        T_0 = Q_0,
                        T_i = 1/(p+2) sum_{j=i-1}^{i+p} Q_j,  i = 1 .. n-p,
                        T_{n-p+1} = Q_n,
                    distances l_i = |T_i - T_{i-1}|, i = 1 .. n-p+1
                    (there are n - p + 1 of them), L = l_1 + ... + l_{n-p+1}
                    (ALL of them), and
                        u_i = (1/L) sum_{j=1}^{i-p} l_j,  i = p+1 .. m-p-1.
                    The thesis says "l_i, i = 1..n-p" and "L is the sum of all
                    these distances"; taken literally that would put the last
                    interior knot u_n at 1.  This module uses the consistent
                    reading above: L sums all n-p+1 distances, and the last
                    interior knot is (L - l_{n-p+1}) / L < 1.

Weights (Def. 13):
    ``"centroid"``  T = (1/(n+1)) sum Q_i, w_i = sqrt(|Q_i - T|), i.e. the
                    fourth root of the squared distance;
    ``"unit"``      w_i = 1.

Each of ``parametrization``, ``knots`` and ``weights`` may also be given as an
explicit sequence of numbers (used as is, no checks beyond lengths).

Basis (Def. 3): ``N_{i,0}(u) = 1`` for ``u`` in the half-open span
``[u_i, u_{i+1})`` and 0 otherwise (so 0 on zero-length spans), except that at
``u = u_m`` the last nonempty span is taken as closed.  In the recursion (2)
a term whose denominator ``u_{i+k} - u_i`` (or ``u_{i+k+1} - u_{i+1}``) is zero
is taken as 0 (the "0/0 = 0" convention).

Numbers accepted in the input: ``int``, ``fractions.Fraction`` (and any
``numbers.Rational``), ``str`` such as ``"3.5"`` or ``"7/2"`` (by their exact
decimal or fractional meaning), ``float`` (by its shortest repr, so 0.1 means
1/10), ``decimal.Decimal`` and ``mpmath.mpf``.

Errors: ``ValueError`` for malformed input, zero total chord length, zero
centroid distance sum, a zero weight or a vanishing denominator, and for a
(numerically) singular collocation system, e.g. when the Schoenberg-Whitney
condition fails; the message then names the h_i with ``N_{i,p}(h_i) = 0``.
"""

from __future__ import annotations

import math
import numbers
from decimal import Decimal
from fractions import Fraction

import mpmath
from mpmath import mp

__all__ = [
    "DEFAULT_DPS",
    "to_mpf",
    "centroid",
    "parameters",
    "knot_vector",
    "weights",
    "span_index",
    "basis_function",
    "rational_basis_function",
    "evaluate_pointwise",
    "evaluate",
    "reference_curve",
]

DEFAULT_DPS = 50
GUARD_DIGITS = 30
MAX_ATTEMPTS = 4


# --------------------------------------------------------------------------
# numbers
# --------------------------------------------------------------------------

def to_mpf(x):
    """Convert an input number to an ``mpf`` at the *current* precision."""
    if isinstance(x, bool):
        raise ValueError(f"not a number: {x!r}")
    if isinstance(x, mpmath.mpf):
        return +x
    if isinstance(x, int):
        return mp.mpf(x)
    if isinstance(x, Fraction):
        return mp.mpf(x.numerator) / x.denominator
    if isinstance(x, numbers.Rational):
        return mp.mpf(int(x.numerator)) / int(x.denominator)
    if isinstance(x, float):
        if not math.isfinite(x):
            raise ValueError(f"not a finite number: {x!r}")
        return to_mpf(Fraction(repr(x)))
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise ValueError(f"not a finite number: {x!r}")
        return to_mpf(Fraction(x))
    if isinstance(x, str):
        try:
            return to_mpf(Fraction(x.strip()))
        except (ValueError, ZeroDivisionError) as exc:
            raise ValueError(f"cannot read number {x!r}") from exc
    raise ValueError(f"unsupported number type: {x!r}")


def _round(x, dps):
    with mp.workdps(dps):
        return +x


def _points(points):
    Q = [[to_mpf(c) for c in pt] for pt in points]
    if len(Q) < 2:
        raise ValueError("need at least two points")
    dim = len(Q[0])
    if dim < 2:
        raise ValueError("points must have dimension >= 2")
    if any(len(q) != dim for q in Q):
        raise ValueError("all points must have the same dimension")
    return Q


def _dist(a, b):
    return mp.sqrt(mp.fsum((x - y) ** 2 for x, y in zip(a, b)))


# --------------------------------------------------------------------------
# parametrization, knots, weights (work on mpf lists, current precision)
# --------------------------------------------------------------------------

def _centroid(Q):
    k = len(Q)
    return [mp.fsum(q[d] for q in Q) / k for d in range(len(Q[0]))]


def _parameters(Q, method):
    n = len(Q) - 1
    if not isinstance(method, str):
        H = [to_mpf(h) for h in method]
        if len(H) != n + 1:
            raise ValueError(f"need {n + 1} parameters, got {len(H)}")
        return H
    if method == "uniform":
        return [mp.mpf(i) / n for i in range(n + 1)]
    if method in ("chord", "centripetal"):
        legs = [_dist(Q[j], Q[j - 1]) for j in range(1, n + 1)]
        if method == "centripetal":
            legs = [mp.sqrt(d) for d in legs]
        cumulative = [mp.zero]
        for d in legs:
            cumulative.append(cumulative[-1] + d)
        total = cumulative[-1]
        if total == 0:
            raise ValueError("zero total chord length: all points coincide")
        return [c / total for c in cumulative]
    raise ValueError(f"unknown parametrization {method!r}")


def _centroid_distances(Q, p):
    """T_0..T_{n-p+1} (Def. 9) and l_1..l_{n-p+1} (index 0 unused -> None)."""
    n = len(Q) - 1
    dim = len(Q[0])
    T = [list(Q[0])]
    for i in range(1, n - p + 1):
        T.append([mp.fsum(Q[j][d] for j in range(i - 1, i + p + 1)) / (p + 2)
                  for d in range(dim)])
    T.append(list(Q[n]))
    l = [None] + [_dist(T[i], T[i - 1]) for i in range(1, n - p + 2)]
    return T, l


def _knots(Q, H, p, method):
    n = len(Q) - 1
    m = n + p + 1
    if not isinstance(method, str):
        U = [to_mpf(u) for u in method]
        if len(U) != m + 1:
            raise ValueError(f"need {m + 1} knots, got {len(U)}")
        return U
    U = [None] * (m + 1)
    for i in range(p + 1):
        U[i] = mp.zero
    for i in range(m - p, m + 1):
        U[i] = mp.one
    interior = range(p + 1, m - p)  # i = p+1 .. m-p-1
    if method == "uniform":
        for i in interior:
            U[i] = mp.mpf(i - p) / (m - 2 * p)
    elif method == "average":
        for i in interior:
            U[i] = mp.fsum(H[j] for j in range(i - p, i)) / p
    elif method == "centroid":
        _, l = _centroid_distances(Q, p)
        L = mp.fsum(l[1:])
        if len(interior) and L == 0:
            raise ValueError("centroid knots: all centroid distances are zero")
        for i in interior:
            U[i] = mp.fsum(l[j] for j in range(1, i - p + 1)) / L
    else:
        raise ValueError(f"unknown knot vector {method!r}")
    return U


def _weights(Q, method):
    n = len(Q) - 1
    if not isinstance(method, str):
        W = [to_mpf(w) for w in method]
        if len(W) != n + 1:
            raise ValueError(f"need {n + 1} weights, got {len(W)}")
        return W
    if method == "unit":
        return [mp.one] * (n + 1)
    if method == "centroid":
        T = _centroid(Q)
        W = [mp.sqrt(_dist(q, T)) for q in Q]
        for i, w in enumerate(W):
            if w == 0:
                raise ValueError(f"zero centroid weight: point Q_{i} is the centroid")
        return W
    raise ValueError(f"unknown weighting {method!r}")


# --------------------------------------------------------------------------
# public helpers on raw input
# --------------------------------------------------------------------------

def centroid(points, dps=DEFAULT_DPS):
    """Centroid T of all points (eq. 13), rounded to ``dps``."""
    with mp.workdps(dps + GUARD_DIGITS):
        T = _centroid(_points(points))
    return [_round(t, dps) for t in T]


def parameters(points, method, dps=DEFAULT_DPS):
    """Parameter vector H (Def. 10-12), rounded to ``dps``."""
    with mp.workdps(dps + GUARD_DIGITS):
        H = _parameters(_points(points), method)
    return [_round(h, dps) for h in H]


def knot_vector(points, degree, method, parametrization="uniform", dps=DEFAULT_DPS):
    """Knot vector U (Def. 7-9), rounded to ``dps``.

    ``parametrization`` only matters for ``method="average"``.
    """
    p = _check_degree(degree, len(points) - 1)
    with mp.workdps(dps + GUARD_DIGITS):
        Q = _points(points)
        H = _parameters(Q, parametrization)
        U = _knots(Q, H, p, method)
    return [_round(u, dps) for u in U]


def weights(points, method="centroid", dps=DEFAULT_DPS):
    """Weights (Def. 13 or unit), rounded to ``dps``."""
    with mp.workdps(dps + GUARD_DIGITS):
        W = _weights(_points(points), method)
    return [_round(w, dps) for w in W]


# --------------------------------------------------------------------------
# basis functions, evaluated pointwise (generic arithmetic, current precision)
# --------------------------------------------------------------------------

def span_index(knots, u):
    """Index j with u in [u_j, u_{j+1}); at u = u_m the last nonempty span.

    Returns None if u lies outside [u_0, u_m].
    """
    U = knots
    m = len(U) - 1
    for j in range(m):
        if U[j] <= u < U[j + 1]:
            return j
    if u == U[m]:
        for j in range(m - 1, -1, -1):
            if U[j] < U[j + 1]:
                return j
    return None


def _n0(i, knots, u):
    U = knots
    if U[i] <= u < U[i + 1]:
        return 1
    if u == U[-1] and U[i] < U[i + 1] and span_index(U, u) == i:
        return 1
    return 0


def basis_function(i, p, knots, u):
    """N_{i,p}(u) by the naive recursive Cox-de Boor formula (eq. 1-2).

    Works with any number type supporting + - * / and comparisons (mpf,
    Fraction, ...); computes in the current mpmath precision for mpf input.
    """
    U = knots
    # Support of N_{i,p} is [u_i, u_{i+p+1}]; outside it every branch of the
    # recursion below returns exactly 0, so stopping early changes no value.
    if u < U[i] or u > U[i + p + 1]:
        return 0
    if p == 0:
        return _n0(i, U, u)
    value = 0
    d1 = U[i + p] - U[i]
    if d1 != 0:
        value = value + (u - U[i]) / d1 * basis_function(i, p - 1, U, u)
    d2 = U[i + p + 1] - U[i + 1]
    if d2 != 0:
        value = value + (U[i + p + 1] - u) / d2 * basis_function(i + 1, p - 1, U, u)
    return value


def _all_basis(n, p, knots, u):
    return [basis_function(i, p, knots, u) for i in range(n + 1)]


def rational_basis_function(i, p, knots, weights, u):
    """R_{i,p}(u) = N_{i,p}(u) w_i / sum_j N_{j,p}(u) w_j  (eq. 3)."""
    n = len(weights) - 1
    N = _all_basis(n, p, knots, u)
    den = sum(N[j] * weights[j] for j in range(n + 1))
    if den == 0:
        raise ValueError(f"rational basis denominator vanishes at u = {u}")
    return N[i] * weights[i] / den


def _homogeneous(p, knots, weights, control_points, u):
    n = len(weights) - 1
    N = _all_basis(n, p, knots, u)
    dim = len(control_points[0])
    den = mp.fsum(N[i] * weights[i] for i in range(n + 1))
    nums = [mp.fsum(N[i] * weights[i] * control_points[i][d] for i in range(n + 1))
            for d in range(dim)]
    return nums, den


def evaluate_pointwise(knots, degree, weights, control_points, u):
    """C(u) = sum_i R_{i,p}(u) P_i (eq. 4) with the pointwise basis."""
    nums, den = _homogeneous(degree, knots, weights, control_points, u)
    if den == 0:
        raise ValueError(f"curve denominator vanishes at u = {u}")
    return [x / den for x in nums]


def _horner(coeffs, u):
    acc = mp.zero
    for c in reversed(coeffs):
        acc = acc * u + c
    return acc


def evaluate(result, u):
    """Evaluate a ``reference_curve`` result at u from its span polynomials.

    The span is chosen half-open, the last one closed.  Computes in the
    current mpmath precision (raise ``mp.dps`` for full accuracy).
    """
    u = to_mpf(u)
    entries = result["coordinates"]
    chosen = None
    for k, e in enumerate(entries):
        a, b = e["span"]
        if a <= u < b or (k == len(entries) - 1 and u == b):
            chosen = e
            break
    if chosen is None:
        raise ValueError(f"u = {u} outside the curve's domain")
    den = _horner(chosen["denominator"], u)
    if den == 0:
        raise ValueError(f"curve denominator vanishes at u = {u}")
    return [_horner(c, u) / den for c in chosen["numerators"]]


# --------------------------------------------------------------------------
# the curve
# --------------------------------------------------------------------------

def _check_degree(degree, n):
    if isinstance(degree, bool) or not isinstance(degree, int) or degree < 1:
        raise ValueError(f"degree must be an integer >= 1, got {degree!r}")
    if n < degree:
        raise ValueError(f"degree {degree} needs at least {degree + 1} points, got {n + 1}")
    return degree


def _log10(x):
    x = abs(x)
    if x == 0:
        return 0.0
    return float(mp.log10(x))


def _chebyshev_points(a, b, count):
    mid = (a + b) / 2
    half = (b - a) / 2
    return [mid - half * mp.cos((2 * k + 1) * mp.pi / (2 * count)) for k in range(count)]


def _sw_diagnostic(H, U, p, n):
    bad = []
    for i in range(n + 1):
        if basis_function(i, p, U, H[i]) == 0:
            bad.append(f"h_{i} = {mp.nstr(H[i], 12)} not in (u_{i}, u_{i + p + 1}) = "
                       f"({mp.nstr(U[i], 12)}, {mp.nstr(U[i + p + 1], 12)})")
    if bad:
        return "; Schoenberg-Whitney condition fails: " + "; ".join(bad)
    return ""


class _NeedMorePrecision(Exception):
    pass


def _singular(message, H, U, p, n, cause=None):
    """Singular to working precision: certain if Schoenberg-Whitney fails
    (N_{i,p}(h_i) = 0 for some i), otherwise retry at a higher precision."""
    diagnostic = _sw_diagnostic(H, U, p, n)
    if diagnostic:
        raise ValueError(message + diagnostic) from cause
    raise _NeedMorePrecision(message) from cause


def _compute(points, p, parametrization, knots, weighting, work):
    """One pass of the whole construction at the current precision ``work``."""
    Q = _points(points)
    n = len(Q) - 1
    dim = len(Q[0])
    H = _parameters(Q, parametrization)
    U = _knots(Q, H, p, knots)
    W = _weights(Q, weighting)

    # collocation matrix R(H), eq. (5)
    rows = []
    for r in range(n + 1):
        N = _all_basis(n, p, U, H[r])
        den = mp.fsum(N[j] * W[j] for j in range(n + 1))
        if den == 0:
            raise ValueError(f"rational basis denominator vanishes at h_{r} = {H[r]}"
                             + _sw_diagnostic(H, U, p, n))
        rows.append([N[j] * W[j] / den for j in range(n + 1)])
    A = mp.matrix(rows)
    # Schoenberg-Whitney: the system is singular if some N_{i,p}(h_i) = 0.
    diagnostic = _sw_diagnostic(H, U, p, n)
    if diagnostic:
        raise ValueError("collocation system is singular" + diagnostic)
    try:
        cond_R = mp.cond(A)
        P_columns = [mp.lu_solve(A, mp.matrix([Q[r][d] for r in range(n + 1)]))
                     for d in range(dim)]
    # mpmath 1.3 LU_decomp fails with TypeError (pivot index None) when a
    # remaining column is exactly zero; that is a singular matrix too.
    except (ZeroDivisionError, TypeError) as exc:
        _singular("collocation system is numerically singular", H, U, p, n, exc)
    lost = _log10(cond_R)
    if lost > work - 10:
        _singular(f"collocation system is numerically singular (condition ~1e{lost:.0f})",
                  H, U, p, n)
    P = [[P_columns[d][i] for d in range(dim)] for i in range(n + 1)]

    # per-span coefficients by sampling + Vandermonde
    coordinates = []
    worst_vandermonde = 0.0
    for j in range(len(U) - 1):
        a, b = U[j], U[j + 1]
        if not a < b:
            continue
        xs = _chebyshev_points(a, b, p + 1)
        V = mp.matrix([[x ** e for e in range(p + 1)] for x in xs])
        samples = [_homogeneous(p, U, W, P, x) for x in xs]
        try:
            worst_vandermonde = max(worst_vandermonde, _log10(mp.cond(V)))
            den_c = mp.lu_solve(V, mp.matrix([s[1] for s in samples]))
            num_c = [mp.lu_solve(V, mp.matrix([s[0][d] for s in samples]))
                     for d in range(dim)]
        except (ZeroDivisionError, TypeError) as exc:
            raise _NeedMorePrecision("Vandermonde system numerically singular") from exc
        coordinates.append({
            "span": (a, b),
            "numerators": [[num_c[d][e] for e in range(p + 1)] for d in range(dim)],
            "denominator": [den_c[e] for e in range(p + 1)],
        })
    result = {
        "parameters": H,
        "knots": U,
        "weights": W,
        "control_points": P,
        "coordinates": coordinates,
    }
    return result, lost + worst_vandermonde


def _round_tree(obj, dps):
    if isinstance(obj, mpmath.mpf):
        return _round(obj, dps)
    if isinstance(obj, dict):
        return {k: _round_tree(v, dps) for k, v in obj.items()}
    if isinstance(obj, tuple):
        return tuple(_round_tree(v, dps) for v in obj)
    if isinstance(obj, list):
        return [_round_tree(v, dps) for v in obj]
    return obj


def reference_curve(points, degree, parametrization, knots, weights="centroid",
                    dps=DEFAULT_DPS):
    """Reference construction of the simple clamped interpolating NURBS curve.

    Parameters: ``points`` (n+1 points, dimension >= 2), ``degree`` p,
    ``parametrization`` in {"uniform", "chord", "centripetal"} or a sequence,
    ``knots`` in {"uniform", "average", "centroid"} or a sequence,
    ``weights`` in {"centroid", "unit"} or a sequence, ``dps`` the number of
    significant decimal digits of the returned ``mpf`` values.

    Returns a dict with keys ``"parameters"``, ``"knots"``, ``"weights"``,
    ``"control_points"`` (list of n+1 coordinate lists) and ``"coordinates"``:
    one entry per nonempty knot span [u_j, u_{j+1}), in increasing order,
    ``{"span": (a, b), "numerators": [[c0..cp] per coordinate],
    "denominator": [c0..cp]}`` with coefficients in ascending powers of the
    global parameter u, where on that span
    denominator(u) = sum_i N_{i,p}(u) w_i and
    numerator_d(u) = sum_i N_{i,p}(u) w_i P_{i,d}.

    Raises ``ValueError`` on bad input and on a singular collocation system.
    """
    if isinstance(dps, bool) or not isinstance(dps, int) or dps < 1:
        raise ValueError(f"dps must be a positive integer, got {dps!r}")
    p = _check_degree(degree, len(points) - 1)
    work = dps + GUARD_DIGITS
    last_error = None
    for _ in range(MAX_ATTEMPTS):
        try:
            with mp.workdps(work):
                result, lost = _compute(points, p, parametrization, knots, weights, work)
        except _NeedMorePrecision as exc:
            last_error = exc
            work *= 2
            continue
        if dps + lost + 10 <= work:
            return _round_tree(result, dps)
        last_error = None
        work = max(2 * work, int(math.ceil(dps + lost)) + GUARD_DIGITS)
    if last_error is not None:
        raise ValueError(str(last_error))
    raise ValueError("system too ill-conditioned to reach the requested precision")
