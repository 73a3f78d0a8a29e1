"""The slips students make with numbers, and short names of every diagnosis.

:func:`number_mistakes` tries, for a wrong number, the values a student computes by
a slip rather than by a wrong method: the same quantity at the neighbouring index
(h_3 for h_2), by another method of chapter 2 (uniform parameters where chord-length
ones are asked; averaging knots where uniform ones are), the data point Q_i where
the control point P_i is asked, the distance |Q_i T| (or its square) where the
weight w_i = |Q_i T|^(1/2) is.  Each is judged by ``check``'s own verdict (exact
or correctly rounded to the printed digits), never by floats.  The checking layer's
diagnosis of the quantity (:func:`symnurbs.checking.diagnose.diagnose`) is asked
too, so that its diagnoses of knots and parameters appear here as they grow.

:func:`mistake_kind` names a diagnosis sentence in a few words, for the class's
shared mistakes ("took 0/0 as 1"); :func:`display_name` names a quantity id in the
thesis's notation (``N[1,2]@[0,1/2]`` -> ``N_{1,2}``).
"""

from __future__ import annotations

import re

from ..checking.diagnose import diagnose
from ..checking.formula import parse
from ..checking.quantities import Construction
from ..checking.verify import EXACT, ROUNDED, check
from ..errors import SymnurbsError

__all__ = ["number_mistakes", "mistake_kind", "display_name", "KINDS"]

_OTHER_METHODS = {"H": ("parametrization", ("uniform", "chord", "centripetal")),
                  "U": ("knots", ("uniform", "average", "centroid"))}
_NAMES = {"uniform": "uniform", "chord": "chord-length", "centripetal": "centripetal", "average": "averaging",
          "centroid": "centroid"}


def _agrees(qid: str, text: str, construction) -> bool:
    """The claim is the value of ``qid``: exactly, or correctly rounded where it prints
    decimals (a number without decimals claims the exact value)."""
    try:
        printed = any(n.has_separator for n in parse(text).numbers)
        verdict = check(qid, text, construction=construction, alternatives=()).verdict
    except SymnurbsError:
        return False
    return verdict == EXACT or verdict == ROUNDED and printed


def number_mistakes(qid: str, text: str, construction: Construction) -> list[str]:
    """Sentences naming the slips that reproduce the wrong number ``text`` for ``qid``."""
    out = []
    try:
        out += list(diagnose(qid, parse(text).expr, construction))
    except SymnurbsError:
        pass
    m = re.match(r"^(?P<name>H|U|w|P|Q)\[(?P<i>\d+)\](?P<rest>.*)$", qid)
    if m:
        name, i, rest = m["name"], int(m["i"]), m["rest"]
        for j in (i - 1, i + 1):
            if j >= 0 and _agrees(f"{name}[{j}]{rest}", text, construction):
                out.append(f"the value of {display_name(f'{name}[{j}]{rest}')}, not of {display_name(qid)}: "
                           "the index is shifted by one")
        if name in _OTHER_METHODS:
            field, methods = _OTHER_METHODS[name]
            own = getattr(construction, field)
            for method in methods:
                if method == own:
                    continue
                try:
                    other = construction.evolve(**{field: method})
                    other.curve()
                except SymnurbsError:
                    continue
                if _agrees(qid, text, other):
                    what = "parameters" if name == "H" else "knots"
                    out.append(f"the {_NAMES[method]} {what} (Def. {'10-12' if name == 'H' else '7-9'}), "
                               f"not the {_NAMES.get(own, own)} ones asked")
        if name == "P" and _agrees(f"Q[{i}]{rest}", text, construction):
            out.append(f"the data point Q_{i}, not the control point P_{i}: the curve passes through Q_i, "
                       "P_i is the solution of (5)")
        if name == "w":
            try:
                value = parse(text).expr
                for power, words in ((2, "the distance |Q_iT| itself: the square root of Def. 13 is missing"),
                                     (4, "the squared distance |Q_iT|^2: both roots of Def. 13 are missing")):
                    if _agrees(qid, f"({text})^(1/{power})", construction) and value != 0:
                        out.append(words.replace("Q_i", f"Q_{i}"))
            except SymnurbsError:
                pass
    return list(dict.fromkeys(out))


#: (pattern in a diagnosis sentence, the short name of the mistake).
KINDS = (
    (r"0/0 term", "took 0/0 as 1"),
    (r"the sign is wrong", "got the sign wrong"),
    (r"span is shifted", "used the piece of a neighbouring span"),
    (r"index is swapped", "took the neighbouring basis function"),
    (r"was divided by", "divided by a wrong knot difference"),
    (r"missing in the numerator", "forgot w_i in the numerator of (3)"),
    (r"missing in the denominator", "forgot the weights in the denominator of (3)"),
    (r"both weights are missing", "wrote N_{i,p} for R_{i,p}"),
    (r"truncated, not rounded", "truncated instead of rounding"),
    (r"decimal point shifted", "shifted the decimal point"),
    (r"adjacent digits swapped", "swapped two digits"),
    (r"reproduced", "rounded an intermediate too early"),
    (r"index is shifted by one", "took the neighbouring index"),
    (r"parameters \(Def", "used another parametrization"),
    (r"knots \(Def", "used another knot vector"),
    (r"the data point Q_", "took Q_i for P_i"),
    (r"square root of Def. 13 is missing", "forgot the square root in w_i"),
    (r"both roots of Def. 13", "forgot both roots in w_i"),
    (r"the claim is exactly", "wrote another basis function"),
)


def mistake_kind(sentence: str) -> str | None:
    """The short name of a diagnosis sentence (``None`` for a plain difference)."""
    for pattern, kind in KINDS:
        if re.search(pattern, sentence):
            return kind
    return None


def display_name(qid: str) -> str:
    """A quantity id in the thesis's notation."""
    t = qid.replace(" ", "")
    for pattern, out in (
            (r"^H(?:\[\w+\])?\[(\d+)\]$", r"h_\1"), (r"^U(?:\[\w+\])?\[(\d+)\]$", r"u_\1"),
            (r"^w\[(\d+)\]$", r"w_\1"), (r"^T\.([xyz])$", r"T.\1"), (r"^[P]\[(\d+)\]\.([xyz])$", r"P_\1.\2"),
            (r"^Q\[(\d+)\]\.([xyz])$", r"Q_\1.\2"), (r"^N\[(\d+),(\d+)\].*$", r"N_{\1,\2}"),
            (r"^R\[(\d+),(\d+)\].*$", r"R_{\1,\2}"), (r"^([xyz])\(u\).*$", r"\1(u)")):
        if re.match(pattern, t):
            return re.sub(pattern, out, t)
    m = re.match(r"^matrix(?:\[\w+\])?\[(\d+)\]\[(\d+)\]$", t)
    if m:
        return f"R_{{{m[2]},p}}(h_{m[1]})"
    return qid
