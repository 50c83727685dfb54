"""Seeded fuzzing of the STEP and IGES importers (OpenCASCADE in a worker process): truncations,
bit flips, huge counts, NaN and 1e308 reals (and reals beyond a double), decreasing knots,
degree 0 and 50, applied to files Knotwork exported. Every outcome must be one plain
ExchangeError line naming the file (never OCCT's own exception text), or a design that saves,
reopens equal and draws, with plain one-line reasons for what it skipped. A read that hangs is
stopped at a shortened limit, which is an outcome like the others.

``KNOTWORK_STEP_FUZZ_CASES`` sets the cases per family (the suite runs a few; ``make fuzz`` a
long run)."""
from __future__ import annotations

import os
import random
import re
from pathlib import Path

import numpy as np
import pytest

from core.design.io import dumps, loads
from core.design.model import CurveObject, Design, SurfaceObject
from core.exchange import ExchangeError, export_design
from core.exchange.occt_reader import import_occt
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from tests.core.test_fuzz_loader import assert_drawable

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

pytest.importorskip("OCP")
CASES = int(os.environ.get("KNOTWORK_STEP_FUZZ_CASES", "10"))
#: 25 times the longest honest read of these small files here (0.2 s); a hang ends here (OCCT loops
#: for ever on some 1e308 reals), and "took longer than" is an outcome like the others
TIME_LIMIT_S = 5.0
OCCT_WORDS = ("Standard_", "Transfer_", "GeomConvert", "::", "TransferProcess", "Geom_", "StdFail")
REAL = re.compile(rb"(?<![\w.#])-?(?:\d+\.\d*|\.\d+)(?:[EeDd][+-]?\d+)?")


@pytest.fixture(scope="module")
def sources(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    """Random curves (degree 1-5, rational, closed) and surfaces, exported as STEP and IGES."""
    rng = np.random.default_rng(36)
    objects: list[CurveObject | SurfaceObject] = []
    for k, degree in enumerate((1, 2, 3, 5)):
        points = rng.normal(size=(degree + 3, 3))
        weights = rng.uniform(0.5, 2.0, degree + 3) if k % 2 else None
        objects.append(CurveObject(f"curve {k}", BSplineCurve(points, degree, weights=weights,
                                                               mode="closed" if k == 2 else "clamped")))
    for k, degree in enumerate((1, 3)):
        net = rng.normal(size=(degree + 2, degree + 3, 3))
        objects.append(SurfaceObject(f"surface {k}", BSplineSurface(net, degree)))
    folder = tmp_path_factory.mktemp("step-iges")
    out = []
    for suffix in (".step", ".igs"):
        for index, chosen in enumerate((objects[:2], objects[2:4], objects[4:], objects)):
            path = folder / f"design{index}{suffix}"
            export_design(Design(tuple(chosen)), path)
            out.append(path)
    return out


# ---------------------------------------------------------------------------- families
def truncated(rng: random.Random, data: bytes) -> bytes:
    return data[:rng.randrange(len(data))]


def bit_flips(rng: random.Random, data: bytes) -> bytes:
    out = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        i = rng.randrange(len(out))
        out[i] ^= 1 << rng.randrange(8)
    return bytes(out)


def _replace_reals(rng: random.Random, data: bytes, values: list[bytes], count: int) -> bytes:
    for _ in range(count):
        matches = list(REAL.finditer(data))
        if not matches:
            break
        match = rng.choice(matches)
        data = data[:match.start()] + rng.choice(values) + data[match.end():]
    return data


def special_reals(rng: random.Random, data: bytes) -> bytes:
    iges = not data.lstrip().startswith(b"ISO-10303")
    values = [b"1.0E308", b"-1.0E308", b"1.0E400", b"1.E-320", b"NAN", b"0.", b"1.0E300"]
    if iges:
        values = [v.replace(b"E", b"D") for v in values]
    return _replace_reals(rng, data, values, rng.randint(1, 3))


def _entity_params(data: bytes, rng: random.Random) -> tuple[int, int, list[tuple[int, int]]] | None:
    """A random B-spline entity of a STEP file: its (start, end) and its top-level parameters' spans."""
    entities = [m for m in re.finditer(rb"B_SPLINE_(?:CURVE|SURFACE)_WITH_KNOTS\(", data)]
    if not entities:
        return None
    match = rng.choice(entities)
    start, depth, spans, field = match.end(), 0, [], match.end()
    for i in range(match.end(), len(data)):
        char = data[i:i + 1]
        if char == b"(":
            depth += 1
        elif char == b")":
            if depth == 0:
                spans.append((field, i))
                return start, i, spans
            depth -= 1
        elif char == b"," and depth == 0:
            spans.append((field, i))
            field = i + 1
    return None


def _iges_params(data: bytes, rng: random.Random) -> tuple[list[str], list[bytes], int] | None:
    """A random entity 126 or 128 of an IGES file: its parameters and the lines they sit on."""
    lines = data.split(b"\n")
    starts = [i for i, line in enumerate(lines) if len(line) >= 73 and line[72:73] == b"P"
              and line[:4] in (b"126,", b"128,")]
    if not starts:
        return None
    first = rng.choice(starts)
    pointer = lines[first][64:72]
    rows = [first]
    while rows[-1] + 1 < len(lines) and lines[rows[-1] + 1][64:72] == pointer:
        rows.append(rows[-1] + 1)
    text = b"".join(lines[r][:64] for r in rows).decode("latin-1")
    return re.split(r"[,;]", text)[:-1], lines, first


def _set_params(data: bytes, rng: random.Random, change: dict[str, list[int] | str]) -> bytes:
    """Rewrite parameters of one B-spline entity: ``change`` maps 'step'/'iges' to the indices
    to replace (0-based after the name / type) and 'value' to what to write there."""
    if data.lstrip().startswith(b"ISO-10303"):
        found = _entity_params(data, rng)
        if found is None:
            return data
        _, _, spans = found
        index = rng.choice(change["step"])                            # type: ignore[arg-type]
        if index >= len(spans):
            return data
        a, b = spans[index]
        return data[:a] + str(change["value"]).encode() + data[b:]
    found_iges = _iges_params(data, rng)
    if found_iges is None:
        return data
    values, lines, first = found_iges
    index = rng.choice(change["iges"])                                # type: ignore[arg-type]
    if index >= len(values):
        return data
    values[index] = str(change["value"])
    body = ",".join(values) + ";"
    pointer = lines[first][64:72]
    rows = [i for i, line in enumerate(lines) if len(line) >= 73 and line[72:73] == b"P" and line[64:72] == pointer]
    chunks = [body[i:i + 64] for i in range(0, len(body), 64)]
    new = [f"{chunk:<64}".encode("latin-1") + pointer + b"P" + f"{rows[0] + k + 1:>7}".encode() for k, chunk
           in enumerate(chunks)]
    return b"\n".join(lines[:rows[0]] + new + lines[rows[-1] + 1:])


def huge_counts(rng: random.Random, data: bytes) -> bytes:
    value = rng.choice(["99999999", "2147483647", "-1", "1000000"])
    # STEP: the degree (1) or a multiplicity list entry; IGES 126/128: the upper indices K (1) and degrees
    return _set_params(data, rng, {"step": [1], "iges": [1, 2], "value": value})


def degrees(rng: random.Random, data: bytes) -> bytes:
    return _set_params(data, rng, {"step": [1], "iges": [2, 3, 4], "value": rng.choice(["0", "50"])})


def decreasing_knots(rng: random.Random, data: bytes) -> bytes:
    if data.lstrip().startswith(b"ISO-10303"):
        found = _entity_params(data, rng)
        if found is None:
            return data
        _, _, spans = found
        knots = [s for s in spans if data[s[0]:s[0] + 1] == b"("][-1]      # the last list: (u or v) knots
        inner = data[knots[0] + 1:knots[1] - 1].split(b",")
        return data[:knots[0]] + b"(" + b",".join(reversed(inner)) + b")" + data[knots[1]:]
    found_iges = _iges_params(data, rng)
    if found_iges is None:
        return data
    values, _, _ = found_iges
    if values[0] != "126" or len(values) < 8:
        return data
    k, m = int(values[1]), int(values[2])
    knots = values[7:7 + k + m + 2]
    change: dict[str, list[int] | str] = {"step": [], "iges": [7 + rng.randrange(len(knots))],
                                          "value": f"{-1.0 - rng.random():.6f}"}
    return _set_params(data, random.Random(rng.random()), change) if knots else data


FAMILIES = [truncated, bit_flips, huge_counts, special_reals, decreasing_knots, degrees]


def check_line(text: str) -> None:
    assert "\n" not in text and len(text) < 600, text
    assert not any(word in text for word in OCCT_WORDS), text


@pytest.mark.parametrize("family", FAMILIES, ids=lambda f: f.__name__)
def test_fuzzed_step_and_iges_files_are_one_plain_line_or_designs_that_reopen(
        family, sources: list[Path], tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    counts = {source: len(import_occt(source, "step" if source.suffix == ".step" else "iges").design.objects)
              for source in sources} if family is decreasing_knots else {}
    rng = random.Random(f"knotwork-step-iges-{family.__name__}")
    outcomes = {"imported": 0, "refused": 0}
    for case in range(CASES):
        source = rng.choice(sources)
        damaged = tmp_path / f"case{case}{source.suffix}"
        damaged.write_bytes(family(rng, source.read_bytes()))
        fmt = "step" if source.suffix == ".step" else "iges"
        try:
            result = import_occt(damaged, fmt, time_limit=TIME_LIMIT_S)
        except ExchangeError as exc:
            assert str(exc).startswith(f"{damaged}: "), (case, source.name, str(exc))
            check_line(str(exc))
            outcomes["refused"] += 1
            continue
        except Exception as exc:                                  # pragma: no cover - the failure report
            raise AssertionError(f"case {case} ({source.name}): {type(exc).__name__}: {exc}") from exc
        assert loads(dumps(result.design)) == result.design, (case, source.name)
        assert_drawable(result.design)
        if family is decreasing_knots:                            # nothing dropped without a word
            assert len(result.design.objects) + len(result.skipped) >= counts[source], (case, source.name)
        for name, why in result.skipped:
            check_line(f"{name}: {why}")
        for note in result.notes:
            check_line(note)
        outcomes["imported"] += 1
    assert sum(outcomes.values()) == CASES


def test_the_families_change_the_files(sources: list[Path]) -> None:
    """Each family does what it says on these exports (so the fuzz is not testing unchanged files)."""
    rng = random.Random(0)
    for family in FAMILIES:
        changed = sum(family(rng, s.read_bytes()) != s.read_bytes() for s in sources)
        assert changed >= len(sources) // 2, family.__name__
