"""The stress grid of issue 11, item 2: every combination, every format, every size.

Axes: parametrization (uniform, chord, centripetal) × knot vector (uniform,
average, centroid) × weights (centroid, unit, explicit rational, explicit equal
3) × degree 1 … min(4, n) × output, on data made to stress it: symmetric
(zeros by symmetry), collinear, 3-D, 30-decimal coordinates, near-coincident
points (1e-30 apart), huge (1e300) and tiny (1e-300) coordinates, the fewest
points each degree allows, and long data (1,000 points, exact numbers of tens of
thousands of digits, also under ``sys.set_int_max_str_digits(640)``).

No exception may escape: a refusal is a documented :class:`SymnurbsError`
subclass (exit status 2 on the command line) and the reference refuses too
(a singular Schoenberg–Whitney system with centroid knots); every value
agrees with the independent 50-digit reference (tests/reference.py) to the
printed digits, and a value the reference finds zero is an exact zero.

The covering subset (two shared cores; the grid stays well under 2 minutes):

* the Python API: the full product of every axis on every small data set;
* ``interpolate --format json``: the full product with the weights the command
  line offers (centroid, unit; explicit weights exist only in the API);
* ``interpolate --format text``: every (parametrization, knots, weights) once
  per data set, at the degree the data set's index picks;
* ``latex``: one document per data set, the combinations cycling through the
  data sets, two of them compiled by pdflatex when it is installed;
* ``check ID``: six ids from ``check --list`` per data set (a parameter, a
  knot, a weight, a control point, a basis function, a coordinate function),
  values against the reference;
* ``compare``: degree min(3, n) with centroid weights, json and text;
* hypothesis properties on the same axes, and affine weights: tests/test_stress_properties.py;
* long data: uniform parameters only, exact unit-weight JSON with averaging
  knots (uniform knots on 1,000 points print ~70 MB), the API's decimals with
  uniform knots and centroid weights, and text.
"""

from __future__ import annotations

import contextlib
import functools
import io
import itertools
import json
import re
import subprocess
import sys
from fractions import Fraction

import mpmath
import pytest

import reference
from test_latex import pdflatex_or_skip
from symnurbs import cli, interpolate
from symnurbs.errors import DegenerateDataError, DegreeError, SingularSystemError, SymnurbsError
from symnurbs.kernel.real import decimal_of_fraction

DIGITS = 12
REF_DPS = 40  # the reference's digits; "near" data needs more (values 1e-60 of a group of size 1)
REF_DPS_OF = {"near": 100}
PARAMETRIZATIONS = ("uniform", "chord", "centripetal")
KNOTS = ("uniform", "average", "centroid")
WEIGHTS = ("centroid", "unit", "rational", "equal")

_BASE = [(0, 0), (1, 2), (3, 1), (4, 0), (5, 3)]
_E = Fraction(1, 10**30)
DATA = {
    "symmetric": [(0, 0), (1, 2), (3, 3), (5, 2), (6, 0)],
    "collinear": [(0, 0), (1, 2), (3, 6), (4, 8), (6, 12)],
    "3d": [(0, 0, 0), (1, 2, 1), (3, 1, 2), (4, 0, 0), (5, 3, 1)],
    "decimals30": [("0.123456789012345678901234567891", "1.987654321098765432109876543211"),
                   ("1.000000000000000000000000000001", "2.718281828459045235360287471352"),
                   ("3.141592653589793238462643383279", "1.414213562373095048801688724209"),
                   ("4.669201609102990671853203820466", "0.577215664901532860606512090082"),
                   ("6.022140760000000000000000000001", "2.302585092994045684017991454684")],
    "near": [(0, 0), (1, 1), (1 + _E, 1 + _E), (2, 0), (3, 1)],
    "huge": [(Fraction(a) * 10**300, Fraction(b) * 10**300) for a, b in _BASE],
    "tiny": [(Fraction(a, 10**300), Fraction(b, 10**300)) for a, b in _BASE],
}
#: the fewest points degree p allows: p + 1
FEWEST = {f"fewest{p}": [(0, 0), (1, 2), (3, 1), (4, 0), (5, 3)][: p + 1] for p in range(1, 5)}
ALL = {**DATA, **FEWEST}
CASES = [(name, p) for name, pts in DATA.items() for p in range(1, min(4, len(pts) - 1) + 1)]
CASES += [(name, len(pts) - 1) for name, pts in FEWEST.items()]


def _weights(kind: str, count: int):
    if kind == "rational":
        return [Fraction(2 * k + 1, 3 + k) for k in range(count)]  # not affine in k
    if kind == "equal":
        return [3] * count
    return kind


def _as_fraction(x) -> Fraction:
    return Fraction(x) if not isinstance(x, str) else Fraction(x)


@functools.lru_cache(maxsize=None)
def _reference(name, degree, h, u, w):
    points = ALL[name]
    try:
        return reference.reference_curve(points, degree, h, u, weights=_weights(w, len(points)),
                                         dps=REF_DPS_OF.get(name, REF_DPS))
    except ValueError as error:
        return error


def _ref_decimal(value) -> str:
    return decimal_of_fraction(Fraction(mpmath.nstr(value, mpmath.mp.dps - 20)), DIGITS)


def _scale(values) -> mpmath.mpf:
    return max((abs(v) for v in values), default=mpmath.mpf(0))


def _agree_text(decimal: str, exact_zero: bool, theirs, floor, where):
    """A printed decimal against the reference: a zero of ours is an exact zero
    and within the reference's noise level ``floor`` for the value's group; any
    other value has the reference's digits (a value the reference cannot tell
    from zero but we print nonzero must still have its digits)."""
    if exact_zero or decimal == "0":
        assert exact_zero and decimal == "0" and abs(theirs) <= floor, (where, decimal, theirs)
        return
    assert Fraction(decimal) == Fraction(_ref_decimal(theirs)), (where, decimal, mpmath.nstr(theirs, 20))


def _floor(values):
    """The reference's noise level for a group: its digits are relative to the
    group's largest value (the working precision is mp.dps - 20 digits)."""
    return _scale(values) * mpmath.mpf(10) ** (35 - mpmath.mp.dps)


def _groups(ref):
    """(name, reference values) of every group of numbers the output prints."""
    yield "parameters", ref["parameters"]
    yield "knots", ref["knots"]
    yield "weights", ref["weights"]
    dim = len(ref["control_points"][0])
    for d in range(dim):
        yield f"P.{d}", [p[d] for p in ref["control_points"]]
    yield "den", [c for piece in ref["coordinates"] for c in piece["denominator"]]
    for d in range(dim):
        yield f"num.{d}", [c for piece in ref["coordinates"] for c in piece["numerators"][d]]


def _api_values(curve):
    yield "parameters", list(curve.parameters)
    yield "knots", list(curve.knots)
    yield "weights", list(curve.weights)
    for d in range(curve.dimension):
        yield f"P.{d}", [p[d] for p in curve.control_points]
    pieces = curve.coordinates()
    yield "den", [c for piece in pieces for c in piece.denominator]
    for d in range(curve.dimension):
        yield f"num.{d}", [c for piece in pieces for c in piece.numerators[d]]


def _dps(case) -> int:
    return REF_DPS_OF.get(case[0], REF_DPS)


def _check_api(curve, ref, case):
    from symnurbs.kernel.real import as_real

    assert len(curve.coordinates()) == len(ref["coordinates"]), case
    with mpmath.workdps(_dps(case) + 20):
        for (group, ours), (_, theirs) in zip(_api_values(curve), _groups(ref)):
            assert len(ours) == len(theirs), (case, group)
            floor = _floor(theirs)
            for k, (a, b) in enumerate(zip(ours, theirs)):
                a = as_real(a)
                text = a.decimal(DIGITS)
                _agree_text(text, a.is_zero() is True and a.exact == 0, b, floor, (case, group, k))


def _expect_refusal(error, ref, case):
    """A refusal of ours is documented and the reference refuses the same data."""
    assert isinstance(error, SymnurbsError), (case, error)
    assert isinstance(ref, ValueError), (case, error)
    if isinstance(error, SingularSystemError):
        assert "Schoenberg–Whitney" in str(error) and "Schoenberg" in str(ref), (case, error, ref)
    else:
        assert isinstance(error, DegenerateDataError), (case, error)


@pytest.mark.parametrize("name, degree", CASES)
def test_api_grid(name, degree):
    points = ALL[name]
    for h, u, w in itertools.product(PARAMETRIZATIONS, KNOTS, WEIGHTS):
        case = (name, degree, h, u, w)
        ref = _reference(name, degree, h, u, w)
        try:
            curve = interpolate(points, degree, h, u, _weights(w, len(points)))
            _check_api(curve, ref, case) if not isinstance(ref, ValueError) else None
        except SymnurbsError as error:
            _expect_refusal(error, ref, case)
            continue
        assert not isinstance(ref, ValueError), (case, ref)


# -- the command line ---------------------------------------------------------------


def _cli(*args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main([str(a) for a in args])
    return status, out.getvalue(), err.getvalue()


def _data_file(tmp_path, name):
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in ALL[name]]))
    return path


def _interpolate(path, degree, h, u, w, fmt, digits=DIGITS):
    return _cli("interpolate", path, "--degree", degree, "--param", h, "--knots", u, "--weights", w,
                "--format", fmt, "--digits", digits)


def _json_groups(data):
    yield "parameters", data["parameters"]
    yield "knots", data["knots"]
    yield "weights", data["weights"]
    for d in range(data["dimension"]):
        yield f"P.{d}", [p[d] for p in data["control_points"]]
    yield "den", [c for piece in data["coordinates"] for c in piece["denominator"]]
    for d in range(data["dimension"]):
        yield f"num.{d}", [c for piece in data["coordinates"] for c in piece["numerators"][d]]


def _big_int(text: str) -> int:
    """int(text) for a decimal string of any length, whatever the int-string limit."""
    if len(text) <= 500:
        return int(text)
    k = len(text) // 2
    return _big_int(text[:-k]) * 10**k + _big_int(text[-k:])


def _exact_fraction(text: str) -> Fraction | None:
    """A rational "exact" string, or None for an irrational one."""
    body = text[1:] if text.startswith("-") else text
    num, _, den = body.partition("/")
    if not num.isdigit() or (den and not den.isdigit()):
        return None
    q = Fraction(_big_int(num), _big_int(den) if den else 1)
    return -q if text.startswith("-") else q


def _check_json(data, ref, case):
    assert "abs_bound" not in json.dumps(data)
    with mpmath.workdps(_dps(case) + 20):
        for (group, ours), (_, theirs) in zip(_json_groups(data), _groups(ref)):
            assert len(ours) == len(theirs), (case, group)
            floor = _floor(theirs)
            for k, (a, b) in enumerate(zip(ours, theirs)):
                assert set(a) == {"exact", "decimal"}, (case, group, a)
                _agree_text(a["decimal"], a["exact"] == "0", b, floor, (case, group, k))
                if a["decimal"] == "0":
                    assert a["exact"] == "0", (case, group, a)
                q = _exact_fraction(a["exact"]) if a["exact"] is not None else None
                if q is not None and abs(b) > floor:  # the exact rational is the value itself
                    assert abs(mpmath.mpf(q.numerator) / q.denominator - b) <= floor + abs(b) * mpmath.mpf(10) ** (
                        25 - mpmath.mp.dps), (case, group, k)


@pytest.mark.parametrize("name, degree", CASES)
def test_cli_json_grid(name, degree, tmp_path):
    path = _data_file(tmp_path, name)
    for h, u, w in itertools.product(PARAMETRIZATIONS, KNOTS, ("centroid", "unit")):
        case = (name, degree, h, u, w)
        ref = _reference(name, degree, h, u, w)
        status, out, err = _interpolate(path, degree, h, u, w, "json")
        if isinstance(ref, ValueError):
            assert status == 2 and err.startswith("symnurbs: error: ") and out == "", (case, status, err)
            if "Schoenberg" in str(ref):
                assert "Schoenberg–Whitney" in err, (case, err)
            continue
        assert status == 0, (case, err)
        _check_json(json.loads(out), ref, case)


def _text_numbers(text: str) -> dict:
    """The parameter vector, knot vector, weights and control points of
    ``interpolate --format text``, as the printed strings."""
    found = {}
    for line in text.splitlines():
        line = line.strip()
        for key, start in (("parameters", "parameter vector H"), ("knots", "knot vector U"),
                           ("weights", "weights w")):
            if line.startswith(start) and "(" in line.partition(")")[2]:  # a vector on its line, after = or ≈
                found[key] = re.split(r"[=≈] \(", line, maxsplit=1)[1].rstrip(")").split("; ")
        if re.match(r"w_(\d|\{\d+\}) = ", line):  # one weight a line: exact, with its certified decimal after ≈
            found.setdefault("weights", []).append(line.split(" = ", 1)[1].rpartition("≈ ")[2])
        if line.startswith("P_"):
            found.setdefault("P", []).append(re.split(r"[=≈] \[", line, maxsplit=1)[1].rstrip("]").split("; "))
    return found


def _agree_printed(printed: str, theirs, floor, where):
    if "/" in printed or printed.lstrip("-").isdigit():  # an exact rational
        q = _exact_fraction(printed)
        assert q is not None, (where, printed)
        assert abs(mpmath.mpf(q.numerator) / q.denominator - theirs) <= floor + abs(theirs) * mpmath.mpf(10) ** (
            25 - mpmath.mp.dps), (where, printed, theirs)
        return
    _agree_text(printed, printed == "0", theirs, floor, where)


@pytest.mark.parametrize("index, name", list(enumerate(ALL)))
def test_cli_text_grid(index, name, tmp_path):
    path = _data_file(tmp_path, name)
    degree = 1 + index % min(4, len(ALL[name]) - 1)
    for h, u, w in itertools.product(PARAMETRIZATIONS, KNOTS, ("centroid", "unit")):
        case = (name, degree, h, u, w)
        ref = _reference(name, degree, h, u, w)
        status, out, err = _interpolate(path, degree, h, u, w, "text")
        if isinstance(ref, ValueError):
            assert status == 2 and err.startswith("symnurbs: error: "), (case, status, err)
            continue
        assert status == 0 and err == "", (case, err)
        printed = _text_numbers(out)
        with mpmath.workdps(_dps(case) + 20):
            for key in ("parameters", "knots", "weights"):
                floor = _floor(ref[key])
                assert len(printed[key]) == len(ref[key]), (case, key)
                for k, (a, b) in enumerate(zip(printed[key], ref[key])):
                    _agree_printed(a, b, floor, (case, key, k))
            for d in range(len(ref["control_points"][0])):
                column = [p[d] for p in ref["control_points"]]
                floor = _floor(column)
                for i, (row, b) in enumerate(zip(printed["P"], column)):
                    _agree_printed(row[d], b, floor, (case, "P", i, d))


@pytest.mark.parametrize("index, name", list(enumerate(DATA)))
def test_cli_latex(index, name, tmp_path):
    """A document for every data set; two of them compiled by pdflatex."""
    path = _data_file(tmp_path, name)
    h, u, w = list(itertools.product(PARAMETRIZATIONS, KNOTS, ("centroid", "unit")))[(5 * index) % 18]
    degree = 2 if index % 2 else 3
    out_file = tmp_path / "curve.tex"
    status, out, err = _cli("latex", path, "--degree", degree, "--param", h, "--knots", u, "--weights", w,
                            "-o", out_file)
    ref = _reference(name, degree, h, u, w)
    if isinstance(ref, ValueError):
        assert status == 2 and err.startswith("symnurbs: error: "), (name, err)
        return
    assert status == 0, (name, h, u, w, err)
    document = out_file.read_text()
    assert document.startswith("\\documentclass") and document.rstrip().endswith("\\end{document}")
    if index in (0, 5):
        pdflatex_or_skip()  # a failure under CI, where .ci/run installs pdflatex
        run = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", out_file.name],
                             cwd=tmp_path, capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stdout[-2000:]


def _check_ids(ids: list[str], degree: int) -> list[str]:
    """Six ids of ``check --list``: a parameter, a knot, a weight, a control
    point, a basis function and a coordinate function."""
    def first(prefix):
        return next(i for i in ids if i.startswith(prefix))

    return [first("H[1]"), first(f"U[{degree + 1}]"), first("w[1]"), first("P[1].x"),
            first(f"N[1,{degree}]@"), first("x(u)@")]


def _check_value(record, theirs, floor, where):
    """``check ID``'s value: exact where rational, else a certified decimal with
    15 decimal places (the quantity's documented form), against the reference;
    a nonzero value must not print as zero."""
    assert "value" in record, (where, record)
    text = record["value"].rpartition("≈ ")[2]  # an exact form, where short, stands before its decimal
    q = _exact_fraction(record["exact"]) if record.get("exact") is not None else None
    if q is not None:
        assert abs(mpmath.mpf(q.numerator) / q.denominator - theirs) <= floor + abs(theirs) * mpmath.mpf(10) ** (
            25 - mpmath.mp.dps), (where, record)
        return
    if abs(theirs) > floor:
        assert Fraction(text) != 0, ("a nonzero value printed as zero", where, record, mpmath.nstr(theirs, 20))
    places = len(text.partition(".")[2])
    assert abs(Fraction(text) - Fraction(mpmath.nstr(theirs, mpmath.mp.dps - 20))) <= Fraction(1, 2 * 10**places) + \
        Fraction(mpmath.nstr(floor, 5)), (where, record, mpmath.nstr(theirs, 20))


_CHECK_XFAIL = pytest.mark.xfail(strict=True, reason=(
    "symnurbs/checking/quantities.py Quantity.text() (line 147): a certified value is shown with 15 decimal "
    "places (round_decimals(value, 15)), so a weight of 1e-150 prints '0.000000000000000'; fix: significant "
    "digits (value.decimal(15)) for |x| < 1, and fraction_text for the rational branch (str(Fraction) "
    "hits the int-string limit)"))


@pytest.mark.parametrize("index, name", list(enumerate(ALL)))
def test_cli_check_ids(index, name, tmp_path):
    path = _data_file(tmp_path, name)
    h, u = list(itertools.product(PARAMETRIZATIONS, KNOTS))[index % 9]
    degree = min(3, len(ALL[name]) - 1)
    options = ["--data", path, "--degree", degree, "--param", h, "--knots", u, "--weights", "centroid"]
    ref = _reference(name, degree, h, u, "centroid")
    status, out, err = _cli("check", "--list", *options)
    if isinstance(ref, ValueError):
        assert status == 2 and err.startswith("symnurbs: error: "), (name, err)
        return
    assert status == 0, err
    for quantity in _check_ids(out.split(), degree):
        status, out, err = _cli("check", quantity, *options, "--format", "json")
        assert status == 0, (name, quantity, err)
        record = json.loads(out)
        with mpmath.workdps(_dps((name,)) + 20):
            if quantity.startswith("H["):
                _check_value(record, ref["parameters"][1], _floor(ref["parameters"]), quantity)
            elif quantity.startswith("U["):
                _check_value(record, ref["knots"][degree + 1], _floor(ref["knots"]), quantity)
            elif quantity.startswith("w["):
                _check_value(record, ref["weights"][1], _floor(ref["weights"]), quantity)
            elif quantity.startswith("P["):
                column = [p[0] for p in ref["control_points"]]
                _check_value(record, column[1], _floor(column), quantity)
            else:  # a function: its printed value is a formula; it was computed and printed
                assert record.get("value") or record.get("exact"), (quantity, record)


@pytest.mark.parametrize("name", list(ALL))
def test_cli_compare(name, tmp_path):
    path = _data_file(tmp_path, name)
    degree = min(3, len(ALL[name]) - 1)
    status, out, err = _cli("compare", path, "--degree", degree, "--format", "json")
    assert status == 0, (name, err)
    data = json.loads(out)
    statuses = {m["status"] for m in data["methods"]}
    assert statuses <= {"ok", "singular", "degenerate", "too_few_points"}, statuses
    for m in data["methods"]:
        ref = _reference(name, degree, m["parametrization"], m["knots"], "centroid")
        assert (m["status"] == "ok") == (not isinstance(ref, ValueError)), (name, m)
    status, out, err = _cli("compare", path, "--degree", degree)
    assert status == 0 and out, (name, err)


# -- refusals -------------------------------------------------------------------------


def test_too_few_points_is_a_degree_error(tmp_path):
    for p in range(1, 5):
        with pytest.raises(DegreeError, match=f"degree {p} needs at least {p + 1} points"):
            interpolate(FEWEST[f"fewest{p}"][:p], p)
        path = _data_file(tmp_path, f"fewest{p}")
        status, _, err = _interpolate(path, p + 1, "uniform", "uniform", "centroid", "json")
        assert status == 2 and "needs at least" in err


def test_degenerate_data_is_refused():
    # the middle point is the centroid: weight 0
    with pytest.raises(DegenerateDataError, match=r"^zero weight: Q_1 = \[1, 1\] is the centroid T of the data"):
        interpolate([(0, 0), (1, 1), (2, 2)], 2)
    with pytest.raises(DegenerateDataError, match=r"^zero chord: Q_1 and Q_2 are the same point \[1, 1\]; "):
        interpolate([(0, 0), (1, 1), (1, 1), (2, 0)], 2, "chord")
    with pytest.raises(DegenerateDataError, match=r"^all 4 points are equal to \[5, 5\]$"):
        interpolate([(5, 5)] * 4, 2)


# -- long data -----------------------------------------------------------------------

LONG = [(Fraction(i, 7), Fraction((i * 37) % 11, 3)) for i in range(1000)]


@pytest.fixture
def low_int_limit():
    """The lowest int-string limit Python allows, restored afterwards."""
    before = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(640)
    try:
        yield
    finally:
        sys.set_int_max_str_digits(before)


def _basis_row(knots, degree, h):
    """The nonzero N_{i,p}(h) by the reference's Cox–de Boor, exactly in Fractions."""
    j = reference.span_index(knots, h)
    return {i: reference.basis_function(i, degree, knots, h) for i in range(max(0, j - degree), j + 1)}


@pytest.mark.parametrize("limit", [False, True], ids=["default-limit", "limit-640"])
def test_long_data_exact_json(limit, tmp_path, request):
    """1,000 points, unit weights, averaging knots: every number exact in JSON
    (tens of thousands of digits), C(h_i) = Q_i exactly by the reference's basis,
    each decimal the correct rounding of its exact value."""
    if limit:
        request.getfixturevalue("low_int_limit")
    path = tmp_path / "long.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in LONG]))
    status, out, err = _interpolate(path, 3, "uniform", "average", "unit", "json")
    assert status == 0, err
    data = json.loads(out)
    knots = [_exact_fraction(k["exact"]) for k in data["knots"]]
    params = [_exact_fraction(h["exact"]) for h in data["parameters"]]
    with mpmath.workdps(30):
        assert knots == [Fraction(mpmath.nstr(k, 25)).limit_denominator(10**6)
                         for k in reference.knot_vector(LONG, 3, "average", dps=25)]
    control = [[_exact_fraction(c["exact"]) for c in p] for p in data["control_points"]]
    assert max(len(c["exact"]) for p in data["control_points"] for c in p) > 1000  # beyond the 640-digit limit
    for i in range(0, len(LONG), 97):
        row = _basis_row(knots, 3, params[i])
        assert sum(row.values()) == 1
        point = [sum(v * control[k][d] for k, v in row.items()) for d in range(2)]
        assert point == list(LONG[i]), i
    for p, p_json in zip(control[::53], data["control_points"][::53]):
        for q, c in zip(p, p_json):
            assert c["decimal"] == decimal_of_fraction(q, DIGITS)


def test_long_data_api_decimals(low_int_limit):
    """1,000 points under the 640-digit limit: unit weights with averaging knots
    exact (checked by C(h_i) = Q_i with the reference's basis; uniform knots
    take ~10 s there, README's benchmark 4), uniform knots with centroid weights
    as certified decimals."""
    curve = interpolate(LONG, 3, "uniform", "average", "unit")
    knots = [Fraction(str(k)) for k in curve.knots]
    params = [Fraction(str(h)) for h in curve.parameters]
    for i in range(0, len(LONG), 131):
        row = _basis_row(knots, 3, params[i])
        point = [sum(v * curve.control_points[k][d].fraction for k, v in row.items()) for d in range(2)]
        assert point == list(LONG[i]), i
        for d in range(2):
            q = curve.control_points[i][d].fraction
            assert curve.control_points[i][d].decimal(DIGITS) == decimal_of_fraction(q, DIGITS)
    assert max(len(c.exact_text()) for p in curve.control_points for c in p) > 1000  # beyond 640 digits
    curve = interpolate(LONG, 3, "uniform", "uniform", "centroid")
    texts = [curve.control_points[i][d].decimal(DIGITS) for i in range(0, len(LONG), 199) for d in range(2)]
    assert all(texts)


def test_long_data_text_under_the_limit(low_int_limit, tmp_path):
    path = tmp_path / "long.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in LONG]))
    status, out, err = _interpolate(path, 3, "uniform", "average", "unit", "text")
    assert status == 0, err
    printed = _text_numbers(out)
    assert len(printed["P"]) == len(LONG) and max(len(c) for p in printed["P"] for c in p) > 640


def test_refusals_of_long_numbers_name_them(low_int_limit):
    """Error messages quote numbers of any length under the 640-digit limit."""
    big = Fraction(1, 3**1500)  # 716 digits in its denominator
    with pytest.raises(DegenerateDataError, match="all 3 points are equal"):
        interpolate([(big, 1)] * 3, 2)
    with pytest.raises(SymnurbsError, match="parameters"):
        interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], 2, [0, 1 - big, big, 1])
    with pytest.raises(SymnurbsError, match="knots"):
        interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], 2, "uniform", [0, 0, 0, 1 - big, 1, 1, big])

