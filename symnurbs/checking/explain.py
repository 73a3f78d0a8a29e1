"""Derivations step by step: how a quantity of :mod:`symnurbs.verify` comes out of
the thesis's definitions.

:func:`explain` takes an id of ``symnurbs check --list`` (``H[chord][3]``,
``U[5]``, ``w[2]``, ``N[4,2]@[1/3,1/2]``, ``R[2,3]@1``, ``matrix[4][6]``,
``P[1].y``, ``x(u)@[0,1/6]``, ...) and returns a :class:`Derivation`: the
definitions applied one step at a time, every step with its exact value (a
certified decimal beside it where the value is irrational), the last step's value
being the value ``symnurbs check ID`` holds.  A derivation renders as text,
Markdown, LaTeX (a fragment for any amsmath document) and JSON, and in Jupyter.

The steps are written by :mod:`~symnurbs.checking.steps` and derived by
:mod:`~symnurbs.checking.derive_data`, :mod:`~symnurbs.checking.derive_basis` and
:mod:`~symnurbs.checking.derive_system`, which this module dispatches to (the
imports run one way: steps <- derive_* <- explain).

>>> d = explain("U[4]")
>>> d.steps[-1].text
'u_4 = 1/6'
>>> d.value
1/6
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any, Sequence

import sympy

from ..errors import InputError, QuantityError
from ..kernel.notation import SHORT, latex_value, value_text
from . import derive_basis, derive_data, derive_system
from .quantities import Construction, name_of, quantity
from .steps import (DIGITS, EXACT_LIMIT, JSON_EXACT_LIMIT, PieceValue, Step, number_json, poly_latex, poly_text,
                    relation, show, show_latex, value_json)

__all__ = ["Step", "Derivation", "PieceValue", "explain", "FORMATS", "number_json", "show", "show_latex",
           "poly_text", "poly_latex", "relation", "pieces_of", "DIGITS", "EXACT_LIMIT", "JSON_EXACT_LIMIT"]

#: The output formats of :meth:`Derivation.render`.
FORMATS = ("text", "markdown", "latex", "json")


# -- derivations -----------------------------------------------------------------------


@dataclass(frozen=True)
class Derivation:
    """A quantity derived from the definitions: its id, what it is, its value
    (the value of the last step) and the steps."""

    id: str
    quantity: str
    value: Any
    steps: tuple[Step, ...]
    #: the value's exact form as the construction writes it (``interpolate --exact``),
    #: where the steps' own form is too long to show and this one is short
    exact: str | None = None

    def to_dict(self) -> dict:
        value = value_json(self.value)
        if not isinstance(value, dict):
            value = {"exact": None, "decimal": None, "items": value}
        if self.exact is not None and value.get("exact") is None:
            value = {**value, "exact": self.exact}
        return {"id": self.id, "quantity": self.quantity, "value": value, "steps": [s.to_dict() for s in self.steps]}

    def text(self) -> str:
        lines = [f"{self.id}: {self.quantity}"]
        lines += [f"  {j}. {s.text}" for j, s in enumerate(self.steps, start=1)]
        lines.append(f"  value: {self.value_text()}")
        return "\n".join(lines)

    def value_text(self) -> str:
        """The value in the notation: exact (the construction's form where the
        steps' is too long), its decimal beside it where it is irrational."""
        shown = show(self.value)
        if self.exact is not None and shown.startswith("≈"):
            return value_text(self.exact, shown[1:].strip())
        return shown

    def markdown(self) -> str:
        """Each step as its words (the text before the formula) and its formula
        in LaTeX, for Jupyter; :meth:`text` has the formulas in plain text."""
        lines = [f"**{self.id}**: {self.quantity}", ""]
        for j, s in enumerate(self.steps, start=1):
            words = _words(s.text)
            lines.append(f"{j}. {words + ':  ' if words else ''}$\\displaystyle {s.latex}$")
        value = show_latex(self.value)
        if self.exact is not None and value.startswith(r"\approx") and len(self.exact) <= SHORT:
            value = latex_value(sympy.latex(sympy.sympify(self.exact)), value.split(" ", 1)[1])
        lines += ["", f"**value**: $\\displaystyle {value}$"]
        return "\n".join(lines)

    def latex(self) -> str:
        """A fragment for any document with amsmath: an ``enumerate`` of the steps,
        each with its formula in display math."""
        lines = [rf"\noindent\textbf{{{_latex_text(self.id)}}}: {_latex_text(self.quantity)}", r"\begin{enumerate}"]
        for s in self.steps:
            lines.append(rf"\item {_latex_text(_words(s.text))}")
            lines.append(rf"\[ {s.latex} \]")
        lines.append(r"\end{enumerate}")
        return "\n".join(lines)

    def render(self, format: str = "text") -> str:
        if format == "text":
            return self.text()
        if format == "markdown":
            return self.markdown()
        if format == "latex":
            return self.latex()
        if format == "json":
            return json.dumps(self.to_dict(), indent=1, ensure_ascii=False)
        raise InputError(f"unknown format {format!r}; expected one of {', '.join(FORMATS)}")

    def __str__(self) -> str:
        return self.text()

    def _repr_markdown_(self) -> str:
        return self.markdown()


def _words(text: str) -> str:
    """The words of a step without its formula, for prose beside the formula: the
    text before its first ``': '``, or before ``' = '`` when that holds a word
    (``partial sum S_1``, not a bare ``h_3``); else empty."""
    head, sep, _ = text.partition(": ")
    if sep:
        return head
    head, sep, _ = text.partition(" = ")
    if sep and len(head) <= 100 and re.search(r"[a-z]{3}", re.sub(r"[A-Za-z]+_[^ ]*", "", head)):
        return head
    return ""


_LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                  "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
_UNICODE = {"⟨": r"$\langle$", "⟩": r"$\rangle$", "Σ": r"$\Sigma$", "≈": r"$\approx$", "·": r"$\cdot$",
            "−": "-", "…": r"\dots{}", "←": r"$\leftarrow$", "≤": r"$\le$", "≥": r"$\ge$", "√": r"$\surd$",
            "–": "--", "≠": r"$\ne$", "∈": r"$\in$", "²": r"$^2$", "|": r"$|$", "<": r"$<$", ">": r"$>$"}


def _latex_text(text: str) -> str:
    out = []
    for ch in text:
        out.append(_LATEX_SPECIAL.get(ch) or _UNICODE.get(ch) or (ch if ord(ch) < 128 else "?"))
    return "".join(out)


# -- dispatch --------------------------------------------------------------------------


def explain(qid: str, construction: Construction | None = None, *, data=None, degree: int = 3,
            parametrization="uniform", knots="uniform", weights="centroid") -> Derivation:
    """The derivation of the quantity ``qid`` of ``construction`` (default: the
    thesis example, or ``Construction.of(data, degree, ...)`` when ``data`` is
    given).

    >>> explain("T.x").steps[0].text.startswith("T.x = (1/9)")
    True
    """
    if construction is None:
        if data is not None:
            construction = Construction.of(data, degree, parametrization, knots, weights)
        else:
            construction = Construction.thesis()
    if not isinstance(qid, str):
        raise QuantityError(f"a quantity id must be text such as 'N[4,2]@[1/3,1/2]', got {qid!r}")
    q = quantity(qid, construction)  # validates the id, with check's messages
    name, _ = name_of(qid)
    steps, value = {
        "Q": derive_data.point, "H": derive_data.parameter, "U": derive_data.knot, "T": derive_data.centroid,
        "w": derive_data.weight, "N": derive_basis.basis, "R": derive_basis.rational, "matrix": derive_basis.matrix,
        "P": derive_system.control_point, "x(u)": derive_system.coordinate,
    }[name](qid, construction)
    return Derivation(q.id, q.description, value, tuple(steps), _canonical_exact(q, construction))


def _canonical_exact(q, construction: Construction) -> str | None:
    """The construction's own exact text of an irrational number (``interpolate
    --exact``), when short and cheap to build (:meth:`Quantity.short_exact`)."""
    if q.value is None or q.value.fraction is not None:
        return None
    return q.short_exact(len(construction.points))


def pieces_of(derivation: Derivation) -> Sequence[PieceValue]:
    """The pieces of a function's derivation (empty for a number)."""
    value = derivation.value
    if isinstance(value, PieceValue):
        return (value,)
    if isinstance(value, tuple) and value and all(isinstance(v, PieceValue) for v in value):
        return value
    return ()
