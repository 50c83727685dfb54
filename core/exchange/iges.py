"""IGES 5.3 through OpenCASCADE: curves as rational B-spline curves (entity 126), surfaces as
rational B-spline surfaces (entity 128), exact.

Export: the objects' XCAF document (:mod:`core.exchange.occt_document`) through
``IGESCAFControl_Writer`` (an ``IGESControl_Writer`` that also writes names and colours), faces
in mode 0 (untrimmed surfaces, no B-rep solids). OCCT writes IGES reals with 9 digits; Knotwork
sends the model itself through ``IGESData_IGESWriter`` with ``%#.17G``, so values read back bit
for bit.

Point objects are point entities (116); OCCT's writer names none, so :func:`name_points` gives
each the name (a Name property, 406 form 15) of the point object at its very coordinates.

Hidden objects: OCCT writes no visibility to IGES; :func:`blank_hidden` sets their entities' blank
status (01), and the reader reads it back (:func:`core.exchange.occt_reader._blank_status`).

Import: ``IGESCAFControl_Reader`` in a worker process (:mod:`core.exchange.occt_reader`).
"""
from __future__ import annotations

import io
from pathlib import Path
from typing import Any

from core.design.model import Design

from .common import ExchangeError, ExportReport, ImportResult
from .occt_geometry import ocp
from .occt_reader import TIME_LIMIT_S, import_occt
from .step import REAL_FORMAT


def name_points(model: Any, doc: object) -> None:
    """Name the model's unnamed point entities (116) after the document's point objects, each
    matched by its exact coordinates (in the document's order where two share a place)."""
    from OCP.collections import Sequence_TDF_Label
    from OCP.IGESBasic import IGESBasic_Name
    from OCP.IGESGeom import IGESGeom_Point
    from OCP.TCollection import TCollection_HAsciiString
    from OCP.XCAFDoc import XCAFDoc_DocumentTool

    from .occt_document import _name, free_vertices

    shapes, labels = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()), Sequence_TDF_Label()  # type: ignore[attr-defined]
    shapes.GetFreeShapes(labels)
    named: list[tuple[tuple[float, float, float], str]] = []
    for index in range(1, labels.Length() + 1):
        label = labels.Value(index)
        named += [(p.location, _name(label)) for p in free_vertices(shapes.GetShape_s(label))]
    for number in range(1, model.NbEntities() + 1):
        entity = model.Entity(number)
        if not isinstance(entity, IGESGeom_Point) or entity.HasName():
            continue
        xyz = entity.Value()
        found = next((k for k, (where, _) in enumerate(named) if where == (xyz.X(), xyz.Y(), xyz.Z())), None)
        if found is None:
            continue
        name = IGESBasic_Name()
        name.Init(1, TCollection_HAsciiString(named.pop(found)[1]))
        entity.AddProperty(name)
        model.AddEntity(name)


def blank_hidden(model: Any, doc: object) -> None:
    """Blank (directory entry status 01) the entities of the document's invisible labels:
    OCCT's IGES writer does not write XCAF's visibility. An entity is found by the name the
    writer gave it from its label (a design's names are unique)."""
    from .occt_document import _name, hidden_labels

    hidden = {_name(label) for label in hidden_labels(doc)}
    if not hidden:
        return
    for number in range(1, model.NbEntities() + 1):
        entity = model.Entity(number)
        if entity.HasName() and entity.NameValue().ToCString() in hidden:
            # a trimmed face's (144) own surface (128) too: OCCT's reader maps a face in a group
            # (a sewn part's 402) to that surface entity, not to the 144 around it
            surface = getattr(entity, "Surface", None)
            for blanked in [entity] + ([surface()] if callable(surface) else []):
                blanked.InitStatus(1, blanked.SubordinateStatus(), blanked.UseFlag(), blanked.HierarchyStatus())


def iges_bytes(doc: object) -> bytes:
    """The IGES 5.3 file of an XCAF document, reals written exactly."""
    from OCP.IGESCAFControl import IGESCAFControl_Writer
    from OCP.IGESData import IGESData_IGESWriter
    from OCP.Interface import Interface_Static

    Interface_Static.SetIVal_s("write.iges.brep.mode", 0)         # faces as surfaces, not MSBO solids
    writer = IGESCAFControl_Writer()
    writer.SetNameMode(True)
    writer.SetColorMode(True)
    if not writer.Transfer(doc):
        raise ExchangeError("OpenCASCADE could not translate the objects to IGES")
    writer.ComputeModel()
    model = writer.Model()
    name_points(model, doc)
    blank_hidden(model, doc)
    out = IGESData_IGESWriter(model)
    out.FloatWriter().SetFormat(REAL_FORMAT)
    out.SendModel(model.Protocol())
    buffer = io.BytesIO()
    if not out.Print(buffer):
        raise ExchangeError("OpenCASCADE could not write the IGES text")
    return buffer.getvalue()


def export_iges(design: Design, path: Path, object_name: str | None = None) -> ExportReport:
    ocp("IGES", path)
    from .occt_document import export_document

    exported, refused, deviation, notes = export_document(design, path, object_name, iges_bytes)
    notes += [f"object {name!r}: IGES names are ASCII; OCCT writes other characters garbled"
              for name in exported if not name.isascii()]
    return ExportReport(path, "IGES 5.3", tuple(exported), tuple(refused), deviation, tuple(notes))


def import_iges(path: Path, time_limit: float = TIME_LIMIT_S) -> ImportResult:
    return import_occt(path, "iges", time_limit)
