"""Actions declared as data: one table gives the menus, the toolbar, the shortcuts, the tooltips,
the greying-out of what cannot run, and the F1 keys page.

A feature declares each of its commands as an :class:`ActionSpec` — where it goes in the menus,
its text, shortcut and tooltip, and the :class:`Rule` under which it can run ("needs a curve").
:class:`ActionTable` turns the specs into QActions on the window (so their shortcuts work
wherever the focus is), builds the menus in :data:`MENU_ORDER` with a separator between sections,
and keeps every action enabled exactly when its rule holds (napari's action manager and
orange-canvas-core work the same way). A disabled action cannot be triggered, so no command has
to run and then refuse for want of a selection.
"""
from __future__ import annotations

import html
from dataclasses import dataclass, field
from typing import Any, Callable

from PyQt6.QtCore import QObject
from PyQt6.QtGui import QAction, QKeySequence
from PyQt6.QtWidgets import QMainWindow, QMenu

from .model.document import Document

Std = QKeySequence.StandardKey
Shortcut = str | QKeySequence.StandardKey | tuple[Any, ...] | None

#: the menu bar, in order (a menu path's first part names one of these)
MENU_ORDER = ("File", "Edit", "Add", "Curve", "Surface", "View", "Tools", "Help")
#: the mnemonic of each top-level menu
MENU_TITLES = {"File": "&File", "Edit": "&Edit", "Add": "&Add", "Curve": "&Curve", "Surface": "&Surface",
               "View": "&View", "Tools": "&Tools", "Help": "&Help"}


@dataclass(frozen=True)
class Rule:
    """When an action can run: ``test(doc)``; ``name`` says it in the keys page ("a curve")."""

    name: str
    test: Callable[[Document], bool]


def _dimensions(doc: Document) -> int:
    obj = doc.selected_object()
    return 0 if obj is None else len(obj.directions)


ALWAYS = Rule("", lambda doc: True)
OBJECT = Rule("a selected object", lambda doc: doc.selected_object() is not None)
CURVE = Rule("a selected curve", lambda doc: _dimensions(doc) == 1)
SURFACE = Rule("a selected surface", lambda doc: _dimensions(doc) == 2)
POINT = Rule("a selected point", lambda doc: doc.selected_object() is not None and bool(doc.selected_points))
OBJECTS = Rule("objects in the design", lambda doc: bool(doc.ids()))
SELECTION = Rule("selected objects", lambda doc: bool(doc.selected_ids))


def _count(doc: Document, directions: int) -> int:
    return sum(1 for obj in doc.selected_objects() if len(obj.directions) == directions)


CURVES = Rule("selected curves", lambda doc: _count(doc, 1) >= 1)
TWO_CURVES = Rule("two selected curves", lambda doc: _count(doc, 1) >= 2)
FOUR_CURVES = Rule("four selected curves", lambda doc: _count(doc, 1) >= 4)
TWO_SURFACES = Rule("two selected surfaces", lambda doc: _count(doc, 2) >= 2)


@dataclass
class ActionSpec:
    """One command of the editor, as data.

    ``menu`` is a path ("Curve", "Surface/From Curves"); ``section`` groups actions between
    separators within a menu; ``run`` is called bare (or with the checked state when
    ``checkable``); ``qaction`` adopts an action made elsewhere (the undo stack's Undo, a dock's
    toggle) so it is placed and described like the others.
    """

    id: str
    menu: str
    text: str
    run: Callable[..., Any] | None = None
    shortcut: Shortcut = None
    tip: str = ""
    enabled_when: Rule | None = ALWAYS
    checkable: bool = False
    section: str = ""
    toolbar: bool = False
    qaction: QAction | None = None
    #: more shortcuts for the same action (Redo: Ctrl+Shift+Z and Ctrl+Y)
    more_shortcuts: tuple[Shortcut, ...] = field(default_factory=tuple)

    @property
    def plain_text(self) -> str:
        return self.text.replace("&", "").replace("…", "")


@dataclass
class SubmenuSpec:
    """A menu a feature fills itself (Open Recent): placed at ``menu`` in ``section``."""

    menu: str
    submenu: QMenu
    section: str = ""


def key_sequences(spec: ActionSpec) -> list[QKeySequence]:
    """Every key sequence of an action. A standard key gives its platform's first binding, as
    ``QAction.setShortcut(StandardKey)`` does (X11 binds Delete to Ctrl+D as well, which is
    Duplicate here); more are declared in ``more_shortcuts``."""
    out: list[QKeySequence] = []
    for shortcut in (spec.shortcut, *spec.more_shortcuts):
        if shortcut is not None:
            out.append(QKeySequence(shortcut))
    unique = {k.toString(): k for k in out if not k.isEmpty()}
    return list(unique.values())


def shown_keys(spec: ActionSpec) -> str:
    """The shortcuts as a person reads them ("Ctrl+Shift+Z, Ctrl+Y")."""
    shown: list[str] = []
    for key in key_sequences(spec):
        text = key.toString(QKeySequence.SequenceFormat.NativeText)
        if text not in shown:
            shown.append(text)
    return ", ".join(shown)


def tooltip(spec: ActionSpec) -> str:
    """The tooltip names the shortcut, as Qt Creator and Blender show it: "Fit the view (F)"."""
    keys = shown_keys(spec)
    return f"{spec.tip or spec.plain_text} ({keys})" if keys else spec.tip or spec.plain_text


def with_free_mnemonic(name: str, menu: QMenu) -> str:
    """``name`` with "&" before its first letter no other item of ``menu`` uses ("In &v" after
    "&In u"), so each submenu keeps a mnemonic of its own."""
    used = {a.text().split("&")[1][:1].lower() for a in menu.actions() if "&" in a.text()}
    for k, letter in enumerate(name):
        if letter.isalnum() and letter.lower() not in used:
            return f"{name[:k]}&{name[k:]}"
    return name


class ActionTable(QObject):
    """QActions, menus and the toolbar of a window, built from specs and kept in step with the
    document (each action enabled exactly when its rule holds)."""

    def __init__(self, window: QMainWindow, doc: Document, specs: list[ActionSpec],
                 submenus: list[SubmenuSpec] = ()) -> None:  # type: ignore[assignment]
        super().__init__(window)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.window, self.doc = window, doc
        self.specs = list(specs)
        self.actions: dict[str, QAction] = {}
        self.menus: dict[str, QMenu] = {}
        toolbar = window.addToolBar("View")
        assert toolbar is not None
        toolbar.setObjectName("view-toolbar")
        self.toolbar = toolbar
        for spec in self.specs:
            if spec.id in self.actions:
                raise ValueError(f"action {spec.id!r} is declared twice")
            self.actions[spec.id] = self._make(spec)
        self._build_menus(list(submenus))
        for signal in (doc.selection_changed, doc.reset, doc.object_added, doc.object_removed,
                       doc.geometry_changed):
            signal.connect(self.update_enabled)
        self.update_enabled()

    def _make(self, spec: ActionSpec) -> QAction:
        action = spec.qaction if spec.qaction is not None else QAction(spec.text, self.window)
        action.setText(spec.text)
        keys = key_sequences(spec)
        if keys or spec.qaction is None:
            action.setShortcuts(keys)
        action.setToolTip(tooltip(spec))
        action.setStatusTip(spec.tip or spec.plain_text)
        action.setObjectName(spec.id)
        if spec.run is not None:
            action.setCheckable(spec.checkable)
            run = spec.run
            # triggered(bool) must not reach a slot's optional first argument (File › New got
            # design=False): checkable actions pass their state, the others call run bare
            if spec.checkable:
                action.triggered.connect(run)
            else:
                action.triggered.connect(lambda _checked=False: run())
        self.window.addAction(action)
        return action

    def _menu(self, path: str) -> QMenu:
        if path in self.menus:
            return self.menus[path]
        parent, _, name = path.rpartition("/")
        made: QMenu | None
        if parent:
            outer = self._menu(parent)
            made = outer.addMenu(with_free_mnemonic(name, outer))
        else:
            bar = self.window.menuBar()
            assert bar is not None
            made = bar.addMenu(MENU_TITLES.get(name, name))
        assert made is not None
        menu = made
        menu.setToolTipsVisible(True)
        self.menus[path] = menu
        return menu

    def _build_menus(self, submenus: list[SubmenuSpec]) -> None:
        for top in MENU_ORDER:
            self._menu(top)
        entries: dict[str, list[tuple[str, Any]]] = {}
        for spec in self.specs:
            entries.setdefault(spec.menu, []).append((spec.section, self.actions[spec.id]))
        for sub in submenus:
            entries.setdefault(sub.menu, []).append((sub.section, sub.submenu))
        for path, items in entries.items():
            menu = self._menu(path)
            sections: dict[str, list[Any]] = {}
            for section, item in items:
                sections.setdefault(section, []).append(item)
            for k, group in enumerate(sections.values()):
                if k:
                    menu.addSeparator()
                for item in group:
                    if isinstance(item, QMenu):
                        item.setToolTipsVisible(True)
                        menu.addMenu(item)
                    else:
                        menu.addAction(item)
        for spec in self.specs:
            if spec.toolbar:
                self.toolbar.addAction(self.actions[spec.id])

    def update_enabled(self, *_: object) -> None:
        for spec in self.specs:
            if spec.enabled_when is not None:
                self.actions[spec.id].setEnabled(spec.enabled_when.test(self.doc))

    def action(self, action_id: str) -> QAction:
        return self.actions[action_id]

    def keys_page(self) -> str:
        """Help › Keys (F1): every action with a shortcut, by menu, as an HTML table."""
        rows = []
        for spec in self.specs:
            shortcut = shown_keys(spec)
            if not shortcut:
                continue
            needs = f" — needs {spec.enabled_when.name}" if spec.enabled_when and spec.enabled_when.name else ""
            where = html.escape(f"{spec.menu.replace('/', ' › ')} › {spec.plain_text}")
            rows.append(f"<tr><td><b>{html.escape(shortcut)}</b></td><td>{where}</td>"
                        f"<td>{html.escape(spec.tip)}{html.escape(needs)}</td></tr>")
        return "<table cellspacing=4>" + "".join(rows) + "</table>"
