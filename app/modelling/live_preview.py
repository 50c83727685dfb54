"""The document's preview, kept open while a dialog is and given each new proposal in place
(``Document.previewing`` shows one fixed object for a ``with`` block; a dialog's proposal
changes with every option it offers)."""
from __future__ import annotations

from contextlib import AbstractContextManager
from typing import Any

from core.design.model import DesignObject

from app.model.document import Document


class LivePreview:
    """Shows a proposed object over the scene until :meth:`close`; ``show(None)`` takes it away
    (there is nothing to propose while an option is wrong)."""

    def __init__(self, doc: Document) -> None:
        self.doc = doc
        self._open: AbstractContextManager[Any] | None = None

    @property
    def shown(self) -> DesignObject | None:
        return self.doc.preview if self._open is not None else None

    def show(self, obj: DesignObject | None) -> None:
        if obj is None:
            self.close()
        elif self._open is None:
            self._open = self.doc.previewing(obj)
            self._open.__enter__()
        else:                                   # the with block stays open: only the object changes
            self.doc.preview = obj
            self.doc.preview_changed.emit()

    def close(self) -> None:
        if self._open is not None:
            opened, self._open = self._open, None
            opened.__exit__(None, None, None)
