"""The File menu's design files: New, Open, Open Recent, Save, Save As, Revert to Saved, Export
Screenshot — and crash recovery, which writes unsaved work shortly after each change."""
from __future__ import annotations

from pathlib import Path

from PyQt6.QtWidgets import QMenu

from app.actions import ALWAYS, ActionSpec, Rule, Std, SubmenuSpec
from app.editor import EditorContext, Feature

from .controller import FileController
from .recovery import Recovery


def rebuild_recent(menu: QMenu, files: FileController) -> None:
    """Open Recent: each file by name with its folder, so two files of one name differ."""
    menu.clear()
    for path in files.recent():
        where = Path(path)
        action = menu.addAction(f"{where.name}  —  {where.parent}")
        assert action is not None
        action.triggered.connect(lambda _checked=False, p=path: files.open(p))
        action.setToolTip(path)
        action.setStatusTip(f"Open {path}")
    menu.setEnabled(bool(files.recent()))


def build(ctx: EditorContext, recovery_folder: Path | None = None) -> tuple[Feature, FileController, Recovery]:
    files = FileController(ctx.doc, ctx.undo, ctx.parent, ctx.settings, ctx.viewport, ctx.messages)
    recent = QMenu("Open &Recent", ctx.parent)
    files.recent_changed.connect(lambda: rebuild_recent(recent, files))
    rebuild_recent(recent, files)
    saved = Rule("a design saved to a file", lambda _doc: files.path is not None)
    specs = [
        ActionSpec("file.new", "File", "&New", files.new, Std.New, "Start a new design", section="open"),
        ActionSpec("file.open", "File", "&Open…", files.open, Std.Open, "Open a design file", section="open"),
        ActionSpec("file.save", "File", "&Save", files.save, Std.Save, "Save the design", section="save"),
        ActionSpec("file.save_as", "File", "Save &As…", files.save_as, Std.SaveAs, "Save under a new name",
                   section="save"),
        ActionSpec("file.revert", "File", "Re&vert to Saved", files.revert, None,
                   "Drop the unsaved changes and read the file again (after asking)", saved, section="save"),
        ActionSpec("file.screenshot", "File", "Export Screens&hot…", files.export_screenshot, "Ctrl+E",
                   "Save the view as PNG (up to 4× the view size, optional transparent background)", ALWAYS,
                   section="exchange"),
    ]
    recovery = Recovery(ctx.undo, files.current_design, lambda: files.path, ctx.notify, recovery_folder,
                        parent=ctx.parent)
    return (Feature(actions=specs, submenus=[SubmenuSpec("File", recent, "open")], close=recovery.close),
            files, recovery)
