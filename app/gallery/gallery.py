"""Help › Examples: a gallery of the seeds' examples (``resources/examples/*.json``), each with a
thumbnail, its one-line description and the seed it comes from. Thumbnails are rendered headless
by the editor's own scene (``app.scene.render.render_design``), one per event-loop turn so the
dialog opens at once, and cached by the file's content hash. Opening calls the callable the
dialog is given with the chosen file's path."""
from __future__ import annotations

import hashlib
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from PyQt6.QtCore import QSize, QStandardPaths, Qt, QTimer
from PyQt6.QtGui import QColor, QIcon, QPixmap
from PyQt6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QLabel,
    QListView,
    QListWidget,
    QListWidgetItem,
    QStyle,
    QVBoxLayout,
    QWidget,
)

from core.design.io import load_shipped
from core.design.resources import resource

THUMBNAIL_SIZE = (240, 180)
#: one cell of the gallery's grid: the thumbnail and two lines of caption
GRID = (THUMBNAIL_SIZE[0] + 24, THUMBNAIL_SIZE[1] + 56)
SEED_PATTERN = re.compile(r"\bseed\s+(\d{3})\b", re.IGNORECASE)


@dataclass(frozen=True)
class GalleryEntry:
    path: Path
    title: str              # the file name without its extension, spaced
    description: str        # the design's one-line description
    seed: str               # "000", "001", "002", or "" when the description names none

    @property
    def caption(self) -> str:
        seed = f"Seed {self.seed}" if self.seed else "Knotwork"
        return f"{self.title}\n{seed}"


def gallery_entries(folder: Path | None = None) -> list[GalleryEntry]:
    """Every example design in ``folder`` (default: the shipped examples), by seed then name."""
    folder = folder if folder is not None else resource("examples")
    entries = []
    for path in sorted(folder.glob("*.json")):
        description = load_shipped(path).description
        match = SEED_PATTERN.search(description)
        entries.append(GalleryEntry(path, path.stem.replace("-", " "), description,
                                    match.group(1) if match else ""))
    return sorted(entries, key=lambda e: (e.seed or "999", e.title))


def default_cache_folder() -> Path:
    base = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.CacheLocation)
    return Path(base or tempfile.gettempdir()) / "knotwork-gallery"


def thumbnail(path: Path, cache: Path, size: tuple[int, int] = THUMBNAIL_SIZE) -> Path:
    """The PNG thumbnail of a design file, rendered once per file content and size."""
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:20]
    target = cache / f"{path.stem}-{digest}-{size[0]}x{size[1]}.png"
    if not target.exists():
        from app.scene.render import render_design

        cache.mkdir(parents=True, exist_ok=True)
        partial = target.with_suffix(".part.png")      # a failed render leaves no thumbnail behind
        render_design(load_shipped(path), partial, size=size)
        partial.replace(target)
    return target


class ExamplesGallery(QDialog):
    """The examples as a grid of thumbnails; double-click or Open calls ``open_design(path)``."""

    def __init__(self, open_design: Callable[[Path], object], parent: QWidget | None = None,
                 folder: Path | None = None, cache: Path | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle("Examples from the lecture notes")
        self.open_design = open_design
        self.cache = cache if cache is not None else default_cache_folder()
        self.entries = gallery_entries(folder)
        self.list = QListWidget()
        self.list.setViewMode(QListView.ViewMode.IconMode)
        self.list.setIconSize(QSize(*THUMBNAIL_SIZE))
        # a fixed grid, and every item holding a placeholder of the thumbnail's size from the start:
        # nothing moves when the thumbnails arrive, so a click lands on the item under the cursor
        self.list.setGridSize(QSize(*GRID))
        self.list.setUniformItemSizes(True)
        self.list.setResizeMode(QListView.ResizeMode.Adjust)
        self.list.setMovement(QListView.Movement.Static)
        self.list.setSelectionMode(QListView.SelectionMode.SingleSelection)
        self.list.setWordWrap(True)
        placeholder = QPixmap(*THUMBNAIL_SIZE)
        placeholder.fill(QColor("#e8ecf0"))
        for entry in self.entries:
            item = QListWidgetItem(QIcon(placeholder), entry.caption)
            item.setToolTip(entry.description)
            item.setData(Qt.ItemDataRole.UserRole, str(entry.path))
            self.list.addItem(item)
        self.description = QLabel("Click an example to read what it shows; double-click or Open opens it.")
        self.description.setWordWrap(True)
        self.description.setMinimumHeight(3 * self.description.fontMetrics().height())
        self.description.setObjectName("description")
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Open | QDialogButtonBox.StandardButton.Close)
        self.open_button = buttons.button(QDialogButtonBox.StandardButton.Open)
        assert self.open_button is not None
        self.open_button.setEnabled(False)              # nothing chosen: nothing to open
        buttons.accepted.connect(self.open_selected)
        buttons.rejected.connect(self.reject)
        self.list.itemDoubleClicked.connect(lambda _item: self.open_selected())
        self.list.itemSelectionChanged.connect(self._chosen)
        layout = QVBoxLayout(self)
        layout.addWidget(self.list)
        layout.addWidget(self.description)
        layout.addWidget(buttons)
        # four whole columns: the grid, the list's frame and spacing, and a vertical scroll bar
        scroll = style.pixelMetric(QStyle.PixelMetric.PM_ScrollBarExtent) if (style := self.list.style()) else 16
        self.resize(4 * GRID[0] + 2 * self.list.frameWidth() + scroll + 24 + 2 * layout.contentsMargins().left(),
                    3 * GRID[1] + 140)
        self._pending = list(range(len(self.entries)))
        self._timer = QTimer(self)
        self._timer.timeout.connect(self._render_next)
        self._timer.start(0)

    def thumbnails_done(self) -> bool:
        return not self._pending

    def _render_next(self) -> None:
        """One thumbnail per event-loop turn: the dialog stays responsive while they appear."""
        if not self._pending:
            self._timer.stop()
            return
        row = self._pending.pop(0)
        png = thumbnail(self.entries[row].path, self.cache)
        item = self.list.item(row)
        if item is not None:
            item.setIcon(QIcon(QPixmap(str(png))))

    def chosen(self) -> QListWidgetItem | None:
        """The example the user picked (a selected item; Qt's "current" item alone is not a choice)."""
        items = self.list.selectedItems()
        return items[0] if items else None

    def _chosen(self) -> None:
        item = self.chosen()
        assert self.open_button is not None
        self.open_button.setEnabled(item is not None)
        if item is not None:
            entry = self.entries[self.list.row(item)]
            seed = f" (seed {entry.seed})" if entry.seed else ""
            self.description.setText(f"<b>{entry.title}</b>{seed}: {entry.description}")

    def open_selected(self) -> None:
        item = self.chosen()
        if item is None:
            return
        self._timer.stop()
        self.accept()
        self.open_design(Path(item.data(Qt.ItemDataRole.UserRole)))
