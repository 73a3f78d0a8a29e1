"""Every export format by name: :data:`FORMATS` and :func:`export`, which the
``symnurbs export`` command calls."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ...errors import InputError
from . import code, drawing, libraries

__all__ = ["Format", "FORMATS", "export"]


@dataclass(frozen=True)
class Format:
    name: str
    description: str
    extension: str
    binary: bool
    write: Callable[..., str | bytes]
    extra: str | None = None


def _by_name(function):
    return lambda curve, name, samples, polygons: function(curve, name)


FORMATS: dict[str, Format] = {
    f.name: f
    for f in (
        Format("3dm", "Rhino 3dm file (rhino3dm File3dm)", ".3dm", True, _by_name(libraries.rhino_file), "cad"),
        Format("dxf", "DXF drawing with one SPLINE entity (ezdxf)", ".dxf", False, _by_name(libraries.dxf_text), "cad"),
        Format("geomdl", "geomdl's JSON exchange format", ".json", False,
               lambda curve, name, samples, polygons: libraries.geomdl_json(curve), "interop"),
        Format("c", "self-contained C99 file: int NAME_eval(double u, double *point)", ".c", False, _by_name(code.c_source)),
        Format("js", "ES module exporting evaluate(u)", ".mjs", False, _by_name(code.js_source)),
        Format("glsl", "GLSL function vecD NAME_eval(float u)", ".glsl", False, _by_name(code.glsl_source)),
        Format("python", "Python module with a NumPy-vectorised evaluate(u)", ".py", False, _by_name(code.python_source)),
        Format("svg", "SVG drawing (--polygons: data and control polygons)", ".svg", False,
               lambda curve, name, samples, polygons: drawing.svg_drawing(curve, polygons=polygons, name=name)),
        Format("csv", "samples u, x, y(, z) (--samples N)", ".csv", False,
               lambda curve, name, samples, polygons: drawing.csv_samples(curve, samples)),
    )
}


def export(curve, to: str, *, name: str = "curve", samples: int = 101, polygons: bool = False) -> str | bytes:
    """The curve in format ``to`` (a key of :data:`FORMATS`): text, or bytes for ``3dm``.
    ``name`` names the generated function or object (a C identifier);
    ``samples`` is the number of CSV rows, ``polygons`` adds the polygons to the SVG."""
    if to not in FORMATS:
        raise InputError(f"unknown export format {to!r}; choose one of {', '.join(FORMATS)}")
    return FORMATS[to].write(curve, code.check_name(name), samples, polygons)
