"""Help › Mouse and Keys, and Help › About (with the installed version)."""
from __future__ import annotations

from typing import Callable

from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QDialog, QDialogButtonBox, QTextBrowser, QVBoxLayout, QWidget

from . import version
from .actions import ActionSpec, Std
from .editor import EditorContext, Feature

HELP = """<b>Mouse</b><br>
Click a control point to select it, drag it to move it in the plane facing you
(every selected point moves with it).<br>
Shift+click adds a point to the selection or takes it out; Shift+drag on empty space selects
the points inside a rectangle.<br>
Hold X, Y or Z while dragging to move along that axis; hold Ctrl to snap to the grid.<br>
Shift+wheel over a point changes its weight.<br>
Ctrl+click on the control polygon inserts a point, elsewhere appends one.<br>
Drag a curve's line (off its control points) to move the point of the curve under the cursor;
with Surface › Drag by a Point on It (Ctrl+Shift+U) a press on a surface does the same.<br>
With Proportional Editing on (O) a dragged point carries its neighbours; the wheel while
dragging (or Alt+wheel) changes the radius, drawn as a circle.<br>
With the gumball on (Ctrl+Shift+G) drag an arrow to move the selection, a ring to rotate it, a
box to scale it (Shift: uniformly); Ctrl rounds to steps.<br>
View › Measure waits for clicks on points, curves, surfaces or the XY plane; Escape gives up.<br>
Drag on empty space rotates the camera (pans in 2-D mode); the wheel zooms toward the cursor;
the middle button pans.<br>
Escape cancels a drag; Ctrl+Z / Ctrl+Shift+Z undo and redo wherever the focus is.<br>
<b>Fields</b><br>A typed value applies on Enter or when the field loses the focus; the wheel
changes a field only while it has the focus.<br>"""


ABOUT = ("<b>Knotwork</b> {version}<br>B-spline, NURBS and Bézier curves and surfaces.<br>"
         "Algorithms after Piegl &amp; Tiller, <i>The NURBS Book</i>.")


def show_page(parent: QWidget, title: str, text: str) -> QDialog:
    """A scrollable, resizable page (the keys table is longer than a message box shows)."""
    dialog = QDialog(parent)
    dialog.setWindowTitle(title)
    dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    browser = QTextBrowser()
    browser.setHtml(text)
    buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
    buttons.rejected.connect(dialog.reject)
    layout = QVBoxLayout(dialog)
    layout.addWidget(browser)
    layout.addWidget(buttons)
    dialog.resize(720, 560)
    dialog.show()
    return dialog


def build(ctx: EditorContext, keys_page: Callable[[], str]) -> Feature:
    """Help › Mouse and Keys (F1: the mouse, then every shortcut from the action table) and About."""
    def show_keys() -> QDialog:
        return show_page(ctx.parent, "Mouse and Keys", HELP + "<b>Keys</b>" + keys_page())

    def show_about() -> QDialog:
        return show_page(ctx.parent, "About Knotwork", ABOUT.format(version=version()))

    return Feature(actions=[
        ActionSpec("help.keys", "Help", "&Mouse and Keys", show_keys, Std.HelpContents,
                   "The mouse gestures and every keyboard shortcut", section="help"),
        ActionSpec("help.about", "Help", "&About Knotwork", show_about, None, "About Knotwork: version and credits",
                   section="about"),
    ])
