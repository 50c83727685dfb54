"""Room for the "Construction at t" dock: it opens under the Properties dock, which had left it
about 140 pixels at the default window, so the comb's fields filled it and the blending text
was cut off behind a scroll bar.

:class:`DockRoom` grows the dock (``QMainWindow.resizeDocks``, taking the height from its
neighbour) to the height its contents need at its width, whenever it is shown and whenever its
text grows (a curve selected, the blending matrix instead of a one-line note), at most to
:data:`MOST_OF_WINDOW` of the window so that the Properties dock keeps a usable part. It never
shrinks the dock: a height the user dragged larger stays. The scroll area stays for a window
too small for both.
"""
from __future__ import annotations

from PyQt6.QtCore import QEvent, QObject, Qt, QTimer
from PyQt6.QtWidgets import QDockWidget, QMainWindow, QScrollArea

#: the largest share of the window's height the dock takes by itself
MOST_OF_WINDOW = 0.6


def content_height(scroller: QScrollArea) -> int:
    """The height the scroll area's contents need at the scroll area's width."""
    content = scroller.widget()
    if content is None:
        return 0
    viewport = scroller.viewport()
    width = viewport.width() if viewport is not None else scroller.width()
    layout = content.layout()
    if layout is not None and layout.hasHeightForWidth():
        return int(layout.totalHeightForWidth(width))
    return int(content.sizeHint().height())


class DockRoom(QObject):
    """Keeps ``dock`` (holding ``scroller`` somewhere inside) as tall as its contents need."""

    def __init__(self, window: QMainWindow, dock: QDockWidget, scroller: QScrollArea) -> None:
        super().__init__(dock)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.window, self.dock, self.scroller = window, dock, scroller
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(0)                # after the layouts have taken the new text
        self.timer.timeout.connect(self.fit)
        dock.visibilityChanged.connect(lambda shown: self.timer.start() if shown else None)
        content = scroller.widget()
        if content is not None:
            content.installEventFilter(self)  # type: ignore[arg-type]  # the stubs want a QWidget

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if event is not None and event.type() == QEvent.Type.LayoutRequest and self.dock.isVisible():
            self.timer.start()
        return False

    def wanted(self) -> int:
        """The dock's height that shows all of its contents without scrolling (capped)."""
        viewport = self.scroller.viewport()
        shown = viewport.height() if viewport is not None else self.scroller.height()
        around = self.dock.height() - shown                  # title bar, margins, the controls outside
        return min(content_height(self.scroller) + around, int(self.window.height() * MOST_OF_WINDOW))

    def fit(self) -> None:
        if not self.dock.isVisible() or self.dock.isFloating():
            return
        want = self.wanted()
        if self.dock.height() >= want:
            return
        # resizeDocks gives one dock of a split only part of what it asks (the rest stays
        # spread over the split); naming every dock of the column gets the height asked
        column = [d for d in self.window.findChildren(QDockWidget)
                  if d is not self.dock and d.isVisible() and not d.isFloating()
                  and self.window.dockWidgetArea(d) == self.window.dockWidgetArea(self.dock)
                  and abs(d.x() - self.dock.x()) < 2]
        total = self.dock.height() + sum(d.height() for d in column)
        others = total - want
        sizes = [max(1, others * d.height() // max(1, total - self.dock.height())) for d in column]
        self.window.resizeDocks([*column, self.dock], [*sizes, want], Qt.Orientation.Vertical)
