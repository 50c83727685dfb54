"""The Objects dock: the design's objects; add, duplicate, delete, rename, show/hide, select —
several at once (Ctrl+click, Shift+click): the list shows the document's selected objects and
its current item is the current object."""
from __future__ import annotations

import re
from dataclasses import replace
from typing import Callable

from PyQt6.QtCore import Qt, pyqtSignal
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QListWidget,
    QListWidgetItem,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.model.commands import AddObject, RemoveObject, ReplaceObject
from app.model.document import Document
from core.design.model import with_display

from .signals import signals_blocked

ID_ROLE = Qt.ItemDataRole.UserRole


class ObjectsPanel(QWidget):
    add_requested = pyqtSignal(arguments=[])

    def __init__(self, doc: Document, undo: QUndoStack, notify: Callable[[str], None],
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc, self.undo, self.notify = doc, undo, notify
        self.list = QListWidget()
        self.list.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.list.setToolTip("Objects of the design: click to select (Ctrl+click, Shift+click: several), "
                             "double-click or F2 to rename, tick to show or hide")
        self.add_button = QPushButton("Add…")
        self.add_button.setToolTip("Add a curve or surface")
        self.duplicate_button = QPushButton("Duplicate")
        self.duplicate_button.setToolTip("Duplicate the selected object (Ctrl+D)")
        self.delete_button = QPushButton("Delete")
        self.delete_button.setToolTip("Delete the selected object")
        buttons = QHBoxLayout()
        for b in (self.add_button, self.duplicate_button, self.delete_button):
            buttons.addWidget(b)
        layout = QVBoxLayout(self)
        layout.addWidget(self.list)
        layout.addLayout(buttons)
        self.add_button.clicked.connect(self.add_requested)
        self.duplicate_button.clicked.connect(self.duplicate_selected)
        self.delete_button.clicked.connect(self.delete_selected)
        self.list.itemSelectionChanged.connect(self._selection_edited)
        self.list.itemChanged.connect(self._item_edited)
        for signal in (doc.reset, doc.object_added, doc.object_removed):
            signal.connect(self.rebuild)
        doc.name_changed.connect(self._object_changed)
        doc.display_changed.connect(self._object_changed)
        doc.selection_changed.connect(self._sync_selection)
        self.rebuild()

    def rebuild(self, *_: object) -> None:
        with signals_blocked(self.list):
            self.list.clear()
            for object_id in self.doc.ids():
                obj = self.doc.object(object_id)
                item = QListWidgetItem(obj.name)
                item.setData(ID_ROLE, object_id)
                item.setFlags(item.flags() | Qt.ItemFlag.ItemIsEditable | Qt.ItemFlag.ItemIsUserCheckable)
                item.setCheckState(Qt.CheckState.Checked if obj.display.visible else Qt.CheckState.Unchecked)
                item.setToolTip(f"{obj.kind}: {obj.name}")
                self.list.addItem(item)
        self._sync_selection()

    def _row_of(self, object_id: int) -> int:
        for row in range(self.list.count()):
            item = self.list.item(row)
            if item is not None and item.data(ID_ROLE) == object_id:
                return row
        return -1

    def _object_changed(self, object_id: int) -> None:
        row = self._row_of(object_id)
        if row < 0:
            return
        obj = self.doc.object(object_id)
        item = self.list.item(row)
        assert item is not None
        with signals_blocked(self.list):
            item.setText(obj.name)
            item.setCheckState(Qt.CheckState.Checked if obj.display.visible else Qt.CheckState.Unchecked)

    def _sync_selection(self) -> None:
        row = -1 if self.doc.selected_id is None else self._row_of(self.doc.selected_id)
        chosen = set(self.doc.selected_ids)
        with signals_blocked(self.list):
            model = self.list.selectionModel()
            assert model is not None
            model.setCurrentIndex(self.list.model().index(row, 0),  # type: ignore[union-attr]  # row -1: none
                                  model.SelectionFlag.NoUpdate)
            for r in range(self.list.count()):
                item = self.list.item(r)
                if item is not None:
                    item.setSelected(item.data(ID_ROLE) in chosen)
        has = row >= 0
        self.duplicate_button.setEnabled(has)
        self.delete_button.setEnabled(has)

    def _selection_edited(self) -> None:
        """The user changed the list's selection: the document selects those objects, the
        list's current item (when selected) the current object."""
        ids = [item.data(ID_ROLE) for item in self.list.selectedItems()]
        current = self.list.currentItem()
        current_id = current.data(ID_ROLE) if current is not None and current.isSelected() else None
        order = [self.doc.ids().index(i) for i in ids]
        ids = [i for _, i in sorted(zip(order, ids))]
        self.doc.select_objects(ids, current=current_id)

    def _item_edited(self, item: QListWidgetItem) -> None:
        object_id = item.data(ID_ROLE)
        obj = self.doc.object(object_id)
        visible = item.checkState() == Qt.CheckState.Checked
        name = item.text().strip()
        if visible != obj.display.visible:
            new = with_display(obj, visible=visible)
            self.undo.push(ReplaceObject(self.doc, object_id, obj, new, ("Show " if visible else "Hide ") + obj.name))
            return
        if name == obj.name:
            return
        if not name or name in self.doc.names():
            with signals_blocked(self.list):
                item.setText(obj.name)
            self.notify("Name refused: it must be unique" if name else "Name refused: it must not be empty")
            return
        self.undo.push(ReplaceObject(self.doc, object_id, obj, replace(obj, name=name), f"Rename to {name}"))

    def duplicate_selected(self) -> None:
        obj = self.doc.selected_object()
        if obj is None:
            return
        copy = replace(obj, name=self.doc.unique_name(copy_base(obj.name) + " copy"))
        index = self.doc.index_of(self.doc.selected_id) + 1  # type: ignore[arg-type]
        self.undo.push(AddObject(self.doc, copy, f"Duplicate {obj.name}", index))

    def delete_selected(self) -> None:
        if self.doc.selected_id is not None:
            self.undo.push(RemoveObject(self.doc, self.doc.selected_id))


def copy_base(name: str) -> str:
    """The name a copy is named after: without the " copy" (or " copy 3") a copy of a copy
    already carries, so duplicates read "fitted curve copy", "fitted curve copy 2", ... and never
    "fitted curve copy copy"."""
    return re.sub(r"( copy( \d+)?)+$", "", name) or name
