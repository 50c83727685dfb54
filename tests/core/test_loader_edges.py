"""The last loader and save cases: a file that is a bare JSON scalar, nesting named by its place,
a read-only file system and a file name longer than the file system allows."""
from __future__ import annotations

import os
from pathlib import Path
from types import SimpleNamespace

import pytest

from core.design import atomic_save
from core.design.io import load_design, loads, save_design
from core.design.model import Design
from core.errors import DesignFileError, DesignSaveError, ReadOnlyTargetError


@pytest.mark.parametrize("text, shown", [("true", "true"), ("5", "5"), ("1.5", "1.5"), ("null", "null"),
                                         ('"design"', '"design"'), ("[]", "a list of 0")])
def test_a_file_that_is_one_json_value_is_refused_naming_it(text: str, shown: str) -> None:
    with pytest.raises(DesignFileError) as info:
        loads(text)
    assert info.value.errors == [f"file: must be a JSON object, got {shown}"]


def test_too_deep_nesting_names_where_it_goes_too_deep() -> None:
    head = '{"format": "knotwork-design",\n "objects": [{"name": "a[{[{", "x": '
    text = head + "[" * 5000 + "]" * 5000 + "}]}"
    with pytest.raises(DesignFileError) as info:
        loads(text)
    (line,) = info.value.errors
    # the brackets inside the string do not count: three levels are open, so level 65 is the 62nd "["
    column = len(head.split("\n")[1]) + 62
    assert line == f"file: nested too deeply to be a design (more than 64 levels of [ and {{ at line 2 column {column})"


def test_a_read_only_file_system_is_said_as_such_not_as_overwrite(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "d.json"
    save_design(Design(), path)
    before = path.read_bytes()
    os.chmod(path, 0o444)
    with pytest.raises(ReadOnlyTargetError):                  # a read-only file on a writable disk: ask
        save_design(Design(description="x"), path)
    real = os.statvfs
    monkeypatch.setattr(atomic_save.os, "statvfs",
                        lambda p: SimpleNamespace(f_flag=real(p).f_flag | os.ST_RDONLY))
    with pytest.raises(DesignSaveError) as info:
        save_design(Design(description="x"), path)
    assert not isinstance(info.value, ReadOnlyTargetError)
    assert "mounted read-only" in str(info.value) and "overwrite" not in str(info.value)
    assert path.read_bytes() == before


def test_a_file_name_too_long_is_a_save_error(tmp_path: Path) -> None:
    path = tmp_path / ("n" * 300 + ".json")
    with pytest.raises(DesignSaveError, match="file name is too long"):
        save_design(Design(), path)
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(DesignFileError):
        load_design(path)
