"""Wiring of the mathematics overlays into the main window (issue 12): the overlays, their View
menu toggles, the "Construction at t" dock (shown when the construction is switched on), the
parameter line in the basis plot, the Curvature graph and the 2-D basis of a surface point (tabs
beside the Basis functions), the local support following the hovered point, and Help › Examples.
``install_overlay_ui(window)`` does it all after the menus are built; ``close()`` disconnects the
overlays."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import QDockWidget, QMenu

from core.design.io import load_design
from core.design.seed_examples import BASIS_ROW

from .panels.basis_2d import Basis2DPlot
from .panels.construction_panel import ConstructionPanel, overlay_actions
from .panels.curvature_plot import CurvaturePlot
from .panels.gallery import ExamplesGallery
from .panels.parameter_line import ParameterLine
from .scene.overlays import Overlays, install_overlays

#: the overlay that makes an example's point, switched on when the gallery opens it:
#: (overlay, fraction of the domain for the construction)
EXAMPLE_OVERLAYS: dict[str, tuple[str, float | None]] = {
    "de-casteljau-075.json": ("construction", 0.75),
    "quadratic-de-boor.json": ("construction", 0.5),
    "seven-point-cubic.json": ("construction", 0.5),
    "rational-cubic-bezier.json": ("construction", 0.5),
    "polynomial-wiggle.json": ("comb", None),
    "joined-bezier-segments.json": ("comb", None),
    "natural-hermite-catmull-rom.json": ("comb", None),
    "repeated-middle-knot.json": ("strong_hull", None),
    "basis-2d-row.json": ("basis_2d", None),
}

#: the point of the first object an example selects when it opens (its overlay shows that point)
EXAMPLE_POINTS: dict[str, object] = {"basis-2d-row.json": (BASIS_ROW, 2)}


@dataclass
class OverlayUI:
    overlays: Overlays
    actions: dict[str, QAction]
    panel: ConstructionPanel
    dock: QDockWidget
    parameter_line: ParameterLine
    gallery_action: QAction
    curvature_plot: CurvaturePlot
    curvature_dock: QDockWidget
    basis_2d: Basis2DPlot
    basis_2d_dock: QDockWidget

    def close(self) -> None:
        self.panel.set_playing(False)
        self.overlays.close()


def menu_named(window: Any, title: str) -> QMenu | None:
    for action in window.menuBar().actions():
        if action.text().replace("&", "") == title.replace("&", ""):
            return action.menu()
    return None


def install_overlay_ui(window: Any) -> OverlayUI:
    """Overlays, toggles, dock, parameter line and gallery for a :class:`MainWindow`."""
    overlays = install_overlays(window.doc, window.viewport)
    actions = overlay_actions(overlays, window)
    panel = ConstructionPanel(overlays, actions["construction"])
    dock = QDockWidget("Construction at t", window)
    dock.setObjectName("Construction at t")
    dock.setWidget(panel)
    window.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, dock)
    dock.hide()
    actions["construction"].toggled.connect(lambda on: dock.setVisible(True) if on else None)
    window.scene.hover_changed.connect(overlays.local_support.set_hovered)
    curvature_plot, curvature_dock = install_curvature_dock(window)
    basis_2d, basis_2d_dock = install_basis_2d_dock(window)
    for name, tab in (("curvature_plot", curvature_dock), ("basis_2d", basis_2d_dock)):
        toggle = tab.toggleViewAction()
        assert toggle is not None
        actions[name] = toggle
    gallery = QAction("&Examples…", window)
    gallery.setStatusTip("The lecture notes' examples: thumbnails, what each shows, which seed")
    ui = OverlayUI(overlays, actions, panel, dock, ParameterLine(window.basis_plot, overlays.construction),
                   gallery, curvature_plot, curvature_dock, basis_2d, basis_2d_dock)
    gallery.triggered.connect(lambda: show_gallery(window, ui))
    view, help_menu = menu_named(window, "View"), menu_named(window, "Help")
    if view is not None:
        view.addSeparator()
        for action in actions.values():
            view.addAction(action)
    if help_menu is not None:
        help_menu.insertAction(help_menu.actions()[0] if help_menu.actions() else None, gallery)
    return ui


def install_curvature_dock(window: Any) -> tuple[CurvaturePlot, QDockWidget]:
    """The Curvature graph as a tab beside the Basis functions dock (which stays in front)."""
    return install_tab_dock(window, "Curvature graph", CurvaturePlot(window.doc))


def install_tab_dock(window: Any, title: str, plot: Any) -> tuple[Any, QDockWidget]:
    """``plot`` (a widget with ``set_shown``) as a tab beside the Basis functions dock (which
    stays in front); it is told whenever its tab comes into or out of view."""
    dock = QDockWidget(title, window)
    dock.setObjectName(title)
    dock.setWidget(plot)
    window.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, dock)
    basis_dock = window.basis_plot.parentWidget()
    if isinstance(basis_dock, QDockWidget):
        window.tabifyDockWidget(basis_dock, dock)
        basis_dock.raise_()
        plot.set_shown(False)                    # behind the basis functions: no work per drag frame
    dock.visibilityChanged.connect(plot.set_shown)
    return plot, dock


def install_basis_2d_dock(window: Any) -> tuple[Basis2DPlot, QDockWidget]:
    """The 2-D basis of a surface point: hidden until asked for (View › 2-D basis, or an example
    that shows it), then a tab in front beside the Basis functions. It joins their tabs only
    when first shown, so a window that never shows it keeps the two tabs it had."""
    plot = Basis2DPlot(window.doc)
    dock = QDockWidget("2-D basis", window)
    dock.setObjectName("2-D basis")
    dock.setWidget(plot)
    window.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, dock)
    dock.hide()
    plot.set_shown(False)
    basis_dock = window.basis_plot.parentWidget()

    def shown(on: bool) -> None:
        if on and isinstance(basis_dock, QDockWidget) and dock not in window.tabifiedDockWidgets(basis_dock):
            window.tabifyDockWidget(basis_dock, dock)
            dock.show()
            dock.raise_()
        plot.set_shown(on)

    dock.visibilityChanged.connect(shown)
    return plot, dock


def show_gallery(window: Any, ui: OverlayUI) -> ExamplesGallery:
    gallery = ExamplesGallery(lambda path: open_example(window, ui, path), window)
    gallery.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    gallery.show()
    return gallery


def open_example(window: Any, ui: OverlayUI, path: Path) -> bool:
    """Open an example as a new, untitled design (the shipped file is never the save target),
    with the overlay that makes its point."""
    if not window.files.new(load_design(path)):
        return False
    name, fraction = EXAMPLE_OVERLAYS.get(path.name, (None, None))
    if path.name in EXAMPLE_POINTS and window.doc.ids():
        window.doc.select(window.doc.ids()[0], EXAMPLE_POINTS[path.name])
    if name is not None:
        if fraction is not None:
            ui.overlays.construction.set_fraction(fraction)
        if name == "basis_2d":                  # a tab, not an overlay: bring it to the front
            ui.basis_2d_dock.show()
            ui.basis_2d_dock.raise_()
        else:
            ui.actions[name].setChecked(True)
    return True
