"""Writing a file so that a crash at any moment leaves the old or the new content, never a mix.

The new text goes to a temporary file in the target's folder (flushed, fsynced, given the old
file's mode), the previous file becomes ``<name>.bak`` by a hard link renamed into place (a copy
to a temporary then renamed where the file system has no hard links), and the temporary is
renamed over the target. Each step is one ``rename``, so a ``kill -9`` leaves the target and the
backup complete; the temporaries such a kill leaves are removed by the next save of that file.
"""
from __future__ import annotations

import errno
import os
import secrets
import shutil
import stat
import time
from pathlib import Path

from core.errors import DesignSaveError, ReadOnlyTargetError

STALE_UNKNOWN_AFTER_S = 600       # temporaries without an owner pid (older Knotwork versions)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _temporary(target: Path, tag: str) -> Path:
    return target.with_name(f".{target.name}.{tag}{os.getpid()}.{secrets.token_hex(4)}.tmp")


def remove_stale_temporaries(target: Path) -> list[Path]:
    """Remove temporaries of earlier saves of ``target`` whose process is gone."""
    removed: list[Path] = []
    prefix = f".{target.name}."
    try:
        entries = list(os.scandir(target.parent))
    except OSError:
        return removed
    for entry in entries:
        if not (entry.name.startswith(prefix) and entry.name.endswith(".tmp")):
            continue
        owner = entry.name[len(prefix):].removeprefix("bak").split(".")[0]
        try:
            stale = (int(owner) != os.getpid() and not _pid_alive(int(owner))) if owner.isdigit() else \
                time.time() - entry.stat(follow_symlinks=False).st_mtime > STALE_UNKNOWN_AFTER_S
            if stale:
                os.unlink(entry.path)
                removed.append(Path(entry.path))
        except OSError:
            continue
    return removed


def resolve_target(path: Path) -> Path:
    """The file a save must replace: a symbolic link is followed to its (final) target, so the
    link stays a link."""
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def _check_target(target: Path, overwrite_read_only: bool) -> os.stat_result | None:
    try:
        info = os.stat(target)
    except FileNotFoundError:
        return None
    if not stat.S_ISREG(info.st_mode):
        raise DesignSaveError(target, "it is not a regular file")
    read_only = not info.st_mode & stat.S_IWUSR or not os.access(target, os.W_OK)
    if read_only and not overwrite_read_only:
        refusal = _unreplaceable(target)
        if refusal:
            raise DesignSaveError(target, refusal)
        raise ReadOnlyTargetError(target, "the file is read-only (save again with overwrite_read_only to "
                                          "replace it anyway)")
    return info


def read_only_mount(folder: Path) -> bool:
    """Whether ``folder`` lies on a file system mounted read-only (nothing there can be written)."""
    try:
        return bool(os.statvfs(folder).f_flag & os.ST_RDONLY)
    except (OSError, AttributeError):
        return False


def _unreplaceable(target: Path) -> str | None:
    """Why a read-only file cannot be replaced even with the user's consent, or None: its file
    system is mounted read-only, or its folder cannot be written (a save renames in the folder)."""
    folder = target.parent if str(target.parent) else Path(".")
    if read_only_mount(folder):
        return f"the file system of {folder} is mounted read-only; save to another folder"
    if not os.access(folder, os.W_OK | os.X_OK):
        return f"the file is read-only and its folder {folder} cannot be written; save to another folder"
    return None


def _write_temporary(target: Path, data: bytes, mode: int | None) -> Path:
    tmp = _temporary(target, "")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)       # the umask decides a new file's mode
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            if mode is not None:
                os.fchmod(handle.fileno(), mode)
            os.fsync(handle.fileno())
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return tmp


def _make_backup(target: Path) -> None:
    """``target`` -> ``<name>.bak`` in one rename: a hard link to the current file (it keeps the
    old content once the target is replaced), or a complete copy where links are refused."""
    backup = target.with_name(target.name + ".bak")
    if backup.exists() and os.path.samefile(target, backup):
        return          # a save killed between its two renames: the backup already is this file
    tmp = _temporary(target, "bak")
    try:
        try:
            os.link(target, tmp)
        except OSError:
            shutil.copy2(target, tmp)
            with open(tmp, "rb+") as handle:
                os.fsync(handle.fileno())
        os.replace(tmp, backup)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _sync_folder(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _reason(target: Path, exc: OSError) -> str:
    """The reason of a failed save in the user's words."""
    if exc.errno == errno.EROFS or (exc.errno in (errno.EACCES, errno.EPERM) and read_only_mount(target.parent)):
        return f"the file system of {target.parent} is mounted read-only; save to another folder"
    if exc.errno == errno.ENAMETOOLONG:
        return (f"the file name is too long for the file system ({len(target.name)} characters; most allow "
                f"255 bytes): choose a shorter name")
    return exc.strerror or str(exc)


def write_atomically(path: str | os.PathLike[str], data: bytes, backup: bool = True,
                     overwrite_read_only: bool = False) -> Path:
    """Replace the file at ``path`` by ``data`` atomically (see the module text); returns the
    file written (the link's target for a symbolic link). Raises :class:`ReadOnlyTargetError`
    for a read-only target unless ``overwrite_read_only``, and :class:`DesignSaveError` for
    every other failure, with the previous file untouched."""
    target = Path(path)
    try:
        target = resolve_target(target)
        info = _check_target(target, overwrite_read_only)
        remove_stale_temporaries(target)
        tmp = _write_temporary(target, data, None if info is None else stat.S_IMODE(info.st_mode))
        try:
            if backup and info is not None:
                _make_backup(target)
            os.replace(tmp, target)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
    except DesignSaveError:
        raise
    except OSError as exc:
        raise DesignSaveError(target, _reason(target, exc)) from exc
    _sync_folder(target.parent if str(target.parent) else Path("."))
    return target
