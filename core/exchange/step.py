"""STEP (ISO 10303-21, AP214) through OpenCASCADE: exact B-spline curves and surfaces.

Export: each object becomes one XCAF label (its name, its colour) holding an edge on a
``Geom_BSplineCurve`` or a face on a ``Geom_BSplineSurface`` (:mod:`core.exchange.occt_geometry`),
written by ``STEPCAFControl_Writer``. OCCT writes reals with 12 significant digits; Knotwork
sends the translated model itself through ``StepData_StepWriter`` with the format ``%#.17G``
(17 digits, always a decimal point), so every coordinate, weight and knot reads back bit for bit.

Import: ``STEPCAFControl_Reader`` in a worker process (:mod:`core.exchange.occt_reader`).
"""
from __future__ import annotations

import io
from pathlib import Path

from core.design.model import Design

from .common import ExchangeError, ExportReport, ImportResult
from .occt_geometry import ocp
from .occt_reader import TIME_LIMIT_S, import_occt

REAL_FORMAT = "%#.17G"       # round-trip precision; '#' keeps the point STEP's REAL requires


def step_bytes(doc: object) -> bytes:
    """The STEP file of an XCAF document, reals written exactly."""
    from OCP.STEPCAFControl import STEPCAFControl_Writer
    from OCP.STEPControl import STEPControl_StepModelType
    from OCP.StepData import StepData_StepWriter

    writer = STEPCAFControl_Writer()
    writer.SetNameMode(True)
    writer.SetColorMode(True)
    if not writer.Transfer(doc, STEPControl_StepModelType.STEPControl_AsIs):
        raise ExchangeError("OpenCASCADE could not translate the objects to STEP")
    model = writer.ChangeWriter().Model()
    out = StepData_StepWriter(model)
    out.FloatWriter().SetFormat(REAL_FORMAT)
    out.SendModel(model.Protocol())
    buffer = io.BytesIO()
    if not out.Print(buffer):
        raise ExchangeError("OpenCASCADE could not write the STEP text")
    return buffer.getvalue()


def export_step(design: Design, path: Path, object_name: str | None = None) -> ExportReport:
    ocp("STEP", path)
    from .occt_document import export_document

    exported, refused, deviation, notes = export_document(design, path, object_name, step_bytes)
    return ExportReport(path, "STEP AP214", tuple(exported), tuple(refused), deviation, tuple(notes))


def import_step(path: Path, time_limit: float = TIME_LIMIT_S) -> ImportResult:
    return import_occt(path, "step", time_limit)
