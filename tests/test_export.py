"""symnurbs.io.export and ``symnurbs export`` (issue 14), against the real client
of every format (see tests/export_clients.py): rhino3dm reads the 3dm, ezdxf the
DXF, geomdl its JSON, cc compiles the C, node runs the ES module, Python imports
the NumPy module, glslangValidator checks the GLSL.  Every evaluation is compared
with the certified value of C(u) at the very double u (``Real.enclosure``), within
1e-12 of the data's size, on 2-D and 3-D data, all three parametrizations,
centroid and unit weights, and on 500 points."""

from __future__ import annotations

import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from fractions import Fraction
from functools import lru_cache

import pytest

import symnurbs
from symnurbs.cli import main
from symnurbs.construction import thesis
from symnurbs.errors import InputError, MissingDependencyError, UnsupportedCurveError
from symnurbs.io import export
from symnurbs.io.export import numbers

import export_clients as clients

DATA = {
    "2d": thesis.POINTS,
    "3d": ((0, 0, 0), (2, 1, 1), (3, 3, 2), (2, 5, 4), (0, 6, 5), (-2, 5, 7), (-3, 3, 8)),
}
CASES = [(data, param, weights) for data in DATA for param in ("uniform", "chord", "centripetal")
         for weights in ("centroid", "unit")]
EXTRA_CASES = [("2d", "uniform", "centroid", "average", 2), ("2d", "chord", "centroid", "centroid", 3),
               ("3d", "centripetal", "unit", "average", 4)]
TOLERANCE = 1e-12


@lru_cache(maxsize=None)
def make(data, param, weights, knots="uniform", degree=3):
    return symnurbs.interpolate(DATA[data], degree, parametrization=param, knots=knots, weights=weights)


def size(curve) -> float:
    return max(abs(float(c)) for q in curve.points for c in q)


def probes(curve) -> list[float]:
    """The doubles next to every h_i, to the knots, and between."""
    us = {numbers.double(h) for h in curve.parameters}
    us |= {numbers.double(u) for u in curve.knots}
    us |= {k / 13 for k in range(14)}
    return sorted(us)


@lru_cache(maxsize=None)
def certified(curve, u: float) -> tuple[Fraction, ...]:
    """C(u) at the exact double u: midpoints of enclosures narrower than 2^-100."""
    out = []
    for c in curve(Fraction(u)):
        box = c.enclosure(200)
        assert box.hi - box.lo <= Fraction(1, 2**100) * max(1, abs(box.lo))
        out.append((box.lo + box.hi) / 2)
    return tuple(out)


def assert_agrees(curve, us, points, what):
    scale = size(curve)
    assert len(points) == len(us), what
    worst = 0.0
    for u, p in zip(us, points):
        exact = certified(curve, u)
        assert len(p) == curve.dimension, what
        for x, e in zip(p, exact):
            worst = max(worst, abs(Fraction(x) - e) / scale)
    assert worst <= TOLERANCE, f"{what}: relative error {float(worst):.3g}"
    # C(h_i) = Q_i
    for i, h in enumerate(curve.parameters):
        u = numbers.double(h)
        p = points[us.index(u)]
        assert all(abs(x - float(q)) <= TOLERANCE * scale for x, q in zip(p, curve.points[i])), (what, i, p)


def _need(module):
    pytest.importorskip(module, reason=f"{module} is in the test extra")


@pytest.mark.parametrize("client", sorted(clients.EVALUATING_CLIENTS))
@pytest.mark.parametrize("case", CASES + EXTRA_CASES, ids=lambda c: "-".join(map(str, c)))
def test_client_evaluates_the_certified_curve(case, client, tmp_path):
    _need({"3dm": "rhino3dm", "dxf": "ezdxf", "geomdl": "geomdl", "scipy": "scipy", "python": "numpy"}.get(client, "sympy"))
    curve = make(*case)
    us = probes(curve)
    points = clients.EVALUATING_CLIENTS[client](curve, us, tmp_path)
    assert_agrees(curve, us, points, f"{client} on {case}")


# -- what the files hold ------------------------------------------------------

def test_3dm_holds_rhinos_knots_and_homogeneous_points(tmp_path):
    import rhino3dm

    curve = make("3d", "chord", "centroid")
    path = tmp_path / "c.3dm"
    path.write_bytes(export.export(curve, "3dm"))
    assert rhino3dm.File3dm.ReadArchiveVersion(str(path)) == 70  # Rhino 7 and later open it
    shape = rhino3dm.File3dm.Read(str(path)).Objects[0].Geometry
    n, p = len(curve.points) - 1, curve.degree
    assert shape.Order == p + 1 and len(shape.Points) == n + 1 and shape.IsRational
    assert len(shape.Knots) == (n + 1) + (p + 1) - 2  # Rhino drops the first and last knot
    assert list(shape.Knots) == numbers.knots(curve)[1:-1]
    for i, (h, w) in enumerate(zip(curve.homogeneous_control_points, curve.weights)):
        q = shape.Points[i]  # Point4d: (w·x, w·y, w·z, w)
        assert [q.X, q.Y, q.Z, q.W] == [float(c) for c in h] + [numbers.double(w)]
    ends = shape.PointAtStart, shape.PointAtEnd
    assert [ends[0].X, ends[0].Y, ends[0].Z] == [float(c) for c in curve.points[0]]
    assert [ends[1].X, ends[1].Y, ends[1].Z] == [float(c) for c in curve.points[-1]]


def test_dxf_holds_the_full_knot_vector_at_full_precision(tmp_path):
    curve = make("2d", "uniform", "centroid")  # knots 1/6, 1/3, ...: not decimal fractions
    spline = clients.read_dxf_spline(curve, tmp_path)
    knots = list(spline.knots)
    assert knots == numbers.knots(curve) and len(knots) == len(curve.points) + curve.degree + 1
    assert list(spline.weights) == numbers.weights(curve) and spline.closed is False
    assert spline.dxf.flags & spline.RATIONAL
    assert [list(p)[:2] for p in spline.control_points] == numbers.control_points(curve)
    assert all(list(p)[2] == 0 for p in spline.control_points)
    # ezdxf's construction_tool() rounds the knots to knot_tolerance (1e-10): that is
    # why the clients build their BSpline from the file's own knots
    rounded = list(spline.construction_tool().knots())
    assert rounded != knots and max(abs(a - b) for a, b in zip(rounded, knots)) > 1e-12


def test_dxf_of_unit_weights_is_a_plain_spline(tmp_path):
    spline = clients.read_dxf_spline(make("2d", "uniform", "unit"), tmp_path)
    assert not spline.dxf.flags & spline.RATIONAL and len(spline.weights) == 0


def test_geomdl_json_is_geomdls_own_format(tmp_path):
    from geomdl import NURBS, exchange

    curve = make("2d", "centripetal", "centroid")
    data = json.loads(export.export(curve, "geomdl"))
    shape = data["shape"]["data"][0]
    assert data["shape"]["type"] == "curve" and shape["degree"] == 3 and shape["rational"]
    assert shape["knotvector"] == numbers.knots(curve)
    assert shape["control_points"]["weights"] == numbers.weights(curve)
    direct = export.to_geomdl(curve)
    assert isinstance(direct, NURBS.Curve) and direct.ctrlptsw == numbers.homogeneous_points(curve)
    path = tmp_path / "direct.json"
    exchange.export_json(direct, str(path))
    assert json.loads(path.read_text()) == data


def test_scipy_holds_the_homogeneous_coordinates():
    import numpy as np
    from scipy.interpolate import BSpline

    curve = make("3d", "uniform", "centroid")
    f = export.to_scipy(curve)
    assert isinstance(f.homogeneous, BSpline) and f.homogeneous.k == 3
    assert f.homogeneous.c.tolist() == numbers.homogeneous_points(curve)
    assert f.homogeneous.t.tolist() == numbers.knots(curve)
    assert f(0.5).shape == (3,) and f([0.0, 1.0]).shape == (2, 3)
    assert f(1.0).tolist() == [float(c) for c in curve.points[-1]]
    with pytest.raises(symnurbs.errors.ParameterError, match="1.5"):
        f(np.array([0.5, 1.5]))


def test_c_returns_nonzero_outside_the_domain(tmp_path):
    program = clients.compiled_c(make("2d", "uniform", "centroid"), tmp_path)
    assert clients.run_c(program, ["-0.5", "1.0000000000000002", "nan", "-inf", "1", "0"])[:4] == ["outside"] * 4
    source = (tmp_path / "curve.c").read_text()
    assert "#define probe_DIMENSION 2" in source and "int probe_eval(double u, double *point)" in source


def test_js_throws_outside_the_domain(tmp_path):
    out = clients.run_js(make("3d", "chord", "unit"), [0.5], tmp_path)
    assert out["dimension"] == 3 and out["low"] == 0 and out["high"] == 1
    assert out["errors"] == ["RangeError"] * 3


def test_python_module_is_vectorised(tmp_path):
    import numpy as np

    curve = make("2d", "chord", "centroid")
    module = clients.python_module(curve, tmp_path)
    assert module.DIMENSION == 2 and module.evaluate(0.25).shape == (2,)
    us = np.linspace(0, 1, 1001)
    assert module.evaluate(us).shape == (1001, 2)
    shuffled = np.random.default_rng(1).permutation(us)
    assert np.array_equal(module.evaluate(shuffled), module.evaluate(us)[np.argsort(np.argsort(shuffled))])
    with pytest.raises(ValueError, match="-0.1"):
        module.evaluate([0.5, -0.1])
    assert "symnurbs" not in (tmp_path / "probe_curve.py").read_text().split('"""', 2)[2]


def need_glslang():
    """Skip (with the reason) where glslangValidator is missing; in CI, where
    .ci/run installs it, its absence is a failure instead."""
    if shutil.which("glslangValidator") is None:
        if os.environ.get("CI"):
            pytest.fail("glslangValidator is missing in CI: .ci/run should have installed glslang-tools")
        pytest.skip("glslangValidator is not installed (apt-get install glslang-tools; .ci/run installs it)")


@pytest.mark.parametrize("case", CASES + EXTRA_CASES, ids=lambda c: "-".join(map(str, c)))
def test_glsl_passes_glslangvalidator(case, tmp_path):
    need_glslang()
    curve = make(*case)
    assert clients.glsl_validate(curve, tmp_path) == []
    source = export.glsl_source(curve, "probe")
    assert f"vec{curve.dimension} probe_eval(float u)" in source


def test_glsl_validator_rejects_a_broken_shader(tmp_path):
    """The GLSL check can fail: a misspelt function is reported."""
    need_glslang()
    path = tmp_path / "bad.vert"
    path.write_text("#version 330 core\nvoid main() { gl_Position = vec4(probe_eval(0.5), 0.0, 1.0); }\n")
    assert subprocess.run(["glslangValidator", str(path)], capture_output=True).returncode != 0


@pytest.mark.parametrize("language", ["c", "js", "glsl", "python"])
def test_code_constants_read_back_as_the_same_doubles(language):
    """Every number literal in the generated code is one of the doubles of the span
    table (starts, coefficients, domain ends), and every one of those appears: the
    printers lose nothing.  Signs may be printed as subtraction, so magnitudes."""
    curve = make("2d", "centripetal", "centroid")
    data = numbers.spans(curve)
    expected = {abs(x) for x in (*data.starts, data.low, data.high)}
    expected |= {abs(c) for polys in data.polynomials for poly in polys for c in poly}
    source = export.export(curve, language, name="probe")
    body = "\n".join(line for line in source.splitlines()
                     if not line.lstrip().startswith(("//", "/*", "*", "#")))
    if language == "python":
        body = body.split('"""', 2)[2]
    literals = {float(x) for x in re.findall(r"(?<![\w.])[0-9]+\.[0-9]+(?:e[-+]?[0-9]+)?", body)}
    assert literals == expected
    assert len(expected) > 30


def test_svg_draws_curve_and_polygons():
    curve = make("2d", "uniform", "centroid")
    tree = ET.fromstring(export.svg_drawing(curve, polygons=True))
    ns = {"svg": "http://www.w3.org/2000/svg"}
    ids = {p.get("id"): p for p in tree.findall("svg:polyline", ns)}
    assert set(ids) == {"curve", "data-polygon", "control-polygon"}
    assert len(ids["data-polygon"].get("points").split()) == len(curve.points)
    assert len(ids["control-polygon"].get("points").split()) == len(curve.points)
    assert ids["curve"].get("stroke") == "#1a9641"  # the thesis's green for uniform parameters
    assert len(tree.findall("svg:circle", ns)) == 2 * len(curve.points)
    plain = ET.fromstring(export.svg_drawing(curve))
    assert [p.get("id") for p in plain.findall("svg:polyline", ns)] == ["curve"]


def test_svg_curve_passes_through_the_data_points():
    """The drawn points of the data and the curve's polyline share the image's
    coordinates: every data point lies on the polyline (within a pixel)."""
    curve = make("2d", "chord", "centroid")
    tree = ET.fromstring(export.svg_drawing(curve))
    ns = {"svg": "http://www.w3.org/2000/svg"}
    line = [tuple(map(float, p.split(","))) for p in tree.find("svg:polyline", ns).get("points").split()]
    for circle in tree.findall("svg:circle", ns):
        x, y = float(circle.get("cx")), float(circle.get("cy"))
        assert min(math.dist((x, y), p) for p in line) < 1.0


def test_csv_rows_are_the_certified_points():
    curve = make("3d", "chord", "centroid")
    lines = export.csv_samples(curve, 11).splitlines()
    assert lines[0] == "u,x,y,z" and len(lines) == 12
    for k, line in enumerate(lines[1:]):
        u, *point = line.split(",")
        assert float(u) == k / 10
        for x, c in zip(point, curve(Fraction(k, 10))):
            box = c.enclosure(200)
            assert float(x) == float(box.lo) == float(box.hi)  # correctly rounded
    assert lines[1].split(",")[1:] == [repr(float(c)) for c in curve.points[0]]


@pytest.mark.parametrize("points, degree", [
    (((0, 0), (1, 2), (3, 2), (4, 0)), 1),
    (((0, 0, 0, 0), (1, 2, 0, 1), (3, 1, 1, 2), (4, 0, 2, 2), (5, 1, 1, 0)), 3),
], ids=["degree-1", "4-D"])
def test_code_on_degree_1_and_4d(points, degree, tmp_path):
    """The code formats take any degree and dimension (GLSL up to vec4)."""
    curve = symnurbs.interpolate(points, degree, parametrization="chord")
    us = probes(curve)
    for client in ("c", "js", "python", "scipy", "geomdl"):
        folder = tmp_path / client
        folder.mkdir()
        assert_agrees(curve, us, clients.EVALUATING_CLIENTS[client](curve, us, folder), client)
    need_glslang()
    assert clients.glsl_validate(curve, tmp_path) == []


# -- 500 points ----------------------------------------------------------------

@pytest.mark.parametrize("weights", ["centroid"])
def test_500_points(weights, tmp_path):
    """One pass of four formats over a 500-point curve (C, Python, 3dm, DXF).

    Averaging knots: with the thesis's uniform knots and uniform parameters the
    500-point system is so ill-conditioned that the exact curve's control points
    reach 1e35 (the curve swings far from the data between the points), and no
    double-precision representation of it can be within 1e-12 of the data's size."""
    rng = random.Random(14)
    points, x, y = [], 0, 0
    for _ in range(500):
        x += rng.randint(1, 9)
        y += rng.randint(-20, 20)
        points.append((x, y))
    curve = symnurbs.interpolate(points, 3, knots="average", weights=weights)
    assert max(abs(float(c)) for p in curve.control_points for c in p) < 2 * size(curve)
    us = sorted({numbers.double(h) for h in curve.parameters[::25]} | {k / 7 for k in range(8)})
    for client in ("c", "python", "3dm", "dxf"):
        folder = tmp_path / client
        folder.mkdir()
        assert_agrees_subset(curve, us, clients.EVALUATING_CLIENTS[client](curve, us, folder), client)


def assert_agrees_subset(curve, us, points, what):
    scale = size(curve)
    for u, p in zip(us, points):
        for x, e in zip(p, certified(curve, u)):
            assert abs(Fraction(x) - e) <= TOLERANCE * scale, (what, u, p)


# -- independent reference -----------------------------------------------------

def test_numbers_match_the_independent_reference():
    """The doubles the files hold are the 50-digit reference's values, rounded."""
    import reference
    from mpmath import mp

    for case in [("2d", "chord", "centroid"), ("3d", "centripetal", "unit")]:
        curve = make(*case)
        ref = reference.reference_curve(DATA[case[0]], 3, case[1], "uniform", case[2])
        with mp.workdps(60):
            assert numbers.knots(curve) == [float(u) for u in ref["knots"]]
            assert numbers.weights(curve) == [float(w) for w in ref["weights"]]
            assert numbers.control_points(curve) == [[float(c) for c in p] for p in ref["control_points"]]


# -- errors ----------------------------------------------------------------------

def test_bad_input_names_the_value():
    curve = make("2d", "uniform", "centroid")
    with pytest.raises(InputError, match="'9lives'"):
        export.c_source(curve, "9lives")
    with pytest.raises(InputError, match="'double'"):
        export.export(curve, "c", name="double")
    with pytest.raises(InputError, match="'my layer'"):
        export.to_dxf(curve, "my layer")
    with pytest.raises(InputError, match="'a/b'"):
        export.rhino_file(curve, "a/b")
    with pytest.raises(InputError, match="'pdf'"):
        export.export(curve, "pdf")
    with pytest.raises(InputError, match="got 1"):
        export.csv_samples(curve, 1)
    with pytest.raises(UnsupportedCurveError, match="list"):
        export.to_geomdl([(0, 0), (1, 1)])
    four = symnurbs.interpolate([(0, 0, 0, 0), (1, 2, 0, 1), (3, 1, 1, 2), (4, 0, 2, 2)], 2)
    with pytest.raises(UnsupportedCurveError, match="4-D"):
        export.to_rhino(four)
    with pytest.raises(UnsupportedCurveError, match="4-D"):
        export.to_dxf(four)
    for error in (InputError, UnsupportedCurveError):
        assert issubclass(error, ValueError)


@pytest.mark.parametrize("module, extra, call", [
    ("rhino3dm", "cad", lambda c: export.to_rhino(c)),
    ("ezdxf", "cad", lambda c: export.to_dxf(c)),
    ("geomdl", "interop", lambda c: export.to_geomdl(c)),
    ("scipy", "interop", lambda c: export.to_scipy(c)),
])
def test_missing_dependency_names_the_extra(module, extra, call, monkeypatch):
    for name in list(sys.modules):
        if name == module or name.startswith(module + "."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, module, None)  # import module raises ImportError
    with pytest.raises(MissingDependencyError, match=rf"pip install 'symnurbs\[{extra}\]'") as info:
        call(make("2d", "uniform", "centroid"))
    assert module in str(info.value)


def test_cli_missing_dependency_exits_2(monkeypatch, capsys, tmp_path):
    monkeypatch.setitem(sys.modules, "rhino3dm", None)
    assert main(["export", "thesis", "--to", "3dm", "-o", str(tmp_path / "x.3dm")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symnurbs: error:") and "symnurbs[cad]" in err and "Traceback" not in err


# -- the command line ---------------------------------------------------------------

def run_cli(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "symnurbs", *args], capture_output=True, input=stdin)


def test_cli_writes_every_format(tmp_path):
    for name, fmt in export.FORMATS.items():
        out = tmp_path / f"curve{fmt.extension}"
        assert main(["export", "thesis", "--to", name, "-o", str(out), "--samples", "5"]) == 0
        data = out.read_bytes()
        assert len(data) > 60, name
        if name not in ("3dm", "dxf"):  # those two carry time stamps and handles
            assert data.decode() == export.export(thesis.curve(), name, samples=5), name
    assert (tmp_path / "curve.csv").read_text().count("\n") == 6


def test_cli_from_standard_input_with_options(tmp_path):
    result = run_cli("export", "-", "--to", "c", "--name", "arc", "--degree", "2", "--param", "centripetal",
                     "--knots", "average", "--weights", "unit", stdin=b"0 0\n1 2\n3 2\n4 0\n")
    assert result.returncode == 0, result.stderr
    text = result.stdout.decode()
    assert "int arc_eval(double u, double *point)" in text and "degree 2, 4 points" in text
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], 2, parametrization="centripetal",
                                 knots="average", weights="unit")
    assert text == export.c_source(curve, "arc")


def test_cli_3dm_to_standard_output_is_the_file(tmp_path):
    import rhino3dm

    result = run_cli("export", "thesis", "--to", "3dm", "--param", "chord")
    assert result.returncode == 0, result.stderr
    path = tmp_path / "out.3dm"
    path.write_bytes(result.stdout)
    shape = rhino3dm.File3dm.Read(str(path)).Objects[0].Geometry
    q = thesis.POINTS[4]
    h = numbers.double(thesis.curve("chord").parameters[4])
    p = shape.PointAt(h)
    assert abs(p.X - q[0]) < 1e-12 and abs(p.Y - q[1]) < 1e-12


@pytest.mark.parametrize("args, message", [
    (["--to", "c", "--name", "1x"], "name must be a letter"),
    (["--to", "js", "--name", "int"], "reserved word"),
    (["--to", "svg", "--degree", "9"], "degree 9 needs at least 10 points"),
])
def test_cli_bad_input_exits_2_without_traceback(args, message):
    result = run_cli("export", "thesis", *args)
    err = result.stderr.decode()
    assert result.returncode == 2 and err.startswith("symnurbs: error:") and message in err, err
    assert "Traceback" not in err


def test_cli_bad_options_exit_2():
    for args in (["--to", "pdf"], ["--to", "csv", "--samples", "1"], []):
        result = run_cli("export", "thesis", *args)
        assert result.returncode == 2 and b"Traceback" not in result.stderr


def test_cli_unwritable_output_exits_2(tmp_path):
    result = run_cli("export", "thesis", "--to", "c", "-o", str(tmp_path / "missing" / "x.c"))
    assert result.returncode == 2 and result.stderr.decode().startswith("symnurbs: error: cannot write")


def test_interpolate_accepts_thesis(capsys):
    assert main(["interpolate", "thesis", "--format", "json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["points"][0] == [{"exact": "1", "decimal": "1"}, {"exact": "2", "decimal": "2"}] or \
        [p["exact"] for p in out["points"][0]] == ["1", "2"]
    assert len(out["points"]) == len(thesis.POINTS)


# -- the Curve methods -----------------------------------------------------------

def test_curve_methods():
    assert set(export.METHODS) == {"to_geomdl", "to_scipy", "to_rhino", "to_dxf"}
    curve = make("2d", "uniform", "centroid")
    assert curve.to_geomdl().ctrlptsw == export.to_geomdl(curve).ctrlptsw
    assert list(curve.to_rhino().Knots) == list(export.to_rhino(curve).Knots)
    assert curve.to_scipy()(0.5).tolist() == export.to_scipy(curve)(0.5).tolist()
    assert list(curve.to_dxf().modelspace().query("SPLINE")[0].knots) == numbers.knots(curve)
