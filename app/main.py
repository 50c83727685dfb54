"""Start the editor: ``knotwork [FILE]`` (no file opens the default example)."""
from __future__ import annotations

import sys
import traceback
from pathlib import Path
from types import TracebackType

from core.examples import DEFAULT_EXAMPLE

EXAMPLES = Path(__file__).resolve().parents[1] / "resources" / "examples"


def run_editor(file: str | None = None) -> int:
    from PyQt6.QtWidgets import QApplication, QMessageBox

    from core.io import DesignFileError, load_design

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
    if file is None:
        window.load_design(load_design(EXAMPLES / DEFAULT_EXAMPLE))
    else:
        try:
            window.load_design(load_design(file))
            window.files._set_path(Path(file))
            window.files.add_recent(Path(file))
        except DesignFileError as exc:
            print("\n".join(f"{file}: {e}" for e in exc.errors), file=sys.stderr)
            return 1
    window.show()
    return app.exec()
