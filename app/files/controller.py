"""File actions of the editor: New, Open, Open Recent, Save, Save As, Export Screenshot, and the
"unsaved changes" guard. Loading is all or nothing: a bad file leaves the current design."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Protocol

from PyQt6.QtCore import QObject, QSettings, pyqtSignal
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import (
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QMessageBox,
    QWidget,
)

from app.messages import Messages
from app.model.document import Document
from app.panels.number_field import IntSpinBox
from core.design.examples import seed_curve
from core.design.io import DesignFileError, ReadOnlyTargetError, load_design, save_design
from core.design.model import Camera, Design
from core.design.resources import resource
from core.errors import SplineError

from .disk_stamp import DiskStamp, changed_on_disk, stamp_of
from .error_names import with_object_names

MAX_RECENT = 8
FILTER = "Knotwork designs (*.json);;All files (*)"


class ScreenshotDialog(QDialog):
    def __init__(self, parent: QWidget, view_size: tuple[int, int]) -> None:
        super().__init__(parent)
        self.setWindowTitle("Export Screenshot")
        self.scale = IntSpinBox()
        self.scale.setRange(1, 4)
        self.scale.setSuffix("×")
        self.scale.setToolTip(f"Image size as a multiple of the view ({view_size[0]}×{view_size[1]})")
        self.transparent = QCheckBox("Transparent background")
        form = QFormLayout(self)
        form.addRow("Scale", self.scale)
        form.addRow(self.transparent)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)


class View(Protocol):
    """What the file actions need of the 3-D view."""

    def camera(self) -> Camera: ...
    def view_size(self) -> tuple[int, int]: ...
    def screenshot(self, path: Path, scale: int, transparent: bool) -> None: ...


def default_new_design() -> Design:
    """File › New: the seven-point cubic the editor starts with (its name and colour), ready to drag."""
    return Design((seed_curve(),))


def is_shipped_example(path: Path) -> bool:
    """Whether ``path`` is one of the examples shipped with Knotwork (checkout or installed)."""
    try:
        folder = resource("examples").resolve()
        return path.resolve().parent == folder
    except (OSError, SplineError):
        return False


class FileController(QObject):
    recent_changed = pyqtSignal(arguments=[])
    path_changed = pyqtSignal(arguments=[])

    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget, settings: QSettings, view: View,
                 messages: Messages) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc, self.undo, self.parent_widget = doc, undo, parent
        self.settings, self.view, self.messages = settings, view, messages
        self.path: Path | None = None
        self.stamp: DiskStamp | None = None          # the file as this editor last read or wrote it
        self.ending = False                          # a signal ends the editor: ask nothing (recovery keeps the work)

    # ------------------------------------------------------------------ guards
    def confirm_discard(self) -> bool:
        """True when it is fine to drop the current design (saved, or the user agrees; or a signal
        ends the editor, whose recovery file then keeps the unsaved work for the next start)."""
        if self.undo.isClean() or self.ending:
            return True
        target = f"Save them to {self.path}" if self.path is not None else "Save them to a file (Save As…)"
        answer = QMessageBox.question(
            self.parent_widget, "Unsaved changes",
            f"The design {self.path.name if self.path else '(untitled)'} has unsaved changes. {target} first?",
            QMessageBox.StandardButton.Save | QMessageBox.StandardButton.Discard | QMessageBox.StandardButton.Cancel,
            QMessageBox.StandardButton.Save)
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        return answer == QMessageBox.StandardButton.Discard

    # ------------------------------------------------------------------ actions
    def load(self, design: Design, path: Path | None = None, modified: bool = False,
             stamp: DiskStamp | None = None) -> None:
        """Show ``design`` (New, Open, start-up, recovery) with a fresh undo history;
        ``modified`` marks it unsaved; ``path`` is the file it belongs to, ``stamp`` that file as
        it was read (taken now when not given)."""
        self.stamp = (stamp or stamp_of(path)) if path is not None else None
        self.undo.clear()
        self.doc.load(design)
        if modified:
            self.undo.resetClean()
        else:
            self.undo.setClean()
        self._set_path(path)

    def current_design(self) -> Design:
        """The design as it would be saved: the document with the view's camera."""
        return replace(self.doc.design(), camera=self.view.camera())

    def new(self, design: Design | None = None) -> bool:
        if not self.confirm_discard():
            return False
        self.load(design if design is not None else default_new_design())
        return True

    def _confirm_read_only(self, path: Path) -> bool:
        answer = QMessageBox.question(
            self.parent_widget, "Read-only file", f"{path.name} is read-only. Overwrite it anyway?",
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.Cancel, QMessageBox.StandardButton.Cancel)
        return answer == QMessageBox.StandardButton.Yes

    def open(self, path: str | Path | None = None) -> bool:
        if not self.confirm_discard():
            return False
        if path is None:
            chosen, _ = QFileDialog.getOpenFileName(self.parent_widget, "Open design", self.folder(), FILTER)
            if not chosen:
                return False
            path = chosen
        return self.open_path(Path(path))

    def open_path(self, path: Path) -> bool:
        """Load without asking (the caller has confirmed); errors are shown, nothing changes."""
        stamp = stamp_of(path)                  # before reading: a write in between shows as a change
        try:
            design = load_design(path)
        except DesignFileError as exc:
            self.messages.show_error(f"Cannot open {path.name}", with_object_names(list(exc.errors), path))
            return False
        if is_shipped_example(path):            # never the save target, wherever it was opened from
            self.load(design, None)
            self.messages.notify(f"Opened the example {path.name} as an untitled copy: Save asks for a name")
            return True
        self.load(design, path, stamp=stamp)
        self.add_recent(path)
        return True

    def revert(self) -> bool:
        """File › Revert to Saved: read the design's file again, dropping the unsaved changes
        (after asking, naming the file); nothing changes when the file cannot be read."""
        if self.path is None:
            self.messages.notify("Revert needs a design saved to a file")
            return False
        if not self.undo.isClean():
            answer = QMessageBox.question(
                self.parent_widget, "Revert to saved", f"Drop the unsaved changes and read {self.path} again?",
                QMessageBox.StandardButton.Discard | QMessageBox.StandardButton.Cancel,
                QMessageBox.StandardButton.Cancel)
            if answer != QMessageBox.StandardButton.Discard:
                return False
        return self.open_path(self.path)

    def save(self) -> bool:
        if self.path is None:
            return self.save_as()
        return self.save_to(self.path)

    def save_as(self, path: str | Path | None = None) -> bool:
        if path is None:
            chosen, _ = QFileDialog.getSaveFileName(self.parent_widget, "Save design", self.folder(), FILTER)
            if not chosen:
                return False
            path = chosen if chosen.lower().endswith(".json") else chosen + ".json"
        return self.save_to(Path(path))

    def ask_changed_on_disk(self, path: Path) -> str:
        """The question when the design's file changed on disk since this editor read or wrote it:
        "reload", "save_as", "overwrite" or "cancel"."""
        box = QMessageBox(QMessageBox.Icon.Warning, "File changed on disk",
                          f"{path.name} was changed on disk since you opened it (another editor or program "
                          "saved it). Saving now would replace those changes.", parent=self.parent_widget)
        box.setInformativeText("Reload it (your unsaved changes are dropped), save yours as another file, "
                               "or overwrite it?")
        buttons = {"reload": box.addButton("Reload from Disk", QMessageBox.ButtonRole.DestructiveRole),
                   "save_as": box.addButton("Save As…", QMessageBox.ButtonRole.AcceptRole),
                   "overwrite": box.addButton("Overwrite", QMessageBox.ButtonRole.DestructiveRole),
                   "cancel": box.addButton(QMessageBox.StandardButton.Cancel)}
        box.setDefaultButton(buttons["save_as"])
        box.setEscapeButton(buttons["cancel"])
        box.exec()
        clicked = box.clickedButton()
        return next((name for name, button in buttons.items() if button is clicked), "cancel")

    def _same_file(self, path: Path) -> bool:
        try:
            return self.path is not None and path.resolve() == self.path.resolve()
        except OSError:
            return False

    def save_to(self, path: Path) -> bool:
        if self._same_file(path) and changed_on_disk(self.stamp, path):
            answer = self.ask_changed_on_disk(path)
            if answer == "reload":
                self.open_path(path)                 # the other editor's design, this one's changes dropped
                return False
            if answer == "save_as":
                return self.save_as()
            if answer != "overwrite":
                return False
        design = self.current_design()
        try:
            try:
                notes = save_design(design, path)
            except ReadOnlyTargetError:
                if not self._confirm_read_only(path):
                    return False
                notes = save_design(design, path, overwrite_read_only=True)
        except OSError as exc:                       # DesignSaveError included: nothing was changed
            self.messages.show_error(f"Cannot save {path.name}", [exc.strerror or str(exc)])
            return False
        self.undo.setClean()
        self._set_path(path)
        self.stamp = stamp_of(path)
        self.add_recent(path)
        self.messages.notify(f"Saved {path}" + (f" ({'; '.join(notes)})" if notes else ""))
        return True

    def export_screenshot(self, path: str | Path | None = None, scale: int | None = None,
                          transparent: bool | None = None) -> Path | None:
        if scale is None or transparent is None:
            dialog = ScreenshotDialog(self.parent_widget, self.view.view_size())
            if dialog.exec() != QDialog.DialogCode.Accepted:
                return None
            scale, transparent = dialog.scale.value(), dialog.transparent.isChecked()
        if path is None:
            chosen, _ = QFileDialog.getSaveFileName(self.parent_widget, "Export screenshot", self.folder(),
                                                    "PNG (*.png)")
            if not chosen:
                return None
            path = chosen if chosen.lower().endswith(".png") else chosen + ".png"
        target = Path(path)
        try:
            self.view.screenshot(target, int(scale), bool(transparent))
        except OSError as exc:
            self.messages.show_error(f"Cannot write {target.name}", [exc.strerror or str(exc)])
            return None
        self.messages.notify(f"Exported {target}")
        return target

    # ------------------------------------------------------------------ recent files
    def recent(self) -> list[str]:
        value = self.settings.value("recent", [])
        if isinstance(value, str):
            value = [value]
        return [str(v) for v in (value or [])]

    def add_recent(self, path: Path) -> None:
        items = [str(path.resolve())] + [p for p in self.recent() if p != str(path.resolve())]
        self.settings.setValue("recent", items[:MAX_RECENT])
        self.recent_changed.emit()

    def folder(self) -> str:
        """Where the file dialogs start: the design's folder, else the last folder a design was
        opened from or saved to (kept in the settings between runs), else home."""
        if self.path:
            return str(self.path.parent)
        last = self.settings.value("last_folder")
        return str(last) if last and Path(str(last)).is_dir() else str(Path.home())

    def _set_path(self, path: Path | None) -> None:
        self.path = path
        if path is not None:
            self.settings.setValue("last_folder", str(path.resolve().parent))
        self.path_changed.emit()

