"""What an import may hand over: the limits of a design file, applied to the objects a foreign
file held, so that a design that import produced always saves, reopens and draws.

Each object goes through the loader's own validation (:func:`core.design.io.design_from_dict` on
its file form), so an import accepts exactly what a design file may hold. What can be mended
without changing the geometry is mended and listed as a note:

* a name that is empty or longer than the file's 200 characters is shortened (or replaced by the
  file's label for the object); a name already taken becomes ``"name 2"`` (``"name (2)"`` when
  the name itself ends in a number, so ``"weight 5"`` does not become the unreadable
  ``"weight 5 2"``);
* a domain shorter than ``MIN_DOMAIN`` is rescaled by a power of two, which is exact in binary
  floating point (every knot is multiplied by the same ``2^k``; the curve is the same point set,
  reparametrised linearly);
* more samples per span than the sample cap allows are lowered to the most that fit;
* display settings that do not validate fall back to the defaults (the colour is kept).

What cannot be mended (coordinates beyond 1e40, weights outside 1e±100, knots beyond 1e15, a
knot span too short for its domain, objects beyond the thousandth) is skipped, with the reason.
"""
from __future__ import annotations

import re
from dataclasses import replace
from typing import Any, Iterable

import numpy as np

from core.design.io import FORMAT, VERSION, design_from_dict, object_to_dict
from core.design.limits import (
    MAX_CURVE_SAMPLES,
    MAX_KNOT,
    MAX_OBJECTS,
    MAX_SURFACE_SAMPLES,
    MIN_DOMAIN,
    spans_in_domain,
)
from core.design.model import CurveObject, DesignObject
from core.errors import DesignFileError

MAX_NAME = 200                       # the schema's maxLength of an object name
ENDS_IN_NUMBER = re.compile(r"\d$")


def short_name(name: str, fallback: str) -> tuple[str, str | None]:
    """A name of 1..MAX_NAME characters, and a note when it had to change."""
    clean = name.strip() if isinstance(name, str) else ""
    if not clean:
        return fallback[:MAX_NAME], f"has no name; named {fallback[:MAX_NAME]!r}"
    if len(clean) > MAX_NAME:
        cut = clean[:MAX_NAME].rstrip()
        return cut, f"name of {len(clean):,} characters shortened to {MAX_NAME}"
    return clean, None


def unique_name(name: str, taken: set[str]) -> str:
    """``name``, or the first free ``"name 2"``, ``"name 3"``... (``"name (2)"`` when ``name`` ends
    in a digit), shortened so the result still fits MAX_NAME characters."""
    if name not in taken:
        return name
    pattern = " ({})" if ENDS_IN_NUMBER.search(name) else " {}"
    k = 2
    while True:
        suffix = pattern.format(k)
        candidate = name[:MAX_NAME - len(suffix)].rstrip() + suffix
        if candidate not in taken:
            return candidate
        k += 1


def power_of_two_scale(low: float, high: float) -> float:
    """The smallest ``2^k`` that makes ``high - low`` at least MIN_DOMAIN (1.0 when it is)."""
    length = high - low
    if length >= MIN_DOMAIN or not length > 0:
        return 1.0
    k = int(np.ceil(np.log2(MIN_DOMAIN / length)))
    while (high * 2.0**k) - (low * 2.0**k) < MIN_DOMAIN:
        k += 1
    return 2.0**k


def _rescaled_domains(data: dict[str, Any], obj: DesignObject) -> list[str]:
    """Rescale each too-short domain of ``obj`` in its file form ``data``; notes of what changed."""
    notes: list[str] = []
    directions = obj.directions
    for axis, direction in enumerate(directions):
        low, high = direction.domain
        scale = power_of_two_scale(low, high)
        if scale == 1.0:
            continue
        knots = (np.asarray(direction.knots, float) * scale)
        if not np.all(np.abs(knots) <= MAX_KNOT):
            continue                                 # the loader names the knot range
        if isinstance(obj, CurveObject):
            data["knots"] = knots.tolist()
            which = "domain"
        else:
            current = list(data.get("knots") or [None, None])     # each direction's knots or null
            current[axis] = knots.tolist()
            data["knots"] = current
            which = f"{'uv'[axis]} domain"
        notes.append(f"{which} [{low:g}, {high:g}] is shorter than {MIN_DOMAIN:g}: knots multiplied by "
                     f"2^{int(np.log2(scale))} (exact; the same shape)")
    return notes


def _fitted_samples(data: dict[str, Any], obj: DesignObject) -> list[str]:
    """Lower ``samples_per_span`` to the most the sample cap allows for this object."""
    if not obj.directions:                       # a point object draws no samples
        return []
    per = int(obj.display.samples_per_span)
    spans = [spans_in_domain(d) for d in obj.directions]
    cap = MAX_CURVE_SAMPLES if isinstance(obj, CurveObject) else MAX_SURFACE_SAMPLES

    def count(k: int) -> int:
        return int(np.prod([s * k + 1 for s in spans]))

    if count(per) <= cap:
        return []
    fitted = per
    while fitted > 1 and count(fitted) > cap:
        fitted = max(1, min(fitted - 1, int(fitted * (cap / count(fitted)) ** (1 / len(spans)))))
    data["display"]["samples_per_span"] = fitted
    return [f"samples_per_span {per} lowered to {fitted} (at most {cap:,} samples per object)"]


def _load_one(data: dict[str, Any]) -> DesignObject:
    design = design_from_dict({"format": FORMAT, "version": VERSION, "objects": [data]})
    return design.objects[0]


def _reason(exc: DesignFileError) -> str:
    return "; ".join(e.removeprefix("objects[0].") for e in exc.errors[:3])


def admit_object(obj: DesignObject, name: str) -> tuple[DesignObject | None, list[str], str | None]:
    """``obj`` named ``name`` as the loader accepts it (mended where it can be), the notes on
    what was mended, and the reason when it cannot be accepted."""
    try:
        data = object_to_dict(replace(obj, name=name))
    except (ValueError, TypeError, OverflowError) as exc:
        return None, [], f"cannot be written as a design object ({exc})"
    notes = _rescaled_domains(data, obj) + _fitted_samples(data, obj)
    try:
        return _load_one(data), notes, None
    except DesignFileError as exc:
        first = exc
    defaults: Any = type(obj.display)(color=obj.display.color)
    plain = dict(data, display=object_to_dict(replace(obj, display=defaults))["display"])
    try:
        loaded = _load_one(plain)
    except DesignFileError:
        return None, [], _reason(first)
    return loaded, notes + [f"display settings ignored ({_reason(first)}); the defaults are used"], None


def admit(candidates: Iterable[tuple[str, str, DesignObject]]
          ) -> tuple[list[DesignObject], list[tuple[str, str]], list[str]]:
    """The objects (label, wanted name, object) an import keeps, what it skipped (label, reason)
    and notes on what it mended (each naming the object)."""
    kept: list[DesignObject] = []
    skipped: list[tuple[str, str]] = []
    notes: list[str] = []
    taken: set[str] = set()
    over: list[str] = []
    for label, wanted, obj in candidates:
        if len(kept) >= MAX_OBJECTS:
            over.append(label)
            continue
        name, note = short_name(wanted, label)
        unique = unique_name(name, taken)
        object_notes = [note] if note else []
        if unique != name:
            object_notes.append(f"name {name[:60]!r} already used; named {unique[:70]!r}")
        admitted, mended, reason = admit_object(obj, unique)
        if admitted is None:
            skipped.append((label, reason or "refused"))
            continue
        taken.add(unique)
        kept.append(admitted)
        notes += [f"object {unique[:70]!r} ({label}): {n}" for n in object_notes + mended]
    if over:
        first = over[0] if len(over) == 1 else f"{over[0]} .. {over[-1]}"
        skipped.append((first, f"{len(over):,} object(s) beyond the {MAX_OBJECTS} a design may hold"))
    return kept, skipped, notes


MAX_DESCRIPTION = 1000               # the schema's maxLength of the design's description


def admitted_description(text: Any, notes: list[str]) -> str:
    """The file's description as a design may hold it: one line of at most MAX_DESCRIPTION
    characters (a longer one is shortened, a note says so)."""
    if not isinstance(text, str):
        return ""
    line = " ".join(text.split())
    if len(line) > MAX_DESCRIPTION:
        notes.append(f"description of {len(line):,} characters shortened to {MAX_DESCRIPTION}")
        line = line[:MAX_DESCRIPTION - 3].rstrip() + "..."
    try:
        design_from_dict({"format": FORMAT, "version": VERSION, "description": line, "objects": []})
    except DesignFileError as exc:
        notes.append(f"description ignored ({exc.errors[0]})")
        return ""
    return line
