"""The OCCT side of STEP and IGES: a design as an XCAF document (one named, coloured label per
object) for the writers, and an XCAF document read back as plain data for the importer.

Both run only where ``OCP`` is installed; :mod:`core.exchange.occt_reader` calls
:func:`items_of_document` inside its worker process.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from core.design.limits import MAX_OBJECTS
from core.design.model import CurveObject, DesignObject, PointObject, SurfaceObject, TrimmedSurfaceObject
from core.errors import SplineError

from .common import ExchangeError, rgb_of, select_objects, write_atomically
from .occt_errors import is_occt_error, plain_reason
from .occt_geometry import (
    bspline_curve,
    bspline_surface,
    curve_data_of,
    surface_data_of,
    to_geom_curve,
    to_geom_surface,
)
from .occt_knots import CurveData, SurfaceData, curve_data, surface_data


@dataclass(frozen=True)
class PointData:
    """A free vertex of the file (STEP's CARTESIAN_POINT of a vertex, IGES's point entity 116)."""

    location: tuple[float, float, float]


@dataclass(frozen=True)
class Item:
    """One object read from a file: its name, colour (``#rrggbb`` or None), geometry and whether
    the file shows it (STEP's INVISIBILITY, IGES's blank status 01: hidden)."""

    name: str
    color: str | None
    data: CurveData | SurfaceData | PointData
    trim: Any = None                  # a face's loops (core.exchange.occt_trims.TrimData), None: untrimmed
    visible: bool = True


@dataclass
class Reading:
    """What the worker hands back: the objects, the skipped ones and the dropped trimming."""

    items: list[Item] = field(default_factory=list)
    skipped: list[tuple[str, str]] = field(default_factory=list)
    dropped: list[tuple[str, str]] = field(default_factory=list)


# ---------------------------------------------------------------------------- export
def shape_of(obj: DesignObject) -> Any:
    """The TopoDS edge (curve) or face (surface, its natural bounds) of one object.

    Closed directions go into files over their wrapped points (unclamped, exact): STEP has no
    periodic B-splines, and OCCT's periodic -> file -> periodic trip moved rational surface
    poles by an ulp (measured). The importer recognises them as closed again (:func:`closes`)."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace

    if isinstance(obj, PointObject):                      # a vertex: STEP's CARTESIAN_POINT, IGES's point (116)
        from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
        from OCP.gp import gp_Pnt

        return BRepBuilderAPI_MakeVertex(gp_Pnt(*obj.location)).Vertex()
    if isinstance(obj, CurveObject):
        return BRepBuilderAPI_MakeEdge(to_geom_curve(curve_data(obj.curve, periodic=False))).Edge()
    if isinstance(obj, TrimmedSurfaceObject):             # the face with its wires (occt_trims)
        from .occt_trims import face_of_trim

        return face_of_trim(obj.trimmed, to_geom_surface(surface_data(obj.surface, periodic=False)))
    return BRepBuilderAPI_MakeFace(to_geom_surface(surface_data(obj.surface, periodic=False)), 1e-7).Face()


def new_document() -> Any:
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDocStd import TDocStd_Document

    return TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))


def document_of(objects: tuple[DesignObject, ...]) -> tuple[Any, list[str], list[tuple[str, str]]]:
    """An XCAF document with one label per object (name, colour, hidden ones invisible), the
    exported names and the objects OCCT refused (name, why)."""
    from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDataStd import TDataStd_Name
    from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool

    doc = new_document()
    shapes, colors = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()), XCAFDoc_DocumentTool.ColorTool_s(doc.Main())
    exported: list[str] = []
    refused: list[tuple[str, str]] = []

    def name_label(label: Any, name: str) -> None:
        TDataStd_Name.Set_s(label, TCollection_ExtendedString(name, True))

    def color_label(label: Any, color: str) -> None:
        red, green, blue = (c / 255 for c in rgb_of(color))
        colors.SetColor(label, Quantity_Color(red, green, blue, Quantity_TypeOfColor.Quantity_TOC_sRGB),
                        XCAFDoc_ColorType.XCAFDoc_ColorSurf)

    if any(isinstance(o, TrimmedSurfaceObject) for o in objects):
        # a part: its surfaces sewn into shells and solids, one label with a sub-label per face
        from .occt_sewing import add_sewn

        surfaces = [o for o in objects if isinstance(o, SurfaceObject)]
        exported, refused = add_sewn(shapes, colors, surfaces, shape_of, name_label, color_label)
        objects = tuple(o for o in objects if not isinstance(o, SurfaceObject))
    for obj in objects:
        try:
            shape = shape_of(obj)
        except SplineError as exc:
            refused.append((obj.name, str(exc)))
            continue
        label = shapes.AddShape(shape, False)
        TDataStd_Name.Set_s(label, TCollection_ExtendedString(obj.name, True))
        red, green, blue = (c / 255 for c in rgb_of(obj.display.color))
        kind = (XCAFDoc_ColorType.XCAFDoc_ColorCurv if isinstance(obj, (CurveObject, PointObject))
                else XCAFDoc_ColorType.XCAFDoc_ColorSurf)
        colors.SetColor(label, Quantity_Color(red, green, blue, Quantity_TypeOfColor.Quantity_TOC_sRGB), kind)
        if not obj.display.visible:       # STEP writes it as INVISIBILITY; IGES as blank status (iges.py)
            colors.SetVisibility(label, False)
        exported.append(obj.name)
    return doc, exported, refused


# ---------------------------------------------------------------------------- import
def export_document(design: Any, path: Path, object_name: str | None, to_bytes: Callable[[Any], bytes]
                    ) -> tuple[list[str], list[tuple[str, str]], float | None, list[str]]:
    """What STEP and IGES exports share: the chosen objects (tubes with their swept surfaces) in
    one XCAF document, turned into the file's bytes by ``to_bytes`` and written atomically.
    Returns the exported names, the refused (name, reason) pairs, the tubes' largest deviation and
    their notes."""
    from .occt_tubes import tube_surfaces

    objects = select_objects(design, path, object_name)
    tubes, tube_notes, deviation = tube_surfaces(objects)
    doc, exported, refused = document_of(objects + tuple(tubes))
    if not exported:
        raise ExchangeError(f"{path}: nothing to export" + (f": {refused[0][0]!r}: {refused[0][1]}" if refused else ""))
    data = to_bytes(doc)
    write_atomically(path, lambda tmp: tmp.write_bytes(data))
    return exported, refused, deviation, list(tube_notes)


def _name(label: Any) -> str:
    from OCP.TDataStd import TDataStd_Name

    attribute = TDataStd_Name()
    if label.FindAttribute(TDataStd_Name.GetID_s(), attribute):
        return attribute.Get().ToExtString()
    return ""


def _color(colors: Any, shape: Any, kinds: tuple[Any, ...]) -> str | None:
    from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor

    color = Quantity_Color()
    for kind in kinds:
        if colors.GetColor(shape, kind, color):
            rgb = color.Values(Quantity_TypeOfColor.Quantity_TOC_sRGB)
            return "#{:02x}{:02x}{:02x}".format(*(int(np.clip(round(c * 255), 0, 255)) for c in rgb))
    return None


def free_vertices(shape: Any) -> list[PointData]:
    """The vertices of ``shape`` on no edge (a point object written as a vertex), as locations."""
    from OCP.BRep import BRep_Tool
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_VERTEX
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    found = []
    explorer = TopExp_Explorer(shape, TopAbs_VERTEX, TopAbs_EDGE)
    while explorer.More():
        p = BRep_Tool.Pnt_s(TopoDS.Vertex(explorer.Current()))
        found.append(PointData((float(p.X()), float(p.Y()), float(p.Z()))))
        explorer.Next()
    return found


def _faces_and_free_edges(shape: Any) -> tuple[list[Any], list[Any]]:
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    faces, edges = [], []
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        faces.append(TopoDS.Face(explorer.Current()))
        explorer.Next()
    explorer = TopExp_Explorer(shape, TopAbs_EDGE, TopAbs_FACE)
    while explorer.More():
        edges.append(TopoDS.Edge(explorer.Current()))
        explorer.Next()
    return faces, edges


def _face_data(face: Any) -> tuple[SurfaceData, Any, str | None]:
    """The face's surface as a B-spline (:func:`core.exchange.occt_trims.nurbs_face`: its pcurves
    carried onto it), its trim loops (None when it has only its natural boundary) and a note when
    the loops could not be read (the whole surface is then imported)."""
    from OCP.BRep import BRep_Tool
    from OCP.Standard import Standard_Failure

    from .occt_trims import face_trim_data, nurbs_face

    try:
        converted = nurbs_face(face)
    except Standard_Failure:
        converted = None
    if converted is None:                              # OCCT could not convert it: the old way, untrimmed
        geom = bspline_surface(BRep_Tool.Surface_s(face), _uv_bounds(face))
        return surface_data_of(geom), None, "OpenCASCADE could not convert the face to NURBS with its edges"
    geom = bspline_surface(BRep_Tool.Surface_s(converted), _uv_bounds(converted))
    try:
        u0, u1, v0, v1 = (float(b) for b in geom.Bounds())
        trim = face_trim_data(converted, (u0, u1, v0, v1))
    except (SplineError, Standard_Failure) as exc:
        return surface_data_of(geom), None, str(exc) or type(exc).__name__
    return surface_data_of(geom), trim, None


def _uv_bounds(face: Any) -> tuple[float, float, float, float]:
    from OCP.BRepTools import BRepTools

    return tuple(float(b) for b in BRepTools.UVBounds_s(face))  # type: ignore[return-value]


#: names OCCT's writers give a product that had none (the translator's header)
TRANSLATOR_NAMES = ("Open CASCADE STEP translator", "Open CASCADE IGES translator", "Open CASCADE")
#: and the names its IGES reader gives a shape by its type
SHAPE_TYPE_NAMES = ("COMPOUND", "COMPSOLID", "SOLID", "SHELL", "VERTEX")


def _own_name(label: Any) -> str:
    """The label's name, or "" where it is only the translator's header."""
    name = _name(label).strip()
    return "" if name.startswith(TRANSLATOR_NAMES) or name in SHAPE_TYPE_NAMES else name


def _edge_data(edge: Any) -> tuple[CurveData, str | None]:
    from OCP.BRep import BRep_Tool

    first, last = BRep_Tool.Range_s(edge)
    curve = BRep_Tool.Curve_s(edge, first, last)
    if curve is None:
        raise SplineError("the edge has no 3-D curve")
    geom, note = bspline_curve(curve, first, last)
    return curve_data_of(geom), note


#: why a top-level shape with neither a face nor a free edge is listed as skipped
EMPTY_SHAPE = "OpenCASCADE could not build its geometry from the file (nothing of it came through)"


def hidden_labels(doc: Any) -> list[Any]:
    """The document's invisible labels: top-level shapes and their sub-shapes (a sewn part's faces)."""
    from OCP.collections import Sequence_TDF_Label
    from OCP.XCAFDoc import XCAFDoc_ColorTool, XCAFDoc_DocumentTool

    shapes = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    labels, hidden = Sequence_TDF_Label(), []
    shapes.GetFreeShapes(labels)
    for index in range(1, labels.Length() + 1):
        label = labels.Value(index)
        subs = Sequence_TDF_Label()
        shapes.GetSubShapes_s(label, subs)
        hidden += [sub for sub in [label] + [subs.Value(k) for k in range(1, subs.Length() + 1)]
                   if not XCAFDoc_ColorTool.IsVisible_s(sub)]
    return hidden


def _shown(shapes: Any, label: Any, piece: Any, blanked: Callable[[Any], bool] | None) -> bool:
    """Whether the file shows a piece of a top-level shape: neither its label nor the piece's own
    sub-shape label is invisible, and (IGES) neither entity is blanked."""
    from OCP.TDF import TDF_Label
    from OCP.XCAFDoc import XCAFDoc_ColorTool

    if not XCAFDoc_ColorTool.IsVisible_s(label):
        return False
    sub = TDF_Label()
    if shapes.FindSubShape(label, piece, sub) and not XCAFDoc_ColorTool.IsVisible_s(sub):
        return False
    return blanked is None or not (blanked(piece) or blanked(shapes.GetShape_s(label)))


def items_of_document(doc: Any, limit: int = MAX_OBJECTS, blanked: Callable[[Any], bool] | None = None) -> Reading:
    """Every face and free edge of the document's top-level shapes, as plain data. Reading stops
    after ``limit + 1`` objects (the importer refuses more than a design may hold). ``blanked``
    says whether the file hides a shape where XCAF does not carry it (IGES's blank status)."""
    from OCP.collections import Sequence_TDF_Label
    from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool

    shapes, colors = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()), XCAFDoc_DocumentTool.ColorTool_s(doc.Main())
    labels = Sequence_TDF_Label()
    shapes.GetFreeShapes(labels)
    reading = Reading()
    counts = {"face": 0, "curve": 0, "point": 0}
    surf = (XCAFDoc_ColorType.XCAFDoc_ColorSurf, XCAFDoc_ColorType.XCAFDoc_ColorGen)
    curv = (XCAFDoc_ColorType.XCAFDoc_ColorCurv, XCAFDoc_ColorType.XCAFDoc_ColorGen)
    for index in range(1, labels.Length() + 1):
        label = labels.Value(index)
        shape = shapes.GetShape_s(label)
        own = _own_name(label)
        faces, edges = _faces_and_free_edges(shape)
        pieces = [("face", f) for f in faces] + [("curve", e) for e in edges]
        points = free_vertices(shape)
        for k, point in enumerate(points):          # point objects: a name, a colour, shown or hidden
            counts["point"] += 1
            name = (own if len(points) == 1 else f"{own} point {k + 1}") if own else f"point {counts['point']}"
            reading.items.append(Item(name, _color(colors, shape, curv), point, None,
                                      _shown(shapes, label, shape, blanked)))
        if not pieces and not points:        # OCCT built nothing of it (decreasing knots, say): say so
            reading.skipped.append((own or f"shape {index}", EMPTY_SHAPE))
        for kind, piece in pieces:
            if len(reading.items) > limit:
                return reading
            counts[kind] += 1
            # a face without a name of its own is "face 3" (the product's name before it)
            numbered = f"{kind} {counts[kind]}"
            if own:
                name = own if len(pieces) == 1 else f"{own} {numbered}"
            else:
                name = f"shape {index}" if len(pieces) == 1 and kind == "curve" else numbered
            trim = None
            data: CurveData | SurfaceData
            try:
                if kind == "face":
                    data, trim, note = _face_data(piece)
                else:
                    data, note = _edge_data(piece)
            except Exception as exc:         # OCP's exceptions derive from Exception, not Standard_Failure
                if not isinstance(exc, SplineError) and not is_occt_error(exc):
                    raise
                reading.skipped.append((name, plain_reason(exc)))
                continue
            color = _color(colors, piece, surf if kind == "face" else curv) or _color(
                colors, shape, surf if kind == "face" else curv)
            reading.items.append(Item(name, color, data, trim, _shown(shapes, label, piece, blanked)))
            if note:
                reading.dropped.append((name, note))
    return reading
