"""Data points from text: one point per line, ``x y`` or ``x y z``, separated by spaces, tabs,
commas or semicolons (CSV). Blank lines and ``#`` comments are skipped; every data line must
have the width of the first one. A refusal names the line (1-based) and the rule, e.g.
``line 7: 'abc' is not a number``.

The text is read in chunks (:func:`parse_point_lines`) so a caller can show progress and stop
between chunks; :func:`read_point_text` reads it all at once. Each chunk goes through numpy's C
reader first and, only when that refuses it, through a line-by-line reader that names the line
at fault (both read separators the same way: empty fields between them are no numbers).
"""
from __future__ import annotations

import io
import re
import warnings
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError

FloatArray = NDArray[np.float64]
SEPARATORS = re.compile(r"[\s,;]+")
TO_SPACES = str.maketrans(",;", "  ")


class PointFileError(SplineError):
    """A line of a point file is not a row of 2 or 3 finite numbers of the file's width."""


def _numbers(line: str, number: int) -> list[float] | None:
    text = line.split("#", 1)[0].strip()
    if not text:
        return None
    values = []
    for field in filter(None, SEPARATORS.split(text)):
        try:
            value = float(field)
        except ValueError:
            raise PointFileError(f"line {number}: {field[:40]!r} is not a number") from None
        if not np.isfinite(value):
            raise PointFileError(f"line {number}: {field!r} is not a finite number")
        values.append(value)
    return values


def parse_point_lines(lines: Sequence[str], first_number: int = 1, width: int | None = None) -> FloatArray:
    """Rows (k, width) of the data lines among ``lines``, the first being line ``first_number``.

    ``width`` (2 or 3) is the file's width when an earlier chunk set it; else the first data
    line sets it. Returns a (0, width or 0) array when the chunk has no data line."""
    rows = _read_fast(lines)
    if rows is not None and rows.shape[1] in (2, 3) and rows.shape[1] == (width or rows.shape[1]) \
            and np.isfinite(rows).all():
        return rows
    return _read_checked(lines, first_number, width)     # finds the line at fault, or reads what is odd


def _read_fast(lines: Sequence[str]) -> FloatArray | None:
    """numpy's C reader (six times faster than a line loop) on a chunk; None when it refuses
    the chunk or finds no data line, so the checked reader can name the line."""
    text = "\n".join(lines).translate(TO_SPACES)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")             # "input contained no data" is a refusal here
            return np.loadtxt(io.StringIO(text), dtype=float, comments="#", ndmin=2)
    except (ValueError, UserWarning):
        return None


def _read_checked(lines: Sequence[str], first_number: int, width: int | None) -> FloatArray:
    rows: list[list[float]] = []
    for offset, line in enumerate(lines):
        number = first_number + offset
        values = _numbers(line, number)
        if values is None:
            continue
        if width is None:
            if len(values) not in (2, 3):
                raise PointFileError(f"line {number}: a point is 2 or 3 numbers (x y [z]), got {len(values)}")
            width = len(values)
        elif len(values) != width:
            raise PointFileError(f"line {number}: expected {width} numbers like the first point, got {len(values)}")
        rows.append(values)
    return np.array(rows, dtype=float).reshape(len(rows), width or 0)


def read_point_text(text: str, minimum: int = 2) -> FloatArray:
    """All points of a point file's text (at least ``minimum`` of them)."""
    points = parse_point_lines(text.splitlines())
    return check_point_count(points, minimum)


def check_point_count(points: FloatArray, minimum: int = 2) -> FloatArray:
    if points.shape[0] < minimum:
        raise PointFileError(f"points: a fit needs at least {minimum} points, the file has {points.shape[0]}")
    return points
