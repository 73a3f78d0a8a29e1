"""A checked solution written back: every line as written, each claim's verdict
beneath it, the lines not understood listed, the score (text, Markdown, LaTeX,
HTML, JSON)."""

from __future__ import annotations

import html
import json

from .solution import NOT_UNDERSTOOD, RIGHT, SolutionReport

__all__ = ["render_solution", "FORMATS"]

FORMATS = ("text", "markdown", "latex", "html", "json")
_MARK = {RIGHT: "✓", "wrong": "✗", NOT_UNDERSTOOD: "?"}


def _note(c) -> str:
    what = c.id or "—"
    if c.verdict == RIGHT:
        return f"{_MARK[c.verdict]} {what}: right"
    if c.verdict == NOT_UNDERSTOOD:
        return f"{_MARK[c.verdict]} not understood: {c.reason}"
    diagnosis = f"; diagnosis: {'; '.join(c.diagnosis)}" if c.diagnosis else ""
    return f"{_MARK[c.verdict]} {what}: wrong, correct: {c.expected}{diagnosis}"


def _by_line(report: SolutionReport) -> dict[int, list]:
    out: dict[int, list] = {}
    for c in report.claims:
        out.setdefault(c.line, []).append(c)
    return out


def _score_line(report: SolutionReport) -> str:
    s = report.score()
    total = s["right"] + s["wrong"]
    return (f"score: {s['right']} of {total} claims right, {s['wrong']} wrong, "
            f"{s['not_understood']} not understood")


def render_solution(report: SolutionReport, fmt: str = "text") -> str:
    if fmt == "json":
        return json.dumps(report.to_dict(), indent=1, ensure_ascii=False)
    by_line = _by_line(report)
    unread = report.unreadable()
    if fmt == "text":
        out = [f"data: {report.data_source}", ""]
        for n, line in enumerate(report.lines, start=1):
            out.append(f"{n:4d} | {line}")
            out += [f"     |   {_note(c)}" for c in by_line.get(n, [])]
        out += ["", _score_line(report)]
        if unread:
            out.append("lines not understood: " + ", ".join(str(c.line) for c in unread))
        return "\n".join(out)
    if fmt == "markdown":
        out = [f"**data:** {report.data_source}", ""]
        for n, line in enumerate(report.lines, start=1):
            out.append(line)
            notes = by_line.get(n, [])
            if notes:
                out.append("")
                out += [f"> line {n}: {_note(c)}  " for c in notes]
                out.append("")
        out += ["", f"**{_score_line(report)}**"]
        if unread:
            out += ["", "**Not understood:**", ""] + [f"- line {c.line}: `{c.text}` — {c.reason}" for c in unread]
        return "\n".join(out)
    if fmt == "html":
        out = ["<!DOCTYPE html>", '<html><head><meta charset="utf-8"><title>checked solution</title><style>',
               "pre{margin:0} .right{color:#1b7837} .wrong{color:#b2182b} .nu{color:#8c510a} "
               ".note{margin-left:3em;font-family:sans-serif}", "</style></head><body>",
               f"<p>data: {html.escape(report.data_source)}</p>"]
        for n, line in enumerate(report.lines, start=1):
            out.append(f"<pre>{n:4d} | {html.escape(line)}</pre>")
            for c in by_line.get(n, []):
                css = {RIGHT: "right", "wrong": "wrong"}.get(c.verdict, "nu")
                out.append(f'<div class="note {css}">{html.escape(_note(c))}</div>')
        out.append(f"<p><b>{html.escape(_score_line(report))}</b></p>")
        if unread:
            out.append("<p>Not understood:</p><ul>" + "".join(
                f"<li>line {c.line}: <code>{html.escape(c.text)}</code> — {html.escape(c.reason or '')}</li>"
                for c in unread) + "</ul>")
        out.append("</body></html>")
        return "\n".join(out)
    if fmt == "latex":
        return _latex(report, by_line, unread)
    raise ValueError(fmt)


_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_", "{": r"\{",
            "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
_UNICODE = {"⟨": r"$\langle$", "⟩": r"$\rangle$", "✓": r"$\checkmark$", "✗": r"$\times$", "≐": r"$\doteq$",
            "≈": r"$\approx$", "Σ": r"$\Sigma$", "·": r"$\cdot$", "—": "---", "–": "--", "√": r"$\surd$",
            "∈": r"$\in$", "≤": r"$\le$", "<": r"$<$", ">": r"$>$", "|": r"$|$"}


def _tex(text: str) -> str:
    return "".join(_SPECIAL.get(ch) or _UNICODE.get(ch) or (ch if ord(ch) < 128 else "?") for ch in text)


def _latex(report, by_line, unread) -> str:
    out = [r"\documentclass[11pt]{article}", r"\usepackage[margin=2cm]{geometry}", r"\usepackage{amssymb}",
           r"\begin{document}", r"\section*{Checked solution}",
           rf"\noindent Data: {_tex(report.data_source)}\par\medskip", r"\begin{description}"]
    for n, line in enumerate(report.lines, start=1):
        notes = by_line.get(n, [])
        if not notes:
            continue
        out.append(rf"\item[line {n}] \texttt{{{_tex(line.strip())}}}")
        out.append(r"\begin{itemize}")
        out += [rf"\item {_tex(_note(c))}" for c in notes]
        out.append(r"\end{itemize}")
    out += [r"\end{description}", rf"\paragraph{{Score.}} {_tex(_score_line(report))}."]
    if unread:
        out.append(r"\paragraph{Not understood.} Lines " + ", ".join(str(c.line) for c in unread) + ".")
    out.append(r"\end{document}")
    return "\n".join(out)
