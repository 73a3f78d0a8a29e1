"""The real clients of each export format, for tests/test_export.py: each reads or
runs what symnurbs wrote and evaluates the curve at a list of doubles u.

    client(curve, us, tmp_path) -> list of points (lists of floats)

Nothing here evaluates the curve itself: the file is read back by the library
that owns the format (rhino3dm, ezdxf, geomdl), compiled (cc), run (node) or
imported (Python), exactly as a user would.
"""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import sys
from pathlib import Path

from symnurbs.io import export


def rhino(curve, us, tmp_path: Path):
    """rhino3dm reads the .3dm back; ``PointAt(u)`` of its one curve object."""
    import rhino3dm

    path = tmp_path / "curve.3dm"
    path.write_bytes(export.export(curve, "3dm", name="probe"))
    model = rhino3dm.File3dm.Read(str(path))
    assert model is not None, "rhino3dm could not read the file"
    objects = list(model.Objects)
    assert len(objects) == 1 and objects[0].Attributes.Name == "probe"
    shape = objects[0].Geometry
    assert isinstance(shape, rhino3dm.NurbsCurve) and shape.IsValid
    points = []
    for u in us:
        p = shape.PointAt(u)
        points.append([p.X, p.Y, p.Z][: curve.dimension])
    if curve.dimension == 2:
        assert all(shape.PointAt(u).Z == 0 for u in us)
    return points


def read_dxf_spline(curve, tmp_path: Path):
    import ezdxf

    path = tmp_path / "curve.dxf"
    path.write_text(export.export(curve, "dxf", name="probe"), encoding="utf-8")
    document = ezdxf.readfile(str(path))
    splines = list(document.modelspace().query("SPLINE"))
    assert len(splines) == 1 and splines[0].dxf.layer == "probe"
    return splines[0]


def dxf(curve, us, tmp_path: Path):
    """ezdxf reads the DXF; ``ezdxf.math.BSpline`` from the file's own knots,
    weights and control points (not ``construction_tool()``, which rounds knots
    to ``knot_tolerance``, 1e-10 by default)."""
    from ezdxf.math import BSpline

    spline = read_dxf_spline(curve, tmp_path)
    weights = list(spline.weights) or None
    shape = BSpline(control_points=spline.control_points, order=spline.dxf.degree + 1,
                    knots=list(spline.knots), weights=weights)
    return [list(shape.point(u))[: curve.dimension] for u in us]


def geomdl(curve, us, tmp_path: Path):
    """geomdl's ``exchange.import_json`` reads the file; ``evaluate_single``."""
    from geomdl import exchange

    path = tmp_path / "curve.json"
    path.write_text(export.export(curve, "geomdl"), encoding="utf-8")
    shapes = exchange.import_json(str(path))
    assert len(shapes) == 1
    return [list(shapes[0].evaluate_single(u)) for u in us]


def scipy(curve, us, tmp_path: Path):
    """``to_scipy``: SciPy's own ``BSpline`` of the homogeneous coordinates."""
    import numpy as np

    return np.asarray(export.to_scipy(curve)(np.array(us))).tolist()


C_MAIN = r"""
#include <stdio.h>
#include <stdlib.h>
#include "curve.c"

int main(int argc, char **argv)
{
    double point[probe_DIMENSION];
    int i, k;
    for (i = 1; i < argc; i++) {
        double u = strtod(argv[i], NULL);
        if (probe_eval(u, point) != 0) {
            printf("outside\n");
            continue;
        }
        for (k = 0; k < probe_DIMENSION; k++) {
            printf(k ? " %.17g" : "%.17g", point[k]);
        }
        printf("\n");
    }
    return 0;
}
"""


def compiled_c(curve, tmp_path: Path) -> Path:
    (tmp_path / "curve.c").write_text(export.export(curve, "c", name="probe"), encoding="utf-8")
    (tmp_path / "main.c").write_text(C_MAIN, encoding="utf-8")
    program = tmp_path / "probe"
    result = subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2",
                             "-o", str(program), str(tmp_path / "main.c")],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return program


def run_c(program: Path, arguments) -> list[str]:
    result = subprocess.run([str(program), *arguments], capture_output=True, text=True, check=True)
    return result.stdout.splitlines()


def c(curve, us, tmp_path: Path):
    """The C99 file compiled with ``cc -std=c99 -Wall -Werror`` and run."""
    lines = run_c(compiled_c(curve, tmp_path), [repr(u) for u in us])
    return [[float(x) for x in line.split()] for line in lines]


JS_MAIN = """
import { evaluate, dimension, low, high } from './curve.mjs';
const us = JSON.parse(process.argv[2]);
const out = { dimension, low, high, points: us.map((u) => evaluate(u)), errors: [] };
for (const u of [low - 0.5, high + 0.5, NaN]) {
  try { evaluate(u); out.errors.push(null); } catch (e) { out.errors.push(e.constructor.name); }
}
console.log(JSON.stringify(out));
"""


def run_js(curve, us, tmp_path: Path) -> dict:
    (tmp_path / "curve.mjs").write_text(export.export(curve, "js", name="probe"), encoding="utf-8")
    (tmp_path / "main.mjs").write_text(JS_MAIN, encoding="utf-8")
    result = subprocess.run(["node", str(tmp_path / "main.mjs"), json.dumps(us)],
                            capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def js(curve, us, tmp_path: Path):
    """The ES module imported and run by node (JSON carries doubles exactly)."""
    return run_js(curve, us, tmp_path)["points"]


def python_module(curve, tmp_path: Path):
    path = tmp_path / "probe_curve.py"
    path.write_text(export.export(curve, "python", name="probe"), encoding="utf-8")
    spec = importlib.util.spec_from_file_location(f"probe_curve_{id(path)}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def python(curve, us, tmp_path: Path):
    """The generated module imported; its vectorised ``evaluate`` on the whole array."""
    import numpy as np

    return python_module(curve, tmp_path).evaluate(np.array(us)).tolist()


GLSL_STAGES = {
    "330 core (vertex)": ("#version 330 core\n", "vert", "gl_Position = vec4({use}, 1.0);"),
    "300 es (fragment)": ("#version 300 es\nprecision highp float;\nout vec4 colour;\n", "frag",
                          "colour = vec4({use}, 1.0);"),
}


def glsl_validate(curve, tmp_path: Path) -> list[str]:
    """glslangValidator on the function inside a vertex shader (GLSL 3.30) and a
    fragment shader (GLSL ES 3.00); returns the failures."""
    source = export.export(curve, "glsl", name="probe")
    d = curve.dimension
    use = {2: "probe_eval(0.25), 0.0", 3: "probe_eval(0.25)", 4: "probe_eval(0.25).xyz"}[d]
    failures = []
    for label, (head, stage, body) in GLSL_STAGES.items():
        path = tmp_path / f"probe.{stage}"
        path.write_text(head + source + "\nvoid main()\n{\n    " + body.format(use=use) + "\n}\n", encoding="utf-8")
        result = subprocess.run([shutil.which("glslangValidator"), str(path)], capture_output=True, text=True)
        if result.returncode != 0:
            failures.append(f"{label}: {result.stdout}{result.stderr}")
    return failures


EVALUATING_CLIENTS = {"3dm": rhino, "dxf": dxf, "geomdl": geomdl, "scipy": scipy, "c": c, "js": js, "python": python}

__all__ = ["EVALUATING_CLIENTS", "glsl_validate", "compiled_c", "run_c", "run_js", "python_module", "read_dxf_spline"]
del sys
