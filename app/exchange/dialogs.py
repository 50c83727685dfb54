"""File › Import… and File › Export…: other programs' formats (Rhino .3dm, DXF, SVG, PDF,
meshes). Import adds the file's curves and surfaces to the open design as one undo step and
lists what it skipped; a file that cannot be read changes nothing. The file is read off the GUI
thread (:mod:`.import_run`: progress, a Cancel that works, the view usable meanwhile). Export writes the design
(or only the selected object) and reports the tolerance where the format is not exact; a
mesh export shows its progress and can be cancelled (nothing is written then)."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QFileDialog, QMainWindow, QMessageBox, QWidget

from app.files.controller import FileController
from app.messages import Messages
from app.model.commands import AddObject
from app.model.document import Document
from core.exchange import IGES_SUFFIXES, STEP_SUFFIXES, ExchangeError, SvgOptions
from core.exchange.common import Cancelled, ImportCancelled, cancel_requested

from .formats import EXPORT_FILTER, IMPORT_FILTER, export_design, import_design
from .import_names import imported_names, renamed_words
from .import_run import ImportRun


def ask_export_path(parent: QWidget, folder: str) -> tuple[str, str]:
    """The Export file dialog (Qt's save dialog, overwrite confirmed), placed at the window's
    right over the panels and no wider than the room right of the view's middle, so the design
    it exports stays in sight (polish 22: centred on the window, it hid what an opened design
    shows). A platform's native dialog places itself; the chosen path and filter, or ("", "")."""
    dialog = QFileDialog(parent, "Export", folder, EXPORT_FILTER)
    dialog.setAcceptMode(QFileDialog.AcceptMode.AcceptSave)
    window = parent.window()
    view = window.centralWidget() if isinstance(window, QMainWindow) else None
    if view is not None:
        middle = view.mapTo(window, view.rect().center()).x() + view.width() // 6
        width = max(dialog.minimumSizeHint().width(), window.width() - middle - 16)
        dialog.resize(min(width, dialog.sizeHint().width()), dialog.sizeHint().height())
        corner = window.mapToGlobal(window.rect().topRight())      # as app.messages.beside_the_view
        dialog.move(corner.x() - dialog.width() - 16, corner.y() + 60)
    if dialog.exec() != QFileDialog.DialogCode.Accepted or not dialog.selectedFiles():
        return "", ""
    return dialog.selectedFiles()[0], dialog.selectedNameFilter()


def start_step_reader() -> None:
    """Start the STEP / IGES reader's worker (a fork server that imports OpenCASCADE, ~1.6 s)
    ahead of a read, when OpenCASCADE is installed; a failure here only costs the read its head start."""
    from importlib.util import find_spec

    if find_spec("OCP") is None:
        return
    try:
        from core.exchange.occt_worker import prestart

        prestart()
    except (OSError, ValueError, RuntimeError, ImportError):
        pass

class ExchangeActions:
    def __init__(self, doc: Document, undo: QUndoStack, files: FileController, messages: Messages,
                 parent: QWidget) -> None:
        self.doc, self.undo, self.files, self.messages, self.parent = doc, undo, files, messages, parent
        self.running: ImportRun | None = None
        self.last_imported = 0
        self.last_exported = False

    # ------------------------------------------------------------------ import
    def import_dialog(self) -> None:
        start_step_reader()                    # while the user picks a file, OCP loads in its worker
        chosen, _ = QFileDialog.getOpenFileName(self.parent, "Import curves and surfaces", self.files.folder(),
                                                IMPORT_FILTER)
        if chosen:
            self.start_import(Path(chosen))

    def start_import(self, path: Path) -> ImportRun | None:
        """Read ``path`` off the GUI thread (progress, Cancel); its objects are added when the read
        ends, as one undo step. None when another import is still running."""
        if self.running is not None:
            self.messages.notify(f"Cannot import {path.name} yet: {self.running.path.name} is still being read")
            return None
        limit = None
        if path.suffix.lower() in STEP_SUFFIXES + IGES_SUFFIXES:
            from core.exchange.occt_reader import TIME_LIMIT_S

            limit = TIME_LIMIT_S
        run = ImportRun(path, lambda: import_design(path), lambda result, error, cancelled:
                        self._imported(path, result, error, cancelled), self.parent, limit)
        self.running = run
        run.ended.connect(lambda: setattr(self, "running", None))
        return run

    def import_path(self, path: Path) -> int:
        """Import ``path`` and wait for it (the window stays responsive meanwhile); how many objects
        were added."""
        run = self.start_import(path)
        if run is None:
            return 0
        run.wait()
        return self.last_imported

    def close(self) -> None:
        """The window closes: a running import is cancelled (its worker killed) and waited for."""
        if self.running is not None:
            self.running.abandon()

    def _imported(self, path: Path, result: Any, error: BaseException | None, cancelled: bool) -> None:
        """On the GUI thread, when the read has ended: add the objects (one undo step) or say why not."""
        self.last_imported = 0
        if cancelled or isinstance(error, ImportCancelled):
            self.messages.notify(f"Import of {path.name} cancelled; nothing was imported")
            return
        if isinstance(error, ExchangeError):
            self.messages.show_error(f"Cannot import {path.name}", [str(error)])
            return
        if isinstance(error, OSError):
            self.messages.show_error(f"Cannot import {path.name}", [f"{path}: {error.strerror or error}"])
            return
        if error is not None:                                # never a traceback: one line, the console has the rest
            self.messages.show_error(f"Cannot import {path.name}",
                                     [f"{path}: internal error: {type(error).__name__}: {error}"])
            return
        design, skipped = result
        old = [obj.name for obj in design.objects]
        new = imported_names(old, path.name, self.doc.names())
        if design.objects:
            self.undo.beginMacro(f"Import {path.name}")
            for obj, name in zip(design.objects, new):
                self.undo.push(AddObject(self.doc, replace(obj, name=name), f"Import {name}"))
            self.undo.endMacro()
        self.last_imported = len(design.objects)
        renamed = renamed_words(old, new)
        hidden = sum(not obj.display.visible for obj in design.objects)
        lines = [f"Imported {len(design.objects)} object(s) from {path.name}"
                 + (f" ({hidden} hidden)" if hidden else "") + (f"; {renamed}" if renamed else "")]
        lines += [f"skipped {name}: {reason}" for name, reason in skipped]
        lines += list(getattr(result, "notes", ()))
        if skipped:
            self.messages.show_error(f"Imported {path.name} with {len(skipped)} object(s) skipped", lines)
        else:
            self.messages.notify(lines[0])

    # ------------------------------------------------------------------ export
    def export_dialog(self) -> None:
        chosen, kind = ask_export_path(self.parent, self.files.folder())
        if not chosen:
            return
        path = Path(chosen)
        if not path.suffix and "(*." in kind:
            path = path.with_suffix(kind.split("(*")[1].split(")")[0].split()[0])
        self.export_path(path)

    def export_path(self, path: Path, selected_only: bool = False) -> bool:
        """Write the design (or its selected object) to ``path`` and wait for it (the window stays
        responsive meanwhile); whether the file was written."""
        run = self.start_export(path, selected_only)
        if run is None:
            return False
        run.wait()
        return self.last_exported

    def start_export(self, path: Path, selected_only: bool = False) -> ImportRun | None:
        """Write off the GUI thread (PDF, drawn by Qt's painter, on it), with progress where the
        format reports it and a Cancel that leaves any older file as it was. The design is the
        one at the start: edits meanwhile are not in the file. None when a file is being read
        or written."""
        if self.running is not None:
            self.messages.notify(f"Cannot export {path.name} yet: {self.running.path.name} is still in progress")
            return None
        design = self.files.current_design()
        obj = self.doc.selected_object()
        name = obj.name if (selected_only and obj is not None) else None
        svg = SvgOptions(view="camera" if design.camera else "top")
        fraction: list[float | None] = [None]

        def step(done: float) -> bool:                 # called on the export's thread
            fraction[0] = done
            return not cancel_requested()

        def write() -> Any:
            return export_design(design, path, name, svg=svg, progress=step)

        self.last_exported = False
        if path.suffix.lower() == ".pdf":               # QPainter on a QPdfWriter: the GUI thread
            try:
                self._exported(path, write(), None, False)
            except (ExchangeError, OSError) as exc:
                self._exported(path, None, exc, False)
            return None
        run = ImportRun(path, write, lambda result, error, cancelled: self._exported(path, result, error, cancelled),
                        self.parent, verb="Exporting", fraction=lambda: fraction[0])
        self.running = run
        run.ended.connect(lambda: setattr(self, "running", None))
        return run

    def _exported(self, path: Path, report: Any, error: BaseException | None, cancelled: bool) -> None:
        """On the GUI thread, when the write has ended: say what was written, or why not."""
        self.last_exported = False
        if cancelled or isinstance(error, Cancelled) or type(error).__name__ == "ExportCancelled":
            self.messages.notify(f"Export of {path.name} cancelled; nothing was written")
            return
        if isinstance(error, ExchangeError):
            self.messages.show_error(f"Cannot export {path.name}", [str(error)])
            return
        if isinstance(error, OSError):
            self.messages.show_error(f"Cannot write {path.name}", [error.strerror or str(error)])
            return
        if error is not None:                                # never a traceback: one line
            self.messages.show_error(f"Cannot export {path.name}", [f"{path}: internal error: "
                                                                    f"{type(error).__name__}: {error}"])
            return
        self.last_exported = True
        lines = report.lines()
        if report.skipped:
            QMessageBox.information(self.parent, f"Exported {path.name}", "\n".join(lines))
        self.messages.notify("; ".join(lines[:2]))
