"""Trimmed faces of parts built in OpenCASCADE, read the way the STEP / IGES importer reads them
(NURBS conversion with the pcurves carried, loops from the wires), against OCCT itself:
areas against ``BRepGProp``, holes against the faces' inner wires, random (u, v) points against
``BRepClass_FaceClassifier``."""
from __future__ import annotations

from typing import Any

import numpy as np
import pytest

pytest.importorskip("OCP")

from core.design.model import SurfaceObject, TrimmedSurfaceObject
from core.exchange.occt_document import _face_data
from core.exchange.occt_knots import surface_from_data
from core.exchange.occt_trims import nurbs_face
from core.exchange.trim_import import trimmed_of_data
from core.trim.area import trimmed_area
from core.trim.classify import INSIDE, ON, OUTSIDE, classify
from core.trim.model import TrimmedSurface, domain_loop

from .trimmed_parts import PARTS, faces, holes, occt_area, occt_states

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

#: OCCT's integration accuracy asked for; its own error estimate is added to the allowance
OCCT_EPS = 1e-10
#: our Green's-theorem quadrature's relative tolerance (core.trim.area)
OUR_RTOL = 1e-11


def knotwork_face(face: Any) -> SurfaceObject:
    data, trim, note = _face_data(face)
    assert note is None
    plain = SurfaceObject("face", surface_from_data(data))
    return plain if trim is None else trimmed_of_data(plain, trim)


def trimmed_value(obj: SurfaceObject) -> TrimmedSurface:
    if isinstance(obj, TrimmedSurfaceObject):
        return obj.trimmed
    return TrimmedSurface(obj.surface, domain_loop(obj.surface))


@pytest.mark.parametrize("name", sorted(PARTS))
def test_every_face_has_occts_area_and_the_part_its_holes(name: str) -> None:
    shape = PARTS[name]()
    total, kept_holes = 0.0, 0
    for face in faces(shape):
        obj = knotwork_face(face)
        ours = trimmed_area(trimmed_value(obj), OUR_RTOL)
        theirs, error = occt_area(face, OCCT_EPS)
        allowance = (OCCT_EPS + OUR_RTOL) * theirs + 10 * abs(error) + 1e-13 * theirs
        assert ours == pytest.approx(theirs, rel=0, abs=allowance), name
        total += ours
        kept_holes += len(obj.inner) if isinstance(obj, TrimmedSurfaceObject) else 0
    whole, error = occt_area(shape, OCCT_EPS)
    assert total == pytest.approx(whole, rel=2 * (OCCT_EPS + OUR_RTOL), abs=10 * abs(error))
    assert kept_holes == holes(shape)


def test_the_filleted_block_keeps_its_two_holes_and_trims_only_its_drilled_faces() -> None:
    shape = PARTS["block"]()
    objects = [knotwork_face(f) for f in faces(shape)]
    trimmed = [o for o in objects if isinstance(o, TrimmedSurfaceObject)]
    assert len(objects) == 27 and len(trimmed) == 2 and all(len(o.inner) == 1 for o in trimmed)
    assert sum(trimmed_area(trimmed_value(o)) for o in objects) == pytest.approx(5254.0529, abs=1e-4)


@pytest.mark.parametrize("name", sorted(PARTS))
def test_random_points_are_classified_as_occts_face_classifier_does(name: str) -> None:
    rng = np.random.default_rng(38)
    compared = 0
    for face in faces(PARTS[name]()):
        obj = knotwork_face(face)
        if not isinstance(obj, TrimmedSurfaceObject):
            continue
        converted = nurbs_face(face)
        (u0, u1), (v0, v1) = obj.surface.domain
        uv = np.column_stack([rng.uniform(u0, u1, 300), rng.uniform(v0, v1, 300)])
        size = max(u1 - u0, v1 - v0)
        tol = 1e-7 * size
        ours = classify(obj.trimmed, uv[:, 0], uv[:, 1], tol)
        theirs = occt_states(converted, uv, tol)
        sure = (ours != ON) & (theirs != 0)
        assert np.array_equal(ours[sure], theirs[sure])
        assert (ours == INSIDE).any() and (ours == OUTSIDE).any()
        compared += int(sure.sum())
    assert compared > 0


def test_points_on_a_hole_edge_are_on_the_boundary() -> None:
    shape = PARTS["plate"]()
    for face in faces(shape):
        obj = knotwork_face(face)
        if isinstance(obj, TrimmedSurfaceObject) and obj.inner:
            hole = obj.inner[0].curves[0]
            t = np.linspace(*hole.domain, 7)
            uv = hole.evaluate(t)
            size = obj.trimmed.domain_size
            assert (classify(obj.trimmed, uv[:, 0], uv[:, 1], 1e-9 * size) == ON).all()
            # a step of 1e-6 of the domain across the edge, along the normal in (u, v)
            d = hole.derivatives(t, 1)[1]
            normal = np.column_stack([d[:, 1], -d[:, 0]]) / np.linalg.norm(d, axis=1)[:, None]
            sides = [classify(obj.trimmed, *(uv + s * 1e-6 * size * normal).T, 1e-9 * size) for s in (1, -1)]
            assert {int(sides[0][0]), int(sides[1][0])} == {INSIDE, OUTSIDE}
            return
    raise AssertionError("the plate has no face with a hole")
