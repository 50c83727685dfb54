"""DXF through ``ezdxf``: curves as SPLINE entities, exactly (degree, full knots, weights).

DXF stores the NURBS Book's full knot vector (``n + p + 1`` knots), so knots pass unchanged. A
closed Knotwork curve is written as ezdxf and AutoCAD write a periodic spline: its points wrapped
by ``p`` and the CLOSED and PERIODIC flags set. The colour is the entity's true colour; each
object goes on a layer named after it; the Knotwork name, dimension, mode and display settings
travel as XDATA of the application ``KNOTWORK`` (DXF strings hold 255 characters, so the JSON is
cut into pieces). DXF has no NURBS surfaces outside ACIS solids, so surfaces are skipped and the
report says so.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np

from core.design.model import PALETTE, CurveObject, Design, DesignObject
from core.errors import SplineError
from .common import (ExchangeError, ExportReport, ImportResult, curve_from_wrapped, curve_object, hex_color,
                     metadata_of, parse_metadata, require, rgb_of, select_objects, write_atomically)

APP_ID = "KNOTWORK"
XDATA_STRING = 1000
CHUNK = 250
DXF_VERSION = "R2010"
LAYER_FORBIDDEN = re.compile(r'[<>/\\":;?*|=`,]')


DESCRIPTION_TAG = "KNOTWORK_DESCRIPTION"


def layer_name(name: str) -> str:
    """A valid DXF layer name for an object name (the exact name is kept in the XDATA)."""
    return LAYER_FORBIDDEN.sub("_", name).strip() or "knotwork"


def _add_spline(doc: Any, obj: CurveObject) -> None:
    c = obj.curve
    points = c.wrapped_control_points
    if points.shape[1] == 2:
        points = np.column_stack([points, np.zeros(points.shape[0])])
    layer = layer_name(obj.name)
    if layer not in doc.layers:
        doc.layers.add(layer)
    spline = doc.modelspace().add_spline(dxfattribs={"layer": layer, "true_color": int(
        "".join(f"{v:02x}" for v in rgb_of(obj.display.color)), 16)})
    spline.dxf.degree = c.degree
    spline.control_points = points.tolist()
    spline.knots = c.knots.tolist()
    if np.any(c.wrapped_weights != 1):
        spline.weights = c.wrapped_weights.tolist()
    if c.mode == "closed":
        spline.dxf.flags = spline.PERIODIC | spline.CLOSED
    text = metadata_of(obj)
    spline.set_xdata(APP_ID, [(XDATA_STRING, text[i:i + CHUNK]) for i in range(0, len(text), CHUNK)])


def export_dxf(design: Design, path: Path, object_name: str | None = None) -> ExportReport:
    ezdxf = require("ezdxf", "DXF", path)
    objects = select_objects(design, path, object_name)
    doc = ezdxf.new(DXF_VERSION)
    doc.appids.add(APP_ID)
    if design.description:                       # the design's one-line description, a header variable
        doc.header.custom_vars.append(DESCRIPTION_TAG, design.description)
    exported, skipped = [], []
    for obj in objects:
        if isinstance(obj, CurveObject):
            _add_spline(doc, obj)
            exported.append(obj.name)
        else:
            skipped.append((obj.name, "DXF holds curves only (SPLINE); export surfaces as .3dm or a mesh"))
    if not exported:
        raise ExchangeError(f"{path}: nothing to export: DXF holds curves only, and the selection "
                            f"({', '.join(repr(o.name) for o in objects) or 'empty'}) has no curve")
    write_atomically(path, lambda tmp: doc.saveas(tmp))
    return ExportReport(path, "DXF", tuple(exported), tuple(skipped))


# ---------------------------------------------------------------------------- import
def _metadata(entity: Any) -> dict[str, Any]:
    if not entity.has_xdata(APP_ID):
        return {}
    text = "".join(str(tag.value) for tag in entity.get_xdata(APP_ID) if tag.code == XDATA_STRING)
    return parse_metadata(text, "curve")


def _color(entity: Any) -> str | None:
    if entity.dxf.hasattr("true_color"):
        return hex_color(((entity.dxf.true_color >> 16) & 255, (entity.dxf.true_color >> 8) & 255,
                          entity.dxf.true_color & 255))
    aci = entity.dxf.get("color", 256)
    if 1 <= aci <= 255:
        from ezdxf.colors import aci2rgb

        red, green, blue = aci2rgb(aci)
        return hex_color((red, green, blue))
    return None


def curve_object_from_spline(entity: Any, index: int) -> CurveObject:
    points = np.array(entity.control_points, float).reshape(-1, 3)
    if points.shape[0] == 0:
        raise SplineError("SPLINE defined by fit points only (no control points)")
    weights = np.array(entity.weights, float) if len(entity.weights) else None
    p = int(entity.dxf.degree)
    metadata = _metadata(entity)
    periodic = bool(entity.dxf.flags & entity.PERIODIC) or bool(entity.closed)
    curve = curve_from_wrapped(points, weights, p, np.array(entity.knots, float), periodic, metadata)
    name = metadata.get("name") or f"spline {index + 1}"
    return curve_object(name, curve, metadata, _color(entity) or PALETTE[index % len(PALETTE)])


def import_dxf(path: Path) -> ImportResult:
    ezdxf = require("ezdxf", "DXF", path)
    if not path.is_file():
        raise ExchangeError(f"{path}: no such file")
    try:
        doc = ezdxf.readfile(str(path))
    except (OSError, ezdxf.DXFError, UnicodeDecodeError) as exc:
        raise ExchangeError(f"{path}: not a readable DXF file ({exc})") from exc
    objects: list[DesignObject] = []
    skipped: list[tuple[str, str]] = []
    for index, entity in enumerate(doc.modelspace()):
        label = f"{entity.dxftype()} #{index + 1} on layer {entity.dxf.get('layer', '0')}"
        if entity.dxftype() != "SPLINE":
            skipped.append((label, f"{entity.dxftype()} is not a SPLINE"))
            continue
        try:
            objects.append(curve_object_from_spline(entity, index))
        except (SplineError, ValueError) as exc:
            skipped.append((label, str(exc)))
    description = doc.header.custom_vars.get(DESCRIPTION_TAG) or ""
    return ImportResult(Design(tuple(objects), description=description), tuple(skipped))
