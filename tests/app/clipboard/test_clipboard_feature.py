"""The clipboard feature on its own (a bare editor context, tests/app/feature_bench.py): its Copy
and Paste QActions reached by the user's keys, one undo step per paste, and text that is not a
design refused with the document unchanged."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import QMimeData, Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from app.clipboard.feature import build
from core.design.io import load_design, loads
from tests.app.conftest import EXAMPLES

CTRL = Qt.KeyboardModifier.ControlModifier


@pytest.fixture
def bench(feature_bench):  # type: ignore[no-untyped-def]
    b = feature_bench(lambda ctx: build(ctx, lambda: None))
    b.doc.load(load_design(EXAMPLES / "seven-point-cubic.json"))
    b.doc.select_objects(b.doc.ids())
    return b


def _keys(bench, key) -> None:  # type: ignore[no-untyped-def]
    bench.plotter.setFocus()
    QTest.keyClick(bench.plotter, key, CTRL)


def test_copy_and_paste_by_keys_add_the_object_once_per_paste(bench) -> None:  # type: ignore[no-untyped-def]
    original = bench.doc.object(bench.doc.ids()[0])
    _keys(bench, Qt.Key.Key_C)
    assert loads(QApplication.clipboard().mimeData().text()).objects == (original,)
    _keys(bench, Qt.Key.Key_V)
    objects = [bench.doc.object(i) for i in bench.doc.ids()]
    assert len(objects) == 2 and objects[1].curve == original.curve and objects[1].name != original.name
    assert bench.undo.count() == 1
    bench.undo.undo()
    assert [bench.doc.object(i) for i in bench.doc.ids()] == [original]


def test_text_that_is_no_design_nor_points_is_refused_and_changes_nothing(bench) -> None:  # type: ignore[no-untyped-def]
    before = bench.doc.design()
    data = QMimeData()
    data.setText("{ not a design")
    QApplication.clipboard().setMimeData(data)
    bench.action("edit.paste").trigger()
    assert bench.doc.design() == before and bench.undo.count() == 0
    assert bench.messages.notice.text(), "the refusal is said"
