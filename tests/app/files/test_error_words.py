"""File › Open of a design the loader refuses: the message box a person reads says the place in
words (the object by number and name, the control point, knot, degree, mode or trim loop,
counted from 1), the file's JSON path kept at the end in parentheses; core's own errors keep
their paths (core is an API). Files: the shared reproducers (tests/data/hostile)
broken on the fly at one field each, and a few made here."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from PyQt6.QtWidgets import QApplication, QMessageBox

from core.design.io import load_design
from core.errors import DesignFileError
from tests.app.conftest import EXAMPLES, notice

pytestmark = pytest.mark.gui
ROOT = Path(__file__).resolve().parents[3]
REPRO = ROOT / "tests" / "data" / "hostile"          # ../shared/repro, kept here
ARTIFACTS = ROOT / "test-artifacts" / "editor"


def repro(name: str) -> dict:  # type: ignore[type-arg]
    return json.loads((REPRO / name).read_text())


def open_through_the_menu(window, qtbot, monkeypatch, path: Path) -> QMessageBox:  # type: ignore[no-untyped-def]
    """File › Open with the dialog answered; the warning box that comes up."""
    monkeypatch.setattr("app.files.controller.QFileDialog.getOpenFileName", lambda *a, **k: (str(path), ""))
    window.table.action("file.open").trigger()
    boxes: list[QMessageBox] = []
    qtbot.waitUntil(lambda: bool(boxes.extend(w for w in QApplication.topLevelWidgets()
                                              if isinstance(w, QMessageBox) and w.isVisible()) or boxes))
    return boxes[0]


def refused(window, qtbot, monkeypatch, tmp_path: Path, data: dict, shot: str | None = None) -> tuple[str, str]:  # type: ignore[no-untyped-def, type-arg]
    """The box's text and detailed text for ``data`` opened through the menu; the design is kept."""
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    before = window.doc.design()
    box = open_through_the_menu(window, qtbot, monkeypatch, path)
    text, details = box.text(), box.detailedText()
    if shot:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        QApplication.processEvents()
        QApplication.primaryScreen().grabWindow(0).save(str(ARTIFACTS / shot))
    box.close()
    assert window.doc.design() == before
    assert notice(window).startswith(f"Cannot open bad.json: {text}")
    return text, details


def test_the_issue_s_weight_reads_in_words_with_the_path_at_the_end(window, qtbot, monkeypatch, tmp_path) -> None:  # type: ignore[no-untyped-def]
    raw = json.loads((EXAMPLES / "seven-point-cubic.json").read_text())
    raw["objects"].append(dict(raw["objects"][0], name="wave", weights=[1, 1, 1, 1, 1, -1, 1]))
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, raw, "error-words-weight.png")
    assert text == ("Object 2 'wave', weight of control point 6: must be > 0, got -1.0 "
                    "(objects[1].weights[5] in the file)")
    with pytest.raises(DesignFileError) as core_error:                  # core's API keeps its path
        load_design(tmp_path / "bad.json")
    assert core_error.value.errors == ["objects[1].weights[5]: must be > 0, got -1.0"]


def test_a_surface_s_weight_knot_and_coordinate_say_u_and_v(window, qtbot, monkeypatch, tmp_path) -> None:  # type: ignore[no-untyped-def]
    tube = repro("design-1e16-tube-nan-normals.json")
    tube["objects"][0]["weights"][1][0] = -2
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, tube)
    assert text == ("Object 1 'right-angle cylindrical tube', weight of control point (u 2, v 1): must be > 0, "
                    "got -2.0 (objects[0].weights[1][0] in the file)")
    patch = repro("design-20digit-patch-slow-render.json")
    patch["objects"][3]["knots"] = [None, [0, 0, 0, 1, 0, 1, 1, 1]]
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, patch)
    assert text == ("Object 4 'copy 3', knot 5 in v: knots must be non-decreasing, got 0.0 after 1.0 "
                    "(objects[3].knots[1][4] in the file)")
    blank = repro("design-1e16-surface-blank-render.json")
    blank["objects"][1]["control_points"][3][2][1] = "far"
    blank["objects"][1]["degree"] = [3, 0]
    blank["objects"][0]["mode"] = ["clamped", "bent"]
    text, details = refused(window, qtbot, monkeypatch, tmp_path, blank, "error-words-surface.png")
    lines = details.splitlines()
    assert lines == [
        "Object 1 'before', mode in v: must be one of \"open\", \"clamped\", \"closed\", got \"bent\" "
        "(objects[0].mode[1] in the file)",
        "Object 2 'p3,2 moved up by 3', y of control point (u 4, v 3): must be of type number, got \"far\" "
        "(objects[1].control_points[3][2][1] in the file)",
        "Object 2 'p3,2 moved up by 3', degree in v: must be >= 1, got 0 (objects[1].degree[1] in the file)",
    ] and text == lines[0]


def test_a_curve_s_knot_vector_degree_point_and_a_taken_name(window, qtbot, monkeypatch, tmp_path) -> None:  # type: ignore[no-untyped-def]
    raw = json.loads((EXAMPLES / "seven-point-cubic.json").read_text())
    first = raw["objects"][0]
    point = list(first["control_points"][2])
    raw["objects"] += [json.loads(json.dumps(dict(first, knots=[0, 0, 0, 0, 1, 1, 1, 1]))),
                       json.loads(json.dumps(dict(first, name="short", degree=0)))]
    raw["objects"][0]["control_points"][2] = [1]
    _, details = refused(window, qtbot, monkeypatch, tmp_path, raw)
    assert details.splitlines() == [
        "Object 1 'seed cubic', control point 3: must have at least 2 coordinates, got 1 "
        "(objects[0].control_points[2] in the file)",
        "Object 3 'short', degree: must be >= 1, got 0 (objects[2].degree in the file)",
    ]
    raw["objects"][0]["control_points"][2] = point
    raw["objects"][2]["degree"] = 3
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, raw)
    assert text == ("Object 2 'seed cubic', knot vector: must have n + p + 1 = 7 + 3 + 1 = 11 entries, got 8 "
                    "(objects[1].knots in the file)")
    del raw["objects"][1]["knots"]                    # a sound curve under a name already taken
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, raw)
    assert text == ("Object 2 'seed cubic', name: 'seed cubic' is already used by object 1 'seed cubic' "
                    "(objects[1].name in the file)")


def test_trim_loops_are_named_the_outer_loop_and_holes(window, qtbot, monkeypatch, tmp_path) -> None:  # type: ignore[no-untyped-def]
    from core.design.io import dumps
    from core.design.model import Design, SurfaceObject, trimmed_object
    from tests.core.test_trimmed_model import three_holes

    t = three_holes()
    data = json.loads(dumps(Design((trimmed_object(SurfaceObject("plate", t.surface), t),))))
    data["objects"][0]["trim"]["inner"][1][0]["weights"][2] = -1
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, data)
    assert text == ("Object 1 'plate', weight of control point 3 of pcurve 1 of hole 2: must be > 0, got -1 "
                    "(objects[0].trim.inner[1][0].weights[2] in the file)")
    data = json.loads(dumps(Design((trimmed_object(SurfaceObject("plate", t.surface), t),))))
    hole = data["objects"][0]["trim"]["inner"][2][0]
    hole["control_points"] = hole["control_points"][::-1]
    text, _ = refused(window, qtbot, monkeypatch, tmp_path, data)
    assert text.startswith("Object 1 'plate', hole 3 (inner trim loop): must run clockwise in (u, v)")
    assert text.endswith("(objects[0].trim.inner[2] in the file)")


def test_the_reproducers_themselves_open_without_a_message(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    for name in ("design-1e16-tube-nan-normals.json", "design-1e16-surface-blank-render.json"):
        repro(name)
        assert window.files.open(REPRO / name)
        assert not [w for w in QApplication.topLevelWidgets() if isinstance(w, QMessageBox) and w.isVisible()]


def test_lines_without_an_object_and_unreadable_files_keep_the_loader_s_words(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from app.files.error_names import with_object_names

    broken = tmp_path / "broken.json"
    broken.write_text('{"objects": [')
    line = "objects[0].weights[1]: must be > 0, got -1.0"
    assert with_object_names([line], broken) == [
        "Object 1, weight of control point 2: must be > 0, got -1.0 (objects[0].weights[1] in the file)"]
    text = "file: Infinity is not a number JSON allows (numbers must be finite) at line 1 column 9"
    assert with_object_names([text, "camera.position: must have 3 entries"], broken) == [
        text, "camera.position: must have 3 entries"]
