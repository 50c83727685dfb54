"""Edits of a trim: cut a hole along a projected curve (Trim with Curve), keep what a curve
encloses, split a surface in two by a curve, untrim one hole or all.

Each takes and gives values (:class:`TrimmedSurface`), so the editor pushes one command per
edit. A curve becomes a loop by :func:`core.trim.project.project_curve` (along the surface's
normal, or along the view); it must close and lie inside the trimmed part.
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .model import TrimError, TrimLoop, TrimmedSurface, domain_loop, oriented_trim
from .project import project_curve


def as_trimmed(surface: BSplineSurface | TrimmedSurface) -> TrimmedSurface:
    """A trimmed surface as it is; a plain surface trimmed by its domain's edges."""
    if isinstance(surface, TrimmedSurface):
        return surface
    return TrimmedSurface(surface, domain_loop(surface))


def curve_loop(trimmed: TrimmedSurface, curve: BSplineCurve, tolerance: float,
               direction: ArrayLike | None = None) -> TrimLoop:
    """The closed loop of a 3-D curve projected onto the surface (see the module)."""
    pcurve = project_curve(trimmed.surface, curve, tolerance, direction)
    ends = pcurve.evaluate(np.array(pcurve.domain))
    if np.linalg.norm(ends[0] - ends[1]) > 1e-9 * trimmed.domain_size:
        raise TrimError("curve: must be closed to trim with (its projection starts and ends apart)")
    return TrimLoop((pcurve,))


def trim_with_curve(surface: BSplineSurface | TrimmedSurface, curve: BSplineCurve, tolerance: float,
                    direction: ArrayLike | None = None, keep: Literal["outside", "inside"] = "outside"
                    ) -> TrimmedSurface:
    """Cut away what the projected curve encloses (``keep="outside"``: a new hole) or all the
    rest (``"inside"``: the curve's loop becomes the outer one; holes outside it go)."""
    import shapely

    trimmed = as_trimmed(surface)
    loop = curve_loop(trimmed, curve, tolerance, direction)
    if keep == "outside":
        return oriented_trim(trimmed.surface, trimmed.outer, list(trimmed.inner) + [loop])
    ring = shapely.Polygon(loop.ring(1e-5 * trimmed.domain_size))
    kept = [h for h, r in zip(trimmed.inner, trimmed.rings()[1:]) if ring.contains(shapely.Polygon(r))]
    return oriented_trim(trimmed.surface, loop, kept)


def split_by_curve(surface: BSplineSurface | TrimmedSurface, curve: BSplineCurve, tolerance: float,
                   direction: ArrayLike | None = None) -> tuple[TrimmedSurface, TrimmedSurface]:
    """The surface split along a closed curve: the part outside it and the part inside."""
    return (trim_with_curve(surface, curve, tolerance, direction, "outside"),
            trim_with_curve(surface, curve, tolerance, direction, "inside"))
