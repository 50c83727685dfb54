"""File › Import… and File › Export…: other programs' formats, declared as two actions."""
from __future__ import annotations

from app.actions import OBJECTS, ActionSpec
from app.editor import EditorContext, Feature
from app.files.controller import FileController

from .dialogs import ExchangeActions


def build(ctx: EditorContext, files: FileController) -> tuple[Feature, ExchangeActions]:
    exchange = ExchangeActions(ctx.doc, ctx.undo, files, ctx.messages, ctx.parent)
    specs = [
        ActionSpec("file.import", "File", "&Import…", exchange.import_dialog, "Ctrl+I",
                   "Add the NURBS curves and surfaces of a Rhino .3dm or DXF file to the design", section="exchange"),
        ActionSpec("file.export", "File", "E&xport…", exchange.export_dialog, "Ctrl+Shift+E",
                   "Write the design as Rhino .3dm, DXF, SVG, PDF or a mesh (STL, OBJ, PLY, glTF)", OBJECTS,
                   section="exchange"),
    ]
    return Feature(actions=specs, close=exchange.close), exchange
