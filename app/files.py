"""File actions of the editor: New, Open, Open Recent, Save, Save As, Export Screenshot, and the
"unsaved changes" guard. Loading is all or nothing: a bad file leaves the current design."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from PyQt6.QtCore import QObject, QSettings, pyqtSignal
from PyQt6.QtWidgets import (
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QMessageBox,
    QWidget,
)

from core.design import Camera, Design
from core.io import DesignFileError, load_design, save_design

from .panels.number_field import IntSpinBox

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


class FileController(QObject):
    recent_changed = pyqtSignal()
    path_changed = pyqtSignal()

    def __init__(self, window: Any, settings: QSettings) -> None:
        super().__init__(window)
        self.window = window
        self.settings = settings
        self.path: Path | None = None

    # ------------------------------------------------------------------ guards
    def confirm_discard(self) -> bool:
        """True when it is fine to drop the current design (saved, or the user agrees)."""
        if self.window.undo.isClean():
            return True
        answer = QMessageBox.question(
            self.window, "Unsaved changes", "The design has unsaved changes. Save them first?",
            QMessageBox.StandardButton.Save | QMessageBox.StandardButton.Discard | QMessageBox.StandardButton.Cancel,
            QMessageBox.StandardButton.Save)
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        return answer == QMessageBox.StandardButton.Discard

    # ------------------------------------------------------------------ actions
    def new(self, design: Design | None = None) -> bool:
        if not self.confirm_discard():
            return False
        self.window.load_design(design if design is not None else self.window.default_new_design())
        self._set_path(None)
        return True

    def open(self, path: str | Path | None = None) -> bool:
        if not self.confirm_discard():
            return False
        if path is None:
            chosen, _ = QFileDialog.getOpenFileName(self.window, "Open design", self._folder(), FILTER)
            if not chosen:
                return False
            path = chosen
        return self.open_path(Path(path))

    def open_path(self, path: Path) -> bool:
        """Load without asking (the caller has confirmed); errors are shown, nothing changes."""
        try:
            design = load_design(path)
        except DesignFileError as exc:
            self.window.show_error(f"Cannot open {path.name}", exc.errors)
            return False
        self.window.load_design(design)
        self._set_path(path)
        self.add_recent(path)
        return True

    def save(self) -> bool:
        if self.path is None:
            return self.save_as()
        return self.save_to(self.path)

    def save_as(self, path: str | Path | None = None) -> bool:
        if path is None:
            chosen, _ = QFileDialog.getSaveFileName(self.window, "Save design", self._folder(), FILTER)
            if not chosen:
                return False
            path = chosen if chosen.lower().endswith(".json") else chosen + ".json"
        return self.save_to(Path(path))

    def save_to(self, path: Path) -> bool:
        design = self.window.current_design()
        try:
            save_design(design, path)
        except OSError as exc:
            self.window.show_error(f"Cannot save {path.name}", [exc.strerror or str(exc)])
            return False
        self.window.undo.setClean()
        self._set_path(path)
        self.add_recent(path)
        self.window.notify(f"Saved {path}")
        return True

    def export_screenshot(self, path: str | Path | None = None, scale: int | None = None,
                          transparent: bool | None = None) -> Path | None:
        if scale is None or transparent is None:
            dialog = ScreenshotDialog(self.window, self.window.view_size())
            if dialog.exec() != QDialog.DialogCode.Accepted:
                return None
            scale, transparent = dialog.scale.value(), dialog.transparent.isChecked()
        if path is None:
            chosen, _ = QFileDialog.getSaveFileName(self.window, "Export screenshot", self._folder(), "PNG (*.png)")
            if not chosen:
                return None
            path = chosen if chosen.lower().endswith(".png") else chosen + ".png"
        target = Path(path)
        try:
            self.window.screenshot(target, int(scale), bool(transparent))
        except OSError as exc:
            self.window.show_error(f"Cannot write {target.name}", [exc.strerror or str(exc)])
            return None
        self.window.notify(f"Exported {target}")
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

    def _folder(self) -> str:
        return str(self.path.parent) if self.path else str(Path.home())

    def _set_path(self, path: Path | None) -> None:
        self.path = path
        self.path_changed.emit()


def camera_of(plotter: Any) -> Camera:
    position, focal, up = (tuple(float(x) for x in v[:3]) for v in plotter.camera_position)
    return Camera((position[0], position[1], position[2]), (focal[0], focal[1], focal[2]), (up[0], up[1], up[2]))
