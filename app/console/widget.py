"""The Python console: an output pane and an input line on the standard library's
:class:`code.InteractiveConsole`, completion by :mod:`rlcompleter`, history kept in the settings
across runs. Built only when the console is first shown (``app.console.feature``).

Each input runs with the :mod:`knotwork` verbs bound to the open document
(``app.console.session.DocumentSession``), its prints and errors in the output; a refusal (a
:class:`~core.errors.SplineError`) shows as its one line, as the editor's notice does, other
errors as Python's traceback of the console's own lines. The echo of every change of the design
appears in the output as it happens, in the echo's colour.
"""
from __future__ import annotations

import code
import contextlib
import re
import rlcompleter
import sys
import traceback
from pathlib import Path
from typing import Any, Callable

from PyQt6.QtCore import QEvent, QSettings, Qt
from PyQt6.QtGui import QColor, QFont, QFontDatabase, QKeyEvent, QTextCharFormat, QTextCursor
from PyQt6.QtWidgets import QHBoxLayout, QLabel, QLineEdit, QPlainTextEdit, QVBoxLayout, QWidget

from core.errors import SplineError
from knotwork.session import Session, use

HISTORY_KEY = "console/history"
HISTORY_KEPT = 500
COLOURS = {"input": "#202020", "output": "#202020", "error": "#b00020", "echo": "#1f5fa0", "note": "#707070"}
_NAME_AT_END = re.compile(r"[A-Za-z_][\w.]*$")


class _Writer:
    """A file-like object whose text goes to the output pane in one colour."""

    def __init__(self, write: Callable[[str, str], None], kind: str) -> None:
        self._write, self.kind = write, kind

    def write(self, text: str) -> int:
        if text:
            self._write(text, self.kind)
        return len(text)

    def flush(self) -> None:
        pass


class Interpreter(code.InteractiveConsole):
    """Runs each input with the verbs on ``session`` and the output captured."""

    def __init__(self, names: dict[str, Any], session: Session, write: Callable[[str, str], None]) -> None:
        super().__init__(names, filename="<console>")
        self.session, self._write = session, write
        self.out, self.err = _Writer(write, "output"), _Writer(write, "error")

    def runcode(self, code_object: Any) -> None:
        with use(self.session), contextlib.redirect_stdout(self.out), contextlib.redirect_stderr(self.err):
            super().runcode(code_object)

    def write(self, data: str) -> None:
        self._write(data, "error")

    def showtraceback(self) -> None:
        """Written here, never to ``sys.excepthook`` (the editor's hook would take it away)."""
        kind, value, tb = sys.exc_info()
        if value is None or kind is None:
            return
        if isinstance(value, SplineError):
            self.write(f"{kind.__name__}: {value}\n")        # a refusal: its one line
            return
        lines = traceback.format_exception(kind, value, tb.tb_next if tb is not None else None)
        self.write("".join(lines))

    def showsyntaxerror(self, filename: str | None = None, **_: Any) -> None:
        kind, value, _tb = sys.exc_info()
        if value is not None and kind is not None:
            self.write("".join(traceback.format_exception_only(kind, value)))


class InputLine(QLineEdit):
    """The input: Enter runs, Up / Down walk the history, Tab completes."""

    def __init__(self, console: "ConsoleWidget") -> None:
        super().__init__()
        self.console = console

    def event(self, e: QEvent | None) -> bool:
        if isinstance(e, QKeyEvent) and e.type() == QEvent.Type.KeyPress and e.key() == Qt.Key.Key_Tab:
            self.console.complete()
            return True                                     # Tab completes instead of moving the focus
        return super().event(e)

    def keyPressEvent(self, e: QKeyEvent | None) -> None:
        if e is not None and e.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter):
            self.console.submit()
        elif e is not None and e.key() == Qt.Key.Key_Up:
            self.console.walk_history(-1)
        elif e is not None and e.key() == Qt.Key.Key_Down:
            self.console.walk_history(+1)
        else:
            super().keyPressEvent(e)


class ConsoleWidget(QWidget):
    def __init__(self, names: dict[str, Any], session: Session, settings: QSettings,
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.names, self.settings = names, settings
        self.output = QPlainTextEdit()
        self.output.setReadOnly(True)
        self.output.setObjectName("console-output")
        font = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont)
        font.setStyleHint(QFont.StyleHint.Monospace)
        self.output.setFont(font)
        self.prompt = QLabel(">>>")
        self.prompt.setFont(font)
        self.input = InputLine(self)
        self.input.setFont(font)
        self.input.setObjectName("console-input")
        self.input.setToolTip("Python, with doc, selection, knotwork, core and np (Tab completes, Up / Down: history)")
        row = QHBoxLayout()
        row.setContentsMargins(0, 0, 0, 0)
        row.addWidget(self.prompt)
        row.addWidget(self.input, 1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addWidget(self.output, 1)
        layout.addLayout(row)
        self.interpreter = Interpreter(names, session, self.write)
        self.history: list[str] = [str(h) for h in (settings.value(HISTORY_KEY) or [])][-HISTORY_KEPT:]
        self._walk = len(self.history)
        self._echo: tuple[object, int, int] | None = None       # (entry, start, end) of the last echo shown
        self.completer = rlcompleter.Completer(names)
        self.write("Python console: doc, selection, knotwork, core, np. Every change of the design is echoed "
                   "below as the knotwork line that makes it.\n", "note")
        self.setFocusProxy(self.input)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type the proxy as Self

    # ------------------------------------------------------------------ output
    def write(self, text: str, kind: str = "output") -> None:
        cursor = self.output.textCursor()
        cursor.movePosition(QTextCursor.MoveOperation.End)
        form = QTextCharFormat()
        form.setForeground(QColor(COLOURS.get(kind, COLOURS["output"])))
        cursor.insertText(text, form)
        self.output.setTextCursor(cursor)
        self.output.ensureCursorVisible()

    def text(self) -> str:
        return self.output.toPlainText()

    def _end(self) -> int:
        cursor = self.output.textCursor()
        cursor.movePosition(QTextCursor.MoveOperation.End)
        return cursor.position()

    def echo(self, entry: object, lines: list[str], grown: bool = False) -> None:
        """Show an entry's lines; a grown entry (a merge) replaces its lines if they are still last."""
        if grown and self._echo is not None and self._echo[0] is entry and self._echo[2] == self._end():
            cursor = self.output.textCursor()
            cursor.setPosition(self._echo[1])
            cursor.movePosition(QTextCursor.MoveOperation.End, QTextCursor.MoveMode.KeepAnchor)
            cursor.removeSelectedText()
        start = self._end()
        if lines:
            self.write("".join(line + "\n" for line in lines), "echo")
        self._echo = (entry, start, self._end())

    # ------------------------------------------------------------------ input
    def submit(self) -> None:
        self.run_line(self.input.text())

    def run_line(self, line: str) -> bool:
        """Run one line as if typed; returns whether more input is needed (an open block)."""
        self.input.clear()
        self.write(f"{self.prompt.text()} {line}\n", "input")
        if line.strip():
            self._remember(line)
        more = self.interpreter.push(line)
        self.prompt.setText("..." if more else ">>>")
        return bool(more)

    def run(self, source: str) -> None:
        """Run several lines (a pasted block), each as if typed, then close an open block."""
        more = False
        for line in source.splitlines():
            if more and line and not line[0].isspace():
                self.run_line("")                           # the blank line that ends a block
            more = self.run_line(line)
        if more:
            self.run_line("")

    def _remember(self, line: str) -> None:
        if not self.history or self.history[-1] != line:
            self.history.append(line)
            del self.history[:-HISTORY_KEPT]
            self.settings.setValue(HISTORY_KEY, self.history)
        self._walk = len(self.history)

    def walk_history(self, step: int) -> None:
        if not self.history:
            return
        self._walk = max(0, min(len(self.history), self._walk + step))
        self.input.setText(self.history[self._walk] if self._walk < len(self.history) else "")

    def complete(self) -> None:
        """Tab: complete the name before the cursor; several candidates are listed."""
        text = self.input.text()[: self.input.cursorPosition()]
        match = _NAME_AT_END.search(text)
        if match is None:
            return
        word = match.group(0)
        found: list[str] = []
        while len(found) < 200:
            candidate = self.completer.complete(word, len(found))
            if candidate is None:
                break
            found.append(candidate)
        found = sorted(set(found))
        if not found:
            return
        common = found[0] if len(found) == 1 else _common_prefix(found)
        if len(found) > 1:
            self.write("  ".join(f.rsplit(".", 1)[-1] for f in found) + "\n", "note")
        if len(common) > len(word):
            rest = self.input.text()[self.input.cursorPosition():]
            self.input.setText(text[: match.start()] + common + rest)
            self.input.setCursorPosition(match.start() + len(common))

    def run_script(self, path: Path, doc: Any, undo: Any) -> bool:
        """Tools › Run Script…: the script runs on a copy of the design (with a history of its
        own, so it may undo), and what it leaves becomes ONE undo step; its output goes here, an
        error is named by its line and changes nothing. Returns whether it succeeded."""
        from knotwork.script import ScriptError, run_file
        from knotwork.session import MemorySession

        from .session import apply_result

        self.write(f"# run {path}\n", "note")
        apart = MemorySession(doc.design(), doc.tolerance)
        try:
            with use(apart), contextlib.redirect_stdout(self.interpreter.out), \
                    contextlib.redirect_stderr(self.interpreter.err):
                run_file(path, self.names)
        except ScriptError as exc:
            self.write(f"{exc}\n" + (f"    {exc.source_line}\n" if exc.source_line else "")
                       + "(the design is unchanged)\n", "error")
            return False
        apply_result(doc, undo, apart.design(), f"Run {path.name}")
        return True


def _common_prefix(words: list[str]) -> str:
    first, last = min(words), max(words)
    k = 0
    while k < min(len(first), len(last)) and first[k] == last[k]:
        k += 1
    return first[:k]


