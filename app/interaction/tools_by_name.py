"""The view's tools by name, for callers outside the view: tests, the profiler and the benchmarks
(``window.dragger.curve_drag.grab``, ``window.dragger.quality``). It also keeps the few names the
single point dragger had before the tools (``drag``, ``change_weight``, ``cancel_drag``), so the
real-mouse tests and benchmarks written against it read the same."""
from __future__ import annotations

from typing import Any

from .tool import Tool


class ToolsByName:
    def __init__(self, view_tools: Any) -> None:
        self._view_tools = view_tools

    def __getattr__(self, name: str) -> Any:
        return getattr(self._view_tools, name)       # a tool by its name, or the dispatcher's own

    def tools(self) -> list[Tool]:
        """Every tool of the view, active or not, in the order they are asked."""
        return [spec.tool for spec in self._view_tools.specs]

    @property
    def drag(self) -> Any:
        """The control-point drag in progress (plain or proportional), if any."""
        grabs = (getattr(t, "drag", None) for t in self.tools() if t.name in ("point_drag", "proportional"))
        return next((grab for grab in grabs if grab is not None), None)

    def change_weight(self, object_id: int, key: Any, factor: float) -> None:
        """Shift+wheel's edit: the weight of one point times ``factor``."""
        self._view_tools.point_drag.change_weight(object_id, key, factor)

    def cancel_drag(self) -> bool:
        return bool(self._view_tools.cancel())
