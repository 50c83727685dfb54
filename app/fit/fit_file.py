"""Curve > "Fit points from file…": a text file of ``x y [z]`` rows (CSV or
whitespace, 10^4+ points) read and fitted in a worker thread under a progress dialog, with the
"Curve through points" panel's settings. Cancel leaves the document untouched (the worker stops
between chunks of lines; a solve already running finishes and its result is dropped). A bad file
is refused with one line naming the line number; a good one becomes ONE ``AddObject``."""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QObject, Qt, QThread, pyqtSignal
from PyQt6.QtGui import QAction, QUndoStack
from PyQt6.QtWidgets import QFileDialog, QMessageBox, QProgressDialog, QWidget

from app.model.commands import AddObject
from app.model.document import Document
from core.design.model import CurveObject
from core.design.point_files import check_point_count, parse_point_lines
from core.errors import SplineError

from .fit_settings import Fit, FitSettings, fit_points

CHUNK_LINES = 2000
READ_SHARE = 80            # percent of the bar for reading; the rest is the solve
FILE_FILTER = "Point files (*.csv *.txt *.xyz *.dat);;All files (*)"


class FitJob(QThread):
    """Reads and fits one file's text; ``fit`` or ``error`` is set when it finishes."""
    progressed = pyqtSignal(int, arguments=["percent"])

    def __init__(self, text: str, settings: FitSettings, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.text, self.settings = text, settings
        self.fit: Fit | None = None
        self.error: str | None = None
        self.point_count = 0
        self.points: np.ndarray | None = None
        self.cancelled = False

    def cancel(self) -> None:
        self.cancelled = True          # read by the worker between chunks (a plain flag suffices)

    def run(self) -> None:
        try:
            points = self._read()
            if points is None:
                return
            self.point_count = points.shape[0]
            self.points = points
            fit = fit_points(points, self.settings)
            self.progressed.emit(100)
            self.fit = fit
        except SplineError as exc:
            self.error = str(exc)

    def _read(self) -> np.ndarray | None:
        lines = self.text.splitlines()
        chunks: list[np.ndarray] = []
        width: int | None = None
        for start in range(0, len(lines), CHUNK_LINES):
            if self.cancelled:
                return None
            rows = parse_point_lines(lines[start:start + CHUNK_LINES], start + 1, width)
            if rows.shape[0]:
                width = rows.shape[1]
                chunks.append(rows)
            self.progressed.emit(READ_SHARE * min(start + CHUNK_LINES, len(lines)) // max(len(lines), 1))
        points = np.vstack(chunks) if chunks else np.empty((0, 2))
        return check_point_count(points)


class FileFit(QObject):
    """The action, the dialog and the one command of a file fit."""

    def __init__(self, doc: Document, undo: QUndoStack, notify: Callable[[str], None],
                 settings: Callable[[], FitSettings], parent_widget: QWidget,
                 describe: Callable[[int], str] | None = None, show_settings: Callable[[], None] | None = None,
                 fit_view: Callable[[], None] | None = None,
                 show_data: Callable[[np.ndarray | None], None] | None = None) -> None:
        super().__init__(parent_widget)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc, self.undo, self.notify, self.settings = doc, undo, notify, settings
        self.parent_widget = parent_widget
        self.describe, self.show_settings, self.fit_view = describe, show_settings, fit_view
        self.show_data = show_data          # marks the fitted data points in the view (None: hides them)
        self.action = QAction("Fit points from &file…", parent_widget)
        self.action.setStatusTip("A curve through (or, approximating, near) the x y [z] rows of a text file")
        self.action.triggered.connect(self.ask)
        self.job: FitJob | None = None
        self.dialog: QProgressDialog | None = None
        self._path = Path()

    def ask(self) -> None:
        """Choose a file, then confirm the fit's settings (they are the Curve Through Points
        dock's, which may be hidden: a fit never uses settings the user cannot see)."""
        name, _ = QFileDialog.getOpenFileName(self.parent_widget, "Fit points from file", "", FILE_FILTER)
        if not name:
            return
        if self.describe is not None:
            count = self.count_points(Path(name))
            if count is None:
                return
            box = QMessageBox(QMessageBox.Icon.Question, "Fit points from file",
                              f"Fit the {count} points of {Path(name).name} with {self.describe(count)}?",
                              parent=self.parent_widget)
            fit = box.addButton("Fit", QMessageBox.ButtonRole.AcceptRole)
            change = box.addButton("Change Settings…", QMessageBox.ButtonRole.ActionRole)
            box.addButton(QMessageBox.StandardButton.Cancel)
            box.setDefaultButton(fit)
            box.exec()
            if box.clickedButton() is change and self.show_settings is not None:
                self.show_settings()
                return
            if box.clickedButton() is not fit:
                return
        self.start(Path(name))

    def count_points(self, path: Path) -> int | None:
        """How many points the file holds (read here, so the question can state what their
        count allows); None, with the reason said, when it cannot be read."""
        try:
            text = path.read_text(encoding="utf-8-sig")
            return int(check_point_count(parse_point_lines(text.splitlines(), 1, None)).shape[0])
        except (OSError, UnicodeDecodeError) as exc:
            self.notify(f"{path.name}: cannot be read ({exc})")
        except SplineError as exc:
            self.notify(f"{path.name}: {exc}")
        return None

    def start(self, path: Path) -> FitJob | None:
        """Begin fitting ``path``; None (with a notice) if it cannot be read or a fit runs."""
        if self.job is not None:
            self.notify("A fit is already running")
            return None
        try:
            text = path.read_text(encoding="utf-8-sig")
        except (OSError, UnicodeDecodeError) as exc:
            self.notify(f"{path.name}: cannot be read ({exc})")
            return None
        self._path = path
        self.job = FitJob(text, self.settings(), self)
        self.dialog = QProgressDialog(f"Fitting the points of {path.name}…", "Cancel", 0, 100, self.parent_widget)
        self.dialog.setWindowModality(Qt.WindowModality.WindowModal)
        self.dialog.setMinimumDuration(300)
        self.dialog.setAutoClose(False)
        self.dialog.canceled.connect(self.job.cancel)
        self.job.progressed.connect(self.dialog.setValue)
        self.job.finished.connect(self._finished)
        self.job.start()
        return self.job

    def stop(self) -> None:
        """Cancel a running fit and wait for its thread (the document stays as it is)."""
        job = self.job
        if job is not None:
            job.cancel()
            job.wait()
            self._finished()

    def _finished(self) -> None:
        if self.job is None:          # stop() handled it already; this is the queued signal
            return
        job, dialog = self.job, self.dialog
        self.job = self.dialog = None
        assert job is not None and dialog is not None
        # QThread emits ``finished`` from its own thread just before that thread ends: deleting the
        # object before it has ended crashed the process now and then (a segfault in CI in the
        # cancelled fit's test); the wait is for the thread's last instructions only
        job.wait()
        cancelled = job.cancelled or dialog.wasCanceled()
        dialog.close()
        dialog.deleteLater()
        job.deleteLater()
        if cancelled:
            self.notify(f"Fit of {self._path.name} cancelled: nothing changed")
        elif job.error is not None or job.fit is None:
            self.notify(f"{self._path.name}: {job.error}")
        else:
            self._add(job.fit, job.point_count)
            if self.show_data is not None and job.points is not None:
                self.show_data(job.points)

    def _add(self, fit: Fit, count: int) -> None:
        name = self.doc.unique_name(self._path.stem or "fitted curve")
        self.undo.push(AddObject(self.doc, CurveObject(name, fit.curve), f"Fit {name}"))
        if self.fit_view is not None:
            self.fit_view()                        # the new curve in sight, whatever its size
        residual = "" if fit.max_residual is None else f", max residual {fit.max_residual:.4g}"
        self.notify(f"Fitted {name}: {count} points, {fit.curve.control_points.shape[0]} control points{residual}")
