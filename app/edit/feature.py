"""The Edit and Add menus and the Objects dock: undo and redo (the document's, wherever the
focus is), deleting points, duplicating and deleting objects, adding objects and the seeds'
classic cubics — each one command on the undo stack."""
from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QKeySequence

from app.actions import ALWAYS, OBJECT, POINT, ActionSpec, Std
from app.editor import DockSpec, EditorContext, Feature, make_dock
from app.interaction.shortcuts import DocumentShortcuts
from app.panels.add_dialog import KINDS
from app.panels.objects import ObjectsPanel

from .constructions import NAMES, add_construction
from .object_edits import ObjectEdits


def build(ctx: EditorContext) -> tuple[Feature, ObjectEdits, ObjectsPanel]:
    edits = ObjectEdits(ctx.doc, ctx.undo, ctx.messages, ctx.parent, ctx.visible_points, ctx.fit_view)
    objects = ObjectsPanel(ctx.doc, ctx.undo, ctx.notify)
    objects.add_requested.connect(edits.add_object_dialog)
    undo, redo = ctx.undo.createUndoAction(ctx.parent, "&Undo"), ctx.undo.createRedoAction(ctx.parent, "&Redo")
    assert undo is not None and redo is not None
    specs = [
        ActionSpec("edit.undo", "Edit", "&Undo", shortcut=Std.Undo, tip="Undo the last change",
                   enabled_when=None, qaction=undo, section="history"),
        ActionSpec("edit.redo", "Edit", "&Redo", shortcut=Std.Redo, more_shortcuts=("Ctrl+Shift+Z", "Ctrl+Y"),
                   tip="Redo the change undone last", enabled_when=None, qaction=redo, section="history"),
        ActionSpec("edit.delete_points", "Edit", "Delete &Point", edits.delete_selected_points, Std.Delete,
                   "Delete the selected control points", POINT, section="delete"),
        ActionSpec("edit.duplicate", "Edit", "Dup&licate Object", objects.duplicate_selected, "Ctrl+D",
                   "Duplicate the selected object", OBJECT, section="objects"),
        ActionSpec("edit.delete_object", "Edit", "Delete &Object", objects.delete_selected, "Ctrl+Shift+Delete",
                   "Delete the selected object", OBJECT, section="objects"),
        ActionSpec("add.object", "Add", "&Object…", edits.add_object_dialog, "Ctrl+Shift+A",
                   "Add a curve or a surface, choosing its kind and size", ALWAYS, section="objects"),
        ActionSpec("add.curve", "Add", "&Curve", lambda: edits.add_object("Curve"), "Ctrl+Shift+C",
                   "Add a cubic curve", section="kinds"),
    ]
    texts = {"Flat grid surface": "Flat &Grid Surface", "Bézier patch": "&Bézier Patch",
             "Rational cylinder": "Rational C&ylinder", "Rational sphere": "Rational &Sphere",
             "Torus (closed × closed)": "&Torus (Closed × Closed)"}
    for kind in KINDS[1:]:
        specs.append(ActionSpec(f"add.{kind.split(' (')[0].lower().replace(' ', '_')}", "Add", texts.get(kind, kind),
                                lambda k=kind: edits.add_object(k), tip=f"Add a {kind.lower()}", section="kinds"))
    mnemonic = {"natural": "&Natural Cubic", "hermite": "&Hermite", "catmull_rom": "Catmull-&Rom",
                "four": "Cubic Through &Four Points"}
    for kind, text in mnemonic.items():
        specs.append(ActionSpec(
            f"add.{kind}", "Add", text,
            lambda k=kind: add_construction(ctx.doc, ctx.undo, ctx.notify, ctx.parent, k),
            tip=f"{NAMES[kind]} through the selected curve's control points (a sample wave without one)",
            section="cubics"))
    keys = QKeySequence.keyBindings(Std.Undo) + QKeySequence.keyBindings(Std.Redo)
    keys += [QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")]
    DocumentShortcuts(ctx.parent, keys).install()
    dock = DockSpec(make_dock(ctx.parent, "Objects", objects), Qt.DockWidgetArea.LeftDockWidgetArea)
    return Feature(actions=specs, docks=[dock]), edits, objects
