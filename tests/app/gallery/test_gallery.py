"""Help › Examples: every shipped example validates, is listed with its description's seed, and
renders a non-blank thumbnail headless (cached by content); choosing one opens it through the
callable the gallery is given."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QImage

from app.gallery.gallery import ExamplesGallery, gallery_entries, thumbnail
from core.design.io import validate_file
from core.design.resources import resource


def image_colours(path: Path) -> int:
    image = QImage(str(path)).convertToFormat(QImage.Format.Format_RGB32)
    ptr = image.constBits()
    ptr.setsize(image.sizeInBytes())
    pixels = np.frombuffer(ptr, np.uint32)
    return int(np.unique(pixels).size)


def test_every_example_is_listed_with_its_seed() -> None:
    entries = gallery_entries()
    files = sorted(resource("examples").glob("*.json"))
    assert sorted(e.path for e in entries) == files
    for entry in entries:
        assert validate_file(entry.path) == [], entry.path
        assert entry.seed in ("000", "001", "002"), entry.description
        assert f"Seed {entry.seed}" in entry.caption and entry.description


def test_thumbnails_render_non_blank_once(tmp_path: Path) -> None:
    entries = gallery_entries()
    for entry in entries:
        png = thumbnail(entry.path, tmp_path)
        assert QImage(str(png)).size().width() == 240
        assert image_colours(png) > 20, entry.path            # more than a background gradient
    stamp = {p: p.stat().st_mtime_ns for p in tmp_path.iterdir()}
    assert len(stamp) == len(entries) and not any(".part" in p.name for p in stamp)
    for entry in entries:                                       # cached: nothing rendered again
        thumbnail(entry.path, tmp_path)
    assert {p: p.stat().st_mtime_ns for p in tmp_path.iterdir()} == stamp


def test_gallery_opens_the_chosen_design(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    folder = tmp_path / "examples"
    folder.mkdir()
    for name in ("helix.json", "rational-circle.json"):
        (folder / name).write_bytes((resource("examples") / name).read_bytes())
    opened: list[Path] = []
    gallery = ExamplesGallery(opened.append, folder=folder, cache=tmp_path / "cache")
    qtbot.addWidget(gallery)
    gallery.show()
    qtbot.waitUntil(gallery.thumbnails_done, timeout=20000)
    assert gallery.list.count() == 2
    assert all(not gallery.list.item(i).icon().isNull() for i in range(2))
    texts = [gallery.list.item(i).text() for i in range(2)]
    assert texts == ["rational circle\nSeed 001", "helix\nSeed 002"]
    rect = gallery.list.visualItemRect(gallery.list.item(1))
    qtbot.mouseClick(gallery.list.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    qtbot.mouseDClick(gallery.list.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    assert opened == [folder / "helix.json"]
    assert gallery.result() == gallery.DialogCode.Accepted


@pytest.mark.parametrize("seed", ["000", "001", "002"])
def test_each_seed_has_examples(seed: str) -> None:
    assert any(e.seed == seed for e in gallery_entries())
