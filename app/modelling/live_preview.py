"""The document's preview, kept open while a dialog is and given each new proposal in place
(``Document.previewing`` shows one fixed object for a ``with`` block; a dialog's proposal
changes with every option it offers and every move of its source curves), and the watch on
those sources that tells the (non-modal) dialog when to recompute or close."""
from __future__ import annotations

from contextlib import AbstractContextManager
from typing import Any, Callable, Sequence

from app.model.document import Document
from core.design.model import DesignObject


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


class SourceWatch:
    """Follows the source objects of an open dialog: ``changed()`` when one of them changes
    (a point dragged in the view, an undo, a table edit: ``geometry_changed`` / ``points_moved``),
    ``gone(name)`` when one is removed or the design is replaced. :meth:`close` disconnects."""

    def __init__(self, doc: Document, ids: Sequence[int], changed: Callable[[], None],
                 gone: Callable[[str], None]) -> None:
        self.doc, self.ids = doc, tuple(ids)
        self.names = {i: doc.object(i).name for i in self.ids}
        self._changed, self._gone = changed, gone
        self._links: list[tuple[Any, Callable[..., None]]] = [
            (doc.geometry_changed, self._on_change), (doc.points_moved, self._on_change),
            (doc.object_removed, self._on_removed), (doc.reset, self._on_reset)]
        for signal, slot in self._links:
            signal.connect(slot)

    def _on_change(self, object_id: int, *_: object) -> None:
        if object_id in self.ids:
            self._changed()

    def _on_removed(self, object_id: int) -> None:
        if object_id in self.ids:
            self._gone(self.names[object_id])

    def _on_reset(self) -> None:
        self._gone("every object (a new design)")

    def close(self) -> None:
        for signal, slot in self._links:
            signal.disconnect(slot)
        self._links = []
