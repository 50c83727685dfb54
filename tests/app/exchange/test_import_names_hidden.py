"""File › Export… and File › Import… through their actions, the file dialogs answered: objects
hidden in the Objects panel come back hidden from STEP and IGES (as from .3dm); an imported
object whose name is taken says which file it came from ("curve (d.step)", then a number),
and the import's notice names the renamed objects."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import Qt

from core.design.model import CurveObject, Design, SurfaceObject
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

pytestmark = pytest.mark.gui


def two_of_each() -> Design:
    net = np.array([[[i, j, (i * j) % 2] for j in range(4)] for i in range(3)], float)
    curve = BSplineCurve([[0, 0, 0], [1, 1, 0], [2, 0, 1], [3, 1, 1]], 3)
    return Design((CurveObject("curve a", curve), CurveObject("curve b", BSplineCurve(curve.control_points + 2, 3)),
                   SurfaceObject("surface a", BSplineSurface(net, 2)),
                   SurfaceObject("surface b", BSplineSurface(net + [0, 0, 3], 2))))


def export_through_the_menu(window, monkeypatch, out: Path) -> None:  # type: ignore[no-untyped-def]
    from app.exchange import dialogs

    monkeypatch.setattr(dialogs, "ask_export_path", lambda parent, folder: (str(out), ""))
    window.table.action("file.export").trigger()
    assert out.exists()


def import_through_the_menu(window, qtbot, monkeypatch, path: Path) -> None:  # type: ignore[no-untyped-def]
    from app.exchange import dialogs

    monkeypatch.setattr(dialogs.QFileDialog, "getOpenFileName", lambda *args, **kw: (str(path), ""))
    window.table.action("file.import").trigger()
    qtbot.waitUntil(lambda: window.exchange.running is None, timeout=60_000)


def shown(window) -> dict[str, bool]:  # type: ignore[no-untyped-def]
    return {window.doc.object(i).name: window.doc.object(i).display.visible for i in window.doc.ids()}


@pytest.mark.parametrize("suffix", [".step", ".igs", ".3dm"])
def test_objects_hidden_in_the_panel_come_back_hidden(window, qtbot, monkeypatch, tmp_path, suffix) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("rhino3dm" if suffix == ".3dm" else "OCP")
    window.load_design(two_of_each())
    listing = window.objects_panel.list
    for row in (0, 2):                                  # the check boxes of "curve a" and "surface a"
        listing.item(row).setCheckState(Qt.CheckState.Unchecked)
    hidden = {"curve a": False, "curve b": True, "surface a": False, "surface b": True}
    assert shown(window) == hidden
    out = tmp_path / f"d{suffix}"
    export_through_the_menu(window, monkeypatch, out)
    window.table.action("file.new").trigger()
    import_through_the_menu(window, qtbot, monkeypatch, out)
    assert {name: v for name, v in shown(window).items() if name in hidden} == hidden
    assert window.messages.notice.full_text() == f"Imported 4 object(s) from d{suffix} (2 hidden)"
    assert [listing.item(k).checkState() for k in range(listing.count())][-4:] == [
        Qt.CheckState.Unchecked, Qt.CheckState.Checked, Qt.CheckState.Unchecked, Qt.CheckState.Checked]


def test_clashing_names_say_the_file_they_came_from(window, qtbot, monkeypatch, tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    window.load_design(two_of_each())
    out = tmp_path / "d.step"
    export_through_the_menu(window, monkeypatch, out)
    import_through_the_menu(window, qtbot, monkeypatch, out)
    names = list(shown(window))
    assert names[4:] == ["curve a (d.step)", "curve b (d.step)", "surface a (d.step)", "surface b (d.step)"]
    notice = window.messages.notice.full_text()
    assert notice.startswith("Imported 4 object(s) from d.step; 4 renamed, their names were taken: "
                             "'curve a (d.step)', 'curve b (d.step)', 'surface a (d.step)' and 1 more")
    assert "and 1 more" in notice and window.messages.notice.kind == "confirmation"
    import_through_the_menu(window, qtbot, monkeypatch, out)      # again: only then a number
    assert list(shown(window))[8:] == ["curve a (d.step) 2", "curve b (d.step) 2", "surface a (d.step) 2",
                                       "surface b (d.step) 2"]
    window.undo.undo()
    assert list(shown(window)) == names


def test_a_name_the_file_itself_uses_is_not_given_to_another_of_its_objects() -> None:
    """The design has "a"; the file has "a" and "a (f.igs)": the second keeps its name, so the
    first takes the number."""
    from app.exchange.import_names import imported_names, renamed_words

    assert imported_names(["a", "a (f.igs)", "b"], "f.igs", {"a"}) == ["a (f.igs) 2", "a (f.igs)", "b"]
    assert renamed_words(["a", "b"], ["a", "b"]) == ""
    long = "x" * 200
    (name,) = imported_names([long], "part.step", {long})
    assert len(name) == 200 and name.endswith(" (part.step)")
