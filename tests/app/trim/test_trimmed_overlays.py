"""The isolines and normals of a trimmed surface keep out of its holes: drawn only on the
trimmed part, the isolines still reaching the outer boundary, and a drag moving them without
cutting them again. The plate is the map (u, v) -> (4 u, 4 v, 0) exactly (its control points
at the Greville abscissae), so the drawn points give their (u, v) back; the hole is checked
against shapely on an evenly and densely sampled circle, not the code's own sampling."""
from __future__ import annotations

import os

import numpy as np
import pytest
import shapely

from core.construct.conics import circle
from core.design.model import SurfaceDisplay, SurfaceObject, TrimmedSurfaceObject, trimmed_object
from core.geometry.surface import BSplineSurface
from core.trim.model import TrimLoop, domain_loop, oriented_trim
from tests.app.trim.conftest import shown_from_above

pytestmark = pytest.mark.gui

SIZE, DEGREE, POINTS = 4.0, 3, 7
CENTRE, RADIUS = (0.5, 0.5), 0.3            # in (u, v): the knot lines 0.25, 0.5, 0.75 cross it
DENSE = 4096
SHOT = os.environ.get("KNOTWORK_TRIM_OVERLAY_SHOT")        # where to save the view, to look at it


def greville() -> np.ndarray:
    knots = np.concatenate([np.zeros(DEGREE), np.linspace(0, 1, POINTS - DEGREE + 1), np.ones(DEGREE)])
    return np.array([knots[i + 1:i + DEGREE + 1].mean() for i in range(POINTS)])


def plate(normals: bool = True) -> TrimmedSurfaceObject:
    g = np.meshgrid(SIZE * greville(), SIZE * greville(), indexing="ij")
    s = BSplineSurface(np.stack([g[0], g[1], np.zeros_like(g[0])], -1), (DEGREE, DEGREE))
    t = oriented_trim(s, domain_loop(s), [TrimLoop((circle(RADIUS, CENTRE),))])
    d = SurfaceDisplay(color="#2ca02c", show_net=False, show_points=False, show_isolines=True,
                       show_normals=normals)
    return trimmed_object(SurfaceObject("plate", s, d), t)


def hole_polygon() -> tuple[shapely.Polygon, float]:
    """The hole from even parameters, shrunk by its chordal error (r (1 - cos(pi / n)) for a
    circle of n chords) and rounding of the drawn points (a few ulps of the plate's size)."""
    a = np.linspace(0, 2 * np.pi, DENSE, endpoint=False)
    ring = np.column_stack([CENTRE[0] + RADIUS * np.cos(a), CENTRE[1] + RADIUS * np.sin(a)])
    slack = RADIUS * (1 - np.cos(np.pi / DENSE)) + 64 * np.finfo(float).eps * SIZE
    return shapely.Polygon(ring), slack


def shown(plotter, obj):  # type: ignore[no-untyped-def]
    return shown_from_above(plotter, obj)


def isolines_uv(view) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    mesh = view.extras["isolines"]
    points, lines, out, k = np.asarray(mesh.points), np.asarray(mesh.lines), [], 0
    while k < lines.size:
        n = int(lines[k])
        out.append(points[lines[k + 1:k + 1 + n], :2] / SIZE)
        k += n + 1
    return out


def test_isolines_and_normals_keep_out_of_the_hole(plotter) -> None:  # type: ignore[no-untyped-def]
    _, view = shown(plotter, plate())
    hole, slack = hole_polygon()
    inner = shapely.buffer(hole, -slack)
    lines = isolines_uv(view)
    assert lines
    for line in lines:
        assert not shapely.intersects(shapely.LineString(line), inner), (line[0], line[-1])
    # the line u = 0.5 is cut in two at the hole and reaches both edges of the plate
    middle = sorted((p for p in lines if np.allclose(p[:, 0], 0.5)), key=lambda p: p[0, 1])
    assert len(middle) == 2
    ulps = 16 * np.finfo(float).eps                       # the points are S(u, v) / SIZE: a few roundings
    assert abs(middle[0][0, 1]) <= ulps and abs(middle[1][-1, 1] - 1.0) <= ulps
    # its ends at the hole are the circle's exact crossings of u = 0.5 (through the centre)
    assert abs(middle[0][-1, 1] - (CENTRE[1] - RADIUS)) <= ulps and abs(middle[1][0, 1] - (CENTRE[1] + RADIUS)) <= ulps
    # normals: bases (the even points of the segments) none in the hole, some kept, some dropped
    normals = np.asarray(view.extras["normals"].points)
    bases = normals[0::2, :2] / SIZE
    assert bases.shape[0] > 0
    assert not np.any(shapely.contains_xy(inner, bases[:, 0], bases[:, 1]))
    u, v = view.params
    grid = np.meshgrid(u[::max(1, len(u) // 16)], v[::max(1, len(v) // 16)], indexing="ij")
    in_hole = shapely.contains_xy(hole, grid[0].ravel(), grid[1].ravel())
    assert in_hole.any() and bases.shape[0] == grid[0].size - int(in_hole.sum())


def test_a_drag_moves_the_cut_isolines_without_cutting_them_again(plotter) -> None:  # type: ignore[no-untyped-def]
    scene, view = shown(plotter, plate())
    cut = view._iso_cache[1]
    obj = view.obj
    moved = obj.with_points([(3, 3)], [[2.0, 2.0, 0.9]])
    scene.update(0, moved, [(3, 3)])
    assert view._iso_cache[1] is cut                       # the same (u, v): nothing cut again
    points = np.asarray(view.extras["isolines"].points)
    exact = np.array([moved.surface.evaluate([a], [b])[0, 0] for a, b in cut])
    assert np.max(np.abs(points - exact)) <= 64 * np.finfo(float).eps * SIZE


def test_the_hole_shows_no_isoline_pixel(plotter) -> None:  # type: ignore[no-untyped-def]
    _, view = shown(plotter, plate(normals=False))
    image = np.asarray(plotter.screenshot(None, return_img=True))[..., :3].astype(int)
    if SHOT:
        plotter.screenshot(SHOT)
    renderer = plotter.renderer
    renderer.SetWorldPoint(SIZE * CENTRE[0], SIZE * CENTRE[1], 0.0, 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    row, col = image.shape[0] - 1 - int(round(y)), int(round(x))
    around = image[row - 3:row + 4, col - 3:col + 4]
    # the isoline colour is #222222; the background where the hole is open is light
    assert around.min() > 0x80, around.min()
    # and an isoline is drawn on the plate beside the hole (u = 0.5 at v = 0.15)
    renderer.SetWorldPoint(SIZE * 0.5, SIZE * 0.15, 0.0, 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    row, col = image.shape[0] - 1 - int(round(y)), int(round(x))
    assert image[row - 2:row + 3, col - 2:col + 3].max(axis=-1).min() < 0x60


def test_the_local_support_outline_keeps_out_of_the_hole(window) -> None:  # type: ignore[no-untyped-def]
    """View > Local support on the point (4, 4), whose patch [0.25, 1] x [0.25, 1] has two sides
    across the hole: they are drawn only on the plate, and reach its corners."""
    from app.scene.overlays import install_overlays
    from core.design.model import Design

    overlays = install_overlays(window.doc, window.viewport)
    try:
        window.load_design(Design((plate(normals=False),)))
        support = overlays.local_support
        support.set_enabled(True)
        window.doc.select(window.doc.selected_id, (4, 4))
        (iu, iv), = support.rectangles
        assert iu == (0.25, 1.0) and iv == (0.25, 1.0)
        hole, slack = hole_polygon()
        inner = shapely.buffer(hole, -slack)
        mesh = support.mesh
        points, lines, k, pieces = np.asarray(mesh.points)[:, :2] / SIZE, np.asarray(mesh.lines), 0, []
        while k < lines.size:
            n = int(lines[k])
            pieces.append(points[lines[k + 1:k + 1 + n]])
            k += n + 1
        assert len(pieces) == 6                       # two sides whole, two cut in two each
        for piece in pieces:
            assert not shapely.intersects(shapely.LineString(piece), inner)
        ulps = 16 * np.finfo(float).eps
        for corner in ((0.25, 0.25), (1.0, 1.0), (0.25, 1.0), (1.0, 0.25)):
            assert np.min(np.linalg.norm(points - corner, axis=1)) <= ulps
    finally:
        overlays.close()


def test_the_drilled_block_shows_no_isoline_or_normal_in_its_hole(plotter, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """The block from OCCT (filleted, drilled through): on each drilled face, the isolines'
    (u, v) and the normals' grid points stay out of the hole, checked against the hole's loop
    sampled evenly and densely (its chordal error from the midpoints of that sampling)."""
    pytest.importorskip("OCP")
    from app.scene.scene import Scene
    from core.design.model import with_display
    from core.exchange import import_design
    from tests.core.test_trimmed_files import write
    from tests.core.trimmed_parts import block

    design = import_design(write(block(), tmp_path / "part.step")).design
    drilled = [o for o in design.objects if isinstance(o, TrimmedSurfaceObject) and o.inner]
    assert drilled
    scene = Scene(plotter)
    for k, obj in enumerate(drilled):
        view = scene.add(k, with_display(obj, show_isolines=True, show_normals=True))
        scale = obj.trimmed.domain_size
        for hole in obj.inner:
            ring, chord = [], 0.0
            for curve in hole.curves:
                t = np.linspace(*curve.domain, DENSE + 1)
                p = curve.evaluate(t)[:, :2]
                mid = curve.evaluate(0.5 * (t[:-1] + t[1:]))[:, :2]
                chord = max(chord, float(np.max(np.linalg.norm(mid - 0.5 * (p[:-1] + p[1:]), axis=1))))
                ring.append(p[:-1])
            inner = shapely.buffer(shapely.Polygon(np.vstack(ring)), -(chord + 64 * np.finfo(float).eps * scale))
            uv = view._iso_cache[1]
            assert uv.shape[0] > 0
            assert not np.any(shapely.contains_xy(inner, uv[:, 0], uv[:, 1]))
            u, v = view.params
            uu, vv = u[::max(1, len(u) // 16)], v[::max(1, len(v) // 16)]
            gu, gv = np.meshgrid(uu, vv, indexing="ij")
            kept = view._normal_bases(view.obj, uu, vv)
            assert kept.any() and np.any(shapely.contains_xy(inner, gu, gv))     # some grid points in the hole
            assert not np.any(shapely.contains_xy(inner, gu.ravel()[kept], gv.ravel()[kept]))
            assert np.asarray(view.extras["normals"].points).shape[0] == 2 * int(kept.sum())
