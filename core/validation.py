"""Boundary checks shared by curves and surfaces: control points, weights, closed knots."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import ControlPointError, KnotPeriodicityError, PointCountError, WeightError, describe

FloatArray = NDArray[np.float64]


def as_float_array(value: ArrayLike, name: str, error: type[Exception]) -> FloatArray:
    """``value`` as a float array, or ``error`` naming ``name`` when it is not numeric."""
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise error(f"{name}: must be numbers, got {describe(value)}") from None
    return array


def first_bad(mask: NDArray[np.bool_]) -> tuple[int, ...]:
    """Index of the first True entry of ``mask``."""
    return tuple(int(i) for i in np.argwhere(mask)[0])


def index_text(name: str, index: tuple[int, ...]) -> str:
    return name + "".join(f"[{i}]" for i in index)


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
