"""Dock contents built after the first frame (start-up).

The plots of the basis functions, the curvature graph and the 2-D basis are pyqtgraph widgets:
pyqtgraph's import and the four widgets are a noticeable part of the start, before the design
can be drawn. Their docks are placed with the window (so the layout, the View › Panels toggles and the
saved dock state are the same from the start) holding an empty stand-in of the same size, and
the plots are built on the event loop's first turn after the 3-D view's first frame (a fraction
of a second after the window opens), or at once when something asks for one (:meth:`Later.get`).
"""
from __future__ import annotations

from typing import Any, Callable, Generic, TypeVar

from PyQt6 import sip
from PyQt6.QtCore import QObject, QSize, QTimer
from PyQt6.QtGui import QColor, QPalette
from PyQt6.QtWidgets import QDockWidget, QWidget

W = TypeVar("W", bound=QWidget)


class _StandIn(QWidget):
    """The empty content of a dock whose widget is not built yet, as large as it will be."""

    def __init__(self, hint: QSize, minimum: QSize) -> None:
        super().__init__()
        self._hint, self._minimum = hint, minimum
        palette = self.palette()                 # the plots' white, so the dock does not flash grey
        palette.setColor(QPalette.ColorRole.Window, QColor("white"))
        self.setPalette(palette)
        self.setAutoFillBackground(True)

    def sizeHint(self) -> QSize:
        return self._hint

    def minimumSizeHint(self) -> QSize:
        return self._minimum


class Later(Generic[W]):
    """The widget ``factory()`` makes for ``dock``, made once: by :meth:`get` or by
    :class:`AfterFirstFrame`. ``then`` callbacks run with it once made."""

    #: a pyqtgraph plot with a caption line: its widget's size hints (the stand-in keeps the layout the same)
    PLOT_HINT, PLOT_MINIMUM = QSize(604, 512), QSize(224, 100)

    def __init__(self, dock: QDockWidget, factory: Callable[[], W], hint: QSize = PLOT_HINT,
                 minimum: QSize = PLOT_MINIMUM) -> None:
        self.dock = dock
        self._factory = factory
        self._widget: W | None = None
        self._then: list[Callable[[W], Any]] = []
        self.seen = False           # the dock's last visibilityChanged: in sight (its tab in front)
        dock.setWidget(_StandIn(hint, minimum))
        dock.visibilityChanged.connect(self._visibility)

    @property
    def built(self) -> bool:
        return self._widget is not None

    def get(self) -> W:
        """The widget, made now if it was not."""
        if self._widget is None:
            widget = self._widget = self._factory()
            stand_in = self.dock.widget()
            self.dock.setWidget(widget)
            if stand_in is not None:
                stand_in.deleteLater()
            for callback in self._then:
                callback(widget)
            self._then.clear()
        return self._widget

    def _visibility(self, visible: bool) -> None:
        self.seen = bool(visible)

    def then(self, callback: Callable[[W], Any]) -> None:
        """Run ``callback(widget)`` once the widget is made (now, if it is)."""
        if self._widget is not None:
            callback(self._widget)
        else:
            self._then.append(callback)


class AfterFirstFrame(QObject):
    """Makes the waiting widgets on the loop's first turn after the render window's first frame,
    after the calls given to :meth:`call`."""

    def __init__(self, render_window: Any, parent: QObject | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.waiting: list[Later[Any]] = []
        self.calls: list[Callable[[], Any]] = []
        self._done = False                  # the first frame is drawn
        self._ran = False                   # the turn after it has come
        # no reference to the render window is kept: the view's close() must be able to release it
        render_window.AddObserver("EndEvent", self._drawn)

    def add(self, later: Later[W]) -> Later[W]:
        self.waiting.append(later)
        return later

    def call(self, callback: Callable[[], Any]) -> None:
        """Run ``callback()`` on the loop's first turn after the first frame, before the widgets
        are made (at once if that turn has come)."""
        if self._ran:
            callback()
        else:
            self.calls.append(callback)

    def build_all(self) -> None:
        self._ran = True
        for callback in self.calls:
            callback()
        self.calls.clear()
        for later in self.waiting:
            if not sip.isdeleted(later.dock):           # a window closed before its first turn
                later.get()
        self.waiting.clear()

    def _drawn(self, *_: object) -> None:
        if not self._done:
            self._done = True
            QTimer.singleShot(0, self.build_all)
