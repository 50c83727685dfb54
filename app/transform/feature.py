"""Edit › Transform (Move…, Rotate…, Scale…, Mirror…) and the Transform dock they show: exact
affine maps of the selected objects or points about a pivot, each Apply one undo step."""
from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QDockWidget

from app.actions import ActionSpec, Rule
from app.editor import DockSpec, EditorContext, Feature, make_dock
from core.errors import SplineError

from .apply import apply_matrix, has_targets, selection_centre
from .panel import MODES, Request, TransformPanel

TRANSFORMABLE = Rule("selected objects or points", has_targets)
TEXTS = {"Move": "&Move…", "Rotate": "&Rotate…", "Scale": "&Scale…", "Mirror": "M&irror…"}
KEYS = {"Move": "Ctrl+Alt+M", "Rotate": "Ctrl+Alt+R", "Scale": "Ctrl+Alt+S", "Mirror": "Ctrl+Alt+I"}
TIPS = {"Move": "Move the selected objects or points by a typed offset",
        "Rotate": "Rotate the selection about an axis through the pivot by a typed angle",
        "Scale": "Scale the selection about the pivot, uniformly or per axis",
        "Mirror": "Mirror the selection in the plane through the pivot with a typed normal"}


class TransformTool:
    """The dock and what Apply does with its request."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.panel = TransformPanel(lambda: selection_centre(ctx.doc))
        self.dock: QDockWidget = make_dock(ctx.parent, "Transform", self.panel)
        self.panel.applied.connect(self.apply)
        for signal in (ctx.doc.selection_changed, *ctx.doc.edited_signals(), ctx.doc.reset):
            signal.connect(lambda *_: self.panel.show_centre() if self.dock.isVisible() else None)

    def show(self, mode: str) -> None:
        self.dock.show()
        self.dock.raise_()
        self.panel.show_mode(mode)

    def apply(self, request: Request) -> None:
        doc = self.ctx.doc
        if not has_targets(doc):
            self.panel.error.setText("Select objects or points to transform")
            return
        try:
            count = apply_matrix(doc, self.ctx.undo, request.matrix, request.text)
        except SplineError as exc:
            self.panel.error.setText(str(exc))
            return
        self.ctx.notify(f"{request.text} ({count} object{'s' if count != 1 else ''})")
        self.ctx.viewport.request_render()


def build(ctx: EditorContext) -> tuple[Feature, TransformTool]:
    tool = TransformTool(ctx)
    specs = [ActionSpec(f"edit.transform.{mode.lower()}", "Edit/Transform", TEXTS[mode],
                        lambda m=mode: tool.show(m), KEYS[mode], TIPS[mode], TRANSFORMABLE, section="transform")
             for mode in MODES]
    return Feature(actions=specs, docks=[DockSpec(tool.dock, Qt.DockWidgetArea.RightDockWidgetArea, hidden=True)]), tool
