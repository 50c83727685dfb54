"""The Properties dock: the panel of the selected object's kind, kept in step with the
document (it subscribes itself; the window only places it). A refusal shown under a field is
scrolled into view, whole, the moment it appears."""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QFrame, QLabel, QScrollArea, QStackedWidget, QTableWidget, QWidget

from app.model.document import Document

from .common import ErrorLabel
from .curve_properties import CurveProperties
from .object_properties import ObjectProperties
from .point_properties import PointProperties
from .surface_properties import SurfaceProperties


class PropertiesPanel(QScrollArea):
    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.curve = CurveProperties(doc, undo)
        self.surface = SurfaceProperties(doc, undo)
        self.point = PointProperties(doc, undo)
        self.panels: list[ObjectProperties] = [self.curve, self.surface, self.point]
        self.none = QLabel("Select an object to edit its properties.")
        self.none.setAlignment(Qt.AlignmentFlag.AlignTop)
        self.stack = QStackedWidget()
        for widget in (self.none, self.curve, self.surface, self.point):
            self.stack.addWidget(widget)
        self.setWidget(self.stack)
        self.setWidgetResizable(True)
        self.setFrameShape(QFrame.Shape.NoFrame)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)   # the panels fit the width
        self._shown_id: int | None = None
        doc.selection_changed.connect(self._selection_changed)
        for signal in (doc.geometry_changed, doc.display_changed, doc.name_changed):
            signal.connect(self._object_changed)
        doc.points_moved.connect(self._points_moved)
        doc.reset.connect(self._reset)
        for panel in self.panels:
            for label in panel.findChildren(ErrorLabel):
                label.shown.connect(lambda label=label: QTimer.singleShot(0, lambda: self.reveal(label)))

    def reveal(self, label: QWidget) -> None:
        """Scroll so that ``label`` (a refusal just shown) is in view, all its lines: once the
        layouts have made room for it."""
        if not label.isVisible():
            return
        widget = label.parentWidget()
        while widget is not None and widget is not self:
            layout = widget.layout()
            if layout is not None:
                layout.activate()
            widget = widget.parentWidget()
        self.ensureWidgetVisible(label, 0, 4)

    def current(self) -> QWidget:
        widget = self.stack.currentWidget()
        assert widget is not None                    # the stack always holds its four pages
        return widget

    def _panel_for_selection(self) -> QWidget:
        obj = self.doc.selected_object()
        return next((p for p in self.panels if p.shows(obj)), self.none)

    def _selection_changed(self) -> None:
        panel = self._panel_for_selection()
        if panel is not self.stack.currentWidget() or self.doc.selected_id != self._shown_id:
            self.stack.setCurrentWidget(panel)
            self._shown_id = self.doc.selected_id
            if isinstance(panel, ObjectProperties):
                panel.refresh()
            self._start_fresh(panel)
        elif isinstance(panel, ObjectProperties):
            panel.refresh_selection()

    def _start_fresh(self, panel: QWidget) -> None:
        """Another object (or document): the panel from its top and no knot row selected, as
        for the first object shown (the scroll position and knot row had carried over)."""
        bar = self.verticalScrollBar()
        if bar is not None:
            bar.setValue(bar.minimum())
        for table in panel.findChildren(QTableWidget):
            table.clearSelection()
            table.setCurrentItem(None)

    def _reset(self) -> None:
        self._shown_id = None
        self._selection_changed()

    def _object_changed(self, object_id: int) -> None:
        if object_id == self.doc.selected_id:
            panel = self._panel_for_selection()
            self.stack.setCurrentWidget(panel)
            if isinstance(panel, ObjectProperties):
                panel.refresh()

    def _points_moved(self, object_id: int, keys: list[Any]) -> None:
        """Only the rows of the points that moved (one mouse move of a drag = one call)."""
        panel = self.stack.currentWidget()
        if object_id == self.doc.selected_id and isinstance(panel, ObjectProperties):
            panel.refresh_points(keys)
