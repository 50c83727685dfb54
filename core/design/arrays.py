"""The numeric arrays of a design file (control points, weights, knots, radii), checked with numpy.

A 10^6-point curve holds 3 million numbers; the schema validator spends ~60 µs on each, so the
loader validates the rest of the file against the schema with these arrays reduced to
``{"type": "array"}`` (see :func:`core.design.schema.structural_validator`) and checks the arrays
here, with the same rules and words as the schema (``must be of type number``, ``must be > 0``,
``must have at most 3 entries``) plus the representable range of :mod:`core.design.limits`.
Type tests run as C-level ``map`` calls over the flattened array, so the cost is a few
hundred nanoseconds per number; the slow search for the place of an error runs only on a
refused array.
"""
from __future__ import annotations

from dataclasses import dataclass
from itertools import chain
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .json_text import shown
from .limits import MAX_COORDINATE, MAX_KNOT, MAX_WEIGHT, MIN_WEIGHT

NUMBER_TYPES = frozenset({int, float})
FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ArraySpec:
    """Shape and value rules of one numeric field: ``depth`` nested lists, each level with at
    least ``min_items`` entries, the innermost with ``last`` (min, max) entries when given."""

    depth: int
    kind: str                       # "coordinate", "weight", "knot" or "radius"
    min_items: tuple[int, ...] = ()
    last: tuple[int, int] | None = None


CURVE_ARRAYS = {"control_points": ArraySpec(2, "coordinate", (2,), (2, 3)),
                "weights": ArraySpec(1, "weight"), "knots": ArraySpec(1, "knot")}
SURFACE_ARRAYS = {"control_points": ArraySpec(3, "coordinate", (2, 2), (3, 3)),
                  "weights": ArraySpec(2, "weight")}
KNOTS = ArraySpec(1, "knot")
RADII = ArraySpec(1, "radius")


class ArrayRefused(Exception):
    """Internal: the first problem of one array, as a finished message."""


def _index(path: str, flat_index: int, shape: tuple[int, ...]) -> str:
    return path + "".join(f"[{i}]" for i in np.unravel_index(flat_index, shape))


def _levels(value: Any, spec: ArraySpec, path: str) -> tuple[list[Any], tuple[int, ...]]:
    """Flatten ``depth`` levels of lists into one list of leaves, checking each level is a
    rectangular list with enough entries; returns the leaves and the array's shape."""
    level: list[Any] = [value]
    shape: list[int] = []
    for depth in range(spec.depth):
        if set(map(type, level)) - {list}:
            i = next(k for k, v in enumerate(level) if not isinstance(v, list))
            raise ArrayRefused(f"{_index(path, i, tuple(shape))}: must be of type array, got {shown(level[i])}")
        lengths = set(map(len, level))
        innermost = depth == spec.depth - 1
        low = spec.last[0] if innermost and spec.last else (spec.min_items[depth] if depth < len(spec.min_items)
                                                            else 0)
        high = spec.last[1] if innermost and spec.last else None
        if lengths and (min(lengths) < low or (high is not None and max(lengths) > high) or len(lengths) > 1):
            _refuse_lengths(level, low, high, path, tuple(shape))
        shape.append(lengths.pop() if lengths else 0)
        level = list(chain.from_iterable(level))
    return level, tuple(shape)


def _refuse_lengths(level: list[Any], low: int, high: int | None, path: str, shape: tuple[int, ...]) -> None:
    """The first entry of ``level`` with too few, too many or (for a rectangle) other entries."""
    lengths = np.fromiter(map(len, level), np.int64, len(level))
    for bad, rule in ((lengths < low, f"must have at least {low} entries"),
                      (lengths > (high if high is not None else np.inf), f"must have at most {high} entries")):
        if bad.any():
            i = int(np.argmax(bad))
            raise ArrayRefused(f"{_index(path, i, shape)}: {rule}, got {int(lengths[i])}")
    i = int(np.argmax(lengths != lengths[0]))
    raise ArrayRefused(f"{_index(path, i, shape)}: must have {int(lengths[0])} entries like the rows "
                       f"before it (the array must be rectangular), got {int(lengths[i])}")


def _numbers(leaves: list[Any], shape: tuple[int, ...], path: str) -> FloatArray:
    if set(map(type, leaves)) - NUMBER_TYPES:         # bool, str and None would convert silently
        i = next(k for k, v in enumerate(leaves) if type(v) not in NUMBER_TYPES)
        raise ArrayRefused(f"{_index(path, i, shape)}: must be of type number, got {shown(leaves[i])}")
    try:
        return np.array(leaves, dtype=float).reshape(shape)
    except OverflowError:                       # an integer literal beyond the float range
        i = next(k for k, v in enumerate(leaves) if type(v) is int and abs(v) > 1.7e308)
        raise ArrayRefused(f"{_index(path, i, shape)}: must be a finite number, got an integer of "
                           f"{len(str(abs(leaves[i])))} digits") from None


def _value_rules(array: FloatArray, kind: str, path: str) -> None:
    finite = np.isfinite(array)
    if not finite.all():
        i = int(np.argmin(finite.ravel()))
        raise ArrayRefused(f"{_index(path, i, array.shape)}: must be a finite number, got {array.flat[i]}")
    if kind in ("weight", "radius"):
        positive = array > 0
        if not positive.all():
            i = int(np.argmin(positive.ravel()))
            raise ArrayRefused(f"{_index(path, i, array.shape)}: must be > 0, got {array.flat[i]}")
    low, high, what = {"coordinate": (0.0, MAX_COORDINATE, "|x|"), "radius": (0.0, MAX_COORDINATE, "a radius"),
                       "knot": (0.0, MAX_KNOT, "|t|"), "weight": (MIN_WEIGHT, MAX_WEIGHT, "a weight")}[kind]
    size = np.abs(array)
    outside = (size > high) | ((size < low) & (kind == "weight"))
    if outside.any():
        i = int(np.argmax(outside.ravel()))
        bounds = f"from {low:g} to {high:g}" if kind == "weight" else f"at most {high:g}"
        raise ArrayRefused(f"{_index(path, i, array.shape)}: {what} must be {bounds} (the representable "
                           f"range of a design, README 'Design files: limits'), got {array.flat[i]:g}")


def numeric_array(value: Any, spec: ArraySpec, path: str) -> FloatArray:
    """``value`` as a float array following ``spec``; :class:`ArrayRefused` names the place."""
    leaves, shape = _levels(value, spec, path)
    array = _numbers(leaves, shape, path)
    _value_rules(array, spec.kind, path)
    return array


def object_arrays(obj: dict[str, Any], path: str) -> tuple[dict[str, Any], list[str]]:
    """The numeric fields of one object (``{"display.radii": ...}`` for radii) and the errors."""
    specs = CURVE_ARRAYS if obj.get("type") == "curve" else SURFACE_ARRAYS if obj.get("type") == "surface" else {}
    wanted: list[tuple[str, Any, ArraySpec]] = [(k, obj[k], s) for k, s in specs.items() if k in obj]
    knots = obj.get("knots")
    if obj.get("type") == "surface" and isinstance(knots, list) and len(knots) == 2:
        wanted += [(f"knots[{i}]", k, KNOTS) for i, k in enumerate(knots) if isinstance(k, list)]
    display = obj.get("display")
    if obj.get("type") == "curve" and isinstance(display, dict) and isinstance(display.get("radii"), list):
        wanted.append(("display.radii", display["radii"], RADII))
    arrays: dict[str, Any] = {}
    errors: list[str] = []
    for key, value, spec in wanted:
        if not isinstance(value, list):
            continue                                 # the schema names the wrong type
        try:
            arrays[key] = numeric_array(value, spec, f"{path}.{key}")
        except ArrayRefused as exc:
            errors.append(str(exc))
    return arrays, errors
