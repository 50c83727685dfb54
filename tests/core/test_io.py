"""Design files: round trips, every loader rule with its message, atomic saves, versions."""
from __future__ import annotations

import json
import os
import re
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core import BSplineCurve, BSplineSurface
from core.design.examples import EXAMPLES
from core.design.io import (
    SCHEMA_PATH,
    DesignFileError,
    design_to_dict,
    dumps,
    load_design,
    loads,
    save_design,
)
from core.design.model import Camera, CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject

from .strategies import curves

EXAMPLES_DIR = Path(__file__).resolve().parents[2] / "resources" / "examples"
SCHEMA = json.loads(SCHEMA_PATH.read_text())


@st.composite
def surfaces(draw: st.DrawFn) -> BSplineSurface:
    p, q = draw(st.integers(1, 4)), draw(st.integers(1, 4))
    nu, nv = draw(st.integers(p + 1, p + 4)), draw(st.integers(q + 1, q + 4))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    modes = (draw(st.sampled_from(["open", "clamped", "closed"])), draw(st.sampled_from(["open", "clamped", "closed"])))
    w = rng.uniform(0.1, 9, (nu, nv)) if draw(st.booleans()) else None
    return BSplineSurface(rng.normal(size=(nu, nv, 3)) * 10 ** rng.uniform(-5, 5), (p, q), weights=w, mode=modes)


@st.composite
def designs(draw: st.DrawFn) -> Design:
    objects = []
    count = draw(st.integers(0, 4))
    for k in range(count):
        color = "#" + "".join(draw(st.sampled_from("0123456789abcdef")) for _ in range(6))
        if draw(st.booleans()):
            curve = draw(curves())
            if draw(st.booleans()) and curve.mode != "closed":
                inner = np.sort(np.random.default_rng(k).random(curve.knots.size - 2 * (curve.degree + 1)))
                knots = np.concatenate([[0] * (curve.degree + 1), inner, [1] * (curve.degree + 1)])
                curve = curve.with_mode("clamped").with_knots(knots)
            radii = tuple(np.random.default_rng(k).uniform(0.01, 2, curve.control_points.shape[0])) \
                if draw(st.booleans()) else None
            display = CurveDisplay(color=color, show_hull=draw(st.booleans()),
                                   samples_per_span=draw(st.integers(1, 64)), radii=radii,
                                   tube_radius=draw(st.floats(0, 3)))
            objects.append(CurveObject(f"curve {k}", curve, display))
        else:
            display_s = SurfaceDisplay(color=color, color_mode=draw(st.sampled_from(["plain", "gaussian", "checker"])),
                                       opacity=draw(st.floats(0.05, 1.0)))
            objects.append(SurfaceObject(f"surface {k}", draw(surfaces()), display_s))
    camera = None
    if draw(st.booleans()):
        f = st.floats(-1e6, 1e6, allow_nan=False)
        camera = Camera((draw(f), draw(f), draw(f)), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    return Design(tuple(objects), camera)


@given(designs())
@pytest.mark.slow
def test_design_json_design_is_identity_and_bytes_are_stable(design: Design) -> None:
    text = dumps(design)
    again = loads(text)
    assert again == design
    assert dumps(again) == text
    jsonschema.validate(json.loads(text), SCHEMA)


def test_floats_round_trip_exactly(tmp_path: Path) -> None:
    pts = np.array([[0.1, 1 / 3, 2.0 ** -1074], [1e40, -0.0, np.pi], [np.nextafter(1, 2), 7e-300, 5.0],
                    [1.0, 2.0, 3.0]])
    design = Design((CurveObject("c", BSplineCurve(pts, 3)),))
    path = tmp_path / "f.json"
    save_design(design, path)
    first = path.read_bytes()
    loaded = load_design(path)
    np.testing.assert_array_equal(loaded.objects[0].curve.control_points, pts)
    save_design(loaded, path)
    assert path.read_bytes() == first


def _example_dict() -> dict:
    return json.loads((EXAMPLES_DIR / "weight-five.json").read_text())


@pytest.mark.parametrize(("mutate", "message"), [
    (lambda d: d["objects"][1]["weights"].__setitem__(5, -1.0), "objects[1].weights[5]: must be > 0, got -1.0"),
    (lambda d: d["objects"][1].__setitem__("degree", 11), "objects[1].degree: must be <= 10, got 11"),
    (lambda d: d["objects"][1].__setitem__("degree", 2.5), "objects[1].degree: must be of type integer"),
    (lambda d: d["objects"][1].__setitem__("mode", "loop"), "objects[1].mode: must be one of"),
    (lambda d: d["objects"][1].__setitem__("knots", [0, 0, 1]), "objects[1].knots: must have n + p + 1"),
    (lambda d: d["objects"][1].__setitem__("knots", [0, 0, 0, 0, 0.7, 0.2, 0.9, 1, 1, 1, 1]),
     "objects[1].knots[5]: knots must be non-decreasing"),
    (lambda d: d["objects"][1].update(degree=2, knots=[0, 0, 0, .5, .5, .5, .8, 1, 1, 1]),
     "objects[1].knots: interior knot 0.5 has multiplicity 3, at most p = 2"),
    (lambda d: d["objects"][1].__setitem__("control_points", d["objects"][1]["control_points"][:3]),
     "objects[1].control_points: degree 3 needs at least 4"),
    (lambda d: d["objects"][1]["weights"].pop(), "objects[1].weights: must have shape (7,)"),
    (lambda d: d["objects"][1]["control_points"].__setitem__(2, [1, 2, 3, 4]),
     "objects[1].control_points[2]: must have at most 3 entries"),
    (lambda d: d["objects"][1]["display"].__setitem__("color", "red"), "objects[1].display.color: must match"),
    (lambda d: d["objects"][1]["display"].__setitem__("radii", [1.0, 2.0]), "objects[1].radii: must have one radius"),
    (lambda d: d["objects"][1].__setitem__("name", d["objects"][0]["name"]),
     "objects[1].name: 'all weights 1' is already used"),
    (lambda d: d["objects"][1].pop("mode"), "objects[1]: 'mode': required field missing"),
    (lambda d: d["objects"][1].__setitem__("colour", 1), "objects[1]: unknown field: 'colour' was unexpected"),
    (lambda d: d.__setitem__("format", "svg"), "format: must be 'knotwork-design'"),
    (lambda d: d.__setitem__("version", 99), "version: this file is format version 99, newer than"),
    (lambda d: d.__setitem__("version", "2"), "version: must be an integer"),
    (lambda d: d.__setitem__("objects", {}), "objects: must be of type array"),
])
def test_each_rule_names_its_place(mutate, message: str) -> None:  # type: ignore[no-untyped-def]
    data = _example_dict()
    mutate(data)
    with pytest.raises(DesignFileError) as info:
        loads(json.dumps(data))
    assert any(e.startswith(message) for e in info.value.errors), info.value.errors


@pytest.mark.parametrize(("text", "message"), [
    ('{"format": "knotwork-design", "version": 2, "objects": [', "file: not valid JSON"),
    ("hello", "file: not valid JSON"),
    ('{"x": NaN}', "file: NaN is not a number JSON allows"),
    ('{"x": -Infinity}', "file: -Infinity is not a number JSON allows"),
    ('{"x": 1e999}', "file: number 1e999 is too large"),
    ("[" * 200000, "file: nested too deeply"),
    ("[1, 2]", "file: must be a JSON object"),
    ('{"x": ' + "9" * 5000 + "}", "file: "),
])
def test_malformed_text_gets_one_clear_message(text: str, message: str) -> None:
    with pytest.raises(DesignFileError) as info:
        loads(text)
    assert info.value.errors[0].startswith(message), info.value.errors


def test_not_utf8_and_missing_files(tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(DesignFileError, match="not UTF-8"):
        load_design(bad)
    with pytest.raises(DesignFileError, match="does not exist"):
        load_design(tmp_path / "missing.json")
    with pytest.raises(DesignFileError, match="is a folder"):
        load_design(tmp_path)


def test_version_1_is_migrated() -> None:
    data = _example_dict()
    data["version"] = 1
    for obj in data["objects"]:
        obj.pop("display")
        obj["color"] = [1.0, 0.0, 0.5]
    design = loads(json.dumps(data))
    assert design.objects[0].display.color == "#ff0080"


def test_atomic_save_keeps_the_old_file_when_writing_fails(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "design.json"
    first = EXAMPLES["seven-point-cubic.json"]()
    save_design(first, path)
    before = path.read_bytes()

    def broken_fsync(fd: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", broken_fsync)
    with pytest.raises(OSError):
        save_design(EXAMPLES["helix.json"](), path)
    monkeypatch.undo()
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["design.json"]      # no temporary left behind
    save_design(EXAMPLES["helix.json"](), path)
    assert (tmp_path / "design.json.bak").read_bytes() == before
    assert load_design(path) == EXAMPLES["helix.json"]()


NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?")


def assert_same_but_float_noise(committed: str, generated: str, name: str) -> None:
    """The text with every number masked must be identical; the numbers must agree to 1e-12 of
    the file's scale (the interpolation solve differs in the last digits between numpy builds)."""
    stale = f"{name} is stale: run python -m core.design.examples"
    assert NUMBER.sub("#", committed) == NUMBER.sub("#", generated), stale
    old, new = (np.array([float(x) for x in NUMBER.findall(t)]) for t in (committed, generated))
    scale = max(1.0, float(np.abs(new).max(initial=0.0)))
    np.testing.assert_allclose(old, new, rtol=1e-12, atol=1e-12 * scale,
                               err_msg=f"{name} is stale: run python -m core.design.examples")


@pytest.mark.slow
def test_committed_examples_match_their_generator_and_the_schema() -> None:
    for name, build in EXAMPLES.items():
        text = (EXAMPLES_DIR / name).read_text()
        assert_same_but_float_noise(text, dumps(build()), name)
        jsonschema.validate(json.loads(text), SCHEMA)
    assert sorted(p.name for p in EXAMPLES_DIR.glob("*.json")) == sorted(EXAMPLES)


def test_file_states_knot_convention_and_closed_objects_store_user_points() -> None:
    data = design_to_dict(EXAMPLES["closed-cubic.json"]())
    assert "n + p + 1" in data["knot_convention"]
    assert len(data["objects"][0]["control_points"]) == 7
