"""A curve as another library's object: geomdl, SciPy, rhino3dm (Rhino's 3dm) and
ezdxf (DXF).  Every number is the correctly rounded double of the exact one (see
:mod:`symnurbs.io.export.numbers`); each library is imported only when called.

* :func:`to_geomdl` -- ``geomdl.NURBS.Curve``: full knot vector, weighted control
  points (w·P, w);                                           extra ``interop``
* :func:`to_scipy` -- :class:`RationalBSpline`, a SciPy ``BSpline`` of the
  homogeneous coordinates (w·P, w) and the division;          extra ``interop``
* :func:`to_rhino` -- ``rhino3dm.NurbsCurve``: Rhino's knot convention (the first
  and last knot dropped, pointCount + order - 2 knots) and homogeneous
  ``Point4d`` (w·x, w·y, w·z, w);                                   extra ``cad``
* :func:`to_dxf` -- an ezdxf document with one SPLINE entity: full knot vector,
  Euclidean control points, separate weights;                       extra ``cad``
"""

from __future__ import annotations

import os
import tempfile

from ...errors import ParameterError
from . import numbers
from .code import check_name

__all__ = ["to_geomdl", "to_scipy", "to_rhino", "to_dxf", "RationalBSpline",
           "geomdl_json", "rhino_file", "dxf_text", "RHINO_ARCHIVE_VERSION"]


def to_geomdl(curve):
    """The curve as a ``geomdl.NURBS.Curve`` (rational, full clamped knot vector)."""
    curve = numbers.checked_curve(curve)
    NURBS = numbers.require("geomdl.NURBS", "interop", "to_geomdl")
    result = NURBS.Curve()
    result.degree = curve.degree
    result.ctrlptsw = numbers.homogeneous_points(curve)
    result.knotvector = numbers.knots(curve)
    return result


def geomdl_json(curve) -> str:
    """The curve in geomdl's JSON exchange format, written by
    ``geomdl.exchange.export_json`` (read it with ``geomdl.exchange.import_json``)."""
    shape = to_geomdl(curve)
    exchange = numbers.require("geomdl.exchange", "interop", "the geomdl format")
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "curve.json")
        exchange.export_json(shape, path)
        with open(path, encoding="utf-8") as stream:
            return stream.read()


class RationalBSpline:
    """C(u) = (w·P)(u) / w(u): ``homogeneous`` is a SciPy ``BSpline`` whose
    coefficients are the rows (w_i·P_i, w_i); calling divides by the last column.
    An array of u gives shape ``(len(u), dimension)``, a scalar ``(dimension,)``;
    u outside [u_0, u_m] raises :class:`~symnurbs.errors.ParameterError`."""

    def __init__(self, homogeneous, dimension: int):
        self.homogeneous = homogeneous
        self.dimension = dimension
        k = homogeneous.k
        self.low, self.high = float(homogeneous.t[k]), float(homogeneous.t[-k - 1])

    def __call__(self, u):
        import numpy as np

        u = np.asarray(u, dtype=float)
        flat = np.atleast_1d(u).ravel()
        outside = ~((flat >= self.low) & (flat <= self.high))
        if outside.any():
            raise ParameterError(f"u must lie in [{self.low}, {self.high}], got {flat[outside][0]!r}")
        h = self.homogeneous(u)
        return h[..., : self.dimension] / h[..., self.dimension :]

    def __repr__(self) -> str:
        return f"RationalBSpline(degree={self.homogeneous.k}, dimension={self.dimension}, points={len(self.homogeneous.c)})"


def to_scipy(curve) -> RationalBSpline:
    """The curve as a SciPy ``BSpline`` of its homogeneous coordinates with the
    division, in one callable (:class:`RationalBSpline`)."""
    curve = numbers.checked_curve(curve)
    interpolate = numbers.require("scipy.interpolate", "interop", "to_scipy")
    np = numbers.require("numpy", "interop", "to_scipy")
    spline = interpolate.BSpline(
        np.array(numbers.knots(curve)), np.array(numbers.homogeneous_points(curve)), curve.degree, extrapolate=False
    )
    return RationalBSpline(spline, curve.dimension)


def to_rhino(curve):
    """The curve as a ``rhino3dm.NurbsCurve`` of dimension 3 (planar data at z = 0),
    rational, order p + 1, with Rhino's knots u_1, ..., u_{m-1} and homogeneous
    control points ``Point4d(w·x, w·y, w·z, w)``."""
    curve = numbers.checked_curve(curve, max_dimension=3, target="Rhino's 3dm")
    rhino3dm = numbers.require("rhino3dm", "cad", "to_rhino")
    count, order = len(curve.points), curve.degree + 1
    result = rhino3dm.NurbsCurve(3, True, order, count)
    for i, h in enumerate(numbers.homogeneous_points(curve)):
        x = h[:-1] + [0.0] * (4 - len(h))
        result.Points[i] = rhino3dm.Point4d(x[0], x[1], x[2], h[-1])
    knots = numbers.knots(curve)[1:-1]  # Rhino stores pointCount + order - 2 knots
    assert len(result.Knots) == len(knots)
    for i, u in enumerate(knots):  # a new curve's knots are uninitialised: set every one
        result.Knots[i] = u
    return result


#: The 3dm archive version written: Rhino 7 and every later Rhino open it.
RHINO_ARCHIVE_VERSION = 7


def rhino_file(curve, name: str = "curve") -> bytes:
    """A Rhino 3dm file (``rhino3dm.File3dm``, archive version 7) holding the curve
    as one object named ``name``."""
    name = check_name(name)
    rhino3dm = numbers.require("rhino3dm", "cad", "the 3dm format")
    shape = to_rhino(curve)
    model = rhino3dm.File3dm()
    attributes = rhino3dm.ObjectAttributes()
    attributes.Name = name
    model.Objects.AddCurve(shape, attributes)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "curve.3dm")
        if not model.Write(path, RHINO_ARCHIVE_VERSION):
            raise OSError(f"rhino3dm could not write {path}")
        with open(path, "rb") as stream:
            return stream.read()


def to_dxf(curve, name: str = "curve"):
    """An ezdxf document whose modelspace holds the curve as one SPLINE entity (on
    layer ``name``): degree p, the full knot vector u_0, ..., u_m, Euclidean control
    points (planar data at z = 0) and, when a weight differs from 1, the rational
    flag and the weights.  ezdxf writes every double at full precision (its
    shortest round-trip repr)."""
    curve = numbers.checked_curve(curve, max_dimension=3, target="DXF")
    name = check_name(name)
    ezdxf = numbers.require("ezdxf", "cad", "to_dxf")
    document = ezdxf.new("R2010")
    document.layers.add(name)
    points = [tuple(p) + (0.0,) * (3 - len(p)) for p in numbers.control_points(curve)]
    attributes = {"layer": name}
    space = document.modelspace()
    if numbers.is_weighted(curve):
        space.add_rational_spline(points, numbers.weights(curve), curve.degree, numbers.knots(curve), dxfattribs=attributes)
    else:
        space.add_open_spline(points, curve.degree, numbers.knots(curve), dxfattribs=attributes)
    return document


def dxf_text(curve, name: str = "curve") -> str:
    """The DXF file of :func:`to_dxf` as text."""
    import io

    stream = io.StringIO()
    to_dxf(curve, name).write(stream)
    return stream.getvalue()
