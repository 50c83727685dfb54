"""``knotwork import`` of hostile files: one line per problem, the reader's repeated warnings said
once, and what it writes always loads."""
from __future__ import annotations

from pathlib import Path

import pytest

from app.cli import main
from core.design.io import load_design

ezdxf = pytest.importorskip("ezdxf")


def _repeated_handles(path: Path, count: int) -> Path:
    doc = ezdxf.new("R2010")
    for i in range(count):
        entity = doc.modelspace().add_open_spline([(0, 0, 0), (1, i, 0), (2, 0, 0), (3, 1, 0)])
        entity.dxf.layer = "same"
    doc.saveas(path)
    text = path.read_text()
    handles = [e.dxf.handle for e in doc.modelspace()]
    for handle in handles[1:]:
        text = text.replace(f"\nSPLINE\n  5\n{handle}\n", f"\nSPLINE\n  5\n{handles[0]}\n")
    path.write_text(text)
    return path


def test_repeated_handles_are_said_once_and_the_design_written_loads(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = _repeated_handles(tmp_path / "dup.dxf", 300)
    out = tmp_path / "dup.json"
    assert main(["import", str(source), str(out)]) == 0
    err = capsys.readouterr().err
    assert err.count("non-unique") == 1 and "299 times" in err, err[:2000]
    assert len(err.splitlines()) < 10
    design = load_design(out)
    assert len(design.objects) == 300 and len(set(design.names())) == 300


def test_a_damaged_dxf_is_one_line_naming_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = _repeated_handles(tmp_path / "cut.dxf", 3)
    source.write_bytes(source.read_bytes()[:954])
    assert main(["import", str(source), str(tmp_path / "cut.json")]) != 0
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and str(source) in err and "internal error" not in err
    assert not (tmp_path / "cut.json").exists()
