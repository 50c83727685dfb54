"""Design file text -> JSON tree, with every refusal as one :class:`DesignFileError` line.

The parse is the C scanner of :mod:`json`; the float callback costs one call and one test per
number (a 10^6-point curve is 3 million numbers, ~0.2 s). Refused here, with line and column:
bytes that are not UTF-8 (a UTF-8 byte order mark is accepted and dropped), syntax errors,
``NaN`` / ``Infinity`` and float literals beyond the float range, nesting too deep, integers too
long for Python to convert; and duplicate keys, with their place in the tree (JSON leaves their
meaning open; we refuse them rather than let the last one win silently). Integers beyond the
float range are refused by :mod:`core.design.arrays`, which knows their field.
"""
from __future__ import annotations

import json
import math
import re
import sys
from typing import Any, Iterator

from core.errors import DesignFileError

BOM = "\ufeff"
LONG_INTEGER = re.compile(r"(?<!\d)\d{1000}")          # the lookbehind: one try per digit run
MAX_SHOWN = 60
# A valid design holds at most ~2 JSON objects per design object (itself, its display) and names
# of at most 200 characters; far more "{" than that is a file built to exhaust the parser (16
# million empty objects fit in 64 MB), refused before parsing.
MAX_BRACES = 250_000


def cut(text: str, limit: int = MAX_SHOWN) -> str:
    """``text`` shortened to ``limit`` characters, so a huge value never floods a message."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


def shown(value: Any) -> str:
    """A JSON value as a message shows it: containers by kind and size, scalars as JSON, cut."""
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    try:
        return cut(json.dumps(value))
    except (TypeError, ValueError):
        return cut(repr(value))


def line_column(text: str, offset: int) -> str:
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return f"line {line} column {column}"


class DuplicateKeys(dict):
    """A JSON object that repeated a key; ``repeated`` names the keys (the last value is kept)."""

    repeated: list[str]


def _object(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result = dict(pairs)
    if len(result) == len(pairs):
        return result
    seen: set[str] = set()
    marked = DuplicateKeys(result)
    marked.repeated = [k for k, _ in pairs if k in seen or seen.add(k)]  # type: ignore[func-returns-value]
    return marked


def decode(raw: str | bytes) -> str:
    """File bytes as text: UTF-8, with an optional byte order mark."""
    if isinstance(raw, bytes):
        try:
            raw = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise DesignFileError([f"file: not UTF-8 text (byte {exc.start})"]) from None
    return raw[1:] if raw.startswith(BOM) else raw


class _NonFinite(ValueError):
    """Internal: a literal that is not a finite float (``token`` as written)."""

    def __init__(self, token: str, message: str) -> None:
        super().__init__(message)
        self.token = token


def _reject_constant(token: str) -> float:
    raise _NonFinite(token, f"{token} is not a number JSON allows (numbers must be finite)")


def _finite_float(token: str, _float: Any = float, _finite: Any = math.isfinite) -> float:
    value = _float(token)
    if _finite(value):
        return value                          # the common case first: one call, one test
    raise _NonFinite(token, f"number {cut(token, 40)} is too large (numbers must be finite)")


def _token_place(text: str, token: str) -> str:
    match = re.search(r"(?<![\w.\"])" + re.escape(token) + r"(?![\w.])", text)
    return f" at {line_column(text, match.start())}" if match else ""


def parse_json(raw: str | bytes) -> Any:
    """The JSON tree of a design file; every refusal as DesignFileError with line and column."""
    text = decode(raw)
    braces = text.count("{")
    if braces > MAX_BRACES:
        raise DesignFileError([f"file: holds {braces:,} JSON objects (\"{{\"), more than any design of at most "
                               f"1000 objects can"])
    try:
        data = json.loads(text, object_pairs_hook=_object, parse_constant=_reject_constant,
                          parse_float=_finite_float)
    except json.JSONDecodeError as exc:
        raise DesignFileError([f"file: not valid JSON: {exc.msg} at line {exc.lineno} "
                               f"column {exc.colno}"]) from None
    except RecursionError:
        raise DesignFileError([f"file: nested too deeply to be a design{_deep_place(text)}"]) from None
    except _NonFinite as exc:
        raise DesignFileError([f"file: {exc}{_token_place(text, exc.token)}"]) from None
    except ValueError:                       # an integer literal longer than int() converts
        match = LONG_INTEGER.search(text)
        where = f" at {line_column(text, match.start())}" if match else ""
        raise DesignFileError([f"file: an integer of more than {sys.get_int_max_str_digits()} digits{where} "
                               f"(no number of a design is that long)"]) from None
    duplicates = [f"{path}: field {cut(json.dumps(key), 40)} is given twice" for path, key in _repeated_keys(data)]
    if duplicates:
        raise DesignFileError(duplicates)
    return data


BRACKET_OR_STRING = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]')
MAX_DEPTH_SHOWN = 64          # a design nests at most ~6 levels; deeper than this is named as the place


def _deep_place(text: str) -> str:
    """Where the nesting first goes deeper than any design does: `` (more than 64 levels of [ and {
    at line L column C)``, or nothing when the depth cannot be found (brackets inside strings are
    skipped)."""
    depth = 0
    for match in BRACKET_OR_STRING.finditer(text):
        char = match.group()
        if char in "[{":
            depth += 1
            if depth > MAX_DEPTH_SHOWN:
                return f" (more than {MAX_DEPTH_SHOWN} levels of [ and {{ at {line_column(text, match.start())})"
        elif char in "]}":
            depth -= 1
    return ""


def _repeated_keys(data: Any) -> Iterator[tuple[str, str]]:
    """(path, key) of each repeated key. Lists are entered only when they hold objects (the
    ``objects`` list): a dict inside a numeric array is refused by the type checks anyway, and
    a million-row array then costs nothing here."""
    stack: list[tuple[str, Any]] = [("file", data)]
    while stack:
        path, node = stack.pop()
        if isinstance(node, DuplicateKeys):
            yield from ((path, key) for key in node.repeated)
        if isinstance(node, dict):
            stack.extend((_join(path, k), v) for k, v in node.items() if isinstance(v, (dict, list)))
        elif isinstance(node, list) and node and isinstance(node[0], dict):
            stack.extend((f"{path}[{i}]", v) for i, v in enumerate(node) if isinstance(v, (dict, list)))


def _join(path: str, key: str) -> str:
    """``path.key``; a key that is not a plain name is quoted (and cut), so a message stays
    one short line whatever the file's keys hold."""
    shown = key if key.isidentifier() else cut(json.dumps(key), 40)
    return shown if path == "file" else f"{path}.{shown}"
