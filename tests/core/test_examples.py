"""The seeds' examples are faithful to the seeds and say what they show."""
from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from core.design.examples import DEFAULT_EXAMPLE, EXAMPLES, helix, multiple_points_vs_knots, seed_circle_parametrisation
from core.design.io import (
    SCHEMA_PATH,
    SHIPPED_DIGESTS,
    DesignFileError,
    dumps,
    load_design,
    load_shipped,
    loads,
    shipped_digests,
    write_shipped_digests,
)
from core.design.model import Design
from core.design.resources import resource

SCHEMA = json.loads(SCHEMA_PATH.read_text())


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_every_example_has_a_one_line_description_naming_its_seed(name: str) -> None:
    description = EXAMPLES[name]().description
    assert re.match(r"^Seed 00[0-2]: \S", description) and "\n" not in description
    assert json.loads(dumps(EXAMPLES[name]()))["description"] == description


def test_description_round_trips_and_is_optional() -> None:
    design = Design(EXAMPLES["seven-point-cubic.json"]().objects, description="a note")
    assert loads(dumps(design)) == design
    plain = Design(design.objects)
    assert "description" not in json.loads(dumps(plain)) and loads(dumps(plain)).description == ""


def test_a_description_that_is_not_a_string_is_refused() -> None:
    data = json.loads(dumps(EXAMPLES["seven-point-cubic.json"]()))
    data["description"] = 3
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(data, SCHEMA)
    with pytest.raises(DesignFileError, match="description"):
        loads(json.dumps(data))


def test_multiple_points_keep_five_points_and_two_segments() -> None:
    a, b, c, knot, point = (o.curve for o in multiple_points_vs_knots().objects)
    for curve in (a, b, c):
        assert curve.control_points.shape[0] == 5 and curve.span_basis.spans.size == 2   # Q3, Q4
    base = a.control_points
    assert np.array_equal(b.control_points[2] - [8, 0, 0], base[1])
    assert np.array_equal(c.control_points[2] - [16, 0, 0], base[1])
    assert np.array_equal(c.control_points[3] - [16, 0, 0], base[1])
    assert knot.knots.tolist() == [0, 1, 2, 3, 4, 4, 4, 5, 6, 7, 8]
    # one polygon: the multiple-point curve's distinct points are the knot curve's points
    shifted = point.control_points - [8, 0, 0]
    distinct = shifted[np.r_[True, np.any(np.diff(shifted, axis=0) != 0, axis=1)]]
    assert np.array_equal(distinct, knot.control_points)
    # both interpolate K3, with and without the straight pieces either side
    k3 = knot.control_points[3]
    np.testing.assert_allclose(knot.evaluate([4.0])[0], k3, atol=1e-15)
    assert np.allclose(point.evaluate(point.knots[[6]])[0] - [8, 0, 0], k3)


def test_seed_circle_is_the_seeds_parametrisation() -> None:
    seed = seed_circle_parametrisation().objects[0].curve
    t = np.linspace(-1, 1, 401)
    expected = np.column_stack([2 * t / (1 + t**2), (1 - t**2) / (1 + t**2), np.zeros_like(t)])
    np.testing.assert_allclose(seed.evaluate(t), expected, atol=1e-15, rtol=0)


def test_helix_description_states_its_true_deviation() -> None:
    design = helix()
    stated = float(re.search(r"within (\S+) of the true helix", design.description).group(1))
    curve = design.objects[0].curve

    def distance(point: np.ndarray) -> float:
        guess = point[2] / 0.4
        foot = minimize_scalar(lambda s: np.sum((np.array([2 * np.cos(s), 2 * np.sin(s), 0.4 * s]) - point) ** 2),
                               bounds=(guess - 0.5, guess + 0.5), method="bounded", options={"xatol": 1e-10})
        return float(np.sqrt(foot.fun))

    measured = max(distance(q) for q in curve.evaluate(np.linspace(*curve.domain, 1201)))
    assert 0.7 * stated <= measured <= 1.05 * stated


SHIPPED = sorted(resource("examples").glob("*.json"))


def test_every_shipped_file_is_listed_meets_the_published_schema_and_reads_the_same_without_it() -> None:
    """load_shipped leaves the schema out for the files Knotwork ships, as shipped (start-up): this
    is the check it relies on."""
    assert len(SHIPPED) >= len(EXAMPLES)
    listed = (resource("examples") / SHIPPED_DIGESTS).read_text().splitlines()
    assert sorted(line.split("  ")[1] for line in listed) == [p.name for p in SHIPPED]
    folder = resource("examples")
    for path in SHIPPED:
        assert hashlib.sha256(path.read_bytes()).hexdigest() in shipped_digests(folder), \
            f"{path.name} changed: run python -m core.design.examples"
        jsonschema.validate(json.loads(path.read_text()), SCHEMA)
        assert load_shipped(path) == load_design(path)


@pytest.mark.parametrize("change", [
    lambda d: d.update(objects="none"),                         # a type the numbers' checks do not look at
    lambda d: d["objects"][0].update(colour="#ff0000"),           # an unknown field
    lambda d: d["objects"][0].pop("type"),                        # a required field missing
    lambda d: d["objects"][0].update(name=7),                     # a name that is not a string
    lambda d: d.update(camera={"position": [0, 0, 1]}),           # a camera without its other fields
])
def test_a_shipped_file_edited_where_installed_fails_as_any_file_does(tmp_path: Path, change: Any) -> None:
    data = json.loads((resource("examples") / DEFAULT_EXAMPLE).read_text())
    change(data)
    path = tmp_path / DEFAULT_EXAMPLE
    path.write_text(json.dumps(data))
    with pytest.raises(DesignFileError) as checked:
        load_design(path)
    (tmp_path / SHIPPED_DIGESTS).write_bytes((resource("examples") / SHIPPED_DIGESTS).read_bytes())
    with pytest.raises(DesignFileError) as shipped:
        load_shipped(path)
    assert shipped.value.errors == checked.value.errors


def test_a_listed_file_skips_the_schema_and_an_unlisted_one_does_not(tmp_path: Path, monkeypatch: Any) -> None:
    """The schema is left out exactly when the bytes are as listed: a copy of the default
    example beside the list reads without it, the same file with one byte more reads with it."""
    import core.design.io as io

    calls: list[object] = []
    monkeypatch.setattr(io, "schema_errors", lambda data: calls.append(data) or [])
    path = tmp_path / DEFAULT_EXAMPLE
    raw = (resource("examples") / DEFAULT_EXAMPLE).read_bytes()
    path.write_bytes(raw)
    write_shipped_digests(tmp_path)
    design = load_shipped(path)
    assert calls == []
    assert design == load_design(path) and len(calls) == 1
    calls.clear()
    path.write_bytes(raw + b"\n")
    load_shipped(path)
    assert len(calls) == 1
