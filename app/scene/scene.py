"""The scene: one view per design object, keyed by the document's object ids."""
from __future__ import annotations

from typing import Any, Hashable

from core.design.model import CurveObject, Design, DesignObject, PointObject, SurfaceObject, TrimmedSurfaceObject

from . import style
from .curve_view import CurveView
from .object_view import ObjectView
from .point_view import PointView
from .surface_view import SurfaceView
from .trimmed_view import TrimmedSurfaceView

View = ObjectView
#: the view class that draws each kind of design object
VIEW_FOR: dict[type, type[ObjectView]] = {CurveObject: CurveView, SurfaceObject: SurfaceView,
                                          TrimmedSurfaceObject: TrimmedSurfaceView, PointObject: PointView}


class Scene:
    """Maps design objects to views on one plotter. Callers render; the scene never does."""

    def __init__(self, plotter: Any) -> None:
        self.plotter = plotter
        self.views: dict[Any, View] = {}          # keyed by the caller's ids (the document's object ids)
        plotter.set_background(style.BACKGROUND, top=style.BACKGROUND_TOP)

    def add(self, key: Hashable, obj: DesignObject) -> View:
        view = VIEW_FOR[type(obj)](self.plotter, obj)
        self.views[key] = view
        return view

    def update(self, key: Hashable, obj: DesignObject, moved: list[Any] | None = None) -> None:
        """Show the new value of an object; a change of kind replaces its view."""
        view = self.views.get(key)
        if view is None or type(view) is not VIEW_FOR[type(obj)]:
            self.remove(key)
            self.add(key, obj)
            return
        view.update(obj, moved)

    def update_display(self, key: Hashable, obj: DesignObject) -> None:
        """Show a new display setting of an object (its geometry is unchanged)."""
        view = self.views.get(key)
        if view is None:
            self.add(key, obj)
        else:
            view.update_display(obj)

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
