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

A cell refused on Return (no number, a value the engine refuses) keeps the stored value, and
:func:`reopen_refused` opens its editor again holding the typed text, tinted as a refused field,
so the user corrects what they typed instead of typing it again (Escape gives up).
"""
from __future__ import annotations

from typing import Callable

from PyQt6.QtCore import QItemSelectionModel, QModelIndex, QTimer
from PyQt6.QtGui import QPalette
from PyQt6.QtWidgets import QAbstractItemDelegate, QAbstractItemView, QApplication, QLineEdit, QTableWidget, QWidget

from .refusing_field import REFUSED_TINT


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


def focus_inside(table: QAbstractItemView) -> bool:
    """The keyboard is in ``table`` or its cell editor (a Return, not a click elsewhere)."""
    focus = QApplication.focusWidget()
    while focus is not None and focus is not table:
        focus = focus.parentWidget()
    return focus is table


def reopen_refused(table: QAbstractItemView, row: int, column: int, text: str) -> None:
    """Once the refused editor is gone (a later turn of the event loop), open the cell's editor
    again holding ``text``, tinted, its ``refused`` property true; nothing when the focus
    has left the table (the user clicked elsewhere) or the cell is gone."""
    if not focus_inside(table):
        return

    def reopen() -> None:
        model = table.model()
        if model is None or not (0 <= row < model.rowCount()) or open_editor(table) is not None:
            return
        index = model.index(row, column)
        selection = table.selectionModel()
        if selection is not None:
            selection.setCurrentIndex(index, QItemSelectionModel.SelectionFlag.NoUpdate)
        QAbstractItemView.edit(table, index)
        edit = open_editor(table)
        if edit is None or not isinstance(edit[1], QLineEdit):
            return
        editor = edit[1]
        assert isinstance(editor, QLineEdit)
        editor.setText(text)
        palette = editor.palette()
        palette.setColor(QPalette.ColorRole.Base, REFUSED_TINT)
        editor.setPalette(palette)
        editor.setAutoFillBackground(True)
        editor.setProperty("refused", True)
        editor.setFocus()

    committing = QApplication.focusWidget()
    if isinstance(committing, QLineEdit):        # the refused editor: reopen once it is gone, or it
        committing.destroyed.connect(lambda *_: QTimer.singleShot(0, reopen))   # commits again
    else:
        QTimer.singleShot(0, reopen)
