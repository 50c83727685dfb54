"""Menus, toolbar and shortcuts of the main window (platform-standard keys, tooltips)."""
from __future__ import annotations

from typing import Any, Callable

from PyQt6.QtGui import QAction, QKeySequence
from PyQt6.QtWidgets import QMenu

from .interaction.shortcuts import DocumentShortcuts
from .panels.add_dialog import KINDS

Std = QKeySequence.StandardKey


def make_action(window: Any, text: str, slot: Callable[..., Any], shortcut: Any = None, tip: str = "",
                checkable: bool = False) -> QAction:
    action = QAction(text, window)
    if shortcut is not None:
        action.setShortcut(QKeySequence(shortcut) if isinstance(shortcut, str) else shortcut)
    action.setToolTip(tip or text.replace("&", ""))
    action.setStatusTip(tip or text.replace("&", ""))
    action.setCheckable(checkable)
    # triggered(bool) must not reach a slot's optional first argument (File › New got
    # design=False): checkable actions pass their state, the others call the slot bare
    if checkable:
        action.triggered.connect(slot)
    else:
        action.triggered.connect(lambda _checked=False: slot())
    window.addAction(action)
    return action


def build_menus(w: Any) -> None:
    """Create the File, Edit, Add, View and Help menus and the view toolbar of window ``w``."""
    bar = w.menuBar()
    files = bar.addMenu("&File")
    files.addAction(make_action(w, "&New", w.files.new, Std.New, "Start a new design"))
    files.addAction(make_action(w, "&Open…", lambda: w.files.open(), Std.Open, "Open a design file"))
    w.recent_menu = QMenu("Open &Recent", w)
    files.addMenu(w.recent_menu)
    files.addAction(make_action(w, "&Save", w.files.save, Std.Save, "Save the design"))
    files.addAction(make_action(w, "Save &As…", lambda: w.files.save_as(), Std.SaveAs, "Save under a new name"))
    files.addSeparator()
    files.addAction(make_action(w, "&Export Screenshot…", lambda: w.files.export_screenshot(), "Ctrl+E",
                                "Save the view as PNG (up to 4× the view size, optional transparent background)"))
    files.addSeparator()
    files.addAction(make_action(w, "&Quit", w.close, Std.Quit, "Quit Knotwork"))

    edit = bar.addMenu("&Edit")
    undo = w.undo.createUndoAction(w, "&Undo")
    undo.setShortcut(Std.Undo)
    undo.setToolTip("Undo the last change")
    redo = w.undo.createRedoAction(w, "&Redo")
    keys = [QKeySequence(Std.Redo), QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")]
    redo.setShortcuts(list({k.toString(): k for k in keys if not k.isEmpty()}.values()))
    redo.setToolTip("Redo the change undone last")
    edit.addAction(undo)
    edit.addAction(redo)
    DocumentShortcuts(w, undo.shortcuts() + redo.shortcuts()).install()
    edit.addSeparator()
    edit.addAction(make_action(w, "Delete &Point", w.delete_selected_point, Std.Delete,
                               "Delete the selected control point"))
    edit.addAction(make_action(w, "D&uplicate Object", w.objects_panel.duplicate_selected, "Ctrl+D",
                               "Duplicate the selected object"))
    edit.addAction(make_action(w, "Delete &Object", w.objects_panel.delete_selected, "Ctrl+Shift+Delete",
                               "Delete the selected object"))

    add = bar.addMenu("&Add")
    w.add_menu = add
    add.addAction(make_action(w, "&Object…", w.add_object_dialog, "Ctrl+Shift+A",
                              "Add a curve or a surface, choosing its kind and size"))
    add.addSeparator()
    add.addAction(make_action(w, "&Curve", w.add_curve, "Ctrl+Shift+C", "Add a cubic curve"))
    for kind in KINDS[1:]:
        add.addAction(make_action(w, kind, lambda _=False, k=kind: w.add_object(k), None, f"Add a {kind.lower()}"))

    view = bar.addMenu("&View")
    toolbar = w.addToolBar("View")
    toolbar.setObjectName("view-toolbar")
    for text, name, key in (("&Iso", "iso", "Ctrl+1"), ("&Top", "top", "Ctrl+2"), ("&Front", "front", "Ctrl+3"),
                            ("&Side", "side", "Ctrl+4")):
        action = make_action(w, text, lambda _=False, n=name: w.set_view(n), key, f"{text.replace('&', '')} view")
        view.addAction(action)
        toolbar.addAction(action)
    fit = make_action(w, "&Fit", w.fit_view, "F", "Fit everything into the view")
    view.addAction(fit)
    toolbar.addAction(fit)
    view.addSeparator()
    w.two_d_action = make_action(w, "&2-D Mode", w.set_two_d, "Ctrl+T",
                                 "Lock the camera to the XY plane (drag on empty space pans)", checkable=True)
    w.grid_action = make_action(w, "&Grid", w.set_grid, "Ctrl+G", "Show axes and a grid", checkable=True)
    for action in (w.two_d_action, w.grid_action):
        view.addAction(action)
        toolbar.addAction(action)
    view.addSeparator()
    for dock in w.docks:
        view.addAction(dock.toggleViewAction())

    helpmenu = bar.addMenu("&Help")
    for menu in (files, w.recent_menu, edit, add, view, helpmenu):
        menu.setToolTipsVisible(True)
    helpmenu.addAction(make_action(w, "&About Knotwork", w.about, None, "About Knotwork"))
    helpmenu.addAction(make_action(w, "&Mouse and Keys", w.show_help, Std.HelpContents, "Mouse and keyboard help"))
