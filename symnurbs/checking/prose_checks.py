"""The computations behind :mod:`symnurbs.checking.prose_claims`: one function per
claim of the thesis, each returning (verdict, what holds, notes) computed from the
construction of the thesis example (chapter 3) and the methods of chapter 2."""

from __future__ import annotations

import re
from fractions import Fraction
from functools import lru_cache

import sympy

from ..construction import thesis
from ..construction.basis import u as U, basis_functions
from ..construction.build import interpolate
from ..construction.knots import knot_vector
from ..construction.parameters import parameter_vector
from ..construction.points import squared_distance
from ..construction.rational_basis import rational_basis_functions
from ..construction.weights import centroid, weight_radicands
from ..errors import DegenerateDataError
from ..kernel.order import compare
from ..kernel.real import Real, certified_places, to_sympy
from .formula import parse
from .verdicts import difference, exact_sign, round_decimals

__all__ = ["HOLDS", "QUALIFIED", "ERRATUM", "CLAIM_VERDICTS", "T_SUM", "RIGHT_HAND_SIDE", "EQ19_TERMS",
           "parse_listed_points",
           "check_basis_lists", "check_clamped_ends", "check_clamped_points", "check_curve_ends",
           "check_dependencies", "check_eq19", "check_eq5_index", "check_equal_spans", "check_equal_weights",
           "check_knot_vectors", "check_legs", "check_parameter_steps", "check_parameter_vectors",
           "check_partition", "check_positive_weights", "check_right_hand_side", "check_segment_count",
           "check_segments", "check_span_count", "check_rational_degree", "check_span_notation", "check_t_sum",
           "check_tridiagonal", "check_weight_increase"]

HOLDS, QUALIFIED, ERRATUM = "holds", "holds with a qualification", "erratum"
CLAIM_VERDICTS = (HOLDS, QUALIFIED, ERRATUM)
PARAMETRIZATIONS = thesis.PARAMETRIZATIONS

# -- the thesis example, as symnurbs builds it ---------------------------------------

POINTS = thesis.POINTS
P = thesis.DEGREE
N = len(POINTS) - 1
M = N + P + 1


@lru_cache(maxsize=None)
def _curve(parametrization: str):
    return thesis.curve(parametrization)


def _zero(x: Real) -> bool:
    return exact_sign(x) == 0


def _show(q) -> str:
    return "[" + "; ".join(_num(c) for c in q) + "]"


def _num(c: Fraction) -> str:
    c = Fraction(c)
    if c.denominator == 1:
        return str(c.numerator)
    text = f"{float(c):.10g}"
    return text.replace(".", ",") if Fraction(text) == c else str(c)


def _knot_vectors() -> dict[str, tuple]:
    """Every knot vector of chapter 2 for the thesis points (averaging with each H)."""
    out = {"uniform": knot_vector(POINTS, P, "uniform"), "centroid": knot_vector(POINTS, P, "centroid")}
    for name in PARAMETRIZATIONS:
        out[f"average ({name} H)"] = knot_vector(POINTS, P, "average", parameters=parameter_vector(POINTS, name))
    return out


# -- printed lists of points -----------------------------------------------------------

_BRACKETS = re.compile(r"\[([^\]]*)\]")
_NUMBER = re.compile(r"^-?\d+(?:, ?\d+)?$")


def parse_listed_points(text: str) -> list[tuple[Fraction, ...] | None]:
    """The points of a printed list such as ``[1; 2] + [5; 3, 5]``, read by the
    thesis's convention (``;`` between coordinates, a decimal comma); a term that
    does not read so is ``None``.

    >>> parse_listed_points("[5; 3, 5] + [9; 5, 3, 5]")
    [(Fraction(5, 1), Fraction(7, 2)), None]
    """
    out = []
    for term in _BRACKETS.findall(text):
        parts = [s.strip() for s in term.split(";")]
        if len(parts) != 2 or not all(_NUMBER.match(s) for s in parts):
            out.append(None)
            continue
        out.append(tuple(Fraction(s.replace(" ", "").replace(",", ".")) for s in parts))
    return out


def _compare_listed(text: str, what: str) -> list[str]:
    problems = []
    listed = parse_listed_points(text)
    if len(listed) != len(POINTS):
        problems.append(f"{what} lists {len(listed)} terms for the {len(POINTS)} points Q_0..Q_{N}")
    terms = _BRACKETS.findall(text)
    for i, (q, raw) in enumerate(zip(listed, terms)):
        if q is None:
            problems.append(f"term {i + 1} of {what}, printed [{raw}], is not a point in the thesis's notation "
                            f"[x; y]; Q_{i} = {_show(POINTS[i])}")
        elif q != POINTS[i]:
            problems.append(f"term {i + 1} of {what}, printed [{raw}], is {_show(q)}, not Q_{i} = {_show(POINTS[i])}")
    return problems


#: Printed lists, transcribed as the thesis prints them (decimal commas, ';').
T_SUM = "[1; 2] + [3; 2] + [5; 3, 5] + [4; 5] + [7; 5] + [9; 5, 3, 5] + [11; 4] + [13; 3] + [12; 2]"
T_PRINTED = ("7, 28", "3, 33")
RIGHT_HAND_SIDE = "[1; 2] [3; 2] [5; 3, 5] [4; 5] [7; 5] [9, 5; 3, 5] [11; 4] [13; 3] [12; 2]"
EQ19_TERMS = ("R_{0,3}(u)P_0 + R_{1,3}(u)P_1 + R_{2,3}(u)P_2 + R_{3,3}(u)P_3 + R_{4,3}(u)P_4 + R_{5,3}(u)P_5 + "
              "R_{6,3}(u)P_6 + R_{7,3}(u)P_7 + R_{8,3}(u)P_8")


# -- the checks: each returns (verdict, what holds, notes) --------------------------------


def _bands(matrix) -> tuple[int, int, int, list[tuple[int, int]]]:
    nonzero = [(i, j) for i, row in enumerate(matrix) for j, x in enumerate(row) if not _zero(x)]
    lower = max(i - j for i, j in nonzero)
    upper = max(j - i for i, j in nonzero)
    per_row = max(sum(1 for i, _ in nonzero if i == r) for r in range(len(matrix)))
    return lower, upper, per_row, [(i, j) for i, j in nonzero if abs(i - j) > 1]


def check_tridiagonal():
    from .verify import load_transcription  # the printed matrices of 3.5

    lines, off = [], 0
    for name in PARAMETRIZATIONS:
        lower, upper, per_row, far = _bands(_curve(name).rational_matrix)
        off += len(far)
        i, j = far[0] if far else (None, None)
        first = f", first R_{{{j},{P}}}(h_{i}) in row {i}" if far else ""
        lines.append(f"{name} H: nonzeros at -{lower} <= j - i <= {upper}, up to {per_row} in a row, "
                     f"{len(far)} off the three diagonals{first}")
    printed = []
    for item in load_transcription()["items"]:
        m = re.fullmatch(r"matrix\[(\w+)\]\[(\d+)\]\[(\d+)\]", item["id"])
        if m and abs(int(m[2]) - int(m[3])) > 1 and Fraction(item["printed"]) != 0:
            printed.append(f"{m[1]} [{m[2]}][{m[3]}] = {item['printed'].replace('.', ',')}")
    small = _bands(interpolate(POINTS, 2, weights="centroid").basis_matrix)
    holds = ("R(H) = [R_{j,3}(h_i)] is banded, not tridiagonal: " + "; ".join(lines)
             + f" (each row has at most p+1 = {P + 1} nonzeros, in the columns of the p+1 basis functions "
             "nonzero at h_i)")
    notes = [f"the three matrices printed in 3.5 have {len(printed)} nonzero entries off the three diagonals "
             f"themselves: " + ", ".join(printed[:4]) + (", ..." if len(printed) > 4 else "")]
    notes.append(f"for degree 2 the same points give nonzeros at -{small[0]} <= j - i <= {small[1]}"
                 + (" (tridiagonal)" if not small[3] else ""))
    return (ERRATUM if off else HOLDS), holds, notes


def check_eq5_index():
    c = _curve("uniform")
    R, Ps = c.rational_matrix, c.control_points
    literal = [sum((R[i][i] * Ps[i][d] for i in range(1, N + 1)), R[0][0] * Ps[0][d]) for d in range(2)]
    equal = [k for k, q in enumerate(POINTS) if all(_zero(difference(literal[d], q[d])) for d in range(2))]
    rows = all(all(_zero(difference(v, q[d])) for d, v in enumerate(c(h))) for h, q in zip(c.parameters, POINTS))
    shown = "[" + "; ".join(x.decimal(6) for x in literal) + "]"
    holds = (f"row i of (5) is C(h_i) = Σ_{{j=0}}^n R_{{j,p}}(h_i)·P_j = Q_i, the sum over a second index j, "
             f"as the matrix form printed below (5) has it; the control points of symnurbs satisfy it "
             f"{'exactly ' if rows else ''}for i = 0..{N} (uniform H). As printed, Σ_{{i=0}}^n R_{{i,p}}(h_i)·P_i "
             f"sums the diagonal only and is one point, {shown} for the uniform H of chapter 3, the same for every "
             f"row, and it is " + (f"equal to {len(equal)} of the {N + 1} points Q_i" if equal
                                   else f"none of the {N + 1} points Q_i"))
    verdict = ERRATUM if len(equal) < len(POINTS) else HOLDS
    return verdict, holds, ["the summation index i is also the free index of 'i = 0, ..., n'"]


def check_t_sum():
    problems = _compare_listed(T_SUM, "the sum")
    t = centroid(POINTS)
    rounded = tuple(round_decimals(x, 2) for x in t)
    matches = rounded == tuple(s.replace(" ", "").replace(",", ".") for s in T_PRINTED)
    holds = (f"the nine terms are Q_0..Q_{N}; the sixth, Q_5, is [9,5; 3,5] = [19/2; 7/2]. T = "
             f"[{to_sympy(t[0])}; {to_sympy(t[1])}] = [{rounded[0]}; {rounded[1]}] to 2 decimals"
             + (", the printed result, so only the listed term is misprinted (separator ';' and decimal comma "
                "swapped: [9; 5, 3, 5] for [9, 5; 3, 5])" if matches else ""))
    return (ERRATUM if problems else HOLDS), holds, problems


def check_right_hand_side():
    problems = _compare_listed(RIGHT_HAND_SIDE, "the right-hand side")
    count = len(_curve("uniform").control_points)
    holds = (f"the right-hand side of each of the three systems lists Q_0..Q_{N} in order, "
             f"and the unknowns are the {count} control points P_0..P_{count - 1}")
    return (ERRATUM if problems else HOLDS), holds, problems


def check_segments():
    c = _curve("uniform")
    segments = len(c.spans)
    functions = basis_functions(c.knots, P)
    on = [sum(1 for _, piece in f.pieces if any(x != 0 for x in piece)) for f in functions]
    per_segment = {sum(1 for f in functions if any(x != 0 for x in f.pieces[s][1])) for s in range(segments)}
    holds = (f"row i is (R_{{0,3}}(h_i), ..., R_{{{N},3}}(h_i)), as stated; but the curve has {segments} segments "
             f"(one per nonempty knot span) and {len(functions)} functions R_{{0,3}}..R_{{{N},3}}, one per control "
             f"point P_j: R_{{j,3}} is nonzero on " + ", ".join(str(k) for k in on)
             + f" segments (j = 0..{N}), and on each segment {' or '.join(map(str, sorted(per_segment)))} of "
             "them are nonzero")
    return (ERRATUM if segments != len(functions) else HOLDS), holds, []


def check_clamped_points():
    problems, checked = [], []
    for name in PARAMETRIZATIONS:
        c = _curve(name)
        for k in (0, N):
            if not all(_zero(difference(x, q)) for x, q in zip(c.control_points[k], POINTS[k])):
                problems.append(f"{name} H: P_{k} is not Q_{k}")
        R = c.rational_matrix
        unit = all(_zero(difference(R[r][j], int(j == r))) for r in (0, N) for j in range(N + 1))
        checked.append(f"{name} H: P_0 = Q_0 = {_show(POINTS[0])}, P_{N} = Q_{N} = {_show(POINTS[N])} exactly"
                       + ("; rows 0 and n of R(H) are unit rows" if unit else ""))
    holds = "; ".join(checked) + " (the p+1 equal end knots make N_{0,p}(0) = N_{n,p}(1) = 1)"
    return (ERRATUM if problems else HOLDS), holds, problems


def check_curve_ends():
    functions = basis_functions(_curve("uniform").knots, P)
    start = [f(0) for f in functions]
    end = [f(1) for f in functions]
    ok = start == [1] + [0] * N and end == [0] * N + [1]
    holds = (f"N_{{j,{P}}}(u_0) = δ_{{j0}} and N_{{j,{P}}}(u_m) = δ_{{jn}} on the clamped knots, so C(u_0) = P_0 "
             f"and C(u_m) = P_n for any weights" if ok else f"N(u_0) = {start}, N(u_m) = {end}")
    return (HOLDS if ok else ERRATUM), holds, []


def _partition(knots) -> bool:
    pieces = zip(*(f.pieces for f in basis_functions(knots, P)))
    for column in pieces:
        total = [sympy.Add(*[piece[1][k] for piece in column]) for k in range(P + 1)]
        if compare(total[0], 1) != 0 or any(compare(c, 0) != 0 for c in total[1:]):
            return False
    return True


def check_partition():
    # exact piecewise polynomials on irrational knots (centroid, averaged chord) are slow in SymPy:
    # the rational knot vectors of the thesis points are summed
    rational = {name: us for name, us in _knot_vectors().items() if all(u.is_Rational for u in us)}
    results = {name: _partition(knots) for name, knots in rational.items()}
    failed = [name for name, ok in results.items() if not ok]
    holds = (f"Σ_{{i=0}}^{N} N_{{i,{P}}}(u) = 1 exactly on every nonempty span of ⟨0, 1⟩ (the last one closed) "
             f"for the knot vectors {', '.join(results)} of the thesis points")
    return (ERRATUM if failed else HOLDS), holds, [f"fails for {', '.join(failed)}"] if failed else []


def check_equal_weights():
    knots = _curve("uniform").knots
    ns = basis_functions(knots, P)
    same = True
    for c in (sympy.Integer(1), sympy.Rational(5, 2)):
        for f, r in zip(ns, rational_basis_functions(knots, P, [c] * (N + 1))):
            for (_, n_piece), (_, num, den) in zip(f.pieces, r.pieces):
                same &= tuple(sympy.expand(x / den[0]) for x in num) == n_piece and all(x == 0 for x in den[1:])
    holds = ("with all weights 1, or all equal (checked for 5/2), (3) gives R_{i,3} = N_{i,3} exactly on every "
             "span: the denominator is the constant w, the B-spline basis of (1)-(2)")
    return (HOLDS if same else ERRATUM), holds, []


def check_parameter_vectors():
    problems, shown = [], []
    for name in PARAMETRIZATIONS:
        hs = _curve(name).parameters
        if len(hs) != N + 1:
            problems.append(f"{name} H has {len(hs)} values")
        if compare(hs[0], 0) != 0 or compare(hs[-1], 1) != 0:
            problems.append(f"{name} H does not run from 0 to 1")
        steps = [compare(b, a) for a, b in zip(hs, hs[1:])]
        if any(s < 0 for s in steps):
            problems.append(f"{name} H decreases")
        shown.append(f"{name}: {len(hs)} values, h_0 = 0 < ... < h_{N} = 1"
                     + (" strictly increasing" if all(s > 0 for s in steps) else ""))
    return (ERRATUM if problems else HOLDS), "; ".join(shown), problems


def check_knot_vectors():
    problems, shown = [], []
    for name, us in _knot_vectors().items():
        if len(us) != M + 1:
            problems.append(f"{name} U has {len(us)} knots, not m+1 = {M + 1}")
        if any(compare(b, a) < 0 for a, b in zip(us, us[1:])):
            problems.append(f"{name} U decreases")
        shown.append(name)
    holds = f"each has m+1 = {M + 1} knots u_0 <= u_1 <= ... <= u_{M}: " + ", ".join(shown)
    return (ERRATUM if problems else HOLDS), holds, problems


def check_span_count():
    us = _curve("uniform").knots
    spans = len(us) - 1
    nonempty = len(_curve("uniform").spans)
    holds = (f"m = n+p+1 = {N}+{P}+1 = {M}; the {len(us)} knots u_0..u_{M} bound the {spans} knot spans "
             f"⟨u_i, u_{{i+1}}), i = 0..m-1, of Def. 2, {nonempty} of them nonempty (n-p+1 = {N - P + 1})")
    return (HOLDS if spans == M else ERRATUM), holds, []


def check_clamped_ends():
    problems = []
    for name, us in _knot_vectors().items():
        if any(compare(u, 0) != 0 for u in us[:P + 1]) or any(compare(u, 1) != 0 for u in us[-P - 1:]):
            problems.append(f"{name} U: the first or last p+1 knots are not 0 and 1")
        if compare(us[P + 1], 0) <= 0 or compare(us[-P - 2], 1) >= 0:
            problems.append(f"{name} U: an interior knot repeats an end")
    holds = (f"every knot vector of chapter 2 starts with exactly p+1 = {P + 1} knots 0 and ends with exactly "
             f"{P + 1} knots 1, whatever H or the points are; only the {N - P} interior knots change")
    return (ERRATUM if problems else HOLDS), holds, problems


def check_equal_spans():
    us = _curve("uniform").knots
    lengths = [b - a for a, b in zip(us, us[1:])]
    nonempty = sorted({x for x in lengths if x != 0})
    zero = sum(1 for x in lengths if x == 0)
    holds = (f"the {len(lengths) - zero} nonempty spans all have length {', '.join(map(str, nonempty))} = 1/(m-2p); "
             f"the other {zero} spans ⟨u_i, u_{{i+1}}) of Def. 2, at the clamped ends, have length 0")
    verdict = HOLDS if zero == 0 and len(nonempty) == 1 else QUALIFIED if len(nonempty) == 1 else ERRATUM
    return verdict, holds, []


def _moved_points():
    return tuple(q if i != 4 else (q[0], q[1] + 1) for i, q in enumerate(POINTS))


def check_dependencies():
    other = _moved_points()
    hs = {name: parameter_vector(POINTS, name) for name in PARAMETRIZATIONS}
    moved = {name: parameter_vector(other, name) for name in PARAMETRIZATIONS}
    facts = {
        "uniform H is the same for other points": hs["uniform"] == moved["uniform"],
        "chord H changes with the points": hs["chord"] != moved["chord"],
        "centripetal H changes with the points": hs["centripetal"] != moved["centripetal"],
        "uniform U is the same for other points": knot_vector(POINTS, P) == knot_vector(other, P),
        "averaging U changes with H": (knot_vector(POINTS, P, "average", parameters=hs["uniform"])
                                       != knot_vector(POINTS, P, "average", parameters=hs["chord"])),
        "centroid U changes with the points": knot_vector(POINTS, P, "centroid") != knot_vector(other, P, "centroid"),
    }
    holds = ("computed with the thesis points and the same points with Q_4 moved to [7; 6]: "
             + "; ".join(f"{k}: {'yes' if v else 'no'}" for k, v in facts.items())
             + "; the uniform and the centroid knot vectors take no parameters at all")
    return (HOLDS if all(facts.values()) else ERRATUM), holds, []


def check_parameter_steps():
    chords = [sympy.sqrt(to_sympy(squared_distance(a, b))) for a, b in zip(POINTS, POINTS[1:])]
    ok = True
    roots = [sympy.sqrt(c) for c in chords]
    for name, legs in (("uniform", [sympy.S.One] * N), ("chord", chords), ("centripetal", roots)):
        hs = _curve(name).parameters
        total = sum(legs, sympy.S.Zero)
        ok &= all(compare(b - a, leg / total) == 0 for a, b, leg in zip(hs, hs[1:], legs))
    holds = ("h_i - h_{i-1} = 1/n for the uniform H, |Q_{i-1}Q_i| / Σ|Q_{j-1}Q_j| for the chord H (the leg "
             "lengths) and sqrt|Q_{i-1}Q_i| / Σ sqrt|Q_{j-1}Q_j| for the centripetal H, exactly, i = 1..n")
    return (HOLDS if ok else ERRATUM), holds, []


def check_segment_count():
    from .verify import load_transcription

    c = _curve("uniform")
    spans = [tuple(map(to_sympy, map(Fraction, re.search(r"@\[([^\]]*)\]", i["id"])[1].split(","))))
             for i in load_transcription()["items"] if i["id"].startswith("x(u)@")]
    same = tuple(spans) == tuple(c.spans) and len(c.coordinates()) == len(c.spans)
    holds = (f"the uniform U of (18) has {len(c.spans)} nonempty spans = n-p+1 segments, and (20)-(21) print x(u), "
             f"y(u) with {len(spans)} pieces on exactly these spans")
    return (HOLDS if same else ERRATUM), holds, []


def check_positive_weights():
    radicands = weight_radicands(POINTS)
    line = [(0, 0), (1, 1), (4, 0), (-1, 3)]  # T = [1; 1] = Q_1
    try:
        weight_radicands(line)
        general = f"for the points {line} the weights are positive too"
    except DegenerateDataError as error:
        general = (f"but Def. 13 does not give positive weights for every polygon: for the points "
                   f"{', '.join(_show(q) for q in line)}: {error} (symnurbs refuses such data)")
    ok = all(r > 0 for r in radicands)
    holds = (f"for the thesis points all {len(radicands)} centroid weights are positive (|Q_i T|^2 > 0 for "
             f"i = 0..{N}, smallest {min(radicands)}); {general}")
    return (QUALIFIED if ok else ERRATUM), holds, []


def check_legs():
    c = _curve("uniform")
    legs = len(c.control_points) - 1, len(c.points) - 1
    holds = (f"{legs[0] + 1} control points and {legs[1] + 1} data points: {legs[0]} and {legs[1]} legs, "
             f"n = {N} of each")
    return (HOLDS if legs[0] == legs[1] == N else ERRATUM), holds, []


def _degree(coefficients) -> int:
    return max((k for k, x in enumerate(coefficients) if not _zero(x)), default=-1)


def check_rational_degree():
    pieces = _curve("uniform").coordinates()
    degrees = {(max(_degree(n) for n in f.numerators), _degree(f.denominator)) for f in pieces}
    holds = (f"on each of the {len(pieces)} segments x(u) and y(u) are quotients of polynomials of degree "
             + ", ".join(f"{a} over {b}" for a, b in sorted(degrees)) + f" (p = {P}) with the common denominator "
             "Σ N_{i,3}(u)·w_i, as (20)-(21) print them")
    return (HOLDS if degrees == {(P, P)} else QUALIFIED if all(max(d) <= P for d in degrees) else ERRATUM), holds, []


def _sum_at(functions, x) -> int:
    return sum(1 for f in functions if f(x) == 1)


def _printed_double_values() -> list[str]:
    """Adjacent printed pieces of one N_{i,k} in 3.3 that differ at their shared end."""
    from .verify import load_transcription

    pieces: dict[tuple[int, int], list] = {}
    for item in load_transcription()["items"]:
        m = re.fullmatch(r"N\[(\d+),(\d)\]@\[([\d/]+),([\d/]+)\]", item["id"])
        if m:
            pieces.setdefault((int(m[1]), int(m[2])), []).append((Fraction(m[3]), Fraction(m[4]), item["printed"]))
    out = []
    for (i, k), parts in sorted(pieces.items()):
        parts.sort()
        for (a, b, left), (c, _, right) in zip(parts, parts[1:]):
            values = [parse(text).expr.subs(U, to_sympy(b)) for text in (left, right)]
            if b == c and values[0] != values[1]:
                out.append(f"N_{{{i},{k}}}({to_sympy(b)}) = {values[0]} and {values[1]}")
                break
    return out


def check_span_notation():
    """Def. 2 calls ⟨u_i, u_{i+1}⟩ half-open; the list of symbols makes ⟨a, b⟩ closed
    and names ⟨u_i, u_{i+1}⟩ the knot span. Read closed, (1) is 1 on both ends."""
    us = _curve("uniform").knots
    interior = sorted(set(us[P + 1:-P - 1]))
    half_open = basis_functions(us, 0)
    closed = [[i for i in range(len(us) - 1) if us[i] < us[i + 1] and us[i] <= x <= us[i + 1]] for x in interior]
    sums = [_sum_at(half_open, x) for x in interior]
    conflicts = _printed_double_values()
    holds = (f"(1) with half-open spans ⟨u_i, u_{{i+1}}) (Def. 2, the last span closed), as symnurbs reads it: "
             f"Σ_i N_{{i,0}}(u) = {', '.join(map(str, sorted(set(sums))))} at the interior knots "
             f"{', '.join(map(str, interior))}; read as closed intervals (the list of symbols), N_{{i,0}}(u_k) = 1 "
             f"for the {len(closed[0])} spans meeting at each interior knot u_k, Σ_i N_{{i,0}}(u_k) = "
             f"{', '.join(map(str, sorted({len(c) for c in closed})))}, against Σ N = 1 of Note 1; read closed, the "
             f"pieces printed in 3.3 give {len(conflicts)} basis functions two values at a shared end"
             + (f" ({conflicts[0]})" if conflicts else ""))
    verdict = ERRATUM if any(len(c) != 1 for c in closed) else HOLDS
    return verdict, holds, ["as the text prints it: the same bracket ⟩ closes the half-open span of Def. 2 and (1) "
                            "and the closed interval ⟨a, b⟩ of the list of symbols"]


def check_basis_lists():
    from .verify import load_transcription

    listed: dict[int, set[int]] = {}
    for item in load_transcription()["items"]:
        m = re.fullmatch(r"N\[(\d+),(\d)\]@.*", item["id"])
        if m:
            listed.setdefault(int(m[2]), set()).add(int(m[1]))
    functions = basis_functions(_curve("uniform").knots, P, lower=True)
    problems, shown = [], []
    for k, fs in functions.items():
        if listed.get(k) != set(range(len(fs))):
            problems.append(f"degree {k}: printed {sorted(listed.get(k, ()))}, computed 0..{len(fs) - 1}")
        degrees = {max(j for j, x in enumerate(piece) if x != 0)
                   for f in fs for _, piece in f.pieces if any(x != 0 for x in piece)}
        if degrees != {k}:
            problems.append(f"degree {k}: nonzero pieces of degree {sorted(degrees)}")
        shown.append(f"N_{{0,{k}}}..N_{{{len(fs) - 1},{k}}} (m-k = {len(fs)}), every nonzero piece of degree {k}")
    values0 = {x for f in functions[0] for _, piece in f.pieces for x in piece}
    if values0 != {0, 1}:
        problems.append(f"degree 0 values {values0}")
    return (ERRATUM if problems else HOLDS), "; ".join(shown) + "; the degree-0 pieces are 0 or 1", problems


def check_eq19():
    pairs = [(int(a), int(b)) for a, b in re.findall(r"R_\{(\d+),3\}\(u\)P_(\d+)", EQ19_TERMS)]
    ok = pairs == [(i, i) for i in range(N + 1)]
    holds = f"the {len(pairs)} listed terms are R_{{i,3}}(u)P_i for i = 0..{N} = 0..n, the range of the sum"
    return (HOLDS if ok else ERRATUM), holds, []


def check_weight_increase():
    c = _curve("uniform")
    basis = sympy.Matrix([[x.exact for x in row] for row in c.basis_matrix])
    lines, ok = [], True
    for i in range(1, N):
        # w_i -> oo with the other weights fixed: w_i P_i / w_i -> b_i, N b = (N_{ki} Q_k)_k
        rhs = sympy.Matrix([[basis[k, i] * to_sympy(q[d]) for d in range(2)] for k, q in enumerate(POINTS)])
        b = basis.LUsolve(rhs)[i, :]
        limit = sum(((b[d] - to_sympy(POINTS[i][d])) ** 2 for d in range(2)), sympy.S.Zero)
        now = sum(((x - POINTS[i][d]) * (x - POINTS[i][d]) for d, x in enumerate(c.control_points[i])),
                  Real.rational(0))
        closer = exact_sign(difference(now, Fraction(limit))) > 0
        ok &= closer and limit > 0
        lines.append(f"P_{i} -> [{b[0]}; {b[1]}] at distance {round_decimals(sympy.sqrt(limit), 3)} from Q_{i} "
                     f"(now {certified_places(now.enclosure(128).sqrt(), 3)})")
    holds = ("with the other weights fixed and w_i -> oo, P_i tends to an affine combination of the data points "
             "near Q_i (the limit solves N·b = (N_{k,i}(h_k)·Q_k)_k, exact): " + "; ".join(lines)
             + "; at the centroid weights every P_i is farther from Q_i than its limit, so a growing w_i can "
             "bring it closer, but only towards the limit, never onto Q_i")
    return (QUALIFIED if ok else ERRATUM), holds, []
