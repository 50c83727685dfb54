"""Knotwork curves and surfaces as OpenCASCADE ``Geom_BSplineCurve`` / ``Geom_BSplineSurface``
and back, exactly (through the plain forms of :mod:`core.exchange.occt_knots`).

Needs the optional package ``cadquery-ocp-novtk`` (imported as ``OCP``); :func:`ocp` says how to
get it. Rational objects carry their weights (``CheckRational`` off, so weights that are all
equal but not 1 are kept); closed directions go periodic (see :mod:`core.exchange.occt_knots`).

Foreign geometry (lines, circles, conics, elementary and swept surfaces, trimmed or offset
curves) is converted with ``GeomConvert`` in :func:`bspline_curve` / :func:`bspline_surface`;
``GeomConvert`` is exact for lines, conics (rational quadratic arcs), planes, cylinders, cones,
spheres, tori and revolution / extrusion surfaces of B-splines, and approximates offsets, which
are refused here rather than imported approximately.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.errors import SplineError

from .common import MissingLibraryError
from .occt_knots import CurveData, Knots, SurfaceData

PACKAGE = "cadquery-ocp-novtk"


def ocp(fmt: str, path: object = None) -> Any:
    """The OCP package, or a one-line :class:`MissingLibraryError` naming what to install."""
    try:
        import OCP
    except ImportError as exc:
        where = f"{path}: " if path is not None else ""
        raise MissingLibraryError(f"{where}{fmt} files need the Python package {PACKAGE} (OpenCASCADE): "
                                  f"pip install 'knotwork[step]'") from exc
    return OCP


# ---------------------------------------------------------------------------- arrays
def _array1(values: Any, kind: str) -> Any:
    from OCP.collections import Array1_double, Array1_int

    array = (Array1_int if kind == "int" else Array1_double)(1, len(values))
    for i, v in enumerate(values, start=1):
        array.SetValue(i, int(v) if kind == "int" else float(v))
    return array


def _poles1(points: np.ndarray) -> Any:
    from OCP.collections import Array1_gp_Pnt
    from OCP.gp import gp_Pnt

    array = Array1_gp_Pnt(1, points.shape[0])
    for i, (x, y, z) in enumerate(points.tolist(), start=1):
        array.SetValue(i, gp_Pnt(x, y, z))
    return array


def _poles2(net: np.ndarray) -> Any:
    from OCP.collections import Array2_gp_Pnt
    from OCP.gp import gp_Pnt

    rows, cols = net.shape[:2]
    array = Array2_gp_Pnt(1, rows, 1, cols)
    for (i, j), (x, y, z) in zip(np.ndindex(rows, cols), net.reshape(-1, 3).tolist()):
        array.SetValue(i + 1, j + 1, gp_Pnt(x, y, z))
    return array


def _weights2(weights: np.ndarray) -> Any:
    from OCP.collections import Array2_double

    rows, cols = weights.shape
    array = Array2_double(1, rows, 1, cols)
    for (i, j), w in zip(np.ndindex(rows, cols), weights.reshape(-1).tolist()):
        array.SetValue(i + 1, j + 1, w)
    return array


# ---------------------------------------------------------------------------- Knotwork -> OCCT
def to_geom_curve(data: CurveData) -> Any:
    """A ``Geom_BSplineCurve`` of the plain form (raises ``SplineError`` if OCCT refuses it)."""
    from OCP.Geom import Geom_BSplineCurve
    from OCP.Standard import Standard_Failure

    k = data.knots
    args = (_array1(k.values, "float"), _array1(k.mults, "int"), data.degree, k.periodic)
    try:
        if data.weights is None:
            return Geom_BSplineCurve(_poles1(data.poles), *args)
        return Geom_BSplineCurve(_poles1(data.poles), _array1(data.weights, "float"), *args, False)
    except Standard_Failure as exc:
        raise SplineError(f"OpenCASCADE refuses the curve: {exc}") from exc


def to_geom_surface(data: SurfaceData) -> Any:
    """A ``Geom_BSplineSurface`` of the plain form."""
    from OCP.Geom import Geom_BSplineSurface
    from OCP.Standard import Standard_Failure

    ku, kv = data.knots
    tail = (_array1(ku.values, "float"), _array1(kv.values, "float"), _array1(ku.mults, "int"),
            _array1(kv.mults, "int"), data.degree[0], data.degree[1], ku.periodic, kv.periodic)
    try:
        if data.weights is None:
            return Geom_BSplineSurface(_poles2(data.poles), *tail)
        return Geom_BSplineSurface(_poles2(data.poles), _weights2(data.weights), *tail)
    except Standard_Failure as exc:
        raise SplineError(f"OpenCASCADE refuses the surface: {exc}") from exc


# ---------------------------------------------------------------------------- OCCT -> Knotwork
def _read1(array: Any) -> list[Any]:
    return [array.Value(i) for i in range(array.Lower(), array.Upper() + 1)]


def curve_data_of(geom: Any) -> CurveData:
    """The plain form of a ``Geom_BSplineCurve`` (poles, weights, knots, multiplicities)."""
    n = geom.NbPoles()
    poles = np.array([[(q := geom.Pole(i)).X(), q.Y(), q.Z()] for i in range(1, n + 1)], float)
    weights = np.array([geom.Weight(i) for i in range(1, n + 1)], float) if geom.IsRational() else None
    knots = Knots(np.array([geom.Knot(i) for i in range(1, geom.NbKnots() + 1)], float),
                  np.array([geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)], np.int64),
                  bool(geom.IsPeriodic()))
    return CurveData(poles, weights, geom.Degree(), knots)


def surface_data_of(geom: Any) -> SurfaceData:
    """The plain form of a ``Geom_BSplineSurface``."""
    nu, nv = geom.NbUPoles(), geom.NbVPoles()
    poles = np.empty((nu, nv, 3))
    for i in range(nu):
        for j in range(nv):
            q = geom.Pole(i + 1, j + 1)
            poles[i, j] = q.X(), q.Y(), q.Z()
    weights = None
    if geom.IsURational() or geom.IsVRational():
        weights = np.array([[geom.Weight(i + 1, j + 1) for j in range(nv)] for i in range(nu)], float)
    ku = Knots(np.array([geom.UKnot(i) for i in range(1, geom.NbUKnots() + 1)], float),
               np.array([geom.UMultiplicity(i) for i in range(1, geom.NbUKnots() + 1)], np.int64),
               bool(geom.IsUPeriodic()))
    kv = Knots(np.array([geom.VKnot(i) for i in range(1, geom.NbVKnots() + 1)], float),
               np.array([geom.VMultiplicity(i) for i in range(1, geom.NbVKnots() + 1)], np.int64),
               bool(geom.IsVPeriodic()))
    return SurfaceData(poles, weights, (geom.UDegree(), geom.VDegree()), (ku, kv))


# ---------------------------------------------------------------------------- foreign geometry
def bspline_curve(curve: Any, first: float, last: float) -> tuple[Any, str | None]:
    """A ``Geom_BSplineCurve`` for an edge's curve over ``[first, last]`` and a note when the
    edge uses only part of a B-spline (the part is cut out exactly, by knot insertion)."""
    from OCP.Geom import Geom_BSplineCurve, Geom_OffsetCurve, Geom_TrimmedCurve
    from OCP.GeomConvert import GeomConvert

    base = curve
    while isinstance(base, Geom_TrimmedCurve):
        base = base.BasisCurve()
    if isinstance(base, Geom_OffsetCurve):
        raise SplineError("an offset curve has no exact NURBS form")
    if isinstance(base, Geom_BSplineCurve):
        if (first, last) == (base.FirstParameter(), base.LastParameter()):
            return base, None
        piece = base.Copy()
        piece.Segment(first, last)
        return piece, f"the edge's part [{first:.6g}, {last:.6g}] of the B-spline"
    return GeomConvert.CurveToBSplineCurve_s(Geom_TrimmedCurve(base, first, last)), None


def bspline_surface(surface: Any, bounds: tuple[float, float, float, float]) -> Any:
    """A ``Geom_BSplineSurface`` for a face's underlying surface: B-spline and bounded surfaces
    whole; unbounded ones (planes, cylinders, cones, extrusions) over the face's (u, v) box."""
    from OCP.Geom import Geom_BSplineSurface, Geom_OffsetSurface, Geom_RectangularTrimmedSurface
    from OCP.GeomConvert import GeomConvert

    base = surface
    while isinstance(base, Geom_RectangularTrimmedSurface):
        base = base.BasisSurface()
    if isinstance(base, Geom_OffsetSurface):
        raise SplineError("an offset surface has no exact NURBS form")
    if isinstance(base, Geom_BSplineSurface):
        return base
    u0, u1, v0, v1 = base.Bounds()
    if all(np.isfinite([u0, u1, v0, v1])) and max(abs(u0), abs(u1), abs(v0), abs(v1)) < 1e100:
        return GeomConvert.SurfaceToBSplineSurface_s(base)
    fu0, fu1, fv0, fv1 = bounds
    box = (fu0 if abs(u0) > 1e100 else u0, fu1 if abs(u1) > 1e100 else u1,
           fv0 if abs(v0) > 1e100 else v0, fv1 if abs(v1) > 1e100 else v1)
    return GeomConvert.SurfaceToBSplineSurface_s(Geom_RectangularTrimmedSurface(base, *box))
