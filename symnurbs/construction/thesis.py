"""The worked example of the thesis, chapter 3: nine points, degree 3, uniform
knots, centroid weights, and the three parametrizations of chapter 2."""

from __future__ import annotations

from fractions import Fraction

from .build import interpolate

__all__ = ["POINTS", "DEGREE", "PARAMETRIZATIONS", "METHODS", "curve", "curves"]

#: Q_0..Q_8 of chapter 3 (the thesis prints 3,5 and 9,5 with decimal commas).
POINTS = tuple(
    (Fraction(x), Fraction(y))
    for x, y in [("1", "2"), ("3", "2"), ("5", "3.5"), ("4", "5"), ("7", "5"),
                 ("9.5", "3.5"), ("11", "4"), ("13", "3"), ("12", "2")]
)
DEGREE = 3
PARAMETRIZATIONS = ("uniform", "chord", "centripetal")

#: Table 2 of chapter 4: method number -> (knot vector, parametrization).
METHODS = {
    1: ("uniform", "uniform"), 2: ("uniform", "chord"), 3: ("uniform", "centripetal"),
    4: ("average", "uniform"), 5: ("average", "chord"), 6: ("average", "centripetal"),
    7: ("centroid", "uniform"), 8: ("centroid", "chord"), 9: ("centroid", "centripetal"),
}


def curve(parametrization: str = "uniform", knots: str = "uniform"):
    """The thesis curve for one parametrization and knot vector (centroid weights)."""
    return interpolate(POINTS, DEGREE, parametrization=parametrization, knots=knots, weights="centroid")


def curves():
    """The three curves of chapter 3 (uniform knots), by parametrization."""
    return {name: curve(name) for name in PARAMETRIZATIONS}
