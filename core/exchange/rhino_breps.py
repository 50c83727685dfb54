"""The faces of a .3dm Brep with their trims, as far as rhino3dm lets them be read.

rhino3dm (8.35) gives a Brep's faces (``BrepFace.ToNurbsSurface``), their loops
(``BrepFace.Loops``, ``BrepLoop.LoopType``) and each loop's trims, but a trim
(``BrepTrim``) exposes only its edge index, its vertices and ``IsReversed``: not its 2-D curve.
So each trim's pcurve is recovered by projecting its 3-D edge (``BrepEdge.ToNurbsCurve``) onto the
face's NURBS surface along the normal (:func:`core.trim.project.project_curve`, within
:data:`TOLERANCE` of the surface's size); a trim with no edge (a singular trim at a pole) is
bridged like OCCT's (:mod:`core.exchange.trim_import`). On a closed surface the projected samples
are unwrapped across the seam, and a seam edge used twice is put on the side that continues its
loop. What does not come back: the trims' own pcurves (so a trim is exact only to the
tolerance), the edges' tolerances, and faces whose loops break a rule (imported whole, named in
the import's one note).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.design.model import PALETTE, SurfaceDisplay, SurfaceObject, trimmed_object
from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.trim.model import GAP, TrimLoop, oriented_trim, reverse_curve
from core.trim.project import project_curve, seam_periods

from .trim_import import _bridged, _shifted

TOLERANCE = 1e-6


def _period_shifts(surface: BSplineSurface) -> list[np.ndarray]:
    shifts = [np.zeros(2)]
    for axis, period in enumerate(seam_periods(surface)):
        if period:
            step = np.zeros(2)
            step[axis] = period
            shifts += [s + d for s in list(shifts) for d in (step, -step)]
    return shifts


def _chained(pcurves: list[BSplineCurve], surface: BSplineSurface) -> list[BSplineCurve]:
    """Each pcurve moved by whole periods where that makes it start where the one before ends."""
    out = [pcurves[0]]
    size = max(float(np.max(np.ptp(np.array(surface.domain), axis=1))), 1e-300)
    for curve in pcurves[1:]:
        end = out[-1].evaluate(np.array([out[-1].domain[1]]))[0]
        start = curve.evaluate(np.array([curve.domain[0]]))[0]
        best = min(_period_shifts(surface), key=lambda s: float(np.linalg.norm(start + s - end)))
        if best.any() and np.linalg.norm(start + best - end) <= GAP * size:
            curve = curve.with_control_points(curve.control_points + best)
        out.append(curve)
    return out


def face_loops(r3: Any, brep: Any, face: Any, surface: BSplineSurface) -> tuple[TrimLoop, list[TrimLoop]]:
    from .rhino import curve_from_rhino

    tol = TOLERANCE * max(float(np.linalg.norm(np.ptp(surface.control_net.reshape(-1, 3), axis=0))), 1e-300)
    outer: TrimLoop | None = None
    inner: list[TrimLoop] = []
    for loop in face.Loops:
        pcurves = []
        for trim in loop.Trims:
            if trim.EdgeIndex < 0:
                continue                         # a singular trim: bridged below
            edge = curve_from_rhino(brep.Edges[trim.EdgeIndex].ToNurbsCurve(), {})
            edge = reverse_curve(edge) if trim.IsReversed else edge
            pcurves.append(project_curve(surface, edge, tol))
        if not pcurves:
            raise SplineError("a loop of the face has no edges")
        curves = _bridged(_shifted(_chained(pcurves, surface), surface), surface)
        if loop.LoopType == r3.BrepLoopType.Outer:
            outer = TrimLoop(tuple(curves))
        else:
            inner.append(TrimLoop(tuple(curves)))
    if outer is None:
        raise SplineError("the face has no outer loop")
    return outer, inner


def brep_objects(r3: Any, brep: Any, label: str, color: str | None, dropped: list[tuple[str, str]],
                 first: int = 1) -> list[SurfaceObject]:
    """Each face of ``brep`` as a (trimmed) surface named "<label> face N" ("face N" when the
    label is empty); a face whose trims
    could not be kept comes whole, listed in ``dropped``."""
    from .rhino import surface_from_rhino

    out: list[SurfaceObject] = []
    for k, face in enumerate(brep.Faces):
        name = f"{label} face {first + k}" if label else f"face {first + k}"
        surface = surface_from_rhino(face.ToNurbsSurface(), {})
        plain = SurfaceObject(name, surface, SurfaceDisplay(color=color or PALETTE[k % len(PALETTE)]))
        try:
            outer, inner = face_loops(r3, brep, face, surface)
            trimmed = oriented_trim(surface, outer, inner)
        except SplineError as exc:
            dropped.append((name, str(exc)))
            out.append(plain)
            continue
        out.append(plain if trimmed.is_natural() else trimmed_object(plain, trimmed))
    return out
