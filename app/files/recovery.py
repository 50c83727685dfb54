"""Crash recovery: unsaved work is written to a recovery file shortly after each change, and the
next start offers what an editor that is no longer running left behind.

* **When**: ``idle_ms`` (2 s) after the last change, and at the latest ``max_delay_ms`` (10 s)
  after the first unsaved one, so a steady stream of edits is still kept; at most ~10 s of work
  is lost. A clean undo stack (saved, or every change undone) removes the file.
* **Whose**: every running editor has its own slot, ``<folder>/session-<pid>-<token>.json`` with
  a ``.lock`` file it holds an exclusive ``flock`` on while it runs, and a ``.meta.json`` naming
  the design's own file. The kernel drops the lock when the process dies, however it dies, so
  :meth:`Recovery.pending` offers exactly the slots whose editor is gone, never another running
  editor's live work.
* **Until decided**: an offered slot is never touched by the timer (it is not this editor's);
  :meth:`claim` moves it into this editor's slot (it stays recoverable should this editor crash
  too) and :meth:`discard` deletes it, each only when the user has answered.
"""
from __future__ import annotations

import json
import os
import secrets
import time
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Callable

from PyQt6 import sip
from PyQt6.QtCore import QObject, QStandardPaths, QTimer
from PyQt6.QtGui import QUndoStack

from core.design.atomic_save import write_atomically
from core.design.io import DesignFileError, load_design, save_design
from core.design.model import Design

try:
    import fcntl
except ImportError:                                  # not on Windows: fall back to the pid
    fcntl = None  # type: ignore[assignment]

IDLE_MS = 2_000
MAX_DELAY_MS = 10_000


def default_folder() -> Path:
    base = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    return Path(base or Path.home() / ".knotwork") / "recovery"


@dataclass(frozen=True)
class RecoveredDesign:
    """Work left by an editor that is no longer running."""

    path: Path                 # its recovery file
    original: Path | None      # the design's own file, None if it was never saved
    pid: int
    saved_at: float            # seconds since the epoch

    @property
    def name(self) -> str:
        return self.original.name if self.original else "untitled"

    def companion(self, suffix: str) -> Path:
        return self.path.with_name(self.path.name.removesuffix(".json") + suffix)


def _try_lock(handle: IO[bytes]) -> bool:
    if fcntl is None:
        return True
    try:
        fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return False
    return True


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True
    return True


def owner_running(entry: RecoveredDesign) -> bool:
    """Whether the editor that wrote ``entry`` still runs (it holds the lock)."""
    lock = entry.companion(".lock")
    if fcntl is None:
        return _pid_alive(entry.pid)
    try:
        with open(lock, "rb") as handle:
            return not _try_lock(handle)                 # closing the file drops our probe lock
    except FileNotFoundError:
        return False


class Recovery(QObject):
    """Autosave of one editor's design, and the start-up API for what crashed editors left.

    ``undo`` tells when the design changes and whether it is saved; ``current_design`` and
    ``current_path`` read the design and its file; ``notify`` reports a failed autosave.
    """

    def __init__(self, undo: QUndoStack, current_design: Callable[[], Design],
                 current_path: Callable[[], Path | None], notify: Callable[[str], None],
                 folder: Path | None = None, parent: QObject | None = None,
                 idle_ms: int = IDLE_MS, max_delay_ms: int = MAX_DELAY_MS) -> None:
        super().__init__(parent if parent is not None else undo)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.undo, self.current_design, self.current_path, self.notify = undo, current_design, current_path, notify
        self.folder = folder or default_folder()
        stem = f"session-{os.getpid()}-{secrets.token_hex(3)}"
        self.path = self.folder / f"{stem}.json"
        self._lock: IO[bytes] | None = None
        self.ending = False              # a signal ends the editor: close() keeps the work (see terminate)
        self.idle = self._single_shot(idle_ms)
        self.deadline = self._single_shot(max_delay_ms)
        undo.indexChanged.connect(self._changed)
        undo.cleanChanged.connect(self._changed)

    def _single_shot(self, interval_ms: int) -> QTimer:
        timer = QTimer(self)
        timer.setSingleShot(True)
        timer.setInterval(interval_ms)
        timer.timeout.connect(self.autosave)
        return timer

    @property
    def own(self) -> RecoveredDesign:
        return RecoveredDesign(self.path, None, os.getpid(), 0.0)

    # ------------------------------------------------------------------ this editor's slot
    def _changed(self, *_: object) -> None:
        if sip.isdeleted(self.undo):              # QUndoStack's destructor clears it, with signals
            return
        if self.undo.isClean():
            self.discard()
            return
        self.idle.start()                                # restarted by every change
        if not self.deadline.isActive():
            self.deadline.start()                        # not restarted: bounds the delay

    def _hold_lock(self) -> None:
        if self._lock is None:
            self.folder.mkdir(parents=True, exist_ok=True)
            self._lock = open(self.own.companion(".lock"), "ab")
            _try_lock(self._lock)

    def autosave(self) -> bool:
        """Write the design if it has unsaved changes; returns whether a file was written."""
        self.idle.stop()
        self.deadline.stop()
        if sip.isdeleted(self.undo) or self.undo.isClean():
            self.discard()
            return False
        try:
            self._hold_lock()
            save_design(self.current_design(), self.path, backup=False)
            original = self.current_path()
            meta = {"pid": os.getpid(), "original": None if original is None else str(Path(original).resolve()),
                    "saved_at": time.time()}
            write_atomically(self.own.companion(".meta.json"), json.dumps(meta).encode(), backup=False)
        except OSError as exc:
            self.notify(f"Autosave failed: {exc.strerror or exc}")
            return False
        return True

    def discard(self, entry: RecoveredDesign | None = None) -> None:
        """Delete ``entry`` (the user declined it), or this editor's own recovery file."""
        target = entry or self.own
        for path in (target.path, target.companion(".meta.json")):
            path.unlink(missing_ok=True)
        if entry is not None and not owner_running(entry):
            entry.companion(".lock").unlink(missing_ok=True)

    def terminate(self) -> None:
        """Ended from outside (SIGTERM, a logout): unsaved work is written now and kept for the
        next start; the lock is released, so no stale ``session-<pid>.lock`` stays behind. Call it
        only as the process ends: while the lock is held no other editor offers this work."""
        self.autosave()
        self.idle.stop()
        self.deadline.stop()
        if self._lock is not None:
            self._lock.close()
            self._lock = None
            self.own.companion(".lock").unlink(missing_ok=True)

    def close(self) -> None:
        """Normal end of the editor: nothing to recover, the lock is released. Ended by a signal
        (``ending``): as :meth:`terminate`, the unsaved work kept."""
        if self.ending:
            self.terminate()
            return
        self.idle.stop()
        self.deadline.stop()
        self.discard()
        if self._lock is not None:
            self._lock.close()
            self._lock = None
            self.own.companion(".lock").unlink(missing_ok=True)

    # ------------------------------------------------------------------ start-up
    def pending(self) -> list[RecoveredDesign]:
        """Recovery files of editors that are no longer running, newest first. The lock and
        note files of editors that ended without unsaved work are removed on the way."""
        self._remove_orphans()
        entries = []
        for path in sorted(self.folder.glob("session-*.json")):
            if path.name.endswith(".meta.json") or path == self.path:
                continue
            entry = _read_entry(path)
            if entry is not None and not owner_running(entry):
                entries.append(entry)
        return sorted(entries, key=lambda e: -e.saved_at)

    def _remove_orphans(self) -> None:
        for lock in self.folder.glob("session-*.lock"):
            entry = _read_entry(lock.with_name(lock.name.removesuffix(".lock") + ".json"), must_exist=False)
            if entry is not None and entry.path != self.path and not entry.path.exists() \
                    and not owner_running(entry):
                entry.companion(".meta.json").unlink(missing_ok=True)
                lock.unlink(missing_ok=True)

    def claim(self, entry: RecoveredDesign) -> tuple[Design, Path | None]:
        """Load ``entry`` and make it this editor's recovery file (kept until saved or cleaned).

        Raises :class:`DesignFileError` if it cannot be read; the file is then left in place.
        """
        design = load_design(entry.path)                  # before moving anything
        self._hold_lock()
        os.replace(entry.path, self.path)
        meta = entry.companion(".meta.json")
        if meta.exists():
            os.replace(meta, self.own.companion(".meta.json"))
        entry.companion(".lock").unlink(missing_ok=True)
        return design, entry.original


def _read_entry(path: Path, must_exist: bool = True) -> RecoveredDesign | None:
    """The entry of a recovery file from its name and ``.meta.json`` (None if not ours)."""
    parts = path.name.removesuffix(".json").split("-")
    if len(parts) != 3 or not parts[1].isdigit():
        return None
    try:
        entry = RecoveredDesign(path, None, int(parts[1]), path.stat().st_mtime if must_exist else 0.0)
    except OSError:
        return None
    try:
        meta = json.loads(entry.companion(".meta.json").read_text(encoding="utf-8"))
        original = Path(meta["original"]) if isinstance(meta.get("original"), str) else None
        return RecoveredDesign(path, original, entry.pid, float(meta.get("saved_at", entry.saved_at)))
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        return entry


__all__ = ["Recovery", "RecoveredDesign", "DesignFileError", "default_folder", "owner_running"]
