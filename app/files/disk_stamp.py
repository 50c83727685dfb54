"""What a design's file looked like on disk when the editor read or wrote it: its modification
time, size and SHA-256. Before Save replaces the file, the editor compares: a file another
editor (or program) saved in the meantime is not overwritten without asking (as VS Code and
LibreOffice ask), so two editors on one file never lose each other's work silently."""
from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class DiskStamp:
    mtime_ns: int
    size: int
    sha256: str


def stamp_of(path: Path) -> DiskStamp | None:
    """The file's stamp now; None when it cannot be read (missing, a folder, no permission)."""
    try:
        info = os.stat(path)
        digest = hashlib.sha256()
        with open(path, "rb") as handle:
            for block in iter(lambda: handle.read(1 << 20), b""):
                digest.update(block)
    except OSError:
        return None
    return DiskStamp(info.st_mtime_ns, info.st_size, digest.hexdigest())


def changed_on_disk(stamp: DiskStamp | None, path: Path) -> bool:
    """Whether ``path`` holds other bytes than when ``stamp`` was taken. Time and size first (no
    read when both agree); a file only touched (same bytes) is not a change. A file that is gone
    is not one either: saving writes it again, nothing of anyone's is lost."""
    if stamp is None:
        return False
    try:
        info = os.stat(path)
    except OSError:
        return False
    if info.st_mtime_ns == stamp.mtime_ns and info.st_size == stamp.size:
        return False
    now = stamp_of(path)
    return now is not None and now.sha256 != stamp.sha256
