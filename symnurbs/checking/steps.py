"""The values of a derivation's steps and how they are written: :class:`Step`
(one step: its text, its LaTeX and its value), :class:`PieceValue` (a function on
one span), and the plain-text, LaTeX and JSON writers of numbers and
polynomials in u (:func:`show`, :func:`show_latex`, :func:`poly_text`,
:func:`poly_latex`, :func:`value_json`).  The derivations
(:mod:`~symnurbs.checking.derive_data`, :mod:`~symnurbs.checking.derive_basis`,
:mod:`~symnurbs.checking.derive_system`) build steps with these, and
:mod:`~symnurbs.checking.explain` puts them together: the imports run one way,
steps <- derive_* <- explain.
"""

from __future__ import annotations

import re
from fractions import Fraction
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import sympy

from ..construction.basis import u as U
from ..errors import CertificationError
from ..kernel.notation import plain, tidy
from ..kernel.real import Real, UndecidedZero, decimal_of_fraction, power_above, undecided_decimal, undecided_text
from .verdicts import as_real

__all__ = ["Step", "PieceValue", "show", "show_latex", "poly_text", "poly_latex", "relation", "number_json",
           "value_json", "polynomial_of", "u_terms", "from_terms", "coefficients_polynomial", "poly_body", "real_decimal",
           "EXACT_LIMIT", "JSON_EXACT_LIMIT", "DIGITS"]

#: Longest exact form printed beside a decimal in a step (longer ones give the decimal only).
EXACT_LIMIT = 240
#: Longest exact form written to JSON's "exact" (null beyond).
JSON_EXACT_LIMIT = 20000
#: Significant digits of the decimals.
DIGITS = 15

# -- values ----------------------------------------------------------------------------


@dataclass(frozen=True)
class PieceValue:
    """A function on one nonempty span: numerator / denominator, SymPy polynomials
    in u (denominator 1 for a polynomial)."""

    span: tuple[Any, Any]
    closed: bool
    numerator: sympy.Expr
    denominator: sympy.Expr = sympy.S.One
    #: the index j of the span's first knot u_j; LaTeX then names long ends u_j, u_(j+1)
    index: int | None = None

    def coefficients(self, part: str = "num") -> tuple:
        """Ascending coefficients of the numerator (``"den"``: the denominator);
        SymPy numbers, or certified :class:`Real`\\ s on an irrational path."""
        expr = self.numerator if part == "num" else self.denominator
        if isinstance(expr, tuple):
            return expr
        terms = u_terms(expr)
        top = max(terms, default=0)
        return tuple(terms.get(k, sympy.S.Zero) for k in range(top + 1))

    def span_text(self) -> str:
        """⟨a, b) exactly; long irrational ends by name with their decimals,
        ``⟨u_4, u_5) ≈ ⟨0.275766, 0.417695)`` (``explain U[4]`` derives them)."""
        a, b = self.span
        close = "⟩" if self.closed else ")"
        exact = f"⟨{plain(a)}, {plain(b)}{close}"
        if self.index is None or len(exact) <= 60:
            return exact
        return (f"⟨u_{self.index}, u_{self.index + 1}{close} ≈ "
                f"⟨{_decimal(a, 6)}, {_decimal(b, 6)}{close}")

    def span_latex(self) -> str:
        a, b = self.span
        close = r"\rangle" if self.closed else ")"
        if self.index is not None and len(sympy.sstr(a)) + len(sympy.sstr(b)) > 40:
            return rf"\langle u_{{{self.index}}}, u_{{{self.index + 1}}} {close}"
        return rf"\langle {sympy.latex(a)}, {sympy.latex(b)} {close}"

    def text(self) -> str:
        """numerator / denominator (the numerator alone over 1), ``≈`` first when a
        coefficient is written as a decimal."""
        mark = "" if relation(self) == "=" else "≈ "
        num = poly_body(self.numerator)
        if _is_one(self.denominator):
            return mark + num
        return f"{mark}({num}) / ({poly_body(self.denominator)})"

    def latex(self) -> str:
        if _is_one(self.denominator):
            return poly_latex(self.numerator)
        return rf"\frac{{{poly_latex(self.numerator)}}}{{{poly_latex(self.denominator)}}}"


def _is_one(x) -> bool:
    return not isinstance(x, tuple) and x == 1


def real_decimal(x: Real, digits: int) -> str:
    try:
        return x.decimal(digits)
    except UndecidedZero as error:  # written flagged, with the digits its bound proves
        return undecided_text(error, digits)
    except CertificationError as error:  # an exact zero that intervals cannot prove
        bound = getattr(error, "bound", None)
        bound = "?" if bound is None else decimal_of_fraction(Fraction(bound), 3)
        return f"0 (|x| <= {bound}, not separated from zero)" if digits > 6 else "0"


def polynomial_of(coefficients):
    """Ascending coefficients (:class:`Real`\\ s of the curve) as a SymPy polynomial in u
    where every one has an exact form, else the tuple itself (written with
    certified decimals, :func:`coefficients_polynomial`)."""
    coefficients = tuple(coefficients)
    if all(isinstance(c, Real) and c.is_exact for c in coefficients):
        return from_terms({k: sympy.sympify(c.exact) for k, c in enumerate(coefficients)})
    return coefficients


def coefficients_polynomial(coefficients) -> sympy.Expr:
    """A SymPy polynomial from ascending coefficients: exact ones as they are,
    certified-only ones as Floats of 6 digits (for display only)."""
    terms = []
    for k, c in enumerate(coefficients):
        if isinstance(c, Real):
            if c.exact is None:
                text = real_decimal(c, 6)
                # an undecided value stays a term, flagged (a symbol named by its text), never dropped
                c = sympy.Symbol(text) if " " in text else sympy.Float(text, 6)
            else:
                c = c.exact
        terms.append(sympy.sympify(c) * U**k)
    return sympy.Add(*terms)


def _small(expr, limit: int = 80) -> bool:
    for count, _ in enumerate(sympy.preorder_traversal(expr)):
        if count > limit:
            return False
    return True


def u_terms(expr) -> dict[int, sympy.Expr]:
    """{k: coefficient of u^k} of a polynomial in u.  A polynomial already written
    as Σ c_k u^k (irrational knots build them so) is read as it is, term by term
    from its factors -- expanding its radical coefficients, or SymPy's
    ``as_coeff_exponent`` (which collects), would cost seconds; anything else is
    expanded."""
    expr = sympy.sympify(expr)
    out: dict[int, sympy.Expr] = {}
    for term in sympy.Add.make_args(expr):
        power = _u_power(term)
        if power is None:
            break
        k, c = power
        out[k] = out.get(k, sympy.S.Zero) + c
    else:
        return {k: c for k, c in out.items() if not (c.is_Rational and c == 0)}
    poly = sympy.Poly(sympy.expand(expr), U)
    return {k: c for (k,), c in poly.terms()}


def _u_power(term) -> tuple[int, sympy.Expr] | None:
    """(k, c) of a term c·u^k with c free of u, or ``None`` for any other term."""
    if not _has_u(term):
        return 0, term
    k, rest = 0, []
    for f in sympy.Mul.make_args(term):
        if f == U:
            k += 1
        elif f.is_Pow and f.base == U and f.exp.is_Integer and f.exp > 0:
            k += int(f.exp)
        elif _has_u(f):
            return None
        else:
            rest.append(f)
    return k, sympy.Mul(*rest)


@lru_cache(maxsize=1 << 16)
def _has_u(expr) -> bool:
    """Whether u occurs in ``expr`` (cached per subexpression: the coefficients of
    irrational knots share their knots' radicals)."""
    return expr == U or any(_has_u(a) for a in expr.args)


def from_terms(terms: dict) -> sympy.Expr:
    return sympy.Add(*[c * U**k for k, c in sorted(terms.items()) if not (c.is_Rational and c == 0)])


def _short_exact(expr) -> str | None:
    if not _small(expr, 120):
        return None
    text = plain(expr)
    return text if len(text) <= EXACT_LIMIT else None


def _decimal(expr, digits: int = DIGITS) -> str:
    return real_decimal(as_real(expr if isinstance(expr, Real) else sympy.sympify(expr), decide_zero=False), digits)


def _is_rational(expr) -> bool:
    return isinstance(expr, (int,)) or getattr(expr, "is_Rational", False)


def show(value) -> str:
    """A value in plain text: exact where rational or short, ≈ a certified decimal otherwise."""
    if value is None:
        return ""
    if isinstance(value, PieceValue):
        return f"{value.text()} on {value.span_text()}"
    if isinstance(value, (tuple, list)) and value and all(isinstance(v, PieceValue) for v in value):
        return "; ".join(show(v) for v in value)
    if isinstance(value, (tuple, list)):
        return "(" + ", ".join(show(v) for v in value) + ")"
    if isinstance(value, Real):
        value = value.exact if value.exact is not None else value
        if isinstance(value, Real):
            return f"≈ {real_decimal(value, DIGITS)}"
    expr = sympy.sympify(value)
    if expr.is_Rational:
        return sympy.sstr(expr)
    if expr.free_symbols:
        return poly_text(expr)
    exact = _short_exact(expr)
    decimal = _decimal(expr)
    return f"{exact} ≈ {decimal}" if exact else f"≈ {decimal}"


def show_latex(value) -> str:
    """The LaTeX of a value (exact where rational or short, ``\\approx`` decimal otherwise)."""
    if value is None:
        return ""
    if isinstance(value, PieceValue):
        return _marked(value.latex(), value)
    if isinstance(value, (tuple, list)) and len(value) == 1 and isinstance(value[0], PieceValue):
        return _marked(rf"{value[0].latex()},\quad u \in {value[0].span_latex()}", value[0])
    if isinstance(value, (tuple, list)) and value and all(isinstance(v, PieceValue) for v in value):
        rows = r" \\[8pt] ".join(rf"\displaystyle {v.latex()} & u \in {v.span_latex()}" for v in value)
        return _marked(rf"\begin{{cases}} {rows} \end{{cases}}", *value)
    if isinstance(value, (tuple, list)):
        return r"\left(" + ",\\ ".join(show_latex(v) for v in value) + r"\right)"
    if isinstance(value, Real):
        value = value.exact if value.exact is not None else value
        if isinstance(value, Real):
            return rf"\approx {real_decimal(value, DIGITS)}"
    expr = sympy.sympify(value)
    if expr.is_Rational or expr.free_symbols:
        return poly_latex(expr) if expr.free_symbols else sympy.latex(expr)
    if _short_exact(expr):
        return rf"{sympy.latex(expr)} \approx {_decimal(expr)}"
    return rf"\approx {_decimal(expr)}"


def _marked(latex: str, *pieces) -> str:
    """``\\approx`` before a function written with decimal coefficients (as ≈ in text)."""
    return rf"\approx {latex}" if relation(*pieces) != "=" else latex


def poly_text(expr) -> str:
    """A polynomial in u, descending powers; irrational coefficients as 6-digit
    decimals, the whole then marked ``≈`` (so ``N = ≈ …`` is written ``N ≈ …``)."""
    body = poly_body(expr)
    return body if relation(expr) == "=" else f"≈ {body}"


def poly_body(expr) -> str:
    """:func:`poly_text` without its mark."""
    if isinstance(expr, tuple):
        expr = coefficients_polynomial(expr)
    found = u_terms(expr)
    if not found:
        return "0"
    terms = []
    for k, c in sorted(found.items(), reverse=True):
        if c.is_Symbol:  # a flagged undecided coefficient (coefficients_polynomial)
            text = f"[{c.name}]"
        else:
            text = sympy.sstr(c) if c.is_Rational else _decimal(c, 6) if not c.is_Float else sympy.sstr(c)
        negative = text.startswith("-")
        body = text[1:] if negative else text
        if k and body == "1":
            body = ""
        elif k and ("/" in body or "+" in body or " - " in body or "*" in body):
            body = f"({body})"
        power = "" if k == 0 else "u" if k == 1 else f"u^{k}"
        terms.append(("-" if negative else "+", (body + power) or "1"))
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return out + "".join(f" {sign} {body}" for sign, body in terms[1:])


def relation(*values) -> str:
    """``=`` before the LaTeX of polynomials (or pieces) whose coefficients are all
    shown exactly, ``\\approx`` when some are shown as 6-digit decimals."""
    for value in values:
        parts = (value.numerator, value.denominator) if isinstance(value, PieceValue) else (value,)
        for part in parts:
            if isinstance(part, tuple) or not all(c.is_Rational for c in u_terms(part).values()):
                return r"\approx"
    return "="


def poly_latex(expr) -> str:
    if isinstance(expr, tuple):
        expr = coefficients_polynomial(expr)
    found = u_terms(expr)
    if not found:
        return "0"
    if all(c.is_Rational for c in found.values()):
        return sympy.latex(from_terms(found), order="lex")
    expr = from_terms(found)
    text = poly_body(expr)
    for c in found.values():
        if c.is_Symbol:  # a flagged undecided coefficient: its text, upright
            shown = re.sub(r"\|x\| < 1e(-?\d+)", r"$|x| < 10^{\1}$", c.name)  # math, not text-mode '<'
            text = text.replace(f"[{c.name}]", rf"\left[\text{{{shown}}}\right]")
    return text.replace("*", r"\cdot ").replace("u^", "u^")


def number_json(value) -> dict:
    """``{"exact": <sympify-able string> | null, "decimal": <correctly rounded>}``."""
    if isinstance(value, Real):
        exact = value.exact
        if exact is None:
            try:
                return {"exact": None, "decimal": value.decimal(DIGITS)}
            except UndecidedZero as error:  # flagged: "decimal" stays a number
                return {"exact": None, "decimal": undecided_decimal(error.bound, DIGITS), "zero_not_proven": True,
                        "abs_bound": f"1e{power_above(error.bound)}"}
        value = exact
    expr = sympy.sympify(value)
    text = plain(expr)
    return {"exact": text if len(text) <= JSON_EXACT_LIMIT else None, "decimal": _decimal(expr)}


def value_json(value):
    if value is None:
        return None
    if isinstance(value, PieceValue):
        return {"span": [sympy.sstr(value.span[0]), sympy.sstr(value.span[1])], "closed": value.closed,
                "numerator": [number_json(c) for c in value.coefficients("num")],
                "denominator": [number_json(c) for c in value.coefficients("den")],
                "exact": value.text()}
    if isinstance(value, (tuple, list)):
        if value and all(isinstance(v, PieceValue) for v in value):
            return {"exact": "; ".join(f"{v.text()} on {v.span_text()}" for v in value),
                    "decimal": None, "pieces": [value_json(v) for v in value]}
        return [value_json(v) for v in value]
    if isinstance(value, str):
        return value
    if isinstance(value, sympy.Basic) and value.free_symbols:  # a polynomial in u
        return {"exact": plain(from_terms(u_terms(value))), "decimal": poly_body(value)}
    return number_json(value)



@dataclass(frozen=True)
class Step:
    """One step: what is done (plain text with the formula and its result), the
    same in LaTeX (math mode), and the step's exact value (a SymPy number, a
    :class:`PieceValue`, a tuple of them, or ``None`` for a statement)."""

    text: str
    latex: str
    value: Any = None

    def __post_init__(self):
        object.__setattr__(self, "text", tidy(self.text))  # the one notation: ^, N_{10,0}, one ≈
        object.__setattr__(self, "latex", re.sub(r"=\s*\\approx", r"\\approx", self.latex))

    def to_dict(self) -> dict:
        return {"text": self.text, "latex": self.latex, "value": value_json(self.value)}


