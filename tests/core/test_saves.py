"""Saving: kill -9 at random moments never damages the target or its backup; stale temporaries
are cleaned; the file's mode, symbolic links and read-only files are respected; a non-finite
camera never makes a design unsaveable; every failure is one error type."""
from __future__ import annotations

import os
import random
import signal
import stat
import time
from pathlib import Path

import pytest

from core.design.examples import EXAMPLES
from core.design.io import dumps, load_design, save_design
from core.design.model import Camera, Design
from core.errors import DesignSaveError, ReadOnlyTargetError

DESIGNS = [EXAMPLES[name]() for name in ("seven-point-cubic.json", "helix.json", "surface-modes.json")]


def _saving_child(path: Path) -> int:
    """Fork a child that saves the designs in turn until it is killed."""
    pid = os.fork()
    if pid == 0:                                                    # pragma: no cover - the child
        try:
            k = 0
            while True:
                save_design(DESIGNS[k % len(DESIGNS)], path)
                k += 1
        finally:
            os._exit(0)
    return pid


@pytest.mark.slow
@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs fork")
def test_kill_during_saves_leaves_target_and_backup_whole(tmp_path: Path) -> None:
    path = tmp_path / "design.json"
    save_design(DESIGNS[0], path)
    rng = random.Random(15)
    texts = {dumps(d) for d in DESIGNS}
    for _ in range(120):
        pid = _saving_child(path)
        time.sleep(rng.uniform(0.0, 0.03))
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)                                          # reaped: its pid is no longer alive
        for file in (path, path.with_name("design.json.bak")):
            if file.exists():
                assert file.read_text() in texts, file
                assert load_design(file) in DESIGNS
    save_design(DESIGNS[1], path)                                   # cleans the killed saves' temporaries
    assert sorted(p.name for p in tmp_path.iterdir()) == ["design.json", "design.json.bak"]


def test_mode_of_the_replaced_file_is_kept_and_a_new_file_follows_the_umask(tmp_path: Path) -> None:
    path = tmp_path / "design.json"
    old = os.umask(0o027)
    try:
        save_design(DESIGNS[0], path)
    finally:
        os.umask(old)
    assert stat.S_IMODE(path.stat().st_mode) == 0o640
    path.chmod(0o604)
    save_design(DESIGNS[1], path)
    assert stat.S_IMODE(path.stat().st_mode) == 0o604
    assert load_design(path) == DESIGNS[1]


def test_saving_through_a_symlink_writes_its_target(tmp_path: Path) -> None:
    real = tmp_path / "real" / "design.json"
    real.parent.mkdir()
    save_design(DESIGNS[0], real)
    link = tmp_path / "link.json"
    link.symlink_to(real)
    save_design(DESIGNS[1], link)
    assert link.is_symlink() and load_design(real) == DESIGNS[1]
    assert load_design(real.with_name("design.json.bak")) == DESIGNS[0]


def test_read_only_target_is_refused_unless_the_caller_overwrites(tmp_path: Path) -> None:
    path = tmp_path / "design.json"
    save_design(DESIGNS[0], path)
    path.chmod(0o444)
    with pytest.raises(ReadOnlyTargetError, match="read-only"):
        save_design(DESIGNS[1], path)
    assert load_design(path) == DESIGNS[0]
    save_design(DESIGNS[1], path, overwrite_read_only=True)
    assert load_design(path) == DESIGNS[1] and stat.S_IMODE(path.stat().st_mode) == 0o444


def test_non_finite_camera_is_dropped_with_a_note(tmp_path: Path) -> None:
    path = tmp_path / "design.json"
    design = Design(DESIGNS[0].objects, Camera((float("nan"), 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)))
    notes = save_design(design, path)
    assert len(notes) == 1 and notes[0].startswith("camera.position") and "not saved" in notes[0]
    assert load_design(path) == Design(DESIGNS[0].objects, None)
    assert save_design(DESIGNS[0], path) == []


@pytest.mark.parametrize("make_target", [
    lambda tmp: tmp / "missing-folder" / "design.json",             # no such folder
    lambda tmp: tmp,                                                # a folder, not a file
])
def test_every_failure_is_a_design_save_error(tmp_path: Path, make_target) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(DesignSaveError) as info:
        save_design(DESIGNS[0], make_target(tmp_path))
    assert isinstance(info.value, OSError) and info.value.strerror
    assert not [p for p in tmp_path.rglob("*.tmp")]


def test_stale_temporaries_of_dead_savers_are_removed_live_ones_kept(tmp_path: Path) -> None:
    path = tmp_path / "design.json"
    dead = tmp_path / ".design.json.999999999.abcd.tmp"
    dead_backup = tmp_path / ".design.json.bak999999999.abcd.tmp"
    live = tmp_path / f".design.json.{os.getppid()}.abcd.tmp"       # our parent is alive
    for p in (dead, dead_backup, live):
        p.write_text("partial")
    save_design(DESIGNS[0], path)
    assert not dead.exists() and not dead_backup.exists() and live.exists()
