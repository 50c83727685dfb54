"""The 2-D basis tab and the hovered local support: the image is the outer product of core's
1-D basis values (the rational form when the weights differ), non-zero exactly on the point's
support rectangle; it follows the selection and geometry edits, not drags; the local support
follows the hovered point while none is selected; the seed's row example opens with the tab."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint
from PyQt6.QtTest import QTest

from core.design.model import Design, SurfaceObject, with_point
from core.design.seed_examples import BASIS_ROW
from core.geometry.basis import basis_functions
from core.geometry.surface import BSplineSurface
from tests.app.conftest import EXAMPLES, save_grab, screen_pos


def net(nu: int = 6, nv: int = 5) -> np.ndarray:
    u, v = np.meshgrid(np.arange(float(nu)), np.arange(float(nv)), indexing="ij")
    return np.stack([u, v, 0.3 * np.sin(u) * np.cos(v)], axis=2)


def show_tab(window, qtbot):  # type: ignore[no-untyped-def]
    """View › 2-D basis, as a user: the tab joins the Basis functions' tabs, in front."""
    from tests.app.conftest import menu_actions

    ui = window.overlay_ui
    assert ui.actions["basis_2d"] in menu_actions(window, "View")
    assert not ui.basis_2d_dock.isVisible()                    # hidden until asked for
    ui.actions["basis_2d"].trigger()
    qtbot.waitUntil(lambda: ui.basis_2d.shown)
    assert ui.basis_2d_dock in window.tabifiedDockWidgets(window.basis_plot.parentWidget())
    return ui.basis_2d


def select(window, qtbot, plot, key) -> None:  # type: ignore[no-untyped-def]
    window.doc.select(window.doc.selected_id, key)
    qtbot.waitUntil(lambda: plot.key == key and not plot._pending)


def test_image_is_the_outer_product_of_core_basis_values(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    surface = BSplineSurface(net(), (3, 2))
    window.load_design(Design((SurfaceObject("s", surface),)))
    plot = show_tab(window, qtbot)
    select(window, qtbot, plot, (2, 1))
    (tu, tv), (p, q) = surface.knots, surface.degree
    bu, bv = basis_functions(tu, p, plot.u).toarray(), basis_functions(tv, q, plot.v).toarray()
    np.testing.assert_allclose(plot.values, np.outer(bu[:, 2], bv[:, 1]), atol=1e-14)
    np.testing.assert_array_equal(plot.image.image, plot.values)
    assert plot.values.shape == (100, 100) and plot.values.max() > 0.1
    # non-zero exactly on [u_2, u_6) x [v_1, v_4)
    inside = ((plot.u >= tu[2]) & (plot.u < tu[6]))[:, None] & ((plot.v >= tv[1]) & (plot.v < tv[4]))[None, :]
    np.testing.assert_array_equal(plot.values > 0, inside)
    marks_x, marks_y = plot.knot_marks.getData()
    assert set(np.unique(tu)) <= set(marks_x) and set(np.unique(tv)) <= set(marks_y)


def test_rational_image_is_r_ij(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    weights = np.ones((6, 5))
    weights[3, 2], weights[2, 2] = 4.0, 0.3
    surface = BSplineSurface(net(), 3, weights=weights)
    window.load_design(Design((SurfaceObject("s", surface),)))
    plot = show_tab(window, qtbot)
    select(window, qtbot, plot, (3, 2))
    (tu, tv), (p, q) = surface.knots, surface.degree
    bu, bv = basis_functions(tu, p, plot.u).toarray(), basis_functions(tv, q, plot.v).toarray()
    expected = 4.0 * np.outer(bu[:, 3], bv[:, 2]) / (bu @ weights @ bv.T)
    np.testing.assert_allclose(plot.values, expected, atol=1e-14)
    assert not np.allclose(plot.values, np.outer(bu[:, 3], bv[:, 2]))
    assert plot.caption.text().startswith("R3,2")


def test_follows_selection_and_edits_not_drags(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design((SurfaceObject("s", BSplineSurface(net(), 2)),)))
    plot = show_tab(window, qtbot)
    object_id = window.doc.selected_id
    select(window, qtbot, plot, (1, 1))
    first, count = plot.values.copy(), plot.redraws
    moved = with_point(window.doc.object(object_id), (4, 4), [9.0, 9.0, 3.0])
    window.doc.set_object(object_id, moved)                     # a drag frame: points_moved only
    qtbot.wait(10)
    assert plot.redraws == count
    select(window, qtbot, plot, (4, 3))
    assert plot.redraws == count + 1 and not np.array_equal(plot.values, first)
    surface = window.doc.object(object_id).surface
    window.doc.set_object(object_id, SurfaceObject("s", surface.with_degree((3, 2))))   # a geometry edit
    qtbot.waitUntil(lambda: plot.redraws == count + 2)
    window.doc.select(object_id, None)
    qtbot.waitUntil(lambda: plot.key is None)
    assert plot.values.size == 0 and "select a point" in plot.caption.text()


def test_local_support_follows_the_hovered_point_without_a_selection(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    support = window.overlay_ui.overlays.local_support
    support.set_enabled(True)
    object_id = window.doc.selected_id
    window.doc.select(object_id, None)
    assert not support.actors
    curve = window.doc.object(object_id).curve
    QTest.mouseMove(window.plotter, screen_pos(window, curve.control_points[5]))
    assert window.scene.hovered == (object_id, 5)
    t, p = curve.knots, curve.degree
    assert support.actors and support.intervals == [(max(t[5], curve.domain[0]), min(t[5 + p + 1], curve.domain[1]))]
    window.doc.select(object_id, 1)                             # a selected point wins over the hover
    assert support.intervals[0][0] == curve.domain[0]
    window.doc.select(object_id, None)
    assert support.intervals[0][0] == t[5]
    QTest.mouseMove(window.plotter, QPoint(5, 5))
    assert window.scene.hovered is None and not support.actors


def test_row_example_opens_with_the_tab_in_front(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    assert window.examples.open_example(EXAMPLES / "basis-2d-row.json")
    plot = window.overlay_ui.basis_2d
    qtbot.waitUntil(lambda: plot.shown and plot.key == (BASIS_ROW, 2))    # opens on p2,2
    assert plot.values.max() > 0 and save_grab(window, "basis-2d-row").exists()
    assert window.overlay_ui.basis_2d_dock in window.tabifiedDockWidgets(window.basis_plot.parentWidget())
    surface = window.doc.object(window.doc.selected_id).surface
    tu = surface.knots[0]
    for j in range(surface.control_net.shape[1]):
        select(window, qtbot, plot, (BASIS_ROW, j))
        # along the row the u factor is N_2,3(u) for every j: zero outside [u_2, u_6)
        outside = (plot.u < tu[BASIS_ROW]) | (plot.u >= tu[BASIS_ROW + 4])
        assert np.all(plot.values[outside] == 0) and plot.values[~outside].max() > 0
