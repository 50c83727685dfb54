"""The public scripting module: verbs by object name, one undo step each, refusals that change
nothing, exact Python literals, and the echo that replays byte for byte."""
from __future__ import annotations

import struct
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import knotwork
from core import BSplineCurve, insert_knot, split
from core.design.io import load_design
from core.design.model import CurveObject, Design
from core.errors import SplineError
from knotwork.echo import step_lines, text_of
from knotwork.lines import literal

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "resources" / "examples"
EPS = np.finfo(float).eps


@pytest.fixture
def session() -> knotwork.MemorySession:
    s = knotwork.MemorySession(load_design(EXAMPLES / "seven-point-cubic.json"))
    with knotwork.use(s):
        yield s


def test_a_float_literal_reads_back_to_the_same_bits() -> None:
    rng = np.random.default_rng(3)
    values = list(struct.unpack("<64d", rng.bytes(8 * 64))) + [0.1, -0.0, 5e-324, 1.7976931348623157e308]
    values = [v for v in values if np.isfinite(v)]
    for value in values:
        back = eval(literal(value))
        assert struct.pack("<d", back) == struct.pack("<d", value)
    assert eval(literal(np.array([[0.1, 2.0]]))) == [[0.1, 2.0]]
    assert literal("seed cubic") == '"seed cubic"' and eval(literal('a "quoted"\n name')) == 'a "quoted"\n name'


def test_insert_knot_by_name_is_cores_insertion_and_one_undo_step(session: knotwork.MemorySession) -> None:
    before = session.design()
    knotwork.insert_knot("seed cubic", 0.3, multiplicity=2)
    expected = insert_knot(before.objects[0].curve, 0.3, times=2)
    assert knotwork.curve("seed cubic") == expected
    assert session.log == ['knotwork.insert_knot("seed cubic", 0.3, multiplicity=2)']
    knotwork.undo()
    assert session.design() is before
    knotwork.redo()
    assert knotwork.curve("seed cubic") == expected


def test_a_refusal_changes_nothing_and_says_the_field(session: knotwork.MemorySession) -> None:
    before = session.design()
    with pytest.raises(SplineError, match=r"value: must lie in the domain"):
        knotwork.insert_knot("seed cubic", 2.0)
    with pytest.raises(knotwork.ObjectNameError, match=r"no object named 'other'.*'seed cubic'"):
        knotwork.reverse("other")
    with pytest.raises(SplineError, match=r"weights\[2\]: must be finite and > 0"):
        knotwork.set_weight("seed cubic", [1, 2], [1.0, -1.0])
    with pytest.raises(knotwork.DirectionError):
        knotwork.elevate_degree("seed cubic", direction="v")
    assert session.design() is before and session.log == []


def test_a_step_is_one_undo_step_and_is_undone_whole_on_an_error(session: knotwork.MemorySession) -> None:
    before = session.design()
    with knotwork.step("two"):
        knotwork.move_points("seed cubic", [3], (0.5, 0, 0))
        knotwork.set_weight("seed cubic", 3, 2.0)
    knotwork.undo()
    assert session.design() is before
    with pytest.raises(SplineError):
        with knotwork.step("fails"):
            knotwork.move_points("seed cubic", [3], (0.5, 0, 0))
            knotwork.insert_knot("seed cubic", 9.0)
    assert session.design() is before
    with pytest.raises(knotwork.HistoryError, match="only 0 step"):
        knotwork.undo(2)


def test_move_points_adds_the_offset_exactly(session: knotwork.MemorySession) -> None:
    start = knotwork.curve("seed cubic").control_points.copy()
    knotwork.move_points("seed cubic", [1, 3], (0.1, -0.2, 0.0))
    moved = knotwork.curve("seed cubic").control_points
    np.testing.assert_array_equal(moved[[1, 3]], start[[1, 3]] + np.array([0.1, -0.2, 0.0])[: start.shape[1]])
    np.testing.assert_array_equal(moved[[0, 2, 4, 5, 6]], start[[0, 2, 4, 5, 6]])


def test_split_keeps_the_shape_and_names_the_second_piece(session: knotwork.MemorySession) -> None:
    curve = knotwork.curve("seed cubic")
    name = knotwork.split("seed cubic", 0.4)
    assert name == "seed cubic 2" and knotwork.names() == ["seed cubic", "seed cubic 2"]
    first, second = split(curve, 0.4)
    assert knotwork.curve(0) == first and knotwork.curve(1) == second
    knotwork.undo()
    assert knotwork.names() == ["seed cubic"]


def test_duplicate_names_are_refused_and_positions_work() -> None:
    c = BSplineCurve([[0.0, 0], [1, 1], [2, 0]], 2)
    s = knotwork.MemorySession(Design((CurveObject("twin", c), CurveObject("twin", c))))
    with knotwork.use(s):
        with pytest.raises(knotwork.ObjectNameError, match="2 objects are named 'twin'"):
            knotwork.reverse("twin")
        knotwork.reverse(1)
        assert s.log == ["knotwork.reverse(1)"]
        knotwork.rename(0, "first")
        with pytest.raises(knotwork.ObjectNameError, match="'first' is already used"):
            knotwork.rename("twin", "first")


def _snapshot(design: Design, ids: list[int] | None = None) -> tuple:
    ids = ids or list(range(1, len(design.objects) + 1))
    return tuple(zip(ids, design.objects))


def test_the_echo_reads_verbs_off_changes_and_replays_them_exactly() -> None:
    design = load_design(EXAMPLES / "seven-point-cubic.json")
    obj = design.objects[0]
    cases = {
        "move_points": obj.with_points([2], obj.points3d()[[2]] + [0.25, 0.5, 0.0]),
        "set_weight": obj.with_point_weights([4], [3.0]),
        "set_display": replace(obj, display=replace(obj.display, show_hull=True)),
        "rename": replace(obj, name="renamed"),
        "insert_knot": obj.with_geometry(insert_knot(obj.curve, 0.625, times=2)),
        "elevate_degree": obj.with_geometry(knotwork_elevate(obj)),
        "reverse": obj.with_geometry(core_reverse(obj)),
    }
    for verb, new in cases.items():
        lines = step_lines(_snapshot(design), _snapshot(Design((new,))))
        assert lines[0].startswith(f"knotwork.{verb}("), (verb, lines)
        assert text_of(knotwork.echo.replay(design, lines)) == text_of(Design((new,)))


def test_a_change_no_verb_describes_is_echoed_as_exact_data() -> None:
    design = load_design(EXAMPLES / "seven-point-cubic.json")
    obj = design.objects[0]
    new = obj.with_geometry(obj.curve.with_degree(2))
    other = CurveObject("added", BSplineCurve([[0.1, 0.2], [1 / 3, 1.0], [2.0, np.pi]], 2))
    lines = step_lines(_snapshot(design), ((1, new), (7, other)), text="Two changes")
    assert lines[0] == 'with knotwork.step("Two changes"):' and "replace_object" in lines[1]
    assert text_of(knotwork.echo.replay(design, lines)) == text_of(Design((new, other)))


def knotwork_elevate(obj: CurveObject) -> BSplineCurve:
    from core import elevate_degree

    return elevate_degree(obj.curve)


def core_reverse(obj: CurveObject) -> BSplineCurve:
    from core import reverse

    return reverse(obj.curve)
