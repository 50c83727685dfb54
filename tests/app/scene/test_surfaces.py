"""Surfaces and tubes in the editor: adding, dragging net points, per-direction panels, net
rows and columns, seams, exact quadrics, colour modes (screenshots kept as artifacts)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from PyQt6.QtCore import QPoint

from core.construct.conics import flat_grid
from core.design.model import SurfaceDisplay, SurfaceObject
from tests.app.conftest import drag, save_grab, screen_pos


def _add(window, kind: str):  # type: ignore[no-untyped-def]
    window.edits.add_object(kind)
    object_id = window.doc.selected_id
    return object_id, window.doc.object(object_id), window.scene.views[object_id]


def _only(window, obj) -> int:  # type: ignore[no-untyped-def]
    window.load_design(type(window.doc.design())((obj,)))
    window.set_view("top")
    window.plotter.render()
    return window.doc.ids()[0]


@pytest.mark.parametrize("kind", ["Flat grid surface", "Bézier patch", "Rational cylinder", "Rational sphere",
                                  "Torus (closed × closed)"])
def test_add_each_surface_kind(window, kind: str) -> None:  # type: ignore[no-untyped-def]
    object_id, obj, view = _add(window, kind)
    assert isinstance(obj, SurfaceObject) and view.surface_mesh.n_points > 100
    assert window.properties_widget() is window.surface_properties
    assert window.undo.undoText() == f"Add {kind.lower()}"
    save_grab(window, "add-" + kind.split(" ")[0].lower())
    window.undo.undo()
    assert object_id not in window.scene.views


def test_add_dialog_builds_a_grid_of_the_chosen_size(window, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    from app.panels.add_dialog import AddDialog

    def accept(self):  # type: ignore[no-untyped-def]
        self.kind.setCurrentText("Flat grid surface")
        self.nu.setValue(5)
        self.nv.setValue(7)
        self.p.setValue(2)
        self.q.setValue(4)
        return AddDialog.DialogCode.Accepted

    monkeypatch.setattr(AddDialog, "exec", accept)
    window.objects_panel.add_button.click()
    surface = window.doc.selected_object().surface
    assert surface.control_net.shape[:2] == (5, 7) and surface.degree == (2, 4)


def test_dragging_a_net_point_changes_the_surface_locally(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _only(window, SurfaceObject("grid", flat_grid(10, 10, (3, 3), 6.0)))
    view = window.scene.views[object_id]
    before_obj = window.doc.object(object_id)
    before = np.array(view.surface_mesh.points)
    start = screen_pos(window, before_obj.surface.control_net[2, 2])
    drag(window, start, start + QPoint(0, -50))
    after_obj = window.doc.object(object_id)
    assert window.doc.selected_point == (2, 2) and window.undo.undoText() == "Move point (2, 2)"
    moved = after_obj.surface.control_net[2, 2] - before_obj.surface.control_net[2, 2]
    assert moved[1] > 0.3
    after = np.array(view.surface_mesh.points)
    changed = np.linalg.norm(after - before, axis=1) > 1e-12
    assert 0 < changed.sum() < 0.5 * len(changed)              # local support: spans 2..5 of 7 per direction
    u, v = view.params
    np.testing.assert_allclose(after, after_obj.surface.evaluate(u, v).reshape(-1, 3), atol=1e-9)
    assert view.actors["selection"].GetVisibility()             # its row and column are highlighted
    save_grab(window, "surface-drag")
    window.undo.undo()
    np.testing.assert_allclose(np.array(view.surface_mesh.points), before, atol=1e-12)
    window.undo.redo()
    assert window.doc.object(object_id) == after_obj


def test_per_direction_panel_edits(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _only(window, SurfaceObject("grid", flat_grid(6, 5, (3, 3))))
    panel = window.surface_properties
    u_editor, v_editor = panel.directions
    u_editor.degree.setValue(2)
    assert window.doc.object(object_id).surface.degree == (2, 3)
    v_editor.mode.setCurrentText("closed")
    assert window.doc.object(object_id).surface.mode == ("clamped", "closed")
    design = window.doc.design()
    v_editor.degree.setValue(5)                                   # 5 columns allow degree <= 4
    assert window.doc.design() == design and "Degree 5 in v needs at least 6" in panel.error.text()
    before = window.doc.object(object_id).surface
    u_editor.ruler.insert_requested.emit(0.3)
    after = window.doc.object(object_id).surface
    assert after.control_net.shape == (7, 5, 3)
    grid = np.linspace(0, 1, 11)
    np.testing.assert_allclose(after.evaluate(grid, grid), before.evaluate(grid, grid), atol=1e-12)
    index = int(np.flatnonzero(after.knots[0] == 0.3)[0])
    u_editor.ruler.remove_requested.emit(index)                 # removable: back to the same shape
    assert window.doc.object(object_id).surface.control_net.shape == (6, 5, 3)
    np.testing.assert_allclose(window.doc.object(object_id).surface.evaluate(grid, grid),
                               before.evaluate(grid, grid), atol=1e-12)
    while window.undo.canUndo():
        window.undo.undo()
    assert window.doc.object(object_id).surface == flat_grid(6, 5, (3, 3))


def test_net_rows_columns_table_and_weights(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _only(window, SurfaceObject("grid", flat_grid(4, 5, (3, 2))))
    panel = window.surface_properties
    window.doc.select(object_id, (1, 2))
    panel.line_buttons["insert_column"].click()
    assert window.doc.object(object_id).surface.control_net.shape[:2] == (4, 6)
    panel.line_buttons["delete_row"].click()                        # 4 rows, degree 3 in u: refused
    assert window.doc.object(object_id).surface.control_net.shape[:2] == (4, 6)
    assert "degree 3 in u needs at least 4 rows" in panel.error.text()
    panel.table.item(1 * 6 + 2, 2).setText("1.5")
    assert window.doc.object(object_id).surface.control_net[1, 2, 2] == 1.5
    panel.table.item(1 * 6 + 2, 3).setText("0")
    assert window.doc.object(object_id).surface.weights[1, 2] == 1.0 and "> 0" in panel.error.text()
    window.doc.select(object_id, (2, 3))
    panel.weight.spin.setValue(3.0)
    surface = window.doc.object(object_id).surface
    assert surface.weights[2, 3] == 3.0 and surface.is_rational


def test_closed_by_open_surface_is_closed_in_u_only(window) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(1)
    net = flat_grid(6, 6).control_net + rng.normal(scale=0.3, size=(6, 6, 3))
    from core import BSplineSurface

    object_id = _only(window, SurfaceObject("tube", BSplineSurface(net, 3, mode=("closed", "open"))))
    view = window.scene.views[object_id]
    u, v = view.params
    grid = np.array(view.surface_mesh.points).reshape(len(u), len(v), 3)
    np.testing.assert_allclose(grid[0], grid[-1], atol=1e-12)          # seam in u: first row = last row
    assert np.linalg.norm(grid[:, 0] - grid[:, -1], axis=1).min() > 1e-3  # v stays open
    save_grab(window, "closed-by-open")


def test_cylinder_lies_on_its_cylinder(window) -> None:  # type: ignore[no-untyped-def]
    object_id, obj, view = _add(window, "Rational cylinder")
    net = obj.surface.control_net[..., :2].reshape(-1, 2)
    centre = 0.5 * (net.min(axis=0) + net.max(axis=0))                # the square net's centre = the axis
    pts = np.array(view.surface_mesh.points)
    np.testing.assert_allclose(np.linalg.norm(pts[:, :2] - centre, axis=1), 1.0, atol=1e-9)
    from core.design.io import load_design
    from tests.app.conftest import EXAMPLES

    tube = load_design(EXAMPLES / "right-angle-tube.json").objects[0].surface
    grid = tube.evaluate(np.linspace(0, 1, 41), np.linspace(0, 1, 11))
    np.testing.assert_allclose(np.linalg.norm(grid[..., :2], axis=2), 1.0, atol=1e-9)


@pytest.mark.parametrize("mode", ["plain", "gaussian", "mean", "checker"])
def test_colour_modes_and_the_sphere_curvature(window, mode: str) -> None:  # type: ignore[no-untyped-def]
    object_id, obj, view = _add(window, "Rational sphere")
    window.surface_properties.color_mode.setCurrentIndex(window.surface_properties.color_mode.findData(mode))
    assert window.doc.object(object_id).display.color_mode == mode
    if mode in ("gaussian", "mean"):
        field = np.array(view.surface_mesh.point_data["curvature"]).reshape(len(view.params[0]), -1)
        inner = field[1:-1]                                           # the poles' rows are degenerate
        expected = 1.0 if mode == "gaussian" else 1.0                  # unit sphere: K = 1, |H| = 1
        np.testing.assert_allclose(np.abs(inner), expected, atol=1e-8)
    if mode == "checker":
        assert view.surface_mesh.active_texture_coordinates is not None
    window.set_view("iso")
    save_grab(window, f"sphere-{mode}")


def test_isolines_normals_hull_toggles(window) -> None:  # type: ignore[no-untyped-def]
    object_id, obj, view = _add(window, "Bézier patch")
    panel = window.surface_properties
    for field in ("show_isolines", "show_normals", "show_hull"):
        panel.toggles[field].setChecked(True)
    d = window.doc.object(object_id).display
    assert d.show_isolines and d.show_normals and d.show_hull
    for key in ("isolines", "normals", "hull"):
        assert view.actors[key].GetVisibility()
    assert view.extras["isolines"].n_lines == 4                      # knots 0 and 1 in u and v
    panel.toggles["show_surface"].setChecked(False)
    assert not view.actors["surface"].GetVisibility()
    panel.toggles["show_surface"].setChecked(True)
    window.set_view("iso")
    save_grab(window, "patch-isolines-normals-hull")


def test_tube_with_per_point_radii_follows_a_drag(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    obj = window.doc.object(object_id)
    radii = (0.1, 0.3, 0.2, 0.5, 0.2, 0.3, 0.1)
    window.doc.set_object(object_id, replace(obj, display=replace(obj.display, radii=radii)))
    view = window.scene.views[object_id]
    assert view.actors["tube"].GetVisibility()
    before = np.array(view.tube_mesh.points)
    start = screen_pos(window, obj.curve.control_points[3])
    drag(window, start, start + QPoint(20, -40))
    assert not np.array_equal(np.array(view.tube_mesh.points), before)
    spread = np.ptp(np.array(view.tube_mesh.points)[:, 2])
    assert 0.5 < spread < 1.2                                          # max radius 0.5 -> diameter about 1
    save_grab(window, "tube-radii-drag")


def test_surface_display_settings_validated(window) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError):
        SurfaceDisplay(color_mode="rainbow")


def test_block_normal_update_equals_full_recomputation() -> None:
    from app.scene.meshes import grid_normals, update_grid_normals

    rng = np.random.default_rng(3)
    values = rng.normal(size=(30, 25, 3))
    normals = grid_normals(values)
    values[10:14, 3:9] += rng.normal(size=(4, 6, 3))
    update_grid_normals(normals, values, np.arange(10, 14), np.arange(3, 9))
    np.testing.assert_allclose(normals, grid_normals(values), atol=1e-14)
    values[0:2, 20:25] += 1.0                                           # at the border too
    update_grid_normals(normals, values, np.arange(0, 2), np.arange(20, 25))
    np.testing.assert_allclose(normals, grid_normals(values), atol=1e-14)


def test_basis_plot_shows_either_direction_of_a_surface(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _only(window, SurfaceObject("grid", flat_grid(5, 8, (2, 4))))
    plot = window.basis_plot
    window.doc.select(object_id, (1, 6))
    assert plot.axis_choice.isVisibleTo(plot) and len(plot.lines) == 5 and "N_i,2" in plot.caption.text()
    plot.axis_choice.setCurrentIndex(1)
    assert len(plot.lines) == 8 and "N_i,4" in plot.caption.text() and "point 6 highlighted" in plot.caption.text()


def test_curvature_colouring_updates_in_place_while_dragging(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _only(window, SurfaceObject("grid", flat_grid(8, 8, (3, 3), 6.0),
                                            SurfaceDisplay(color_mode="gaussian")))
    view = window.scene.views[object_id]
    actor = view.actors["surface"]
    start = screen_pos(window, window.doc.object(object_id).surface.control_net[3, 3])
    drag(window, start, start + QPoint(0, -40))
    assert view.actors["surface"] is actor                              # same actor, no re-adding
    surface = window.doc.object(object_id).surface
    from core.analysis.differential import surface_curvatures

    gauss, _ = surface_curvatures(surface, *view.params)
    np.testing.assert_allclose(np.asarray(view.surface_mesh.point_data["curvature"]),
                               np.nan_to_num(gauss).ravel(), atol=1e-9)


def test_zebra_stripes_follow_the_exact_normals_and_show_two_colours(window) -> None:  # type: ignore[no-untyped-def]
    from app.scene.surface_shading import ZEBRA_DIRECTION, ZEBRA_STRIPES

    window.edits.add_object("Rational sphere")
    object_id = window.doc.selected_id
    window.surface_properties.color_mode.setCurrentIndex(window.surface_properties.color_mode.findData("zebra"))
    assert window.doc.object(object_id).display.color_mode == "zebra"
    assert window.undo.undoText() == "Colour by zebra stripes"
    view = window.scene.views[object_id]
    u, v = view.params
    normals = window.doc.object(object_id).surface.normals(u, v).reshape(-1, 3)
    expected = 0.5 + 0.5 * np.cos(2 * ZEBRA_STRIPES * np.arccos(np.clip(normals @ ZEBRA_DIRECTION, -1, 1)))
    np.testing.assert_allclose(np.asarray(view.surface_mesh.point_data["zebra"]), expected, atol=1e-12)
    assert len(window.plotter.scalar_bars.keys()) == 0                  # stripes need no colour bar
    for field in ("show_net", "show_points"):                           # nothing else drawn black
        window.surface_properties.toggles[field].setChecked(False)

    def dark_share() -> float:
        window.plotter.render()
        pixels = np.asarray(window.plotter.screenshot(None, return_img=True), dtype=float)[..., :3]
        return float(np.all(pixels < 40, axis=-1).mean())

    striped = dark_share()
    window.surface_properties.color_mode.setCurrentIndex(window.surface_properties.color_mode.findData("plain"))
    assert striped > 0.002 and striped > 5 * dark_share()               # the black stripes are drawn


def test_shading_normals_at_a_pole_point_outwards_and_update_in_blocks() -> None:
    """A sphere's pole row is one point: central differences give no normal there, and smooth
    shading would draw it dark. It takes its neighbours' mean: outwards, within a few degrees."""
    from app.scene.meshes import grid_normals, update_grid_normals

    theta, phi = np.linspace(0, np.pi, 41), np.linspace(0, 2 * np.pi, 60)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    values = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    normals = grid_normals(values)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=-1), 1.0, atol=1e-12)     # none missing
    outward = np.einsum("...i,...i->...", normals, values)
    assert abs(outward[0]).min() > 0.99 and abs(outward[-1]).min() > 0.99             # at both poles
    assert np.all(np.sign(outward) == np.sign(outward[20, 0]))                        # one orientation
    values[0:3, 10:20] *= 1.1                                                         # a drag near the pole
    update_grid_normals(normals, values, np.arange(0, 3), np.arange(10, 20))
    np.testing.assert_allclose(normals, grid_normals(values), atol=1e-14)
