"""Rhino ``.3dm`` files through ``rhino3dm`` (OpenNURBS): exact NURBS curves and surfaces.

Knots: OpenNURBS stores ``n + p - 1`` knots per direction, the NURBS Book's full vector without
its first and last entry (they never influence the curve on its domain). Export drops them;
import puts them back by repeating the spacing of the neighbouring knots, which restores a
clamped end (spacing 0) and a uniform one exactly.

A Knotwork *closed* object (``n`` user points, wrapped by ``p``) becomes an OpenNURBS periodic
object: ``n + p`` control points whose last ``p`` repeat the first, on periodic knots, so Rhino
keeps it periodic. Control points are written in homogeneous form ``(w x, w y, w z, w)``, as
OpenNURBS holds them. Names and colours are the object attributes; what Rhino has no field for
(the dimension of a 2-D curve, modes, display settings) travels as the user string
``knotwork`` and is used when it agrees with the geometry.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterator

import numpy as np

from core.design.model import PALETTE, CurveObject, Design, DesignObject, PointObject
from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .admission import admit, admitted_description
from .common import (
    METADATA_KEY,
    ExchangeError,
    ExportReport,
    ImportResult,
    checked_metadata,
    curve_from_wrapped,
    curve_object,
    hex_color,
    knots_or_generated,
    metadata_of,
    mode_and_count,
    point_object,
    require,
    rgb_of,
    select_objects,
    surface_object,
    wraps,
    write_atomically,
)
from .reading import ReaderGuard, describe, probe

ARCHIVE_VERSION = 7     # readable by Rhino 7 and 8


# ---------------------------------------------------------------------------- knots
DESCRIPTION_KEY = "knotwork.description"


def to_opennurbs_knots(knots: np.ndarray) -> np.ndarray:
    """Full NURBS Book knots (n + p + 1) -> OpenNURBS knots (n + p - 1)."""
    return np.asarray(knots, float)[1:-1]


def from_opennurbs_knots(knots: np.ndarray, degree: int, outer: tuple[float, float] | None = None) -> np.ndarray:
    """OpenNURBS knots (n + p - 1) -> full knots (n + p + 1).

    The two outer knots are ``outer`` when the file kept them (Knotwork's metadata), else the end
    spacing repeated (clamped and uniform ends come back exactly); degree 1 has no repeated end
    knot in OpenNURBS' form, so its ends are clamped."""
    k = np.asarray(knots, float)
    if outer is not None and outer[0] <= k[0] and outer[1] >= k[-1]:     # stale if edited elsewhere
        first, last = outer
    elif degree == 1:
        first, last = k[0], k[-1]
    else:
        first, last = 2 * k[0] - k[1], 2 * k[-1] - k[-2]
    return np.concatenate([[first], k, [last]])


def _homogeneous(points: np.ndarray, weights: np.ndarray) -> np.ndarray:
    pts = points if points.shape[-1] == 3 else np.concatenate([points, np.zeros(points.shape[:-1] + (1,))], -1)
    return np.concatenate([pts * weights[..., None], weights[..., None]], axis=-1)


# ---------------------------------------------------------------------------- export
def curve_to_rhino(curve: BSplineCurve) -> Any:
    r3 = require("rhino3dm", "Rhino .3dm")
    p, w = curve.degree, curve.wrapped_weights
    rational = bool(np.any(w != 1))
    out = r3.NurbsCurve(3, rational, p + 1, curve.stored_count)
    for i, (x, y, z, h) in enumerate(_homogeneous(curve.wrapped_control_points, w).tolist()):
        out.Points[i] = r3.Point4d(x, y, z, h)
    for i, value in enumerate(to_opennurbs_knots(curve.knots).tolist()):
        out.Knots[i] = value
    return out


def surface_to_rhino(surface: BSplineSurface) -> Any:
    r3 = require("rhino3dm", "Rhino .3dm")
    (p, q), w = surface.degree, surface.wrapped_weights
    rational = bool(np.any(w != 1))
    net = _homogeneous(surface.wrapped_control_net, w)
    out = r3.NurbsSurface.Create(3, rational, p + 1, q + 1, net.shape[0], net.shape[1])
    for (i, j), (x, y, z, h) in zip(np.ndindex(net.shape[:2]), net.reshape(-1, 4).tolist()):
        out.Points[i, j] = r3.Point4d(x, y, z, h)
    for knots, target in zip(surface.knots, (out.KnotsU, out.KnotsV)):
        for i, value in enumerate(to_opennurbs_knots(knots).tolist()):
            target[i] = value
    return out


def _attributes(r3: Any, obj: DesignObject) -> Any:
    attributes = r3.ObjectAttributes()
    attributes.Name = obj.name
    attributes.ObjectColor = (*rgb_of(obj.display.color), 255)
    attributes.ColorSource = r3.ObjectColorSource.ColorFromObject
    attributes.SetUserString(METADATA_KEY, metadata_of(obj))
    return attributes


def export_3dm(design: Design, path: Path, object_name: str | None = None) -> ExportReport:
    r3 = require("rhino3dm", "Rhino .3dm", path)
    objects = select_objects(design, path, object_name)
    model = r3.File3dm()
    for obj in objects:
        attributes = _attributes(r3, obj)
        if design.description:          # rhino3dm cannot write document text: each object carries it
            attributes.SetUserString(DESCRIPTION_KEY, design.description)
        if isinstance(obj, PointObject):
            model.Objects.AddPoint(r3.Point3d(*obj.location), attributes)
        elif isinstance(obj, CurveObject):
            model.Objects.AddCurve(curve_to_rhino(obj.curve), attributes)
        else:
            model.Objects.AddSurface(surface_to_rhino(obj.surface), attributes)

    def write(tmp: Path) -> None:
        if not model.Write(str(tmp), ARCHIVE_VERSION):
            raise OSError(f"rhino3dm could not write {tmp.name}")

    write_atomically(path, write)
    return ExportReport(path, "Rhino 3dm", tuple(o.name for o in objects))


# ---------------------------------------------------------------------------- import
def _euclidean(homogeneous: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray | None]:
    if not rational:
        return homogeneous[..., :3], None
    w = homogeneous[..., 3]
    return homogeneous[..., :3] / w[..., None], w


def _exact_points(points: np.ndarray, raw: np.ndarray, metadata: dict[str, Any]) -> np.ndarray:
    """The exported Euclidean points of a rational object, where the metadata has them and they
    give exactly the file's homogeneous points; else ``points`` (from dividing by the weights).
    Wrapped copies of a closed object take the value of the point they repeat."""
    try:
        exact = np.asarray(metadata.get("points"), float)
        exact = np.concatenate([exact, np.zeros(exact.shape[:-1] + (3 - exact.shape[-1],))], axis=-1)
        if exact.ndim != points.ndim or any(m > c for m, c in zip(exact.shape[:-1], points.shape[:-1])):
            return points
    except (TypeError, ValueError, IndexError):
        return points
    rows = np.ix_(*[np.arange(c) % m for c, m in zip(points.shape[:-1], exact.shape[:-1])])
    candidate = exact[rows]
    same = np.all(candidate * raw[..., 3:] == raw[..., :3], axis=-1)
    if not same[tuple(slice(0, m) for m in exact.shape[:-1])].all():
        return points                    # edited in Rhino since: the file's geometry wins
    return np.where(same[..., None], candidate, points)


def _outer(metadata: dict[str, Any], axis: int | None) -> tuple[float, float] | None:
    outer: Any = metadata.get("outer_knots")
    try:
        pair = outer if axis is None else outer[axis]
        return float(pair[0]), float(pair[1])
    except (TypeError, IndexError, KeyError, ValueError):
        return None


def curve_from_rhino(geometry: Any, metadata: dict[str, Any]) -> BSplineCurve:
    p, count = geometry.Order - 1, len(geometry.Points)
    raw = np.array([[q.X, q.Y, q.Z, q.W] for q in (geometry.Points[i] for i in range(count))])
    points, weights = _euclidean(raw, geometry.IsRational)
    points = _exact_points(points, raw, metadata) if weights is not None else points
    onurbs = np.array([geometry.Knots[i] for i in range(len(geometry.Knots))])
    full = from_opennurbs_knots(onurbs, p, _outer(metadata, None))
    return curve_from_wrapped(points, weights, p, full, geometry.IsPeriodic, metadata)


def surface_from_rhino(geometry: Any, metadata: dict[str, Any]) -> BSplineSurface:
    p, q = geometry.OrderU - 1, geometry.OrderV - 1
    cu, cv = geometry.Points.CountU, geometry.Points.CountV
    raw = np.array([[(pt.X, pt.Y, pt.Z, pt.W) for pt in (geometry.Points[i, j] for j in range(cv))]
                    for i in range(cu)])
    net, weights = _euclidean(raw, geometry.IsRational)
    net = _exact_points(net, raw, metadata) if weights is not None else net
    fulls = [from_opennurbs_knots(np.array(k.ToList()), d, _outer(metadata, axis))
             for axis, (k, d) in enumerate(zip((geometry.KnotsU, geometry.KnotsV), (p, q)))]
    wanted = metadata.get("mode") or [None, None]
    closable = [(geometry.IsPeriodic(axis) or w == "closed") and wraps(raw, d, axis)
                for axis, (d, w) in enumerate(zip((p, q), wanted))]
    (mu, nu), (mv, nv) = (mode_and_count(f, d, c, ok, w)
                          for f, d, c, ok, w in zip(fulls, (p, q), (cu, cv), closable, wanted))
    given = metadata.get("knots_given")
    given = given if isinstance(given, list) and len(given) == 2 else [False, False]
    knots = (knots_or_generated(fulls[0], nu, p, mu, given[0] is True),
             knots_or_generated(fulls[1], nv, q, mv, given[1] is True))
    return BSplineSurface(net[:nu, :nv], (p, q), knots, None if weights is None else weights[:nu, :nv], (mu, mv))


def _color(r3: Any, attributes: Any) -> str | None:
    if attributes.ColorSource != r3.ObjectColorSource.ColorFromObject:
        return None
    return hex_color(attributes.ObjectColor[:3])


def _object_from_rhino(r3: Any, item: Any, index: int, notes: list[str]) -> DesignObject:
    geometry, attributes = item.Geometry, item.Attributes
    kind = "point" if isinstance(geometry, r3.Point) else "curve" if isinstance(geometry, r3.NurbsCurve) else "surface"
    metadata, found = checked_metadata(attributes.GetUserString(METADATA_KEY), kind)
    notes += found
    name = attributes.Name or metadata.get("name") or f"{kind} {index + 1}"
    color = _color(r3, attributes) or PALETTE[index % len(PALETTE)]
    if kind == "point":
        where = geometry.Location
        return point_object(name, (where.X, where.Y, where.Z), metadata, color, notes)
    if kind == "curve":
        return curve_object(name, curve_from_rhino(geometry, metadata), metadata, color, notes)
    return surface_object(name, surface_from_rhino(geometry, metadata), metadata, color, notes)


def _candidates(r3: Any, model: Any, skipped: list[tuple[str, str]], notes: list[str]
                ) -> Iterator[tuple[str, str, DesignObject]]:
    faces = [0]                                  # unnamed Brep faces so far ("face 3")
    for index, item in enumerate(model.Objects):
        found: list[str] = []
        label = f"object {index + 1}"
        try:
            name = item.Attributes.Name
            label = (name if len(name) <= 60 else name[:57] + "...") if name else label
            if isinstance(item.Geometry, r3.Brep):           # its faces, trimmed (core.exchange.rhino_breps)
                yield from _brep_faces(r3, item, name, notes, faces)
                continue
            if not isinstance(item.Geometry, (r3.NurbsCurve, r3.NurbsSurface, r3.Point)):
                skipped.append((label, f"{type(item.Geometry).__name__} is not a point or a NURBS curve or surface"))
                continue
            obj = _object_from_rhino(r3, item, index, found)
        except SplineError as exc:
            skipped.append((label, str(exc)))
            continue
        except Exception as exc:
            skipped.append((label, f"unreadable ({describe(exc)})"))
            continue
        notes += [f"{label}: {n}" for n in found]
        yield label, obj.name, obj


def _brep_faces(r3: Any, item: Any, name: str, notes: list[str], faces: list[int]
                ) -> Iterator[tuple[str, str, DesignObject]]:
    """A Brep's faces as "<name> face N" ("face N" without a name, numbered through the file:
    ``faces`` holds the count so far), the faces whose trims could not be kept in one note."""
    from .rhino_breps import brep_objects
    from .trim_import import trims_not_kept

    dropped: list[tuple[str, str]] = []
    for obj in brep_objects(r3, item.Geometry, name, _color(r3, item.Attributes), dropped,
                            first=1 if name else faces[0] + 1):
        faces[0] += 0 if name else 1
        yield obj.name, obj.name, obj
    notes += list(trims_not_kept(dropped))


def _description(model: Any) -> str:
    for item in model.Objects:
        text = item.Attributes.GetUserString(DESCRIPTION_KEY)
        if text:
            return str(text)
    return ""


def import_3dm(path: Path) -> ImportResult:
    r3 = require("rhino3dm", "Rhino .3dm", path)
    if not path.is_file():
        raise ExchangeError(f"{path}: no such file")
    skipped: list[tuple[str, str]] = []
    notes: list[str] = []
    probe(path, "Rhino .3dm", lambda: r3.File3dm.Read(str(path)))
    with ReaderGuard(path, "Rhino .3dm") as guard:
        model = r3.File3dm.Read(str(path))
        if model is None:
            raise ExchangeError(f"{path}: not a readable Rhino .3dm file")
        objects, skipped_more, mended = admit(_candidates(r3, model, skipped, notes))
        description = admitted_description(_description(model), notes)
    return ImportResult(Design(tuple(objects), description=description), tuple(skipped + skipped_more),
                        tuple(guard.notes() + notes + mended))
