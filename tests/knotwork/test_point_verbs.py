"""The scripting verbs on point objects: add_point, the point verbs (move, set, hide, rename,
duplicate, delete) work on its one point; the knot and degree verbs refuse with the reason and
change nothing; the echo of a change that adds or moves points replays exactly."""
from __future__ import annotations

from dataclasses import replace

import pytest

import knotwork
from core.design.model import Design, PointDisplay, PointObject
from core.errors import SplineError, WeightError
from knotwork.echo import step_lines, text_of


@pytest.fixture
def session() -> knotwork.MemorySession:
    s = knotwork.MemorySession(Design((PointObject("p", (1.0, 2.0, 3.0)),)))
    with knotwork.use(s):
        yield s


def test_add_and_move_a_point(session) -> None:  # type: ignore[no-untyped-def]
    name = knotwork.add_point((0.5, 0.25, 1 / 3), name="corner")
    assert knotwork.get(name).location == (0.5, 0.25, 1 / 3)
    knotwork.move_points("corner", 0, (1.0, 0.0, -1.0))
    assert knotwork.get("corner").location == (1.5, 0.25, 1 / 3 - 1.0)
    knotwork.set_points("p", [0], [(4.0, 5.0, 6.0)])
    assert knotwork.get("p").location == (4.0, 5.0, 6.0)
    assert knotwork.duplicate("p") == "p copy" and knotwork.get("p copy").location == (4.0, 5.0, 6.0)
    knotwork.hide("p copy")
    assert not knotwork.get("p copy").display.visible
    knotwork.delete("p copy")
    assert knotwork.names() == ["p", "corner"]
    # the line that does it again, exact (the palette's colour after one object)
    assert session.log[0] == 'knotwork.add_point([0.5, 0.25, 0.3333333333333333], name="corner", color="#d62728")'
    again = knotwork.MemorySession(Design((PointObject("p", (1.0, 2.0, 3.0)),)))
    with knotwork.use(again):
        exec(session.log[0], {"knotwork": knotwork})
        assert knotwork.get("corner") == PointObject("corner", (0.5, 0.25, 1 / 3), PointDisplay("#d62728"))


@pytest.mark.parametrize("verb, args, error", [
    ("insert_knot", (0.5,), "object: p is a point object; it has no knots, degree or direction"),
    ("elevate_degree", (), "object: p is a point object"),
    ("reverse", (), "object: p is a point object"),
    ("split", (0.5,), "object: p is a point object"),
    ("explode", (), "object: p is a point; only curves explode"),
    ("curve", (), "object: p is a point, not a curve"),
    ("surface", (), "object: p is a point, not a surface"),
    ("extrude", ((0, 0, 1),), "curves: p is a point, not a curve"),
])
def test_curve_and_surface_verbs_refuse_a_point_and_change_nothing(session, verb, args, error) -> None:  # type: ignore[no-untyped-def]
    before = knotwork.design()
    with pytest.raises(SplineError, match=f"^{error}"):
        getattr(knotwork, verb)("p", *args)
    assert knotwork.design() == before and session.log == []


def test_a_point_has_no_weight_to_set(session) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(WeightError, match="^weight: a point object has no weight"):
        knotwork.set_weight("p", [0], 2.0)


def test_the_echo_of_added_and_moved_points_replays_exactly() -> None:
    design = Design((PointObject("p", (1.0, 2.0, 3.0)),))
    moved = replace(design.objects[0], location=(1 / 3, 2.0, 3.0))
    added = PointObject("intersection 1", (0.1, 0.2, 0.30000000000000004), PointDisplay("#d62728"))
    lines = step_lines(((1, design.objects[0]),), ((1, moved), (2, added)), text="Intersect")
    assert text_of(knotwork.echo.replay(design, lines)) == text_of(Design((moved, added)))
