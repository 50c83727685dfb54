"""Running one function in a worker process under a time limit and a memory limit.

OCCT's readers are C++: a hostile file may crash the process, exhaust memory or never end. The
read runs in a child process; a child that crashes, overruns or fails ends in one
:class:`ExchangeError` line, and the caller stays up. The child hands back its result as a pickle
in a temporary file (no pipe to fill and block on), and its standard error goes to a second
temporary file whose last line names why a crashed child stopped. The time limit counts from
the call: it holds whatever dies (the child, the fork server, both), and a read in a context
:func:`~core.exchange.common.cancellable` stops at once when its token is cancelled.

How the child starts (:func:`start_method`) decides most of an import's time: OCP is one C++
extension module, and importing it takes ~1.6 s.

- ``forkserver`` on POSIX, the default: Knotwork's own fork server (:mod:`.occt_server`), one
  per caller, started on first use (or ahead of it by :func:`prestart`, e.g. while the editor's
  file dialog is open), imports OCP once and forks a fresh single-threaded child for each read;
  a crash kills only that child, a server that died is replaced on the next read. It imports
  the caller's own Knotwork whatever the working directory holds. (The server's import of numpy
  starts OpenBLAS's thread pool, which OpenBLAS makes fork-safe with ``pthread_atfork``; the
  server runs nothing else.)
- ``fork``, on request only: the child is a copy of the caller. It is fast where the caller has
  imported OCP, but a fork of a process with other threads (numpy's OpenBLAS pool, Qt, VTK) may
  inherit a lock one of them held, and every Knotwork process has such threads.
- ``spawn`` where there is no fork (Windows): a fresh interpreter imports OCP for each read.

``KNOTWORK_OCCT_WORKER`` (``fork``, ``forkserver`` or ``spawn``) overrides the choice.
"""
from __future__ import annotations

import atexit
import contextlib
import faulthandler
import importlib
import multiprocessing
import os
import pickle
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from .common import ExchangeError, ImportCancelled, cancel_requested
from .occt_server import ForkServer, ServerLost, wait_for_lock

METHODS = ("fork", "forkserver", "spawn")
ENV = "KNOTWORK_OCCT_WORKER"
PRELOAD = ("OCP.Standard", "OCP.IFSelect", "OCP.Interface", "OCP.TDocStd", "OCP.XCAFDoc", "OCP.TDataStd",
           "OCP.TCollection", "OCP.Quantity", "OCP.TopAbs", "OCP.TopExp", "OCP.TopoDS", "OCP.BRep",
           "OCP.BRepTools", "OCP.BRepBuilderAPI", "OCP.Geom", "OCP.GeomConvert", "OCP.gp", "OCP.collections",
           "OCP.STEPCAFControl", "OCP.IGESCAFControl", "core.exchange.occt_reader")
SERVER = ForkServer(PRELOAD)
atexit.register(SERVER.stop)                  # the server would end on its own at EOF; no wait for it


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


def prestart() -> None:
    """Start the fork server (and its OCP import) now, e.g. while the editor's file dialog is open."""
    if start_method() == "forkserver" and SERVER.lock.acquire(blocking=False):     # busy: a read runs on it
        try:
            SERVER.start()
        finally:
            SERVER.lock.release()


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


def child_entry(target: Callable[..., Any], args: tuple[Any, ...], out: str, log: str, memory: int) -> None:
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
    except Exception as exc:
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


def _stopped(what: str, code: int, log: str) -> ExchangeError:
    tail = Path(log).read_bytes().decode("utf-8", "replace").strip().splitlines()
    why = (f"signal {-code}" if code < 0 else f"exit status {code}") + (f": {tail[-1][:200]}" if tail else "")
    return ExchangeError(f"the {what} reader stopped ({why})")


def _overrun(what: str, time_limit: float) -> ExchangeError:
    return ExchangeError(f"reading the {what} file took longer than {time_limit:g} s; stopped")


def _in_server(request: tuple[Any, ...], deadline: float, what: str) -> int | str:
    """The child's exit status from the fork server, or "deadline" / "cancelled"; a server that
    died during the read is replaced and the read tried once more, within the same deadline."""
    if (waited := wait_for_lock(SERVER.lock, deadline, cancel_requested)) is not None:
        return waited
    try:
        for attempt in (1, 2):
            try:
                return SERVER.run(request, deadline, cancel_requested)
            except ServerLost as lost:
                SERVER.stop()
                if attempt == 2 or time.monotonic() >= deadline:
                    why = f": {lost}" if str(lost) else ""
                    raise ExchangeError(f"the {what} reader's worker process ended before it answered{why}") from None
        raise AssertionError("unreachable")
    finally:
        SERVER.lock.release()


def _in_process(method: str, target: Callable[..., Any], args: tuple[Any, ...], out: str, log: str,
                memory: int, deadline: float) -> int | str:
    """The exit status of a ``fork`` or ``spawn`` child, or "deadline" / "cancelled" (killed then)."""
    if method == "fork":
        preload()
    context: Any = multiprocessing.get_context(method)
    process = context.Process(target=child_entry, args=(target, args, out, log, memory), daemon=True)
    with contextlib.nullcontext() if method == "fork" else _main_hidden():
        process.start()
    outcome: int | str | None = None
    while outcome is None:
        process.join(max(0.0, min(0.05, deadline - time.monotonic())))
        if not process.is_alive():
            outcome = process.exitcode if process.exitcode is not None else -9
        elif cancel_requested():
            outcome = "cancelled"
        elif time.monotonic() >= deadline:
            outcome = "deadline"
    if isinstance(outcome, str):
        process.kill()
        process.join()
    return outcome


def run_in_worker(target: Callable[..., Any], args: tuple[Any, ...], time_limit: float, memory: int,
                  what: str, method: str | None = None) -> Any:
    """``target(*args)`` computed in a worker process; an ExchangeError line (``what`` names the
    reader) where it raised one, crashed, or ran past ``time_limit`` seconds (counted from this
    call, whatever dies); ImportCancelled where the context's token was cancelled."""
    deadline = time.monotonic() + time_limit
    method = method or start_method()
    handles = [tempfile.mkstemp(prefix="knotwork-occt-", suffix=suffix) for suffix in (".pickle", ".log")]
    (out_fd, out), (log_fd, log) = handles
    os.close(out_fd)
    os.close(log_fd)
    try:
        if method == "forkserver":
            outcome = _in_server((target, args, out, log, memory, time_limit), deadline, what)
        else:
            outcome = _in_process(method, target, args, out, log, memory, deadline)
        if outcome == "cancelled":
            raise ImportCancelled(f"reading the {what} file was cancelled")
        if outcome == "deadline":
            raise _overrun(what, time_limit)
        assert isinstance(outcome, int)
        if outcome != 0 or os.path.getsize(out) == 0:
            raise _stopped(what, outcome, log)
        with open(out, "rb") as handle:
            result = pickle.load(handle)
    finally:
        for name in (out, log):
            os.unlink(name)
    if isinstance(result, ExchangeError):
        raise result
    return result
