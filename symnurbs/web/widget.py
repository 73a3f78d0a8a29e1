"""``symnurbs.explore(points_or_curve)``: the explorer as a Jupyter widget (anywidget).

Data points are dragged in the widget's plot; each move sends the widget's ``input``
(the body of ``/api/curve``) to Python, which builds the curve with the library, in
the kernel, and sends back ``result`` (the JSON of ``interpolate --format json``).
``explorer.curve`` and ``explorer.points`` are the current exact state, in Python:

>>> import symnurbs
>>> explorer = symnurbs.explore([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
>>> explorer.input = {**explorer.input, "points": [["0", "0"], ["1", "3"], ["3", "2"], ["4", "0"]]}
>>> explorer.points[1], [c.exact for c in explorer.curve.control_points[1]]
((1, 3), [1/4, 63/16])
"""

from __future__ import annotations

import json
from pathlib import Path

from ..construction.build import interpolate
from ..construction.curve import Curve
from ..errors import MissingDependencyError, SymnurbsError
from ..io.json_contract import curve_to_dict
from .requests import curve_input, field_of, read_body

__all__ = ["explore"]

STATIC = Path(__file__).parent / "static"
_METHODS = {"parametrization": ("uniform", "chord", "centripetal"), "knots": ("uniform", "average", "centroid"),
            "weights": ("centroid", "unit")}


def _input_of(points_or_curve, degree, parametrization, knots, weights) -> dict:
    if isinstance(points_or_curve, Curve):
        curve = points_or_curve
        explicit = lambda values: [str(v) for v in values]  # noqa: E731
        return {"points": [[str(c) for c in q] for q in curve.points], "degree": curve.degree,
                "parametrization": curve.parametrization if curve.parametrization in _METHODS["parametrization"]
                else "uniform",
                "knots": curve.knot_vector if curve.knot_vector in _METHODS["knots"] else explicit(curve.knots),
                "weights": curve.weighting if curve.weighting in _METHODS["weights"] else explicit(curve.weights)}
    points = [[str(c) for c in q] for q in points_or_curve]
    return {"points": points, "degree": degree, "parametrization": parametrization,
            "knots": knots if isinstance(knots, str) else [str(u) for u in knots],
            "weights": weights if isinstance(weights, str) else [str(w) for w in weights]}


def explore(points_or_curve, degree: int = 3, parametrization: str = "uniform", knots="uniform", weights="centroid"):
    """An explorer widget on points (or a curve's points and methods); drag the points
    in it, then read ``.points`` and ``.curve``.  Needs anywidget (extra ``notebooks``)."""
    try:
        import anywidget
        import traitlets
    except ImportError:
        raise MissingDependencyError("symnurbs.explore needs anywidget: pip install 'symnurbs[notebooks]'") from None

    class Explorer(anywidget.AnyWidget):
        """The explorer widget: ``input`` (synced both ways), ``result``, ``error``."""

        _esm = (STATIC / "geometry.js").read_text(encoding="utf-8") + "\n" + \
            (STATIC / "widget.js").read_text(encoding="utf-8")
        input = traitlets.Dict().tag(sync=True)
        result = traitlets.Dict().tag(sync=True)
        error = traitlets.Dict().tag(sync=True)

        def __init__(self, start: dict):
            super().__init__()
            self._curve = None
            self.observe(self._recompute, names="input")
            self.input = start
            if self._curve is None:  # bad starting data: the library's error, at once
                raise SymnurbsError(self.error["message"]) if not self.error else \
                    _error_class(self.error["error"])(self.error["message"])

        def _recompute(self, change) -> None:
            try:  # the page's strict reading: the front end's numbers as their text
                args = curve_input(read_body(json.dumps(change["new"]).encode("utf-8")))
                curve = interpolate(args["points"], args["degree"], parametrization=args["parametrization"],
                                    knots=args["knots"], weights=args["weights"])
                self.result = curve_to_dict(curve, 15)
            except SymnurbsError as error:
                self.error = {"error": type(error).__name__, "message": str(error),
                              "field": field_of(type(error).__name__)}
                return
            self._curve, self.error = curve, {}

        @property
        def curve(self) -> Curve:
            """The curve of the points as they are now (the library's :class:`Curve`)."""
            return self._curve

        @property
        def points(self) -> tuple:
            """The data points as they are now, exact."""
            return tuple(tuple(q) for q in self._curve.points)

    return Explorer(_input_of(points_or_curve, degree, parametrization, knots, weights))


def _error_class(name: str):
    from .. import errors

    return getattr(errors, name, SymnurbsError)
