"""Start the editor: ``knotwork [FILE]`` (no file opens the default example)."""
from __future__ import annotations

import sys
import traceback
from pathlib import Path
from types import TracebackType
from typing import cast

from core.design.examples import DEFAULT_EXAMPLE
from core.design.resources import resource

EXAMPLES = resource("examples")


def run_editor(file: str | None = None) -> int:
    """Open the editor on ``file`` (or the default example); 1 if the file cannot be loaded."""
    from core.design.io import DesignFileError, load_design

    path = Path(file) if file is not None else EXAMPLES / DEFAULT_EXAMPLE
    try:
        design = load_design(path)
    except DesignFileError as exc:
        print("\n".join(f"{path}: {e}" for e in exc.errors), file=sys.stderr)
        return 1

    from PyQt6.QtWidgets import QApplication, QMessageBox

    from .main_window import MainWindow

    app = cast(QApplication, QApplication.instance() or QApplication(sys.argv[:1]))
    app.setApplicationName("Knotwork")
    app.setOrganizationName("Knotwork")

    def excepthook(kind: type[BaseException], value: BaseException, tb: TracebackType | None) -> None:
        traceback.print_exception(kind, value, tb, file=sys.stderr)      # for bug reports, on the console
        QMessageBox.critical(None, "Knotwork: internal error",
                             f"{kind.__name__}: {value}\n\nYour design is still open; save it under a new name.")

    sys.excepthook = excepthook
    window = MainWindow()
    from .profiling import log_frames_if_requested     # KNOTWORK_PROFILE=path: frame timings
    log_frames_if_requested(window.plotter, window.dragger)
    window.files.load(design, path if file is not None else None)
    if file is not None:
        window.files.add_recent(path)
    window.show()
    for entry in window.recovery.pending():             # work of editors that crashed; ask one by one
        answer = QMessageBox.question(
            window, "Restore unsaved work?",
            f"Knotwork did not close normally. Restore the unsaved design {entry.name!r} it kept?")
        if answer != QMessageBox.StandardButton.Yes:
            window.recovery.discard(entry)
            continue
        try:
            restored, original = window.recovery.claim(entry)
        except DesignFileError as exc:
            window.messages.show_error("Cannot restore the unsaved design", exc.errors)
            continue
        window.files.load(restored, original, modified=True)
        break
    return app.exec()
