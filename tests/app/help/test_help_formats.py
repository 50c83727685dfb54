"""Help › Mouse and Keys names every format File › Import… and File › Export… accept, taken from
the table the file dialogs' filters are made from."""
from __future__ import annotations

import re

import pytest
from PyQt6.QtWidgets import QApplication, QDialog, QTextBrowser

from app.exchange.formats import EXPORT_FILTER, EXPORT_FORMATS, IMPORT_FILTER, IMPORT_FORMATS, IMPORT_SUFFIXES
from core.exchange import EXPORT_SUFFIXES

pytestmark = pytest.mark.gui


def _filter_names(name_filter: str) -> list[str]:
    """The single-format names of a QFileDialog filter ("STEP (*.step *.stp)" -> "STEP")."""
    names = []
    for entry in name_filter.split(";;"):
        label = entry[:entry.index("(")].strip()
        if "," not in label and " or " not in label:          # the "all of them" entry
            names.append(label.removesuffix(" mesh"))
    return names


def _filter_suffixes(name_filter: str) -> set[str]:
    return {pattern[1:] for pattern in re.findall(r"\*\.\w+", name_filter)}


def _keys_row(text: str, shortcut: str) -> str:
    """The keys table's row of ``shortcut``: its cells are lines of the page's plain text (the
    shortcut, where the action is, its tip)."""
    lines = text.splitlines()
    rows = [k for k, line in enumerate(lines) if line.strip() == shortcut]
    assert len(rows) == 1, (shortcut, rows)
    return " ".join(lines[rows[0]:rows[0] + 3])


def test_the_dialog_filters_cover_every_suffix_the_exchange_reads_and_writes() -> None:
    assert _filter_suffixes(IMPORT_FILTER) == set(IMPORT_SUFFIXES)
    assert _filter_suffixes(EXPORT_FILTER) >= set(EXPORT_SUFFIXES) | {".pdf", ".stl", ".obj", ".ply", ".gltf"}
    assert _filter_names(IMPORT_FILTER) == [name for name, _, _ in IMPORT_FORMATS]
    assert _filter_names(EXPORT_FILTER) == [name for name, _, _ in EXPORT_FORMATS]


def test_mouse_and_keys_names_every_import_and_export_format(window) -> None:  # type: ignore[no-untyped-def]
    window.table.action("help.keys").trigger()        # Help › Mouse and Keys (F1)
    pages = [w for w in QApplication.topLevelWidgets() if isinstance(w, QDialog) and w.isVisible()
             and w.windowTitle() == "Mouse and Keys"]
    assert len(pages) == 1
    browser = pages[0].findChild(QTextBrowser)
    text = browser.toPlainText()
    import_row, export_row = _keys_row(text, "Ctrl+I"), _keys_row(text, "Ctrl+Shift+E")
    for name in _filter_names(IMPORT_FILTER):
        assert name in import_row, (name, import_row)
    for name in _filter_names(EXPORT_FILTER):
        assert name in export_row, (name, export_row)
    assert "STEP" in import_row and "IGES" in import_row and "STEP" in export_row and "IGES" in export_row
    pages[0].close()
