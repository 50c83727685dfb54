"""The rational view of a curve whose weights are all 1 (issue 26: drawn without evaluating the
curve twice) and of one whose weights are all equal but not 1 (still rational in its view:
C^w = w (C, 1)), both against scipy's B-spline of the homogeneous points."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve


@pytest.mark.parametrize("weight", [1.0, 2.5])
def test_rational_view_of_equal_weights(window, weight: float) -> None:  # type: ignore[no-untyped-def]
    pts = np.array([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1], [7, 3.0]])
    curve = BSplineCurve(pts, 3, weights=np.full(len(pts), weight))
    window.load_design(Design((CurveObject("plain", curve),)))
    window.doc.select(window.doc.ids()[0])
    window.table.action("view.rational_view").trigger()
    view = window.overlay_ui.overlays.rational_view
    assert view.actors
    w = curve.wrapped_weights
    oracle = BSpline(curve.knots, np.column_stack([curve.wrapped_control_points[:, :2] * w[:, None], w]),
                     curve.degree)(view.params)
    np.testing.assert_allclose(np.asarray(view.meshes["lifted"].points), oracle, atol=1e-12)
    image = np.asarray(view.meshes["image"].points)
    np.testing.assert_allclose(image[:, :2], BSpline(curve.knots, pts, 3)(view.params), atol=1e-12)
    np.testing.assert_array_equal(image[:, 2], 1.0)
    cone = np.asarray(view.meshes["cone"].points)[1:]
    np.testing.assert_allclose(cone[:, :2] / cone[:, 2:], image[:, :2], atol=1e-12)      # rays through both
    assert np.all(np.linalg.norm(cone, axis=1) >= np.linalg.norm(oracle, axis=1) - 1e-12)
