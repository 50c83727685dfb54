"""Point objects in the design: the value, the file (format version 4, written only when a point
is there), the migration of older files, the schema and the loader's refusals."""
from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from core.design.io import MIGRATIONS, VERSION, dumps, load_design, loads, save_design
from core.design.model import (
    CurveObject,
    Design,
    PointDisplay,
    PointLocationError,
    PointObject,
    same_structure,
    with_point,
)
from core.design.schema import validator
from core.errors import DesignFileError, WeightError
from core.geometry.curve import BSplineCurve


def _curve() -> CurveObject:
    return CurveObject("c", BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 0, 0]], 3))


def _file(objects: list[dict], version: int = 4) -> str:
    return json.dumps({"format": "knotwork-design", "version": version, "objects": objects})


POINT = {"type": "point", "name": "p", "location": [1.5, -2.0, 0.25]}


def test_a_point_is_an_immutable_value_with_one_location() -> None:
    p = PointObject("p", np.array([1, 2, 3]), PointDisplay("#AA0000"))
    assert p.location == (1.0, 2.0, 3.0) and all(type(c) is float for c in p.location)
    assert p.display.color == "#aa0000" and p.kind == "point" and p.directions == ()
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.location = (0.0, 0.0, 0.0)  # type: ignore[misc]
    moved = with_point(p, 0, [4, 5, 6])
    assert moved.location == (4.0, 5.0, 6.0) and p.location == (1.0, 2.0, 3.0)
    assert np.array_equal(moved.points3d(), [[4.0, 5.0, 6.0]]) and same_structure(p, moved)
    assert moved == PointObject("p", (4, 5, 6), PointDisplay("#aa0000"))


@pytest.mark.parametrize("location, rule", [((1, 2), "3 finite numbers"), ((0, np.nan, 0), "3 finite numbers"),
                                            ((0, 0, np.inf), "3 finite numbers"), ("abc", "3 numbers")])
def test_a_bad_location_is_refused_naming_the_field(location, rule) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(PointLocationError, match=rf"^location: must be {rule}"):
        PointObject("p", location)


def test_a_point_has_no_weight_and_no_second_point() -> None:
    p = PointObject("p", (0, 0, 0))
    with pytest.raises(WeightError, match="^weight: a point object has no weight"):
        p.with_point_weights([0], [2.0])
    with pytest.raises(Exception, match=r"^point: must be an index 0\.\.0, got 1"):
        p.flat_of(1)


def test_round_trip_through_a_file_is_exact_and_byte_identical(tmp_path) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(7)
    points = tuple(PointObject(f"intersection {i + 1}", tuple(rng.normal(size=3) * 10.0 ** rng.integers(-8, 8)),
                               PointDisplay("#2ca02c", visible=bool(i % 2))) for i in range(5))
    design = Design((_curve(),) + points)
    path = tmp_path / "points.json"
    save_design(design, path)
    again = load_design(path)
    assert again == design
    assert [o.location for o in again.objects[1:]] == [o.location for o in points]      # bit for bit
    assert dumps(again) == path.read_text(encoding="utf-8")
    data = json.loads(path.read_text(encoding="utf-8"))
    assert data["version"] == 4 == VERSION
    assert list(validator("published").iter_errors(data)) == []                          # the published schema


def test_a_design_without_points_is_still_written_as_version_2() -> None:
    assert json.loads(dumps(Design((_curve(),))))["version"] == 2
    assert json.loads(dumps(Design((_curve(), PointObject("p", (0, 0, 0))))))["version"] == 4


def test_older_versions_migrate_and_newer_ones_are_refused() -> None:
    assert 3 in MIGRATIONS
    curve = json.loads(dumps(Design((_curve(),))))["objects"]
    for version in (2, 3):
        assert loads(_file(curve, version)) == Design((_curve(),))
    with pytest.raises(DesignFileError, match="newer than this Knotwork reads \\(up to 4\\)"):
        loads(_file([POINT], 5))


@pytest.mark.parametrize("change, error", [
    (lambda p: p.update(location=[1.0, 2.0]), "objects[0].location: must have at least 3 entries, got 2"),
    (lambda p: p.update(location=[1.0, "x", 2.0]), "objects[0].location[1]: must be of type number"),
    (lambda p: p.pop("location"), "objects[0]: 'location': required field missing"),
    (lambda p: p.update(location=[0.0, 1e41, 0.0]), "objects[0].location[1]: must be a finite number of at most 1e+40"),
    (lambda p: p.update(display={"color": "red"}), "objects[0].display.color: must match"),
    (lambda p: p.update(degree=3), "objects[0]: unknown field: 'degree' was unexpected"),
    (lambda p: p.update(name=""), "objects[0].name: must have at least 1 characters"),
])
def test_bad_point_entries_give_one_clear_error(change, error) -> None:  # type: ignore[no-untyped-def]
    entry = json.loads(json.dumps(POINT))
    change(entry)
    with pytest.raises(DesignFileError) as info:
        loads(_file([entry]))
    assert any(e.startswith(error) for e in info.value.errors), info.value.errors


def test_a_point_name_must_be_unique_like_any_object_name() -> None:
    with pytest.raises(DesignFileError, match="is already used by objects\\[0\\]"):
        loads(_file([POINT, dict(POINT, location=[0, 0, 0])]))
