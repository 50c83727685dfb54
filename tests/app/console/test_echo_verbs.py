"""The echo of the modelling commands is the verb a person would write: Surface › From Curves
(Extrude … Network) and Curve › Join / Extend / Offset / Blend / Match, triggered as a person
does (the menu's QAction on the selected curves, the dialog's OK with its defaults), echo as
``knotwork.loft([...], name="Loft")`` and so on — not as the exact data — and the line replayed
on the design the command started from gives the same design, byte for byte."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtGui import QAction

from core import BSplineCurve
from core.design.io import dumps
from core.design.model import CurveObject, Design
from knotwork.echo import replay, text_of

pytestmark = pytest.mark.gui


def _net() -> np.ndarray:
    u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    return np.stack([u, v, 0.3 * np.sin(u) * np.cos(v)], axis=-1)


def curves_design() -> Design:
    """Four boundary curves of one patch (a loop: Coons, a 2 × 2 network, a join end to end)
    and two planar curves apart (offset, blend, match)."""
    net = _net()
    loop = {"u0": net[0], "u1": net[-1], "v0": net[:, 0], "v1": net[:, -1]}
    left = np.array([[-4.0, 0.0, 0.0], [-3.0, 1.0, 0.0], [-2.0, -0.5, 0.0], [-1.0, 0.5, 0.0]])
    right = left + np.array([6.0, 4.0, 0.0])
    objects = [CurveObject(name, BSplineCurve(points, 3)) for name, points in loop.items()]
    objects += [CurveObject("left", BSplineCurve(left, 3)), CurveObject("right", BSplineCurve(right, 3))]
    return Design(tuple(objects))


#: action → (the curves selected, in order; the verb its echo must be)
CASES = {
    "surface.from.extrude": (["left"], "extrude"),
    "surface.from.ruled": (["u0", "u1"], "ruled"),
    "surface.from.loft": (["u0", "u1"], "loft"),
    "surface.from.loft_guided": (["u0", "u1", "v0"], "loft_guided"),
    "surface.from.revolve": (["left"], "revolve"),
    "surface.from.sweep": (["u0", "v0"], "sweep"),
    "surface.from.coons": (["u0", "v1", "u1", "v0"], "coons"),
    "surface.from.gordon": (["u0", "u1", "v0", "v1"], "network"),
    "curve.join": (["u0", "v1"], "join"),
    "curve.extend": (["left"], "extend"),
    "curve.offset": (["left"], "offset"),
    "curve.blend": (["left", "right"], "blend"),
    "curve.match": (["left", "right"], "match"),
}


def _objects(window) -> Design:  # type: ignore[no-untyped-def]
    return Design(window.doc.design().objects)


def _run(window, qtbot, action_id: str, names: list[str], hide: bool = False) -> tuple[Design, list[str]]:  # type: ignore[no-untyped-def]
    window.load_design(curves_design())
    window.undo.clear()
    doc = window.doc
    ids = {doc.object(i).name: i for i in doc.ids()}
    doc.select_objects([ids[n] for n in names])
    start, first = _objects(window), len(window.console.log.entries)
    action = window.findChild(QAction, action_id)
    assert action is not None and action.isEnabled(), action_id
    action.trigger()
    dialog = window.modelling.dialog
    if dialog is not None:                          # a construction dialog: OK with its defaults
        if hide:
            dialog.hide_sources.setChecked(True)
        assert dialog.outcome is not None, (action_id, dialog.reason.text())
        dialog.accept()
    qtbot.wait(5)
    assert text_of(_objects(window)) != text_of(start), f"{action_id} changed nothing"
    log = window.console.log
    return start, [line for e in log.entries[first:] for line in log.lines(e)]


@pytest.mark.parametrize("action_id", list(CASES))
def test_a_modelling_command_echoes_its_verb_and_the_verb_replays_it(window, qtbot, action_id: str) -> None:  # type: ignore[no-untyped-def]
    names, verb = CASES[action_id]
    start, lines = _run(window, qtbot, action_id, names)
    assert len(lines) == 1 and lines[0].startswith(f"knotwork.{verb}("), lines
    assert "add_object" not in lines[0] and "replace_object" not in lines[0]
    for name in names:
        assert f'"{name}"' in lines[0], lines
    assert text_of(replay(start, lines)) == text_of(_objects(window)), lines
    # and the undo the user then does is echoed too: the pair replays to the start
    window.undo.undo()
    log = window.console.log
    assert log.lines(log.entries[-1]) == ["knotwork.undo()"]
    assert text_of(replay(start, lines + ["knotwork.undo()"])) == text_of(start)


@pytest.mark.parametrize("action_id", ["surface.from.loft", "surface.from.revolve", "surface.from.coons"])
def test_hide_the_source_curves_is_the_verbs_hide_sources(window, qtbot, action_id: str) -> None:  # type: ignore[no-untyped-def]
    names, verb = CASES[action_id]
    start, lines = _run(window, qtbot, action_id, names, hide=True)
    assert len(lines) == 1 and lines[0].startswith(f"knotwork.{verb}(") and "hide_sources=True" in lines[0], lines
    after = _objects(window)
    assert [o.display.visible for o in after.objects if o.name in names] == [False] * len(names)
    assert text_of(replay(start, lines)) == text_of(after)


def test_the_echoed_line_is_the_verb_with_the_dialogs_options(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """What a person reads: the names of the curves, the options the dialog had, the name."""
    _, lines = _run(window, qtbot, "surface.from.loft", ["u0", "u1"])
    assert lines == ['knotwork.loft(["u0", "u1"], name="Loft")'], lines
    _, lines = _run(window, qtbot, "surface.from.revolve", ["left"])
    assert lines == ['knotwork.revolve("left", (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), 360.0, name="Revolution")'], lines
    _, lines = _run(window, qtbot, "curve.join", ["u0", "v1"])
    assert lines == ['knotwork.join(["u0", "v1"], name="Joined")'], lines


def test_a_verb_on_a_fresh_session_gives_the_editors_document(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """The design file after a command equals the one the echoed line makes from the design
    file before it (dumps: the whole file's text, camera aside)."""
    import knotwork

    for action_id, (names, _) in CASES.items():
        start, lines = _run(window, qtbot, action_id, names)
        session = knotwork.MemorySession(start)
        with knotwork.use(session):
            exec(compile("\n".join(lines), "<echo>", "exec"), {"knotwork": knotwork})
        assert dumps(Design(session.design().objects)) == dumps(_objects(window)), (action_id, lines)


def test_typed_options_are_the_verbs_arguments(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Options a person types (a loft leaving the surface under its first section tangentially,
    with a larger end tangent; a G1 blend from chosen ends with a smaller bulge) are written as
    the verb's arguments, and the line replays to the same design."""
    from core.design.model import SurfaceObject
    from tests.app.modelling.test_from_curves import load, ok, trigger, type_into
    from tests.core.test_loft_tangent_guides import bicubic, iso

    base = bicubic()
    section = iso(base, 0.35, 1)
    above = [BSplineCurve(section.control_points + shift, 3, knots=section.knots)
             for shift in ([0.3, -0.5, 1.2], [0.5, -1.2, 2.0])]
    load(window, [SurfaceObject("base", base)] + [CurveObject(f"s{k}", c) for k, c in enumerate([section, *above])])
    start, first = _objects(window), len(window.console.log.entries)

    def loft_answer(dialog) -> None:  # type: ignore[no-untyped-def]
        type_into(dialog, "start", "tangent")
        type_into(dialog, "magnitude", "1.5")
        type_into(dialog, "degree", "2")
        ok(dialog)

    trigger(window, "surface.from.loft", loft_answer)
    log = window.console.log
    lines = [line for e in log.entries[first:] for line in log.lines(e)]
    assert lines == ['knotwork.loft(["s0", "s1", "s2"], degree=2, name="Loft", start="tangent", magnitude=1.5)'], lines
    assert text_of(replay(start, lines)) == text_of(_objects(window))

    window.load_design(curves_design())
    window.undo.clear()
    ids = {window.doc.object(i).name: i for i in window.doc.ids()}
    window.doc.select_objects([ids["left"], ids["right"]])
    start, first = _objects(window), len(log.entries)

    def blend_answer(dialog) -> None:  # type: ignore[no-untyped-def]
        type_into(dialog, "end_a", "start")
        type_into(dialog, "continuity", "G1")
        type_into(dialog, "bulge", "0.5")
        ok(dialog)

    trigger(window, "curve.blend", blend_answer)
    lines = [line for e in log.entries[first:] for line in log.lines(e)]
    assert lines == ['knotwork.blend("left", "right", end_a="start", continuity="G1", bulge=0.5, name="Blend")'], lines
    assert text_of(replay(start, lines)) == text_of(_objects(window))


@pytest.mark.parametrize("example", ["seven-point-cubic.json", "repeated-middle-knot.json", "surface-modes.json"])
def test_rebuild_echoes_its_verb_with_the_dialogs_counts(window, qtbot, example: str) -> None:  # type: ignore[no-untyped-def]
    from core.design.io import load_design
    from tests.app.conftest import EXAMPLES

    window.load_design(load_design(EXAMPLES / example))
    window.undo.clear()
    doc = window.doc
    doc.select_objects(doc.ids()[:1])
    start, first = _objects(window), len(window.console.log.entries)
    window.findChild(QAction, "curve.rebuild" if len(doc.object(doc.ids()[0]).directions) == 1
                     else "surface.rebuild").trigger()
    dialog = window.rebuild.dialog                  # the Rebuild dialog, open beside the view
    assert dialog is not None and dialog.outcome is not None, dialog.reason.text()
    dialog.accept()
    qtbot.wait(5)
    log = window.console.log
    lines = [line for e in log.entries[first:] for line in log.lines(e)]
    assert len(lines) == 1 and lines[0].startswith(f'knotwork.rebuild("{doc.object(doc.ids()[0]).name}", '), lines
    assert text_of(replay(start, lines)) == text_of(_objects(window)), lines
