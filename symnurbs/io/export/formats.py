"""Every export format by name: :data:`FORMATS` and :func:`export`, which the
``symnurbs export`` command calls (through :func:`export_measured`, which also
returns what the export loses: :mod:`.accuracy`)."""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Callable

from ...errors import InputError, UnsupportedCurveError
from . import accuracy, code, drawing, libraries
from .accuracy import Accuracy

__all__ = ["Format", "FORMATS", "export", "export_measured", "AccuracyWarning"]


class AccuracyWarning(UserWarning):
    """An export whose floating-point evaluation is off by more than its tolerance."""


@dataclass(frozen=True)
class Format:
    name: str
    description: str
    extension: str
    binary: bool
    write: Callable[..., str | bytes]
    extra: str | None = None
    #: how its reader evaluates it: "code" (power or B-spline form, doubles), "power32"
    #: (GLSL), "bspline" (CAD files, geomdl: de Boor in doubles), None (samples, drawings)
    arithmetic: str | None = None


def _by_name(function):
    return lambda curve, name, samples, polygons: function(curve, name)


def _code(function):
    return lambda curve, name, samples, polygons, measured=None: function(curve, name, measured)


FORMATS: dict[str, Format] = {
    f.name: f
    for f in (
        Format("3dm", "Rhino 3dm file (rhino3dm File3dm)", ".3dm", True, _by_name(libraries.rhino_file), "cad",
               "bspline"),
        Format("dxf", "DXF drawing with one SPLINE entity (ezdxf)", ".dxf", False, _by_name(libraries.dxf_text), "cad",
               "bspline"),
        Format("geomdl", "geomdl's JSON exchange format", ".json", False,
               lambda curve, name, samples, polygons: libraries.geomdl_json(curve), "interop", "bspline"),
        Format("c", "self-contained C99 file: int NAME_eval(double u, double *point)", ".c", False,
               _code(code.c_source), None, "code"),
        Format("js", "ES module exporting evaluate(u)", ".mjs", False, _code(code.js_source), None, "code"),
        Format("glsl", "GLSL function vecD NAME_eval(float u)", ".glsl", False, _code(code.glsl_source), None, "power32"),
        Format("python", "Python module with a NumPy-vectorised evaluate(u)", ".py", False,
               _code(code.python_source), None, "code"),
        Format("svg", "SVG drawing (--polygons: data and control polygons)", ".svg", False,
               lambda curve, name, samples, polygons: drawing.svg_drawing(curve, polygons=polygons, name=name)),
        Format("csv", "samples u, x, y(, z) (--samples N)", ".csv", False,
               lambda curve, name, samples, polygons: drawing.csv_samples(curve, samples)),
    )
}


def export(curve, to: str, *, name: str = "curve", samples: int = 101, polygons: bool = False,
           strict: bool = False) -> str | bytes:
    """The curve in format ``to`` (a key of :data:`FORMATS`): text, or bytes for ``3dm``.
    ``name`` names the generated function or object (a C identifier);
    ``samples`` is the number of CSV rows, ``polygons`` adds the polygons to the SVG.
    An export whose measured error exceeds its tolerance (:mod:`.accuracy`) warns
    (:class:`AccuracyWarning`), or with ``strict`` raises :class:`UnsupportedCurveError`."""
    content, measured = export_measured(curve, to, name=name, samples=samples, polygons=polygons, strict=strict)
    if measured is not None and not measured.ok:
        warnings.warn(loss_message(to, measured), AccuracyWarning, stacklevel=2)
    return content


def export_measured(curve, to: str, *, name: str = "curve", samples: int = 101, polygons: bool = False,
                    strict: bool = False) -> tuple[str | bytes, Accuracy | None]:
    """(the export of :func:`export`, its measured :class:`~.accuracy.Accuracy`, or
    ``None`` for formats of certified samples and drawings)."""
    if to not in FORMATS:
        raise InputError(f"unknown export format {to!r}; choose one of {', '.join(FORMATS)}")
    form, name = FORMATS[to], code.check_name(name)
    measured = None
    if form.arithmetic == "code":
        measured = code.choose_form(code.numbers.checked_curve(curve))
    elif form.arithmetic is not None:
        measured = accuracy.measure(code.numbers.checked_curve(curve), form.arithmetic)
    if strict and measured is not None and not measured.ok:
        raise UnsupportedCurveError(loss_message(to, measured) + " (--strict)")
    if form.arithmetic in ("code", "power32"):
        return form.write(curve, name, samples, polygons, measured), measured
    return form.write(curve, name, samples, polygons), measured


def loss_message(to: str, measured: Accuracy) -> str:
    """Why an export is not to be trusted, and what to do."""
    return (f"the {to} export loses this curve: {measured.describe()}, more than {measured.tolerance:g} of it; "
            "the control points are far larger than the data (try chord or centripetal parameters with "
            "average knots, or a lower degree), or export --to csv for certified samples")
