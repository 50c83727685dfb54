"""The published schema, the structural validator the loader runs, and error wording.

The loader validates a file against the schema with the numeric arrays (``$defs`` named in
:data:`NUMERIC_DEFS`) reduced to their container type; :mod:`core.design.arrays` checks those
arrays with numpy under the same rules. Errors are collected lazily and at most
:data:`MAX_ERRORS` of them (a file with 10^5 bad weights is refused as fast as one with one),
worded per rule with long values cut, and sorted in natural order (``weights[2]`` before
``weights[10]``).
"""
from __future__ import annotations

import copy
import json
import re
from itertools import islice
from typing import Any, Iterable

from .json_text import cut, shown
from .resources import resource

SCHEMA_PATH = resource("schema", "knotwork-design.schema.json")
MAX_ERRORS = 20
NUMERIC_DEFS = ("curve_points", "weights", "knots", "radii", "net", "net_weights", "knots_or_null")

_VALIDATORS: dict[str, Any] = {}


def published_schema() -> dict[str, Any]:
    schema: dict[str, Any] = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    return schema


def structural_schema() -> dict[str, Any]:
    """The published schema with each numeric array only required to be an array (or null)."""
    schema = copy.deepcopy(published_schema())
    for name in NUMERIC_DEFS:
        schema["$defs"][name] = {"type": schema["$defs"][name].get("type", "array")}
    return schema


def validator(kind: str = "structural") -> Any:
    """A cached Draft 2020-12 validator of the ``structural`` or the ``published`` schema."""
    if kind not in _VALIDATORS:
        import jsonschema

        schema = structural_schema() if kind == "structural" else published_schema()
        _VALIDATORS[kind] = jsonschema.Draft202012Validator(schema)
    return _VALIDATORS[kind]


def path_text(parts: Iterable[Any]) -> str:
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "file"


def schema_message(error: Any) -> str:
    kind, value, inst = error.validator, error.validator_value, error.instance
    shown_value = shown(inst)
    simple = {"exclusiveMinimum": "must be > {}", "minimum": "must be >= {}", "maximum": "must be <= {}",
              "type": "must be of type {}", "pattern": "must match {}", "maxLength": "must have at most {} characters",
              "minLength": "must have at least {} characters"}
    if kind in simple:
        got = f"{len(inst):,} characters" if kind in ("maxLength", "minLength") else shown_value
        return f"{simple[kind].format(_types(value) if kind == 'type' else value)}, got {got}"
    if kind in ("enum", "const"):
        allowed = value if kind == "enum" else [value]
        return f"must be one of {', '.join(cut(json.dumps(a)) for a in allowed)}, got {shown_value}"
    if kind == "required":
        return f"{cut(repr(error.message.split(' is a required')[0].strip(chr(39))))}: required field missing"
    if kind == "additionalProperties":
        extra = sorted(set(inst) - set(error.schema.get("properties", {})))
        return f"unknown field: {', '.join(cut(repr(k)) for k in extra[:5])} was unexpected"
    if kind == "minItems":
        return f"must have at least {value} entries, got {len(inst)}"
    if kind == "maxItems":
        return f"must have at most {value} entries, got {len(inst)}"
    return cut(error.message, 200)


def _types(value: Any) -> str:
    return value if isinstance(value, str) else " or ".join(value)


def schema_errors(data: Any, kind: str = "structural") -> list[str]:
    """At most MAX_ERRORS schema errors of ``data``, each ``place: rule, got value``."""
    errors = islice(validator(kind).iter_errors(data), MAX_ERRORS)
    return [f"{path_text(e.absolute_path)}: {schema_message(e)}" for e in errors]


_PART = re.compile(r"(\d+)")


def natural_key(message: str) -> list[Any]:
    """Sort key of an error line by its place, numbers compared as numbers."""
    place = message.split(": ", 1)[0]
    return [(0, int(p), "") if p.isdigit() else (1, 0, p) for p in _PART.split(place) if p]


def sorted_errors(errors: list[str]) -> list[str]:
    """Errors in natural order of their places, duplicates dropped, at most MAX_ERRORS."""
    unique = list(dict.fromkeys(errors))
    return sorted(unique, key=natural_key)[:MAX_ERRORS]
