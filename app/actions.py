"""Menus, toolbar and shortcuts of the main window (platform-standard keys, tooltips).

:func:`build_menus` takes what the actions act on (typed collaborators, gathered in
:class:`MenuTargets`) and returns what it built (:class:`Menus`); it writes nothing onto the
window but the actions themselves (so their shortcuts work wherever the focus is).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Protocol

from PyQt6.QtGui import QAction, QKeySequence, QUndoStack
from PyQt6.QtWidgets import QDockWidget, QMainWindow, QMenu, QMenuBar

from .exchange_actions import ExchangeActions
from .files import FileController
from .interaction.shortcuts import DocumentShortcuts
from .object_edits import ObjectEdits
from .operations import CurveOperations
from .panels.add_dialog import KINDS
from .panels.objects import ObjectsPanel
from .surface_operations import SurfaceOperations

Std = QKeySequence.StandardKey


class ViewTargets(Protocol):
    def set_view(self, name: str) -> None: ...
    def fit_view(self) -> None: ...
    def set_two_d(self, on: bool) -> None: ...
    def set_grid(self, on: bool) -> None: ...


@dataclass
class MenuTargets:
    files: FileController
    undo: QUndoStack
    edits: ObjectEdits
    exchange: ExchangeActions
    operations: CurveOperations
    surface_operations: SurfaceOperations
    objects: ObjectsPanel
    view: ViewTargets
    docks: list[QDockWidget]
    about: Callable[[], None]
    show_help: Callable[[], None]


@dataclass
class Menus:
    recent: QMenu
    add: QMenu
    two_d: QAction
    grid: QAction
    by_menu: dict[str, list[QAction]] = field(default_factory=dict)


def make_action(window: QMainWindow, text: str, slot: Callable[..., Any], shortcut: Any = None, tip: str = "",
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


def rebuild_recent(menu: QMenu, files: FileController) -> None:
    menu.clear()
    for path in files.recent():
        action = menu.addAction(Path(path).name)
        assert action is not None
        action.triggered.connect(lambda _checked=False, p=path: files.open(p))
        action.setToolTip(path)
    menu.setEnabled(bool(files.recent()))


def _menu(bar: QMenuBar, title: str) -> QMenu:
    menu = bar.addMenu(title)
    assert menu is not None
    return menu


def build_menus(w: QMainWindow, t: MenuTargets) -> Menus:
    """Create the File, Edit, Add, Curve, View and Help menus and the view toolbar of window ``w``."""
    bar = w.menuBar()
    assert bar is not None
    files = _menu(bar, "&File")
    files.addAction(make_action(w, "&New", t.files.new, Std.New, "Start a new design"))
    files.addAction(make_action(w, "&Open…", t.files.open, Std.Open, "Open a design file"))
    recent = QMenu("Open &Recent", w)
    files.addMenu(recent)
    t.files.recent_changed.connect(lambda: rebuild_recent(recent, t.files))
    rebuild_recent(recent, t.files)
    files.addAction(make_action(w, "&Save", t.files.save, Std.Save, "Save the design"))
    files.addAction(make_action(w, "Save &As…", t.files.save_as, Std.SaveAs, "Save under a new name"))
    files.addSeparator()
    files.addAction(make_action(w, "&Import…", t.exchange.import_dialog, "Ctrl+I",
                                "Add the NURBS curves and surfaces of a Rhino .3dm or DXF file to the design"))
    files.addAction(make_action(w, "E&xport…", t.exchange.export_dialog, "Ctrl+Shift+E",
                                "Write the design as Rhino .3dm, DXF, SVG, PDF or a mesh (STL, OBJ, PLY, glTF)"))
    files.addAction(make_action(w, "&Export Screenshot…", t.files.export_screenshot, "Ctrl+E",
                                "Save the view as PNG (up to 4× the view size, optional transparent background)"))
    files.addSeparator()
    files.addAction(make_action(w, "&Quit", w.close, Std.Quit, "Quit Knotwork"))

    edit = _menu(bar, "&Edit")
    undo = t.undo.createUndoAction(w, "&Undo")
    redo = t.undo.createRedoAction(w, "&Redo")
    assert undo is not None and redo is not None
    undo.setShortcut(Std.Undo)
    undo.setToolTip("Undo the last change")
    keys = [QKeySequence(Std.Redo), QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")]
    redo.setShortcuts(list({k.toString(): k for k in keys if not k.isEmpty()}.values()))
    redo.setToolTip("Redo the change undone last")
    edit.addAction(undo)
    edit.addAction(redo)
    DocumentShortcuts(w, undo.shortcuts() + redo.shortcuts()).install()
    edit.addSeparator()
    edit.addAction(make_action(w, "Delete &Point", t.edits.delete_selected_points, Std.Delete,
                               "Delete the selected control points"))
    edit.addAction(make_action(w, "D&uplicate Object", t.objects.duplicate_selected, "Ctrl+D",
                               "Duplicate the selected object"))
    edit.addAction(make_action(w, "Delete &Object", t.objects.delete_selected, "Ctrl+Shift+Delete",
                               "Delete the selected object"))

    add = _menu(bar, "&Add")
    add.addAction(make_action(w, "&Object…", t.edits.add_object_dialog, "Ctrl+Shift+A",
                              "Add a curve or a surface, choosing its kind and size"))
    add.addSeparator()
    add.addAction(make_action(w, "&Curve", lambda: t.edits.add_object("Curve"), "Ctrl+Shift+C", "Add a cubic curve"))
    for kind in KINDS[1:]:
        add.addAction(make_action(w, kind, lambda k=kind: t.edits.add_object(k), None, f"Add a {kind.lower()}"))
    add.addSeparator()
    add.addActions(t.operations.add_actions())

    curve = _menu(bar, "&Curve")
    curve.addActions(t.operations.curve_actions())
    surface = _menu(bar, "&Surface")
    surface.addActions(t.surface_operations.actions)

    view = _menu(bar, "&View")
    toolbar = w.addToolBar("View")
    assert toolbar is not None
    toolbar.setObjectName("view-toolbar")
    for text, name, key in (("&Iso", "iso", "Ctrl+1"), ("&Top", "top", "Ctrl+2"), ("&Front", "front", "Ctrl+3"),
                            ("&Side", "side", "Ctrl+4")):
        action = make_action(w, text, lambda n=name: t.view.set_view(n), key, f"{text.replace('&', '')} view")
        view.addAction(action)
        toolbar.addAction(action)
    fit = make_action(w, "&Fit", t.view.fit_view, "F", "Fit the visible objects into the view")
    view.addAction(fit)
    toolbar.addAction(fit)
    view.addSeparator()
    two_d = make_action(w, "&2-D Mode", t.view.set_two_d, "Ctrl+T",
                        "Lock the camera to the XY plane (drag on empty space pans)", checkable=True)
    grid = make_action(w, "&Grid", t.view.set_grid, "Ctrl+G", "Show axes and a grid (Ctrl while dragging snaps)",
                       checkable=True)
    for action in (two_d, grid):
        view.addAction(action)
        toolbar.addAction(action)
    view.addSeparator()
    for dock in t.docks:
        view.addAction(dock.toggleViewAction())

    helpmenu = _menu(bar, "&Help")
    helpmenu.addAction(make_action(w, "&Mouse and Keys", t.show_help, Std.HelpContents, "Mouse and keyboard help"))
    helpmenu.addAction(make_action(w, "&About Knotwork", t.about, None, "About Knotwork: version and credits"))
    menus = {m.title(): [a for a in m.actions() if not a.isSeparator()]
             for m in (files, edit, add, curve, surface, view, helpmenu)}
    for menu in (files, recent, edit, add, curve, surface, view, helpmenu):
        menu.setToolTipsVisible(True)
    return Menus(recent, add, two_d, grid, menus)
