"""Start the editor: ``knotwork [FILE]`` (no file opens the default example)."""
from __future__ import annotations

import sys
import traceback
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, cast

from core.design.examples import DEFAULT_EXAMPLE
from core.design.resources import resource

EXAMPLES = resource("examples")

if TYPE_CHECKING:
    from PyQt6.QtCore import QCoreApplication
    from PyQt6.QtWidgets import QApplication

    from .main_window import MainWindow


def run_editor(file: str | None = None) -> int:
    """Open the editor on ``file`` (or the default example) and run it until it closes."""

    app = application()
    one_blas_thread()
    window = build_editor(file)
    code = app.exec() if ENDING.signum is None else 0     # SIGTERM during start-up: no loop to run
    if ENDING.signum is not None:
        window.recovery.terminate()                       # the work kept for the next start, the lock gone
    del window
    return code


class Ending:
    """Set when a signal ends the editor: questions then change nothing and are not asked."""

    signum: int | None = None


ENDING = Ending()


def one_blas_thread() -> None:
    """The editor's numpy products are small (a drag's block of samples, a net's normals): one
    BLAS thread. OpenBLAS's worker threads spin on a core for a while after every product, and on
    a two-core machine with software OpenGL that core is the one llvmpipe draws the frame on (the
    measurement: benchmarks/README.md). Batch commands (``knotwork render`` …) keep OpenBLAS's
    default."""
    from threadpoolctl import threadpool_limits

    threadpool_limits(limits=1, user_api="blas")


def application() -> "QApplication":
    """The one QApplication (made on first use and kept: PyQt deletes an unreferenced one)."""
    from PyQt6.QtWidgets import QApplication

    app: QCoreApplication | None = QApplication.instance()
    if app is None:
        _KEPT.append(QApplication(sys.argv[:1]))
        app = _KEPT[-1]
    app.setApplicationName("Knotwork")
    app.setOrganizationName("Knotwork")
    return cast(QApplication, app)


_KEPT: list["QApplication"] = []


def build_editor(file: str | None = None) -> "MainWindow":
    """The editor's window on ``file``, shown. A file that does not exist starts a new design
    that saves there; a file that cannot be read opens the default design with the reasons shown
    in the window (and on the console): started from a file manager, the user sees why."""
    from PyQt6.QtWidgets import QMessageBox

    from core.design.io import DesignFileError, load_design, load_shipped

    from .files.controller import default_new_design, is_shipped_example
    from .main_window import MainWindow

    application()

    def excepthook(kind: type[BaseException], value: BaseException, tb: TracebackType | None) -> None:
        traceback.print_exception(kind, value, tb, file=sys.stderr)      # for bug reports, on the console
        QMessageBox.critical(None, "Knotwork: internal error",
                             f"{kind.__name__}: {value}\n\nYour design is still open; save it under a new name.")

    sys.excepthook = excepthook
    window = MainWindow()
    from .profiling import log_frames_if_requested  # KNOTWORK_PROFILE=path: frame timings
    log_frames_if_requested(window.plotter, window.dragger)
    if file is None:                                # the design open when the editor last closed
        from .memory.last_design import last_design

        remembered = last_design(window.settings)
        file = None if remembered is None else str(remembered)
    path = Path(file) if file is not None else EXAMPLES / DEFAULT_EXAMPLE
    problem: list[str] = []
    if file is not None and not path.exists():
        window.files.load(default_new_design(), path)
        window.messages.notify(f"New design: {path} does not exist yet; Save creates it")
    else:
        shipped = file is None or is_shipped_example(path)
        try:
            design = (load_shipped if shipped else load_design)(path)
        except DesignFileError as exc:
            problem = exc.errors
            print("\n".join(f"{path}: {e}" for e in exc.errors), file=sys.stderr)
            window.files.load(default_new_design(), None)
        else:
            window.files.load(design, None if shipped else path)
            if not shipped:
                window.files.add_recent(path)
    window.show()
    end_on_sigterm(window)
    if problem:
        from app.files.error_names import with_object_names

        window.messages.show_error(f"Cannot open {path.name}", with_object_names(problem, path))
    else:
        offer_recovery(window)
    return window


def end_on_sigterm(window: "MainWindow") -> None:
    """SIGTERM (kill, a logout) ends the editor without a question: unsaved work is written to
    its recovery file now and kept for the next start; an open question (the unsaved-changes one,
    the start-up "Restore unsaved work?") is dismissed and its answer ignored, so nothing is
    discarded; the recovery lock is held until the process ends, so no other editor offers this
    one's work while it still runs. Python sees a signal only when it runs, so a timer wakes it."""
    import signal

    from PyQt6.QtCore import QTimer
    from PyQt6.QtWidgets import QApplication, QDialog

    def dismiss_questions() -> None:
        for widget in QApplication.topLevelWidgets():
            if isinstance(widget, QDialog) and widget.isVisible():
                widget.reject()

    def ended(signum: int, _frame: object) -> None:
        if ENDING.signum is not None:
            return
        ENDING.signum = signum
        window.recovery.autosave()
        window.recovery.ending = True               # the window's close keeps the file, then lets go of the lock
        window.files.ending = True                  # and asks nothing
        dismiss_questions()
        QApplication.quit()

    def wake() -> None:                             # Python runs (and sees a signal) at each tick
        if ENDING.signum is not None:
            dismiss_questions()                     # one that opened after the signal came

    try:
        signal.signal(signal.SIGTERM, ended)
    except ValueError:                      # not the main thread (an embedding host): leave it be
        return
    timer = QTimer(window)
    timer.timeout.connect(wake)
    timer.start(250)


def offer_recovery(window: "MainWindow") -> None:
    """Work of editors that crashed: asked one by one; the first restored one is opened."""
    from PyQt6.QtWidgets import QMessageBox

    from core.design.io import DesignFileError

    for entry in window.recovery.pending():
        if ENDING.signum is not None:
            return
        answer = QMessageBox.question(
            window, "Restore unsaved work?",
            f"Knotwork did not close normally. Restore the unsaved design {entry.name!r} it kept?")
        if ENDING.signum is not None:               # ended while asking: the question was not answered
            return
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
