"""A face's trim data (:class:`core.exchange.occt_trims.TrimData`, or a .3dm face's trims) as a
Knotwork trimmed surface, and the one note on the faces whose trims could not be kept.

Pure numpy (no OCCT): it runs in the importing process, after the worker handed back plain data.
A loop of a closed (periodic) direction may be written a whole period away from the surface's
domain (OCCT's pcurves of a cylinder often run in [2 pi, 4 pi]); it is moved back by whole
periods, which changes no point of the face.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from core.design.model import SurfaceObject, TrimmedSurfaceObject, trimmed_object
from core.geometry.curve import BSplineCurve
from core.trim.model import TrimLoop, oriented_trim

from .occt_knots import CurveData, curve_from_data

MAX_NAMED = 8


def _shifted(curves: list[BSplineCurve], surface: Any) -> list[BSplineCurve]:
    points = np.vstack([c.evaluate(np.linspace(*c.domain, 9)) for c in curves])
    shift = np.zeros(2)
    for axis, ((lo, hi), mode) in enumerate(zip(surface.domain, surface.mode)):
        if mode != "closed":
            continue
        period = hi - lo
        middle = 0.5 * (points[:, axis].min() + points[:, axis].max())
        shift[axis] = -period * round((middle - 0.5 * (lo + hi)) / period)
    if not shift.any():
        return curves
    return [c.with_control_points(c.control_points + shift) for c in curves]


def loop_of_data(loop: Sequence[CurveData], surface: Any) -> TrimLoop:
    curves = [curve_from_data(c) for c in loop]
    curves = [c if c.dimension == 2 else c.with_control_points(c.control_points[:, :2]) for c in curves]
    return TrimLoop(tuple(_shifted(curves, surface)))


def trimmed_of_data(plain: SurfaceObject, trim: Any) -> TrimmedSurfaceObject:
    """``plain`` with the loops of ``trim`` (raises a SplineError naming the broken rule)."""
    surface = plain.surface
    outer = loop_of_data(trim.outer, surface)
    inner = [loop_of_data(loop, surface) for loop in trim.inner]
    return trimmed_object(plain, oriented_trim(surface, outer, inner))


def trims_not_kept(dropped: Sequence[tuple[str, str]]) -> tuple[str, ...]:
    """One note naming the faces whose trims were not kept (at most MAX_NAMED, then a count) and
    the first reason, or no note."""
    if not dropped:
        return ()
    names = ", ".join(repr(name) for name, _ in dropped[:MAX_NAMED])
    more = f" and {len(dropped) - MAX_NAMED} more" if len(dropped) > MAX_NAMED else ""
    return (f"trims not kept on {len(dropped)} face(s), imported whole: {names}{more} "
            f"(first reason: {dropped[0][1]})",)
