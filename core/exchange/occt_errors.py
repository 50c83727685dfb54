"""OpenCASCADE's exceptions in plain words.

OCP raises each OCCT exception as a Python class of its own, derived from ``Exception`` and not
from ``OCP.Standard.Standard_Failure`` (``except Standard_Failure`` catches none of them), with
OCCT's own text ("GeomConvert::SurfaceToBSplineSurface() - infinite surface"). :func:`occt_errors`
gives the classes to catch, :func:`plain_reason` the sentence a user reads instead.
"""
from __future__ import annotations

import re
import sys

#: (words in the class name or the message, the plain reason), first match wins
REASONS: tuple[tuple[tuple[str, ...], str], ...] = (
    (("infinite",), "its geometry is unbounded (an infinite plane, line or cylinder), which has no B-spline form"),
    (("out of range", "OutOfRange", "RangeError"), "a parameter or index lies outside its allowed range"),
    (("Overflow", "NumericError", "DivideByZero", "Underflow"), "a computation overflowed (a value too large?)"),
    (("NullObject", "NoSuchObject", "Unresolved"), "it refers to an entity that is missing"),
    (("NotDone",), "OpenCASCADE could not complete its conversion"),
    (("TransferFailure", "Transfer"), "OpenCASCADE could not translate it"),
    (("ConstructionError",), "OpenCASCADE cannot build its geometry from these values"),
    (("DomainError",), "a value lies outside the domain of its geometry"),
    (("OutOfMemory",), "reading it needs more memory than there is"),
)


def is_occt_error(exc: BaseException) -> bool:
    """Whether ``exc`` is one of OpenCASCADE's exceptions."""
    return type(exc).__module__.startswith("OCP")


def occt_errors() -> tuple[type[BaseException], ...]:
    """The OCP exception classes of the OCP modules loaded so far (for an ``except`` clause)."""
    found: list[type[BaseException]] = []
    for name, module in list(sys.modules.items()):
        if not name.startswith("OCP") or module is None:
            continue
        for value in vars(module).values():
            if isinstance(value, type) and issubclass(value, Exception) and value.__module__.startswith("OCP"):
                found.append(value)
    return tuple(dict.fromkeys(found)) or (RuntimeError,)


def plain_reason(exc: BaseException) -> str:
    """What went wrong, without OCCT's function names: one short sentence."""
    if not is_occt_error(exc):
        text = " ".join(str(exc).split())
        return text[:200] or type(exc).__name__
    words = f"{type(exc).__name__} {exc}"
    for keys, reason in REASONS:
        if any(key.lower() in words.lower() for key in keys):
            return reason
    return "OpenCASCADE could not convert it"


# ---------------------------------------------------------------------------- reals beyond a double
#: a STEP string ('...', '' inside) or a real with an exponent (IGES writes D for E)
TOKEN = re.compile(r"'(?:[^']|'')*'|(?<![\w.#])[+-]?(?:\d+\.?\d*|\.\d+)[EeDd][+-]?\d+")
STEP_ENTITY = re.compile(r"#(\d+)\s*=\s*([A-Z_0-9]*)\s*\(")
#: STEP parameters worth naming (1-based, top level): the rest is "parameter N"
STEP_FIELDS = {
    "B_SPLINE_CURVE_WITH_KNOTS": {3: "control point", 8: "knot"},
    "B_SPLINE_SURFACE_WITH_KNOTS": {4: "control point", 11: "u knot", 12: "v knot"},
    "CARTESIAN_POINT": {2: "coordinate"},
    "DIRECTION": {2: "direction ratio"},
    "VECTOR": {3: "magnitude"},
    "CIRCLE": {3: "radius"},
}
MAX_REAL = sys.float_info.max


def _overflows(token: str) -> bool:
    try:
        return abs(float(token.replace("D", "E").replace("d", "e"))) > MAX_REAL
    except ValueError:
        return False


def _step_place(text: str, at: int) -> str:
    start = text.rfind(";", 0, at) + 1
    match = STEP_ENTITY.search(text, start, at)
    if match is None:
        return "a value"
    label, kind = match.group(1), match.group(2)
    depth, parameter = 0, 1
    for char in text[match.end():at]:
        if char == "(":
            depth += 1
        elif char == ")":
            depth -= 1
        elif char == "," and depth == 0:
            parameter += 1
    field = STEP_FIELDS.get(kind, {}).get(parameter, f"parameter {parameter}")
    return f"entity #{label} ({kind or 'a complex entity'}): its {field}"


def _iges_126_field(index: int, values: list[str]) -> str:
    """The name of parameter ``index`` (1-based after the type) of a rational B-spline curve."""
    try:
        k, m = int(values[1]), int(values[2])
    except (IndexError, ValueError):
        return f"parameter {index}"
    knots, weights = k + m + 2, k + 1
    if index <= 6:
        return ("upper index K", "degree M", "property 1", "property 2", "property 3", "property 4")[index - 1]
    if index < 7 + knots:
        return "knot"
    if index < 7 + knots + weights:
        return "weight"
    if index < 7 + knots + weights + 3 * weights:
        return "control point"
    return f"parameter {index}"


def _iges_field(kind: str, index: int, values: list[str]) -> str:
    if kind == "110":
        return "start point" if index <= 3 else "end point" if index <= 6 else f"parameter {index}"
    if kind == "116":
        return "coordinate" if index <= 3 else f"parameter {index}"
    if kind == "126":
        return _iges_126_field(index, values)
    return f"parameter {index}"


IGES_KINDS = {"100": "circular arc", "110": "line", "116": "point", "126": "B-spline curve",
              "128": "B-spline surface", "102": "composite curve", "142": "curve on surface", "144": "trimmed surface"}


def _iges_place(text: str, at: int) -> str:
    """Which parameter of which entity (its directory entry number) the offset ``at`` falls in."""
    lines = text.splitlines(keepends=True)
    offset, row = 0, 0
    while row < len(lines) and offset + len(lines[row]) <= at:
        offset += len(lines[row])
        row += 1
    line = lines[row] if row < len(lines) else ""
    if not (len(line) >= 73 and line[72] == "P" and line[64:72].strip().isdigit()):
        return "a value"
    entity = line[64:72]
    first = row
    while first > 0 and len(lines[first - 1]) >= 73 and lines[first - 1][64:72] == entity:
        first -= 1
    before = "".join(line_[:64] for line_ in lines[first:row]) + line[:min(64, at - offset)]
    values = [v.strip() for v in re.split(r"[,;]", before)]
    kind, index = values[0], len(values) - 1
    name = IGES_KINDS.get(kind, f"type {kind}")
    return f"entity DE {int(entity)} ({name}): its {_iges_field(kind, index, values)}"


def _iges_parameters(text: str) -> str:
    """``text`` with everything but the IGES parameter data (columns 1-64 of the P lines) blanked,
    the offsets kept."""
    kept = []
    for line in text.splitlines(keepends=True):
        body = line.rstrip("\r\n")
        end = line[len(body):]
        if len(body) >= 73 and body[72] == "P":
            kept.append(body[:64] + " " * (len(body) - 64) + end)
        else:
            kept.append(" " * len(body) + end)
    return "".join(kept)


def overflowing_real(text: str, fmt: str) -> str | None:
    """Where the file writes a real beyond the largest double (``1.0D400``), in words, with the
    value; None when it writes none. OCCT reads such a real as infinity and then loops for ever
    (an IGES line) or makes NaN points of it (a STEP knot). In IGES only the parameter data are
    read (columns 1-64 of the lines marked P): the directory entries' fixed fields, such as
    ``000010200D0000305``, are digits and a D that only look like a real."""
    scanned = _iges_parameters(text) if fmt == "iges" else text
    for match in TOKEN.finditer(scanned):
        token = match.group(0)
        if token.startswith("'") or not _overflows(token):
            continue
        place = _step_place(text, match.start()) if fmt == "step" else _iges_place(text, match.start())
        return f"{place} {token.strip()} is beyond the largest number a file may hold ({MAX_REAL:.3g})"
    return None
