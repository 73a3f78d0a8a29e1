"""A curve for use elsewhere: other libraries' curve objects, CAD files, source
code and drawings.

* :mod:`~symnurbs.io.export.libraries` -- :func:`to_geomdl`, :func:`to_scipy`,
  :func:`to_rhino`, :func:`to_dxf` (the optional dependencies are imported only
  when called; extras ``interop`` = geomdl, SciPy and ``cad`` = rhino3dm, ezdxf);
* :mod:`~symnurbs.io.export.code` -- C99, ES module, GLSL and NumPy source printed
  by SymPy's code printers from the exact per-span rational functions;
* :mod:`~symnurbs.io.export.drawing` -- SVG drawings and CSV samples;
* :mod:`~symnurbs.io.export.numbers` -- the correctly rounded doubles all of them write;
* :mod:`~symnurbs.io.export.formats` -- every format by name, :func:`export`.

On import it registers ``to_geomdl``, ``to_scipy``, ``to_rhino`` and ``to_dxf`` as
methods of :class:`~symnurbs.Curve` through ``symnurbs.construction.curve.register_export``
when the construction layer offers that hook.
"""

from ...construction.curve import register_export
from .code import c_source, glsl_source, js_source, python_source
from .drawing import csv_samples, svg_drawing
from .formats import FORMATS, export
from .libraries import (
    RationalBSpline,
    dxf_text,
    geomdl_json,
    rhino_file,
    to_dxf,
    to_geomdl,
    to_rhino,
    to_scipy,
)

__all__ = [
    "to_geomdl", "to_scipy", "to_rhino", "to_dxf", "RationalBSpline",
    "geomdl_json", "rhino_file", "dxf_text",
    "c_source", "js_source", "glsl_source", "python_source",
    "svg_drawing", "csv_samples", "FORMATS", "export", "METHODS",
]

#: The Curve methods this package provides: ``curve.NAME(*args)`` is ``NAME(curve, *args)``.
METHODS = {"to_geomdl": to_geomdl, "to_scipy": to_scipy, "to_rhino": to_rhino, "to_dxf": to_dxf}

for _name, _function in METHODS.items():
    register_export(_name, _function)
