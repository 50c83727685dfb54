"""Escape closes an open menu; one Escape too many right after it must not also deselect.

A person who opens a menu and closes it with Escape often presses Escape twice, the second
reaching the window, where it is Select None's key. The guard watches the window's menus (an
event filter on each, installed once the menu bar exists and again on a menu's submenus when it
opens) for the Escape that closes one; a Select None by Escape within the double-click interval
after that (``QApplication.doubleClickInterval``, the desktop's own "two presses are one
gesture" time) is taken as that second press and does nothing but say so (no one opens a menu
and clicks its Select None within that time). A later Escape deselects as always, and Select
Previous brings any selection back.
"""
from __future__ import annotations

import time
from typing import Any, cast

from PyQt6.QtCore import QEvent, QObject, Qt, QTimer
from PyQt6.QtGui import QKeyEvent
from PyQt6.QtWidgets import QApplication, QMenu, QWidget


class MenuEscapeGuard(QObject):
    def __init__(self, window: QWidget) -> None:
        super().__init__(cast(Any, window))       # PyQt6's stubs type a parent as the class itself
        self.window = window
        self._closed_at: float | None = None
        QTimer.singleShot(0, self.install)           # after the window has built its menu bar

    def install(self) -> None:
        """Watch every menu the window has now; a menu about to show has its submenus watched too."""
        for menu in self.window.findChildren(QMenu):
            self.watch(menu)

    def watch(self, menu: QMenu) -> None:
        cast(Any, menu).installEventFilter(self)     # installing twice keeps one filter
        if not menu.property("escape-guarded"):
            menu.setProperty("escape-guarded", True)
            menu.aboutToShow.connect(lambda m=menu: self._watch_submenus(m))

    def _watch_submenus(self, menu: QMenu) -> None:
        for sub in menu.findChildren(QMenu):
            self.watch(sub)

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if (isinstance(watched, QMenu) and isinstance(event, QKeyEvent)
                and event.type() == QEvent.Type.KeyPress and event.key() == Qt.Key.Key_Escape):
            self._closed_at = time.monotonic()
        return False

    def just_closed_a_menu(self) -> bool:
        """Whether an Escape closed a menu within the double-click interval, and none is open now."""
        if self._closed_at is None or QApplication.activePopupWidget() is not None:
            return False
        return (time.monotonic() - self._closed_at) * 1000.0 < QApplication.doubleClickInterval()
