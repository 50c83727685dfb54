"""PDF of the design's curves: the SVG export drawn by Qt's SVG renderer onto a ``QPdfWriter``.

The PDF holds the same vector paths as the SVG (PDF has cubic segments only; Qt writes a
quadratic exactly as its degree-elevated cubic), so exactness and the stated tolerance of
approximated curves carry over unchanged. The page has the drawing's aspect ratio.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from PyQt6.QtCore import QByteArray, QCoreApplication, QMarginsF, QRectF, QSizeF
from PyQt6.QtGui import QGuiApplication, QPageLayout, QPageSize, QPainter, QPdfWriter
from PyQt6.QtSvg import QSvgRenderer
from PyQt6.QtWidgets import QApplication

from core.design.model import Design
from core.exchange import ExchangeError, ExportReport, SvgOptions
from core.exchange.common import write_atomically
from core.exchange.svg import svg_document

PAGE_WIDTH_MM = 200.0
RESOLUTION_DPI = 96      # the SVG's 1.5 px strokes come out 0.4 mm wide; coordinates keep 6 decimals


def _application() -> QGuiApplication:
    """The running Qt application, or a headless one for the command line (a full QApplication,
    so that widgets created later in the same process still work)."""
    app: QCoreApplication | None = QGuiApplication.instance()
    if app is None:
        if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
            os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
        app = QApplication(sys.argv[:1])
    return app  # type: ignore[return-value]


def _write_pdf(renderer: QSvgRenderer, path: Path) -> None:
    box = renderer.viewBoxF()
    writer = QPdfWriter(str(path))
    writer.setResolution(RESOLUTION_DPI)
    size = QSizeF(PAGE_WIDTH_MM, PAGE_WIDTH_MM * box.height() / box.width())
    writer.setPageLayout(QPageLayout(QPageSize(size, QPageSize.Unit.Millimeter), QPageLayout.Orientation.Portrait,
                                     QMarginsF(0, 0, 0, 0)))
    painter = QPainter(writer)
    try:
        # the page is whole device units tall; keep the drawing's exact aspect ratio inside it
        width = float(writer.width())
        renderer.render(painter, QRectF(0, 0, width, width * box.height() / box.width()))
    finally:
        painter.end()


def export_pdf(design: Design, path: str | os.PathLike[str], object_name: str | None = None,
               options: SvgOptions | None = None) -> ExportReport:
    target = Path(path)
    text, report = svg_document(design, target, object_name, options, fmt="PDF")
    _application()
    renderer = QSvgRenderer(QByteArray(text.encode("utf-8")))
    if not renderer.isValid():
        raise ExchangeError(f"{target}: Qt could not read the drawing it was given")
    write_atomically(target, lambda tmp: _write_pdf(renderer, tmp))
    return report
