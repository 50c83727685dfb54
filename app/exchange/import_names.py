"""The names imported objects take in the open design.

Names stay unique (the console's verbs address objects by name). An imported object whose name
is free keeps it; one whose name is taken says where it came from: ``"curve (part.step)"``, and
only where that is taken too a number after it, ``"curve (part.step) 2"``. The import's notice
lists the renamed objects (:func:`renamed_words`).
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence

from core.exchange.admission import MAX_NAME


def _fitted(base: str, suffix: str) -> str:
    """``base + suffix`` within MAX_NAME characters (the base shortened, the suffix kept)."""
    return base[:max(1, MAX_NAME - len(suffix))].rstrip() + suffix


def imported_names(names: Sequence[str], source: str, taken: Iterable[str]) -> list[str]:
    """The names for a file's objects (``names``, unique among themselves) arriving in a design
    whose objects already have the names ``taken``; ``source`` is the file's name."""
    used = set(taken)
    keep = [name not in used for name in names]
    used |= {name for name, kept in zip(names, keep) if kept}    # a later object's own name is reserved
    result = []
    for name, kept in zip(names, keep):
        if kept:
            result.append(name)
            continue
        candidate, k = _fitted(name, f" ({source})"), 2
        while candidate in used:
            candidate, k = _fitted(name, f" ({source}) {k}"), k + 1
        used.add(candidate)
        result.append(candidate)
    return result


def renamed_words(old: Sequence[str], new: Sequence[str], shown: int = 3) -> str:
    """'' where nothing was renamed; else e.g. "2 renamed, their names were taken: 'curve (part.step)',
    'net (part.step)'" (each new name holds the old one; the first ``shown``, then how many more)."""
    pairs = [(a, b) for a, b in zip(old, new) if a != b]
    if not pairs:
        return ""
    listed = ", ".join(repr(b) for _, b in pairs[:shown])
    more = f" and {len(pairs) - shown} more" if len(pairs) > shown else ""
    return f"{len(pairs)} renamed, their names were taken: {listed}{more}"
