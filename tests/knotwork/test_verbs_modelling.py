"""The modelling verbs (surfaces from curves, curve to curve) and the echo of added objects:
each verb is the core routine the editor's command calls, with the command's defaults, one
undo step, named sources; refusals name the field and change nothing; an added object (the Add
menu, a paste) is echoed as ``duplicate`` / ``add_curve`` / ``add_surface`` / ``add_point``,
replaying to the same design file text, and as the exact form only where no verb gives it."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import knotwork
from core import (
                    BSplineCurve,
                    BSplineSurface,
                    blend,
                    coons,
                    extend,
                    extrude,
                    gordon,
                    join,
                    loft,
                    match,
                    offset,
                    revolve,
                    ruled,
                    split,
                    sweep,
)
from core.construct.boundary import arrange_boundary, box_size, nearest_ends
from core.construct.loft_guides import loft_guided
from core.design.io import object_to_dict
from core.design.model import CurveDisplay, CurveObject, Design, PointObject, SurfaceDisplay, SurfaceObject
from core.errors import SplineError
from knotwork.echo import replay, step_lines, text_of


def _net() -> np.ndarray:
    u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    return np.stack([u, v, 0.3 * np.sin(u) * np.cos(v)], axis=-1)


def _design() -> Design:
    net = _net()
    loop = {"u0": net[0], "u1": net[-1], "v0": net[:, 0], "v1": net[:, -1]}
    left = np.array([[-4.0, 0.0, 0.0], [-3.0, 1.0, 0.0], [-2.0, -0.5, 0.0], [-1.0, 0.5, 0.0]])
    objects = [CurveObject(n, BSplineCurve(p, 3)) for n, p in loop.items()]
    objects += [CurveObject("left", BSplineCurve(left, 3)), CurveObject("right", BSplineCurve(left + [6, 4, 0], 3))]
    return Design(tuple(objects))


@pytest.fixture
def session() -> knotwork.MemorySession:
    s = knotwork.MemorySession(_design())
    with knotwork.use(s):
        yield s


def _c(session: knotwork.MemorySession, name: str) -> BSplineCurve:
    return next(o for o in session.design().objects if o.name == name).geometry


def _same(a: object, b: object) -> bool:
    """Bit for bit: the design-file JSON of the two geometries as text."""
    kind = CurveObject if isinstance(a, BSplineCurve) else SurfaceObject
    return text_of(Design((kind("x", a),))) == text_of(Design((kind("x", b),)))     # type: ignore[arg-type]


def test_each_surface_verb_is_the_core_construction_with_the_dialogs_defaults(session) -> None:  # type: ignore[no-untyped-def]
    c = {n: _c(session, n) for n in ("u0", "u1", "v0", "v1", "left")}
    expected = {
        knotwork.extrude("left", (0, 0, 2)): extrude(c["left"], (0.0, 0.0, 2.0)),
        knotwork.ruled("u0", "u1"): ruled(c["u0"], c["u1"]),
        knotwork.loft(["u0", "u1"], degree=1): loft([c["u0"], c["u1"]], 1),
        knotwork.loft_guided(["u0", "u1"], ["v0"]): loft_guided([c["u0"], c["u1"]], [c["v0"]])[0],
        knotwork.revolve("left", (0, 0, 0), (0, 1, 0), 90): revolve(c["left"], (0, 0, 0), (0, 1, 0), np.pi / 2),
        knotwork.sweep("u0", "v0")[0]: sweep(c["u0"], c["v0"], "rotation_minimizing",
                                             1e-4 * box_size([c["u0"], c["v0"]]))[0],
        knotwork.coons(["u0", "v1", "u1", "v0"]): coons(*arrange_boundary([c["u0"], c["v1"], c["u1"], c["v0"]])),
        knotwork.network(["u0", "u1"], ["v0", "v1"]): gordon([c["u0"], c["u1"]], [c["v0"], c["v1"]]),
    }
    names = [o.name for o in session.design().objects]
    assert names[6:] == ["Extrusion", "Ruled", "Loft", "Guided loft", "Revolution", "Sweep", "Coons patch", "Network"]
    for name, surface in expected.items():
        assert _same(next(o for o in session.design().objects if o.name == name).geometry, surface), name
    assert len(session.log) == 8 and session.log[2] == 'knotwork.loft(["u0", "u1"], degree=1, name="Loft")'
    knotwork.undo(8)
    assert text_of(session.design()) == text_of(_design())


def test_each_curve_verb_is_the_core_operation(session) -> None:  # type: ignore[no-untyped-def]
    left, right = _c(session, "left"), _c(session, "right")
    ea, eb = nearest_ends(left, right)
    assert knotwork.blend("left", "right") == "Blend"
    assert _same(_c(session, "Blend"), blend(left, ea, right, eb, "G2", 1.0))
    name, error = knotwork.offset("left", 0.25, (0, 0, 1))
    assert _same(_c(session, name), offset(left, 0.25, (0, 0, 1), 1e-5 * box_size([left]))[0]) and error >= 0
    knotwork.extend("left", 0.5, end="start", kind="line")
    assert _same(_c(session, "left"), extend(left, 0.5, "start", "line"))
    knotwork.match("right", "u0", continuity="G1")
    u0 = _c(session, "u0")
    ra, rb = nearest_ends(right, u0)
    assert _same(_c(session, "right"), match(right, ra, u0, "G1", rb))
    joined = join([u0, _c(session, "v1")], 1e-6 * box_size([u0, _c(session, "v1")]))
    assert knotwork.join(["u0", "v1"]) == "Joined"
    names = [o.name for o in session.design().objects]
    assert "u0" not in names and "v1" not in names and names[-1] == "Joined"
    assert _same(_c(session, "Joined"), joined)
    knotwork.undo()                                         # a join is one undo step
    assert [o.name for o in session.design().objects][:4] == ["u0", "u1", "v0", "v1"]


def test_hide_sources_hides_them_in_the_same_undo_step(session) -> None:  # type: ignore[no-untyped-def]
    knotwork.loft(["u0", "u1"], hide_sources=True)
    shown = {o.name: o.display.visible for o in session.design().objects}
    assert not shown["u0"] and not shown["u1"] and shown["v0"] and shown["Loft"]
    knotwork.undo()
    assert text_of(session.design()) == text_of(_design())


@pytest.mark.parametrize("line, words", [
    ('knotwork.loft(["u0"])', "curves: a loft needs at least 2 curves, got 1"),
    ('knotwork.loft("u0")', "curves: must be a list of curves"),
    ('knotwork.extrude("left", (0, 1))', "vector: must be three finite numbers"),
    ('knotwork.loft(["u0", "nothing"])', "no object named 'nothing'"),
    ('knotwork.coons(["u0", "u1", "v0"])', "curves: a Coons patch takes 4 curves, got 3"),
    ('knotwork.network(["u0"], ["v0", "v1"])', "u_curves: a network takes at least two curves each way"),
    ('knotwork.loft_guided(["u0"], ["v0"])', "sections: a guided loft takes at least 2 sections"),
    ('knotwork.sweep("u0", "v0", tolerance=0)', "tolerance: must be > 0"),
    ('knotwork.blend("left", "right", end_a="middle")', "end_a: must be 'start' or 'end'"),
    ('knotwork.join(["u0"])', "curves: a join takes at least 2 curves"),
    ('knotwork.join(["u0", "u0"])', "a curve is named twice"),
    ('knotwork.join(["left", "right"])', "curves[1]: does not meet curves[0]"),
    ('knotwork.ruled("u0", "u1", name="left")', "name: 'left' is already used"),
])
def test_a_refused_modelling_verb_names_the_field_and_changes_nothing(session, line: str, words: str) -> None:  # type: ignore[no-untyped-def]
    before = text_of(session.design())
    with pytest.raises(SplineError) as error:
        exec(line, {"knotwork": knotwork})
    assert words in str(error.value)
    assert text_of(session.design()) == before and session.log == []


def test_a_surface_in_a_curve_verb_is_refused_by_name(session) -> None:  # type: ignore[no-untyped-def]
    knotwork.ruled("u0", "u1")
    with pytest.raises(SplineError, match="curves: Ruled is a surface, not a curve"):
        knotwork.loft(["Ruled", "u0"])


def _snap(design: Design) -> tuple:
    return tuple(enumerate(design.objects))


def _echo_of_adding(design: Design, *objects) -> list[str]:  # type: ignore[no-untyped-def]
    after = Design(design.objects + tuple(objects))
    lines = step_lines(_snap(design), _snap(after), text="Add")
    assert text_of(replay(design, lines)) == text_of(after), lines
    return lines


def test_an_added_object_is_echoed_as_the_add_verb_with_its_data() -> None:
    design = _design()
    curve = CurveObject("curve", BSplineCurve([[0.1, 0.2], [1 / 3, 1.0], [2.0, np.pi]], 2),
                        CurveDisplay(color="#ff7f0e"))
    assert _echo_of_adding(design, curve) == [
        'knotwork.add_curve([[0.1, 0.2], [0.3333333333333333, 1.0], [2.0, 3.141592653589793]], 2, name="curve", '
        'color="#ff7f0e")']
    closed = CurveObject("ring", BSplineCurve(np.eye(3)[[0, 1, 2, 0, 1]] * 1.0, 2, mode="closed"))
    assert _echo_of_adding(design, closed)[0].startswith('knotwork.add_curve(') and 'mode="closed"' in \
        _echo_of_adding(design, closed)[0]
    rational = CurveObject("arc", BSplineCurve(_net()[0], 3, weights=[1, 0.5, 2, 1]))
    assert "weights=[1.0, 0.5, 2.0, 1.0]" in _echo_of_adding(design, rational)[0]
    surface = SurfaceObject("patch", BSplineSurface(_net(), (3, 2), knots=(None, [0, 0, 0, 0.3, 1, 1, 1])),
                            SurfaceDisplay(color="#2ca02c"))
    line = _echo_of_adding(design, surface)[0]
    assert line.startswith("knotwork.add_surface(") and "(3, 2)" in line and "knots=[None, [0.0, 0.0, 0.0, 0.3" in line
    point = PointObject("p", (1.0, 2.0, 0.5))
    assert _echo_of_adding(design, point)[0].startswith('knotwork.add_point([1.0, 2.0, 0.5], name="p"')


def test_display_settings_follow_the_add_verb_in_one_step() -> None:
    design = _design()
    tube = CurveObject("tube", BSplineCurve(_net()[1], 3), CurveDisplay(tube_radius=0.25, show_polygon=False))
    lines = _echo_of_adding(design, tube)
    assert lines[0] == 'with knotwork.step("Add"):' and lines[1].lstrip().startswith("knotwork.add_curve(")
    assert lines[2].strip() == 'knotwork.set_display("tube", show_polygon=False, tube_radius=0.25)'


def test_a_copy_of_an_object_is_echoed_as_duplicate_and_a_paste_of_several_as_one_step() -> None:
    design = _design()
    copy = replace(design.objects[4], name="left 2")
    assert _echo_of_adding(design, copy) == ['knotwork.duplicate("left", name="left 2", index=6)']
    lines = _echo_of_adding(design, replace(design.objects[0], name="u0 2"), replace(design.objects[5], name="right 2"))
    assert lines == ['with knotwork.step("Add"):', '    knotwork.duplicate("u0", name="u0 2", index=6)',
                     '    knotwork.duplicate("right", name="right 2", index=7)']
    # a copy right after its original under the default name: Edit › Duplicate's plain line
    before = _snap(design)
    after = before[:1] + ((99, replace(design.objects[0], name="u0 copy")),) + before[1:]
    assert step_lines(before, after) == ['knotwork.duplicate("u0")']
    # a piece of a curve keeps its own knots (not the mode's): they are written out
    half = CurveObject("half", split(design.objects[4].curve, 0.5)[0])
    line = _echo_of_adding(design, half)[0]
    assert line.startswith("knotwork.add_curve(") and "knots=[0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5]" in line


def test_duplicate_takes_a_name_and_a_place_and_refuses_bad_ones(session) -> None:  # type: ignore[no-untyped-def]
    assert knotwork.duplicate("left", name="copy", index=0) == "copy"
    assert session.design().objects[0].name == "copy"
    assert object_to_dict(session.design().objects[0])["control_points"] == \
        object_to_dict(session.design().objects[5])["control_points"]
    before = text_of(session.design())
    with pytest.raises(SplineError, match="index: must be 0..7"):
        knotwork.duplicate("left", index=9)
    with pytest.raises(SplineError, match="name: 'u0' is already used"):
        knotwork.duplicate("left", name="u0")
    assert text_of(session.design()) == before


def test_append_points_is_the_pastes_insertion_and_refuses_bad_rows(session) -> None:  # type: ignore[no-untyped-def]
    from core.edit.curve_edits import insert_point

    left = _c(session, "left")
    knotwork.append_points("left", [(0.5, 1.0, 0.0), (1.5, -1.0, 0.0)])
    expected = insert_point(insert_point(left, 4, (0.5, 1.0, 0.0)), 5, (1.5, -1.0, 0.0))
    assert _same(_c(session, "left"), expected)
    assert session.log == ['knotwork.append_points("left", [[0.5, 1.0, 0.0], [1.5, -1.0, 0.0]])']
    before = text_of(session.design())
    for bad, words in (([(1.0, 2.0)], "xyz: must be one or more finite (x, y, z) rows"),
                       ([], "xyz: must be one or more"), ([(np.nan, 0, 0)], "finite")):
        with pytest.raises(SplineError, match=words.replace("(", r"\(").replace(")", r"\)")):
            knotwork.append_points("left", bad)
    knotwork.ruled("u0", "u1")
    before = text_of(session.design())
    with pytest.raises(SplineError, match="Ruled is a surface; points are appended to curves only"):
        knotwork.append_points("Ruled", [(0.0, 0.0, 0.0)])
    planar = CurveObject("flat", BSplineCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], 2))
    knotwork.add_object(object_to_dict(planar))
    before = text_of(session.design())
    with pytest.raises(SplineError, match="xyz: flat is a planar"):
        knotwork.append_points("flat", [(3.0, 1.0, 0.5)])
    assert text_of(session.design()) == before


def test_the_bezier_form_of_a_direction_that_already_is_one_echoes_as_bezier_form() -> None:
    """Only the knots' being written out changes in the file (and the points by a rounding):
    the verb that does it, not the exact data."""
    from core import bezier_form

    u, v = np.meshgrid(np.arange(4.0), np.arange(5.0), indexing="ij")
    grid = SurfaceObject("grid", BSplineSurface(np.stack([u, v, 0.2 * u * v], axis=-1), 3))
    cubic = CurveObject("c", BSplineCurve(np.eye(4)[:, :3], 3))
    for obj, direction in ((grid, "u"), (cubic, None)):
        new = obj.with_geometry(bezier_form(obj.geometry, axis=0))
        assert text_of(Design((new,))) != text_of(Design((obj,)))
        lines = step_lines(((1, obj),), ((1, new),))
        expected = f'knotwork.bezier_form("{obj.name}"' + (f', direction="{direction}")' if direction else ")")
        assert lines == [expected]
        assert text_of(replay(Design((obj,)), lines)) == text_of(Design((new,)))


def test_deleted_control_points_echo_as_delete_points_and_the_verb_is_cores_removal() -> None:
    from core.edit.curve_edits import remove_point

    design = Design((CurveObject("c", BSplineCurve(_net().reshape(-1, 3)[:9], 3)),))
    old = design.objects[0]
    expected = remove_point(remove_point(old.curve, 6), 2)
    new = old.with_geometry(expected)
    lines = step_lines(((1, old),), ((1, new),))
    assert lines == ['knotwork.delete_points("c", [2, 6])']
    assert text_of(replay(design, lines)) == text_of(Design((new,)))
    s = knotwork.MemorySession(design)
    with knotwork.use(s):
        for bad, words in (([2, 2], "a point is named twice"), ([20], "20"),
                           (list(range(7)), "needs at least 4 points")):
            with pytest.raises(SplineError, match=words):
                knotwork.delete_points("c", bad)
            assert text_of(s.design()) == text_of(design)


def test_rebuild_is_cores_rebuild_and_refuses_a_point_object() -> None:
    from core.ops.rebuild import rebuild_curve, rebuild_surface

    u, v = np.meshgrid(np.arange(4.0), np.arange(5.0), indexing="ij")
    grid = SurfaceObject("grid", BSplineSurface(np.stack([u, v, 0.2 * u * v], axis=-1), 3))
    design = Design((grid, CurveObject("c", BSplineCurve(_net().reshape(-1, 3)[:9], 3)), PointObject("p", (0, 0, 0))))
    s = knotwork.MemorySession(design)
    with knotwork.use(s):
        deviation = knotwork.rebuild("c", 12, 4)
        expected = rebuild_curve(design.objects[1].curve, 12, 4)
        assert _same(s.design().objects[1].geometry, expected.geometry) and deviation == expected.deviation
        knotwork.rebuild("grid", (6, 5), (2, 3))
        assert _same(s.design().objects[0].geometry, rebuild_surface(grid.surface, (6, 5), (2, 3)).geometry)
        assert s.log == ['knotwork.rebuild("c", 12, 4)', 'knotwork.rebuild("grid", (6, 5), (2, 3))']
        before = text_of(s.design())
        for line in ('knotwork.rebuild("p", 4, 3)', 'knotwork.rebuild("grid", 6, 3)', 'knotwork.rebuild("c", 1, 3)'):
            with pytest.raises(SplineError):
                exec(line, {"knotwork": knotwork})
            assert text_of(s.design()) == before
