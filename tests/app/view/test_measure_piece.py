"""View › Measure › Curve Piece Length draws the piece of the curve it measures (the arc between
the two clicked parameters, highlighted), not the chord between the clicks; the number is the arc
length (scipy's quadrature of |C'(t)| as the oracle)."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from scipy.integrate import quad
from scipy.optimize import minimize_scalar

from app.view.measure_actions import PIECE
from core.geometry.points import pad3
from tests.app.conftest import screen_pos

pytestmark = pytest.mark.gui
EPS = np.finfo(float).eps


def _click(window, world: np.ndarray) -> None:  # type: ignore[no-untyped-def]
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     screen_pos(window, world))


def _drawn(actor) -> np.ndarray:  # type: ignore[no-untyped-def]
    from vtkmodules.util.numpy_support import vtk_to_numpy

    return vtk_to_numpy(actor.GetMapper().GetInput().GetPoints().GetData()).astype(float)


def test_the_piece_drawn_is_the_arc_between_the_clicks(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    curve = window.doc.object(object_id).curve
    lo, hi = curve.domain
    window.table.action("view.measure.piece").trigger()
    for share in (0.85, 0.15):                      # far apart: the chord is far from the curve
        _click(window, pad3(curve.evaluate([lo + share * (hi - lo)])[0]))
    picker = window.dragger.point_pick
    t0, t1 = sorted(p.param[0] for p in picker.picks)
    actor = picker.sketch.actors[PIECE]
    assert actor.GetVisibility()
    chord = picker.sketch.actors.get("pick-path")
    assert chord is None or not chord.GetVisibility()          # the straight line between the clicks is gone
    drawn = _drawn(actor)
    ends = pad3(curve.evaluate([t0, t1]))
    scale = float(np.max(np.abs(curve.control_points))) or 1.0
    # the drawn vertices are float32 in VTK: each coordinate within half an ulp of float32 at `scale`
    f32 = float(np.finfo(np.float32).eps) * scale
    assert np.allclose(drawn[[0, -1]], ends, atol=f32, rtol=0)
    # every vertex lies on the curve piece: its distance to the nearest point C(t), t in [t0, t1],
    # found by a bounded minimisation of |C(t) - P|^2, whose t is resolved to sqrt(eps)
    # (the function is flat to eps at its minimum), so the distance to about sqrt(eps) * scale
    bound = 8 * np.sqrt(EPS) * scale + 4 * f32
    for p in drawn:
        res = minimize_scalar(lambda t, p=p: float(np.sum((pad3(curve.evaluate([t]))[0] - p) ** 2)),
                              bounds=(t0, t1), method="bounded", options={"xatol": 1e-14 * (hi - lo)})
        assert np.sqrt(res.fun) <= bound, (p, np.sqrt(res.fun), bound)
    # the vertices are in order along the arc, and the polyline is as long as the arc up to the
    # inscribed-polygon deficit sum(kappa^2 l^3 / 24) <= kappa_max^2 L h^2 / 24
    speed = lambda t: float(np.linalg.norm(curve.derivatives([t], 1)[1, 0]))  # noqa: E731
    knots = np.unique(curve.knots)
    cuts = np.concatenate([[t0], knots[(knots > t0) & (knots < t1)], [t1]])
    arc = sum(quad(speed, a, b, epsabs=1e-13, epsrel=1e-13)[0] for a, b in zip(cuts[:-1], cuts[1:]))
    segments = np.linalg.norm(np.diff(drawn, axis=0), axis=1)
    ts = np.linspace(t0, t1, 2001)
    d = curve.derivatives(ts, 2)
    d1, d2 = pad3(d[1]), pad3(d[2])
    kappa = np.linalg.norm(np.cross(d1, d2), axis=1) / np.linalg.norm(d1, axis=1) ** 3
    deficit = float(np.max(kappa)) ** 2 * arc * float(np.max(segments)) ** 2 / 24
    polyline = float(np.sum(segments))
    assert polyline <= arc * (1 + 1e-9) + len(drawn) * f32
    assert arc - polyline <= 1.5 * deficit + len(drawn) * f32
    chord = float(np.linalg.norm(ends[1] - ends[0]))
    assert arc - chord > 100 * (arc - polyline)                   # what a chord would have been
    # and the number reported is that arc's length
    assert abs(window.view_control.measure.last - arc) < 1e-9 * arc


def test_the_next_measurement_takes_the_piece_away(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    curve = window.doc.object(object_id).curve
    lo, hi = curve.domain
    window.table.action("view.measure.piece").trigger()
    for share in (0.3, 0.6):
        _click(window, pad3(curve.evaluate([lo + share * (hi - lo)])[0]))
    picker = window.dragger.point_pick
    assert picker.sketch.actors[PIECE].GetVisibility()
    window.table.action("view.measure.distance").trigger()
    assert not picker.sketch.actors[PIECE].GetVisibility()
