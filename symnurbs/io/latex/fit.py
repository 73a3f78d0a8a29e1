"""Formulas fitted to the page: every number typeset in full while the formula fits,
else numbers named from ever smaller widths and defined below ("where …")."""

from __future__ import annotations

import math
from typing import Callable, Sequence

from .layout import LINE, Constants, width
from .typeset import Writer

__all__ = ["LIMITS", "Fitted", "fit_all", "where", "fit_vector", "rows_of"]

#: The widths (pt) from which numbers are named, tried in turn until a formula fits.
LIMITS = (math.inf, 150.0, 70.0, 35.0)


class Fitted:
    """Formulas fitted to the page: their texts, the named constants they use
    (``None`` when none was needed) and the relation of the definitions."""

    def __init__(self, texts: list, constants: Constants | None, relation: str, fits: bool = True):
        self.texts, self.constants, self.relation, self.fits = texts, constants, relation, fits

    @property
    def count(self) -> int:
        """The last \\gamma_{n} these formulas use."""
        return 0 if self.constants is None else self.constants.count

    #: rows defined before the named constants (the weights w_i of ``symbolic_weights``)
    extra: tuple = ()

    def definitions(self) -> list[str]:
        return list(self.extra) + ([] if self.constants is None else self.constants.lines())

    def combined(self, separator: str = r" \\ ") -> str:
        """One math-mode string: the formulas, then "where" and the definitions."""
        rows = self.definitions()
        if not rows and len(self.texts) == 1:
            return self.texts[0]
        body = separator.join(self.texts)
        if rows:
            body += r" \\ \text{where} \\ \begin{aligned} " + r" \\ ".join(rows) + r" \end{aligned}"
        return rf"\begin{{gathered}} {body} \end{{gathered}}"


def fit_all(builds: Sequence[Callable[[Writer], tuple[str, float]]], options: dict, accept=None,
            start: int = 0) -> Fitted:
    """Run ``builds`` (each writes a formula with the writer it gets and returns its
    text and estimated width), naming numbers from ever smaller widths (:data:`LIMITS`)
    until every formula fits :data:`LINE`; one set of named constants for all,
    numbered from ``start`` + 1."""
    for limit in LIMITS:
        constants = None if limit == math.inf else Constants(count=start)
        texts, widths, rounded = [], [], False
        for build in builds:
            w = Writer(**options, constants=constants, name_limit=limit)
            text, wide = build(w)
            texts.append(text)
            widths.append(wide)
            rounded |= w.rounded
        ok = accept(widths) if accept else all(x <= LINE for x in widths)
        if ok:
            break
    return Fitted(texts, constants, r"\doteq" if rounded else "=", ok)


def where(fitted: Fitted) -> str:
    """The definitions of ``fitted`` as an ``align*`` (empty when there are none)."""
    rows = fitted.definitions()
    if not rows:
        return ""
    return "where\n\\begin{align*}\n" + " \\\\\n".join(rows) + "\n\\end{align*}"




def rows_of(items: Sequence[str], separator: str, first: float, rest: float) -> list[str]:
    """``items`` joined by ``separator``, packed greedily into rows (the separator
    ends a row)."""
    rows, current, limit = [], "", first
    for k, item in enumerate(items):
        piece = item + (separator if k < len(items) - 1 else "")
        if current and width(current + piece) > limit:
            rows.append(current)
            current, limit = "", rest
        current += piece
    rows.append(current)
    return rows


def fit_vector(values: Sequence, name: str | None, options: dict, reserve: float = 0.0, start: int = 0) -> Fitted:
    r"""A vector ``name = (a; b; …)`` on one line if it fits, else broken after a
    ``;`` into the rows of an ``aligned``, its entries named when one would not fit."""

    def one_line(w: Writer):
        text = w.vector(values)
        text = text if name is None else f"{name} {w.relation} {text}"
        return text, width(text)

    fitted = fit_all([one_line], options, accept=lambda ws: ws[0] + reserve <= LINE, start=start)
    if fitted.fits:
        return fitted

    def broken(w: Writer):
        entries = [w.number(v) for v in values]
        head = f"{name} {w.relation}" if name is not None else ""
        room = LINE - width(head) - 30.0 - reserve
        rows = rows_of(entries, "; ", room, room - 11.0)
        text = [rf"{head} {{}}& \bigl({rows[0]}"] + [rf"& \quad {r}" for r in rows[1:]]
        text[-1] += r"\bigr)"
        wide = width(head) + 30.0 + max(width(r) for r in rows)
        return r"\begin{aligned} " + r" \\ ".join(text) + r" \end{aligned}", wide

    return fit_all([broken], options, start=start)
