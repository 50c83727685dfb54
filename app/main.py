"""Start the editor: ``knotwork [FILE]`` (no file opens the default example)."""
from __future__ import annotations

import sys
import traceback
from pathlib import Path
from types import TracebackType

from core.examples import DEFAULT_EXAMPLE
from core.resources import resource

EXAMPLES = resource("examples")


def run_editor(file: str | None = None) -> int:
    """Open the editor on ``file`` (or the default example); 1 if the file cannot be loaded."""
    from core.io import DesignFileError, load_design

    path = Path(file) if file is not None else EXAMPLES / DEFAULT_EXAMPLE
    try:
        design = load_design(path)
    except DesignFileError as exc:
        print("\n".join(f"{path}: {e}" for e in exc.errors), file=sys.stderr)
        return 1

    from PyQt6.QtWidgets import QApplication, QMessageBox

    from .main_window import MainWindow

    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("Knotwork")
    app.setOrganizationName("Knotwork")

    def excepthook(kind: type[BaseException], value: BaseException, tb: TracebackType | None) -> None:
        traceback.print_exception(kind, value, tb, file=sys.stderr)      # for bug reports, on the console
        QMessageBox.critical(None, "Knotwork: internal error",
                             f"{kind.__name__}: {value}\n\nYour design is still open; save it under a new name.")

    sys.excepthook = excepthook
    window = MainWindow()
    window.load_design(design)
    if file is not None:
        window.files.path = path
        window.files.add_recent(path)
        window._update_title()
    window.show()
    pending = window.recovery.pending()
    if pending is not None and QMessageBox.question(
            window, "Restore unsaved work?",
            "Knotwork did not close normally last time. Restore the unsaved design it kept?") \
            == QMessageBox.StandardButton.Yes:
        window.load_design(load_design(pending), modified=True)
        window.files.path = None
        window._update_title()
    return app.exec()
