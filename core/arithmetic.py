"""A small, safe arithmetic parser for number fields (never ``eval``).

Grammar (recursive descent, one token of look-ahead)::

    expression := term (("+" | "-") term)*
    term       := unary (("*" | "/") unary)*
    unary      := ("+" | "-") unary | power
    power      := atom (("^" | "**") unary)?          # right-associative: 2^3^2 = 2^9
    atom       := number | "pi" | "e" | "tau" | name "(" expression ")" | "(" expression ")"

with the functions ``sqrt sin cos tan asin acos atan abs exp ln log10 deg rad`` (angles in radians;
``deg(x)`` turns radians into degrees, ``rad(x)`` degrees into radians). As in Python, ``-2^2``
is ``-4`` and ``2^-1`` is ``0.5``. Numbers are decimal, with an optional exponent: ``1e-3``.

Relative input: with a ``current`` value, text that starts with an operator applies it to the
current value and the whole rest: ``"+0.5"`` is ``current + 0.5``, ``"-0.5"`` is
``current - 0.5``, ``"*2"`` and ``"/4"`` scale it (``"*2+1"`` is ``current * 3``). A leading
``"="`` makes the rest absolute (``"=-0.5"`` is -0.5).

Every failure is a :class:`ParseError` naming the text, the 1-based position and what was
expected. Input over :data:`MAX_LENGTH` characters, nesting deeper than :data:`MAX_DEPTH`, and
results that are not finite real numbers (``9^9^9``, ``1/0``, ``sqrt(-1)``) are refused; all
arithmetic is in floats, so no input makes it hang.
"""
from __future__ import annotations

import math
import re
from typing import Callable

from core.errors import SplineError

MAX_LENGTH = 200
MAX_DEPTH = 32

_TOKEN = re.compile(r"\s*(?:(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_]\w*)"
                    r"|(?P<op>\*\*|[-+*/^()]))")
_CONSTANTS = {"pi": math.pi, "e": math.e, "tau": math.tau}
_FUNCTIONS: dict[str, Callable[[float], float]] = {
    "sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin,
    "acos": math.acos, "atan": math.atan, "abs": abs, "exp": math.exp, "ln": math.log,
    "log10": math.log10, "deg": math.degrees, "rad": math.radians,
}


class ParseError(SplineError):
    """Text that is not a valid number expression; ``position`` is 1-based (0 when none)."""

    def __init__(self, text: str, message: str, position: int = 0) -> None:
        where = f" at position {position}" if position else ""
        super().__init__(f"{text!r}: {message}{where}")
        self.text, self.position = text, position


def _tokens(text: str, start: int) -> list[tuple[str, str, int]]:
    """(kind, token, 1-based position) for each token from ``start``, then ("end", "", len + 1)."""
    out, index = [], start
    while index < len(text):
        if text[index:].strip() == "":
            break
        match = _TOKEN.match(text, index)
        if match is None or match.end() == index:
            position = index + len(text[index:]) - len(text[index:].lstrip()) + 1
            raise ParseError(text, f"unexpected character {text[position - 1]!r}", position)
        kind = match.lastgroup or "op"
        out.append((kind, match.group(kind), match.start(kind) + 1))
        index = match.end()
    out.append(("end", "", len(text) + 1))
    return out


class _Parser:
    def __init__(self, text: str, start: int) -> None:
        self.text, self.tokens, self.at, self.depth = text, _tokens(text, start), 0, 0

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.at]

    def take(self) -> tuple[str, str, int]:
        token = self.tokens[self.at]
        self.at += 1
        return token

    def fail(self, message: str, token: tuple[str, str, int] | None = None) -> ParseError:
        kind, value, position = token or self.peek()
        found = "the end" if kind == "end" else repr(value)
        return ParseError(self.text, f"{message}, found {found}", position)

    def checked(self, value: float, token: tuple[str, str, int]) -> float:
        if isinstance(value, complex) or not math.isfinite(value):
            raise ParseError(self.text, f"the result of {token[1]!r} is not a finite real number", token[2])
        return float(value)

    def expression(self) -> float:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.fail(f"nesting deeper than {MAX_DEPTH} levels")
        value = self.term()
        while self.peek()[1] in ("+", "-") and self.peek()[0] == "op":
            op = self.take()
            right = self.term()
            value = self.checked(value + right if op[1] == "+" else value - right, op)
        self.depth -= 1
        return value

    def term(self) -> float:
        value = self.unary()
        while self.peek()[1] in ("*", "/") and self.peek()[0] == "op":
            op = self.take()
            right = self.unary()
            if op[1] == "/" and right == 0:
                raise ParseError(self.text, "division by zero", op[2])
            value = self.checked(value * right if op[1] == "*" else value / right, op)
        return value

    def unary(self) -> float:
        if self.peek()[0] == "op" and self.peek()[1] in ("+", "-"):
            op = self.take()
            self.depth += 1
            if self.depth > MAX_DEPTH:
                raise self.fail(f"nesting deeper than {MAX_DEPTH} levels", op)
            value = self.unary()
            self.depth -= 1
            return -value if op[1] == "-" else value
        return self.power()

    def power(self) -> float:
        base = self.atom()
        if self.peek()[0] == "op" and self.peek()[1] in ("^", "**"):
            op = self.take()
            self.depth += 1
            if self.depth > MAX_DEPTH:
                raise self.fail(f"nesting deeper than {MAX_DEPTH} levels", op)
            exponent = self.unary()
            self.depth -= 1
            if base == 0 and exponent < 0:
                raise ParseError(self.text, "zero to a negative power", op[2])
            try:
                value = math.pow(base, exponent)
            except (OverflowError, ValueError):
                raise ParseError(self.text, "the power is too large or not a real number", op[2]) from None
            return self.checked(value, op)
        return base

    def atom(self) -> float:
        token = self.peek()
        kind, value, _ = token
        if kind == "number":
            self.take()
            return self.checked(float(value), token)
        if kind == "name":
            self.take()
            name = value.lower()
            if name in _CONSTANTS:
                return _CONSTANTS[name]
            if name not in _FUNCTIONS:
                raise ParseError(self.text, f"unknown name {value!r} (known: "
                                 f"{', '.join(sorted(_CONSTANTS) + sorted(_FUNCTIONS))})", token[2])
            if self.peek()[1] != "(":
                raise self.fail(f"expected '(' after {value!r}")
            argument = self.group()
            try:
                return self.checked(_FUNCTIONS[name](argument), token)
            except (ValueError, OverflowError):
                raise ParseError(self.text, f"{value}({argument!r}) is not defined", token[2]) from None
        if value == "(" and kind == "op":
            return self.group()
        raise self.fail("expected a number")

    def group(self) -> float:
        self.take()                                 # "("
        value = self.expression()
        if self.peek()[1] != ")":
            raise self.fail("expected ')'")
        self.take()
        return value


def evaluate(text: str, start: int = 0) -> float:
    """The value of the arithmetic expression ``text[start:]`` (no relative input); error
    positions count in the whole ``text``."""
    if not isinstance(text, str):
        raise ParseError(repr(text), "a number field's text must be a string")
    if len(text) > MAX_LENGTH:
        raise ParseError(text[:20] + "...", f"longer than {MAX_LENGTH} characters ({len(text)})")
    if not text[start:].strip():
        raise ParseError(text, "expected a number, found nothing", len(text) + 1)
    parser = _Parser(text, start)
    value = parser.expression()
    if parser.peek()[0] != "end":
        raise parser.fail("expected an operator or the end")
    return value


def parse_number(text: str, current: float | None = None) -> float:
    """The number a field's ``text`` means; relative to ``current`` when it starts with an
    operator (``+0.5``, ``-0.5``, ``*2``, ``/4``) and ``current`` is given; ``"=..."`` is absolute.

    >>> parse_number("2*pi/4") == 3.141592653589793 / 2, parse_number("+0.5", current=1.0)
    (True, 1.5)
    """
    if not isinstance(text, str):
        raise ParseError(repr(text), "a number field's text must be a string")
    first = len(text) - len(text.lstrip())
    lead = text[first:first + 1]
    if lead == "=":
        return evaluate(text, first + 1)
    if current is None or lead not in ("+", "-", "*", "/"):
        return evaluate(text)
    if text[first:first + 2] == "**":
        raise ParseError(text, "a relative value starts with one of + - * /, found '**'", first + 1)
    if not math.isfinite(current):
        raise ParseError(text, f"the current value {current!r} is not finite")
    value = evaluate(text, first + 1)
    if lead == "/" and value == 0:
        raise ParseError(text, "division by zero", first + 1)
    operations = {"+": float.__add__, "-": float.__sub__, "*": float.__mul__, "/": float.__truediv__}
    result = operations[lead](float(current), value)
    if not math.isfinite(result):
        raise ParseError(text, "the result is not a finite number")
    return float(result)
