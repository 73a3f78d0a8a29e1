r"""The derivations of :func:`symnurbs.checking.explain.explain` as a section of the
LaTeX document (``symnurbs latex … --derivations ID …``), fitted to the page.

Each derivation is a subsection: what the quantity is, its steps as an
``enumerate`` (the step's words, then its formula as a display broken into rows
by :mod:`.breaking` where it is too wide for the list's line), and the value
``symnurbs check ID`` holds.  The derivations write their numbers as ``symnurbs
explain`` does -- exact where rational or short, else ``\approx`` a decimal of 15
significant digits, every digit certified -- whatever the document's ``digits``;
``decimal_comma`` is applied to them too.
"""

from __future__ import annotations

import re
from typing import Sequence

from ...checking.explain import Derivation, show_latex
from .breaking import display
from .layout import LINE, width
from .formulas import escape

__all__ = ["derivations_section", "derivation_latex", "ROOM", "prose"]

#: The width of a display in an ``enumerate`` item (the text width less the
#: list's 2.5em indent at 11 pt, with a margin), in pt.
ROOM = LINE - 32.0

_IDENT = re.compile(r"(?<![A-Za-z\\])([A-Za-zΣ])_(\{[^}]*\}|\([^)]*\)|[0-9a-z]+(?:,[0-9a-z+\-]+)?)")
_POWER = re.compile(r"(?<![A-Za-z\\])([A-Za-z])\^(\d+|\{[^}]*\})")
_TEXT = {"⟨": r"$\langle$", "⟩": r"$\rangle$", "Σ": r"$\Sigma$", "≈": r"$\approx$", "·": r"$\cdot$",
         "−": "-", "…": r"\dots{}", "←": r"$\leftarrow$", "≤": r"$\le$", "≥": r"$\ge$", "√": r"$\surd$",
         "–": "--", "≠": r"$\ne$", "∈": r"$\in$", "²": r"$^2$", "|": r"$|$", "<": r"$<$", ">": r"$>$"}


def derivations_section(derivations: Sequence[Derivation], *, decimal_comma: bool = False,
                        notes: Sequence[str] = ()) -> list[str]:
    """The lines of a ``\\section{Derivations}`` of ``derivations`` (empty for none)."""
    if not derivations:
        return []
    out = [r"\section{Derivations}", r"\sloppy",  # long names and exact forms in the words of a step
           r"Step by step from the thesis's definitions, as \texttt{symnurbs explain ID} writes them. "
           r"A number is exact where it is rational or short, otherwise $\approx$ a decimal of 15 significant "
           r"digits (6 in the coefficients of a polynomial), each digit certified by interval arithmetic; a knot span is half-open "
           r"$\langle a, b)$, the last one closed. The last step is the value \texttt{symnurbs check ID} holds."
           + "".join(" " + note for note in notes)]
    for derivation in derivations:
        out += _derivation(derivation, decimal_comma)
    return out


def derivation_latex(derivation: Derivation, *, decimal_comma: bool = False) -> str:
    """One derivation as a fragment for any amsmath document, fitted to a 16 cm
    text width as in the document (``symnurbs explain ID --format latex``)."""
    return "\n".join([r"\begin{sloppypar}", *_derivation(derivation, decimal_comma, heading=False),
                      r"\end{sloppypar}"])


def _derivation(d: Derivation, decimal_comma: bool, heading: bool = True) -> list[str]:
    what = prose(d.quantity[:1].upper() + d.quantity[1:]) + "."
    if heading:
        out = [rf"\subsection*{{\texttt{{{escape(d.id)}}}}}", what]
    else:
        out = [rf"\noindent\texttt{{{escape(d.id)}}}: {what}"]
    out.append(r"\begin{enumerate}")
    for step in d.steps:
        words = _words(step.text)
        tex = _numbers(step.latex, decimal_comma)
        if not words and width(tex) <= ROOM:  # a formula without words: on the item's line
            out.append(rf"\item $\displaystyle {tex}$")
            continue
        out.append(r"\item " + (prose(words) if words else r"\leavevmode"))
        out.append(display(tex, ROOM))
    out.append(r"\end{enumerate}")
    out.append(r"\noindent Value of \texttt{" + escape(d.id) + "}:")
    out.append(display(_numbers(show_latex(d.value), decimal_comma), LINE))
    return out


def _numbers(tex: str, decimal_comma: bool) -> str:
    """``x \\approx 0.5`` for ``x = \\approx 0.5``; ``2{,}53`` and ``;`` between items
    with the decimal comma (as the thesis's eq. (20))."""
    tex = re.sub(r"=\s*\\approx", r"\\approx", tex)
    if not decimal_comma:
        return tex
    tex = re.sub(r",(\\ | )", r";\1", tex)
    return re.sub(r"(\d)\.(\d)", r"\1{,}\2", tex)


def _words(text: str) -> str:
    """The words of a step, without its formula: the text before ``': '``, or
    before ``' = '`` when that has a word of three letters (not a bare symbol)."""
    head, sep, _ = text.partition(": ")
    if sep:
        return head
    head, sep, _ = text.partition(" = ")
    if sep and re.search(r"[a-z]{3}", re.sub(_IDENT, "", head)) and len(head) <= 100:
        return head
    return ""


def prose(text: str) -> str:
    """Plain text of a step as LaTeX text: subscripted names (``N_4,2``,
    ``Q_{j-1}``) and powers (``u^2``) in math, the rest escaped."""
    out, k = [], 0
    for match in sorted([*_IDENT.finditer(text), *_POWER.finditer(text)], key=lambda m: m.start()):
        if match.start() < k:
            continue
        out.append(_escape_text(text[k:match.start()]))
        base, script = match.group(1), match.group(2).strip("{}()")
        base = r"\Sigma" if base == "Σ" else base
        mark = "_" if match.re is _IDENT else "^"
        out.append(f"${base}{mark}{{{_escape_math(script)}}}$")
        k = match.end()
    out.append(_escape_text(text[k:]))
    return "".join(out)


def _escape_math(text: str) -> str:
    return text.replace("_", r"\_").replace("Σ", r"\Sigma ")


def _escape_text(text: str) -> str:
    """Text escaped, a line break allowed after ``*`` and ``/`` (long exact forms)."""
    out = []
    for ch in text:
        out.append(_TEXT.get(ch) or (escape(ch) if ord(ch) < 128 else "?"))
        if ch in "*/":
            out.append(r"\allowbreak{}")
    return "".join(out)
