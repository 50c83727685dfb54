"""The scene: one view per design object, keyed by the document's object ids."""
from __future__ import annotations

from typing import Any, Hashable

from core.design.model import CurveObject, Design, DesignObject, SurfaceObject

from . import style
from .curve_view import CurveView
from .surface_view import SurfaceView

View = CurveView | SurfaceView


class Scene:
    """Maps design objects to views on one plotter. Callers render; the scene never does."""

    def __init__(self, plotter: Any) -> None:
        self.plotter = plotter
        self.views: dict[Any, View] = {}          # keyed by the caller's ids (the document's object ids)
        plotter.set_background(style.BACKGROUND, top=style.BACKGROUND_TOP)

    def add(self, key: Hashable, obj: DesignObject) -> View:
        view: View = CurveView(self.plotter, obj) if isinstance(obj, CurveObject) else SurfaceView(self.plotter, obj)
        self.views[key] = view
        return view

    def update(self, key: Hashable, obj: DesignObject, moved: list[Any] | None = None) -> None:
        """Show the new value of an object; a change of kind replaces its view."""
        view = self.views.get(key)
        same_kind = (isinstance(view, CurveView) and isinstance(obj, CurveObject)) or \
                    (isinstance(view, SurfaceView) and isinstance(obj, SurfaceObject))
        if view is None or not same_kind:
            self.remove(key)
            self.add(key, obj)
            return
        view.update(obj, moved)  # type: ignore[arg-type]

    def remove(self, key: Hashable) -> None:
        view = self.views.pop(key, None)
        if view is not None:
            view.remove()

    def clear(self) -> None:
        for key in list(self.views):
            self.remove(key)

    def show_design(self, design: Design) -> None:
        self.clear()
        for i, obj in enumerate(design.objects):
            self.add(i, obj)
