"""The editor's 3-D view widget: pyvista's plotter on VTK's own Qt widget, drawn into a
native window of its own.

pyvistaqt's ``QtInteractor`` draws VTK into an offscreen framebuffer of a ``QOpenGLWidget``;
Qt then composes the whole window with OpenGL around that texture on every frame. With software
OpenGL (llvmpipe) that composition costs more than VTK's own frame (the measurement:
benchmarks/README.md). :class:`ViewWidget` is VTK's ``QVTKRenderWindowInteractor`` with its ``QWidget``
base — a native child window that VTK's own render window draws into and swaps — joined with
pyvista's ``BasePlotter``, as pyvistaqt's ``QtInteractor`` joins them; Qt composes nothing
under it. It also starts without importing qtpy and pyvistaqt.

The plotter API the editor uses is pyvista's (``add_mesh``, ``renderer``, ``camera``,
``screenshot``…); ``render()`` draws at once (the viewport coalesces requests itself).

:func:`make_view` picks the widget: the native one on X11 (``xcb``, where it was measured), and
pyvistaqt's ``QtInteractor`` on other platforms (Wayland, macOS, Windows), where a GL child
window inside a Qt window is less dependable than Qt's own composition, or when
``KNOTWORK_VIEW=pyvistaqt`` asks for it.
"""
from __future__ import annotations

import contextlib
import os
from typing import Any, Iterator, cast

from PyQt6.QtGui import QCloseEvent, QGuiApplication
from PyQt6.QtWidgets import QWidget
from pyvista import global_theme
from pyvista.plotting import BasePlotter
from pyvista.plotting.render_window_interactor import RenderWindowInteractor
from vtkmodules.qt.QVTKRenderWindowInteractor import QVTKRenderWindowInteractor


@contextlib.contextmanager
def _no_second_plotter_init() -> Iterator[None]:
    """PyQt's ``QWidget.__init__`` continues the cooperative ``super()`` chain into
    ``BasePlotter.__init__`` with no arguments (pyvistaqt does the same dance): make that call a
    no-op, then call ``BasePlotter.__init__`` with the real arguments."""
    init = BasePlotter.__init__
    BasePlotter.__init__ = lambda *args, **kwargs: None  # type: ignore[method-assign]
    try:
        yield
    finally:
        BasePlotter.__init__ = init  # type: ignore[method-assign]


class ViewWidget(QVTKRenderWindowInteractor, BasePlotter):
    """A pyvista plotter in a native VTK window inside the Qt window."""

    def __init__(self, parent: QWidget | None = None, **kwargs: Any) -> None:
        with _no_second_plotter_init():
            QVTKRenderWindowInteractor.__init__(self, parent)
        BasePlotter.__init__(self, **kwargs)
        self.interactor = self
        render_window = self.GetRenderWindow()
        self.ren_win = render_window                 # pyvista < 0.50 reads it as ``render_window``
        render_window.SetMultiSamples(0)
        for renderer in self.renderers:
            renderer.view_isometric()
            render_window.AddRenderer(renderer)
        self.background_color = global_theme.background
        self.iren = RenderWindowInteractor(self, interactor=render_window.GetInteractor())
        self.iren.interactor.RemoveObservers("MouseMoveEvent")      # as pyvistaqt: no render per move
        self.iren.initialize()
        cast(Any, self).enable_trackball_style()   # pyvista's decorator hid self in some releases' stubs
        self._observers: dict[Any, Any] = {}
        self.iren.add_observer("KeyPressEvent", self.key_press_event)
        self.reset_key_events()
        self._first_time = False            # BasePlotter: this window renders on its own

    def render(self) -> None:
        """Draw the frame now (nothing after :meth:`close`)."""
        if getattr(self, "_closed", False) or self.render_window is None:
            return
        self._rendered = True
        BasePlotter.render(self)

    def closeEvent(self, event: QCloseEvent | None) -> None:
        self.close()
        if event is not None:
            event.accept()

    def close(self) -> None:
        """Release the render window once (the window's close and Qt's both end up here), and
        with it VTK's own connection to the X server, while the server is still there: a
        render window left to the garbage collector closes it at exit, and if the server has
        gone by then (a test run's Xvfb), Xlib ends the process with an I/O error."""
        if getattr(self, "_closed", True):
            return
        render_window = self._RenderWindow
        BasePlotter.close(self)
        render_window.Finalize()
        self._RenderWindow = None
        self._Iren = _Closed()                 # Qt's late events (leave, focus) find nothing to do


class _Closed:
    """Answers every VTK interactor call of a closed view with nothing."""

    def __getattr__(self, name: str) -> Any:
        return lambda *args, **kwargs: None


#: ``KNOTWORK_VIEW=pyvistaqt`` (or ``native``) overrides the platform's choice
VIEW_VARIABLE = "KNOTWORK_VIEW"


def native_view_wanted() -> bool:
    """Whether :func:`make_view` gives the native widget here."""
    asked = os.environ.get(VIEW_VARIABLE, "").strip().lower()
    if asked in ("native", "pyvistaqt"):
        return asked == "native"
    return QGuiApplication.platformName() == "xcb"


def make_view(parent: QWidget, **kwargs: Any) -> Any:
    """The editor's 3-D view: a :class:`ViewWidget`, or pyvistaqt's ``QtInteractor`` (see the
    module's notes); ``kwargs`` go to pyvista's ``BasePlotter`` (``lighting``…)."""
    if native_view_wanted():
        return ViewWidget(parent, **kwargs)
    from .deferred_imports import skip_qt_enum_copies

    skip_qt_enum_copies()                        # before pyvistaqt imports qtpy's Qt modules
    from pyvistaqt import QtInteractor  # imported only where it is used

    return QtInteractor(parent, auto_update=False, multi_samples=0, **kwargs)
