"""The options dialog of a modelling command: its fields, a one-line reason when the options
cannot make a result, an optional "Hide the source curves", and a LIVE PREVIEW of the result
over the scene, recomputed whenever an option changes -- and, since the dialog is NON-MODAL
(it stays open beside the view while the user works in it), whenever a source curve changes:
:meth:`ConstructionDialog.schedule` coalesces the moves of a drag into one recompute per pass of
the event loop. Nothing in the document changes until OK; the caller then pushes the result
(made from the sources as they are then) as one undo step. Cancel or closing the dialog takes
the preview away."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtWidgets import QCheckBox, QDialog, QDialogButtonBox, QFormLayout, QLabel, QWidget

from app.messages import beside_the_view
from core import SplineError
from core.design.model import DesignObject

from .fields import Field, changed_signal, make_widget, read
from .live_preview import LivePreview


@dataclass(frozen=True)
class Outcome:
    """What the options make: the proposed object and a note for the user (a measured error)."""

    obj: DesignObject
    note: str = ""
    #: the options that made it (the echo writes them as the verb's arguments)
    values: Any = None


Build = Callable[[dict[str, Any]], Outcome]


class ConstructionDialog(QDialog):
    """``build(values)`` makes the result from the fields' values (raising a SplineError that
    says why it cannot); :attr:`outcome` holds the last good result, None while the reason
    shows (then OK is disabled)."""

    def __init__(self, parent: QWidget | None, title: str, fields: Sequence[Field], build: Build,
                 preview: LivePreview, hide_option: bool = False, intro: str = "") -> None:
        super().__init__(parent)
        self.setWindowTitle(title)
        self.setModal(False)
        self.setWindowModality(Qt.WindowModality.NonModal)
        self.fields, self.build, self.preview = list(fields), build, preview
        self._pending = False
        self.recomputes = 0                     # how many results were made (the benchmark reads it)
        self.finished.connect(self._finish)
        self.widgets: dict[str, QWidget] = {}
        self.outcome: Outcome | None = None
        form = QFormLayout(self)
        if intro:
            words = QLabel(intro)
            words.setWordWrap(True)
            form.addRow(words)
        for field in self.fields:
            widget = make_widget(field)
            self.widgets[field.key] = widget
            form.addRow(field.label, widget)
            changed_signal(widget).connect(self.recompute)
        self.hide_sources = QCheckBox("Hide the source curves")
        self.hide_sources.setObjectName("hide_sources")
        self.hide_sources.setToolTip("Hide the curves the result is made from (they stay in the design)")
        if hide_option:
            form.addRow(self.hide_sources)
        self.note = QLabel("")
        self.note.setObjectName("note")
        self.note.setWordWrap(True)
        self.reason = QLabel("")
        self.reason.setObjectName("reason")
        self.reason.setStyleSheet("color: #b00020")
        self.reason.setWordWrap(True)
        form.addRow(self.note)
        form.addRow(self.reason)
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        form.addRow(self.buttons)
        self.recompute()

    @property
    def ok_button(self) -> Any:
        return self.buttons.button(QDialogButtonBox.StandardButton.Ok)

    def values(self) -> dict[str, Any]:
        return {f.key: read(f, self.widgets[f.key]) for f in self.fields}

    def schedule(self) -> None:
        """Recompute once the events waiting now are handled (a drag's moves: one result each pass)."""
        if not self._pending and self.isVisible():
            self._pending = True
            QTimer.singleShot(0, self._run_pending)

    def _run_pending(self) -> None:
        if self._pending and self.isVisible():
            self.recompute()
        self._pending = False

    def recompute(self, *_: object) -> None:
        """Make the result from the options now, and show it (or the reason there is none)."""
        self._pending = False
        self.recomputes += 1
        try:
            self.outcome = self.build(self.values())
        except (SplineError, ValueError) as error:      # a core rule broken: say which, propose nothing
            self.outcome = None
            self.reason.setText(str(error).splitlines()[0] if str(error) else type(error).__name__)
            self.note.setText("")
            self.preview.show(None)
        else:
            self.reason.setText("")
            self.note.setText(self.outcome.note)
            self.preview.show(self.outcome.obj)
        self.ok_button.setEnabled(self.outcome is not None)
        self._fit_words()

    def _fit_words(self) -> None:
        """Grow the dialog to show the whole reason and note (a wrapped label's height is set
        for the width the dialog had when it was laid out: the Offset refusal was cut off)."""
        layout = self.layout()
        if layout is None:
            return
        layout.activate()
        wanted = layout.totalHeightForWidth(self.width()) if layout.hasHeightForWidth() else -1
        if wanted > self.height():
            self.resize(self.width(), wanted)

    def open_beside(self) -> None:
        """Show it, non-modal, beside the view (the preview it asks about stays in sight)."""
        beside_the_view(self, self.parentWidget())
        self.show()
        self.raise_()

    def accept(self) -> None:
        """OK: the result of the sources as they are now (a recompute still waiting runs first)."""
        if self._pending:
            self.recompute()
        if self.outcome is not None:
            super().accept()

    def _finish(self, *_: object) -> None:
        self._pending = False
        self.preview.close()
