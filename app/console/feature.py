"""View › Python Console (F12), Tools › Run Script… and Tools › Record Macro.

The console dock is placed at start-up but empty: its widget, the interpreter and the
:mod:`knotwork` module are loaded when it is first shown, so the editor's start does not grow.
The echo log (``echo_log.EchoLog``) listens from the start, so the console shows, when opened,
the lines of what was done before; it costs a tuple per undo step until a line is asked for.
A macro records the echoed lines from Start to Stop into a ``.py`` file that ``knotwork run``
or Tools › Run Script… plays back.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import QFileDialog

from app.actions import ALWAYS, ActionSpec
from app.editor import DockSpec, EditorContext, Feature, make_dock

from .echo_log import EchoLog, Entry

if TYPE_CHECKING:
    from .widget import ConsoleWidget

TITLE = "Python Console"


class Selection:
    """What is selected, by name: ``selection.objects``, ``selection.current``, ``selection.points``."""

    def __init__(self, doc: Any) -> None:
        self._doc = doc

    @property
    def objects(self) -> list[str]:
        return [self._doc.object(i).name for i in self._doc.selected_ids if i in self._doc]

    @property
    def current(self) -> str | None:
        obj = self._doc.selected_object()
        return None if obj is None else obj.name

    @property
    def points(self) -> list[Any]:
        return [list(k) if isinstance(k, tuple) else k for k in self._doc.selected_points]

    def __repr__(self) -> str:
        return f"selection(objects={self.objects!r}, current={self.current!r}, points={self.points!r})"


class Console:
    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.log = EchoLog(ctx.doc, ctx.undo)
        self.dock = make_dock(ctx.parent, TITLE)
        self.dock.visibilityChanged.connect(self._shown)
        self.widget: ConsoleWidget | None = None
        self.recording: list[Entry] | None = None
        self.log.appended.connect(self._appended)

    # ------------------------------------------------------------------ the widget, on first show
    def _shown(self, visible: bool) -> None:
        if visible and self.widget is None:
            self.build()

    def build(self) -> "ConsoleWidget":
        if self.widget is not None:
            return self.widget
        import numpy as np

        import core
        import knotwork

        from .session import DocumentSession
        from .widget import ConsoleWidget

        self.session = DocumentSession(self.ctx.doc, self.ctx.undo)
        names = {"__name__": "__console__", "doc": self.ctx.doc, "selection": Selection(self.ctx.doc),
                 "knotwork": knotwork, "core": core, "np": np}
        self.widget = ConsoleWidget(names, self.session, self.ctx.settings)
        self.dock.setWidget(self.widget)
        for entry in self.log.entries:                         # what was done before it opened
            self.widget.echo(entry, self.log.lines(entry))
        return self.widget

    def show(self) -> "ConsoleWidget":
        self.dock.show()
        self.dock.raise_()
        widget = self.build()
        widget.setFocus()
        return widget

    def toggle(self) -> None:
        """View › Python Console: show it (built now if need be) and focus its input, or hide it."""
        if self.dock.isVisible() and self.widget is not None and self.widget.input.hasFocus():
            self.dock.hide()
        else:
            self.show()

    def _appended(self, entry: Entry, grown: bool) -> None:
        if self.recording is not None and not grown:
            self.recording.append(entry)
        if self.widget is not None:
            self.widget.echo(entry, self.log.lines(entry), grown)

    # ------------------------------------------------------------------ Tools
    def ask_run_script(self) -> None:
        name, _ = QFileDialog.getOpenFileName(self.ctx.parent, "Run Script", "", "Python scripts (*.py)")
        if name:
            self.run_script(Path(name))

    def run_script(self, path: Path) -> bool:
        widget = self.show()
        ok = widget.run_script(path, self.ctx.doc, self.ctx.undo)
        self.ctx.notify(f"Ran {path.name}" if ok else f"{path.name} failed: see the Python console")
        return ok

    def toggle_recording(self, on: bool) -> None:
        if on:
            self.start_recording()
            return
        name, _ = QFileDialog.getSaveFileName(self.ctx.parent, "Save Macro", "macro.py", "Python scripts (*.py)")
        self.stop_recording(Path(name) if name else None)

    def start_recording(self) -> None:
        self.recording = []
        self.ctx.notify("Recording a macro: Tools › Record Macro again stops it and saves the file")

    def stop_recording(self, path: Path | None) -> str:
        """Stop; write the recorded lines to ``path`` (None: drop them). Returns the macro's text."""
        entries, self.recording = self.recording or [], None
        action = self.ctx.parent.findChild(QAction, "tools.record_macro")
        if action is not None and action.isChecked():
            action.setChecked(False)
        text = macro_text(self.log, entries)
        if path is None:
            self.ctx.notify("Macro dropped")
            return text
        try:
            path.write_text(text, encoding="utf-8")
        except OSError as exc:
            self.ctx.notify(f"Cannot write {path}: {exc.strerror or exc}")
            return text
        self.ctx.notify(f"Macro saved as {path.name} ({len(entries)} steps)")
        return text

    def close(self) -> None:
        self.recording = None


def macro_text(log: EchoLog, entries: list[Entry]) -> str:
    body = [line for entry in entries for line in log.lines(entry)]
    return ('"""A Knotwork macro: run it with Tools › Run Script… or knotwork run MACRO.py DESIGN.json."""\n'
            "import knotwork\n\n" + "".join(line + "\n" for line in body))


def build(ctx: EditorContext) -> tuple[Feature, Console]:
    console = Console(ctx)
    specs = [
        ActionSpec("view.console", "View", "P&ython Console", console.toggle, "F12", section="panels",
                   tip="Show the Python console (again: hide it): the design, knotwork and core; every command echoed"),
        ActionSpec("tools.run_script", "Tools", "&Run Script…", console.ask_run_script, "Ctrl+Shift+R",
                   "Run a Python script on the open design as one undo step", ALWAYS, section="scripts"),
        ActionSpec("tools.record_macro", "Tools", "Record &Macro", console.toggle_recording,
                   tip="Start, and stop and save, a macro of the echoed commands", checkable=True, section="scripts"),
    ]
    dock = DockSpec(console.dock, Qt.DockWidgetArea.BottomDockWidgetArea, hidden=True, tab_with="Basis functions")
    return Feature(actions=specs, docks=[dock], close=console.close), console
