"""Running one function in a worker process under a time limit and a memory limit.

OCCT's readers are C++: a hostile file may crash the process, exhaust memory or never end. The
read runs in a child process; a child that crashes, overruns or fails ends in one
:class:`ExchangeError` line, and the caller stays up. The child hands back its result as a pickle
in a temporary file (no pipe to fill and block on), and its standard error goes to a second
temporary file whose last line names why a crashed child stopped.

How the child starts (:func:`start_method`) decides most of an import's time: OCP is one C++
extension module, and importing it takes ~1.6 s.

- ``forkserver`` on POSIX, the default: one server process per caller, started on first use (or
  ahead of it by :func:`prestart`, e.g. while the editor idles), imports OCP once
  (``set_forkserver_preload``) and forks a fresh single-threaded child for each read; a crash
  kills only that child. The caller itself need not import OCP to read (the command line does
  not), so a read costs one OCP import per process, and none after the first. (The server's own
  preload starts numpy's OpenBLAS thread pool, which OpenBLAS makes fork-safe with
  ``pthread_atfork``; the server runs nothing else.)
- ``fork``, on request only: the child is a copy of the caller. It is fast where the caller has
  imported OCP, but a fork of a process with other threads (numpy's OpenBLAS pool, Qt, VTK) may
  inherit a lock one of them held, and every Knotwork process has such threads.
- ``spawn`` where there is no fork (Windows): a fresh interpreter imports OCP for each read.

``KNOTWORK_OCCT_WORKER`` (``fork``, ``forkserver`` or ``spawn``) overrides the choice.
"""
from __future__ import annotations

import contextlib
import faulthandler
import importlib
import multiprocessing
import os
import pickle
import sys
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from .common import ExchangeError

METHODS = ("fork", "forkserver", "spawn")
ENV = "KNOTWORK_OCCT_WORKER"
PRELOAD = ("OCP.Standard", "OCP.IFSelect", "OCP.Interface", "OCP.TDocStd", "OCP.XCAFDoc", "OCP.TDataStd",
           "OCP.TCollection", "OCP.Quantity", "OCP.TopAbs", "OCP.TopExp", "OCP.TopoDS", "OCP.BRep",
           "OCP.BRepTools", "OCP.BRepBuilderAPI", "OCP.Geom", "OCP.GeomConvert", "OCP.gp", "OCP.collections",
           "OCP.STEPCAFControl", "OCP.IGESCAFControl", "core.exchange.occt_reader")
_preload_set: list[bool] = []


def start_method() -> str:
    """``forkserver``, or ``spawn`` where there is none; ``KNOTWORK_OCCT_WORKER`` may name another."""
    chosen = os.environ.get(ENV, "")
    available = multiprocessing.get_all_start_methods()
    if chosen in METHODS and chosen in available:
        return chosen
    return "forkserver" if "forkserver" in available else "spawn"


def preload() -> None:
    """Import OCP's reader modules here, so a forked child has them (where OCP is missing, the
    child's own import says which package to install)."""
    try:
        for name in PRELOAD:
            importlib.import_module(name)
    except ImportError:
        pass


def _context(method: str) -> Any:
    context = multiprocessing.get_context(method)
    if method == "forkserver" and not _preload_set:
        context.set_forkserver_preload(list(PRELOAD))      # takes effect when the server starts
        _preload_set.append(True)
    return context


def prestart() -> None:
    """Start the fork server (and its OCP import) now, e.g. while the editor idles after start-up."""
    if start_method() == "forkserver":
        _context("forkserver")
        from multiprocessing import forkserver

        forkserver.ensure_running()


def _limit_memory(limit: int) -> None:
    """Cap the child's address space at what it already maps plus ``limit`` bytes (POSIX)."""
    try:
        import resource

        mapped = 0
        try:
            with open("/proc/self/status") as status:
                mapped = next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmSize:"))
        except (OSError, StopIteration, ValueError):
            pass
        resource.setrlimit(resource.RLIMIT_AS, (mapped + limit, mapped + limit))
    except (ImportError, ValueError, OSError):
        pass


def _child(target: Callable[..., Any], args: tuple[Any, ...], out: str, log: str, memory: int) -> None:
    """Worker entry: run ``target(*args)``, pickle its result (or one error line) to ``out``."""
    faulthandler.disable()                   # a forked child of pytest's would dump a trace on the caller's stderr
    with open(os.devnull, "wb") as null, open(log, "wb") as err:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(null.fileno(), 1)            # OCCT prints its messages on the C stdout
        os.dup2(err.fileno(), 2)
    _limit_memory(memory)
    try:
        result = target(*args)
    except ExchangeError as exc:
        result = exc
    except MemoryError:
        result = ExchangeError("out of memory")
    except Exception as exc:                 # noqa: BLE001 -- the isolation boundary: one line, never a traceback
        result = ExchangeError(f"the reader failed: {type(exc).__name__}: {exc}".splitlines()[0])
    with open(out, "wb") as handle:
        pickle.dump(result, handle)


@contextlib.contextmanager
def _main_hidden() -> Iterator[None]:
    """Hide the caller's ``__main__`` while a forkserver or spawn child starts: multiprocessing
    would re-run the caller's script (or re-import its ``-m`` module) in each child, which breaks
    a script without an ``if __name__ == "__main__"`` guard and costs the script's imports. The
    worker's target lives in an importable module and needs nothing from ``__main__``."""
    main = sys.modules.get("__main__")
    keys = ("__spec__", "__file__")
    saved: dict[str, Any] = {key: main.__dict__[key] for key in keys if main is not None and key in main.__dict__}
    try:
        if main is not None:
            main.__dict__.pop("__file__", None)
            main.__dict__["__spec__"] = None
        yield
    finally:
        if main is not None:
            main.__dict__.pop("__spec__", None)
            main.__dict__.update(saved)


def run_in_worker(target: Callable[..., Any], args: tuple[Any, ...], time_limit: float, memory: int,
                  what: str, method: str | None = None) -> Any:
    """``target(*args)`` computed in a worker process; an ExchangeError line (``what`` names the
    reader) where it raised one, crashed, or ran past ``time_limit`` seconds."""
    method = method or start_method()
    if method == "fork":
        preload()
    handles = [tempfile.mkstemp(prefix="knotwork-occt-", suffix=suffix) for suffix in (".pickle", ".log")]
    (out_fd, out), (log_fd, log) = handles
    os.close(out_fd)
    os.close(log_fd)
    try:
        process = _context(method).Process(target=_child, args=(target, args, out, log, memory), daemon=True)
        with contextlib.nullcontext() if method == "fork" else _main_hidden():
            process.start()
        process.join(time_limit)
        if process.is_alive():
            process.kill()
            process.join()
            raise ExchangeError(f"reading the {what} file took longer than {time_limit:g} s; stopped")
        if process.exitcode != 0 or os.path.getsize(out) == 0:
            tail = Path(log).read_bytes().decode("utf-8", "replace").strip().splitlines()
            code = process.exitcode
            why = (f"signal {-code}" if code < 0 else f"exit status {code}") + (f": {tail[-1][:200]}" if tail else "")
            raise ExchangeError(f"the {what} reader stopped ({why})")
        with open(out, "rb") as handle:
            result = pickle.load(handle)
    finally:
        for name in (out, log):
            os.unlink(name)
    if isinstance(result, ExchangeError):
        raise result
    return result
