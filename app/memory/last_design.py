"""The design file the editor had open last, reopened at the next start when no file is given
(the window, docks and recent files came back, the design did not). A new, never saved design
is not remembered (its unsaved work is the recovery file's); a shipped example is opened as
an untitled copy, so it has no path to remember either."""
from __future__ import annotations

from pathlib import Path

from PyQt6.QtCore import QSettings

KEY = "last_design"


def remember_design(settings: QSettings, path: Path | None) -> None:
    if path is None:
        settings.remove(KEY)
    else:
        settings.setValue(KEY, str(Path(path).resolve()))


def last_design(settings: QSettings) -> Path | None:
    """The remembered design file, if it still exists."""
    value = settings.value(KEY)
    if not value:
        return None
    path = Path(str(value))
    return path if path.is_file() else None
