"""An open cell editor when its table is refreshed from the document.

A document change can reach a table while one of its cells is being typed into and still has
the keyboard: an undo or redo from the menu, a selection made in code, an object added by a
shortcut, Shift+wheel over the view (none of them move the focus, so the editor does not commit
first). Replacing the items under that editor let Qt close it behind our back: the typed text was
lost silently, or committed later against whatever the table showed by then.

The rule here: before a table is rebuilt, its open editor is closed explicitly without
committing. If it held text the table does not (the user's typing, not yet committed), the
caller gets a sentence naming the dropped edit to show next to the fields. During the editor's
own commit its text is already in the item, so nothing is reported.
"""
from __future__ import annotations

from typing import Callable

from PyQt6.QtCore import QModelIndex
from PyQt6.QtWidgets import QAbstractItemDelegate, QAbstractItemView, QLineEdit, QTableWidget, QWidget


def open_editor(table: QAbstractItemView) -> tuple[QModelIndex, QWidget] | None:
    """The cell being edited and its editor widget, if an edit is in progress."""
    if table.state() != QAbstractItemView.State.EditingState:
        return None
    index = table.currentIndex()
    editor = table.indexWidget(index) if index.isValid() else None
    return (index, editor) if editor is not None else None


def pending_text(table: QTableWidget) -> str | None:
    """What the user has typed into the open editor and the table does not hold yet."""
    edit = open_editor(table)
    if edit is None or not isinstance(edit[1], QLineEdit):
        return None
    index, editor = edit
    assert isinstance(editor, QLineEdit)
    item = table.item(index.row(), index.column())
    stored = item.text() if item is not None else ""
    return None if editor.text() == stored else editor.text()


def drop_open_edit(table: QTableWidget, describe: Callable[[int, int], str]) -> str | None:
    """Close the open editor without committing it. Returns a notice naming the edit when typed
    text was dropped (``describe(row, column)`` names the cell), else None."""
    edit = open_editor(table)
    if edit is None:
        return None
    index, editor = edit
    typed = pending_text(table)
    table.closeEditor(editor, QAbstractItemDelegate.EndEditHint.RevertModelCache)
    if typed is None:
        return None
    return (f"Edit of {describe(index.row(), index.column())} ({typed!r}) not applied: the object changed "
            "while it was being typed (undo, redo, selection or another edit); enter it again")
