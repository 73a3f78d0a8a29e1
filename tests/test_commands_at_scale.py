"""`symnurbs interpolate` as users run it (a subprocess, cold start) on long curves,
in every format, against the independent reference (tests/reference.py's H, U,
w and pointwise basis, with a banded mpmath solve: tests/banded_reference.py),
also under the lowest int-string limit Python allows (640 digits), where no
writer may call str() on a long exact number.  1,000 points here; 2,000 points
in the same tests marked slow (`make bench` runs them: SYMNURBS_SLOW=1).

Also: every decimal shows its point or exponent (issue 26), the warning on an
ill-conditioned construction (and none on the thesis data), and the progress
line, shown only at a terminal and never with --quiet."""

from __future__ import annotations

import functools
import json
import os
import re
import subprocess
import sys
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
import sympy

import banded_reference
from symnurbs import interpolate, thesis
from symnurbs.io.advice import LARGE_FACTOR, construction_warnings, size_ratio
from symnurbs.kernel.decimal_text import decimal_of_fraction

ROOT = Path(__file__).resolve().parent.parent
SLOW = pytest.mark.skipif(os.environ.get("SYMNURBS_SLOW") != "1",
                          reason="2,000 points: run by `make bench` (SYMNURBS_SLOW=1)")
SAMPLE_SPANS = (0, 1, 2, 250, 500)  # and the last (n - p) span: -1 below
DIGITS = 15
#: A decimal as the writers print it: a point or an exponent, or the proven 0.
DECIMAL = re.compile(r"^-?(\d+\.\d*|\d(\.\d+)?e-?\d+|0)$")


def points(n: int) -> list[tuple[int, Fraction]]:
    """The benchmarks' data: x_i = i, y_i = (7 i² mod 13) / 3."""
    return [(i, Fraction((7 * i * i) % 13, 3)) for i in range(n)]


def _spans(n: int) -> tuple[int, ...]:
    spans = n - 3  # degree 3: n - p nonempty spans
    return tuple(sorted({s for s in SAMPLE_SPANS if s < spans} | {spans - 1}))


@functools.lru_cache(maxsize=None)
def ref(n: int, parametrization: str, knots: str, weights: str) -> dict:
    return banded_reference.banded_curve(points(n), 3, parametrization, knots, weights, dps=22, spans=_spans(n))


def run(tmp_path: Path, n: int, *options: str, limit: int | None = 640, env: dict | None = None,
        stderr=subprocess.PIPE, stdin=None) -> subprocess.CompletedProcess:
    """The command in a fresh interpreter (``limit``: sys.set_int_max_str_digits first)."""
    data = tmp_path / f"points{n}.csv"
    if not data.exists():
        data.write_text("".join(f"{x},{y}\n" for x, y in points(n)))
    code = (f"import sys; sys.set_int_max_str_digits({limit}); " if limit else "import sys; ") + \
        "from symnurbs.cli import main; sys.exit(main(sys.argv[1:]))"
    environment = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
                   **(env or {})}
    result = subprocess.run([sys.executable, "-c", code, "interpolate", str(data), *options], env=environment,
                            stdout=subprocess.PIPE, stderr=stderr, stdin=stdin, text=True)
    assert result.returncode == 0, result.stderr
    return result


def rounded(x) -> Fraction:
    """The reference value correctly rounded to DIGITS significant digits."""
    with mpmath.workdps(40):
        return Fraction(decimal_of_fraction(Fraction(mpmath.nstr(x, 35, min_fixed=-mpmath.inf,
                                                                  max_fixed=mpmath.inf)), DIGITS))


def _fraction(text: str) -> Fraction:
    """Fraction(text) beyond the int-string limit (through Decimal, which has none)."""
    num, _, den = text.partition("/")
    return Fraction(Decimal(num)) / Fraction(Decimal(den or "1"))


def same(printed: str, expected, *, exact: bool = False) -> bool:
    """A printed value (exact rational or certified decimal) against the reference."""
    if printed == "0":
        return abs(expected) < mpmath.mpf(10) ** -18
    if exact or "/" in printed or DECIMAL.match(printed) is None:
        value = _fraction(printed.strip("()"))
        with mpmath.workdps(40):
            return abs(mpmath.mpf(value.numerator) / value.denominator - expected) <= \
                mpmath.mpf(10) ** -18 * (1 + abs(expected))
    assert DECIMAL.match(printed), printed
    return Fraction(printed) == rounded(expected)


# -- JSON ---------------------------------------------------------------------------


def _irrational_text(text: str) -> bool:
    """An exact string that is not a rational: a product, a power (^ in the one notation) or a root."""
    return any(mark in text for mark in ("*", "^", "sqrt"))


def check_json(document: dict, expected: dict, n: int, *, exact_strings: bool) -> None:
    def agree(num, value, exact_rational=False):
        assert DECIMAL.match(num["decimal"]), num
        assert same(num["decimal"], value), (num, value)
        text = num["exact"]
        if text is not None and not _irrational_text(text):  # rational: the exact string itself
            assert same(text, value, exact=True), (num, value)
        return True

    assert len(document["control_points"]) == n and document["warnings"] == []
    assert all(agree(a, b) for a, b in zip(document["parameters"], expected["parameters"]))
    assert all(agree(a, b) for a, b in zip(document["knots"], expected["knots"]))
    assert all(agree(a, b) for a, b in zip(document["weights"], expected["weights"]))
    for ours, theirs in zip(document["control_points"], expected["control_points"]):
        assert all(agree(a, b) for a, b in zip(ours, theirs))
    for s, piece in expected["coordinates"].items():
        mine = document["coordinates"][s]
        assert all(agree(a, b) for a, b in zip(mine["span"], piece["span"]))
        assert all(agree(a, b) for a, b in zip(mine["denominator"], piece["denominator"]))
        for ours, theirs in zip(mine["numerators"], piece["numerators"]):
            assert all(agree(a, b) for a, b in zip(ours, theirs))
    irrational = [num["exact"] for num in document["parameters"][1:-1] + document["knots"][4:-4]
                  + document["weights"] if num["exact"] is not None and _irrational_text(num["exact"])]
    if exact_strings and document["parametrization"] != "uniform":
        assert irrational
        for text, value in zip(irrational[::97], (document["parameters"][1:-1])[::97]):
            exact = sympy.sympify(text)  # our own output, not user input
            assert sympy.N(exact, 30) == pytest.approx(float(value["decimal"]), rel=1e-14)
    if not exact_strings:
        assert not irrational


def _json_case(tmp_path, n, parametrization, weights, *extra, limit=640):
    result = run(tmp_path, n, "--param", parametrization, "--knots", "average", "--weights", weights,
                 "--format", "json", *extra, limit=limit)
    assert result.stderr == ""  # no warning, and no progress: not a terminal
    check_json(json.loads(result.stdout), ref(n, parametrization, "average", weights), n,
               exact_strings="--irrational" not in extra)


@pytest.mark.parametrize("n", [1000, pytest.param(2000, marks=SLOW)])
def test_json_chord_exact_strings(tmp_path, n):
    _json_case(tmp_path, n, "chord", "centroid")


@pytest.mark.parametrize("n", [1000, pytest.param(2000, marks=SLOW)])
def test_json_centroid_weights_certified_only(tmp_path, n):
    _json_case(tmp_path, n, "uniform", "centroid", "--irrational", "decimal", limit=None)


@pytest.mark.parametrize("n", [1000, pytest.param(2000, marks=SLOW)])
def test_json_unit_weights_exact_rationals(tmp_path, n):
    _json_case(tmp_path, n, "uniform", "unit")


@SLOW
@pytest.mark.parametrize("n", [1000, 2000])
def test_json_centripetal(tmp_path, n):
    _json_case(tmp_path, n, "centripetal", "centroid", "--irrational", "decimal")


# -- text -----------------------------------------------------------------------------


def _polynomial(text: str) -> dict[int, str]:
    """'-47.04u^3 + (1/3)u^2 + 5.5u - 2' -> {3: '-47.04', 2: '1/3', 1: '5.5', 0: '-2'}."""
    out = {}
    for sign, term in re.findall(r"(^-|(?<= )[-+] )?([^ ]+)", text):
        match = re.fullmatch(r"(.*?)(u(?:\^(\d+))?)?", term)
        body, var, power = match.groups()
        k = 0 if var is None else int(power or 1)
        body = body.strip("()") or "1"
        out[k] = ("-" if sign.strip() == "-" else "") + body
    return out


def check_text(output: str, expected: dict, n: int) -> None:
    """The text account in the one notation (docs/notation.md): a vector after ``=``
    (exact) or ``≈`` (certified decimals); irrational weights one a line, the exact
    form before its decimal; x(u) as ``(N) / (D)``, or ``N`` alone where D is 1."""
    lines = output.splitlines()
    vector = {}
    for line in lines:
        if line.startswith(("parameter vector", "knot vector", "weights w")) and re.search(r"[=≈] \(", line):
            vector[line.split(" (")[0]] = re.split(r"[=≈] \(", line, maxsplit=1)[1].rstrip(")").split("; ")
    weights = [line.split(" = ", 1)[1].rpartition("≈ ")[2] for line in lines if re.match(r"  w_(\d|\{\d+\}) = ", line)]
    if weights:
        vector["weights w"] = weights
    for name, key in (("parameter vector H", "parameters"), ("knot vector U", "knots"), ("weights w", "weights")):
        assert len(vector[name]) == len(expected[key])
        assert all(same(a, b) for a, b in zip(vector[name], expected[key])), name
    shown = [re.split(r"[=≈] \[", line, maxsplit=1)[1].rstrip("]").split("; ") for line in lines
             if line.startswith("  P_")]
    assert len(shown) == n
    for ours, theirs in zip(shown, expected["control_points"]):
        assert all(same(a, b) for a, b in zip(ours, theirs)), (ours, theirs)
    functions = [line for line in lines if re.match(r"  [xy]\(u\) [=≈] ", line)]
    assert len(functions) == 2 * (n - 3)
    for s, piece in expected["coordinates"].items():
        for d in range(2):
            body = re.split(r"\) [=≈] ", functions[2 * s + d], maxsplit=1)[1].split(",  u ∈ ")[0]
            if ") / (" in body:
                numerator, denominator = body.split(") / (")
            else:  # the denominator is 1 (unit weights): not written
                numerator, denominator = body, "1"
            for printed, coefficients in ((numerator.lstrip("("), piece["numerators"][d]),
                                          (denominator.rstrip(")"), piece["denominator"])):
                terms = _polynomial(printed)
                for k, c in enumerate(coefficients):
                    assert same(terms.get(k, "0"), c), (s, d, k, terms, c)


@pytest.mark.parametrize("n", [1000, pytest.param(2000, marks=SLOW)])
def test_text_centripetal(tmp_path, n):
    result = run(tmp_path, n, "--param", "centripetal", "--knots", "average", limit=None)
    check_text(result.stdout, ref(n, "centripetal", "average", "centroid"), n)


@pytest.mark.parametrize("n", [700, pytest.param(1000, marks=SLOW), pytest.param(2000, marks=SLOW)])
def test_text_unit_weights_long_rationals(tmp_path, n):
    """The text that crashed at 700 points (uniform knots, unit weights): exact
    rationals beyond 4,300 digits, written under a limit of 640."""
    result = run(tmp_path, n, "--weights", "unit")
    check_text(result.stdout, ref(n, "uniform", "uniform", "unit"), n)
    assert max(len(w) for w in re.split(r"[ ;()\[\]/]", result.stdout)) > 4300  # the limit mattered
    assert "uniform knots on uneven parameters" in result.stderr  # control points far beyond the data


@SLOW
@pytest.mark.parametrize("n", [1000, 2000])
def test_text_chord(tmp_path, n):
    result = run(tmp_path, n, "--param", "chord", "--knots", "average")
    check_text(result.stdout, ref(n, "chord", "average", "centroid"), n)


@pytest.mark.parametrize("n, knots", [(1000, "average"), pytest.param(1000, "uniform", marks=SLOW),
                                      pytest.param(2000, "uniform", marks=SLOW)])
def test_exact_text(tmp_path, n, knots):
    """``--exact``: ID = VALUE lines, exact rationals (beyond 4,300 digits on uniform knots)."""
    result = run(tmp_path, n, "--weights", "unit", "--knots", knots, "--exact")
    expected = ref(n, "uniform", knots, "unit")
    values = dict(line.split(" = ", 1) for line in result.stdout.splitlines() if " = " in line and line[0] != "#")
    for i in range(0, n, 7):
        for d, axis in enumerate("xy"):
            assert same(values[f"P[{i}].{axis}"], expected["control_points"][i][d], exact=True)
    for i, u in enumerate(expected["knots"]):
        assert same(values[f"U[{i}]"], u, exact=True)


# -- decimals, warnings, progress ------------------------------------------------------


def test_a_big_certified_decimal_shows_its_point():
    """Issue 26: 15 digits of -349062710776895.47 are not the integer -349062710776895."""
    from symnurbs import Real
    assert Real.from_expr(-sympy.sqrt(2) * 10**14).decimal(15) == "-141421356237310."
    assert Real.rational(Fraction(-34906271077689547, 100)).decimal(15) == "-349062710776895."
    assert Real.rational(Fraction(1234, 10)).decimal(3) == "123." and Real.rational(5).decimal(1) == "5."


def test_warning_on_an_ill_conditioned_construction(tmp_path):
    """Uniform knots on 130 points: control points 3.9·10⁶ times the data's size
    (the reference's own control points say so too), on stderr and in JSON; the
    averaging knots the warning names bring them back to the data's size."""
    result = run(tmp_path, 130, "--weights", "unit", "--format", "json", limit=None)
    document = json.loads(result.stdout)
    assert len(document["warnings"]) == 1
    warning = document["warnings"][0]
    assert "uniform knots on uneven parameters" in warning and "--knots average" in warning
    assert result.stderr.strip() == f"symnurbs: warning: {warning}"
    expected = banded_reference.banded_curve(points(130), 3, "uniform", "uniform", "unit", dps=20)
    with mpmath.workdps(30):
        largest = max(abs(c - (64.5 if d == 0 else mpmath.mpf(2))) for p in expected["control_points"]
                      for d, c in enumerate(p))
        assert largest > LARGE_FACTOR * 129  # the data's size: x from 0 to 129
    averaged = json.loads(run(tmp_path, 130, "--weights", "unit", "--knots", "average", "--format", "json",
                              "--irrational", "decimal").stdout)
    assert averaged["warnings"] == []


def test_no_warning_on_the_thesis_data():
    for parametrization in ("uniform", "chord", "centripetal"):
        for knots in ("uniform", "average", "centroid"):
            curve = thesis.curve(parametrization, knots)
            largest, size, factor = size_ratio(curve)
            assert factor < 1 and construction_warnings(curve) == []
            centre = (7, Fraction(7, 2))  # the data's box: x from 1 to 13, y from 2 to 5
            assert size == 12 and [min(c) + max(c) for c in zip(*thesis.POINTS)] == [14, 7]
            # an upper bound of the largest distance, and a tight one
            true = max(abs(Fraction(c.decimal(20)) - m) for p in curve.control_points for c, m in zip(p, centre))
            assert true - Fraction(1, 10**15) <= largest <= true + Fraction(1, 10**15)


def test_long_exact_strings_are_announced():
    """Centroid weights on rational H and U: the exact strings grow as n³; from
    150 points JSON says so and names --irrational decimal (without building them)."""
    assert construction_warnings(interpolate(points(20), 3, knots="average"), exact_strings=True) == []
    curve = interpolate(points(150), 3, knots="average")
    warnings = construction_warnings(curve, exact_strings=True)
    assert len(warnings) == 1 and "--irrational decimal" in warnings[0]
    assert construction_warnings(curve) == []  # certified decimals only: nothing to announce
    assert not curve.control_points[5][1].is_built


def _under_a_terminal(tmp_path, *options):
    """stdout and the terminal's text (stderr) of a run whose stderr is a pty."""
    import pty

    leader, follower = pty.openpty()
    try:
        result = run(tmp_path, 30, "--format", "json", *options, env={"SYMNURBS_PROGRESS_DELAY": "0"},
                     stderr=follower)
    finally:
        os.close(follower)
    seen = b""
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:
            break
        if not chunk:
            break
        seen += chunk
    os.close(leader)
    return result.stdout, seen.decode()


@pytest.mark.skipif(sys.platform == "win32", reason="pseudo-terminals are POSIX")
def test_progress_at_a_terminal_only(tmp_path):
    stdout, terminal = _under_a_terminal(tmp_path)
    assert terminal.startswith("\rsymnurbs: interpolating 30 points, ")  # what it is doing, then the values
    assert terminal.endswith("\r") and terminal.split("\r")[-2].strip() == ""  # shown, then erased
    assert json.loads(stdout)["degree"] == 3  # the output itself is untouched
    stdout, terminal = _under_a_terminal(tmp_path, "--quiet")
    assert terminal == "" and json.loads(stdout)["degree"] == 3
    piped = run(tmp_path, 30, "--format", "json", env={"SYMNURBS_PROGRESS_DELAY": "0"})
    assert piped.stderr == ""
