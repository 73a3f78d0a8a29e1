r"""The collocation matrices, the system (5) and Table 1 (control points), fitted to
the page: a matrix wider than the page is split into blocks of columns, numbers too
wide for their cell are named and defined below."""

from __future__ import annotations

from typing import Literal, Mapping, Sequence

from ...construction.curve import Curve
from ...errors import LatexError
from .fit import Fitted, fit_all, where
from .formulas import escape, weight_rows
from .symbolic import symbolic_weights as symbolic_weights_of
from .layout import LINE, width
from .typeset import Writer

__all__ = ["matrix", "collocation_matrix", "collocation_system", "control_point_table", "fit_matrix",
           "fit_system", "fit_table", "fit_tables"]

_COLSEP = 10.0  # 2\arraycolsep
_PARENS = 16.0  # the two delimiters of a pmatrix and their spacing
_TABLE_ROWS = 24  # the rows of one tabular of Table 1: a page holds them with fractions
_MAX_BLOCKS = 1  # more blocks only when naming the entries cannot make the matrix fit


def matrix(rows: Sequence[Sequence], *, digits: int | None = None, decimal_comma: bool = False,
           symbol: str = r"\mathbf{M}") -> str:
    r"""A ``pmatrix`` (amsmath allows 10 columns unless ``MaxMatrixCols`` is raised;
    :func:`document` raises it).  Wider than the page, it is written as
    ``M = (M_1 M_2 …)`` with each block of columns below; numbers too wide are named."""
    return _combined(fit_matrix(rows, symbol, symbol, dict(digits=digits, decimal_comma=decimal_comma)))


def _combined(fitted: Fitted) -> str:
    texts = fitted.texts[0]
    return Fitted(list(texts), fitted.constants, fitted.relation).combined()


def _pmatrix(cells: Sequence[Sequence[str]]) -> str:
    # stacked fractions of adjacent rows would touch: 3 pt more between rows with fractions
    gap = r" \\[3pt] " if any(r"\frac" in cell for row in cells for cell in row) else r" \\ "
    body = gap.join(" & ".join(row) for row in cells)
    return rf"\begin{{pmatrix}} {body} \end{{pmatrix}}"


def _blocks(widths: list[float], room: float) -> list[list[int]]:
    """Consecutive columns grouped so that each block is at most ``room`` wide."""
    blocks, current, used = [], [], _PARENS
    for j, w in enumerate(widths):
        add = w + (_COLSEP if current else 0.0)
        if current and used + add > room:
            blocks.append(current)
            current, used, add = [], _PARENS, w
        current.append(j)
        used += add
    blocks.append(current)
    return blocks


def _matrix_texts(w: Writer, rows, label: str, symbol: str, room: float):
    """(texts, width, blocks): the matrix as one pmatrix, or as its blocks of columns."""
    cells = [[w.number(v) for v in row] for row in rows]
    # 1.5 pt a column of slack: the estimate fell 9 pt short on a 14-column matrix
    widths = [max(width(row[j], inline=True) for row in cells) + 1.5 for j in range(len(cells[0]))]
    blocks = _blocks(widths, room)
    if len(blocks) > 1:
        blocks = _blocks(widths, room - width(rf"{symbol}_{{1}} = \quad \text{{columns }} j = 10, \dots, 14"))
    if len(blocks) == 1:
        return [_pmatrix(cells)], _PARENS + sum(widths) + _COLSEP * (len(widths) - 1), blocks
    names = [f"{symbol}_{{{k + 1}}}" for k in range(len(blocks))]
    texts = [rf"{label} {w.relation} \begin{{pmatrix}} {' & '.join(names)} \end{{pmatrix}}"]
    wide = 0.0
    for name, block in zip(names, blocks):
        part = _pmatrix([[row[j] for j in block] for row in cells])
        tag = rf"\quad \text{{columns }} j = {block[0]}, \dots, {block[-1]}"
        texts.append(rf"{name} {w.relation} {part} {tag}")
        wide = max(wide, width(f"{name} {w.relation} {tag}") + _PARENS + sum(widths[j] for j in block)
                   + _COLSEP * (len(block) - 1))
    return texts, wide, blocks


def fit_matrix(rows, label: str, symbol: str, options: dict, start: int = 0) -> Fitted:
    """The matrix ``label = …`` fitted: texts[0] is the list of its displays."""
    count = [0]

    def build(w: Writer):
        texts, wide, blocks = _matrix_texts(w, rows, label, symbol, LINE)
        count[0] = len(blocks)
        return texts, wide

    return fit_all([build], options, accept=lambda ws: ws[0] <= LINE and count[0] <= _MAX_BLOCKS, start=start)


def collocation_matrix(curve: Curve, *, kind: Literal["rational", "basis"] = "rational",
                       digits: int | None = None, decimal_comma: bool = False) -> str:
    """R(H) = [R_{j,p}(h_i)], the matrix of the system (5) (section 3.5), or
    N(H) = [N_{j,p}(h_i)] with ``kind="basis"``; blocks of columns when wider than
    the page."""
    if kind not in ("rational", "basis"):
        raise LatexError(f"unknown collocation matrix {kind!r}; expected rational or basis")
    rows = curve.rational_matrix if kind == "rational" else curve.basis_matrix
    symbol = r"\mathbf{R}" if kind == "rational" else r"\mathbf{N}"
    return _combined(fit_matrix(rows, symbol + "(H)", symbol, dict(digits=digits, decimal_comma=decimal_comma)))


def fit_system(curve: Curve, options: dict, start: int = 0) -> Fitted:
    r"""The system (5): ``R(H)·(P_i) = (Q_i)`` with the matrices written out when
    it fits; else ``R(H)·P = Q`` and R(H) in blocks of columns.  texts[0] is the
    list of displays."""
    count = [0]
    n = len(curve.points) - 1

    def build(w: Writer):
        right = [w.point(q) for q in curve.points]
        unknowns = _pmatrix([[rf"\mathbf{{P}}_{{{i}}}"] for i in range(n + 1)])
        extra = width(rf"\cdot \mathbf{{P}}_{{{n}}} =") + 2 * _PARENS + max(width(r) for r in right)
        room = LINE - extra
        texts, wide, blocks = _matrix_texts(w, curve.rational_matrix, r"\mathbf{R}(H)", r"\mathbf{R}", room)
        count[0] = len(blocks)
        if len(blocks) == 1 and wide <= room:
            text = rf"{texts[0]} \cdot {unknowns} {w.relation} {_pmatrix([[r] for r in right])}"
            return [text], wide + extra
        texts, wide, blocks = _matrix_texts(w, curve.rational_matrix, r"\mathbf{R}(H)", r"\mathbf{R}", LINE)
        count[0] = len(blocks)
        if len(blocks) == 1:
            texts = [rf"\mathbf{{R}}(H) {w.relation} {texts[0]}"]
            wide += 60.0
        system = (rf"\mathbf{{R}}(H)\,\mathbf{{P}} = \mathbf{{Q}}, \quad \mathbf{{P}} = \left(\mathbf{{P}}_{{0}}; \dots; "
                  rf"\mathbf{{P}}_{{{n}}}\right)^{{T}}, \quad \mathbf{{Q}} = \left(\mathbf{{Q}}_{{0}}; \dots; "
                  rf"\mathbf{{Q}}_{{{n}}}\right)^{{T}}")
        return [system, *texts], wide

    return fit_all([build], options, accept=lambda ws: ws[0] <= LINE and count[0] <= _MAX_BLOCKS, start=start)


def collocation_system(curve: Curve, *, digits: int | None = None, decimal_comma: bool = False) -> str:
    r"""The system (5) as section 3.5 prints it: R(H)·(P_i) = (Q_i) (see :func:`fit_system`)."""
    return _combined(fit_system(curve, dict(digits=digits, decimal_comma=decimal_comma)))


def fit_table(curves: Curve | Mapping[str, Curve], options: dict, start: int = 0,
              symbolic_weights: bool = False) -> Fitted:
    """Table 1 fitted: coordinates too wide for the page named below the table.
    With ``symbolic_weights`` the rows are the homogeneous control points w_i·P_i,
    linear forms in the symbols w_j."""
    columns = {"": curves} if isinstance(curves, Curve) else dict(curves)
    size = len(next(iter(columns.values())).points)
    if symbolic_weights:
        points = [symbolic_weights_of(c).homogeneous for c in columns.values()]
        label = r"$w_{{{0}}}\mathbf{{P}}_{{{0}}}$"
    else:
        points = [c.control_points for c in columns.values()]
        label = r"$\mathbf{{P}}_{{{0}}}$"

    def build(w: Writer):
        cells = [[w.point(column[i]) for column in points] for i in range(size)]
        head = [" & ".join([""] + [escape(name) for name in columns]) + r" \\ \hline"] if any(columns) else []
        # stacked fractions of adjacent rows would touch: rows with a fraction get 4 pt more
        gap = r"[4pt]" if any(r"\frac" in cell for row in cells for cell in row) else ""
        lines = [" & ".join([label.format(i)] + [f"${cell}$" for cell in row]) + r" \\" + gap
                 for i, row in enumerate(cells)]
        spec = "c|" + "c" * len(columns)
        wide = 30.0 + sum(max(max(width(row[j], inline=True) for row in cells), 6.0 * len(name)) + 12.0
                          for j, name in enumerate(columns))
        # a tabular cannot break across pages: a long table is several, one after another
        parts = [lines[k:k + _TABLE_ROWS] for k in range(0, len(lines), _TABLE_ROWS)]
        tables = ["\n".join([rf"\begin{{tabular}}{{{spec}}}", *head, *part, r"\end{tabular}"]) for part in parts]
        return "\n\n".join(tables), wide

    return fit_all([build], options, start=start)


def fit_tables(curves: Curve | Mapping[str, Curve], options: dict, start: int = 0,
               symbolic_weights: bool = False) -> list[Fitted]:
    """Table 1 as few tables as fit the page: all the curves' columns in one, or
    split into consecutive groups of columns."""
    columns = {"": curves} if isinstance(curves, Curve) else dict(curves)
    names = list(columns)
    for size in range(len(names), 0, -1):
        groups = [names[k:k + size] for k in range(0, len(names), size)]
        tables, count = [], start
        for group in groups:
            part = {n: columns[n] for n in group}
            fitted = fit_table(part if any(part) else part[""], options, count, symbolic_weights)
            count = max(count, fitted.count)
            tables.append(fitted)
            if not fitted.fits:
                break
        else:
            return tables
    return tables


def control_point_table(curves: Curve | Mapping[str, Curve], *, digits: int | None = None,
                        decimal_comma: bool = False, symbolic_weights: bool = False) -> str:
    r"""Table 1 of the thesis as a ``tabular``: a row per control point P_i, a
    column per curve (``curves`` maps column headings, as plain text, to curves; a
    single curve's table has no heading row).  Coordinates too wide for the page
    are named, and their definitions follow the table as an ``align*``.
    ``symbolic_weights=True`` writes w_i·P_i as linear forms in the symbols w_j
    (rational parameters and knots only) and defines the w_j below."""
    tables = fit_tables(curves, dict(digits=digits, decimal_comma=decimal_comma), symbolic_weights=symbolic_weights)
    if symbolic_weights:
        first = curves if isinstance(curves, Curve) else next(iter(dict(curves).values()))
        tables[0].extra = tuple(weight_rows(first.weights, digits, decimal_comma))
    out = []
    for fitted in tables:
        defs = where(fitted)
        out.append(fitted.texts[0] + ("\n" + defs if defs else ""))
    return "\n\n".join(out)
