"""Splitting, reversal and reparametrisation along one direction, as linear maps.

``split`` inserts the cut until its multiplicity is the degree (A5.1), which puts a control
point on the curve there, and hands each side its rows of that map (The NURBS Book section 5.3);
each half is clamped at the cut and keeps its parameter range. ``reverse`` and ``reparametrize``
change only the parameterisation (seed 000: the shape does not depend on it).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from core.errors import EmptyDomainError, ParameterError
from core.geometry.direction import Direction

from .insertion import checked_value, insertion_map
from .maps import DirectionMap, Geometry, apply_map, direction_of, identity_map, unwrap_map

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)


def _open_geometry(geometry: Geometry, axis: int) -> Geometry:
    """A closed direction as an open one over its wrapped points (same shape)."""
    direction = direction_of(geometry, axis)
    return apply_map(geometry, axis, unwrap_map(direction)) if direction.mode == "closed" else geometry


def split_maps(direction: Direction, value: float) -> tuple[DirectionMap, DirectionMap]:
    """Maps to the part before and after ``value`` (an open or clamped direction)."""
    p = direction.degree
    low, high = direction.domain
    u = checked_value(direction, value)
    if not low < u < high:
        raise ParameterError(f"value: a split must lie inside the domain ({low}, {high}), got {value}")
    need = p - int(np.count_nonzero(direction.knots == u))
    dmap = insertion_map(direction, u, need) if need > 0 else identity_map(direction)
    assert dmap.knots is not None
    t = dmap.knots
    r = int(np.flatnonzero(t == u)[0])
    mode = "clamped" if direction.mode == "clamped" else "open"
    left = DirectionMap(dmap.matrix[:r], p, np.append(t[:r + p], u), mode)
    right = DirectionMap(dmap.matrix[r - 1:], p, np.insert(t[r:], 0, u), mode)
    return left, right


def split(geometry: Geometry, value: float, axis: int = 0) -> tuple[Geometry, Geometry]:
    """The parts of ``geometry`` before and after ``value`` in direction ``axis``; together they
    make the same shape. A closed direction is cut open at its seam first."""
    opened = _open_geometry(geometry, axis)
    left, right = split_maps(direction_of(opened, axis), value)
    return apply_map(opened, axis, left), apply_map(opened, axis, right)


def reversal_map(direction: Direction) -> DirectionMap:
    """Points in the opposite order, knots mirrored in the domain: ``t'_i = a + b - t_{N-1-i}``.
    A closed direction reverses its wrapped sequence: user point ``j`` is ``P_{(p-1-j) mod n}``."""
    p, n = direction.degree, direction.n_user
    low, high = direction.domain
    source = (p - 1 - np.arange(n)) % n if direction.mode == "closed" else np.arange(n)[::-1]
    matrix = sp.csr_matrix((np.ones(n), (np.arange(n), source)), shape=(n, n))
    knots = None if direction.generated else low + high - direction.knots[::-1]
    return DirectionMap(matrix, p, knots, direction.mode)


def reverse(geometry: Geometry, axis: int = 0) -> Geometry:
    """The same shape traversed the other way: ``C'(u) = C(a + b - u)`` on the same domain."""
    return apply_map(geometry, axis, reversal_map(direction_of(geometry, axis)))


def reparametrize(geometry: Geometry, domain: tuple[float, float], axis: int = 0) -> Geometry:
    """The same shape on ``domain = (a, b)``: the knots mapped affinely, the points unchanged."""
    direction = direction_of(geometry, axis)
    try:
        a, b = (float(x) for x in domain)
    except (TypeError, ValueError):
        raise ParameterError(f"domain: must be two numbers (a, b), got {domain!r}") from None
    if not (np.isfinite(a) and np.isfinite(b)):
        raise ParameterError(f"domain: must be finite, got ({a}, {b})")
    if not a < b:
        raise EmptyDomainError(f"domain: needs a < b, got ({a}, {b})")
    low, high = direction.domain
    t = direction.knots
    # the ends exactly, so that a clamped end keeps its multiplicity
    knots = np.where(t == low, a, np.where(t == high, b, a + (t - low) * ((b - a) / (high - low))))
    dmap = DirectionMap(identity_map(direction).matrix, direction.degree, knots, direction.mode)
    return apply_map(geometry, axis, dmap)
