"""What every object's view answers, written once: the scene adapter of one design object.

A view builds its meshes once and updates them in place: ``update(obj, moved)`` for a new value
(only the samples the ``moved`` points support, when known), ``update_display(obj)`` for a new
display setting (restyled, nothing evaluated unless the sampling density changed),
``set_selected(keys)`` for the highlighted points, ``set_highlighted(on)`` for a selected object
(a curve: a halo in the selection colour on its drawn mesh itself, so it follows every in-place
update for nothing, left out of the cheap frames of a dense curve; a surface: the selection
colour as its ambient colour, no extra actor). The scene picks the view class for an object
from :data:`app.scene.scene.VIEW_FOR` (napari maps layer types to visuals the same way).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.design.model import DesignObject

from . import style
from .quality import Detail, follow_detail, forget_detail


class ObjectView:
    """Base of :class:`~app.scene.curve_view.CurveView` and :class:`~app.scene.surface_view.SurfaceView`."""

    def __init__(self, plotter: Any, obj: DesignObject) -> None:
        self.plotter = plotter
        self.obj = obj
        self.selected: tuple[Any, ...] = ()
        self.highlighted = False
        self._moving = False
        self.actors: dict[str, Any] = {}
        self._detail = follow_detail(plotter, self.set_detail)
        follow_detail(plotter, self._detail_for_highlight)

    # -- what each kind draws its own way
    def update(self, obj: Any, moved: list[Any] | None = None) -> None:
        raise NotImplementedError

    def apply_display(self, obj: Any) -> None:
        raise NotImplementedError

    def set_selected(self, keys: tuple[Any, ...]) -> None:
        raise NotImplementedError

    def set_detail(self, detail: Detail) -> None:
        raise NotImplementedError

    def drawn_points(self) -> list[np.ndarray]:
        """The sample points of what is drawn (curve, tube axis, surface), for Fit."""
        raise NotImplementedError

    #: (the mesh drawn highlighted, the display flag that shows it, "halo" or "tint"), or None
    highlight: tuple[str, str, str] | None = None

    def _make_highlight(self) -> Any:
        """A wide line in the selection colour on the drawn mesh, pushed back in depth so the
        line is drawn over it."""
        assert self.highlight is not None
        actor = self.plotter.add_mesh(getattr(self, self.highlight[0]), color=style.SELECTED_COLOR,
                                      line_width=style.HIGHLIGHT_WIDTH, pickable=False, reset_camera=False,
                                      render=False)
        actor.GetMapper().SetRelativeCoincidentTopologyLineOffsetParameters(0.0, 200.0)
        return actor

    def _highlight_shown(self) -> bool:
        d = self.obj.display
        if not (self.highlighted and d.visible and (self.highlight is None or getattr(d, self.highlight[1]))):
            return False
        dense = self.highlight is not None and getattr(self, self.highlight[0]).n_points > style.HIGHLIGHT_MOVING_UP_TO
        return not (self._moving and dense)

    def _detail_for_highlight(self, detail: Detail) -> None:
        self._moving = detail.moving
        if "highlight" in self.actors:
            self.actors["highlight"].SetVisibility(self._highlight_shown())

    def set_highlighted(self, on: bool) -> None:
        """Show whether the object is selected (Rhino draws selected objects highlighted)."""
        self.highlighted = bool(on)
        if self.highlight is None:
            return
        if self.highlight[2] == "tint":
            surface = self.actors.get(self.highlight[0])
            if surface is not None:
                prop = surface.GetProperty()
                prop.SetAmbientColor(style.SELECTED_RGB if self.highlighted else prop.GetDiffuseColor())
            return
        actor = self.actors.get("highlight")
        if actor is None and on:
            actor = self.actors["highlight"] = self._make_highlight()
        if actor is not None:
            actor.SetVisibility(self._highlight_shown())

    # -- written once
    def update_display(self, obj: Any) -> None:
        """A display change: restyle; re-sample only when the sampling density changed."""
        if getattr(obj.display, "samples_per_span", None) != getattr(self.obj.display, "samples_per_span", None):
            self.update(obj)
            return
        self.obj = obj
        self.apply_display(obj)
        self.set_selected(self.selected)
        self.set_highlighted(self.highlighted)

    @property
    def pick_actor(self) -> Any:
        return self.actors["points"]

    def bounds_points(self) -> np.ndarray:
        """What Fit frames: the drawn samples, and the control points only where they are drawn
        (points or polygon / net shown), as Rhino's Zoom Extents frames what is visible."""
        d = self.obj.display
        parts = list(self.drawn_points())
        if d.show_points or getattr(d, "show_polygon", False) or getattr(d, "show_net", False) or not parts:
            parts.append(self.obj.points3d())
        return np.vstack(parts)

    def remove(self) -> None:
        """Take every actor this view owns off the plotter."""
        forget_detail(self.plotter, self.set_detail)
        forget_detail(self.plotter, self._detail_for_highlight)
        for actor in self.actors.values():
            self.plotter.remove_actor(actor, render=False)
        self.actors.clear()
