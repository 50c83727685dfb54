"""SVG of the design's curves, seen in an orthographic view.

An orthographic view is a linear map, and B-splines are affine invariant, so the projected
curve is the B-spline of the projected control points (same knots and weights): exact.
Non-rational curves of degree <= 3 are written as their Bézier decomposition (knot insertion,
Algorithm A5.1 up to multiplicity p at every knot): exact ``L`` / ``Q`` / ``C`` path segments.
Higher degrees and rational curves are approximated by cubic Béziers within a tolerance (see
:mod:`.cubic_approximation`), stated in the file and in the report. Coordinates are the model's
(SVG's y axis points down, so a group flips it), floats in shortest round-trip form; a
coordinate smaller than ``NOISE`` times the drawing's size (knot-insertion round-off, such as
``-1.1e-16``) is written as 0. The page box holds what is drawn (the curves, and the control
polygon and points only when asked for) with a 5 % margin; ``width`` / ``height`` give it a
physical size, fitted into ``PAGE_MM`` (an A4 page less 25 mm margins) with the drawing's
aspect ratio, as Inkscape and browsers expect (a bare model-unit viewBox opens a few pixels large).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from core.design.model import Camera, CurveObject, Design
from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.ops import to_bezier_segments

from .common import ExchangeError, ExportReport, select_objects, write_atomically
from .cubic_approximation import approximate_by_cubics

FloatArray = NDArray[np.float64]
# camera position (looking at the origin) and view-up of each standard view
VIEWS = {"top": ((0, 0, 1), (0, 1, 0)), "front": ((0, -1, 0), (0, 0, 1)),
         "side": ((1, 0, 0), (0, 0, 1)), "iso": ((1, 1, 1), (0, 0, 1))}
RELATIVE_TOLERANCE = 1e-4
PATH_LETTER = {1: "L", 2: "Q", 3: "C"}
NOISE = 1e-12
PAGE_MM = (160.0, 247.0)
BOX_SAMPLES_PER_SPAN = 256


def escape(text: str) -> str:
    """``text`` as XML character data (``&``, ``<``, ``>`` escaped). Not ``xml.sax.saxutils``:
    it imports ``urllib.request`` (http, ssl, email), some 20 ms of the editor's start."""
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def quoteattr(text: str) -> str:
    """``text`` as a double-quoted XML attribute value, as ``xml.sax.saxutils.quoteattr`` writes
    it (white space kept as character references)."""
    body = escape(text).replace('"', "&quot;")
    return '"' + body.replace("\n", "&#10;").replace("\r", "&#13;").replace("\t", "&#9;") + '"'



@dataclass(frozen=True)
class SvgOptions:
    """``view``: top, front, side, iso or camera (the design's camera, orthographic); ``tolerance``
    of approximated curves in model units (default 1e-4 of the drawing's diagonal)."""

    view: str = "top"
    tolerance: float | None = None
    polygon: bool = False
    points: bool = False


def projection(view: str, camera: Camera | None = None) -> FloatArray:
    """(2, 3) matrix taking model points to the view's screen (right, up) coordinates."""
    if view == "camera":
        if camera is None:
            raise SplineError("view: 'camera' needs a design with a camera")
        position = np.subtract(camera.position, camera.focal_point)
        up = np.asarray(camera.view_up, float)
    elif view in VIEWS:
        position, up = (np.asarray(v, float) for v in VIEWS[view])
    else:
        raise SplineError(f"view: must be one of {', '.join([*VIEWS, 'camera'])}, got {view!r}")
    forward = -position / np.linalg.norm(position)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    return np.stack([right, np.cross(right, forward)])


def projected_curve(curve: BSplineCurve, matrix: FloatArray) -> BSplineCurve:
    points = curve.control_points
    if points.shape[1] == 2:
        points = np.column_stack([points, np.zeros(points.shape[0])])
    return BSplineCurve(points @ matrix.T, curve.degree, None if curve.knots_generated else curve.knots,
                        curve.weights, curve.mode)


def exact_path(curve: BSplineCurve, noise: float = 0.0) -> str:
    """Path data of a non-rational curve of degree <= 3 from its Bézier segments; coordinates
    below ``noise`` in size are written as 0."""
    segments = to_bezier_segments(curve)
    letter = PATH_LETTER[curve.degree]
    parts = ["M " + _xy(segments[0][0][0], noise)]
    parts += [letter + " " + " ".join(_xy(q, noise) for q in pts[1:]) for pts, _ in segments]
    return " ".join(parts)


def approximate_path(curve: BSplineCurve, tolerance: float, noise: float = 0.0) -> tuple[str, float]:
    cubics, worst = approximate_by_cubics(curve, tolerance)
    parts = ["M " + _xy(cubics[0, 0], noise)]
    parts += ["C " + " ".join(_xy(q, noise) for q in piece[1:]) for piece in cubics]
    return " ".join(parts), worst


def is_exact(curve: BSplineCurve) -> bool:
    return curve.degree <= 3 and not np.any(curve.weights != curve.weights[0])


def _number(value: float, noise: float = 0.0) -> str:
    """Shortest round-trip form, 0 for round-off below ``noise`` (and never ``-0.0``)."""
    value = float(value)
    return "0.0" if abs(value) <= noise else repr(value)


def _xy(point: FloatArray, noise: float = 0.0) -> str:
    return f"{_number(point[0], noise)},{_number(point[1], noise)}"


def drawn_box(curves: list[BSplineCurve], options: SvgOptions) -> tuple[FloatArray, FloatArray]:
    """Lower and upper corners of what the export draws: each curve (sampled densely, so
    that control points off the curve do not count), and the control polygon / points only
    when ``options`` asks for them."""
    parts = []
    for curve in curves:
        low, high = curve.domain
        count = BOX_SAMPLES_PER_SPAN * max(len(set(curve.knots.tolist())) - 1, 1) + 1
        parts.append(curve.evaluate(np.linspace(low, high, count)))
        if options.polygon or options.points:
            parts.append(curve.control_points)
    every = np.concatenate(parts)
    return every.min(axis=0), every.max(axis=0)


def _overlays(curve: BSplineCurve, color: str, options: SvgOptions, size: float) -> list[str]:
    pts = curve.wrapped_control_points if curve.mode == "closed" else curve.control_points
    noise = NOISE * size
    out = []
    if options.polygon:
        out.append(f'<polyline class="control-polygon" fill="none" stroke="{color}" stroke-opacity="0.5" '
                   f'vector-effect="non-scaling-stroke" points="{" ".join(_xy(q, noise) for q in pts)}"/>')
    if options.points:
        out += [f'<circle class="control-point" cx="{_number(q[0], noise)}" cy="{_number(q[1], noise)}" '
                f'r="{size * 0.005!r}" fill="{color}"/>' for q in curve.control_points.tolist()]
    return out


def _curve_group(obj: CurveObject, curve: BSplineCurve, options: SvgOptions, size: float, tolerance: float,
                 path: Path) -> tuple[str, float | None]:
    """One object's ``<g>``, and the deviation measured when its curve was approximated."""
    error = None
    if is_exact(curve):
        d = exact_path(curve, NOISE * size)
    else:
        try:
            d, error = approximate_path(curve, tolerance, NOISE * size)
        except SplineError as exc:
            raise ExchangeError(f"{path}: object {obj.name!r}: {exc}") from exc
    closing = " Z" if curve.mode == "closed" else ""
    color = obj.display.color
    group = (f'<g class="object" data-name={quoteattr(obj.name)}><title>{escape(obj.name)}</title>'
             f'<path class="curve" fill="none" stroke="{color}" stroke-width="1.5" '
             f'vector-effect="non-scaling-stroke" d="{d}{closing}"/>'
             + "".join(_overlays(curve, color, options, size)) + "</g>")
    return group, error


def svg_document(design: Design, path: Path, object_name: str | None = None,
                 options: SvgOptions | None = None, fmt: str = "SVG") -> tuple[str, ExportReport]:
    """The SVG text of the design's curves and the report an export of it to ``path`` gives."""
    options = options or SvgOptions()
    objects = select_objects(design, path, object_name)
    curves = [o for o in objects if isinstance(o, CurveObject)]
    skipped = tuple((o.name, f"{fmt} holds curves only") for o in objects if not isinstance(o, CurveObject))
    if not curves:
        raise ExchangeError(f"{path}: nothing to export: {fmt} holds curves only and the selection has none")
    try:
        matrix = projection(options.view, design.camera)
    except SplineError as exc:
        raise ExchangeError(f"{path}: {exc}") from exc
    flat = [projected_curve(o.curve, matrix) for o in curves]
    low, high = drawn_box(flat, options)
    size = float(np.linalg.norm(high - low)) or 1.0
    tolerance = options.tolerance if options.tolerance is not None else RELATIVE_TOLERANCE * size
    groups = [_curve_group(obj, curve, options, size, tolerance, path) for obj, curve in zip(curves, flat)]
    approximated = [obj.name for obj, (_, error) in zip(curves, groups) if error is not None]
    worst = max((error for _, error in groups if error is not None), default=0.0)
    note = (f"cubic Bézier approximation within {tolerance!r} (largest measured {worst!r}) of "
            f"{', '.join(approximated)}; the other curves are exact" if approximated else "all curves exact")
    margin = 0.05 * size
    x0, y0 = float(low[0] - margin), float(-high[1] - margin)
    w, h = float(high[0] - low[0] + 2 * margin), float(high[1] - low[1] + 2 * margin)
    scale = min(PAGE_MM[0] / w, PAGE_MM[1] / h)                    # mm per model unit
    page = f'width="{w * scale:.6g}mm" height="{h * scale:.6g}mm"'
    text = (f'<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<svg xmlns="http://www.w3.org/2000/svg" {page} viewBox="{x0!r} {y0!r} {w!r} {h!r}" '
            f'data-view="{options.view}">\n<desc>Knotwork: {escape(note)}</desc>\n'
            f'<g transform="scale(1,-1)">\n' + "\n".join(g for g, _ in groups) + "\n</g>\n</svg>\n")
    report = ExportReport(path, fmt, tuple(o.name for o in curves), skipped,
                          tolerance if approximated else None, (note,) if approximated else ())
    return text, report


def export_svg(design: Design, path: Path, object_name: str | None = None,
               options: SvgOptions | None = None) -> ExportReport:
    text, report = svg_document(design, path, object_name, options)
    write_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return report
