"""A Moodle XML question bank of an exercise set (``--format moodle-xml``).

The format every Moodle imports without plugins (Moodle Docs, "Moodle XML format";
the reader is Moodle's ``question/format/xml/format.php``): a ``<quiz>`` of
``<question type="...">`` elements.  Per variant a ``category`` question names the
category ``$course$/symnurbs/seed S/variant V``; each number asked becomes a
``numerical`` question whose ``<answer fraction="100">`` holds the value rounded to
``decimals + 2`` places and whose ``<tolerance>`` accepts every answer correctly
rounded to ``decimals`` places; each function becomes a ``cloze`` question with a
``{1:NUMERICAL:=value:tolerance}`` blank per coefficient (x(u), y(u) in the
thesis's normalisation, denominator Σ N_i w_i); one question per task and variant
(a task of several numbers is one ``cloze`` question with a blank each).  The data are in every question's
text, and the figure of the variant (an SVG of the data and the curve) is embedded
as a base64 ``<file>`` referenced through ``@@PLUGINFILE@@``.
"""

from __future__ import annotations

import base64
import html
from decimal import Decimal
from fractions import Fraction
from xml.sax.saxutils import escape

from ..checking.quantities import quantity
from ..io.export.drawing import svg_drawing
from ..kernel.real import fraction_text
from .exercise import Exercise, Question, Variant
from .sheets import prompt

__all__ = ["moodle_xml", "decimal_of"]


def decimal_of(value: Fraction, places: int) -> str:
    """``value`` rounded to ``places`` decimals (half away from zero), exactly."""
    scaled = value * 10**places
    q, r = divmod(abs(scaled.numerator), scaled.denominator)
    if 2 * r >= scaled.denominator:
        q += 1
    sign = "-" if value < 0 and q else ""
    digits = str(q).rjust(places + 1, "0")
    return f"{sign}{digits[:-places]}.{digits[-places:]}" if places else f"{sign}{digits}"


def _tolerance(decimals: int) -> str:
    # a student's answer correctly rounded to `decimals` places is within 0.5·10^-d of the
    # exact value; the stored answer is within 0.5·10^-(d+2) of it
    return str(Decimal(5) * Decimal(10) ** -(decimals + 1) + Decimal(5) * Decimal(10) ** -(decimals + 3))


def _cdata(text: str) -> str:
    return "<![CDATA[" + text.replace("]]>", "]]]]><![CDATA[>") + "]]>"


def _data_html(v: Variant, figure: str) -> str:
    points = ", ".join(f"Q<sub>{i}</sub> = [{'; '.join(fraction_text(c) for c in p)}]" for i, p in enumerate(v.points))
    weights = "centroid weights w<sub>i</sub> = |Q<sub>i</sub>T|<sup>1/2</sup>" if v.weights == "centroid" \
        else "unit weights"
    return (f"<p>Data points: {points}; degree p = {v.degree}, {v.parametrization} parameters, {v.knots} knots, "
            f"{weights}.</p><p><img src=\"@@PLUGINFILE@@/{figure}\" alt=\"data and curve\" width=\"320\"></p>")


def _question(kind: str, name: str, text: str, figure: str, svg64: str, body: str, feedback: str) -> str:
    return (f'  <question type="{kind}">\n    <name><text>{escape(name)}</text></name>\n'
            f'    <questiontext format="html">\n      <text>{_cdata(text)}</text>\n'
            f'      <file name="{figure}" path="/" encoding="base64">{svg64}</file>\n    </questiontext>\n'
            f'    <generalfeedback format="html"><text>{_cdata(feedback)}</text></generalfeedback>\n'
            f'    <defaultgrade>1</defaultgrade>\n    <penalty>0.3333333</penalty>\n    <hidden>0</hidden>\n'
            f'{body}  </question>\n')


def _numerical(q: Question, decimals: int) -> str:
    value = Fraction(q.answer)
    return (f'    <answer fraction="100" format="moodle_auto_format">\n'
            f'      <text>{decimal_of(value, decimals + 2)}</text>\n      <tolerance>{_tolerance(decimals)}</tolerance>\n'
            f'      <feedback format="html"><text>{_cdata("exact value " + q.answer)}</text></feedback>\n'
            f'    </answer>\n    <unitgradingtype>0</unitgradingtype>\n    <unitpenalty>0</unitpenalty>\n'
            f'    <showunits>3</showunits>\n    <unitsleft>0</unitsleft>\n')


def _blank(value: Fraction, decimals: int) -> str:
    return f"{{1:NUMERICAL:={decimal_of(value, decimals + 2)}:{_tolerance(decimals)}}}"


def _polynomial_blanks(coefficients, decimals: int) -> str:
    terms = []
    for k in range(len(coefficients) - 1, -1, -1):
        power = "" if k == 0 else " u" if k == 1 else f" u<sup>{k}</sup>"
        terms.append(_blank(coefficients[k].fraction, decimals) + power)
    return " + ".join(terms)


def _cloze_text(q: Question, v: Variant, decimals: int) -> str:
    construction = v.construction()
    ids = [q.id] if "@" in q.id else [f"{q.id}@{s}" for s in range(len(construction.curve().spans))]
    rows = []
    for qid in ids:
        piece = quantity(qid, construction).pieces[0]
        a, b = piece.span
        where = f"on ⟨{a}, {b}{'⟩' if piece.closed else ')'}"
        numerator = _polynomial_blanks(piece.numerator, decimals)
        if len(piece.denominator) == 1 and piece.denominator[0].fraction == 1:
            rows.append(f"<p>{html.escape(where)}: {numerator}</p>")
        else:
            rows.append(f"<p>{html.escape(where)}: numerator {numerator}<br>denominator "
                        f"{_polynomial_blanks(piece.denominator, decimals)}</p>")
    return "".join(rows)


def moodle_xml(exercise: Exercise, decimals: int = 4) -> str:
    """The question bank: one question per task and variant -- ``numerical`` where the
    task asks one number, else ``cloze`` with a blank per number and coefficient."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<quiz>"]
    for v in exercise.variants:
        figure = f"curve-{v.id}.svg"
        svg64 = base64.b64encode(svg_drawing(v.construction().curve(), polygons=False).encode("utf-8")).decode()
        out.append(f'  <question type="category">\n    <category><text>$course$/symnurbs/seed {exercise.seed}/'
                   f'variant {escape(v.id)}</text></category>\n  </question>')
        data = _data_html(v, figure)
        tasks: dict[str, list[Question]] = {}
        for q in v.questions:
            tasks.setdefault(q.task, []).append(q)
        for task, questions in tasks.items():
            name = f"{v.id} {task}"
            feedback = "exact: " + "; ".join(html.escape(f"{q.id} = {q.answer}") for q in questions)
            if len(questions) == 1 and not questions[0].is_function:
                q = questions[0]
                text = f"{data}<p>Compute {html.escape(prompt(q, v))}, to {decimals} decimals.</p>"
                out.append(_question("numerical", name, text, figure, svg64, _numerical(q, decimals), feedback))
                continue
            rows = []
            for q in questions:
                asked = html.escape(prompt(q, v))
                if q.is_function:
                    rows.append(f"<p>{asked}, its coefficients:</p>{_cloze_text(q, v, decimals)}")
                else:
                    rows.append(f"<p>{asked} = {_blank(Fraction(q.answer), decimals)}</p>")
            text = f"{data}<p>Give each value to {decimals} decimals.</p>{''.join(rows)}"
            out.append(_question("cloze", name, text, figure, svg64, "", feedback))
    out.append("</quiz>")
    return "\n".join(out) + "\n"
