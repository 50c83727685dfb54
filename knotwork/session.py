"""Where the verbs of :mod:`knotwork` act: a *session* holds one design and its undo history.

Two kinds exist. :class:`MemorySession` holds a plain :class:`~core.design.model.Design` (for
``knotwork run``, a script of one's own, a replay of the editor's log); the editor's console binds
the same verbs to the open document through ``app.console.session.DocumentSession``, which
pushes every change as the editor's own undo commands. The verbs read :func:`current`, which
:func:`use` sets for a ``with`` block; with no session set, one on an empty design is made on
first use, so ``import knotwork`` alone is enough in a script of one's own.

Each change (``replace``, ``insert``, ``remove``) is one undo step; :meth:`step` groups several
into one. Every change carries ``line``, the Python line that makes it (:mod:`knotwork.lines`).
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import replace as with_fields
from typing import ContextManager, Iterator, Protocol

from core.design.model import Design, DesignObject
from core.errors import SplineError


class HistoryError(SplineError):
    """Undo or redo past the end of the history."""


class Session(Protocol):
    #: the largest deviation a knot removal or degree reduction may cause (model units)
    tolerance: float

    def design(self) -> Design: ...
    def replace(self, index: int, obj: DesignObject, text: str, line: str) -> None: ...
    def insert(self, obj: DesignObject, index: int | None, text: str, line: str) -> None: ...
    def remove(self, index: int, text: str, line: str) -> None: ...
    def step(self, text: str) -> ContextManager[None]: ...
    def mark(self, text: str) -> None: ...
    def undo(self, times: int = 1) -> None: ...
    def redo(self, times: int = 1) -> None: ...


class MemorySession:
    """A design in memory with an undo history of whole designs (values are immutable, so a
    step costs one tuple). ``log`` keeps the line of every change made, in order."""

    def __init__(self, design: Design | None = None, tolerance: float = 1e-3) -> None:
        self._design = design if design is not None else Design()
        self.tolerance = tolerance
        self._done: list[Design] = []
        self._undone: list[Design] = []
        self._depth = 0
        self._before: Design | None = None
        self.log: list[str] = []

    def design(self) -> Design:
        return self._design

    def load(self, design: Design) -> None:
        """Replace the design and forget the history (``knotwork.open``)."""
        self._design, self._done, self._undone = design, [], []

    def _change(self, objects: list[DesignObject], line: str) -> None:
        if self._depth == 0:
            self._done.append(self._design)
            self._undone.clear()
        self._design = with_fields(self._design, objects=tuple(objects))
        if line:
            self.log.append(line)

    def replace(self, index: int, obj: DesignObject, text: str, line: str) -> None:
        objects = list(self._design.objects)
        objects[index] = obj
        self._change(objects, line)

    def insert(self, obj: DesignObject, index: int | None, text: str, line: str) -> None:
        objects = list(self._design.objects)
        objects.insert(len(objects) if index is None else index, obj)
        self._change(objects, line)

    def remove(self, index: int, text: str, line: str) -> None:
        objects = list(self._design.objects)
        del objects[index]
        self._change(objects, line)

    @contextmanager
    def step(self, text: str) -> Iterator[None]:
        """One undo step for everything done inside; on an error everything inside is undone."""
        if self._depth == 0:
            self._before = self._design
        self._depth += 1
        try:
            yield
        except BaseException:
            self._depth -= 1
            if self._depth == 0 and self._before is not None:
                self._design = self._before
            raise
        self._depth -= 1
        if self._depth == 0 and self._before is not None and self._before is not self._design:
            self._done.append(self._before)
            self._undone.clear()

    def mark(self, text: str) -> None:
        """An undo step that changes nothing (the editor's history had one)."""
        if self._depth == 0:
            self._done.append(self._design)
            self._undone.clear()

    def undo(self, times: int = 1) -> None:
        _check_times(times, len(self._done), "undo")
        for _ in range(times):
            self._undone.append(self._design)
            self._design = self._done.pop()

    def redo(self, times: int = 1) -> None:
        _check_times(times, len(self._undone), "redo")
        for _ in range(times):
            self._done.append(self._design)
            self._design = self._undone.pop()


def _check_times(times: int, available: int, what: str) -> None:
    if isinstance(times, bool) or not isinstance(times, int) or times < 0:
        raise HistoryError(f"times: must be a whole number >= 0, got {times!r}")
    if times > available:
        raise HistoryError(f"{what}: only {available} step(s) to {what}, asked for {times}")


_current: list[Session] = []
_default: list[MemorySession] = []


def current() -> Session:
    """The session the verbs act on: the innermost :func:`use`, else a session of its own."""
    if _current:
        return _current[-1]
    if not _default:
        _default.append(MemorySession())
    return _default[0]


@contextmanager
def use(session: Session) -> Iterator[Session]:
    """Make ``session`` the one the verbs act on inside the ``with`` block."""
    _current.append(session)
    try:
        yield session
    finally:
        _current.remove(session)


def bind(session: Session) -> None:
    """Make ``session`` current until :func:`unbind` (the editor's console, for its lifetime)."""
    _current.append(session)


def unbind(session: Session) -> None:
    if session in _current:
        _current.remove(session)
