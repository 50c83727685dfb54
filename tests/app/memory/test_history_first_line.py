"""View › History's first line says how the design came: "<new design>" after File › New,
"<opened NAME>" after File › Open (it said "<opened>" for both)."""
from __future__ import annotations

from pathlib import Path

import pytest

from core.design.io import save_design

pytestmark = pytest.mark.gui


def test_new_and_open_name_the_first_line(window, qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    history = window.history
    window.table.action("file.new").trigger()
    qtbot.waitUntil(lambda: history.emptyLabel() == "<new design>")
    path = tmp_path / "bridge.json"
    save_design(window.current_design(), path)
    window.files.open(path)
    qtbot.waitUntil(lambda: history.emptyLabel() == "<opened bridge.json>")
    assert history.model().index(0, 0).data() == "<opened bridge.json>"
