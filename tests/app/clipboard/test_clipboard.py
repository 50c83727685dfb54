"""Edit › Cut / Copy / Paste through the system clipboard: keys on the focused
window, between two windows, into and out of plain text, and bad content refused with nothing
changed."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import QMimeData, QSettings, Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from app.clipboard.payload import MAX_CHARS, MIME
from core.design.io import loads
from core.design.model import Design
from tests.app.conftest import EXAMPLES

CTRL = Qt.KeyboardModifier.ControlModifier


def _keys(window, key) -> None:  # type: ignore[no-untyped-def]
    window.activateWindow()
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, key, CTRL)


def _put_text(text: str) -> None:
    board = QApplication.clipboard()
    data = QMimeData()
    data.setText(text)
    board.setMimeData(data)


@pytest.fixture
def second(qtbot, tmp_path: Path):  # type: ignore[no-untyped-def]
    from app.main_window import MainWindow

    w = MainWindow(QSettings(str(tmp_path / "second.ini"), QSettings.Format.IniFormat),
                   recovery_folder=tmp_path / "recovery2")
    qtbot.addWidget(w)
    w.files.confirm_discard = lambda: True
    w.load_design(Design(()))
    w.show()
    qtbot.waitExposed(w)
    yield w
    w.undo.setClean()


def test_objects_copy_between_two_windows_and_as_plain_json(window, second, qtbot) -> None:  # type: ignore[no-untyped-def]
    original = window.doc.selected_object()
    _keys(window, Qt.Key.Key_C)
    data = QApplication.clipboard().mimeData()
    assert data.hasFormat(MIME)
    plain = data.text()
    assert loads(plain).objects == (original,)              # text/plain is the same design JSON
    second.activateWindow()
    qtbot.waitUntil(second.isActiveWindow)
    _keys(second, Qt.Key.Key_V)
    assert [second.doc.object(i) for i in second.doc.ids()] == [original]
    assert second.undo.count() == 1
    _keys(second, Qt.Key.Key_V)                             # again: a second copy, renamed
    names = [second.doc.object(i).name for i in second.doc.ids()]
    assert names == [original.name, f"{original.name} 2"] and second.undo.count() == 2
    second.undo.undo()
    assert len(second.doc.ids()) == 1


def test_points_copy_as_xyz_lines_and_paste_onto_the_current_curve(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    curve = window.doc.object(object_id).curve
    window.doc.select_points(object_id, (1, 3))
    _keys(window, Qt.Key.Key_C)
    rows = np.loadtxt(QApplication.clipboard().text().splitlines(), ndmin=2)
    np.testing.assert_array_equal(rows[:, :curve.dimension], curve.control_points[[1, 3]])   # exact, %.17g
    _keys(window, Qt.Key.Key_V)
    after = window.doc.object(object_id).curve
    n = curve.control_points.shape[0]
    assert after.control_points.shape[0] == n + 2 and window.undo.count() == 1
    np.testing.assert_array_equal(after.control_points[n:], curve.control_points[[1, 3]])
    assert window.doc.selected_points == (n, n + 1)


def test_plain_xyz_lines_with_no_current_curve_make_a_curve_through_them(window) -> None:  # type: ignore[no-untyped-def]
    window.doc.select_objects(())
    data = np.array([[0.0, 0, 0], [1, 2, 0.5], [3, 1, 1], [4, 3, 0], [6, 2, -1]])
    _put_text("# measured\n" + "\n".join(", ".join(str(v) for v in row) for row in data) + "\n")
    before = len(window.doc.ids())
    _keys(window, Qt.Key.Key_V)
    assert len(window.doc.ids()) == before + 1 and window.undo.count() == 1
    curve = window.doc.selected_object().curve
    from scipy.spatial.distance import cdist
    samples = curve.evaluate(np.linspace(*curve.domain, 4001))
    assert cdist(data, samples).min(axis=1).max() < 2e-3     # the curve passes through every point


def test_cut_objects_is_one_undo_step(window) -> None:  # type: ignore[no-untyped-def]
    design = window.doc.design()
    _keys(window, Qt.Key.Key_X)
    assert window.doc.ids() == [] and window.undo.count() == 1
    window.undo.undo()
    assert window.doc.design().objects == design.objects
    assert loads(QApplication.clipboard().text()).objects == design.objects


@pytest.mark.parametrize("text, says", [
    ("hello world", "not a number"),
    ("1 2 3\n4 nan 6\n", "not a finite number"),
    ('{"format": "knotwork-design", "version": 2, "objects": [{"kind": "curve"}]}', "not a valid design"),
    ("1 2 3\n" * 10_000_000, "MB a paste may hold"),
    ("0 0 0\n" * 200_000, "points a paste may hold"),
    ("1 2 3\n1e300 0 0\n", "beyond"),
])
def test_bad_clipboard_content_is_refused_and_nothing_changes(window, text: str, says: str) -> None:  # type: ignore[no-untyped-def]
    assert len(text) <= MAX_CHARS or "MB" in says
    design = window.doc.design()
    _put_text(text)
    messages = []
    window.messages.notify = messages.append                  # type: ignore[method-assign]
    window.clipboard.ctx.messages.notify = messages.append    # the feature's route to the status line
    _keys(window, Qt.Key.Key_V)
    assert window.doc.design() == design and window.undo.count() == 0
    assert len(messages) == 1 and messages[0].startswith("Paste refused") and says in messages[0], messages


def test_pasting_a_whole_design_file_validates_like_opening_it(window) -> None:  # type: ignore[no-untyped-def]
    text = (EXAMPLES / "seven-point-cubic.json").read_text()
    _put_text(text)
    _keys(window, Qt.Key.Key_V)
    names = sorted(window.doc.object(i).name for i in window.doc.ids())
    assert len(names) == 2 and len(set(names)) == 2 and window.undo.count() == 1
