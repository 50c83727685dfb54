"""core.arithmetic: the number-field parser agrees with Python's own float arithmetic, and refuses clearly."""
from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.arithmetic import MAX_LENGTH, ParseError, evaluate, parse_number

# leaves as (our text, Python text with float literals, so Python never does exact-integer powers)
_LEAVES = st.one_of(
    st.integers(0, 99).map(lambda k: (str(k), f"{k}.0")),
    st.sampled_from(["0.5", "2.25", ".5", "7.", "1e-3", "2.5E2"]).map(lambda s: (s, s)),
    st.sampled_from([("pi", "math.pi"), ("e", "math.e")]),
)


def _extend(children: st.SearchStrategy) -> st.SearchStrategy:
    ops = st.sampled_from([("+", "+"), ("-", "-"), ("*", "*"), ("/", "/"), ("^", "**"), ("**", "**")])
    pair = st.tuples(children, ops, children).map(lambda t: (t[0][0] + t[1][0] + t[2][0], t[0][1] + t[1][1] + t[2][1]))
    wrap = children.map(lambda c: (f"({c[0]})", f"({c[1]})"))
    neg = children.map(lambda c: (f"-{c[0]}", f"-{c[1]}"))
    call = st.tuples(st.sampled_from(["sqrt", "sin", "cos", "tan", "exp"]), children).map(
        lambda t: (f"{t[0]}({t[1][0]})", f"math.{t[0]}({t[1][1]})"))
    spaced = children.map(lambda c: (f" {c[0]} ", f" {c[1]} "))
    return st.one_of(pair, wrap, neg, call, spaced)


EXPRESSIONS = st.recursive(_LEAVES, _extend, max_leaves=12)


def _python(text: str) -> float | None:
    """Python's value of the float expression, or None where Python fails or leaves the reals."""
    try:
        value = eval(text, {"__builtins__": {}, "math": math})   # the oracle, on generated text only
    except (ArithmeticError, ValueError):
        return None
    if isinstance(value, complex) or not math.isfinite(value):
        return None
    return float(value)


@settings(max_examples=400, deadline=None)
@given(EXPRESSIONS)
def test_the_parser_agrees_with_python(pair: tuple[str, str]) -> None:
    ours, theirs = pair
    expected = _python(theirs)
    if expected is None:
        with pytest.raises(ParseError):
            evaluate(ours)
    else:
        assert evaluate(ours) == expected


@pytest.mark.parametrize("text, value", [
    ("2*3", 6.0), ("1/3", 1 / 3), ("sqrt(2)", math.sqrt(2)), ("pi", math.pi), ("-2^2", -4.0),
    ("2^3^2", 512.0), ("2**-1", 0.5), ("1e-3", 0.001), ("(1 + 2) * 3", 9.0), ("deg(pi)", 180.0),
    ("rad(90)", math.pi / 2), ("--3", 3.0), ("abs(-2)", 2.0),
])
def test_known_values(text: str, value: float) -> None:
    assert parse_number(text) == value


def test_relative_offsets_apply_to_the_current_value() -> None:
    assert parse_number("+0.5", current=1.0) == 1.5
    assert parse_number("-0.5", current=1.0) == 0.5
    assert parse_number("*2", current=1.5) == 3.0
    assert parse_number("/4", current=2.0) == 0.5
    assert parse_number("*2+1", current=2.0) == 6.0           # the operator applies to all the rest
    assert parse_number(" =-0.5", current=3.0) == -0.5
    assert parse_number("-0.5") == -0.5                         # without a current value: absolute
    assert parse_number("3", current=7.0) == 3.0


@pytest.mark.parametrize("text, fragment", [
    ("2**", "expected a number, found the end at position 4"),
    ("(1+2", "expected ')', found the end at position 5"),
    ("2pi", "found 'pi' at position 2"),
    ("1 $ 2", "unexpected character '$' at position 3"),
    ("foo(1)", "unknown name 'foo'"),
    ("9**9**9", "too large"),
    ("9^9^9", "too large"),
    ("1/0", "division by zero at position 2"),
    ("sqrt(-1)", "not defined"),
    ("(-8)^(1/3)", "not a real number"),
    ("", "found nothing"),
    ("sin 2", "expected '(' after 'sin'"),
    ("(" * 40 + "1" + ")" * 40, "nesting deeper"),
    ("-" * 60 + "1", "nesting deeper"),
    ("1" * (MAX_LENGTH + 1), f"longer than {MAX_LENGTH}"),
    ("1e308*10", "not a finite real number"),
])
def test_bad_input_names_the_problem(text: str, fragment: str) -> None:
    with pytest.raises(ParseError) as info:
        parse_number(text)
    assert fragment in str(info.value)
    assert isinstance(info.value, ValueError)


def test_relative_input_errors() -> None:
    with pytest.raises(ParseError, match="division by zero"):
        parse_number("/0", current=1.0)
    with pytest.raises(ParseError, match=r"'\*\*'"):
        parse_number("**2", current=1.0)
    with pytest.raises(ParseError, match="at position 4"):
        parse_number("+2*", current=1.0)
    with pytest.raises(ParseError, match="not finite"):
        parse_number("+1", current=math.inf)


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="0123456789.eE+-*/^()piqrtsn ", max_size=40))
def test_any_text_gives_a_number_or_a_parse_error(text: str) -> None:
    try:
        value = parse_number(text, current=1.0)
    except ParseError as error:
        assert repr(text) in str(error) or len(text) > MAX_LENGTH
    else:
        assert math.isfinite(value)
