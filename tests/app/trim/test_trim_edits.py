"""Surface > Trim with Curve, Split by Curve, Untrim and Curve > Project onto Surface, Duplicate
Edge on the document: one undo step each, undone exactly, refused with a notice and nothing
changed when the selection does not fit."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtGui import QUndoStack

from app.model.document import Document
from app.trim.edits import TrimEdits
from core.construct.conics import circle
from core.design.model import CurveObject, Design, SurfaceObject, TrimmedSurfaceObject
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.trim.area import trimmed_area
from core.trim.model import TrimmedSurface, domain_loop

pytestmark = pytest.mark.gui

DOWN = np.array([0.0, 0.0, -1.0])


def bump() -> BSplineSurface:
    g = np.meshgrid(np.linspace(0, 3, 4), np.linspace(0, 3, 4), indexing="ij")
    z = np.array([[0, 0, 0, 0], [0, 2, 1, 0], [0, 1, 2, 0], [0, 0, 0, 0]], float)
    return BSplineSurface(np.stack([g[0], g[1], z], -1), (3, 3))


def ring(height: float = 5.0) -> BSplineCurve:
    c = circle(0.6, (1.5, 1.5))
    return BSplineCurve(np.column_stack([c.control_points, np.full(9, height)]), 2, knots=c.knots, weights=c.weights)


@pytest.fixture
def setup(qtbot):  # type: ignore[no-untyped-def]
    doc = Document(Design((SurfaceObject("bump", bump()), CurveObject("ring", ring()))))
    undo, notices = QUndoStack(), []
    edits = TrimEdits(doc, undo, notices.append, lambda: DOWN)
    surface_id, curve_id = doc.ids()
    doc.select_objects([surface_id, curve_id], current=surface_id)
    return doc, undo, edits, notices, surface_id


def whole_area() -> float:
    s = bump()
    return trimmed_area(TrimmedSurface(s, domain_loop(s)))


def test_trim_with_curve_cuts_a_hole_in_one_undo_step(setup) -> None:  # type: ignore[no-untyped-def]
    doc, undo, edits, notices, surface_id = setup
    before = doc.object(surface_id)
    edits.trim()
    obj = doc.object(surface_id)
    assert notices == [] and undo.count() == 1 and isinstance(obj, TrimmedSurfaceObject) and len(obj.inner) == 1
    # the hole is the circle of radius 0.6 seen from above: 0.2 of the 3-wide domain
    hole = obj.inner[0].curves[0].evaluate(np.linspace(*obj.inner[0].curves[0].domain, 50))
    np.testing.assert_allclose(np.hypot(hole[:, 0] - 0.5, hole[:, 1] - 0.5), 0.2, atol=1e-4 * 3)
    assert trimmed_area(obj.trimmed) < whole_area()
    undo.undo()
    assert doc.object(surface_id) == before


def test_split_gives_two_pieces_whose_areas_make_the_whole(setup) -> None:  # type: ignore[no-untyped-def]
    doc, undo, edits, notices, surface_id = setup
    edits.split()
    assert notices == [] and undo.count() == 1 and len(doc.ids()) == 3
    pieces = [o for o in doc.design().objects if isinstance(o, TrimmedSurfaceObject)]
    assert len(pieces) == 2
    # the two loops are the same pcurve turned both ways: the areas add up to the whole to its quadrature
    assert sum(trimmed_area(p.trimmed) for p in pieces) == pytest.approx(whole_area(), rel=1e-10)
    undo.undo()
    assert len(doc.ids()) == 2 and not isinstance(doc.object(surface_id), TrimmedSurfaceObject)


def test_untrim_the_last_hole_then_all(setup) -> None:  # type: ignore[no-untyped-def]
    doc, undo, edits, notices, surface_id = setup
    edits.trim()
    edits.untrim(every_loop=False)
    obj = doc.object(surface_id)
    assert isinstance(obj, TrimmedSurfaceObject) and obj.inner == ()
    edits.untrim(every_loop=False)
    assert "no hole" in notices[-1] and undo.count() == 2
    edits.untrim(every_loop=True)
    assert type(doc.object(surface_id)) is SurfaceObject and undo.count() == 3


def test_project_and_duplicate_edge_add_curves_on_the_surface(setup) -> None:  # type: ignore[no-untyped-def]
    doc, undo, edits, notices, surface_id = setup
    edits.project()
    projected = doc.design().objects[-1]
    assert isinstance(projected, CurveObject) and projected.name == "ring on bump"
    pts = projected.curve.evaluate(np.linspace(0, 1, 40))
    # on the surface: each point is its own projection along the view
    from core.trim.project import project_points

    uv = project_points(bump(), pts, DOWN)
    np.testing.assert_allclose(bump().evaluate(uv[:, 0], uv[:, 1])[np.arange(40), np.arange(40)], pts,
                               atol=2e-4 * 3 * np.sqrt(3))
    doc.select_objects([surface_id, doc.ids()[1]], current=surface_id)
    edits.trim()
    assert isinstance(doc.object(surface_id), TrimmedSurfaceObject), notices
    doc.select(surface_id)
    count = len(doc.ids())
    edits.duplicate_edges()
    assert len(doc.ids()) == count + 5 and undo.count() == 3           # 4 outer edges and the hole: one step
    undo.undo()
    assert len(doc.ids()) == count


def test_a_selection_without_a_curve_is_refused_with_a_notice(setup) -> None:  # type: ignore[no-untyped-def]
    doc, undo, edits, notices, surface_id = setup
    doc.select(surface_id)
    doc.select_objects([surface_id], current=surface_id)
    edits.trim()
    assert undo.count() == 0 and "Select a surface and a closed curve" in notices[-1]
    edits.duplicate_edges()
    assert "Select a trimmed surface" in notices[-1]
