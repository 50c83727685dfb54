"""Help › Mouse and Keys, and Help › About (with the installed version)."""
from __future__ import annotations

from importlib import metadata

from PyQt6.QtWidgets import QMessageBox, QWidget

HELP = """<b>Mouse</b><br>
Click a control point to select it, drag it to move it in the plane facing you
(every selected point moves with it).<br>
Shift+click adds a point to the selection or takes it out; Shift+drag on empty space selects
the points inside a rectangle.<br>
Hold X, Y or Z while dragging to move along that axis; hold Ctrl to snap to the grid.<br>
Shift+wheel over a point changes its weight.<br>
Ctrl+click on the control polygon inserts a point, elsewhere appends one.<br>
Drag on empty space rotates the camera (pans in 2-D mode); the wheel zooms toward the cursor;
the middle button pans.<br>
<b>Keys</b><br>Delete removes the selected points, Escape cancels a drag, F fits the view,
Ctrl+1..4 standard views, Ctrl+Z / Ctrl+Shift+Z undo and redo (wherever the focus is).<br>
<b>Fields</b><br>A typed value applies on Enter or when the field loses the focus; the wheel
changes a field only while it has the focus."""


def version() -> str:
    try:
        return metadata.version("knotwork")
    except metadata.PackageNotFoundError:
        return "development checkout"


def show_about(parent: QWidget) -> None:
    QMessageBox.about(parent, "About Knotwork",
                      f"<b>Knotwork</b> {version()}<br>B-spline, NURBS and Bézier curves and surfaces.<br>"
                      "Algorithms after Piegl &amp; Tiller, <i>The NURBS Book</i>.")


def show_help(parent: QWidget) -> None:
    QMessageBox.information(parent, "Mouse and Keys", HELP)
