"""The echo: every change of the design, wherever it came from (a menu, the mouse, a panel, the
console), as the Python line that makes it — the log the console shows and a macro records.

The log holds *entries* as the undo stack reports them (``app.model.recorded_stack``): a step
(before, after, its commands' lines), an undo or redo by some steps, or a new document. An
entry's lines are worked out only when asked for (:meth:`EchoLog.lines`; the console asks while
it is open, a macro when it is saved), by :func:`knotwork.echo.step_lines`, which keeps a line
only when replaying it gives the design after the step byte for byte. Building the log costs a
tuple per step; nothing of :mod:`knotwork` is imported until a line is asked for.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from PyQt6.QtCore import QObject, pyqtSignal

from app.model.document import Document
from app.model.recorded_stack import RecordedUndoStack, Step

#: the log keeps this many entries (older ones are dropped; a macro being recorded keeps its own)
KEPT = 5000


@dataclass
class Entry:
    kind: str                      # "step", "move" (undo / redo) or "reset"
    step: Step | None = None
    steps: int = 0
    _lines: list[str] | None = field(default=None, repr=False)

    def forget(self) -> None:
        self._lines = None


class EchoLog(QObject):
    #: a new entry, or (``grown``) the last one updated by a merge
    appended = pyqtSignal(object, bool, arguments=["entry", "grown"])

    def __init__(self, doc: Document, undo: Any) -> None:
        super().__init__(undo)
        self.entries: list[Entry] = []
        self._last_step: Entry | None = None
        if isinstance(undo, RecordedUndoStack):
            undo.stepped.connect(self._stepped)
            undo.moved.connect(self._moved)
        doc.reset.connect(self._reset)

    def _add(self, entry: Entry, grown: bool = False) -> None:
        if not grown:
            self.entries.append(entry)
            del self.entries[:-KEPT]
        self.appended.emit(entry, grown)

    def _stepped(self, step: Step, merged: bool) -> None:
        if merged and self._last_step is not None and self._last_step.step is step:
            self._last_step.forget()
            self._add(self._last_step, grown=True)
            return
        self._last_step = Entry("step", step)
        self._add(self._last_step)

    def _moved(self, steps: int) -> None:
        self._last_step = None
        self._add(Entry("move", steps=steps))

    def _reset(self) -> None:
        self._last_step = None
        self._add(Entry("reset"))

    @staticmethod
    def lines(entry: Entry) -> list[str]:
        """The Python lines of an entry (worked out once, on first asking)."""
        if entry._lines is None:
            entry._lines = _lines(entry)
        return entry._lines


def _lines(entry: Entry) -> list[str]:
    if entry.kind == "move":
        verb, count = ("undo", -entry.steps) if entry.steps < 0 else ("redo", entry.steps)
        return [f"knotwork.{verb}({count if count > 1 else ''})"]
    if entry.kind == "reset":
        return ["# a design was opened: the lines below start from it"]
    from knotwork.echo import step_lines
    from knotwork.lines import call

    step = entry.step
    assert step is not None
    lines = step_lines(step.before, step.after, _hints(step.hints), step.text, step.tolerance)
    return lines or [call("mark", step.text)]          # a step that changed nothing is still a step


def _hints(hints: list[str | None]) -> list[str]:
    """The commands' own lines, when every command carried one ("" : covered by another's)."""
    if not hints or any(h is None for h in hints):
        return []
    return [h for h in hints if h]
