"""The view's dispatcher: it owns the VTK interactor style and an ordered list of tools
(:mod:`app.interaction.tool`). On a left press the first active tool that claims it owns the
moves and the release; otherwise the camera gets them (it pans when :class:`Viewport`'s camera
mode says so, in 2-D mode), and a camera gesture that did not move is offered as a click. It
knows no gesture by kind: features contribute the tools (``Feature.tools``).
"""
from __future__ import annotations

from typing import Any, Callable

from PyQt6.QtGui import QUndoStack
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera

from app.model.document import Document
from app.scene import quick_press_fix
from app.scene.quality import RenderQuality

from .picking import PointPicker
from .tool import Tool, ToolContext, ToolSpec, ViewEvent

CLICK_PIXELS = 4.0


class ViewTools:
    """The tools of one view and the camera behind them; ``axis`` is the X / Y / Z lock."""

    def __init__(self, viewport: Any, doc: Document, undo: QUndoStack, pick_actors: Callable[[], dict[Any, int]],
                 notify: Callable[[str], None], hover: Callable[[int | None, Any], None]) -> None:
        self.viewport = viewport
        plotter = viewport.plotter
        self.style = vtkInteractorStyleTrackballCamera()
        # through pyvista, not on the VTK interactor: pyvista re-applies the style it knows after a
        # double click (chart toggling), which would drop these observers and revive VTK's keys
        quick_press_fix.install(plotter, self.style)
        # cheap frames while a button is down; the still frame after them through the view's
        # coalescing request, so that it is the frame the last move asked for too
        self.quality = RenderQuality(plotter, viewport.request_render)
        self.quality.watch_camera(self.style)
        self.picker = PointPicker(plotter, doc, pick_actors)
        self.context = ToolContext(doc, undo, plotter, self.picker.pick, self.quality, notify, hover,
                                   viewport.request_render)
        self.specs: list[ToolSpec] = []
        self.axis: int | None = None
        self.owner: Tool | None = None       # the tool of the gesture in progress
        self._camera: str | None = None      # "rotate" or "pan" while the camera has the gesture
        self._pressed: ViewEvent | None = None
        for event, handler in ((vtkCommand.LeftButtonPressEvent, self._press),
                               (vtkCommand.MouseMoveEvent, self._move),
                               (vtkCommand.LeftButtonReleaseEvent, self._release),
                               (vtkCommand.CharEvent, lambda o, e: None)):   # no VTK key bindings
            self.style.AddObserver(event, handler)

    # ------------------------------------------------------------------ the tools
    def add(self, spec: ToolSpec) -> None:
        """Take part from now on, before the tools of lower priority (ties: in the order added)."""
        self.specs.append(spec)
        self.specs.sort(key=lambda s: -s.priority)

    def active(self) -> list[Tool]:
        return [s.tool for s in self.specs if s.active()]

    def __getattr__(self, name: str) -> Tool:
        """A tool by its name (``view_tools.curve_drag``), for callers outside the view."""
        for spec in self.__dict__.get("specs", ()):
            if spec.tool.name == name:
                return spec.tool
        raise AttributeError(name)

    # ------------------------------------------------------------------ events
    def event(self) -> ViewEvent:
        iren = self.viewport.plotter.iren.interactor
        x, y = iren.GetEventPosition()
        return ViewEvent(x, y, bool(iren.GetShiftKey()), bool(iren.GetControlKey()), bool(iren.GetAltKey()),
                         self.axis, self.picker.pick)

    def _press(self, obj: Any, event: str) -> None:
        ev = self._pressed = self.event()
        self.owner = next((tool for tool in self.active() if tool.press(ev)), None)
        if self.owner is not None:
            return
        if self.viewport.camera_mode == "pan":
            self.style.FindPokedRenderer(int(ev.x), int(ev.y))
            self.style.StartPan()
            self._camera = "pan"
            return
        self._camera = "rotate"
        self.style.OnLeftButtonDown()

    def _move(self, obj: Any, event: str) -> None:
        if self.owner is not None:
            self.owner.move(self.event())
            return
        self.style.OnMouseMove()
        if self._camera is None and self.style.GetState() == 0:
            ev = self.event()
            for tool in self.active():
                tool.hover(ev)

    def _release(self, obj: Any, event: str) -> None:
        owner, self.owner = self.owner, None
        pressed, self._pressed = self._pressed, None
        if owner is not None:
            owner.release(self.event())
            self.context.end_snaps()
            return
        camera, self._camera = self._camera, None
        if camera == "pan":
            self.style.EndPan()
        else:
            self.style.OnLeftButtonUp()
        ev = self.event()
        if camera is not None and pressed is not None \
                and max(abs(pressed.x - ev.x), abs(pressed.y - ev.y)) <= CLICK_PIXELS:
            next((tool for tool in self.active() if tool.click(pressed)), None)

    def cancel(self) -> bool:
        """Escape: the gesture in progress put back, else a tool that waits stops; False when
        there was nothing to cancel (Escape is then the selection's)."""
        owner, self.owner = self.owner, None
        if owner is not None:
            owner.cancel()
            self.context.end_snaps()
            self.context.notify("Drag cancelled")
            return True
        return any(tool.cancel() for tool in self.active())

    def wheel(self, x: float, y: float, steps: int, shift: bool, alt: bool) -> bool:
        """A wheel notch at display (x, y) (from the window's Qt event filter: the Qt-to-VTK
        bridge passes neither the position nor the modifiers of wheel events): the owner of the
        gesture first, then the tools in order; False leaves it to the camera (zoom)."""
        ev = ViewEvent(x, y, shift, False, alt, self.axis, self.picker.pick)
        dragging = self.owner is not None
        tools = [self.owner] if self.owner is not None else []
        tools += [tool for tool in self.active() if tool is not self.owner]
        return any(tool.wheel(ev, steps, dragging) for tool in tools)


def install(viewport: Any, doc: Document, undo: QUndoStack, pick_actors: Callable[[], dict[Any, int]],
            notify: Callable[[str], None], hover: Callable[[int | None, Any], None]) -> ViewTools:
    """The dispatcher of ``viewport``'s view, its style installed, with no tools yet (the window
    adds the features' ``tools``)."""
    return ViewTools(viewport, doc, undo, pick_actors, notify, hover)
