"""Tubes for STEP and IGES: a curve drawn as a tube of constant radius also goes out as the tube's
surface, a circle swept along the curve.

The circle (exact, rational quadratic: :func:`core.construct.conics.circle`) is placed at the
curve's start in the plane normal to its tangent and swept along the curve in the
rotation-minimizing frame (:func:`core.construct.sweep`, The NURBS Book section 10.4, sweep by
skinning); the sweep measures its own deviation from the exact tube, which the export reports.
The centre curve itself goes out unchanged (exact), so a STEP/IGES round trip keeps the design's
curve and adds the surface as ``"<name> (tube)"``.

A tube of per-point radii (``display.radii``) is not a constant circle swept: it goes out as its
centre curve only, and the report says so.
"""
from __future__ import annotations

import numpy as np

from core.construct import sweep
from core.construct.conics import circle
from core.design.model import CurveObject, DesignObject, SurfaceDisplay, SurfaceObject
from core.errors import SplineError
from core.geometry.curve import BSplineCurve

RELATIVE_TOLERANCE = 1e-4          # of the radius: the swept surface's distance from the exact tube


def tube_profile(rail: BSplineCurve, radius: float) -> BSplineCurve:
    """The exact circle of ``radius`` about the rail's start, in the plane normal to its tangent there."""
    low = rail.domain[0]
    points = rail.control_points
    if points.shape[1] == 2:
        points = np.column_stack([points, np.zeros(len(points))])
        rail = rail.with_control_points(points)
    start, tangent = (np.asarray(v, float).reshape(-1)[:3] for v in rail.derivatives(np.array([low]), 1))
    if not np.linalg.norm(tangent) > 0:
        raise SplineError("tube: the curve's tangent vanishes at its start; no normal plane for the circle")
    tangent = tangent / np.linalg.norm(tangent)
    helper = np.eye(3)[int(np.argmin(np.abs(tangent)))]
    normal = np.cross(tangent, helper)
    normal /= np.linalg.norm(normal)
    binormal = np.cross(tangent, normal)
    flat = circle(radius)
    placed = start + flat.control_points[:, :1] * normal + flat.control_points[:, 1:2] * binormal
    return BSplineCurve(placed, 2, knots=flat.knots, weights=flat.weights)


def tube_surfaces(objects: tuple[DesignObject, ...]) -> tuple[list[DesignObject], list[str], float | None]:
    """The swept surfaces of the objects' constant-radius tubes, notes for the report, and the
    largest measured deviation from an exact tube (``None`` where no tube was swept)."""
    surfaces: list[DesignObject] = []
    notes: list[str] = []
    worst: float | None = None
    for obj in objects:
        if not isinstance(obj, CurveObject):
            continue
        if obj.display.radii is not None:
            notes.append(f"object {obj.name!r}: a tube of varying radius goes as its centre curve only")
            continue
        radius = obj.display.tube_radius
        if radius <= 0:
            continue
        tolerance = RELATIVE_TOLERANCE * radius
        try:
            surface, error = sweep(tube_profile(obj.curve, radius), obj.curve, "rotation_minimizing", tolerance)
        except SplineError as exc:
            notes.append(f"object {obj.name!r}: its tube was not swept ({exc}); the centre curve goes alone")
            continue
        surfaces.append(SurfaceObject(f"{obj.name} (tube)", surface, SurfaceDisplay(color=obj.display.color,
                                                                                  visible=obj.display.visible)))
        notes.append(f"object {obj.name!r}: its tube of radius {radius:g} goes as surface {obj.name + ' (tube)'!r}, "
                     f"within {error:.3g} of the exact tube (tolerance {tolerance:.3g})")
        worst = error if worst is None else max(worst, error)
    return surfaces, notes, worst
