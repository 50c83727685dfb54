"""The refusal of a typed number field, shared by :class:`.number_field.ExactSpinBox` and
:class:`.number_field.IntSpinBox` (Blender and Rhino style).

Qt's spin boxes put the old value back the moment a typed text cannot be taken (Return, focus
out), so the user loses what they typed and cannot correct it. Here the text stays: the field is
tinted (``REFUSED_TINT``, its ``refused`` property true), ``refusal`` holds the reason and the
field's ``refused(reason)`` signal says it to the panel, which shows it under the field. The
value does not change meanwhile. Escape puts the value's text back (and is the field's, not the
window's Select None); a valid value commits; any value shown again (set by the document,
stepped by an arrow) ends the refusal with ``refused("")``.

A class using it defines ``refused = pyqtSignal(str)`` and ``why_refused(text) -> str`` ("" when
the text can be taken) and calls :meth:`RefusingField.start_refusing` in its constructor.
"""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QEvent, Qt
from PyQt6.QtGui import QColor, QFocusEvent, QKeyEvent, QPalette

#: the tint of a refused field's text area (a light red: the error label's red, #b00020, faded)
REFUSED_TINT = QColor("#ffdde3")
ENTER_KEYS = (Qt.Key.Key_Return, Qt.Key.Key_Enter)


class RefusingField:
    """Mixin before QAbstractSpinBox's subclass: ``class F(RefusingField, QSpinBox)``."""

    refused: Any
    refusal: str

    def why_refused(self, text: str) -> str:
        raise NotImplementedError

    def start_refusing(self: Any) -> None:
        self.refusal = ""
        self._keeping = False                    # focus out is putting refused text back
        self._plain_palette = QPalette(self.palette())
        self._plain_tip = ""
        edit = self.lineEdit()
        assert edit is not None
        edit.textChanged.connect(self._text_changed)

    def typed_text(self: Any) -> str:
        edit = self.lineEdit()
        return edit.text() if edit is not None else self.text()

    def pending(self: Any) -> bool:
        """The field shows text that is not its value (typed, not yet committed, or refused)."""
        return self.typed_text() != self.textFromValue(self.value())

    def restore(self: Any) -> None:
        """Escape: the value's text back, the refusal over."""
        edit = self.lineEdit()
        if edit is not None:
            edit.setText(self.textFromValue(self.value()))     # ends the refusal (_text_changed)
            edit.selectAll()
        self._end_refusal()

    def _refuse(self: Any, reason: str) -> None:
        if not self.refusal:
            self._plain_tip = self.toolTip()
        self.refusal = reason
        self.setToolTip(reason)                  # said by the field itself too (in a dialog: no label)
        palette = QPalette(self._plain_palette)
        palette.setColor(QPalette.ColorRole.Base, REFUSED_TINT)
        self.setPalette(palette)
        self.setProperty("refused", True)
        self.refused.emit(reason)

    def _end_refusal(self: Any) -> None:
        if self.refusal:
            self.refusal = ""
            self.setToolTip(self._plain_tip)
            self.setPalette(self._plain_palette)
            self.setProperty("refused", False)
            self.refused.emit("")

    def _text_changed(self: Any, text: str) -> None:
        if self.refusal and not self._keeping and text == self.textFromValue(self.value()):
            self._end_refusal()                  # a value shown again: set, stepped, undone

    def event(self: Any, event: QEvent | None) -> bool:
        """Escape belongs to a field with something to put back (not to Select None)."""
        if (event is not None and event.type() == QEvent.Type.ShortcutOverride and isinstance(event, QKeyEvent)
                and event.key() == Qt.Key.Key_Escape and (self.pending() or self.refusal)):
            event.accept()
            return True
        return super(RefusingField, self).event(event)  # type: ignore[misc]  # a mixin: the Qt class comes next

    def keyPressEvent(self: Any, event: QKeyEvent | None) -> None:
        if event is not None and event.key() in ENTER_KEYS:
            reason = self.why_refused(self.typed_text())
            if reason:                           # Qt would put the old value back: keep the text
                self._refuse(reason)
                event.accept()
                return
            self._end_refusal()
        elif event is not None and event.key() == Qt.Key.Key_Escape and (self.pending() or self.refusal):
            self.restore()
            event.accept()
            return
        super(RefusingField, self).keyPressEvent(event)  # type: ignore[misc]  # a mixin: the Qt class comes next

    def focusOutEvent(self: Any, event: QFocusEvent | None) -> None:
        """Leaving the field commits a valid value; refused text stays, tinted, to be corrected."""
        typed = self.typed_text()
        reason = self.why_refused(typed) if self.pending() else ""
        self._keeping = bool(reason)
        try:
            super(RefusingField, self).focusOutEvent(event)  # type: ignore[misc]  # Qt puts the old text back ...
        finally:
            self._keeping = False
        edit = self.lineEdit()
        if reason and edit is not None:          # ... and the typed text returns, still refused
            edit.blockSignals(True)
            try:
                edit.setText(typed)
            finally:
                edit.blockSignals(False)
            if reason != self.refusal:
                self._refuse(reason)

    def fixup(self: Any, text: str | None) -> str:
        return text or ""                        # refused text is kept (see keyPressEvent)

    def stepBy(self: Any, steps: int) -> None:
        if self.refusal:                         # an arrow steps from the value, not the refused text
            self.restore()
        super(RefusingField, self).stepBy(steps)  # type: ignore[misc]  # a mixin: the Qt class comes next

