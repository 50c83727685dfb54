"""Python source for values and calls, exact: what :mod:`knotwork.echo` writes into the console's
log and a macro file.

Floats are written with ``repr`` (the shortest text that reads back to the same double), numpy
arrays as nested lists of Python floats, so running a line rebuilds the same bits.
"""
from __future__ import annotations

import ast
import json
import math
from typing import Any

import numpy as np


def literal(value: Any) -> str:
    """``value`` as Python source that evaluates to an equal value (floats bit for bit)."""
    if isinstance(value, str):
        text = json.dumps(value, ensure_ascii=False)        # "seed cubic", as people write it
        return text if _reads_back(text, value) else repr(value)
    if value is None or isinstance(value, bool):
        return repr(value)
    if isinstance(value, (int, np.integer)):
        return repr(int(value))
    if isinstance(value, (float, np.floating)):
        number = float(value)
        if not math.isfinite(number):
            return f"float({repr(number)!r})"
        return repr(number)
    if isinstance(value, np.ndarray):
        return literal(value.tolist())
    if isinstance(value, tuple):
        inner = ", ".join(literal(v) for v in value)
        return f"({inner},)" if len(value) == 1 else f"({inner})"
    if isinstance(value, list):
        return "[" + ", ".join(literal(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{literal(k)}: {literal(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"no Python literal for {type(value).__name__}")


def call(verb: str, *args: Any, **kwargs: Any) -> str:
    """``knotwork.verb(args..., key=value...)``; keyword arguments that are None are left out."""
    parts = [literal(a) for a in args]
    parts += [f"{key}={literal(value)}" for key, value in kwargs.items() if value is not None]
    return f"knotwork.{verb}({', '.join(parts)})"


def _reads_back(text: str, value: str) -> bool:
    try:
        return bool(ast.literal_eval(text) == value)
    except (ValueError, SyntaxError):
        return False
