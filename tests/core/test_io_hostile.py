"""Hostile design files: each family is refused with one line naming its place (or
loads and draws), special files never hang, and the schema and the numpy array checks agree."""
from __future__ import annotations

import json
import os
import threading
from pathlib import Path
from typing import Any, Callable

import jsonschema
import numpy as np
import pytest

from core.design.arrays import CURVE_ARRAYS, ArrayRefused, numeric_array
from core.design.io import DesignFileError, load_design, loads, read_design_bytes
from core.design.limits import drawable_camera
from core.design.schema import natural_key, published_schema

EXAMPLE = Path(__file__).resolve().parents[2] / "resources" / "examples" / "weight-five.json"


def example() -> dict[str, Any]:
    return json.loads(EXAMPLE.read_text())


def refusal(text: str) -> list[str]:
    with pytest.raises(DesignFileError) as info:
        loads(text)
    return info.value.errors


def mutated(change: Callable[[dict[str, Any]], Any]) -> str:
    data = example()
    change(data)
    return json.dumps(data)


def curve0(key: str, value: Any) -> Callable[[dict[str, Any]], Any]:
    return lambda d: d["objects"][0].__setitem__(key, value)


@pytest.mark.parametrize(("text", "starts"), [
    (mutated(lambda d: d["objects"][0]["control_points"][1].__setitem__(0, 10**309)),
     "objects[0].control_points[1][0]: must be a finite number, got an integer of 310 digits"),
    (mutated(lambda d: d["objects"][0]["display"].__setitem__("tube_radius", 10**400)),
     "objects[0].display.tube_radius: must be a finite number"),
    ('{"format": "knotwork-design", "version": 1, "objects": 5}', "objects: must be of type array, got 5"),
    ('{"format": "knotwork-design", "version": 1, "objects": [{"color": [1, 0, 0], "display": 3}]}', "objects[0]"),
    (mutated(curve0("knots", (np.array([0, 0, 0, 0, .25, .5, .75, 1, 1, 1, 1]) * 1e300).tolist())),
     "objects[0].knots[4]: |t| must be at most 1e+15"),
    (mutated(curve0("knots", [0, 0, 0, 0, 1e-300, .5, .75, 1, 1, 1, 1])),
     "objects[0].knots[4]: the knot span t[4] - t[3] = 1e-300 is shorter than 1e-12 of the domain"),
    (mutated(curve0("knots", [x * 1e-60 for x in range(11)])),
     "objects[0].knots: the domain"),
    (mutated(curve0("weights", [1e-320] * 7)), "objects[0].weights[0]: a weight must be from 1e-100 to 1e+100"),
    (mutated(curve0("weights", [1e10] + [1e-5] * 6)), "objects[0].weights: the largest weight 1e+10 is more than"),
    (mutated(lambda d: d["objects"][0]["control_points"][3].__setitem__(1, 1.7e308)),
     "objects[0].control_points[3][1]: |x| must be at most 1e+40"),
    (mutated(lambda d: d.__setitem__("camera", {"position": [0, 0, 1], "focal_point": [0, 0, 0]})),
     "camera: 'view_up': required field missing"),
    (mutated(lambda d: d.__setitem__("camera", {"position": [0, 0, 1e50], "focal_point": [0, 0, 0],
                                                "view_up": [0, 1, 0]})), "camera.position: must be finite"),
    (mutated(lambda d: d["objects"][0].__setitem__("name", "x" * 100_000)),
     "objects[0].name: must have at most 200 characters, got 100,000 characters"),
    (mutated(lambda d: d["objects"][0]["control_points"].__setitem__(2, [1, "2", 3])),
     'objects[0].control_points[2][1]: must be of type number, got "2"'),
    (mutated(lambda d: d["objects"][0]["control_points"].__setitem__(2, [1, True, 3])),
     "objects[0].control_points[2][1]: must be of type number, got true"),
    (mutated(lambda d: d["objects"][0]["control_points"].__setitem__(2, [1, 2])),
     "objects[0].control_points[2]: must have 3 entries like the rows before it"),
    (json.dumps({"format": "knotwork-design", "version": 2, "objects": [
        {"type": "surface", "name": "s", "degree": [3, 3], "mode": ["clamped", "clamped"],
         "control_points": np.zeros((30, 30, 3)).tolist(), "display": {"samples_per_span": 256}}]}),
     "objects[0].display.samples_per_span: 256 samples per span make 47,789,569 points, more than"),
    ('{"format": "knotwork-design", "version": 2, "objects": [], "camera": null, "camera": null}',
     'file: field "camera" is given twice'),
    (EXAMPLE.read_text().replace('"degree": 3', '"degree": 99, "degree": 3', 1),
     'objects[0]: field "degree" is given twice'),
    ('{"format": "knotwork-design", "version": 2, "objects": [{"x": ' + "7" * 5000 + "}]}",
     "file: an integer of more than 4300 digits at line 1 column 63"),
    ('{"format": "knotwork-design",\n "version": NaN}', "file: NaN is not a number JSON allows (numbers must be "
                                                        "finite) at line 2 column 13"),
])
def test_hostile_family_is_refused_with_its_place(text: str, starts: str) -> None:
    errors = refusal(text)
    assert any(e.startswith(starts) for e in errors), errors
    assert all("\n" not in e and len(e) < 400 for e in errors)


def test_errors_are_in_natural_order_and_capped() -> None:
    data = example()
    data["objects"] = [dict(data["objects"][0], name=f"c{i}", weights=[-1.0] * 7) for i in range(30)]
    errors = refusal(json.dumps(data))
    places = [e.split(":")[0] for e in errors]
    assert places[:3] == ["objects[0].weights[0]", "objects[1].weights[0]", "objects[2].weights[0]"]
    assert places.index("objects[2].weights[0]") < places.index("objects[10].weights[0]")
    assert len(errors) == 20
    assert sorted(["w[10]", "w[2]", "w[1]"], key=natural_key) == ["w[1]", "w[2]", "w[10]"]


def test_byte_order_mark_and_integral_float_samples_are_accepted() -> None:
    design = loads(b"\xef\xbb\xbf" + mutated(
        lambda d: d["objects"][0]["display"].__setitem__("samples_per_span", 32.0)).encode())
    assert design.objects[0].display.samples_per_span == 32
    assert isinstance(design.objects[0].display.samples_per_span, int)


def test_degenerate_camera_loads_but_is_not_drawn() -> None:
    design = loads(mutated(lambda d: d.__setitem__("camera", {"position": [0, 0, 1], "focal_point": [0, 0, 0],
                                                               "view_up": [0, 0, 2]})))
    assert design.camera is not None and drawable_camera(design.camera) is None
    good = loads(mutated(lambda d: d.__setitem__("camera", {"position": [0, 0, 1], "focal_point": [0, 0, 0],
                                                             "view_up": [0, 1, 0]})))
    assert drawable_camera(good.camera) == good.camera


def _load_in_thread(path: Path) -> list[str]:
    result: list[str] = []

    def run() -> None:
        try:
            load_design(path)
            result.append("loaded")
        except DesignFileError as exc:
            result.extend(exc.errors)

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    thread.join(20)
    assert not thread.is_alive(), f"loading {path} hung"
    return result


@pytest.mark.parametrize("make", [
    lambda tmp: Path("/dev/zero"),
    lambda tmp: Path("/dev/null"),
    lambda tmp: (os.mkfifo(tmp / "fifo"), tmp / "fifo")[1],
    lambda tmp: (os.symlink(tmp / "loop", tmp / "loop"), tmp / "loop")[1],
    lambda tmp: ((tmp / "empty.json").write_bytes(b""), tmp / "empty.json")[1],
])
def test_special_files_are_refused_without_hanging(tmp_path: Path, make) -> None:  # type: ignore[no-untyped-def]
    errors = _load_in_thread(make(tmp_path))
    assert len(errors) == 1 and errors[0].startswith("file:"), errors


def test_a_file_past_the_cap_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "big.json"
    path.write_bytes(b" " * 2048)
    with pytest.raises(DesignFileError, match="larger than"):
        read_design_bytes(path, limit=1024)
    assert read_design_bytes(path, limit=2048) == b" " * 2048


@pytest.mark.parametrize("seed", range(40))
def test_numpy_array_checks_agree_with_the_published_schema(seed: int) -> None:
    """A random (often broken) control point array: the schema refuses it iff the numpy check
    refuses it for a schema rule (rectangularity and range are the loader's extra rules)."""
    rng = np.random.default_rng(seed)
    rows = [[float(x) for x in rng.normal(size=3)] for _ in range(int(rng.integers(0, 5)))]
    for _ in range(int(rng.integers(0, 3))):
        if rows:
            i = int(rng.integers(len(rows)))
            rows[i] = [rng.choice(np.array(["a", None, True, 1.5, [1.0]], dtype=object)) for _ in range(3)] \
                if rng.random() < 0.5 else rows[i][: int(rng.integers(0, 5))] + [0.0] * int(rng.integers(0, 3))
    schema = {"$defs": published_schema()["$defs"], "$ref": "#/$defs/curve_points"}
    schema_ok = jsonschema.Draft202012Validator(schema).is_valid(rows)
    try:
        numeric_array(rows, CURVE_ARRAYS["control_points"], "p")
        numpy_ok = True
    except ArrayRefused as exc:
        numpy_ok = "rectangular" in str(exc)
    assert schema_ok == numpy_ok, rows
