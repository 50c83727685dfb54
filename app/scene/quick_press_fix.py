"""Keep our interactor style through quick second clicks (pyvista's chart double-click toggle).

The defect: a left press within 0.8 s and ~6 px of the previous left press made every later
mouse gesture bypass the editor's interactor style. The cause is neither VTK nor pyvistaqt but
pyvista's ``RenderWindowInteractor`` (pyvista 0.49, ``plotting/render_window_interactor.py``):

* ``__init__`` registers ``track_click_position(self._toggle_chart_interaction, side='left',
  double=True, viewport=True)``: an observer of ``LeftButtonPressEvent`` on the vtk interactor
  (``_click_event``) that calls its callback when two presses come within ``_MAX_CLICK_DELAY =
  0.8`` s and ``_MAX_CLICK_DELTA = 40`` (squared pixels) of each other.
* ``_toggle_chart_interaction`` -> ``_set_context_style(None)`` -> ``update_style()``, which is
  ``self.interactor.SetInteractorStyle(self.style)``: pyvista re-applies *its own* style (the
  default ``InteractorStyleTrackballCamera`` wrapper), silently replacing any style set directly
  with ``iren.interactor.SetInteractorStyle(...)``.

So the second press is swallowed (our style's callback is removed while the press is being
dispatched) and, from then on, pyvista's style gets every event; once it grabs the focus on a
press, even priority observers on the interactor stop seeing MouseMove/LeftButtonRelease.

``install`` removes pyvista's left-click tracking (the chart toggle is its only user here: the
editor has no pyvista charts) and, given our style, registers it as pyvista's style, so that any
other pyvista path that calls ``update_style()`` re-applies ours rather than its own.
"""
from __future__ import annotations

from typing import Any


def install(plotter: Any, style: Any = None) -> None:
    """Make quick second presses safe on a pyvista(qt) plotter; set ``style`` as its style.

    Call once after creating the plotter; pass the interactor style that should handle the
    mouse instead of calling ``plotter.iren.interactor.SetInteractorStyle(style)`` yourself.
    Note that ``untrack_click_position('left')`` also drops pyvista's other left-press
    observers registered through ``iren.add_observer`` (left-click picking helpers).
    """
    iren = plotter.iren
    iren.untrack_click_position(side="left")
    if style is not None:
        iren.style = style          # pyvista's own record, and SetInteractorStyle(style)
