"""A face's trim through OpenCASCADE, both ways, as plain data.

Import (:func:`face_trim_data`): a face whose surface is not a B-spline is first converted with
``BRepBuilderAPI_NurbsConvert``, which carries the pcurves onto the new surface's parameters
(``GeomConvert`` alone changes a cylinder's or a sphere's parametrization, so the file's pcurves
would no longer fit). Each wire is walked in order (``BRepTools_WireExplorer``), each edge's
pcurve read with ``BRep_Tool.CurveOnSurface`` over the edge's range on the face and converted to
a B-spline with ``Geom2dConvert`` (lines and conics exactly), reversed where the edge is. The
outer wire is ``BRepTools.OuterWire``. A face whose one wire runs along its domain's edges is
not trimmed at all.

Export (:func:`face_of_trim`): edges made from each pcurve on the surface
(``BRepBuilderAPI_MakeEdge(Geom2d curve, surface)``, 3-D curves by ``BRepLib.BuildCurves3d``),
chained into wires, the face made from the outer wire and the holes added
(``BRepBuilderAPI_MakeFace``), then mended with ``ShapeFix_Face``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from core.errors import SplineError

from .occt_knots import CurveData, Knots

FloatArray = Any


@dataclass(frozen=True)
class TrimData:
    """The loops of a face as plain data: the outer one and the holes, each a list of 2-D pcurves."""

    outer: tuple[CurveData, ...]
    inner: tuple[tuple[CurveData, ...], ...]


def _curve2d_data(geom: Any) -> CurveData:
    n = geom.NbPoles()
    poles = np.array([[(q := geom.Pole(i)).X(), q.Y()] for i in range(1, n + 1)], float)
    weights = np.array([geom.Weight(i) for i in range(1, n + 1)], float) if geom.IsRational() else None
    knots = Knots(np.array([geom.Knot(i) for i in range(1, geom.NbKnots() + 1)], float),
                  np.array([geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)], np.int64),
                  bool(geom.IsPeriodic()))
    return CurveData(poles, weights, geom.Degree(), knots)


def _pcurve(edge: Any, face: Any) -> CurveData:
    """The edge's pcurve on the face as a B-spline, in the wire's direction."""
    from OCP.BRep import BRep_Tool
    from OCP.Geom2d import Geom2d_BSplineCurve, Geom2d_TrimmedCurve
    from OCP.Geom2dConvert import Geom2dConvert
    from OCP.TopAbs import TopAbs_REVERSED

    curve = BRep_Tool.CurveOnSurface_s(edge, face, 0.0, 0.0)
    if curve is None:
        raise SplineError("an edge of the face has no curve in the face's (u, v) domain")
    first, last = BRep_Tool.Range_s(edge, face)
    base = curve
    while isinstance(base, Geom2d_TrimmedCurve):
        base = base.BasisCurve()
    if isinstance(base, Geom2d_BSplineCurve):
        piece = base.Copy()
        if (first, last) != (base.FirstParameter(), base.LastParameter()):
            piece.Segment(first, last)
    else:
        piece = Geom2dConvert.CurveToBSplineCurve_s(Geom2d_TrimmedCurve(base, first, last))
    if piece.IsPeriodic():
        piece.SetNotPeriodic()
    if edge.Orientation() == TopAbs_REVERSED:
        piece.Reverse()
    return _curve2d_data(piece)


def _wires(face: Any) -> tuple[Any, list[Any]]:
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_WIRE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    outer = BRepTools.OuterWire_s(face)
    inner, explorer = [], TopExp_Explorer(face, TopAbs_WIRE)
    while explorer.More():
        wire = TopoDS.Wire(explorer.Current())
        if not wire.IsSame(outer):
            inner.append(wire)
        explorer.Next()
    return outer, inner


def _loop(wire: Any, face: Any) -> tuple[CurveData, ...]:
    from OCP.BRepTools import BRepTools_WireExplorer

    out, explorer = [], BRepTools_WireExplorer(wire, face)
    while explorer.More():
        out.append(_pcurve(explorer.Current(), face))
        explorer.Next()
    if not out:
        raise SplineError("a wire of the face has no edges")
    return tuple(out)


def nurbs_face(face: Any) -> Any:
    """The face itself when its surface is a B-spline, else its NURBS conversion (pcurves carried)."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepBuilderAPI import BRepBuilderAPI_NurbsConvert
    from OCP.Geom import Geom_BSplineSurface, Geom_RectangularTrimmedSurface
    from OCP.TopoDS import TopoDS

    base = BRep_Tool.Surface_s(face)
    while isinstance(base, Geom_RectangularTrimmedSurface):
        base = base.BasisSurface()
    if isinstance(base, Geom_BSplineSurface):
        return face
    return TopoDS.Face(BRepBuilderAPI_NurbsConvert(face, True).Shape())


def face_trim_data(face: Any, bounds: tuple[float, float, float, float]) -> TrimData | None:
    """The face's loops, or None where its one wire runs along the domain ``bounds`` (u0, u1, v0, v1)."""
    outer_wire, inner_wires = _wires(face)
    outer = _loop(outer_wire, face)
    inner = tuple(_loop(w, face) for w in inner_wires)
    if not inner and _along_bounds(outer, bounds):
        return None
    return TrimData(outer, inner)


def _along_bounds(loop: tuple[CurveData, ...], bounds: tuple[float, float, float, float]) -> bool:
    """Whether every pcurve's poles lie on one edge of the domain (the natural boundary)."""
    u0, u1, v0, v1 = bounds
    tol = 1e-9 * max(1.0, u1 - u0, v1 - v0)
    for data in loop:
        p = data.poles
        if not any(np.all(np.abs(p[:, axis] - value) <= tol)
                   for axis, value in ((0, u0), (0, u1), (1, v0), (1, v1))):
            return False
    return True


# ---------------------------------------------------------------------------- export
def _geom2d(curve: Any) -> Any:
    """A ``Geom2d_BSplineCurve`` of a Knotwork 2-D curve (over its wrapped points, not periodic)."""
    from OCP.collections import Array1_gp_Pnt2d
    from OCP.Geom2d import Geom2d_BSplineCurve
    from OCP.gp import gp_Pnt2d

    from .occt_geometry import _array1
    from .occt_knots import curve_data

    data = curve_data(curve, periodic=False)
    poles = Array1_gp_Pnt2d(1, data.poles.shape[0])
    for i, (x, y, *_rest) in enumerate(data.poles.tolist(), start=1):
        poles.SetValue(i, gp_Pnt2d(x, y))
    k = data.knots
    args = (_array1(k.values, "float"), _array1(k.mults, "int"), data.degree, False)
    if data.weights is None:
        return Geom2d_BSplineCurve(poles, *args)
    return Geom2d_BSplineCurve(poles, _array1(data.weights, "float"), *args)


def _wire(loop: Any, surface: Any, tolerance: float) -> Any:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeWire
    from OCP.BRepLib import BRepLib

    maker = BRepBuilderAPI_MakeWire()
    for curve in loop.curves:
        edge = BRepBuilderAPI_MakeEdge(_geom2d(curve), surface).Edge()
        BRepLib.BuildCurves3d_s(edge, tolerance)
        maker.Add(edge)
    if not maker.IsDone():
        raise SplineError("OpenCASCADE could not chain a trim loop's edges into a wire")
    return maker.Wire()


def face_of_trim(trimmed: Any, geom_surface: Any, tolerance: float = 1e-7) -> Any:
    """The TopoDS face of a :class:`core.trim.model.TrimmedSurface` on ``geom_surface`` (its OCCT
    surface), with its outer wire and holes, mended by ``ShapeFix_Face``."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.ShapeFix import ShapeFix_Face

    maker = BRepBuilderAPI_MakeFace(geom_surface, _wire(trimmed.outer, geom_surface, tolerance), True)
    for loop in trimmed.inner:
        maker.Add(_wire(loop, geom_surface, tolerance))
    if not maker.IsDone():
        raise SplineError("OpenCASCADE refused the trimmed face")
    fix = ShapeFix_Face(maker.Face())
    fix.Perform()
    return fix.Face()
