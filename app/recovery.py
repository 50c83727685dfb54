"""Crash recovery: while the design has unsaved changes it is written every minute (atomically)
to a recovery file; a clean design, a save or a normal close removes it. On the next start the
editor offers to restore it."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from PyQt6.QtCore import QObject, QStandardPaths, QTimer

from core.io import DesignFileError, load_design, save_design

INTERVAL_MS = 60_000


def default_folder() -> Path:
    base = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    return Path(base or Path.home() / ".knotwork") / "recovery"


class Recovery(QObject):
    def __init__(self, window: Any, folder: Path | None = None, interval_ms: int = INTERVAL_MS) -> None:
        super().__init__(window)
        self.window = window
        self.path = (folder or default_folder()) / "unsaved-design.json"
        self.timer = QTimer(self)
        self.timer.setInterval(interval_ms)
        self.timer.timeout.connect(self.autosave)
        self.timer.start()
        window.undo.cleanChanged.connect(lambda clean: self.discard() if clean else None)

    def autosave(self) -> bool:
        """Write the design if it has unsaved changes; returns whether a file was written."""
        if self.window.undo.isClean():
            self.discard()
            return False
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            save_design(self.window.current_design(), self.path, backup=False)
        except OSError as exc:
            self.window.notify(f"Autosave failed: {exc.strerror or exc}")
            return False
        return True

    def discard(self) -> None:
        self.path.unlink(missing_ok=True)

    def pending(self) -> Path | None:
        """The recovery file left by a session that did not close normally, if readable."""
        if not self.path.exists():
            return None
        try:
            load_design(self.path)
        except DesignFileError:
            return None
        return self.path
