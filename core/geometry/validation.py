"""Boundary checks shared by curves and surfaces: control points, weights, closed knots,
derivative orders, point indices and (u, v) pairs of arguments."""
from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import (
    ControlPointError,
    DegreeError,
    DerivativeOrderError,
    KnotPeriodicityError,
    KnotValueError,
    ModeError,
    PointCountError,
    PointIndexError,
    SplineError,
    WeightError,
    describe,
)

FloatArray = NDArray[np.float64]
PAIR_ERRORS: dict[str, type[SplineError]] = {"degree": DegreeError, "mode": ModeError, "knots": KnotValueError}


def is_complex(value: Any) -> bool:
    """True for complex input (numpy would drop the imaginary part); False for anything that
    is not an array at all (ragged lists are refused by the conversion that follows)."""
    try:
        return bool(np.iscomplexobj(value))
    except (TypeError, ValueError, OverflowError):
        return False


def as_float_array(value: Any, name: str, error: type[Exception]) -> FloatArray:
    """``value`` as a new float array, or ``error`` naming ``name`` when it is not real numbers
    (text, ragged lists, complex numbers, whose imaginary part numpy would drop, or integers
    beyond the float range)."""
    if is_complex(value):
        raise error(f"{name}: must be real numbers, got {describe(value)}")
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise error(f"{name}: must be real numbers in a regular array, got {describe(value)}") from None
    return array


def check_order(order: object, name: str = "order") -> int:
    """A derivative order: an integer >= 0 (bool excluded)."""
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
        raise DerivativeOrderError(f"{name}: must be an integer >= 0, got {describe(order)}")
    return int(order)


def split_pair(value: Any, name: str) -> tuple[Any, Any]:
    """One value for both directions, or a pair ``(u, v)``; ``name`` picks the error kind."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (tuple, list)):
        if len(value) == 2:
            return value[0], value[1]
        want = "a pair (U, V) of knot vectors or None" if name == "knots" else "one value or a pair (u, v)"
        raise PAIR_ERRORS.get(name, SplineError)(f"{name}: give {want}, got {len(value)} values")
    return value, value


def replaced_point(points: FloatArray, index: Any, point: ArrayLike, name: str = "control_points") -> FloatArray:
    """A copy of ``points`` with the entry at ``index`` (an int, or an (i, j) pair for a net)
    set to ``point``, which must have the entry's shape."""
    lead = points.ndim - 1
    parts = index if isinstance(index, tuple) else (index,)
    if len(parts) != lead or any(isinstance(i, bool) or not isinstance(i, (int, np.integer)) for i in parts):
        raise PointIndexError(f"index: must be {'an integer' if lead == 1 else 'a pair of integers'}, "
                              f"got {describe(index)}")
    for i, size in zip(parts, points.shape):
        if not -size <= i < size:
            raise PointIndexError(f"index: {describe(index)} is outside the {'x'.join(map(str, points.shape[:lead]))} "
                                  f"control points")
    value = as_float_array(point, "point", ControlPointError)
    if value.shape != points.shape[lead:]:
        raise ControlPointError(f"point: must have {points.shape[-1]} coordinates like {name}, got shape {value.shape}")
    out = np.array(points)
    out[parts] = value
    return out


def first_bad(mask: NDArray[np.bool_]) -> tuple[int, ...]:
    """Index of the first True entry of ``mask``."""
    return tuple(int(i) for i in np.argwhere(mask)[0])


def index_text(name: str, index: tuple[int, ...]) -> str:
    return name + "".join(f"[{i}]" for i in index)


#: The largest coordinate, and weight times coordinate, the evaluator takes: points, derivatives,
#: power coefficients and homogeneous sums stay finite below it (a seeded run of degrees 1-10 on
#: uneven knots at 1e300 found every point finite); 1e308 overflowed to NaN with a RuntimeWarning.
MAX_ENGINE_COORDINATE = 1e300


def check_magnitude(points: FloatArray, weights: FloatArray, name: str = "control_points") -> None:
    """Raise :class:`ControlPointError` where ``|w x|`` or ``|x|`` exceeds MAX_ENGINE_COORDINATE."""
    size = np.abs(points).max(axis=-1)
    over = (size > MAX_ENGINE_COORDINATE) | (size * np.maximum(weights, 1.0) > MAX_ENGINE_COORDINATE)
    if over.any():
        index = first_bad(over)
        raise ControlPointError(f"{index_text(name, index)}: coordinates (times the weight) must be at most "
                                f"{MAX_ENGINE_COORDINATE:g} in size, or evaluation overflows; got "
                                f"{points[index].tolist()} with weight {float(weights[index])!r}")


def check_points(points: ArrayLike, ndim: int, name: str = "control_points",
                 dims: tuple[int, ...] = (2, 3)) -> FloatArray:
    """Control points as an array of ``ndim`` axes whose last axis has a length in ``dims``."""
    array = as_float_array(points, name, ControlPointError)
    if array.ndim != ndim or array.shape[-1] not in dims:
        want = "(n, d)" if ndim == 2 else "(nu, nv, 3)"
        raise ControlPointError(
            f"{name}: must be an array of shape {want} with d in {dims}, got shape {array.shape}")
    bad = ~np.isfinite(array)
    if bad.any():
        index = first_bad(bad)
        raise ControlPointError(f"{index_text(name, index[:-1])}: coordinates must be finite, "
                                f"got {array[index[:-1]].tolist()}")
    array.flags.writeable = False
    return array


def check_count(n: int, degree: int, name: str) -> None:
    """Raise :class:`PointCountError` unless ``n >= degree + 1``."""
    if n < degree + 1:
        raise PointCountError(
            f"{name}: degree {degree} needs at least {degree + 1} control points, got {n}")


def check_weights(weights: ArrayLike | None, shape: tuple[int, ...], name: str = "weights") -> FloatArray:
    """Weights of the given shape, finite and > 0; ``None`` means all ones."""
    if weights is None:
        array = np.ones(shape)
    else:
        array = as_float_array(weights, name, WeightError)
        if array.shape != shape:
            raise WeightError(f"{name}: must have shape {shape} (one per control point), "
                              f"got {array.shape}")
        bad = ~(np.isfinite(array) & (array > 0))
        if bad.any():
            index = first_bad(bad)
            raise WeightError(f"{index_text(name, index)}: must be finite and > 0, "
                              f"got {array[index]}")
    array.flags.writeable = False
    return array


def check_periodic(knots: FloatArray, n_user: int, degree: int, name: str = "knots") -> None:
    """A closed object's knot spacing must repeat with period ``n_user`` across the seam."""
    gaps = np.diff(knots)
    head, tail = gaps[: 2 * degree], gaps[n_user: n_user + 2 * degree]
    scale = max(1.0, float(np.abs(knots).max()))
    bad = np.flatnonzero(np.abs(head - tail) > 1e-12 * scale)
    if bad.size:
        i = int(bad[0])
        raise KnotPeriodicityError(
            f"{name}: a closed object needs knot spacing that repeats across the seam, "
            f"t[{i + 1}] - t[{i}] = {head[i]} but t[{i + n_user + 1}] - t[{i + n_user}] = {tail[i]}")


def wrap_rows(array: FloatArray, degree: int, axis: int = 0) -> FloatArray:
    """Append the first ``degree`` entries along ``axis`` (the closed-mode wrap)."""
    head = np.take(array, np.arange(degree), axis=axis)
    return np.concatenate([array, head], axis=axis)
