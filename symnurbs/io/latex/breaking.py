r"""Breaking a display formula that is too wide for the page into the rows of an
``align*``, for formulas that arrive as finished LaTeX (the steps of
:mod:`symnurbs.checking.explain`).

A formula is read into a list of its top-level pieces -- braced groups,
``\left( … \right)`` brackets, ``\frac{A}{B}``, environments, single symbols with
their scripts -- and broken between pieces: before a relation (``=``,
``\approx``, ``\iff``, …) or a binary ``+``/``-``, after a ``,`` or ``;``, at a
``\quad``.  While a stretch between two break points is still wider than a row,
its widest bracket is opened (``\left( x, y \right)`` becomes ``\Bigl( x, y
\Bigr)``, whose inside may break) or its widest fraction is written
``\Bigl(A\Bigr) \Big/ \Bigl(B\Bigr)`` -- the same value -- so that numerator and
denominator may break.  A ``cases`` environment too wide is written one case a
row.  Widths are the conservative estimates of :func:`.layout.width`, so a row
under the limit fits the page.

>>> rows = break_formula(r"S = " + " + ".join([r"\frac{\sqrt{13}}{2}"] * 30), 200.0)
>>> len(rows) > 1 and all(width(r) <= 200.0 for r in rows)
True
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .layout import LINE, _TOKEN, width

__all__ = ["break_formula", "display", "INDENT"]

#: The indentation of a continuation row (``\qquad``), pt.
INDENT = 22.0

_RELATIONS = {"=", r"\approx", r"\doteq", r"\iff", r"\mid", r"\le", r"\ge", r"\leq", r"\geq", "<", ">", r"\in"}
_SEPARATORS = {",", ";"}
_SPACES = {r"\quad", r"\qquad"}
_BINARY = {"+", "-"}
_ARGS = {r"\dfrac": 2, r"\tfrac": 2, r"\binom": 2, r"\sqrt": 1, r"\text": 1, r"\mathbf": 1,
         r"\mathrm": 1, r"\underbrace": 1, r"\overbrace": 1, r"\boldsymbol": 1, r"\textup": 1,
         r"\operatorname": 1}


@dataclass
class _Node:
    kind: str  # "atom", "bracket", "frac", "env"; "break": a row must end here
    text: str = ""  # atom: its LaTeX; bracket: the opening delimiter; env: the whole environment
    children: list = field(default_factory=list)  # bracket: the inside; frac: [numerator, denominator]
    close: str = ""  # bracket: the closing delimiter
    scripts: str = ""  # ^{…} and _{…} that follow

    def tex(self) -> str:
        if self.kind == "bracket":
            body = rf"\left{self.text} {_join(self.children)} \right{self.close}"
        elif self.kind == "frac":
            body = rf"\frac{{{_join(self.children[0])}}}{{{_join(self.children[1])}}}"
        elif self.kind == "break":
            body = ""
        else:
            body = self.text
        return body + self.scripts


def measure(nodes) -> float:
    """The width of ``nodes``: :func:`.layout.width`, except that a ``cases``
    environment is as wide as its widest row (the estimate adds up all rows)."""
    total, run = 0.0, []
    for node in nodes:
        if node.kind == "env" and node.text.startswith(r"\begin{cases}"):
            total += width(_join(run)) + 20.0 + max(width(row.replace("&", r"\quad ")) for row in _case_texts(node.text))
            run = []
        else:
            run.append(node)
    return total + (width(_join(run)) if run else 0.0)


def _case_texts(env: str) -> list[str]:
    """The rows of a ``cases`` (``\\\\`` or ``\\\\[4pt]`` between them)."""
    return re.split(r"\\\\(?:\[[^\]]*\])?", env[len(r"\begin{cases}"):-len(r"\end{cases}")])


def _join(nodes) -> str:
    out = ""
    for node in nodes:
        text = node.tex()
        out += (" " if out and (_SPACED.search(out) or text[:1] in "+-=" or out[-1] in "+-=,;") else "") + text
    return out


_SPACED = re.compile(r"\\[A-Za-z]+$")


def _skip(tokens, i):
    while i < len(tokens) and tokens[i].isspace():
        i += 1
    return i


def _raw(tokens, i) -> tuple[str, int]:
    """One argument as text (a braced group with its braces, or one token)."""
    i = _skip(tokens, i)
    if i >= len(tokens):
        return "", i
    if tokens[i] != "{":
        return tokens[i], i + 1
    depth, j = 0, i
    while j < len(tokens):
        depth += {"{": 1, "}": -1}.get(tokens[j], 0)
        j += 1
        if depth == 0:
            break
    return "".join(tokens[i:j]), j


def _parse(tokens, i: int, stop: str | None):
    """Nodes of ``tokens[i:]`` up to ``stop`` (``"}"`` or ``"\\right"``) or the end."""
    nodes: list[_Node] = []
    while i < len(tokens):
        t = tokens[i]
        if t == stop:
            return nodes, i + (1 if stop == "}" else 0)
        if t.isspace():
            i += 1
            continue
        if t in ("^", "_") and nodes:
            arg, i = _raw(tokens, i + 1)
            nodes[-1].scripts += t + arg
            continue
        if t == r"\left":
            i = _skip(tokens, i + 1)
            opening = tokens[i] if i < len(tokens) else "."
            inside, i = _parse(tokens, i + 1, r"\right")
            i = _skip(tokens, i + 1)
            closing = tokens[i] if i < len(tokens) else "."
            nodes.append(_Node("bracket", opening, inside, closing))
            i += 1
            continue
        if t == r"\begin":
            j, depth = i, 0
            while j < len(tokens):
                depth += {r"\begin": 1, r"\end": -1}.get(tokens[j], 0)
                j += 1
                if depth == 0:
                    _, j = _raw(tokens, j)
                    break
            nodes.append(_Node("env", "".join(tokens[i:j])))
            i = j
            continue
        if t == r"\frac":
            parts = []
            i += 1
            for _ in range(2):
                i = _skip(tokens, i)
                if i < len(tokens) and tokens[i] == "{":
                    part, i = _parse(tokens, i + 1, "}")
                else:
                    part, _ = _parse(tokens[i:i + 1], 0, None)
                    i += 1
                parts.append(part)
            nodes.append(_Node("frac", children=parts))
            continue
        if t == "{":
            text, i = _raw(tokens, i)
            nodes.append(_Node("atom", text))
            continue
        text, i = t, i + 1
        if t in _ARGS:
            if t == r"\sqrt" and i < len(tokens) and tokens[i] == "[":
                j = tokens.index("]", i)
                text += "".join(tokens[i:j + 1])
                i = j + 1
            for _ in range(_ARGS[t]):
                arg, i = _raw(tokens, i)
                text += arg
        nodes.append(_Node("atom", text))
    return nodes, i


def parse(tex: str) -> list[_Node]:
    """The top-level pieces of a math-mode formula."""
    nodes, _ = _parse(_TOKEN.findall(tex), 0, None)
    return nodes


def _break_before(nodes, k: int) -> bool:
    """Whether a row may end before ``nodes[k]``."""
    node = nodes[k]
    if k > 0 and nodes[k - 1].kind == "break":
        return True
    if k == 0 or node.kind != "atom" or node.scripts:
        return k > 0 and nodes[k - 1].kind == "atom" and nodes[k - 1].text.strip() in _SEPARATORS | _SPACES
    text = node.text.strip()
    before = nodes[k - 1]
    after_operator = before.kind == "atom" and before.text.strip() in _RELATIONS | _SEPARATORS | _BINARY | {"(", "["}
    if text in _RELATIONS or text in _SPACES:
        return True
    if text in _BINARY:
        return not after_operator
    return before.kind == "atom" and before.text.strip() in _SEPARATORS | _SPACES


def _segments(nodes) -> list[list[_Node]]:
    out: list[list[_Node]] = [[]]
    for k, node in enumerate(nodes):
        if out[-1] and _break_before(nodes, k):
            out.append([])
        out[-1].append(node)
    return out


def _delimiter(open_: str, close: str, tall: bool) -> tuple[str, str]:
    size = "Big" if tall else "big"
    left = "." if open_ == "." else open_
    right = "." if close == "." else close
    return (rf"\{size}l{left}" if left != "." else ""), (rf"\{size}r{right}" if right != "." else "")


def _tall(nodes) -> bool:
    return any(n.kind == "frac" or n.kind == "env" or (n.kind == "bracket" and _tall(n.children)) for n in nodes)


def _open(nodes: list[_Node], room: float) -> list[_Node] | None:
    """``nodes`` with their widest openable piece opened, or ``None`` if none is."""
    best, best_width = None, 0.0
    for k, node in enumerate(nodes):
        if node.scripts or node.kind not in ("bracket", "frac", "env"):
            continue
        if node.kind == "env" and not node.text.startswith(r"\begin{cases}"):
            continue
        w = measure([node])
        if node.kind == "frac" and w <= room:
            continue  # a fraction that fits stays a fraction
        if w > best_width:
            best, best_width = k, w
    if best is None:
        return None
    node = nodes[best]
    if node.kind == "bracket":
        left, right = _delimiter(node.text, node.close, _tall(node.children))
        inner = ([_Node("atom", left)] if left else []) + node.children + ([_Node("atom", right)] if right else [])
    elif node.kind == "frac":
        num, den = node.children
        inner = _grouped(num) + [_Node("atom", r"\Big/" if _tall(num + den) else "/")] + _grouped(den)
    else:
        inner = _cases_rows(node.text)
    return nodes[:best] + inner + nodes[best + 1:]


def _grouped(nodes) -> list[_Node]:
    """``nodes`` in parentheses unless a single symbol."""
    if len(nodes) == 1 and nodes[0].kind == "atom" and not nodes[0].scripts:
        return nodes
    size = "Big" if _tall(nodes) else "big"
    return [_Node("atom", rf"\{size}l(")] + nodes + [_Node("atom", rf"\{size}r)")]


def _cases_rows(env: str) -> list[_Node]:
    """A ``cases`` environment as its cases one a row: ``f_1, u ∈ S_1;`` then ``f_2, …``."""
    out: list[_Node] = []
    rows = _case_texts(env)
    for k, row in enumerate(rows):
        out += parse(re.sub(r",?\s*&", r",\\quad ", row, count=1))
        if k < len(rows) - 1:
            out += [_Node("atom", ";"), _Node("break")]
    return out


def break_formula(tex: str, room: float = LINE) -> list[str]:
    """``tex`` as rows of at most ``room`` pt (continuation rows ``INDENT`` less);
    a single row when it fits."""
    if width(tex) <= room:
        return [tex]
    nodes = parse(tex)
    if measure(nodes) <= room:
        return [tex]
    for _ in range(200):
        segments = _segments(nodes)
        wide = [s for s in segments if measure(s) > room - INDENT]
        if not wide:
            break
        changed = False
        for segment in wide:
            opened = _open(segment, room - INDENT)
            if opened is not None:
                start = next(k for k, node in enumerate(nodes) if node is segment[0])
                nodes = nodes[:start] + opened + nodes[start + len(segment):]
                changed = True
                break
        if not changed:
            break
    return _pack(_segments(nodes), room)


def _pack(segments, room: float) -> list[str]:
    """Segments packed greedily into rows; a row that overflows is broken at its
    last separator (``,``, ``;``, ``\\quad``) rather than at a relation or sign
    where one is at hand, so that ``a \\approx 0.5,`` stays together."""
    rows: list[list] = []
    current: list = []
    limit = room
    for segment in segments:
        if current and (_forced(current[-1]) or measure([n for s in current + [segment] for n in s]) > limit):
            cut = max((k for k in range(1, len(current)) if _separated(current[k - 1])), default=None)
            if _forced(current[-1]):
                cut = None
            if cut is not None and measure([n for s in current[cut:] + [segment] for n in s]) <= room - INDENT:
                rows.append(current[:cut])
                current = current[cut:] + [segment]
            else:
                rows.append(current)
                current = [segment]
            limit = room - INDENT
        else:
            current.append(segment)
    rows.append(current)
    out = [_join([n for s in row for n in s]) for row in rows]
    return [out[0]] + [re.sub(r"^(\\ |\\,|\\;|\\quad |\\qquad )+", "", row) for row in out[1:]]


def _forced(segment) -> bool:
    """Whether a row must end after ``segment`` (the end of one case of a ``cases``)."""
    return segment[-1].kind == "break"


def _separated(segment) -> bool:
    last = segment[-1]
    return last.kind == "atom" and last.text.strip() in _SEPARATORS | _SPACES


def display(tex: str, room: float = LINE) -> str:
    """``tex`` as a display: ``\\[ … \\]`` when it fits ``room``, else an ``align*``
    of its rows, the continuation rows indented."""
    rows = break_formula(tex, room)
    if len(rows) == 1:
        return rf"\[ {rows[0]} \]"
    body = [f"& {rows[0]}"] + [rf"&\qquad {{}} {row}" for row in rows[1:]]
    return "\\begin{align*}\n" + " \\\\\n".join(body) + "\n\\end{align*}"

