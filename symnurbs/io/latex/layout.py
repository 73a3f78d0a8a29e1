r"""Fitting formulas to the page: a conservative width estimate of math-mode LaTeX,
named constants defined once below a formula ("where a_{0,3} = …"), and sums broken
across lines.

The document's text is 16 cm (455 pt) wide at 11 pt.  :func:`width` estimates a
formula from above -- every glyph at least as wide as the widest of its kind in
Computer Modern at 11 pt, scripts at 3/4 size, fractions as wide as their wider
part -- so a formula whose estimate is under :data:`LINE` fits on the page.
"""

from __future__ import annotations

import re
from contextvars import ContextVar
from dataclasses import dataclass, field

import sympy

__all__ = ["LINE", "width", "Constants", "Named", "pack", "definition_lines"]

#: The width a display line may take, in pt (the text width is 455 pt).
LINE = 445.0

_CHAR = {**{c: 5.6 for c in "0123456789"}, "+": 13.6, "-": 13.6, "=": 15.5, "<": 15.5, ">": 15.5,
         ";": 5.0, ",": 5.0, ".": 3.1, "(": 4.3, ")": 4.3, "[": 3.1, "]": 3.1, "|": 3.1, "/": 5.6,
         "'": 3.5, "!": 3.1, ":": 6.0, "*": 6.0}
_COMMANDS = {
    r"\cdot": 13.0, r"\quad": 11.0, r"\qquad": 22.0, r"\,": 2.0, r"\;": 3.4, r"\:": 2.7, r"\!": 0.0,
    r"\ ": 3.7, r"\langle": 4.3, r"\rangle": 4.3, r"\in": 14.5, r"\doteq": 15.5, r"\ldots": 15.0,
    r"\dots": 15.0, r"\cdots": 15.0, r"\vdots": 3.5, r"\left": 0.0, r"\right": 0.0, r"\bigl": 0.0,
    r"\bigr": 0.0, r"\Bigl": 1.0, r"\Bigr": 1.0, r"\hline": 0.0, r"\\": 0.0, r"\times": 13.0,
    r"\infty": 11.0, r"\sum": 16.0, r"\mathbf": 0.0, r"\mathrm": 0.0, r"\text": 0.0, r"\{": 5.6,
    r"\}": 5.6, r"\&": 8.5, r"\%": 9.2, r"\_": 5.6, r"\#": 9.2, r"\$": 5.6, r"\leq": 15.5, r"\geq": 15.5,
}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|[{}^_&]|\s+|.", re.S)


def width(tex: str, inline: bool = False) -> float:
    """An upper estimate of the width of ``tex`` in display math, in pt; with
    ``inline`` in text style (a matrix cell, ``$…$``), where a ``\\frac``'s parts
    are set in script size."""
    tokens = _TOKEN.findall(tex)
    total, _ = _group(tokens, 0, len(tokens), text=False, small=0.75 if inline else 1.0)
    return total


def _group(tokens, i, end, text, small=1.0):
    """Width of tokens[i:] up to ``end`` or the closing brace; (width, next index)."""
    total = 0.0
    while i < end:
        t = tokens[i]
        if t == "}":
            return total, i + 1
        w, i = _item(tokens, i, end, text, small)
        total += w
    return total, i


def _argument(tokens, i, end, text, small=1.0):
    """One argument: a braced group or a single token."""
    while i < end and tokens[i].isspace():
        i += 1
    if i >= end:
        return 0.0, i
    if tokens[i] == "{":
        return _group(tokens, i + 1, end, text, small)
    return _item(tokens, i, end, text, small)


def _optional(tokens, i, end):
    """Skip an optional [argument]; its width in script size."""
    if i < end and tokens[i] == "[":
        j = i + 1
        depth = 0
        while j < end and not (tokens[j] == "]" and depth == 0):
            depth += {"{": 1, "}": -1}.get(tokens[j], 0)
            j += 1
        inner, _ = _group(tokens, i + 1, j, False)
        return 0.75 * inner, j + 1
    return 0.0, i


def _item(tokens, i, end, text, small=1.0):
    t = tokens[i]
    i += 1
    if t.isspace():
        return (3.7 if text else 0.0), i
    if t == "{":
        return _group(tokens, i, end, text)
    if t in "^_":
        w, i = _argument(tokens, i, end, text)
        return 0.75 * w, i
    if t == "&":
        return 0.0, i
    if t in (r"\frac", r"\tfrac", r"\binom"):  # the parts one style smaller, unless in display style
        a, i = _argument(tokens, i, end, text, small)
        b, i = _argument(tokens, i, end, text, small)
        return small * max(a, b) + 3.0, i
    if t == r"\dfrac":
        a, i = _argument(tokens, i, end, text)
        b, i = _argument(tokens, i, end, text)
        return max(a, b) + 3.0, i
    if t == r"\sqrt":
        index, i = _optional(tokens, i, end)
        a, i = _argument(tokens, i, end, text)
        return a + 9.5 + max(0.0, index - 4.0), i
    if t in (r"\mathbf", r"\boldsymbol"):
        a, i = _argument(tokens, i, end, text)
        return 1.25 * a, i
    if t in (r"\text", r"\mathrm", r"\textup"):
        a, i = _argument(tokens, i, end, True)
        return a, i
    if t in (r"\left", r"\right", r"\bigl", r"\bigr", r"\Bigl", r"\Bigr", r"\big", r"\Big"):
        d, i = _argument(tokens, i, end, text)
        return (0.0 if tokens[i - 1] == "." else 6.0), i
    if t in (r"\begin", r"\end"):
        _, i = _argument(tokens, i, end, True)
        return 12.0, i  # a delimiter of an environment; callers measure environments themselves
    if t.startswith("\\"):
        if t in _COMMANDS:
            return _COMMANDS[t], i
        return (9.0 if len(t) > 2 else 5.6), i  # a Greek letter or symbol
    if t in _CHAR:
        return _CHAR[t], i
    if t.isupper():
        return 9.0, i
    return (8.0 if t in "mwMW" else 6.3), i


# -- named constants -----------------------------------------------------------


class Named(sympy.Symbol):
    """A symbol standing for a named constant; its LaTeX is its name."""

    def _latex(self, printer=None):
        return self.name


#: The constants a document has defined so far (value -> name), while it is written:
#: each is defined once per document and later formulas use its name.
DEFINED: ContextVar[dict | None] = ContextVar("DEFINED", default=None)


@dataclass
class Constants:
    """The named constants of one formula or section: each value named once, its
    definition kept as the terms of a sum to be broken across lines."""

    letter: str = r"\gamma"
    count: int = 0  # the last \gamma_{n} used (a document numbers them throughout)
    names: dict = field(default_factory=dict)  # key -> name
    definitions: list = field(default_factory=list)  # (name, prefix, terms, suffix, exact)

    def known(self, key):
        return self.names.get(key)

    def define(self, key, suggested: str | None, prefix: str, terms: list[tuple[bool, str]], suffix: str = "",
               exact: bool = True) -> str:
        """The name of the value ``key``: the existing one, or ``suggested`` (or the
        next ``\\gamma_{n}``) with the definition ``prefix terms suffix``."""
        if key in self.names:
            return self.names[key]
        earlier = DEFINED.get()
        if earlier is not None and key in earlier:
            return earlier[key]  # defined in an earlier section of the document
        taken = set(self.names.values()) | set(earlier.values() if earlier is not None else ())
        if suggested is None or suggested in taken:
            while True:
                self.count += 1
                suggested = f"{self.letter}_{{{self.count}}}"
                if suggested not in taken:
                    break
        self.names[key] = suggested
        self.definitions.append((suggested, prefix, terms, suffix, exact))
        return suggested

    def lines(self) -> list[str]:
        """The definitions as rows of an ``align*``: ``name &= …`` (``\\doteq`` for a
        rounded value), long sums broken."""
        out = []
        for name, prefix, terms, suffix, exact in self.definitions:
            out += definition_lines(name, "=" if exact else r"\doteq", prefix, terms, suffix)
        return out


def definition_lines(name: str, relation: str, prefix: str, terms, suffix: str = "") -> list[str]:
    """``name &= prefix t_1 + t_2 + … suffix`` as rows of an ``align*``, breaking the
    sum between terms so that every row fits :data:`LINE`."""
    head = width(name) + width(relation) + 4.0
    if len(terms) == 1 and not prefix and not suffix and width(terms[0][1]) > LINE - head:
        digits = number_rows(terms[0][1], LINE - head - 30.0)
        if digits is not None:
            sign = "-" if terms[0][0] else ""
            return [rf"{name} &{relation} {sign}{digits[0]}"] + [rf"&\qquad {row}" for row in digits[1:]]
    first = LINE - head - width(prefix)
    # a prefix and first term too wide together: the sum starts on the second row
    alone = bool(prefix) and bool(terms) and width(("-" if terms[0][0] else "") + terms[0][1]) > first
    rows = pack(terms, LINE - head - 22.0 if alone else first, LINE - head - 22.0, width(suffix))
    if len(rows) == 1 and not alone:
        return [rf"{name} &{relation} {prefix}{rows[0]}{suffix}"]
    big = prefix.replace(r"\left(", r"\Bigl(").replace(r"\bigl(", r"\Bigl(")
    tail = suffix.replace(r"\right)", r"\Bigr)").replace(r"\bigr)", r"\Bigr)")
    if alone:
        rows = ["", *rows]
    out = [rf"{name} &{relation} {big}{rows[0]}"]
    out += [rf"&\qquad {row}" for row in rows[1:-1]]
    out.append(rf"&\qquad {rows[-1]}{tail}")
    return out


_RATIONAL = re.compile(r"^(?:\\frac\{(\d+)\}\{(\d+)\}|(\d+))$")


def number_rows(body: str, room: float) -> list[str] | None:
    """An integer or ``\\frac{N}{D}`` too long for a line as rows of at most ``room``
    pt: the digits of N, then ``/`` and the digits of D, a row that continues a
    number ending in ``\\dots`` and the next starting with it; ``None`` for any other
    LaTeX."""
    match = _RATIONAL.match(body)
    if match is None:
        return None
    numerator, denominator, integer = match.groups()
    per_row = max(1, int((room - 2 * width(r"\dots")) / width("0")))
    rows = _digit_rows(integer or numerator, per_row)
    if denominator is not None:
        below = _digit_rows(denominator, per_row)
        rows += [r"\big/ " + below[0], *below[1:]]
    return rows


def _digit_rows(digits: str, per_row: int) -> list[str]:
    chunks = [digits[k:k + per_row] for k in range(0, len(digits), per_row)]
    return [(r"\dots" if k else "") + chunk + (r"\dots" if k < len(chunks) - 1 else "")
            for k, chunk in enumerate(chunks)]


def pack(terms, first: float, rest: float, last: float = 0.0) -> list[str]:
    """Signed ``terms`` (negative, text) packed greedily into rows of a sum: the
    first row at most ``first`` pt wide, the others ``rest``; ``last`` is reserved
    at the end of the last row.  A continuation row starts with its sign."""
    rows: list[str] = []
    current, used, limit = "", 0.0, first
    for k, (negative, body) in enumerate(terms):
        sign = "-" if negative else "+"
        if not current and not rows:
            piece = ("-" if negative else "") + body
        elif not current:
            piece = f"{sign} {body}"
        else:
            piece = f" {sign} {body}"
        w = width(piece)
        if current and used + w > limit:
            rows.append(current)
            current, used, limit = f"{sign} {body}", width(f"{sign} {body}"), rest
        else:
            current, used = current + piece, used + w
    if current and used + last > limit:
        # the closing delimiter does not fit: the last term starts a row of its own
        negative, body = terms[-1]
        piece = f" {'-' if negative else '+'} {body}"
        if current.endswith(piece) and current != piece:
            rows.append(current[: -len(piece)])
            current = piece.lstrip()
    rows.append(current or "0")
    return rows
