"""Dragging a curve by a point ON it: the point C(t) under the cursor follows the
mouse exactly, by the least change of the control points (Fowler & Bartels 1993, "Constraint-
based curve manipulation"; The NURBS Book §11.5), through :mod:`core.edit.point_on`.

A press within a few pixels of a visible curve's line (and not on a control point, which the
point drag takes first; no Shift or Ctrl) finds t (:func:`app.interaction.object_pick.curve_at`).
The control points that move (the support of C(t), at most p + 1) are marked while the button is
down. With Keep Ends (the default) an open curve's ends are two more constraints, C(a) and C(b)
where they were, whenever the drag's support reaches them (a clamped end is then its end point,
which stays): the curve no longer slides off the point it was snapped or joined to.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.edit.point_on import curve_basis, curve_point_support, move_curve_point, move_curve_points

from .object_pick import curve_at
from .on_object import OnObjectDrag


def held_ends(curve: Any, t: float) -> list[float]:
    """The ends of an open curve a drag at ``t`` would move (their basis rows share a point with
    ``t``'s): those Keep Ends holds. A closed curve has none."""
    if curve.mode == "closed":
        return []
    a, b = curve.domain
    rows = curve_basis(curve, [t, a, b]) != 0
    return [end for end, row in ((a, rows[1]), (b, rows[2])) if np.any(row & rows[0])]


class CurveDrag(OnObjectDrag):
    """A press within a few pixels of a visible curve's line drags the curve by C(t)."""

    name = "curve_drag"

    def find(self, x: float, y: float) -> tuple[int, tuple[float, ...]] | None:
        hit = curve_at(self.ctx.renderer, self.objects(), x, y)
        return None if hit is None else (hit[0], (hit[1],))

    def curve_at(self, x: float, y: float) -> tuple[int, float] | None:
        return curve_at(self.ctx.renderer, self.objects(), x, y)

    def solve(self, geometry: Any, params: tuple[float, ...], target: np.ndarray) -> Any:
        t, goal = params[0], target[: geometry.dimension]
        ends = held_ends(geometry, t) if self.keep_ends else []
        if not ends:
            return move_curve_point(geometry, t, goal)
        return move_curve_points(geometry, [t, *ends], np.vstack([goal, geometry.evaluate(ends)]))

    def support_of(self, geometry: Any, params: tuple[float, ...]) -> np.ndarray:
        t = params[0]
        support = curve_point_support(geometry, t)
        ends = held_ends(geometry, t) if self.keep_ends else []
        if not ends:
            return support
        rows = curve_basis(geometry, [t, *ends]) != 0
        moving = rows.any(axis=0)
        moving[np.flatnonzero(curve_basis(geometry, ends).max(axis=0) == 1.0)] = False   # a clamped end
        return np.flatnonzero(moving)

    def describe(self, params: tuple[float, ...]) -> str:
        return f"Drag curve at t = {params[0]:.4g}"
