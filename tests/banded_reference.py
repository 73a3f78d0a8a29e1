"""The reference construction of tests/reference.py for long curves (1,000 points
and more), where its dense mpmath solve (O(n³) at 80 digits) is out of reach.

It shares no code with symnurbs.  H, U and w are tests/reference.py's own
(``parameters``, ``knot_vector``, ``weights``), the rows of the collocation
system are its pointwise Cox–de Boor ``basis_function`` at h_i, only on the p+1
functions whose support holds h_i; the banded system R·P = Q is solved by
Gaussian elimination without pivoting (R is totally nonnegative), in mpmath at a
working precision doubled until two solves agree to the digits asked for.  The
coefficients of a span's numerators and denominator are recovered, as in
tests/reference.py, by sampling at p+1 Chebyshev points inside the span and
solving the Vandermonde system."""

from __future__ import annotations

import bisect

import mpmath
from mpmath import mp

import reference


def _rows(H, U, W, p):
    """Per parameter h_r: (first column, [R_{j,p}(h_r) for the p+1 columns])."""
    rows = []
    last = len(U) - p - 2  # the last basis function's index n
    for h in H:
        j = bisect.bisect_right(U, h) - 1  # u_j <= h < u_{j+1}
        j = min(max(j, p), last)
        while U[j] == U[j + 1] and j > p:  # at u = u_m: the last nonempty span
            j -= 1
        lo = j - p
        values = [reference.basis_function(i, p, U, h) * W[i] for i in range(lo, j + 1)]
        total = mp.fsum(values)
        rows.append((lo, [v / total for v in values]))
    return rows


def _solve(rows, columns, size):
    """The banded system, one right-hand side per column, without pivoting."""
    width = len(rows[0][1])
    band = [dict(zip(range(lo, lo + width), values)) for lo, values in rows]
    rhs = [list(c) for c in zip(*columns)]  # rhs[r] = right-hand sides of row r
    for k in range(size):
        pivot = band[k][k]
        for r in range(k + 1, min(k + width, size)):
            factor = band[r].get(k)
            if not factor:
                continue
            factor = factor / pivot
            for c, v in band[k].items():
                if c > k:
                    band[r][c] = band[r].get(c, mp.zero) - factor * v
            band[r].pop(k)
            rhs[r] = [x - factor * y for x, y in zip(rhs[r], rhs[k])]
    out = [None] * size
    for k in range(size - 1, -1, -1):
        acc = list(rhs[k])
        for c, v in band[k].items():
            if c > k:
                acc = [x - v * y for x, y in zip(acc, out[c])]
        out[k] = [x / band[k][k] for x in acc]
    return out


def _coefficients(U, W, P, p, j):
    """Numerator and denominator coefficients on span j (ascending powers of u)."""
    a, b = U[j], U[j + 1]
    xs = [(a + b) / 2 + (b - a) / 2 * mp.cos(mp.pi * (2 * k + 1) / (2 * (p + 1))) for k in range(p + 1)]
    V = mp.matrix([[x**e for e in range(p + 1)] for x in xs])
    dim = len(P[0])
    samples = []
    for x in xs:
        n = [reference.basis_function(i, p, U, x) * W[i] for i in range(j - p, j + 1)]
        samples.append(([mp.fsum(v * P[i][d] for v, i in zip(n, range(j - p, j + 1))) for d in range(dim)],
                        mp.fsum(n)))
    den = mp.lu_solve(V, mp.matrix([s[1] for s in samples]))
    nums = [mp.lu_solve(V, mp.matrix([s[0][d] for s in samples])) for d in range(dim)]
    return {"span": (a, b), "numerators": [[nums[d][e] for e in range(p + 1)] for d in range(dim)],
            "denominator": [den[e] for e in range(p + 1)]}


def _once(points, p, parametrization, knots, weighting, work, spans):
    with mp.workdps(work):
        H = reference.parameters(points, parametrization, dps=work)
        U = reference.knot_vector(points, p, knots, parametrization, dps=work)
        W = reference.weights(points, weighting, dps=work)
        Q = [[reference.to_mpf(c) for c in q] for q in points]
        n = len(points) - 1
        P = _solve(_rows(H, U, W, p), [[q[d] for q in Q] for d in range(len(Q[0]))], n + 1)
        nonempty = [j for j in range(len(U) - 1) if U[j] < U[j + 1]]
        pieces = {s: _coefficients(U, W, P, p, nonempty[s]) for s in spans}
    return {"parameters": H, "knots": U, "weights": W, "control_points": P, "coordinates": pieces}


def _agree(a, b, dps) -> bool:
    if isinstance(a, dict):
        return all(_agree(a[k], b[k], dps) for k in a)
    if isinstance(a, (list, tuple)):
        return all(_agree(x, y, dps) for x, y in zip(a, b))
    return abs(a - b) <= mpmath.mpf(10) ** -(dps + 5) * (abs(a) + abs(b) + 1)  # absolute near zero


def banded_curve(points, degree, parametrization, knots, weights="centroid", dps=30, spans=()):
    """As tests/reference.py's ``reference_curve``, with ``dps`` significant digits
    proven by agreement, but ``"coordinates"`` only of the nonempty spans listed
    in ``spans`` (a dict: span number -> piece)."""
    work = dps + 30
    previous = _once(points, degree, parametrization, knots, weights, work, spans)
    for _ in range(6):
        work *= 2
        current = _once(points, degree, parametrization, knots, weights, work, spans)
        with mp.workdps(work):
            if _agree(previous, current, dps):
                return current
        previous = current
    raise ValueError("the banded reference did not settle: the system is too ill-conditioned")
