"""File › Import… and File › Export…: other programs' formats (Rhino .3dm, DXF, SVG, PDF,
meshes). Import adds the file's curves and surfaces to the open design as one undo step and
lists what it skipped; a file that cannot be read changes nothing. Export writes the design
(or only the selected object) and reports the tolerance where the format is not exact; a
mesh export shows its progress and can be cancelled (nothing is written then)."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QApplication, QFileDialog, QMainWindow, QMessageBox, QProgressDialog, QWidget

from app.files.controller import FileController
from app.messages import Messages
from app.model.commands import AddObject
from app.model.document import Document
from core.exchange import ExchangeError, SvgOptions

from .formats import EXPORT_FILTER, IMPORT_FILTER, export_design, import_design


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

    # ------------------------------------------------------------------ import
    def import_dialog(self) -> None:
        start_step_reader()                    # while the user picks a file, OCP loads in its worker
        chosen, _ = QFileDialog.getOpenFileName(self.parent, "Import curves and surfaces", self.files.folder(),
                                                IMPORT_FILTER)
        if chosen:
            self.import_path(Path(chosen))

    def import_path(self, path: Path) -> int:
        """Add the objects of ``path`` to the design (one undo step); returns how many."""
        try:
            design, skipped = import_design(path)
        except ExchangeError as exc:
            self.messages.show_error(f"Cannot import {path.name}", [str(exc)])
            return 0
        if design.objects:
            self.undo.beginMacro(f"Import {path.name}")
            for obj in design.objects:
                self.undo.push(AddObject(self.doc, replace(obj, name=self.doc.unique_name(obj.name)),
                                         f"Import {obj.name}"))
            self.undo.endMacro()
        lines = [f"Imported {len(design.objects)} object(s) from {path.name}"]
        lines += [f"skipped {name}: {reason}" for name, reason in skipped]
        if skipped:
            self.messages.show_error(f"Imported {path.name} with {len(skipped)} object(s) skipped", lines)
        else:
            self.messages.notify(lines[0])
        return len(design.objects)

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
        design = self.files.current_design()
        obj = self.doc.selected_object()
        name = obj.name if (selected_only and obj is not None) else None
        progress = QProgressDialog(f"Exporting {path.name}…", "Cancel", 0, 100, self.parent)
        progress.setWindowModality(Qt.WindowModality.WindowModal)
        progress.setMinimumDuration(400)

        def step(fraction: float) -> bool:
            progress.setValue(int(100 * fraction))
            QApplication.processEvents()
            return not progress.wasCanceled()

        try:
            report = export_design(design, path, name, svg=SvgOptions(view="camera" if design.camera else "top"),
                                   progress=step)
        except ExchangeError as exc:
            self.messages.show_error(f"Cannot export {path.name}", [str(exc)])
            return False
        except OSError as exc:
            self.messages.show_error(f"Cannot write {path.name}", [exc.strerror or str(exc)])
            return False
        finally:
            progress.close()
        lines = report.lines()
        if report.skipped:
            QMessageBox.information(self.parent, f"Exported {path.name}", "\n".join(lines))
        self.messages.notify("; ".join(lines[:2]))
        return True
