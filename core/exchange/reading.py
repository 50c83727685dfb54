"""Reading a foreign file with a third-party reader (ezdxf, rhino3dm) that trusts its input.

A hostile or damaged file makes such a reader raise whatever its code meets: ``StopIteration``
from a truncated DXF, ``OverflowError`` for ``inf`` where an integer belongs, ``ValueError``
for a number that is not one, ``IndexError``, ``RecursionError``. :class:`ReaderGuard` turns
every one of them into one :class:`ExchangeError` naming the file, and collects what the
reader logs (ezdxf warns once per repeated entity handle: 2,999 lines for one damaged file)
into notes that say each kind of warning once, with its count.
"""
from __future__ import annotations

import logging
import os
import re
import signal
import time
from collections import Counter
from pathlib import Path
from types import TracebackType
from typing import Callable, Literal

from .common import ExchangeError, ImportCancelled, cancel_requested

#: numbers and hexadecimal handles vary between repeats of one warning; the rest is its kind
VARIABLE = re.compile(r"#?\b(?:0x)?[0-9A-Fa-f]*\d[0-9A-Fa-f]*\b")


class _Collector(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.kinds: Counter[str] = Counter()
        self.first: dict[str, str] = {}

    def emit(self, record: logging.LogRecord) -> None:
        try:
            message = record.getMessage()
        except Exception:
            message = str(record.msg)
        kind = VARIABLE.sub("#", message)
        self.kinds[kind] += 1
        self.first.setdefault(kind, message)


class ReaderGuard:
    """``with ReaderGuard(path, "DXF", "ezdxf") as guard:`` around the reader's calls; after it,
    ``guard.notes()`` are the reader's warnings, each kind once."""

    def __init__(self, path: Path, fmt: str, logger: str | None = None) -> None:
        self.path, self.fmt = path, fmt
        self.logger = logging.getLogger(logger) if logger else None
        self.collector = _Collector()
        self._propagate = True

    def __enter__(self) -> "ReaderGuard":
        if self.logger is not None:
            self.logger.addHandler(self.collector)
            self._propagate, self.logger.propagate = self.logger.propagate, False
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> Literal[False]:
        if self.logger is not None:
            self.logger.removeHandler(self.collector)
            self.logger.propagate = self._propagate
        if exc is None or isinstance(exc, (ExchangeError, KeyboardInterrupt, SystemExit, GeneratorExit)):
            return False
        if isinstance(exc, MemoryError):
            raise ExchangeError(f"{self.path}: not importable: reading it needs more memory than there is") from exc
        raise ExchangeError(f"{self.path}: not a readable {self.fmt} file ({describe(exc)})") from exc

    def notes(self) -> list[str]:
        out = []
        for kind, count in self.collector.kinds.items():
            first = self.collector.first[kind]
            more = f" ({count:,} times, e.g. this one)" if count > 1 else ""
            out.append(f"{self.fmt} reader: {first[:200]}{more}")
        return out


def one_line(text: str, limit: int = 160) -> str:
    """``text`` with its whitespace (newlines included) collapsed, cut to ``limit`` characters."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def describe(exc: BaseException) -> str:
    """One short line for an exception a reader raised: its kind and message."""
    text = one_line(str(exc))
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


PROBE_SECONDS = 20.0                 # a reader that takes longer on one file has stopped responding
PROBE_MEMORY = 4 * 2**30             # the probe's address space: a damaged count must not exhaust the machine


def probe(path: Path, fmt: str, read: Callable[[], object], seconds: float | None = None) -> None:
    """Run ``read`` once in a forked child first, for a reader whose native code can hang or
    crash the whole process on a damaged file (rhino3dm loops forever on some bit flips of a
    .3dm): a child that does not finish in ``seconds`` is killed, one that dies of a signal is
    reported, each as an :class:`ExchangeError` naming the file. Where ``fork`` is missing
    (Windows) the file is read directly."""
    if not hasattr(os, "fork"):
        return
    pid = os.fork()
    if pid == 0:                                           # the child: read, report by exit status only
        code = 1
        try:
            import resource

            resource.setrlimit(resource.RLIMIT_AS, (PROBE_MEMORY, PROBE_MEMORY))
            read()
            code = 0
        finally:
            os._exit(code)
    seconds = PROBE_SECONDS if seconds is None else seconds
    deadline = time.monotonic() + seconds
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if cancel_requested():                             # the editor's Cancel
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            raise ImportCancelled(f"{path}: reading the {fmt} file was cancelled")
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            raise ExchangeError(f"{path}: not a readable {fmt} file (the reader stopped responding on it: "
                                f"no answer after {seconds:g} s)")
        time.sleep(0.005)
    if os.WIFSIGNALED(status):
        raise ExchangeError(f"{path}: not a readable {fmt} file (the reader crashed on it: signal "
                            f"{signal.Signals(os.WTERMSIG(status)).name})")
