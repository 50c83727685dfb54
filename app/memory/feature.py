"""View › Reset Layout and View › History: the layout kept between runs
(:mod:`app.memory.layout`) and a History dock — the undo stack's commands as a list (QUndoView);
a click on a line undoes or redoes back to it."""
from __future__ import annotations

from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtWidgets import QUndoView

from app.actions import ActionSpec
from app.editor import DockSpec, EditorContext, Feature, make_dock

from .last_design import remember_design
from .layout import LayoutMemory


def build(ctx: EditorContext) -> tuple[Feature, LayoutMemory, QUndoView]:
    memory = LayoutMemory(ctx.parent, ctx.settings)
    history = QUndoView(ctx.undo)
    history.setEmptyLabel("<new design>")

    def first_line() -> None:
        """The History's first line says how the design came: opened from a file, or new
        (File › New, an example, the start-up design); the files feature sets its path after
        the document's reset, so this runs once that turn is over."""
        files = getattr(ctx.parent, "files", None)
        path = getattr(files, "path", None)
        history.setEmptyLabel(f"<opened {path.name}>" if path is not None else "<new design>")

    ctx.doc.reset.connect(lambda *_: QTimer.singleShot(0, first_line))
    files = getattr(ctx.parent, "files", None)
    if files is not None:                       # the design's file, reopened at the next start
        files.path_changed.connect(lambda: remember_design(ctx.settings, files.path))
    history.setToolTip("What was done, oldest first: click a line to go back to it (undo or redo up to there)")
    dock = make_dock(ctx.parent, "History", history)
    toggle = dock.toggleViewAction()
    assert toggle is not None
    specs = [
        ActionSpec("view.history", "View", "&History", qaction=toggle, enabled_when=None,
                   tip="Show or hide the History panel: click a line to go back to it", section="layout"),
        ActionSpec("view.reset_layout", "View", "&Reset Layout", memory.reset,
                   tip="Put the panels, toolbar and window size back as they were at first start",
                   section="layout"),
    ]
    docks = [DockSpec(dock, Qt.DockWidgetArea.LeftDockWidgetArea, hidden=True)]
    return Feature(actions=specs, docks=docks, close=memory.save), memory, history
