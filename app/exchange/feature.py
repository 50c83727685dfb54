"""File › Import… and File › Export…: other programs' formats, declared as two actions."""
from __future__ import annotations

from app.actions import OBJECTS, ActionSpec
from app.editor import EditorContext, Feature
from app.files.controller import FileController

from .dialogs import ExchangeActions
from .formats import EXPORT_FORMATS, IMPORT_FORMATS, format_list


def build(ctx: EditorContext, files: FileController) -> tuple[Feature, ExchangeActions]:
    exchange = ExchangeActions(ctx.doc, ctx.undo, files, ctx.messages, ctx.parent)
    specs = [
        ActionSpec("file.import", "File", "&Import…", exchange.import_dialog, "Ctrl+I",
                   f"Add the NURBS curves and surfaces of a {format_list(IMPORT_FORMATS)} file to the design",
                   section="exchange"),
        ActionSpec("file.export", "File", "E&xport…", exchange.export_dialog, "Ctrl+Shift+E",
                   f"Write the design as {format_list(EXPORT_FORMATS)}", OBJECTS,
                   section="exchange"),
    ]
    return Feature(actions=specs, close=exchange.close), exchange
