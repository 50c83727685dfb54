"""Help › User Guide: docs/user-guide.md in a window beside the editor (not modal), reached
through the window's action table; its links open the other pages of docs/ in the same window;
without the guide, a page that names the file and where it was looked for."""
from __future__ import annotations

from pathlib import Path

import pytest
from PyQt6.QtCore import QUrl
from PyQt6.QtWidgets import QApplication

from app import help as help_feature

pytestmark = pytest.mark.gui

DOCS = Path(__file__).resolve().parents[3] / "docs"


def first_heading(markdown: Path) -> str:
    """The first '# ' line of a page, read from the file itself (not through Qt)."""
    for line in markdown.read_text(encoding="utf-8").splitlines():
        if line.startswith("# "):
            return line[2:].strip()
    raise AssertionError(f"{markdown} has no top-level heading")


def guide_windows(window) -> list[help_feature.GuideWindow]:  # type: ignore[no-untyped-def]
    return window.findChildren(help_feature.GuideWindow)


def test_the_guide_opens_beside_the_editor_and_shows_its_heading(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    action = window.table.action("help.guide")
    assert action.isEnabled() and "User Guide" in action.text()
    action.trigger()
    [guide] = guide_windows(window)
    qtbot.waitExposed(guide)
    assert guide.isVisible() and guide.isWindow()
    assert QApplication.activeModalWidget() is None          # the editor stays usable beside it
    assert guide.heading() == first_heading(DOCS / "user-guide.md")
    assert guide.browser.document().begin().blockFormat().headingLevel() == 1
    assert "Mouse and keys" in guide.browser.toPlainText()   # the page's body, not only its title

    guide.close()
    action.trigger()                                          # again: the same window, shown again
    assert guide_windows(window) == [guide] and guide.isVisible()


def test_a_link_to_another_page_opens_it_in_the_guide_and_back_returns(qtbot) -> None:  # type: ignore[no-untyped-def]
    guide = help_feature.GuideWindow(DOCS / "user-guide.md")
    qtbot.addWidget(guide)
    guide.browser.anchorClicked.emit(QUrl("overlays.md"))
    assert guide.heading() == first_heading(DOCS / "overlays.md")
    guide.browser.backward()
    assert guide.heading() == first_heading(DOCS / "user-guide.md")

    guide.browser.anchorClicked.emit(QUrl("no-such-page.md"))   # named below the page, page kept
    assert not guide.note.isHidden() and "no-such-page.md" in guide.note.text()
    assert guide.heading() == first_heading(DOCS / "user-guide.md")


def test_every_page_the_guide_links_to_exists() -> None:
    import re

    text = (DOCS / "user-guide.md").read_text(encoding="utf-8")
    targets = {m.split("#")[0] for m in re.findall(r"\]\(([^)]+)\)", text) if "://" not in m}
    missing = sorted(t for t in targets if t and not (DOCS / t).resolve().is_file())
    assert missing == []


def test_without_the_guide_the_help_menu_names_the_file(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(help_feature, "guide_folders", lambda: [Path("/nonexistent/docs")])
    window.table.action("help.guide").trigger()
    assert guide_windows(window) == []
    pages = [w for w in QApplication.topLevelWidgets() if w.isVisible() and w.windowTitle() == help_feature.TITLE]
    assert len(pages) == 1
    shown = pages[0].findChild(help_feature.QTextBrowser).toPlainText()
    assert "docs/user-guide.md" in shown and "/nonexistent/docs/user-guide.md" in shown
    pages[0].close()
