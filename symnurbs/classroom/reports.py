"""A graded class written out: JSON (the contract), CSV (one row per student),
Markdown and HTML (per student, per question, the shared mistakes)."""

from __future__ import annotations

import csv
import html
import io
import json

from .grading import ClassResult

__all__ = ["render_class", "FORMATS"]

FORMATS = ("markdown", "csv", "html", "json")


def render_class(result: ClassResult, fmt: str = "markdown") -> str:
    if fmt == "json":
        return json.dumps(result.to_dict(), indent=1, ensure_ascii=False)
    if fmt == "csv":
        return _csv(result)
    if fmt == "html":
        return _html(result)
    return _markdown(result)


def _csv(result: ClassResult) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["student", "variant", "right", "wrong", "unreadable", "missing", *result.questions, "mistakes"])
    for s in result.students:
        if s.error:
            writer.writerow([s.student, s.variant, "", "", "", "", *[""] * len(result.questions), s.error])
            continue
        by_id = {a.id: a.verdict for a in s.answers}
        mistakes = " | ".join(f"{a.id}: {'; '.join(a.diagnosis)}" for a in s.answers
                              if a.verdict in ("wrong", "unreadable") and a.diagnosis)
        writer.writerow([s.student, s.variant, s.count("right"), s.count("wrong"), s.count("unreadable"),
                         s.count("missing"), *[by_id.get(q, "") for q in result.questions], mistakes])
    return out.getvalue()


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _markdown(result: ClassResult) -> str:
    lines = ["# Class results", "", "| student | variant | right | wrong | unreadable | missing |",
             "|---|---|---:|---:|---:|---:|"]
    for s in result.students:
        if s.error:
            lines.append(f"| {_cell(s.student)} | {_cell(s.variant)} | — | — | — | — |")
        else:
            lines.append(f"| {_cell(s.student)} | {_cell(s.variant)} | {s.count('right')} | {s.count('wrong')} | "
                         f"{s.count('unreadable')} | {s.count('missing')} |")
    lines += ["", "## Per question", "", "| question | right | wrong | unreadable | missing | shared mistakes |",
              "|---|---:|---:|---:|---:|---|"]
    for q in result.question_stats():
        lines.append(f"| `{q['id']}` | {q['right']} | {q['wrong']} | {q['unreadable']} | {q['missing']} | "
                     f"{_cell('; '.join(q['shared_mistakes']))} |")
    shared = [m for q in result.question_stats() for m in q["shared_mistakes"]]
    if shared:
        lines += ["", "## Mistakes the class shares", ""] + [f"- {m}" for m in shared]
    lines += ["", "## Per student", ""]
    for s in result.students:
        if s.error:
            lines.append(f"- **{_cell(s.student)}**: {s.error}")
            continue
        bad = [a for a in s.answers if a.verdict in ("wrong", "unreadable")]
        lines.append(f"- **{_cell(s.student)}** ({s.variant}): {s.count('right')} of {len(s.answers)} right")
        lines += [f"  - `{a.id}` = {a.given or '—'}: {a.verdict}"
                  + (f", correct {a.expected}" if a.verdict == "wrong" and a.expected else "")
                  + (f" — {'; '.join(a.diagnosis)}" if a.diagnosis else "") for a in bad]
    if result.problems:
        lines += ["", "## Problems in the answers file", ""] + [f"- {p}" for p in result.problems]
    return "\n".join(lines) + "\n"


def _html(result: ClassResult) -> str:
    e = html.escape
    out = ["<!DOCTYPE html>", '<html><head><meta charset="utf-8"><title>class results</title>',
           "<style>td,th{border:1px solid #999;padding:2px 6px} table{border-collapse:collapse}"
           " .wrong{color:#b2182b} .right{color:#1b7837}</style></head><body>", "<h1>Class results</h1>",
           "<table><tr><th>student</th><th>variant</th><th>right</th><th>wrong</th><th>unreadable</th>"
           "<th>missing</th><th>mistakes</th></tr>"]
    for s in result.students:
        if s.error:
            out.append(f"<tr><td>{e(s.student)}</td><td>{e(s.variant)}</td><td colspan=5>{e(s.error)}</td></tr>")
            continue
        notes = "<br>".join(e(f"{a.id}: {'; '.join(a.diagnosis)}") for a in s.answers
                            if a.verdict in ("wrong", "unreadable") and a.diagnosis)
        out.append(f"<tr><td>{e(s.student)}</td><td>{e(s.variant)}</td><td>{s.count('right')}</td>"
                   f"<td>{s.count('wrong')}</td><td>{s.count('unreadable')}</td><td>{s.count('missing')}</td>"
                   f"<td>{notes}</td></tr>")
    out.append("</table><h2>Per question</h2><table><tr><th>question</th><th>right</th><th>wrong</th>"
               "<th>shared mistakes</th></tr>")
    for q in result.question_stats():
        out.append(f"<tr><td><code>{e(q['id'])}</code></td><td>{q['right']}</td><td>{q['wrong']}</td>"
                   f"<td>{e('; '.join(q['shared_mistakes']))}</td></tr>")
    out.append("</table>")
    if result.problems:
        out.append("<h2>Problems in the answers file</h2><ul>" + "".join(f"<li>{e(p)}</li>" for p in result.problems)
                   + "</ul>")
    out.append("</body></html>")
    return "\n".join(out)
