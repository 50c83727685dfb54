"""The STEP / IGES reader's fork server: one Python process that imports OpenCASCADE once and
forks a fresh child for each read, so a read costs no OCP import (~1.6 s) after the first.

Why not ``multiprocessing``'s fork server: Python 3.11's runs ``python -c`` with the working
directory first on ``sys.path`` (a folder named ``core`` there was imported as Knotwork's
``core``, and every import failed); a server that died made the next start raise a bare
``EOFError``; a child it forked ran on, orphaned, past the time limit; and its start could
wait without end. This one:

* runs ``python -P`` (no working directory on the path) in ``/``, with the folder of the
  caller's own ``core`` first on its path, so it imports the Knotwork the caller runs;
* speaks a small protocol on its standard input and output (a request: the pickled call; the
  answers: ``P`` and the child's pid, ``X`` and its exit status), one read at a time;
* forks children that die with it (``PR_SET_PDEATHSIG`` on Linux) and end themselves at their
  own time limit (``SIGALRM``), should the caller die first;
* is replaced on the next request when it has died, whatever killed it; every wait on it has
  a deadline, so a read ends within its limit whatever dies.
"""
from __future__ import annotations

import os
import pickle
import select
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Callable

LENGTH = struct.Struct("!Q")
ANSWER = struct.Struct("!cq")
ROOT = str(Path(__file__).resolve().parents[2])       # the folder that holds this ``core`` package
POLL_S = 0.05                                          # how often a wait looks at its cancel flag
KILL_WAIT_S = 5.0                                      # a killed child's exit status arrives within this


class ServerLost(Exception):
    """The server ended (or stopped answering) before it reported the child's exit status."""


# ---------------------------------------------------------------------------- server side
def _read_exact(fd: int, count: int) -> bytes | None:
    data = b""
    while len(data) < count:
        chunk = os.read(fd, count - len(data))
        if not chunk:
            return None
        data += chunk
    return data


def _die_with(parent: int) -> None:
    """Ask the kernel to kill this child when its server dies (Linux); a server already gone
    ends the child at once."""
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)      # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent:
        os._exit(1)


def _run_child(request: bytes, server: int) -> None:
    code = 1
    try:
        _die_with(server)
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        target, args, out, log, memory, seconds = pickle.loads(request)
        signal.alarm(max(1, int(seconds) + 5))        # ends itself if no caller is left to stop it
        from .occt_worker import child_entry

        child_entry(target, args, out, log, memory)
        code = 0
    finally:
        os._exit(code)


def serve(preload: tuple[str, ...]) -> None:
    """The server's loop: import ``preload``, then fork one child per request until the caller
    closes the pipe."""
    import importlib

    signal.signal(signal.SIGINT, signal.SIG_IGN)       # a terminal's ^C is the caller's to handle
    for name in ("ctypes",) + tuple(preload):
        try:
            importlib.import_module(name)
        except ImportError:
            pass                                       # the child's own import names what is missing
    me = os.getpid()
    os.write(1, ANSWER.pack(b"R", me))
    while True:
        header = _read_exact(0, LENGTH.size)
        if header is None:
            return
        request = _read_exact(0, LENGTH.unpack(header)[0])
        if request is None:
            return
        pid = os.fork()
        if pid == 0:
            _run_child(request, me)
        os.write(1, ANSWER.pack(b"P", pid))
        _, status = os.waitpid(pid, 0)
        os.write(1, ANSWER.pack(b"X", os.waitstatus_to_exitcode(status)))


BOOT = ("import sys\nroot = {root!r}\nif root not in sys.path:\n    sys.path.insert(0, root)\n"
        "from core.exchange.occt_server import serve\nserve({preload!r})\n")


# ---------------------------------------------------------------------------- caller side
class ForkServer:
    """The caller's handle on its server: started on first use (or by :meth:`start`), replaced
    when it has died, one request at a time."""

    def __init__(self, preload: tuple[str, ...]) -> None:
        self.preload = preload
        self.process: subprocess.Popen[bytes] | None = None
        self.log: Any = None
        self.buffer = b""
        self.lock = threading.Lock()

    @property
    def pid(self) -> int | None:
        return None if self.process is None else self.process.pid

    def running(self) -> bool:
        return self.process is not None and self.process.poll() is None

    def start(self) -> None:
        """Start the server (and its OCP import) unless it runs."""
        if self.running():
            return
        self.stop()
        env = dict(os.environ, PYTHONSAFEPATH="1")
        self.log = tempfile.TemporaryFile(prefix="knotwork-occt-server-")
        self.buffer = b""
        self.process = subprocess.Popen(
            [sys.executable, "-P", "-c", BOOT.format(root=ROOT, preload=self.preload)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.log, cwd="/", env=env,
            close_fds=True, start_new_session=True)

    def stop(self) -> None:
        """Kill the server (if any) and forget it."""
        process, self.process = self.process, None
        if process is not None:
            if process.poll() is None:
                process.kill()
            process.wait()
            for stream in (process.stdin, process.stdout):
                if stream is not None:
                    stream.close()
        if self.log is not None:
            self.log.close()
            self.log = None

    def last_words(self) -> str:
        """The last line the server wrote on its standard error (why it could not start)."""
        if self.log is None:
            return ""
        self.log.seek(0)
        lines = self.log.read().decode("utf-8", "replace").strip().splitlines()
        return lines[-1][:200] if lines else ""

    def _answer(self, deadline: float, cancelled: Callable[[], bool]) -> tuple[bytes, int] | str:
        """The next answer, or "deadline" / "cancelled"; ServerLost when the server has ended."""
        assert self.process is not None and self.process.stdout is not None
        fd = self.process.stdout.fileno()
        while len(self.buffer) < ANSWER.size:
            if cancelled():
                return "cancelled"
            left = deadline - time.monotonic()
            if left <= 0:
                return "deadline"
            ready, _, _ = select.select([fd], [], [], min(POLL_S, left))
            if ready:
                chunk = os.read(fd, 4096)
                if not chunk:
                    raise ServerLost(self.last_words())
                self.buffer += chunk
        kind, value = ANSWER.unpack(self.buffer[:ANSWER.size])
        self.buffer = self.buffer[ANSWER.size:]
        return kind, value

    def _expect(self, kind: bytes, deadline: float, cancelled: Callable[[], bool]) -> int | str:
        while True:
            answer = self._answer(deadline, cancelled)
            if isinstance(answer, str):
                return answer
            if answer[0] == kind:
                return answer[1]
            if answer[0] != b"R":
                raise ServerLost(f"unexpected answer {answer!r}")

    def run(self, request: tuple[Any, ...], deadline: float, cancelled: Callable[[], bool]) -> int | str:
        """Have a child run ``request``: its exit status, or "deadline" / "cancelled" (the child
        is killed then); ServerLost when the server ended first (the child dies with it)."""
        data = pickle.dumps(request)
        self.start()
        assert self.process is not None and self.process.stdin is not None
        try:
            self.process.stdin.write(LENGTH.pack(len(data)) + data)
            self.process.stdin.flush()
        except (BrokenPipeError, OSError) as exc:
            raise ServerLost(self.last_words() or str(exc)) from None
        pid = self._expect(b"P", deadline, cancelled)
        if isinstance(pid, str):
            self.stop()                                # no child yet: a server that does not answer goes
            return pid
        code = self._expect(b"X", deadline, cancelled)
        if isinstance(code, str):
            try:
                os.kill(pid, signal.SIGKILL)           # the server has not reaped it: still its pid
            except ProcessLookupError:
                pass
            if isinstance(self._expect(b"X", time.monotonic() + KILL_WAIT_S, lambda: False), str):
                self.stop()
            return code
        return code


def wait_for_lock(lock: threading.Lock, deadline: float, cancelled: Callable[[], bool]) -> str | None:
    """Take ``lock`` before ``deadline``: None, else "deadline" or "cancelled"."""
    while not lock.acquire(timeout=POLL_S):
        if cancelled():
            return "cancelled"
        if time.monotonic() >= deadline:
            return "deadline"
    return None
