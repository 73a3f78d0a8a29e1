"""Every value ``symnurbs explain`` prints is the curve's own: the last value of
every thesis id and the steps that have a counterpart in the curve (the rows of
system (5), N_{t,p}(h_r), the back substitution's Z_r = w_r·P_r, H, U, w), for
several methods; exact where the curve's value is exact (a rational entry is
never printed as a decimal such as ≈ 1.000); and the independent reference
(tests/reference.py, mpmath) agrees with them."""

from __future__ import annotations

import random
import re
from fractions import Fraction

import mpmath
import pytest
import sympy

from reference import reference_curve
from symnurbs.checking.explain import explain, pieces_of
from symnurbs.checking.quantities import Construction, quantity, quantity_ids
from symnurbs.construction import thesis
from symnurbs.kernel.real import Real

METHODS = {
    "uniform": {},
    "chord": {"parametrization": "chord"},
    "centripetal-average": {"parametrization": "centripetal", "knots": "average"},
    "unit": {"weights": "unit"},
    "average": {"knots": "average"},
}


def _construction(name: str) -> Construction:
    return Construction.thesis().evolve(**METHODS[name])


def _fraction(x) -> Fraction | None:
    """The rational value of a printed value, or None when it is not given as a rational."""
    if isinstance(x, Real):
        return x.fraction
    x = sympy.sympify(x)
    return Fraction(int(x.p), int(x.q)) if x.is_Rational else None


def _equal(mine, theirs: Real) -> bool:
    """The same number; the same rational exactly where the curve's value is rational."""
    if theirs.fraction is not None:
        if _fraction(mine) is not None:
            return _fraction(mine) == theirs.fraction
        if isinstance(mine, Real) and mine.exact is not None:
            return sympy.sympify(mine.exact).is_Rational and mine.exact == sympy.Rational(
                theirs.fraction.numerator, theirs.fraction.denominator)
        return False  # a rational value written as a decimal
    mine = mine if isinstance(mine, Real) else Real.from_expr(sympy.sympify(mine))
    box = (mine - theirs).enclosure(200)
    return box.contains_zero() and max(abs(box.lo), abs(box.hi)) < Fraction(1, 10**40)


_ROW = re.compile(r"row (\d+): h_")
_BACK = re.compile(r"back substitution: Z_(\d+) =")
_AT_H = re.compile(r"N_\{(\d+),(\d+)\}\(h_(\d+)\) =")


def _check_steps(derivation, curve, d: int | None) -> int:
    """Compare the steps that name a value of the curve; returns how many were compared."""
    count = 0
    for step in derivation.steps:
        if (m := _ROW.match(step.text)) and d is not None:
            r = int(m[1])
            lo = int(re.search(r"N_\{(\d+)\.\.", step.text)[1])
            for c, entry in enumerate(step.value[0], start=lo):
                assert _equal(entry, curve.basis_matrix[r][c]), (step.text, c)
                count += 1
        elif (m := _BACK.match(step.text)) and d is not None:
            r = int(m[1])
            assert _equal(step.value, curve.homogeneous_control_points[r][d]), step.text
            count += 1
        elif m := _AT_H.match(step.text):
            t, r = int(m[1]), int(m[3])
            assert _equal(step.value, curve.basis_matrix[r][t]), step.text
            count += 1
    return count


#: Ids of a method beyond the thesis example: (control points and coordinate functions, others), a fixed sample.
SAMPLES = {"chord": (None, 40), "average": (None, 20), "unit": (None, 40), "centripetal-average": (3, 12)}


def _ids(name: str, construction) -> list[str]:
    """Every id of the thesis example; for the other methods the control points and
    coordinate functions and a fixed sample of the rest (the test stays fast: on
    irrational knots every N_{i,k} is a polynomial in radicals)."""
    ids = quantity_ids(construction)
    if name == "uniform":
        return ids
    systems, others = SAMPLES[name]
    rng = random.Random(name)
    always = [i for i in ids if i.startswith(("P[", "x(u)", "y(u)"))]
    if systems is not None:
        always = rng.sample(always, systems)
    return always + rng.sample([i for i in ids if i not in always and not i.startswith(("P[", "x(u)", "y(u)"))], others)


@pytest.mark.parametrize("name", sorted(METHODS))
def test_every_thesis_id_prints_the_curves_values(name):
    construction = _construction(name)
    curve = construction.curve()
    compared = 0
    for qid in _ids(name, construction):
        derivation = explain(qid, construction)
        q = quantity(qid, construction)
        if q.kind == "function":
            for mine, theirs in zip(pieces_of(derivation), q.pieces, strict=True):
                for part, exact in (("num", theirs.numerator), ("den", theirs.denominator)):
                    if mine.numerator == 0:
                        assert all(c.fraction == 0 for c in theirs.numerator)
                        break
                    ours = list(mine.coefficients(part)) + [0] * len(exact)
                    assert all(_equal(a, b) for a, b in zip(ours, exact)), (qid, part)
        else:
            assert _equal(derivation.value, q.value), qid
        axis = re.search(r"\.(x|y)$", qid) or re.match(r"([xy])\(u\)", qid)
        compared += _check_steps(derivation, curve, "xy".index(axis[1]) if axis and qid[0] in "Px" else None)
    assert compared > 50


def test_chord_ends_are_exact():
    """N_{0,3}(h_0) = N_{8,3}(h_8) = 1 and the zeros beside them are exact on chord
    parameters (the curve's values), not decimals ≈ 1.000."""
    text = explain("P[chord][2].x").text()
    assert "N_{0..3,3}(h_0) = [1, 0, 0, 0]" in text
    assert "N_{5..8,3}(h_8) = [0, 0, 0, 1]" in text
    assert "1.00000000000000" not in text
    assert "h_8) = [216u^3 - 540u^2 + 450u - 125] at u = 1 = 1\n" in explain("matrix[chord][8][8]").text() + "\n"


@pytest.mark.parametrize("name", ["uniform", "chord"])
def test_explain_agrees_with_the_reference(name):
    construction = _construction(name)
    options = {"parametrization": "uniform", "knots": "uniform", "weights": "centroid", **METHODS[name]}
    ref = reference_curve(thesis.POINTS, 3, options["parametrization"], options["knots"], options["weights"], dps=30)
    tolerance = mpmath.mpf(10) ** -25

    def close(value, expected) -> bool:
        mine = value if isinstance(value, Real) else Real.from_expr(sympy.sympify(value))
        with mpmath.workdps(50):
            return abs(mpmath.mpf(mine.decimal(35)) - expected) <= tolerance * max(1, abs(expected))

    for i in range(9):
        assert close(explain(f"H[{i}]", construction).value, ref["parameters"][i])
        assert close(explain(f"w[{i}]", construction).value, ref["weights"][i])
        for d, axis in enumerate("xy"):
            assert close(explain(f"P[{i}].{axis}", construction).value, ref["control_points"][i][d])
    for i in range(13):
        assert close(explain(f"U[{i}]", construction).value, ref["knots"][i])
    for s, piece in list(enumerate(ref["coordinates"]))[::3]:
        for k in range(4):
            assert close(explain(f"x(u)@{s}.u^{k}", construction).value, piece["numerators"][0][k])
            assert close(explain(f"y(u)@{s}.den.u^{k}", construction).value, piece["denominator"][k])
