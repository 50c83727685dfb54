"""The mathematics overlays as a feature of the editor context: their View menu
toggles, the "Construction at t" dock (shown when the construction is switched on), the
parameter line in the basis plot, the Curvature graph and the 2-D basis of a surface point
(tabs beside the Basis functions), and the local support following the hovered point.
``reset()`` (a new document) switches every overlay off and lets the comb fit its scale again,
so nothing carries over from one design to the next."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, TypeVar

from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import QDockWidget

from app.actions import ActionSpec
from app.editor import DockSpec, EditorContext, Feature, make_dock
from app.panels.deferred import AfterFirstFrame, Later
from app.panels.lazy_redraw import LazyRedraw
from app.scene.overlays import Overlays, install_overlays

from .construction_panel import ConstructionPanel, overlay_actions
from .dock_room import DockRoom

if TYPE_CHECKING:                   # pyqtgraph's plots: built after the first frame
    from app.panels.basis_plot import BasisPlot

    from .basis_2d import Basis2DPlot
    from .curvature_plot import CurvaturePlot
    from .parameter_line import ParameterLine

P = TypeVar("P", bound=LazyRedraw)               # a tab's plot (curvature graph, 2-D basis)
BASIS_DOCK = "Basis functions"
TIPS = {
    "construction": "The de Boor (or de Casteljau) triangle of the selected curve at a parameter t",
    "comb": "Curvature comb: teeth scale × κ(t) along the normal, with their envelope",
    "strong_hull": "The convex hull of each span's p + 1 control points",
    "knot_labels": "Each breakpoint labelled with its multiplicity and continuity",
    "local_support": "The part of the curve or surface the selected (or hovered) point moves",
    "rational_view": "A planar NURBS curve as the projection of its homogeneous B-spline",
    "curvature_plot": "The curvature graph κ(t) of the selected curve, beside the basis functions",
    "basis_2d": "The 2-D basis function of the selected surface point, beside the basis functions",
}


@dataclass
class OverlayUI:
    overlays: Overlays
    actions: dict[str, QAction]
    panel: ConstructionPanel
    dock: QDockWidget
    curvature_later: "Later[CurvaturePlot]"
    curvature_dock: QDockWidget
    basis_2d_later: "Later[Basis2DPlot]"
    basis_2d_dock: QDockWidget
    lines: list["ParameterLine"] = field(default_factory=list)   # the parameter line, once the plot is made

    @property
    def curvature_plot(self) -> "CurvaturePlot":
        return self.curvature_later.get()

    @property
    def basis_2d(self) -> "Basis2DPlot":
        return self.basis_2d_later.get()

    def show(self, name: str, fraction: float | None = None) -> None:
        """Switch on the overlay ``name`` (the construction at ``fraction`` of the domain), or
        bring the 2-D basis tab to the front."""
        if fraction is not None:
            self.overlays.construction.set_fraction(fraction)
        if name == "basis_2d":
            self.basis_2d_dock.show()
            self.basis_2d_dock.raise_()
        else:
            self.actions[name].setChecked(True)

    def reset(self) -> None:
        """A new document: every overlay off, the comb's scale fitted afresh when next shown."""
        for name, action in self.actions.items():
            if name not in ("curvature_plot", "basis_2d"):
                action.setChecked(False)
        self.overlays.comb.forget_scale()

    def close(self) -> None:
        self.panel.set_playing(False)
        self.overlays.close()


def follow_basis_2d(dock: QDockWidget) -> None:
    """The 2-D basis waits, a hidden tab of the Basis functions (a hidden dock shows no tab), until
    asked for (View › 2-D basis, or an example that shows it); then its tab comes to the front.
    Tabbed from the start, it never stands beside the basis plot, which widened the window by its
    size hint."""
    toggle = dock.toggleViewAction()
    assert toggle is not None
    # asked for: its tab comes to the front once the tab bar has it (the next turn of the loop)
    toggle.toggled.connect(lambda on: QTimer.singleShot(0, dock.raise_) if on else None)


def follow_dock(plot: P, later: Later) -> P:
    """A tab's plot redraws only while its dock can be seen (no work per drag frame behind the
    basis functions); made after the first frame, it starts from the dock's state then."""
    dock = later.dock
    plot.set_shown(later.seen)
    plot.schedule()
    dock.visibilityChanged.connect(plot.set_shown)
    return plot


def make_curvature_plot(ctx: EditorContext, later: Later) -> "CurvaturePlot":
    from .curvature_plot import CurvaturePlot

    return follow_dock(CurvaturePlot(ctx.doc), later)


def make_basis_2d(ctx: EditorContext, later: Later) -> "Basis2DPlot":
    from .basis_2d import Basis2DPlot

    return follow_dock(Basis2DPlot(ctx.doc), later)


def build(ctx: EditorContext, basis_plot: "Later[BasisPlot]",
          after_first_frame: AfterFirstFrame) -> tuple[Feature, OverlayUI]:
    overlays = install_overlays(ctx.doc, ctx.viewport)
    actions = overlay_actions(overlays, ctx.parent)
    panel = ConstructionPanel(overlays, actions["construction"])
    ctx.scene.hover_changed.connect(overlays.local_support.set_hovered)
    dock = make_dock(ctx.parent, "Construction at t", panel)
    curvature_dock = make_dock(ctx.parent, "Curvature graph")
    basis_2d_dock = make_dock(ctx.parent, "2-D basis")
    curvature: Later[CurvaturePlot] = after_first_frame.add(
        Later(curvature_dock, lambda: make_curvature_plot(ctx, curvature)))
    basis_2d: Later[Basis2DPlot] = after_first_frame.add(Later(basis_2d_dock, lambda: make_basis_2d(ctx, basis_2d)))
    actions["construction"].toggled.connect(lambda on: dock.setVisible(True) if on else None)
    panel.room = DockRoom(ctx.parent, dock, panel.scroller)      # tall enough for its text when shown
    follow_basis_2d(basis_2d_dock)
    for key, tab in (("curvature_plot", curvature_dock), ("basis_2d", basis_2d_dock)):
        toggle = tab.toggleViewAction()
        assert toggle is not None
        actions[key] = toggle
    ui = OverlayUI(overlays, actions, panel, dock, curvature, curvature_dock, basis_2d, basis_2d_dock)

    def line_in(plot: "BasisPlot") -> None:
        from .parameter_line import ParameterLine

        ui.lines.append(ParameterLine(plot, overlays.construction))

    basis_plot.then(line_in)
    specs = [ActionSpec(f"view.{key}", "View", action.text(), qaction=action, tip=TIPS[key], enabled_when=None,
                        section="overlays" if key in TIPS and key not in ("curvature_plot", "basis_2d") else "tabs")
             for key, action in actions.items()]
    docks = [DockSpec(dock, Qt.DockWidgetArea.RightDockWidgetArea, hidden=True),
             DockSpec(curvature_dock, Qt.DockWidgetArea.BottomDockWidgetArea, tab_with=BASIS_DOCK),
             DockSpec(basis_2d_dock, Qt.DockWidgetArea.BottomDockWidgetArea, hidden=True, tab_with=BASIS_DOCK)]
    return Feature(actions=specs, docks=docks, reset=ui.reset, close=ui.close), ui
