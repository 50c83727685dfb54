"""Files from the editor: save -> open round trip, title and unsaved marker, bad files,
recent files, screenshots of the requested size showing the curve."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from PIL import Image

from core.design.io import load_design
from tests.app.conftest import EXAMPLES, notice, save_grab


def test_save_then_open_gives_the_same_design(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    window.curve_properties.degree.setValue(4)
    assert window.isWindowModified() and "untitled[*]" in window.windowTitle()
    path = tmp_path / "mine.json"
    assert window.files.save_as(path)
    assert not window.isWindowModified() and window.windowTitle().startswith("mine.json")
    saved = window.doc.design()
    window.files.new()
    assert window.doc.design() != saved
    assert window.files.open(path)
    assert window.doc.design().objects == saved.objects
    assert load_design(path).camera is not None
    assert window.files.recent()[0] == str(path.resolve())
    recent = next(a.menu() for a in window.table.menus["File"].actions() if a.menu() is not None)
    assert recent.actions()[0].text().startswith("mine.json")           # with its folder after it


def test_a_bad_file_shows_the_message_and_keeps_the_design(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    data = json.loads((EXAMPLES / "helix.json").read_text())
    data["objects"][0]["weights"] = [1.0] * 3
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    design = window.doc.design()
    assert not window.files.open(bad)
    assert window.doc.design() == design
    assert "Object 1 'helix', weights" in notice(window)             # the object named, in words


def test_unsaved_changes_are_guarded(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    window.curve_properties.degree.setValue(2)
    window.files.confirm_discard = lambda: False       # the user cancels
    design = window.doc.design()
    assert not window.files.open(EXAMPLES / "helix.json")
    assert not window.files.new()
    assert window.doc.design() == design
    window.files.confirm_discard = lambda: True


def test_screenshot_export_has_the_requested_size_and_the_curve(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out = window.files.export_screenshot(tmp_path / "shot.png", scale=2, transparent=False)
    assert out is not None
    w, h = window.view_size()
    image = Image.open(out)
    assert image.size == (2 * w, 2 * h)
    rgb = np.asarray(image.convert("RGB")).astype(int)
    blue = np.abs(rgb - np.array([0x1F, 0x77, 0xB4])).max(axis=2) < 60
    assert blue.mean() > 0.001
    clear = window.files.export_screenshot(tmp_path / "clear.png", scale=1, transparent=True)
    alpha = np.asarray(Image.open(clear).convert("RGBA"))[..., 3]
    assert alpha.min() == 0
    save_grab(window, "window")


def test_window_has_the_knotwork_icon(window) -> None:  # type: ignore[no-untyped-def]
    from app.main_window import ICON

    assert ICON.exists() and not window.windowIcon().isNull()
