"""Exact text (issue 12, item 5): ``symnurbs interpolate --exact`` writes every
value as ``ID = VALUE`` in the plain-math notation that ``symnurbs check`` reads,
so that a line pasted into ``check`` is ``exact``; ``symnurbs thesis`` writes its
numbers in one notation and states the digits each section uses.

The values are also compared with the independent 50-digit reference
(tests/reference.py) and with exact facts (w_i^4 = |Q_i T|^2), never with what
the code prints elsewhere.
"""

from __future__ import annotations

import random
import re
from fractions import Fraction

import mpmath
import pytest
import sympy

from symnurbs import cli
from symnurbs.checking.formula import parse
from symnurbs.kernel.radicals import RootBasis
from symnurbs.checking.verify import Construction, check

import reference

SMALL = [(0, 0), (1, 2), (3, 2), (4, 0)]
FIVE = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]
SPACE = [(0, 0, 0), (1, 2, 1), (3, 2, 0), (4, 0, 2)]


def _run(capsys, tmp_path, points, options):
    path = tmp_path / "points.csv"
    path.write_text("\n".join(",".join(str(c) for c in p) for p in points) + "\n")
    assert cli.main(["interpolate", str(path), "--exact", *options]) == 0
    return capsys.readouterr().out


def _lines(out):
    exact, certified = {}, {}
    for line in out.splitlines():
        if line.startswith("#") or not line:
            continue
        match = re.fullmatch(r"(\S+) (=|≈) (.+)", line)
        assert match, line
        (exact if match[2] == "=" else certified)[match[1]] = match[3]
    return exact, certified


def _value(text):
    """The exact value of a printed VALUE, read by SymPy (independently of the
    claim grammar)."""
    return sympy.sympify(text.replace("^", "**"), rational=True)


def _close(value, ref, digits=45):
    with mpmath.workdps(60):
        v = mpmath.mpf(sympy.N(value, 60)) if not isinstance(value, mpmath.mpf) else value
        return abs(v - ref) <= mpmath.mpf(10) ** -digits * max(1, abs(ref))


def _against_reference(exact, ref, dimension):
    axes = "xyz"
    for i, p in enumerate(ref["control_points"]):
        for d in range(dimension):
            assert _close(_value(exact[f"P[{i}].{axes[d]}"]), p[d])
    for i, w in enumerate(ref["weights"]):
        assert _close(_value(exact[f"w[{i}]"]), w)
    for piece in ref["coordinates"]:
        a, b = (sympy.nsimplify(str(x)) for x in piece["span"])
        where = f"@[{a},{b}]"  # the same normalisation: denominator Σ N_i w_i
        for k, c in enumerate(piece["denominator"]):
            assert _close(_value(exact[f"x(u){where}.den.u^{k}"]), c)
        for d, numerator in enumerate(piece["numerators"]):
            for k, c in enumerate(numerator):
                assert _close(_value(exact[f"{axes[d]}(u){where}.u^{k}"]), c)


@pytest.mark.parametrize("points, options, weights", [
    (SMALL, ["--degree", "2", "--weights", "unit"], "unit"),  # rational
    (SMALL, ["--degree", "2"], "centroid"),  # deferred: fourth-root sums
    (FIVE, ["--degree", "3"], "centroid"),
    (SPACE, ["--degree", "2"], "centroid"),
])
def test_every_line_is_exact_in_check_and_agrees_with_the_reference(capsys, tmp_path, points, options, weights):
    out = _run(capsys, tmp_path, points, options)
    exact, certified = _lines(out)
    assert not certified and "**" not in out
    degree = int(options[1])
    construction = Construction.of(points, degree=degree, weights=weights)
    for name, value in exact.items():
        result = check(name, value, construction=construction)
        assert result.verdict == "exact", (name, value, result.differences)
    ref = reference.reference_curve(points, degree, "uniform", "uniform", weights, dps=50)
    _against_reference(exact, ref, len(points[0]))
    assert {f"P[{i}].x" for i in range(len(points))} <= exact.keys()


def test_the_check_command_itself_says_exact(capsys, tmp_path):
    out = _run(capsys, tmp_path, SMALL, ["--degree", "2"])
    exact, _ = _lines(out)
    path = tmp_path / "points.csv"
    for name in ("P[1].y", "x(u)@[1/2,1].u^2", "x(u)@[0,1/2].den.u^1", "w[0]"):
        status = cli.main(["check", "--data", str(path), "--degree", "2", name, exact[name]])
        assert status == 0 and "verdict:  exact" in capsys.readouterr().out


def test_certified_only_paths_say_so_and_keep_exact_values_where_they_exist(capsys, tmp_path):
    out = _run(capsys, tmp_path, FIVE, ["--degree", "3", "--param", "chord", "--digits", "20"])
    assert "exist only as certified decimals" in out and "exact_control_points()" in out
    exact, certified = _lines(out)
    assert {f"H[{i}]" for i in range(5)} <= exact.keys() and {f"w[{i}]" for i in range(5)} <= exact.keys()
    assert {f"P[{i}].y" for i in range(1, 4)} <= certified.keys()  # P_0 = Q_0 and P_n = Q_n are exact
    construction = Construction.of(FIVE, degree=3, parametrization="chord")
    for name in ("H[1]", "H[2]", "U[5]", "w[2]", "T.x"):
        assert check(name, exact[name], construction=construction).verdict == "exact"
    ref = reference.reference_curve(FIVE, 3, "chord", "uniform", dps=50)
    for i in range(1, 4):
        for d, axis in enumerate("xy"):
            text = certified[f"P[{i}].{axis}"]
            assert check(f"P[{i}].{axis}", text, construction=construction).verdict == "correctly rounded"
            with mpmath.workdps(60):
                assert abs(mpmath.mpf(text) - ref["control_points"][i][d]) <= mpmath.mpf(10) ** (
                    mpmath.floor(mpmath.log10(abs(ref["control_points"][i][d]))) - 19) / 2
    for i, h in enumerate(ref["parameters"]):
        assert _close(_value(exact[f"H[{i}]"]), h)


def test_root_sum_text_is_read_back_by_sympy_and_by_the_claim_grammar():
    rng = random.Random(5)
    basis = RootBasis()
    roots = [basis.root(Fraction(rng.randint(1, 500), rng.randint(1, 40))) for _ in range(20)]
    roots.append(basis.root(Fraction(1)))
    for _ in range(200):
        value = basis.zero()
        for _ in range(rng.randint(1, 6)):
            value = value + rng.choice(roots) * Fraction(rng.randint(-999, 999), rng.randint(1, 99))
        text = value.to_text()
        assert sympy.sympify(text) == value.to_sympy()
        assert parse(text.replace("**", "^")).expr == value.to_sympy()


def _every_value(curve):
    for point in curve.control_points:
        yield from point
    for point in curve.homogeneous_control_points:
        yield from point
    for piece in curve.coordinates():
        for numerator in piece.numerators:
            yield from numerator
        yield from piece.denominator


def test_curve_text_equals_sympys_exact_value_and_is_deterministic():
    """exact_text() of a centroid-weight curve (written from the canonical
    integers over one denominator per value) is the value SymPy builds, read
    back by sympify, on a sample of every kind of value; and the same text
    comes from a second, independent construction."""
    from symnurbs import interpolate

    data = [(i, Fraction((7 * i * i) % 13, 3)) for i in range(14)]
    first = list(_every_value(interpolate(data, 3)))
    second = [v.exact_text() for v in _every_value(interpolate(data, 3))]
    texts = [v.exact_text() for v in first]
    assert texts == second and texts == [v.exact_text() for v in first]
    irrational = [i for i, v in enumerate(first) if not v.is_rational]
    assert len(irrational) > 100
    sample = irrational[::7] + [i for i, v in enumerate(first) if v.is_rational]
    for i in sample:
        assert sympy.sympify(texts[i]) == first[i].exact, i
    shared = [t for t in texts if t.startswith("(") and ")/" in t]
    assert shared  # multi-term values carry their common denominator once


def test_root_sum_text_beyond_the_int_string_limit():
    """Numerators longer than sys.get_int_max_str_digits() are written in pieces."""
    import sys

    basis = RootBasis()
    big = 10**2000 // 7 + 3
    value = basis.root(Fraction(2)) * big + basis.root(Fraction(3, 5)) * Fraction(-1, 3**900)
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(640)
    try:
        text = value.to_text()
    finally:
        sys.set_int_max_str_digits(0)
        try:
            assert sympy.sympify(text) == value.to_sympy()
        finally:
            sys.set_int_max_str_digits(old)


# -- symnurbs thesis -------------------------------------------------------------------


def _thesis(capsys, *options):
    assert cli.main(["thesis", *options]) == 0
    return capsys.readouterr().out


def test_thesis_writes_one_notation_and_exact_weights(capsys):
    out = _thesis(capsys)
    assert "**" not in out
    points = [(Fraction(x), Fraction(y)) for x, y in reference_points()]
    tx = sum(p[0] for p in points) / len(points)
    ty = sum(p[1] for p in points) / len(points)
    lines = [line for line in out.splitlines() if re.match(r"\s+w_\d+ = ", line)]
    assert len(lines) == len(points)
    for line, (x, y) in zip(lines, points):
        value = line.split(" = ", 1)[1].split(" ≈ ")[0]
        w = parse(value).expr  # the claim grammar reads it
        r = (x - tx) ** 2 + (y - ty) ** 2
        assert sympy.expand(w**4) == sympy.Rational(r.numerator, r.denominator)


def reference_points():
    from symnurbs import thesis

    return thesis.POINTS


def _significant(cell: str) -> int:
    digits = cell.lstrip("-").replace(".", "").lstrip("0")
    return len(digits.split("e")[0])


@pytest.mark.parametrize("digits", [6, 2, 10])
def test_thesis_header_states_the_digits_each_section_uses(capsys, digits):
    """The header says once how many digits the decimals have and at how many fixed
    decimal places the tables stand; every decimal cell of the matrices and of
    Table 1 has exactly that many places (as the thesis prints them)."""
    out = _thesis(capsys, "--digits", str(digits))
    header = " ".join(out.split("\n\n", 1)[0].split())
    matrix_places, table_places = min(digits, 3), min(digits, 4)
    assert f"({digits} significant digits" in header
    assert f"collocation matrices (3.5) at {matrix_places} decimal places, Table 1 at {table_places}" in header
    section = out.split("3.5 Collocation matrices", 1)[1].split("Table 1: control points", 1)[0]
    cells = [c for c in section.split() if re.fullmatch(r"-?\d+\.\d+(e-?\d+)?", c)]
    assert cells and {len(c.split(".")[1]) for c in cells} == {matrix_places}
    table = out.split("Table 1: control points", 1)[1].split("3.6 Coordinate", 1)[0]
    numbers = re.findall(r"-?\d+\.\d+", table)
    assert numbers and {len(c.split(".")[1]) for c in numbers} == {table_places}
