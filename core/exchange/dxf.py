"""DXF through ``ezdxf``: curves as SPLINE entities, exactly (degree, full knots, weights).

DXF stores the NURBS Book's full knot vector (``n + p + 1`` knots), so knots pass unchanged. A
closed Knotwork curve is written as ezdxf and AutoCAD write a periodic spline: its points wrapped
by ``p`` and the CLOSED and PERIODIC flags set. The colour is the entity's true colour; each
object goes on a layer named after it; the Knotwork name, dimension, mode and display settings
travel as XDATA of the application ``KNOTWORK`` (DXF strings hold 255 characters, so the JSON is
cut into pieces). DXF has no NURBS surfaces outside ACIS solids, so surfaces are skipped and the
report says so. A point object is a POINT entity (its location, colour, layer and XDATA the same
way), both ways.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from core.design.model import PALETTE, CurveObject, Design, DesignObject, PointObject
from core.errors import SplineError

from .admission import admit, admitted_description
from .common import (
    ExchangeError,
    ExportReport,
    ImportResult,
    checked_metadata,
    curve_from_wrapped,
    curve_object,
    hex_color,
    metadata_of,
    point_object,
    require,
    rgb_of,
    select_objects,
    write_atomically,
)
from .reading import ReaderGuard, describe, one_line

APP_ID = "KNOTWORK"
XDATA_STRING = 1000
CHUNK = 250
DXF_VERSION = "R2010"
LAYER_FORBIDDEN = re.compile(r'[<>/\\":;?*|=`,]')


DESCRIPTION_TAG = "KNOTWORK_DESCRIPTION"


def layer_name(name: str) -> str:
    """A valid DXF layer name for an object name (the exact name is kept in the XDATA)."""
    return LAYER_FORBIDDEN.sub("_", name).strip() or "knotwork"


def _attributes(doc: Any, obj: DesignObject) -> dict[str, Any]:
    """The entity's layer (made when new) and true colour."""
    layer = layer_name(obj.name)
    if layer not in doc.layers:
        doc.layers.add(layer)
    return {"layer": layer, "true_color": int("".join(f"{v:02x}" for v in rgb_of(obj.display.color)), 16)}


def _set_metadata(entity: Any, obj: DesignObject) -> None:
    text = metadata_of(obj)
    entity.set_xdata(APP_ID, [(XDATA_STRING, text[i:i + CHUNK]) for i in range(0, len(text), CHUNK)])


def _add_point(doc: Any, obj: PointObject) -> None:
    _set_metadata(doc.modelspace().add_point(obj.location, dxfattribs=_attributes(doc, obj)), obj)


def _add_spline(doc: Any, obj: CurveObject) -> None:
    c = obj.curve
    points = c.wrapped_control_points
    if points.shape[1] == 2:
        points = np.column_stack([points, np.zeros(points.shape[0])])
    spline = doc.modelspace().add_spline(dxfattribs=_attributes(doc, obj))
    spline.dxf.degree = c.degree
    spline.control_points = points.tolist()
    spline.knots = c.knots.tolist()
    if np.any(c.wrapped_weights != 1):
        spline.weights = c.wrapped_weights.tolist()
    if c.mode == "closed":
        spline.dxf.flags = spline.PERIODIC | spline.CLOSED
    _set_metadata(spline, obj)


def export_dxf(design: Design, path: Path, object_name: str | None = None) -> ExportReport:
    ezdxf = require("ezdxf", "DXF", path)
    objects = select_objects(design, path, object_name)
    doc = ezdxf.new(DXF_VERSION)
    doc.appids.add(APP_ID)
    if design.description:                       # the design's one-line description, a header variable
        doc.header.custom_vars.append(DESCRIPTION_TAG, design.description)
    exported, skipped = [], []
    for obj in objects:
        if isinstance(obj, (CurveObject, PointObject)):
            _add_point(doc, obj) if isinstance(obj, PointObject) else _add_spline(doc, obj)
            exported.append(obj.name)
        else:
            skipped.append((obj.name, "DXF holds curves only (SPLINE); export surfaces as .3dm or a mesh"))
    if not exported:
        raise ExchangeError(f"{path}: nothing to export: DXF holds curves only, and the selection "
                            f"({', '.join(repr(o.name) for o in objects) or 'empty'}) has no curve")
    write_atomically(path, lambda tmp: doc.saveas(tmp))
    return ExportReport(path, "DXF", tuple(exported), tuple(skipped))


# ---------------------------------------------------------------------------- import
def _metadata(entity: Any, kind: str = "curve") -> tuple[dict[str, Any], list[str]]:
    if not entity.has_xdata(APP_ID):
        return {}, []
    text = "".join(str(tag.value) for tag in entity.get_xdata(APP_ID) if tag.code == XDATA_STRING)
    return checked_metadata(text, kind)


def point_object_from_entity(entity: Any, index: int, notes: list[str]) -> PointObject:
    """The point object of one POINT entity (Knotwork's name and display from its XDATA)."""
    metadata, found = _metadata(entity, "point")
    notes += found
    name = metadata.get("name") or f"point {index + 1}"
    return point_object(name, tuple(entity.dxf.location), metadata, _color(entity) or PALETTE[index % len(PALETTE)],
                        notes)


def _color(entity: Any) -> str | None:
    if entity.dxf.hasattr("true_color"):
        value = int(entity.dxf.true_color) & 0xFFFFFF
        return hex_color(((value >> 16) & 255, (value >> 8) & 255, value & 255))
    aci = entity.dxf.get("color", 256)
    if isinstance(aci, int) and 1 <= aci <= 255:
        from ezdxf.colors import aci2rgb

        red, green, blue = aci2rgb(aci)
        return hex_color((red, green, blue))
    return None


def _knots(entity: Any, count: int, p: int) -> np.ndarray:
    knots = np.array(entity.knots, float)
    if knots.size != count + p + 1:
        raise SplineError(f"SPLINE of degree {p} with {count} control points needs {count + p + 1} knots, "
                          f"the file gives {knots.size}")
    return knots


def curve_object_from_spline(entity: Any, index: int, notes: list[str] | None = None) -> CurveObject:
    """The Knotwork curve of one SPLINE entity; ``notes`` collects metadata that was ignored."""
    points = np.array(entity.control_points, float).reshape(-1, 3)
    if points.shape[0] == 0:
        raise SplineError("SPLINE defined by fit points only (no control points)")
    weights = np.array(entity.weights, float) if len(entity.weights) else None
    p = int(entity.dxf.degree)
    if not 1 <= p <= points.shape[0] - 1:
        raise SplineError(f"SPLINE of degree {p} with {points.shape[0]} control points: the degree must be "
                          f"1..{points.shape[0] - 1}")
    if weights is not None and weights.shape != (points.shape[0],):
        raise SplineError(f"SPLINE with {points.shape[0]} control points and {weights.size} weights")
    metadata, found = _metadata(entity)
    if notes is not None:
        notes += found
    periodic = bool(entity.dxf.flags & entity.PERIODIC) or bool(entity.closed)
    curve = curve_from_wrapped(points, weights, p, _knots(entity, points.shape[0], p), periodic, metadata)
    name = metadata.get("name") or f"spline {index + 1}"
    return curve_object(name, curve, metadata, _color(entity) or PALETTE[index % len(PALETTE)], notes)


def _candidates(doc: Any, skipped: list[tuple[str, str]], notes: list[str]) -> Iterator[tuple[str, str, DesignObject]]:
    for index, entity in enumerate(doc.modelspace()):
        label = f"{entity.dxftype()} #{index + 1} on layer {entity.dxf.get('layer', '0')}"
        if entity.dxftype() not in ("SPLINE", "POINT"):
            skipped.append((label, f"{entity.dxftype()} is not a SPLINE or a POINT"))
            continue
        found: list[str] = []
        try:
            obj: DesignObject = (point_object_from_entity(entity, index, found) if entity.dxftype() == "POINT"
                                 else curve_object_from_spline(entity, index, found))
        except SplineError as exc:
            skipped.append((label, one_line(str(exc), 300)))
            continue
        except Exception as exc:
            skipped.append((label, f"unreadable ({describe(exc)})"))
            continue
        notes += [f"{label}: {n}" for n in found]
        yield label, obj.name, obj


def import_dxf(path: Path) -> ImportResult:
    ezdxf = require("ezdxf", "DXF", path)
    if not path.is_file():
        raise ExchangeError(f"{path}: no such file")
    skipped: list[tuple[str, str]] = []
    notes: list[str] = []
    with ReaderGuard(path, "DXF", "ezdxf") as guard:
        try:
            doc = ezdxf.readfile(str(path))
        except (OSError, ezdxf.DXFError, UnicodeDecodeError) as exc:
            raise ExchangeError(f"{path}: not a readable DXF file ({one_line(str(exc))})") from exc
        objects, skipped_more, mended = admit(_candidates(doc, skipped, notes))
        description = doc.header.custom_vars.get(DESCRIPTION_TAG) or ""
    description = description if isinstance(description, str) else ""
    return ImportResult(Design(tuple(objects), description=admitted_description(description, notes)),
                        tuple(skipped + skipped_more), tuple(guard.notes() + notes + mended))
