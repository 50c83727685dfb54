"""A face's trim data (:class:`core.exchange.occt_trims.TrimData`, or a .3dm face's trims) as a
Knotwork trimmed surface, and the one note on the faces whose trims could not be kept.

Pure numpy (no OCCT): it runs in the importing process, after the worker handed back plain data.
A loop of a closed (periodic) direction may be written a whole period away from the surface's
domain (OCCT's pcurves of a cylinder often run in [2 pi, 4 pi]); it is moved back by whole
periods, which changes no point of the face. Where consecutive pcurves leave a gap in (u, v) that
is one point on the surface (a pole), a straight pcurve bridges it. A pcurve that leaves the domain
(OCCT's IGES reader fits pcurves near poles that wander out of it) is refused, and its face
imported whole with the one note.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from core.design.model import SurfaceObject, TrimmedSurfaceObject, trimmed_object
from core.geometry.curve import BSplineCurve
from core.trim.model import GAP, TrimLoop, line_pcurve, oriented_trim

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


def _bridged(curves: list[BSplineCurve], surface: Any) -> list[BSplineCurve]:
    """The loop with a straight pcurve across each gap in (u, v) that is no gap on the surface:
    at a pole every u is the same point, and files leave the pcurves meeting there at different
    u (OCCT's IGES reader does). The bridge runs along the singular line, so no point of the
    face moves."""
    ends = [c.evaluate(np.array(c.domain)) for c in curves]
    size = max(float(np.max(np.ptp(np.vstack([c.control_points for c in curves]), axis=0))), 1e-300)
    net = surface.control_net.reshape(-1, 3)
    size3d = max(float(np.max(np.ptp(net, axis=0))), 1e-300)
    out: list[BSplineCurve] = []
    for k, curve in enumerate(curves):
        out.append(curve)
        here, there = ends[k][1], ends[(k + 1) % len(curves)][0]
        if np.linalg.norm(here - there) <= GAP * size:
            continue
        (u0, u1), (v0, v1) = surface.domain
        uu, vv = np.clip([here[0], there[0]], u0, u1), np.clip([here[1], there[1]], v0, v1)
        points = surface.evaluate(uu, vv)
        if np.linalg.norm(points[0, 0] - points[1, 1]) <= 1e-9 * size3d:
            out.append(line_pcurve(here, there))
    return out


def loop_of_data(loop: Sequence[CurveData], surface: Any) -> TrimLoop:
    curves = [curve_from_data(c) for c in loop]
    curves = [c if c.dimension == 2 else c.with_control_points(c.control_points[:, :2]) for c in curves]
    return TrimLoop(tuple(_bridged(_shifted(curves, surface), surface)))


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
