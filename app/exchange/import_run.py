"""An import (or export) off the GUI thread: File › Import… reads the file in a QThread while the
window stays responsive (a drag, the camera, other edits), with a progress dialog that says how
long it has run and a Cancel that works; File › Export… writes the same way (its progress where
the format reports one, Cancel before the file replaces anything).

OCCT's STEP / IGES readers run in a worker process (:mod:`core.exchange.occt_worker`); Cancel
kills it at once (:class:`core.exchange.common.CancelToken`), and so does the fork-probe of a
.3dm read. A read that cannot be interrupted (ezdxf, pure Python) is abandoned: the dialog goes,
and the design it returns is dropped when it arrives. The document changes only on the GUI
thread, when the read has ended, as one undo step (by the caller's ``adopt``).
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Callable

from PyQt6.QtCore import QEventLoop, QObject, Qt, QThread, QTimer, pyqtSignal
from PyQt6.QtWidgets import QProgressDialog, QWidget

from core.exchange.common import CancelToken, cancellable

#: the progress dialog appears only for a read that takes longer than this (most take ~50 ms)
SHOW_AFTER_MS = 300


class _ReadThread(QThread):
    """Runs ``read()`` in its context of cancellation; keeps the result or the exception."""

    def __init__(self, read: Callable[[], Any], token: CancelToken) -> None:
        super().__init__()
        self.read, self.token = read, token
        self.result: Any = None
        self.error: BaseException | None = None

    def run(self) -> None:
        try:
            with cancellable(self.token):
                self.result = self.read()
        except BaseException as exc:
            self.error = exc


class ImportRun(QObject):
    """One import in flight. ``done(result, error, cancelled)`` is called on the GUI thread when
    the read ends (``cancelled``: the user pressed Cancel; the result is then ignored)."""

    ended = pyqtSignal(arguments=[])

    def __init__(self, path: Path, read: Callable[[], Any], done: Callable[[Any, BaseException | None, bool], None],
                 parent: QWidget, time_limit_s: float | None = None, verb: str = "Importing",
                 fraction: Callable[[], float | None] | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.path, self.done, self.time_limit_s = path, done, time_limit_s
        self.verb, self.fraction = verb, fraction
        self.token = CancelToken()
        self.cancelled = False
        self.finished = False
        self.started = time.monotonic()
        self.worker = _ReadThread(read, self.token)
        self.worker.finished.connect(self._finished)
        self.progress = QProgressDialog(f"{verb} {path.name}…", "Cancel", 0, 0, parent)
        self.progress.setWindowTitle(verb.removesuffix("ing"))
        self.progress.setWindowModality(Qt.WindowModality.NonModal)     # the view stays usable meanwhile
        self.progress.setMinimumDuration(SHOW_AFTER_MS)
        self.progress.setAutoClose(False)
        self.progress.setAutoReset(False)
        self.progress.canceled.connect(self.cancel)
        self.clock = QTimer(self)
        self.clock.timeout.connect(self._tick)
        self.clock.start(250)
        self.worker.start()

    def _tick(self) -> None:
        seconds = time.monotonic() - self.started
        limit = f" (stopped at {self.time_limit_s:g} s)" if self.time_limit_s else ""
        self.progress.setLabelText(f"{self.verb} {self.path.name}… {seconds:.0f} s{limit}")
        done = self.fraction() if self.fraction is not None else None
        if done is None:
            self.progress.setValue(0)                    # a busy bar; shows the dialog after SHOW_AFTER_MS
        else:
            self.progress.setMaximum(100)
            self.progress.setValue(min(99, int(100 * done)))

    def cancel(self) -> None:
        """Stop the read (a worker process is killed at once); nothing is imported."""
        if self.finished:
            return
        self.cancelled = True
        self.token.cancel()
        self._close_progress()

    def _close_progress(self) -> None:
        self.clock.stop()
        self.progress.canceled.disconnect(self.cancel)
        self.progress.reset()                            # reset(), not close(): see ExchangeActions.export_path
        self.progress.hide()
        self.progress.deleteLater()

    def _finished(self) -> None:
        if self.finished:
            return
        self.finished = True
        self.worker.wait()                               # finished is emitted just before the thread ends
        if not self.cancelled:
            self._close_progress()
        try:
            self.done(self.worker.result, self.worker.error, self.cancelled)
        finally:
            self.ended.emit()
            self.worker.deleteLater()
            self.deleteLater()

    def wait(self, timeout_ms: int | None = None) -> bool:
        """Run the event loop until the read has ended (the window stays responsive); whether it has."""
        if self.finished:
            return True
        loop = QEventLoop()
        self.ended.connect(loop.quit)
        if timeout_ms is not None:
            QTimer.singleShot(timeout_ms, loop.quit)
        loop.exec()
        return self.finished

    def abandon(self) -> None:
        """The window closes: cancel, and wait for the thread so it is not destroyed while it runs."""
        self.cancel()
        self.worker.wait()
        self._finished()
