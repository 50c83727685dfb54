"""One way to update a widget without it reporting the change back (no feedback loops)."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from PyQt6.QtCore import QObject


@contextmanager
def signals_blocked(*objects: QObject) -> Iterator[None]:
    """Block the signals of ``objects`` inside the ``with`` block, restoring their old state."""
    previous = [o.blockSignals(True) for o in objects]
    try:
        yield
    finally:
        for o, was in zip(objects, previous):
            o.blockSignals(was)
