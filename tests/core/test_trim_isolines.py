"""Isolines cut at the trim: no part of them in a hole, their ends on the loops, and what is kept
of each line as long as the line's intersection with the region, measured independently
(shapely on loops sampled densely and evenly, not with the adaptive sampler under test)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shapely

from core.construct.conics import circle
from core.geometry.surface import BSplineSurface
from core.trim.isolines import trimmed_isolines
from core.trim.model import TrimLoop, TrimmedSurface, domain_loop, line_pcurve, oriented_trim

DENSE = 4096                # even samples a pcurve for the reference polygons


def three_holes() -> TrimmedSurface:
    g = np.meshgrid(np.linspace(0, 40, 6), np.linspace(0, 40, 6), indexing="ij")
    s = BSplineSurface(np.stack([g[0], g[1], 2 * np.sin(g[0] / 9) * np.cos(g[1] / 11)], -1), (3, 3))
    holes = [TrimLoop((circle(r, c),)) for r, c in ((0.1, (0.25, 0.25)), (0.12, (0.6, 0.3)), (0.15, (0.5, 0.7)))]
    return oriented_trim(s, domain_loop(s), holes)


def slot_and_circle() -> TrimmedSurface:
    """A rectangular slot whose sides run along knot lines (u = 0.2 .. 0.4 on a 5-span grid) and
    a circle: lines that run along a loop, and straight pcurves."""
    g = np.meshgrid(np.linspace(0, 10, 8), np.linspace(0, 10, 8), indexing="ij")
    s = BSplineSurface(np.stack([g[0], g[1], np.cos(g[0] / 3) * g[1] / 4], -1), (3, 3))
    corners = [(0.2, 0.3), (0.4, 0.3), (0.4, 0.6), (0.2, 0.6)]
    slot = TrimLoop(tuple(line_pcurve(corners[k], corners[(k + 1) % 4]) for k in range(4)))
    return oriented_trim(s, domain_loop(s), [slot, TrimLoop((circle(0.1, (0.7, 0.7)),))])


def dense_polygon(loop: TrimLoop) -> tuple[np.ndarray, float]:
    """The loop's polygon from even parameters, and its chordal error (max distance of the
    midpoint of each parameter interval from its chord; a bound for these smooth pcurves to
    the fourth order of the step, far below the tolerances asked)."""
    rings, error = [], 0.0
    for curve in loop.curves:
        t = np.linspace(*curve.domain, DENSE + 1)
        p = curve.evaluate(t)[:, :2]
        mid = curve.evaluate(0.5 * (t[:-1] + t[1:]))[:, :2]
        error = max(error, float(np.max(np.linalg.norm(mid - 0.5 * (p[:-1] + p[1:]), axis=1))))
        rings.append(p[:-1])
    return np.vstack(rings), error


def reference(trimmed: TrimmedSurface) -> tuple[shapely.Polygon, list[shapely.Polygon], float]:
    outer, e0 = dense_polygon(trimmed.outer)
    holes = [dense_polygon(h) for h in trimmed.inner]
    return shapely.Polygon(outer), [shapely.Polygon(h) for h, _ in holes], max([e0] + [e for _, e in holes])


def lines_of(trimmed: TrimmedSurface, tolerance: float) -> tuple[list[np.ndarray], np.ndarray, np.ndarray]:
    du, dv = trimmed.surface.directions
    ku = np.unique(du.knots[du.degree:du.knots.size - du.degree])
    kv = np.unique(dv.knots[dv.degree:dv.knots.size - dv.degree])
    running = np.linspace(0, 1, 61)
    lines = trimmed_isolines(trimmed, ku, running, 0, tolerance) + trimmed_isolines(trimmed, kv, running, 1, tolerance)
    return lines, ku, kv


CASES = {"three holes": three_holes, "slot and circle": slot_and_circle}


@pytest.mark.parametrize("name", sorted(CASES))
def test_no_isoline_runs_through_a_hole_and_its_ends_lie_on_the_loops(name: str) -> None:
    trimmed = CASES[name]()
    tolerance = 1e-3 * trimmed.domain_size
    lines, _, _ = lines_of(trimmed, tolerance)
    outer, holes, chord = reference(trimmed)
    # the ends are roots on the exact pcurves: on the dense polygon within its own chordal error
    # (plus rounding of the roots, a few ulps of the unit domain)
    slack = chord + 64 * np.finfo(float).eps
    region = shapely.difference(outer, shapely.union_all(holes))
    for piece in lines:
        assert piece.shape[0] >= 2
        for hole in holes:
            # the piece does not enter any hole (its segments, not only its vertices)
            inside = shapely.intersection(shapely.LineString(piece), shapely.buffer(hole, -slack))
            assert inside.length == 0.0, (name, piece[0], piece[-1])
        for end in (piece[0], piece[-1]):
            d = float(shapely.distance(region.boundary, shapely.Point(end)))
            assert d <= slack, (name, end, d)


@pytest.mark.parametrize("name", sorted(CASES))
def test_each_line_keeps_its_whole_intersection_with_the_region(name: str) -> None:
    """What is drawn of the line u = c is as long as shapely's intersection of that line with
    the dense region (each crossing moves by at most the chordal error), so the isolines
    still reach the outer boundary and every part between the holes is drawn."""
    trimmed = CASES[name]()
    tolerance = 1e-3 * trimmed.domain_size
    lines, ku, kv = lines_of(trimmed, tolerance)
    outer, holes, chord = reference(trimmed)
    region = shapely.difference(outer, shapely.union_all(holes))
    for axis, constants in ((0, ku), (1, kv)):
        for c in constants:
            mine = [p for p in lines if np.all(p[:, axis] == c)]
            ends = np.array([[0.0, 0.0], [1.0, 1.0]])
            ends[:, axis] = c
            cut = shapely.intersection(shapely.LineString(ends), region)
            crossings = max(2 * len(shapely.get_parts(cut)), 2)
            kept = sum(float(np.sum(np.abs(np.diff(p[:, 1 - axis])))) for p in mine)
            assert abs(kept - cut.length) <= crossings * (chord + 1e-12), (name, axis, c, kept, cut.length)
    # the lines clear of the holes run from edge to edge of the domain
    clear = [p for p in lines if p[0, 1] == 0.0 and p[-1, 1] == 1.0]
    assert clear, "no line of u runs from v = 0 to v = 1"


def test_a_line_along_a_loop_is_kept_and_one_along_the_domain_edge_whole() -> None:
    trimmed = slot_and_circle()
    lines = trimmed_isolines(trimmed, [0.0, 0.2, 1.0], np.linspace(0, 1, 11), 0, 1e-4)
    spans = sorted((float(p[0, 0]), float(p[0, 1]), float(p[-1, 1])) for p in lines)
    assert spans[0] == (0.0, 0.0, 1.0) and spans[-1] == (1.0, 0.0, 1.0)
    along = [s for s in spans if s[0] == 0.2]
    # u = 0.2 is the slot's side: drawn whole (on the boundary counts as on the face)
    assert along and along[0][1] == 0.0 and along[-1][2] == 1.0


def test_isolines_of_the_drilled_block_keep_out_of_the_hole(tmp_path: Path) -> None:
    pytest.importorskip("OCP")
    from core.design.model import TrimmedSurfaceObject
    from core.exchange import import_design
    from tests.core.test_trimmed_files import write
    from tests.core.trimmed_parts import block

    design = import_design(write(block(), tmp_path / "part.step")).design
    drilled = [o.trimmed for o in design.objects if isinstance(o, TrimmedSurfaceObject) and o.inner]
    assert drilled
    for trimmed in drilled:
        (u0, u1), (v0, v1) = trimmed.surface.domain
        tolerance = 1e-3 * trimmed.domain_size
        ku, kv = np.linspace(u0, u1, 17), np.linspace(v0, v1, 17)
        lines = (trimmed_isolines(trimmed, ku, np.linspace(v0, v1, 81), 0, tolerance)
                 + trimmed_isolines(trimmed, kv, np.linspace(u0, u1, 81), 1, tolerance))
        outer, holes, chord = reference(trimmed)
        slack = chord + 64 * np.finfo(float).eps * trimmed.domain_size
        assert lines
        for piece in lines:
            for hole in holes:
                inside = shapely.intersection(shapely.LineString(piece), shapely.buffer(hole, -slack))
                assert inside.length == 0.0
            assert shapely.covers(shapely.buffer(outer, slack), shapely.LineString(piece))


def test_bad_input_is_one_clear_error() -> None:
    from core.errors import AxisError, ParameterError

    trimmed = three_holes()
    with pytest.raises(AxisError, match="axis"):
        trimmed_isolines(trimmed, [0.5], [0.0, 1.0], 2, 1e-3)
    with pytest.raises(ParameterError, match="tolerance"):
        trimmed_isolines(trimmed, [0.5], [0.0, 1.0], 0, 0.0)
    with pytest.raises(ParameterError, match="finite"):
        trimmed_isolines(trimmed, [np.nan], [0.0, 1.0], 0, 1e-3)
