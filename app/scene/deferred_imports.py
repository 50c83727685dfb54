"""Start-up: pyvista imports ``matplotlib.pyplot`` and matplotlib's Agg canvas when it
is imported, for a colour cycle and a chart canvas it uses only inside functions the editor never
calls; pyplot and the canvas with their figure, axes, text and font modules are a large part of
the editor's start (``python -X importtime -c "import app.main_window"`` shows it). It also
imports ``pooch``, a downloader (with ``ssl``, ``ftplib``, ``tarfile``), for reading files from
URLs, which the editor never asks of it.

``defer_imports()`` puts stand-in modules under those names before pyvista is imported. The
first attribute read from a stand-in removes every stand-in and imports the real module, and the
stand-in answers from it from then on, so code that does use pyplot sees no difference but the
moment it is loaded. ``FigureCanvasAgg`` (which pyvista binds by name at import and only calls)
is a forwarding function that imports the real canvas class at its first call.
"""
from __future__ import annotations

import importlib
import sys
import types
from typing import Any, Callable

#: module -> names pyvista binds at import time, given as forwarding callables
DEFERRED: dict[str, tuple[str, ...]] = {
    "matplotlib.pyplot": (),
    "matplotlib.backends.backend_agg": ("FigureCanvasAgg",),
    "pooch": (),
}


class DeferredModule(types.ModuleType):
    """A module that imports the real one at its first attribute read and answers from it.

    ``__spec__`` is None (as for a module made by hand), so the import system takes it as a module
    already loaded and does not read through it; the import system's questions about other
    module dunders (``__path__`` for ``from ... import``) are answered without loading."""

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__") and name.endswith("__"):
            raise AttributeError(name)
        return getattr(load_real(self.__name__), name)


def load_real(name: str) -> types.ModuleType:
    """The real module ``name``, every stand-in removed first (pyplot imports the Agg backend)."""
    for other in DEFERRED:
        if isinstance(sys.modules.get(other), DeferredModule):
            del sys.modules[other]
    return importlib.import_module(name)


def _forward(module: str, name: str) -> Callable[..., Any]:
    def call(*args: Any, **kwargs: Any) -> Any:
        return getattr(load_real(module), name)(*args, **kwargs)

    call.__name__ = call.__qualname__ = name
    return call


def defer_imports() -> None:
    """Put the stand-ins in place: matplotlib's two unless either is loaded already (pyplot
    imports the canvas), pooch's unless it is."""
    matplotlib_loaded = any(name in sys.modules for name in DEFERRED if name.startswith("matplotlib"))
    for name, forwarded in DEFERRED.items():
        if name in sys.modules or (matplotlib_loaded and name.startswith("matplotlib")):
            continue
        module = DeferredModule(name)
        for attribute in forwarded:
            setattr(module, attribute, _forward(name, attribute))
        sys.modules[name] = module


def skip_qt_enum_copies() -> None:
    """Start-up: pyvistaqt imports Qt through qtpy, and qtpy, on PyQt6, copies every
    member of every enum of every class of QtCore, QtGui and QtWidgets onto the class, so that
    PyQt5-style unscoped names (``Qt.LeftButton``) keep working: some 44,000 ``getattr`` /
    ``hasattr`` calls at the editor's start. pyvistaqt names every enum scoped
    (``Qt.MouseButton.LeftButton``; ``tests/test_startup_imports.py`` reads its source to keep
    that true) and the editor imports PyQt6 itself, so only the copies qtpy's own modules read
    just after (``Qt.BackgroundRole``, ``Qt.MiddleButton``…) are made: qtpy's modules take
    :func:`_few_copies` for ``promote_enums`` when they import it. Nothing changes if qtpy's Qt
    modules are loaded already."""
    if any(name in sys.modules for name in ("qtpy.QtCore", "qtpy.QtGui", "qtpy.QtWidgets")):
        return
    try:
        compat = importlib.import_module("qtpy.enums_compat")
    except ImportError:                      # no qtpy (pyvistaqt not installed): nothing to skip
        return
    compat.promote_enums = _few_copies  # type: ignore[attr-defined]  # qtpy has no stubs for it


#: the unscoped enum names qtpy's own modules read after promoting: class -> its enums to copy
QTPY_READS: dict[str, tuple[str, ...]] = {"Qt": ("ItemDataRole", "MouseButton")}


def _few_copies(module: types.ModuleType) -> None:
    """qtpy's ``promote_enums`` for the few enums qtpy itself reads unscoped (see
    :func:`skip_qt_enum_copies`)."""
    for class_name, enums in QTPY_READS.items():
        klass = getattr(module, class_name, None)
        for enum_name in enums if klass is not None else ():
            for name, value in getattr(klass, enum_name).__members__.items():
                setattr(klass, name, value)
