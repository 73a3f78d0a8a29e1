r"""Finding the claims in a worked solution: Markdown, LaTeX or plain text.

A solution is read line by line.  Math is taken from ``$…$``, ``$$…$$``,
``\[…\]`` and the rows of ``align``/``equation``/``gather`` environments (a row
starting with ``&=`` continues the row above); the rest of each line is plain text
in ``check``'s grammar (``h_2 = 1/4``).  A math segment or line is a chain of
relations ``LHS = … = VALUE`` (``\approx``, ``\doteq``, ``≐``, ``≈`` count as
relations); the left side names a quantity of the thesis -- ``h_i``, ``u_i``,
``w_i``, ``T``, ``Q_i``, ``P_i``, ``N_{i,k}(u)``, ``R_{i,p}(u)``, ``R_{i,p}(h_r)``,
``x(u)``, ``y(u)``, and the degree ``p`` -- and the last member is the claim.

The left side is recognised by the patterns below (the thesis's names are few);
the claimed value is not parsed here at all: it goes as text to ``check``'s
restricted grammar (:mod:`symnurbs.checking.formula`), which reads plain math and
LaTeX and keeps the printed digits that the verdicts need.  SymPy's
``parse_latex`` (lark backend) reads a value that grammar refuses
(:func:`latex_fallback`); it cannot read the claims themselves -- it refuses
``N_{4,2}(u)``, ``\approx``, ``\doteq``, the decimal comma ``2{,}54`` and chains
``a = b = c``, and turns ``2.54`` into a binary float (docs/classroom.md).

Every line holding ``=``, ``≐`` or ``≈`` yields claims or an :class:`Unreadable`
with its reason; nothing is dropped silently, except LaTeX markup: comment lines
(``%``) and preamble commands (``\\usepackage[margin=2cm]{geometry}``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["Segment", "Claim", "Unreadable", "segments", "claims_of", "latex_fallback", "RELATION", "span_in_line"]

#: The relation signs that make a line a candidate claim.
RELATION = re.compile(r"\\approx(?![a-z])|\\doteq(?![a-z])|\\dot\{=\}|≐|≈|(?<![<>!≤≥\\])=")
_MATH = re.compile(
    r"\$\$(?P<dd>.+?)\$\$|\\\[(?P<br>.+?)\\\]"
    r"|\\begin\{(?P<env>align\*?|aligned|equation\*?|gather\*?|eqnarray\*?|multline\*?|flalign\*?)\}"
    r"(?P<body>.+?)\\end\{(?P=env)\}"
    r"|(?<![\\$])\$(?P<d>[^$\n]+?)(?<!\\)\$", re.S)


#: Lines that are LaTeX markup, not prose: comments and preamble commands (their '='
#: is an option's, as in \usepackage[margin=2cm]{geometry}).
_MARKUP = re.compile(r"^\s*(?:%|\\(?:documentclass|usepackage|setlength|newcommand|renewcommand|def|geometry|"
                     r"hypersetup|input|include|graphicspath|pgfplotsset|tikzset)\b)")


@dataclass(frozen=True)
class Segment:
    """A piece of math (``latex``) or a plain-text line, with its 1-based line number."""

    line: int
    text: str
    latex: bool
    context: str = ""  # the whole source line


@dataclass(frozen=True)
class Claim:
    """A claim found in a segment: what it names (``kind`` and the indices), the
    claimed text, and the line."""

    line: int
    source: str  # the segment as written
    kind: str  # "H" "U" "w" "T" "Q" "P" "N" "R" "Rh" "Nh" "x(u)" "degree"
    indices: tuple[int, ...]
    value: str
    latex: bool
    component: str | None = None  # "x"/"y" for T.x, x(u)
    context: str = ""  # the whole source line (a span may stand outside the math)


@dataclass(frozen=True)
class Unreadable:
    line: int
    text: str
    reason: str


def _rows(body: str) -> list[tuple[int, str]]:
    r"""Rows of an environment body split at ``\\`` outside ``cases``/matrices, with offsets."""
    rows, depth, start, j = [], 0, 0, 0
    while j < len(body):
        if body.startswith(r"\begin{", j):
            depth += 1
        elif body.startswith(r"\end{", j):
            depth -= 1
        elif depth == 0 and body.startswith("\\\\", j):
            rows.append((start, body[start:j]))
            start = j + 2
            j += 2
            continue
        j += 1
    rows.append((start, body[start:]))
    return rows


def segments(text: str) -> list[Segment]:
    """The math segments and plain-text lines of a document, in order."""
    out: list[Segment] = []
    blank = list(text)
    line_of = _line_index(text)
    for m in _MATH.finditer(text):
        for k in range(m.start(), m.end()):
            if blank[k] != "\n":
                blank[k] = " "
        group = next(g for g in ("dd", "br", "body", "d") if m.group(g) is not None)
        offset = m.start(group)
        parts = _rows(m.group(group)) if group in ("body", "dd", "br") else [(0, m.group(group))]
        previous_lhs = None
        for start, row in parts:
            lead = len(row) - len(row.lstrip())
            cleaned = re.sub(r"\\(?:label|tag)\{[^}]*\}|\\nonumber|\\notag", "", row).strip()
            if not cleaned:
                continue
            if re.match(r"^&?\s*(?:=|\\approx|\\doteq|≐|≈)", cleaned) and previous_lhs:
                cleaned = previous_lhs + " " + cleaned.lstrip("&")
            else:
                head = RELATION.split(_outside_cases_ampersands(cleaned), maxsplit=1)[0]
                previous_lhs = head.strip() or previous_lhs
            out.append(Segment(line_of(offset + start + lead), _outside_cases_ampersands(cleaned), True))
    for number, line in enumerate("".join(blank).split("\n"), start=1):
        if RELATION.search(line) and not _MARKUP.match(line):
            out.append(Segment(number, line.strip(), False))
    lines = text.split("\n")
    out = [Segment(s.line, s.text, s.latex, lines[s.line - 1] if s.line <= len(lines) else "") for s in out]
    return sorted(out, key=lambda s: s.line)


def _line_index(text: str):
    starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def line_of(offset: int) -> int:
        lo, hi = 0, len(starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if starts[mid] <= offset:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1

    return line_of


def _outside_cases_ampersands(row: str) -> str:
    """The row without alignment ``&`` (those inside ``cases`` or matrices stay)."""
    out, depth, j = [], 0, 0
    while j < len(row):
        if row.startswith(r"\begin{", j):
            depth += 1
        elif row.startswith(r"\end{", j):
            depth -= 1
        if row[j] == "&" and depth == 0 and (j == 0 or row[j - 1] != "\\"):
            j += 1
            continue
        out.append(row[j])
        j += 1
    return "".join(out)


# -- the left side ---------------------------------------------------------------------

_SUB = r"_\{?\s*(?P<i>\d+)\s*\}?"
_SUB2 = r"_\{?\s*(?P<i>\d+)\s*,\s*(?P<k>\d+)\s*\}?"
_ARG = r"\(\s*(?:(?P<u>u)|h_\{?\s*(?P<r>\d+)\s*\}?)\s*\)"
_LHS = [
    ("H", re.compile(rf"^h{_SUB}$")),
    ("U", re.compile(rf"^u{_SUB}$")),
    ("w", re.compile(rf"^w{_SUB}$")),
    ("T", re.compile(r"^T(?:_\{?\s*(?P<c>[xy])\s*\}?|\.(?P<c2>[xy]))?$")),
    ("Q", re.compile(rf"^Q{_SUB}$")),
    ("P", re.compile(rf"^P{_SUB}(?:\.(?P<c>[xy]))?$")),
    ("N", re.compile(rf"^N{_SUB2}\s*{_ARG}$")),
    ("R", re.compile(rf"^R{_SUB2}\s*{_ARG}$")),
    ("x(u)", re.compile(r"^(?P<c>[xyz])\s*\(\s*u\s*\)$")),
    ("degree", re.compile(r"^p$")),
]
#: A name of the thesis followed by a relation, where a plain line's claim starts.
_START = re.compile(
    r"(?<![A-Za-z\\])(?:h|u|w|Q|P)_\{?\s*\d+\s*\}?\s*(?=[=≐≈]|\\approx|\\doteq)"
    r"|(?<![A-Za-z\\])[NR]_\{?\s*\d+\s*,\s*\d+\s*\}?\s*\([^)]*\)\s*(?=[=≐≈]|\\approx|\\doteq)"
    r"|(?<![A-Za-z\\])T(?:_\{?[xy]\}?)?\s*(?=[=≐≈]|\\approx|\\doteq)"
    r"|(?<![A-Za-z\\])[xy]\s*\(\s*u\s*\)\s*(?=[=≐≈]|\\approx|\\doteq)"
    r"|(?<![A-Za-z\\])p\s*(?==)")


def _normal_lhs(text: str) -> str:
    t = re.sub(r"\\(?:mathbf|boldsymbol|mathrm|mathit|bm)\s*\{([^{}]*)\}", r"\1", text)
    t = t.replace(r"\left", "").replace(r"\right", "").replace("\\,", "").replace("\\!", "")
    t = re.sub(r"\\(?:quad|qquad|text\{[^}]*\})", "", t)
    t = re.sub(r"^[*_`#>\-\s\d.)]*(?=[A-Za-z\\])", "", t) if not re.match(r"^[A-Za-z]", t) else t
    return t.strip().strip("*`").strip()


def _split_claims(text: str) -> list[str]:
    """A segment holding several claims (``h_1 = 1/3, h_2 = 2/3``) split before each name."""
    starts = [m.start() for m in _START.finditer(text)]
    if len(starts) <= 1:
        return [text]
    out = []
    for a, b in zip(starts, starts[1:] + [len(text)]):
        out.append(text[a:b])
    head = text[:starts[0]]
    if RELATION.search(head):
        out.insert(0, head)
    return out


def claims_of(segment: Segment) -> tuple[list[Claim], list[Unreadable]]:
    """The claims of one segment, and the parts that hold a relation but no claim."""
    text = segment.text
    if not segment.latex:
        text = re.sub(r"[*`]", "", text)
    claims, unreadable = [], []
    for part in _split_claims(text):
        part = part.strip().rstrip(",;").strip()
        if not RELATION.search(part):
            continue
        members = [m.strip() for m in RELATION.split(part)]
        lhs_text = members[0]
        if not segment.latex:  # prose before the name: start at the name
            m = _START.search(lhs_text + "=")
            if m:
                lhs_text = lhs_text[m.start():]
        value = _clean_value(members[-1], segment.latex)
        found = _match_lhs(_normal_lhs(lhs_text))
        if found is None:
            unreadable.append(Unreadable(segment.line, part, f"no quantity of the thesis named before the relation "
                                         f"(read {lhs_text[:40]!r}; expected h_i, u_i, w_i, T, P_i, N_{{i,k}}(u), "
                                         "R_{i,p}(u), x(u), ...)"))
            continue
        if len(members) < 2 or not value:
            unreadable.append(Unreadable(segment.line, part, "nothing after the relation"))
            continue
        kind, indices, component = found
        claims.append(Claim(segment.line, part, kind, indices, value, segment.latex, component, segment.context))
    return claims, unreadable


def _match_lhs(lhs: str):
    for kind, pattern in _LHS:
        m = pattern.match(lhs)
        if not m:
            continue
        g = m.groupdict()
        if kind in ("N", "R"):
            i, k = int(g["i"]), int(g["k"])
            if g.get("r") is not None:
                return ("Rh" if kind == "R" else "Nh"), (i, k, int(g["r"])), None
            return kind, (i, k), None
        if kind == "T":
            return kind, (), g.get("c") or g.get("c2")
        if kind == "x(u)":
            return kind, (), g["c"]
        if kind == "degree":
            return kind, (), None
        return kind, (int(g["i"]),), g.get("c")
    return None


def _clean_value(text: str, latex: bool) -> str:
    t = text.strip()
    t = re.sub(r"\\[dt]frac", r"\\frac", t)
    t = re.sub(r"(?<=\d)\{,\}(?=\d)", ",", t)  # LaTeX's decimal comma 2{,}54: check reads 2,54
    t = re.sub(r"\\(?:,|;|!|quad|qquad)", " ", t)
    t = re.sub(r"\\text\s*\{\s*(on|for|pro|na)\s*\}", r" \1 ", t)
    t = re.sub(r"\\(?:mathrm|text)\s*\{[^}]*\}\s*$", "", t)  # a trailing word
    t = re.sub(r"\s+", " ", t).strip()
    t = re.sub(r"(?<=[\d)\]}⟩])\s*[.,;:]+$", "", t) if not re.search(r"[\[(⟨]\s*[^\])⟩]*$", t) else t
    if not latex:
        t = re.sub(r"\s+(?:(?:and|so|hence|thus|which|because|where|since)\b.*)$", "", t)
    return t.strip()


_SPAN_AFTER = re.compile(r"(?:\bon|\bfor|\bna|\bpro|\\text\{\s*on\s*\})\s*(?:u\s*(?:\\in|∈|in)\s*)?"
                         r"(?P<i>(?:\\langle|⟨|\[|\(|<)[^⟩\])>]*?(?:\\rangle|⟩|\]|\)|>))")


def span_in_line(context: str) -> str | None:
    """An interval named by 'on ⟨a, b)' anywhere in the line (outside the math too)."""
    plain = context.replace("$", " ")
    found = _SPAN_AFTER.search(plain)
    return None if found is None else found["i"]


def latex_fallback(value: str) -> str | None:
    """The value read by SymPy's ``parse_latex`` (lark backend), as text of check's
    grammar, where it is a rational function of u with exact numbers; else ``None``.
    parse_latex builds SymPy objects from its grammar's tree; it never evaluates text."""
    try:
        import sympy
        from sympy.parsing.latex import parse_latex

        expr = parse_latex(value, backend="lark")
    except Exception:  # noqa: BLE001 -- any failure of the fallback reader means "not read"
        return None
    if not isinstance(expr, sympy.Expr) or expr.atoms(sympy.Float) or expr.atoms(sympy.Function):
        return None
    if {s.name for s in expr.free_symbols} - {"u"}:
        return None
    return sympy.sstr(expr)
