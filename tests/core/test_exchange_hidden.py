"""The hidden state goes out to STEP and IGES and comes back: STEP as XCAF's visibility (the
file's INVISIBILITY entity), IGES as the directory entry's blank status 01. Each checked three
ways: Knotwork's own round trip, OCCT's STEP reader on its own (not Knotwork's reader), and the
IGES file's directory section read as text (IGES 5.3 section 2.2.4.4.9: field 9, the status
number, columns 65-72 of an entry's first line, its first two digits the blank status)."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("OCP")

from core.design.model import CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject, with_display
from core.exchange import export_design, import_design
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface


def design() -> Design:
    """One hidden and one shown curve, one hidden and one shown surface (names over 8 characters:
    IGES's short label holds 8, the rest is the name property)."""
    net = np.array([[[i, j, (i * j) % 2] for j in range(4)] for i in range(3)], float)
    curve = BSplineCurve([[0, 0, 0], [1, 1, 0], [2, 0, 1], [3, 1, 1]], 3)
    return Design((
        CurveObject("hidden curve", curve, CurveDisplay(visible=False)),
        CurveObject("shown curve", BSplineCurve(curve.control_points + [0, 0, 2], 3)),
        SurfaceObject("hidden surface", BSplineSurface(net, 2), SurfaceDisplay(visible=False)),
        SurfaceObject("shown surface", BSplineSurface(net + [0, 0, 3], 2)),
    ))


def shown(d: Design) -> dict[str, bool]:
    return {o.name: o.display.visible for o in d.objects}


@pytest.mark.parametrize("suffix", [".step", ".igs", ".3dm"])
def test_hidden_objects_come_back_hidden(tmp_path: Path, suffix: str) -> None:
    if suffix == ".3dm":
        pytest.importorskip("rhino3dm")
    original = design()
    export_design(original, tmp_path / f"d{suffix}")
    back, skipped = import_design(tmp_path / f"d{suffix}")
    assert skipped == ()
    assert shown(back) == shown(original) == {"hidden curve": False, "shown curve": True,
                                              "hidden surface": False, "shown surface": True}


@pytest.mark.parametrize("suffix", [".step", ".igs"])
def test_all_shown_stays_all_shown(tmp_path: Path, suffix: str) -> None:
    original = Design(tuple(with_display(o, visible=True) for o in design().objects))
    export_design(original, tmp_path / f"d{suffix}")
    assert all(shown(import_design(tmp_path / f"d{suffix}").design).values())


def test_occt_reads_the_step_file_s_invisibility_itself(tmp_path: Path) -> None:
    from OCP.collections import Sequence_TDF_Label
    from OCP.STEPCAFControl import STEPCAFControl_Reader
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDataStd import TDataStd_Name
    from OCP.TDocStd import TDocStd_Document
    from OCP.XCAFDoc import XCAFDoc_ColorTool, XCAFDoc_DocumentTool

    export_design(design(), tmp_path / "d.step")
    assert "INVISIBILITY(" in (tmp_path / "d.step").read_text()
    reader = STEPCAFControl_Reader()
    reader.SetNameMode(True)
    reader.SetColorMode(True)
    reader.ReadFile(str(tmp_path / "d.step"))
    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    assert reader.Transfer(doc)
    shapes = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    labels = Sequence_TDF_Label()
    shapes.GetFreeShapes(labels)
    seen = {}
    for k in range(1, labels.Length() + 1):
        label, name = labels.Value(k), TDataStd_Name()
        assert label.FindAttribute(TDataStd_Name.GetID_s(), name)
        subs = Sequence_TDF_Label()           # OCCT puts a face's invisibility on its sub-shape label
        shapes.GetSubShapes_s(label, subs)
        seen[name.Get().ToExtString()] = all(XCAFDoc_ColorTool.IsVisible_s(sub) for sub in
                                             [label] + [subs.Value(j) for j in range(1, subs.Length() + 1)])
    assert seen == shown(design())


def iges_status_by_name(text: str) -> dict[str, str]:
    """Each named entity's blank status (the first two digits of its status number), read from
    the directory section: an entry is two 80-column lines ('D' in column 73); the first holds
    the status in columns 65-72, the second the short label (8 characters) in columns 57-64; a
    longer name is in the parameter section's name property (406 form 15), so the labels are
    matched by their first 8 characters."""
    entries = [line for line in text.splitlines() if len(line) >= 73 and line[72] == "D"]
    status = {}
    for first, second in zip(entries[::2], entries[1::2]):
        label = second[56:64].strip()
        if label:
            status[label] = first[64:66]
    return status


def test_the_iges_file_blanks_the_hidden_entities(tmp_path: Path) -> None:
    export_design(design(), tmp_path / "d.igs")
    status = iges_status_by_name((tmp_path / "d.igs").read_text())
    assert {name: status[name[:8]] for name in shown(design())} == {
        "hidden curve": "01", "shown curve": "00", "hidden surface": "01", "shown surface": "00"}


def test_a_blanked_entity_written_by_hand_comes_in_hidden(tmp_path: Path) -> None:
    """Another program's blanked entity (its status set in the text, not by Knotwork's writer)."""
    shown_only = Design(tuple(replace(o, display=replace(o.display, visible=True)) for o in design().objects))
    export_design(shown_only, tmp_path / "d.igs")
    lines = (tmp_path / "d.igs").read_text().splitlines()
    entries = [k for k, line in enumerate(lines) if len(line) >= 73 and line[72] == "D"]
    for first, second in zip(entries[::2], entries[1::2]):
        if lines[second][56:64].strip() == "shown cu":
            lines[first] = lines[first][:64] + "01" + lines[first][66:]
    (tmp_path / "e.igs").write_text("\n".join(lines) + "\n")
    assert shown(import_design(tmp_path / "e.igs").design) == {
        "hidden curve": True, "shown curve": False, "hidden surface": True, "shown surface": True}


def test_a_hidden_face_of_a_sewn_part(tmp_path: Path) -> None:
    """A design with trimmed surfaces goes out as one sewn part (core.exchange.occt_sewing). IGES
    keeps a hidden face hidden (its 144 and that one's 128 blanked). OCCT's STEP writer writes
    INVISIBILITY for whole shapes only: a part whose faces are all hidden comes back hidden, one
    hidden face of a shown part comes back shown (a limit of OCCT's writer, said in docs)."""
    from tests.core.test_trimmed_files import write
    from tests.core.trimmed_parts import PARTS

    part = import_design(write(PARTS["plate"](), tmp_path / "in.step")).design
    one = Design((with_display(part.objects[0], visible=False),) + part.objects[1:])
    export_design(one, tmp_path / "one.igs")
    back = import_design(tmp_path / "one.igs").design
    assert [o.display.visible for o in back.objects] == [o.display.visible for o in one.objects]
    everything = Design(tuple(with_display(o, visible=False) for o in part.objects))
    export_design(everything, tmp_path / "all.step")
    assert not any(o.display.visible for o in import_design(tmp_path / "all.step").design.objects)
