"""Help › Mouse and Keys, Help › User Guide and Help › About (with the installed version).

The User Guide is ``docs/user-guide.md`` in a window of its own beside the editor (not modal), its
links to the other pages of ``docs/`` followed in the same window. It is found in the checkout
(``docs/`` beside ``app/``) or, in an installed wheel, as the package data
``core/resource_files/docs`` when the wheel ships it (as ``resources/`` is shipped:
:mod:`core.design.resources`). Where neither holds it, the editor says so and names the file.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from PyQt6.QtCore import Qt, QUrl
from PyQt6.QtGui import QDesktopServices, QTextDocument
from PyQt6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QTextBrowser,
    QVBoxLayout,
    QWidget,
)

from core.design.resources import resource_root

from . import version
from .actions import ActionSpec, Std
from .editor import EditorContext, Feature

HELP = """<b>Mouse</b><br>
Click a control point to select it, drag it to move it in the plane facing you
(every selected point moves with it).<br>
Shift+click adds a point to the selection or takes it out; Shift+drag on empty space selects
the points inside a rectangle.<br>
Hold X, Y or Z while dragging to move along that axis; hold Ctrl to snap to the grid.<br>
Shift+wheel over a point changes its weight.<br>
Ctrl+click on the control polygon inserts a point, elsewhere appends one.<br>
Drag a curve's line (off its control points) to move the point of the curve under the cursor;
with Surface › Drag by a Point on It (Ctrl+Shift+U) a press on a surface does the same.<br>
With Proportional Editing on (O) a dragged point carries its neighbours; the wheel while
dragging (or Alt+wheel) changes the radius, drawn as a circle.<br>
With the gumball on (Ctrl+Shift+G) drag an arrow to move the selection, a ring to rotate it, a
box to scale it (Shift: uniformly); Ctrl rounds to steps.<br>
View › Measure waits for clicks on points, curves, surfaces or the XY plane; Escape gives up.<br>
Drag on empty space rotates the camera (pans in 2-D mode); the wheel zooms toward the cursor;
the middle button pans.<br>
Escape cancels a drag; Ctrl+Z / Ctrl+Shift+Z undo and redo wherever the focus is.<br>
<b>Fields</b><br>A typed value applies on Enter or when the field loses the focus; the wheel
changes a field only while it has the focus.<br>"""


ABOUT = ("<b>Knotwork</b> {version}<br>B-spline, NURBS and Bézier curves and surfaces.<br>"
         "Algorithms after Piegl &amp; Tiller, <i>The NURBS Book</i>.")


def show_page(parent: QWidget, title: str, text: str) -> QDialog:
    """A scrollable, resizable page (the keys table is longer than a message box shows)."""
    dialog = QDialog(parent)
    dialog.setWindowTitle(title)
    dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    browser = QTextBrowser()
    browser.setHtml(text)
    buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
    buttons.rejected.connect(dialog.reject)
    layout = QVBoxLayout(dialog)
    layout.addWidget(browser)
    layout.addWidget(buttons)
    dialog.resize(720, 560)
    dialog.show()
    return dialog


GUIDE = "user-guide.md"
TITLE = "Knotwork User Guide"
#: where a page's links may lead outside the guide (opened by the desktop's own programs)
EXTERNAL_SCHEMES = ("http", "https", "mailto")


def guide_folders() -> list[Path]:
    """The folders the guide is looked for in, in order: the installed package data, then the
    checkout's ``docs/`` (only a folder beside ``pyproject.toml``, so that a stray ``docs/`` in
    site-packages is never taken for Knotwork's)."""
    checkout = Path(__file__).resolve().parents[1]
    folders = [resource_root() / "docs"]
    if (checkout / "pyproject.toml").is_file():
        folders.append(checkout / "docs")
    return folders


def guide_path() -> Path | None:
    """``user-guide.md`` where this copy of Knotwork has it, or None."""
    for folder in guide_folders():
        if (folder / GUIDE).is_file():
            return folder / GUIDE
    return None


def missing_guide_text() -> str:
    """What the Help menu shows when the guide is not installed: where it was looked for."""
    looked = "".join(f"<li><code>{folder / GUIDE}</code></li>" for folder in guide_folders())
    return (f"<p>The user guide is not part of this installation of Knotwork.</p>"
            f"<p>It is the file <code>docs/{GUIDE}</code> of Knotwork's source. Looked for it in:</p>"
            f"<ul>{looked}</ul><p>Help › Mouse and Keys (F1) lists every gesture and shortcut.</p>")


class GuideWindow(QWidget):
    """A Markdown page of ``docs/`` in a browser; a link to another page of ``docs/`` opens it here
    (Back returns), a web link goes to the desktop's browser, a link to a file this installation
    lacks is named below the page."""

    def __init__(self, path: Path, parent: Any = None) -> None:
        # ``Any``: PyQt6's stubs type a widget's parent as its own class (Self)
        super().__init__(parent, Qt.WindowType.Window)   # a window of its own, owned by the editor
        self.setWindowTitle(TITLE)
        self.setObjectName("user-guide")
        self.browser = QTextBrowser()
        self.browser.setOpenLinks(False)                 # every link goes through _follow
        self.browser.anchorClicked.connect(self._follow)
        self.note = QLabel()
        self.note.setWordWrap(True)
        self.note.hide()
        back = QPushButton("&Back")
        back.setEnabled(False)
        back.clicked.connect(self.browser.backward)
        self.browser.backwardAvailable.connect(back.setEnabled)
        close = QPushButton("&Close")
        close.clicked.connect(self.close)
        buttons = QHBoxLayout()
        buttons.addWidget(back)
        buttons.addStretch(1)
        buttons.addWidget(close)
        layout = QVBoxLayout(self)
        layout.addWidget(self.browser)
        layout.addWidget(self.note)
        layout.addLayout(buttons)
        self.resize(820, 680)
        self.open_page(QUrl.fromLocalFile(str(path)))

    def open_page(self, url: QUrl) -> None:
        self.note.hide()
        self.browser.setSource(url, QTextDocument.ResourceType.MarkdownResource)

    def _follow(self, url: QUrl) -> None:
        if url.scheme() in EXTERNAL_SCHEMES:
            QDesktopServices.openUrl(url)
            return
        if not url.path():                               # "#section" within this page
            self.browser.scrollToAnchor(url.fragment())
            return
        target = self.browser.source().resolved(url)
        path = Path(target.toLocalFile())
        if path.suffix.lower() == ".md" and path.is_file():
            self.open_page(target)
        elif path.exists():
            QDesktopServices.openUrl(target)             # a picture, a source file: the desktop's viewer
        else:
            self.note.setText(f"{url.toString()}: not part of this installation "
                              f"(it is in Knotwork's source, beside docs/).")
            self.note.show()

    def heading(self) -> str:
        """The first heading of the page shown ("" if it has none)."""
        document = self.browser.document()
        assert document is not None
        block = document.begin()
        while block.isValid():
            if block.blockFormat().headingLevel() > 0:
                return block.text()
            block = block.next()
        return ""


def build(ctx: EditorContext, keys_page: Callable[[], str]) -> Feature:
    """Help › Mouse and Keys (F1: the mouse, then every shortcut from the action table), User Guide
    (one window per editor, shown again where it was) and About."""
    guide: list[GuideWindow] = []

    def show_keys() -> QDialog:
        return show_page(ctx.parent, "Mouse and Keys", HELP + "<b>Keys</b>" + keys_page())

    def show_guide() -> QWidget:
        path = guide_path()
        if path is None:
            return show_page(ctx.parent, TITLE, missing_guide_text())
        if not guide:
            guide.append(GuideWindow(path, ctx.parent))
        window = guide[0]
        window.show()
        window.raise_()
        window.activateWindow()
        return window

    def show_about() -> QDialog:
        return show_page(ctx.parent, "About Knotwork", ABOUT.format(version=version()))

    return Feature(actions=[
        ActionSpec("help.keys", "Help", "&Mouse and Keys", show_keys, Std.HelpContents,
                   "The mouse gestures and every keyboard shortcut", section="help"),
        ActionSpec("help.guide", "Help", "&User Guide", show_guide, None,
                   "The user guide (docs/user-guide.md) in a window beside the editor", section="help"),
        ActionSpec("help.about", "Help", "&About Knotwork", show_about, None, "About Knotwork: version and credits",
                   section="about"),
    ])
