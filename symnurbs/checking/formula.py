"""A restricted grammar for claimed formulas and numbers (plain math or LaTeX).

A user's claim -- ``-36u^2+30u-11/2``, ``2(3u-1)^2``, ``2,53``,
``\\frac{-2{,}53(6u-1)^3}{22{,}74u^3+12{,}29u^2-7{,}5u+2{,}53}`` -- is read by a
small tokenizer and a recursive-descent parser that build SymPy objects
directly.  No user text ever reaches ``eval``, ``sympify`` or ``parse_expr``:
the only names are the variable ``u`` and ``sqrt``; everything else (other
names, attribute access, strings, lambdas, calls) is a
:class:`~symnurbs.errors.FormulaSyntaxError` naming the problem and its position.

Grammar (``·`` is explicit or implicit multiplication)::

    expr     := term (('+' | '-') term)*
    term     := unary (('*' | '/' | '\\cdot' | '\\times') unary | power)*
    unary    := ('+' | '-') unary | power
    power    := atom (('^' | '**') exponent | '²' | '³')?
    exponent := ('+' | '-') exponent | '{' expr '}' | power
    atom     := number | 'u' | '(' expr ')' | '[' expr ']' | '{' expr '}'
              | '\\left(' expr '\\right)' | ('sqrt' | '\\sqrt' ('[' n ']')?) atom
              | '\\frac' '{' expr '}' '{' expr '}'

Numbers are exact: ``2.53`` and ``2,53`` (a comma between two digits is a decimal
comma; LaTeX writes it ``2{,}53``) are 253/100.  A number with two separators
(``1,234.5``) is refused as ambiguous.  Every number remembers how it was
printed (its text and its count of decimals), which :mod:`symnurbs.verify` needs
to judge a rounded value.

>>> f = parse("-36u^2+30u-11/2")
>>> f.expr
-36*u**2 + 30*u - 11/2
>>> parse("2(3u-1)^2").expr.expand()
18*u**2 - 12*u + 2
>>> parse(r"\\frac{1}{2}\\left(6u-1\\right)^{2}").expr.expand()
18*u**2 - 6*u + 1/2
>>> [(n.text, n.value, n.decimals) for n in parse("2,53 - 7.5u").numbers]
[('2,53', Fraction(253, 100), 2), ('7.5', Fraction(15, 2), 1)]
>>> parse("__import__('os')")
Traceback (most recent call last):
...
symnurbs.errors.FormulaSyntaxError: unknown name '__import__' at position 1: only the variable u and sqrt(...) may appear in a formula
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Callable, Union

import sympy

from ..construction.basis import u as U
from ..errors import FormulaSyntaxError

__all__ = ["parse", "Formula", "Number", "MAX_LENGTH", "MAX_DEGREE"]

#: Longest accepted claim, in characters.
MAX_LENGTH = 2000
#: Highest accepted degree in u (and the largest exponent of an expression in u).
MAX_DEGREE = 64
#: Largest accepted size, in bits, of the constants a formula builds.
MAX_BITS = 100_000
_MAX_DEPTH = 100
_ROOT_INDICES = (2, 4, 8, 16)  # roots the certified decimals can enclose

# -- syntax tree -----------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Number:
    """A number as printed: ``text`` (``"2,53"``), exact ``value`` and the count
    of ``decimals`` after the separator (0 for integers)."""

    text: str
    value: Fraction
    decimals: int
    position: int

    @property
    def has_separator(self) -> bool:
        return any(c in self.text for c in ".,")


@dataclass(frozen=True, eq=False)
class Var:
    position: int


@dataclass(frozen=True, eq=False)
class Neg:
    operand: "Node"
    position: int


@dataclass(frozen=True, eq=False)
class Sum:
    """t_0 ± t_1 ± ...: ``terms`` pairs each term with its sign (+1 or -1).  Kept
    flat, not as a chain of binary nodes, so that a long sum never nests deep."""

    terms: tuple[tuple[int, "Node"], ...]
    position: int


@dataclass(frozen=True, eq=False)
class Product:
    """f_0 · f_1 / f_2 ...: ``factors`` pairs each factor with ``"*"`` or ``"/"``
    (the first always ``"*"``); implicit multiplication is ``"*"``."""

    factors: tuple[tuple[str, "Node"], ...]
    position: int
    operators: tuple[int, ...] = ()  # where each factor's operator stands (0: implicit or first)

    @property
    def has_division(self) -> bool:
        return any(op == "/" for op, _ in self.factors)


@dataclass(frozen=True, eq=False)
class Power:
    base: "Node"
    exponent: "Node"
    position: int


@dataclass(frozen=True, eq=False)
class Root:
    operand: "Node"
    index: int
    position: int


Node = Union[Number, Var, Neg, Sum, Product, Power, Root]

# -- tokens ----------------------------------------------------------------------


@dataclass(frozen=True)
class _Token:
    kind: str  # num var sqrt frac op open close end
    text: str
    position: int  # 1-based character position
    number: Number | None = None


_NUMBER = re.compile(r"\d+(?:(\.|,|\{,\})(\d+))?")
_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_COMMAND = re.compile(r"\\([A-Za-z]+|.)")
_OPS = {"+": "+", "-": "-", "\u2212": "-", "*": "*", "\u00b7": "*", "\u22c5": "*", "\u00d7": "*",
        "/": "/", "^": "^", "\u00b2": "²", "\u00b3": "³"}
_OPEN = {"(": ")", "[": "]", "{": "}"}
_SPACING = {",", ";", "!", " ", ":", "quad", "qquad"}


def _error(problem: str, position: int, hint: str = "") -> FormulaSyntaxError:
    """'<problem> at position <n>[: <hint>]' (positions count characters from 1)."""
    return FormulaSyntaxError(f"{problem} at position {position}" + (f": {hint}" if hint else ""))


def _tokenize(text: str) -> list[_Token]:
    tokens: list[_Token] = []
    i = 0
    while i < len(text):
        c = text[i]
        pos = i + 1
        if c.isspace():
            i += 1
            continue
        if text.startswith("**", i):  # Python's power, for users who type it
            tokens.append(_Token("op", "^", pos))
            i += 2
            continue
        if c in _OPS:
            tokens.append(_Token("op", _OPS[c], pos))
            i += 1
            continue
        match = _NUMBER.match(text, i)
        if match:
            i = _number_token(text, match, tokens)
            continue
        if c.isdigit():  # a non-ASCII digit such as '٣'
            raise _error(f"unexpected character {c!r}", pos)
        match = _NAME.match(text, i)
        if match:
            tokens.append(_name_token(match.group(), pos))
            i = match.end()
            continue
        if c == "\\":
            i = _command_token(text, i, tokens)
            continue
        if c in _OPEN:
            tokens.append(_Token("open", c, pos))
        elif c in ")]}":
            tokens.append(_Token("close", c, pos))
        elif c == ".":
            raise _error("stray '.'", pos, "a point is accepted only as a decimal point between two digits (no attribute access)")
        elif c == ",":
            raise _error("stray ','", pos, "a comma is accepted only as a decimal comma between two digits, as in 2,53")
        else:
            raise _error(f"unexpected character {c!r}", pos)
        i += 1
    tokens.append(_Token("end", "", len(text) + 1))
    return tokens


def _number_token(text: str, match: re.Match, tokens: list[_Token]) -> int:
    start, end = match.start(), match.end()
    rest = text[end:end + 4]
    if re.match(r"(\.|,|\{,\})\d", rest):
        raise _error(
            f"ambiguous number {re.match(r'[0-9.,{}]+', text[start:]).group()!r}", start + 1,
            "a number may have one decimal separator (a decimal point or a decimal comma, "
            "no thousands separator)",
        )
    raw = match.group()
    digits = match.group(2) or ""
    whole = raw[: len(raw) - len(digits) - len(match.group(1) or "")]
    value = Fraction(int(whole + digits), 10 ** len(digits))
    shown = raw.replace("{,}", ",")
    tokens.append(_Token("num", shown, start + 1, Number(shown, value, len(digits), start + 1)))
    return end


def _name_token(name: str, pos: int) -> _Token:
    if name == "u":
        return _Token("var", name, pos)
    if name == "sqrt":
        return _Token("sqrt", name, pos)
    raise _error(f"unknown name {name!r}", pos, "only the variable u and sqrt(...) may appear in a formula")


def _command_token(text: str, i: int, tokens: list[_Token]) -> int:
    match = _COMMAND.match(text, i)
    pos = i + 1
    if not match:
        raise _error("a backslash must start a LaTeX command such as \\frac", pos)
    name = match.group(1)
    end = match.end()
    if name in _SPACING:
        return end
    if name in ("frac", "dfrac", "tfrac"):
        tokens.append(_Token("frac", name, pos))
    elif name in ("cdot", "times"):
        tokens.append(_Token("op", "*", pos))
    elif name == "sqrt":
        tokens.append(_Token("sqrt", "\\sqrt", pos))
    elif name in ("left", "right"):
        while end < len(text) and text[end].isspace():
            end += 1
        bracket = text[end:end + 1]
        if name == "left" and bracket in "([":
            tokens.append(_Token("open", bracket, end + 1))
        elif name == "right" and bracket in ")]":
            tokens.append(_Token("close", bracket, end + 1))
        else:
            raise _error(f"\\{name} must be followed by a parenthesis or a bracket", pos)
        return end + 1
    else:
        raise _error(f"unknown LaTeX command \\{name}", pos)
    return end


# -- parser ----------------------------------------------------------------------


class _Parser:
    def __init__(self, tokens: list[_Token]):
        self.tokens = tokens
        self.at = 0
        self.depth = 0

    @property
    def token(self) -> _Token:
        return self.tokens[self.at]

    def take(self) -> _Token:
        token = self.tokens[self.at]
        self.at += 1
        return token

    def expect_close(self, opener: _Token) -> None:
        token = self.token
        if token.kind != "close" or token.text != _OPEN[opener.text]:
            found = "the end of the formula" if token.kind == "end" else repr(token.text)
            raise _error(f"expected {_OPEN[opener.text]!r} to close {opener.text!r} from position "
                         f"{opener.position}, found {found}", token.position)
        self.take()

    def nested(self):
        self.depth += 1
        if self.depth > _MAX_DEPTH:
            raise _error(f"the formula is nested more than {_MAX_DEPTH} levels deep", self.token.position)

    def parse(self) -> Node:
        if self.token.kind == "end":
            raise FormulaSyntaxError("the formula is empty")
        node = self.expr()
        if self.token.kind != "end":
            token = self.token
            raise _error(f"unexpected {token.text!r}", token.position)
        return node

    def expr(self) -> Node:
        self.nested()
        start = self.token.position
        terms = [(1, self.term())]
        while self.token.kind == "op" and self.token.text in "+-":
            sign = 1 if self.take().text == "+" else -1
            terms.append((sign, self.term()))
        self.depth -= 1
        return terms[0][1] if len(terms) == 1 else Sum(tuple(terms), start)

    def term(self) -> Node:
        start = self.token.position
        factors, operators = [("*", self.unary())], [0]
        while True:
            token = self.token
            if token.kind == "op" and token.text in "*/":
                self.take()
                factors.append((token.text, self.unary()))
                operators.append(token.position)
            elif token.kind in ("num", "var", "sqrt", "frac", "open"):
                factors.append(("*", self.power()))
                operators.append(0)
            else:
                if len(factors) == 1:
                    return factors[0][1]
                return Product(tuple(factors), start, tuple(operators))

    def unary(self) -> Node:
        token = self.token
        if token.kind == "op" and token.text in "+-":
            self.take()
            self.nested()
            operand = self.unary()
            self.depth -= 1
            return operand if token.text == "+" else Neg(operand, token.position)
        return self.power()

    def power(self) -> Node:
        base = self.atom()
        token = self.token
        if token.kind == "op" and token.text == "^":
            self.take()
            self.nested()
            exponent = self.unary()  # the exponent may carry a sign: 2^-3
            self.depth -= 1
            return Power(base, exponent, token.position)
        if token.kind == "op" and token.text in "²³":
            self.take()
            two_or_three = Number(token.text, Fraction(2 if token.text == "²" else 3), 0, token.position)
            return Power(base, two_or_three, token.position)
        return base

    def atom(self) -> Node:
        token = self.take()
        if token.kind == "num":
            return token.number
        if token.kind == "var":
            return Var(token.position)
        if token.kind == "open":
            inner = self.expr()
            self.expect_close(token)
            return inner
        if token.kind == "frac":
            numerator = self.braced(token)
            denominator = self.braced(token)
            return Product((("*", numerator), ("/", denominator)), token.position, (0, token.position))
        if token.kind == "sqrt":
            return self.root(token)
        found = "the end of the formula" if token.kind == "end" else repr(token.text)
        raise _error(f"expected a number, u, sqrt(...) or a parenthesis, found {found}", token.position)

    def braced(self, command: _Token) -> Node:
        token = self.token
        if token.kind != "open" or token.text != "{":
            raise _error(f"\\{command.text} needs two arguments in braces, as in \\frac{{1}}{{2}}", token.position)
        self.take()
        inner = self.expr()
        self.expect_close(token)
        return inner

    def root(self, token: _Token) -> Root:
        index = 2
        if token.text == "\\sqrt" and self.token.kind == "open" and self.token.text == "[":
            opener = self.take()
            number = self.token
            if number.kind != "num" or number.number.decimals or int(number.number.value) not in _ROOT_INDICES:
                raise _error(f"a root index must be one of {', '.join(map(str, _ROOT_INDICES))}", number.position)
            index = int(self.take().number.value)
            self.expect_close(opener)
        if self.token.kind != "open":
            raise _error("sqrt needs its argument in parentheses, as in sqrt(2)", self.token.position)
        return Root(self.atom(), index, token.position)


# -- building SymPy objects --------------------------------------------------------


@dataclass(frozen=True)
class _Size:
    degree: int
    bits: int


def _constant_value(node: Node) -> sympy.Expr:
    """The exact value of a node that must not contain u (an exponent)."""
    value = _build(node, lambda n: sympy.Rational(n.value.numerator, n.value.denominator))
    if value.has(U):
        raise _error("an exponent must be a number, not an expression in u", _position(node))
    return value


def _position(node: Node) -> int:
    return node.position


def _size(node: Node) -> _Size:
    """A bound on the degree in u and on the bits of the constants of ``node``,
    checked before anything is built so that ``9^9^9`` costs nothing."""
    if isinstance(node, Number):
        return _Size(0, node.value.numerator.bit_length() + node.value.denominator.bit_length())
    if isinstance(node, Var):
        return _Size(1, 1)
    if isinstance(node, Neg):
        return _size(node.operand)
    if isinstance(node, Root):
        return _size(node.operand)
    if isinstance(node, Sum):
        sizes = [_size(t) for _, t in node.terms]
        return _checked(_Size(max(z.degree for z in sizes), sum(z.bits for z in sizes) + len(sizes)), node)
    if isinstance(node, Product):
        sizes = [_size(f) for _, f in node.factors]
        return _checked(_Size(sum(z.degree for z in sizes), sum(z.bits for z in sizes)), node)
    base = _size(node.base)
    exponent_size = _size(node.exponent)
    if exponent_size.bits > 64:
        raise _error("the exponent is too large", node.position)
    e = _constant_value(node.exponent)
    if not e.is_Rational:
        raise _error(f"an exponent must be a rational number, got {e}", node.position)
    if base.degree and not (e.is_Integer and 0 <= e <= MAX_DEGREE):
        raise _error(
            f"a power of an expression in u needs a whole exponent from 0 to {MAX_DEGREE}, got {e}",
            node.position,
        )
    if abs(e.p) > 4 * MAX_BITS:
        raise _error("the exponent is too large", node.position)
    return _checked(_Size(base.degree * abs(int(e.p)), base.bits * max(1, abs(int(e.p)))), node)


def _checked(size: _Size, node: Node) -> _Size:
    if size.degree > MAX_DEGREE:
        raise _error(f"the formula's degree in u exceeds {MAX_DEGREE}", node.position)
    if size.bits > MAX_BITS:
        raise _error(f"the formula's numbers grow beyond {MAX_BITS} bits", node.position)
    return size


def _build(node: Node, number: Callable[[Number], sympy.Expr]) -> sympy.Expr:
    if isinstance(node, Number):
        return number(node)
    if isinstance(node, Var):
        return U
    if isinstance(node, Neg):
        return -_build(node.operand, number)
    if isinstance(node, Sum):
        return sympy.Add(*[sign * _build(t, number) for sign, t in node.terms])
    if isinstance(node, Product):
        value = sympy.S.One
        for (op, factor), at in zip(node.factors, node.operators):
            f = _build(factor, number)
            if op == "/":
                if f == 0:
                    raise _error("division by zero", at)
                f = 1 / f
            value = value * f
        return value
    if isinstance(node, Root):
        radicand = _build(node.operand, number)
        if radicand.has(U):
            raise _error("a root of an expression in u is not supported (claims are rational in u)", node.position)
        if radicand.is_negative:
            raise _error(f"the root of a negative number ({radicand})", node.position)
        return sympy.root(radicand, node.index)
    base = _build(node.base, number)
    e = _constant_value(node.exponent)
    if base == 0 and e < 0:
        raise _error("division by zero (0 to a negative power)", node.position)
    if not e.is_Integer:
        if e.q not in _ROOT_INDICES:
            raise _error(f"a fractional exponent must have denominator {', '.join(map(str, _ROOT_INDICES))}; "
                         f"got {e}", node.position)
        if not base.is_positive:
            raise _error(f"a fractional power needs a positive base, got {base}", node.position)
    return sympy.Pow(base, e)


# -- the public object -------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Formula:
    """A parsed claim: its ``text``, syntax ``tree`` and printed ``numbers``."""

    text: str
    tree: Node
    numbers: tuple[Number, ...] = field(repr=False)

    @cached_property
    def expr(self) -> sympy.Expr:
        """The exact SymPy value, every printed number taken at face value."""
        return self.build()

    def build(self, number: Callable[[Number], sympy.Expr] | None = None, node: Node | None = None) -> sympy.Expr:
        """Build the SymPy object of ``node`` (default: the whole tree), mapping each
        printed :class:`Number` through ``number`` (default: its exact value)."""
        exact = lambda n: sympy.Rational(n.value.numerator, n.value.denominator)  # noqa: E731
        return _build(self.tree if node is None else node, number or exact)

    @property
    def is_constant(self) -> bool:
        return not self.expr.has(U)

    def parts(self) -> tuple[Node, Node | None]:
        """(numerator, denominator) when the formula is a quotient at the top
        level, as the thesis prints x(u) and R_{i,p}; else (tree, None)."""
        tree = self.tree
        if isinstance(tree, Product) and len(tree.factors) == 2 and tree.factors[1][0] == "/":
            return tree.factors[0][1], tree.factors[1][1]
        return tree, None


def parse(text: str) -> Formula:
    """Parse a claimed formula or number; raise :class:`FormulaSyntaxError` naming
    the problem and its position on anything outside the grammar."""
    if not isinstance(text, str):
        raise FormulaSyntaxError(f"a formula must be text, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise FormulaSyntaxError(
            f"the formula is too long: {len(text)} characters, at most {MAX_LENGTH} are accepted"
        )
    tokens = _tokenize(text)
    tree = _Parser(tokens).parse()
    _size(tree)
    formula = Formula(text, tree, tuple(t.number for t in tokens if t.kind == "num"))
    formula.expr  # build now: division by zero, roots of negatives
    return formula
