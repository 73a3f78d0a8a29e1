"""Tests of the nine-method comparison (symnurbs.compare_methods) and of
``symnurbs compare``."""

from __future__ import annotations

import contextlib
import io
import json
from fractions import Fraction

import mpmath
import pytest
import scipy.stats
import sympy
from mpmath.libmp import to_rational

import symnurbs
from symnurbs import thesis
from symnurbs.cli import main
from symnurbs.quality.methods import GROUP_ORDER, METRICS, THESIS_GROUPS, compare_methods, comparison_to_dict
from symnurbs.errors import DegenerateDataError, DegreeError, SingularSystemError
from symnurbs.quality.methods import failure_cause
from symnurbs.cli.compare import render_markdown, render_text
from symnurbs.kernel.real import decimal_of_fraction

#: Degree 2, centroid knots: Schoenberg–Whitney fails for uniform and centripetal
#: parameters (methods 7 and 9), as tests/test_reference.py shows for method 7.
SINGULAR = [[12, 10], [13, 6], [8, 3], [8, 16], [6, 19], [13, 0], [7, 0]]
SMALL = [(0, 0), (1, 2), (3, 3), (4, 1), (6, 2)]


@pytest.fixture(scope="module")
def table():
    return compare_methods(thesis.POINTS)


def run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(argv)
    return status, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def singular_json(tmp_path_factory):
    path = tmp_path_factory.mktemp("data") / "singular.csv"
    path.write_text("\n".join(f"{x}, {y}" for x, y in SINGULAR) + "\n")
    status, out, err = run(["compare", str(path), "--degree", "2", "--format", "json"])
    assert status == 0, err
    return json.loads(out)


# -- the thesis data ------------------------------------------------------------------


def test_the_nine_methods_in_table_2_order(table):
    assert [m.number for m in table.methods] == list(range(1, 10))
    for m in table.methods:
        assert (m.knots, m.parametrization) == thesis.METHODS[m.number]
        assert m.quality is not None and m.error is None
        assert (m.curve.knot_vector, m.curve.parametrization, m.curve.weighting) == (m.knots, m.parametrization, "centroid")


@pytest.mark.parametrize("metric", [m.key for m in METRICS])
def test_ranks_are_competition_ranks_of_the_values(table, metric):
    values = {m.number: m.value(metric) for m in table.methods}
    ranks = table.ranks[metric]
    assert set(ranks) == set(values)
    for n, v in values.items():
        better = sum(1 for w in values.values() if w < v and not _same(w, v))
        assert ranks[n] == better + 1


def _same(a, b):
    if isinstance(a, int):
        return a == b
    return abs(a - b) <= mpmath.mpf(10) ** -12 * max(abs(a), abs(b))


@pytest.mark.parametrize("metric", [m.key for m in METRICS])
def test_agreement_with_the_thesis_groups_matches_scipy(table, metric):
    numbers = sorted(table.ranks[metric])
    groups = [GROUP_ORDER.index(THESIS_GROUPS[n]) for n in numbers]
    ranks = [table.ranks[metric][n] for n in numbers]
    a = table.agreement[metric]
    assert a.count == 9
    assert float(a.kendall_tau_b) == pytest.approx(scipy.stats.kendalltau(groups, ranks).statistic, abs=1e-12)
    assert float(a.spearman_rho) == pytest.approx(scipy.stats.spearmanr(groups, ranks).statistic, abs=1e-12)
    assert a.group_ranks["very precise"] == tuple(sorted(table.ranks[metric][n] for n in (4, 6, 9)))
    assert a.group_ranks["medium"] == (table.ranks[metric][1],)
    # groups of 3, 1 and 5 tie 3 + 0 + 10 of the 36 pairs, so a ranking in exact group
    # order has n_c = 23, n_d = 0: τ_b = 23/sqrt(23·36) = √23/6
    assert a.best_tau_b == sympy.sqrt(23) / 6
    assert float(a.best_rho) == pytest.approx(scipy.stats.spearmanr([0, 0, 0, 1, 2, 2, 2, 2, 2], range(9)).statistic)


def test_thesis_polygon_and_inflection_counts(table):
    # method 2 (uniform knots, chord parameters) is the only one with an extra inflection
    counts = {m.number: m.quality.inflections.curve for m in table.methods}
    assert all(m.quality.inflections.polygon == 3 for m in table.methods)
    assert counts == {n: (4 if n == 2 else 3) for n in range(1, 10)}
    assert table.ranks["inflection_excess"][2] == 9
    assert all(table.ranks["inflection_excess"][n] == 1 for n in counts if n != 2)


def test_json_form_of_the_thesis_comparison(table):
    data = json.loads(json.dumps(comparison_to_dict(table, 6)))
    assert [m["number"] for m in data["methods"]] == list(range(1, 10))
    first = data["methods"][0]
    assert (first["knots"], first["parametrization"], first["status"]) == ("uniform", "uniform", "ok")
    assert set(first["metrics"]) >= {m.key for m in METRICS}
    assert data["thesis_groups"] == {"very precise": [4, 6, 9], "medium": [1], "imprecise": [2, 3, 5, 7, 8]}
    for key, order in data["rankings"].items():
        assert sorted(order) == list(range(1, 10))
        assert [table.ranks[key][n] for n in order] == sorted(table.ranks[key].values())
    e = first["metrics"]["bending_energy"]
    value = table.method(1).quality.bending_energy.value
    assert e["value"] == decimal_of_fraction(Fraction(*to_rational(value._mpf_)), 6)
    assert float(e["value"]) == pytest.approx(float(value), rel=1e-5)
    assert e["rank"] == table.ranks["bending_energy"][1]
    assert first["metrics"]["max_control_deviation"]["value"] == table.method(1).quality.max_control_deviation.value.decimal(6)


def test_text_and_markdown_show_every_method_and_every_agreement(table):
    text = render_text(table, 6, "the thesis data")
    markdown = render_markdown(table, 6, "the thesis data")
    for metric in METRICS:
        assert f"{metric.label}: best to worst" in text
        assert f"- {metric.label}: best to worst" in markdown
    assert markdown.count("\n| ") == 10  # header and nine methods
    assert "| 6 | average | centripetal |" in markdown
    assert "Kendall tau_b" in text and "Spearman rho" in text


# -- a singular method ------------------------------------------------------------------


def test_singular_methods_are_reported_not_dropped(singular_json):
    methods = {m["number"]: m for m in singular_json["methods"]}
    assert sorted(methods) == list(range(1, 10))
    for n in (7, 9):
        assert methods[n]["status"] == "singular" and methods[n]["metrics"] is None
        assert "Schoenberg–Whitney" in methods[n]["error"] and "h_3" in methods[n]["error"]
    assert all(methods[n]["status"] == "ok" for n in methods if n not in (7, 9))
    for key, order in singular_json["rankings"].items():
        assert sorted(order) == [1, 2, 3, 4, 5, 6, 8]
        assert singular_json["agreement"][key]["methods_ranked"] == 7
        assert singular_json["agreement"][key]["group_ranks"]["very precise"] == sorted(
            methods[n]["metrics"][key]["rank"] for n in (4, 6))
    assert singular_json["data"]["degree"] == 2 and singular_json["data"]["points"][0] == ["12", "10"]


def test_cli_text_on_a_json_file(tmp_path):
    path = tmp_path / "small.json"
    path.write_text(json.dumps(SMALL))
    status, out, err = run(["compare", str(path), "--degree", "2"])
    assert status == 0 and err == ""
    assert "5 points, degree 2, centroid weights" in out
    assert "Agreement with the thesis's grouping" in out


@pytest.mark.parametrize("argv,message", [
    (["compare", "/nonexistent/points.csv"], "no such file"),
    (["compare", "thesis", "--degree", "0"], "degree must be at least 1"),
    (["compare", "thesis", "--degree", "-1"], "degree must be at least 1"),
])
def test_cli_errors_exit_2_with_one_line(argv, message):
    status, out, err = run(argv)
    assert status == 2 and out == ""
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_cli_plot_into_a_file_is_an_error(tmp_path):
    target = tmp_path / "figures.png"
    target.write_text("")
    status, out, err = run(["compare", "thesis", "--plot", str(target)])
    assert status == 2 and "is a file" in err


def test_methods_undefined_on_repeated_points_are_reported(tmp_path):
    # a repeated point: chord-length and centripetal parameters are undefined, the
    # uniform-parameter methods 1, 4, 7 still build and are measured
    path = tmp_path / "repeated.csv"
    path.write_text("0 0\n1 1\n1 1\n3 0\n4 2\n6 1\n")
    status, out, err = run(["compare", str(path), "--degree", "2", "--format", "json"])
    assert status == 0, err
    methods = {m["number"]: m for m in json.loads(out)["methods"]}
    for n in (2, 3, 5, 6, 8, 9):
        assert methods[n]["status"] == "degenerate" and "zero chord" in methods[n]["error"]
    for n in (1, 4, 7):
        assert methods[n]["status"] == "ok" and methods[n]["metrics"]["max_distance"]["rank"] is not None


# -- the cause of a failure, in every output ----------------------------------------------

REPEATED = [(0, 0), (1, 2), (1, 2), (3, 1), (4, 0)]  # issue 11: Q_1 = Q_2
ZERO_CHORD = "zero chord: Q_1 and Q_2 are the same point [1, 2]"
#: Q_2 = [1, 1] is the centroid of the data: every method's centroid weight w_2 is 0
AT_CENTROID = [(0, 0), (2, 0), (1, 1), (0, 2), (2, 2)]


def _csv(tmp_path, points, name="data.csv"):
    path = tmp_path / name
    path.write_text("".join(",".join(map(str, q)) + "\n" for q in points))
    return path


@pytest.mark.parametrize("error,cause", [
    (DegenerateDataError("zero chord: Q_1 and Q_2 are the same point [1, 2]; chord-length and centripetal "
                         "parameters need distinct consecutive points"), "zero chord length"),
    (DegenerateDataError("all 5 points are equal to [1, 1]"), "all points equal"),
    (DegenerateDataError("zero weight: Q_2 = [1, 1] is the centroid T of the data, so its centroid weight "
                         "sqrt(|Q_i T|) is 0"), "point at the centroid"),
    (DegenerateDataError("centroid knots are undefined: all centroids T_i coincide, so L = 0"), "centroids coincide"),
    (DegenerateDataError("something else"), "degenerate data"),
    (SingularSystemError("the collocation system is singular: ..."), "singular system"),
    (DegreeError("degree 3 needs at least 4 points (p+1), got 3"), "too few points"),
    (DegreeError("degree must be at least 1, got 0"), None),
])
def test_failure_cause(error, cause):
    assert failure_cause(error) == cause


def test_each_failure_says_its_cause_from_the_exception():
    # the message carried is the exception's own, the cause read from it
    c = compare_methods(REPEATED)
    for m in c.methods:
        if m.parametrization == "uniform":
            assert m.curve is not None and m.cause is None and m.error is None
            continue
        with pytest.raises(DegenerateDataError) as raised:
            symnurbs.interpolate(REPEATED, 3, parametrization=m.parametrization, knots=m.knots)
        assert (m.error, m.error_type, m.cause) == (str(raised.value), "DegenerateDataError", "zero chord length")
        assert ZERO_CHORD in m.error


@pytest.mark.parametrize("form", ["text", "markdown", "json"])
def test_repeated_point_rows_say_zero_chord_length(tmp_path, form):
    status, out, err = run(["compare", str(_csv(tmp_path, REPEATED)), "--format", form])
    # the data file's note: the repeated point is legal data, a loop or cusp with uniform parameters
    assert status == 0 and err.startswith("symnurbs: note: lines 2 and 3 of ") and err.count("\n") == 1
    if form == "json":
        methods = {m["number"]: m for m in json.loads(out)["methods"]}
        for n in (2, 3, 5, 6, 8, 9):
            assert methods[n]["status"] == "degenerate" and methods[n]["cause"] == "zero chord length"
            assert ZERO_CHORD in methods[n]["error"] and methods[n]["metrics"] is None
        for n in (1, 4, 7):
            assert methods[n]["status"] == "ok" and methods[n]["cause"] is None and methods[n]["error"] is None
        return
    rows = {line.lstrip("| ").split()[0]: line for line in out.splitlines()
            if line.lstrip("| ")[:1].isdigit() and ("uniform" in line or "average" in line or "centroid" in line)}
    assert sorted(rows) == [str(n) for n in range(1, 10)]
    for n in (2, 3, 5, 6, 8, 9):
        assert f"no curve (zero chord length): {ZERO_CHORD}" in rows[str(n)]
    for n in (1, 4, 7):
        assert "no curve" not in rows[str(n)] and rows[str(n)].count(" [") == len(METRICS)
    assert "undefined" not in out and "singular" not in out
    if form == "text":  # the failure note spans the metric columns, it does not widen them
        header = out.splitlines()[3]
        assert "arc-length excess  max distance" in header


def test_singular_rows_give_the_schoenberg_whitney_failure(tmp_path):
    status, out, err = run(["compare", str(_csv(tmp_path, SINGULAR)), "--degree", "2"])
    assert status == 0
    for n in (7, 9):
        row = next(line for line in out.splitlines() if line.startswith(f"{n}  centroid"))
        assert "no curve (singular system): the collocation system is singular: the Schoenberg–Whitney" in row
        assert "h_3 = " in row and "(u_3, u_6) = (" in row


@pytest.mark.parametrize("points,degree,cause,status_name", [
    (AT_CENTROID, 3, "point at the centroid", "degenerate"),
    ([(1, 1)] * 5, 3, "all points equal", "degenerate"),
    ([(0, 0), (1, 2), (3, 2)], 3, "too few points", "too_few_points"),
])
def test_every_method_failing_is_a_table_not_an_error(tmp_path, points, degree, cause, status_name):
    path = _csv(tmp_path, points)
    status, out, err = run(["compare", str(path), "--degree", str(degree), "--format", "json"])
    assert status == 0, err
    data = json.loads(out)
    assert [m["cause"] for m in data["methods"]] == [cause] * 9
    assert {m["status"] for m in data["methods"]} == {status_name}
    assert all(r == [] for r in data["rankings"].values())
    assert all(a["methods_ranked"] == 0 for a in data["agreement"].values())
    status, out, err = run(["compare", str(path), "--degree", str(degree)])
    assert status == 0 and out.count(f"no curve ({cause}): ") == 9


# -- ranks where values are 0, huge or infinite -----------------------------------------------

_NEAR = [(0, 0), (1, 1), (1 + Fraction(1, 10**30), 1 + Fraction(1, 10**30)), (2, 0), (3, 1)]


def _same_value(a, b):
    """Equal, or nonzero finite and within 1e-12 relatively (the documented tie rule)."""
    if isinstance(a, int) or a == b:
        return a == b
    if not (mpmath.isfinite(a) and mpmath.isfinite(b)) or a == 0 or b == 0:
        return False
    return abs(a - b) <= mpmath.mpf(10) ** -12 * max(abs(a), abs(b))


@pytest.mark.parametrize("points,degree", [(_NEAR, 3), ([(0, 0), (1, 2), (3, 6), (4, 8), (6, 12)], 2),
                                           ([(0, 0), (1, 2), (3, 1), (4, 0), (5, 3)], 1)],
                         ids=["near-coincident", "collinear", "degree-1"])
def test_ranks_order_zero_huge_and_equal_values(points, degree):
    comparison = compare_methods(points, degree)
    for metric in METRICS:
        values = {m.number: m.value(metric.key) for m in comparison.methods}
        ranks = comparison.ranks[metric.key]
        for n, v in values.items():
            assert ranks[n] == 1 + sum(1 for w in values.values() if w < v and not _same_value(w, v)), (metric.key, n)
    if points is _NEAR:
        # the centripetal curves nearly stop between the two points 1e-30 apart: κ² ds
        # is about 1e30 there, finite (tests/test_quality_scale.py checks it against the reference)
        energies = {m.number: m.quality.bending_energy.value for m in comparison.methods}
        assert all(mpmath.isfinite(e) for e in energies.values())
        assert all(energies[n] > mpmath.mpf(10) ** 29 for n in (3, 6, 9))
        assert all(energies[n] < 1000 for n in (1, 2, 4, 5, 7, 8))
    else:  # some methods run along the polygon: exact zeros, tied first
        zeros = [n for n, m in enumerate(comparison.methods, 1) if m.quality.arc_length_excess.value == 0]
        assert zeros and {comparison.ranks["arc_length_excess"][n] for n in zeros} == {1}
