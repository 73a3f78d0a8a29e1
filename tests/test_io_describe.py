"""``symnurbs interpolate``'s text (io.describe): the command prints what
:func:`describe` / :func:`exact_values` return, byte for byte, and every
``ID = VALUE`` line of ``--exact`` is the independent reference's value
(tests/reference.py, mpmath) -- exact values parsed by check's own grammar."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest

from reference import centroid, reference_curve
from symnurbs.checking.formula import parse
from symnurbs.cli.program import main
from symnurbs.construction import thesis
from symnurbs.construction.build import interpolate
from symnurbs.io.describe import describe, exact_values

POINTS_3D = [(0, 0, 1), (1, 2, 0), (3, 2, 2), (4, 0, 1), (6, 1, 0)]

CASES = [
    (thesis.POINTS, 3, "uniform", "uniform", "centroid"),
    (thesis.POINTS, 3, "chord", "uniform", "centroid"),
    (thesis.POINTS, 3, "uniform", "average", "unit"),
    (POINTS_3D, 2, "centripetal", "average", "centroid"),
]


def _file(tmp_path, points) -> str:
    path = tmp_path / "points.csv"
    path.write_text("".join(",".join(str(c) for c in q) + "\n" for q in points))
    return str(path)


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c[1:])))
@pytest.mark.parametrize("exact", (False, True))
def test_the_command_prints_the_io_text_byte_for_byte(capsys, tmp_path, case, exact):
    points, degree, param, knots, weights = case
    argv = ["interpolate", _file(tmp_path, points), "--degree", str(degree), "--param", param, "--knots", knots,
            "--weights", weights, "--digits", "12", "--quiet"] + (["--exact"] if exact else [])
    assert main(argv) == 0
    out = capsys.readouterr().out
    curve = interpolate(points, degree, parametrization=param, knots=knots, weights=weights)
    assert out == (exact_values if exact else describe)(curve, 12)


def _reference_value(ref, qid: str, points):
    """The reference's value of an id of ``--exact``."""
    name, _, rest = qid.partition("[")
    if name in ("Q", "P"):
        i, axis = rest.split("].")
        if name == "P":
            return ref["control_points"][int(i)]["xyz".index(axis)]
        q = Fraction(points[int(i)]["xyz".index(axis)])
        return mpmath.mpf(q.numerator) / q.denominator
    if qid.startswith("T."):
        return centroid(points, dps=40)["xyz".index(qid[2])]
    if name == "H":
        return ref["parameters"][int(rest[:-1])]
    if name == "U":
        return ref["knots"][int(rest[:-1])]
    if name == "w":
        return ref["weights"][int(rest[:-1])]
    if qid[1:].startswith("(u)@"):  # x(u)@[a,b].u^k, x(u)@s.den.u^k
        where, _, tail = qid[5:].partition(".")
        spans = ref["coordinates"]
        piece = spans[int(where) if where.isdigit() else _span_index(spans, where)]
        if tail.startswith("den."):
            return piece["denominator"][int(tail[6:])]
        return piece["numerators"]["xyz".index(qid[0])][int(tail[2:])]
    raise AssertionError(qid)


def _span_index(spans, where: str) -> int:
    a, b = (Fraction(x) for x in where.strip("[]").split(","))
    for s, piece in enumerate(spans):
        if abs(piece["span"][0] - mpmath.mpf(a.numerator) / a.denominator) < mpmath.mpf(10) ** -30:
            return s
    raise AssertionError(where)


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c[1:])))
def test_every_exact_line_is_the_reference_value(case):
    points, degree, param, knots, weights = case
    curve = interpolate(points, degree, parametrization=param, knots=knots, weights=weights)
    ref = reference_curve(points, degree, param, knots, weights, dps=40)
    lines = [line for line in exact_values(curve, 20).splitlines() if not line.startswith("#")]
    compared = 0
    with mpmath.workdps(60):
        for line in lines:
            if " = " in line:
                qid, value = line.split(" = ", 1)
                mine = parse(value).expr.evalf(50)
            else:
                qid, value = line.split(" ≈ ", 1)
                mine = mpmath.mpf(value)
            expected = _reference_value(ref, qid, points)
            compared += 1
            scale = max(1, abs(expected))
            assert abs(mpmath.mpf(str(mine)) - expected) <= scale * mpmath.mpf(10) ** -18, (qid, value, expected)
    assert compared == len(lines)
