"""Seeded fuzzing of the loader: byte mutations, tree mutations and special values of the example
files, and special files. Every outcome must be "loaded, drawable and saveable" or "refused,
each line naming its place". ``KNOTWORK_FUZZ_CASES`` sets the number of cases per family (the
suite runs a bounded number; ``make fuzz`` a long run)."""
from __future__ import annotations

import json
import os
import random
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from core.design.io import DesignFileError, dumps, load_design, loads
from core.design.model import CurveObject, Design

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "resources" / "examples").glob("*.json"))
TEXTS = [p.read_bytes() for p in EXAMPLES]
CASES = int(os.environ.get("KNOTWORK_FUZZ_CASES", "400"))
PLACE = re.compile(r'^(file|[A-Za-z_]+)(\[\d+\]|\.[A-Za-z_]+|\."[^"\n]*"?\.*)*: \S')
SPECIAL_VALUES: list[Any] = [0, -1, 1, 2, 3.5, 32.0, 1e308, -1e308, 1e-320, 5e-324, 1e150, 10**309, 2**64,
                             -(2**63), "", "x" * 300, "#zzzzzz", None, True, False, [], {}, [[]], [None],
                             [0, 0, 0], [1e300, 1e-300, 1.0], [[1e308, 0, 0]], {"a": 1}, list(range(50))]
SPECIAL_TEXT = ["NaN", "Infinity", "-Infinity", "1e999", "9" * 400, "-0", "1E+308", "0.0e-400", '"\\ud800"',
                "[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]"]


def check_outcome(raw: bytes | str) -> str:
    """'loaded' or 'refused', after checking what each promises."""
    try:
        design = loads(raw)
    except DesignFileError as exc:
        assert 1 <= len(exc.errors) <= 20, exc.errors
        for line in exc.errors:
            assert "\n" not in line and len(line) < 500 and PLACE.match(line), line
        return "refused"
    assert_drawable(design)
    assert loads(dumps(design)) == design
    return "loaded"


def assert_drawable(design: Design) -> None:
    for obj in design.objects:
        if isinstance(obj, CurveObject):
            low, high = obj.curve.domain
            values = obj.curve.derivatives(np.linspace(low, high, 9), 2)
        else:
            (u0, u1), (v0, v1) = obj.surface.domain
            u, v = np.linspace(u0, u1, 5), np.linspace(v0, v1, 5)
            values = obj.surface.evaluate(u, v).ravel()
            # a normal is NaN exactly where no tangent plane exists (a net collapsed to a point or
            # a line, a cone apex); wherever it exists it is a unit vector
            normals = obj.surface.normals(u, v).reshape(-1, 3)
            known = np.isfinite(normals).all(axis=1)
            assert (np.isnan(normals[~known]).all()), obj.name
            np.testing.assert_allclose(np.linalg.norm(normals[known], axis=1), 1.0, atol=1e-9, err_msg=obj.name)
        assert np.isfinite(values).all(), obj.name


def byte_mutation(rng: random.Random) -> bytes:
    data = bytearray(rng.choice(TEXTS))
    for _ in range(rng.randint(1, 4)):
        if not data:
            break
        i = rng.randrange(len(data))
        kind = rng.randrange(5)
        if kind == 0:
            data[i] = rng.randrange(256)
        elif kind == 1:
            data[i:i] = rng.choice([b"{", b"}", b"[", b"]", b",", b'"', b":", b"-", b"e", b"9" * 40, b"\xff", b"\x00"])
        elif kind == 2:
            del data[i:i + rng.randint(1, 40)]
        elif kind == 3:
            j = rng.randrange(len(data))
            data[i:i] = data[j:j + rng.randint(1, 80)]
        else:
            del data[i:]
    return bytes(data)


def _nodes(tree: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [path]
    if isinstance(tree, dict):
        for k, v in tree.items():
            out += _nodes(v, path + (k,))
    elif isinstance(tree, list):
        for i, v in enumerate(tree[:8]):
            out += _nodes(v, path + (i,))
    return out


def tree_mutation(rng: random.Random) -> str:
    tree = json.loads(rng.choice(TEXTS))
    for _ in range(rng.randint(1, 3)):
        path = rng.choice(_nodes(tree)[1:])
        parent = tree
        for part in path[:-1]:
            parent = parent[part]
        key = path[-1]
        kind = rng.randrange(4)
        if kind == 0:
            parent[key] = rng.choice(SPECIAL_VALUES)
        elif kind == 1 and isinstance(parent, dict):
            del parent[key]
        elif kind == 2 and isinstance(parent[key], list) and all(isinstance(x, float) for x in parent[key]):
            parent[key] = [x * rng.choice([1e300, 1e-300, -1, 0, 1e12]) for x in parent[key]]
        elif isinstance(parent, dict):
            parent[rng.choice(["extra", "degree", "weights", "knots"])] = rng.choice(SPECIAL_VALUES)
    return json.dumps(tree)


def special_value_text(rng: random.Random) -> str:
    text = rng.choice(TEXTS).decode()
    numbers = list(re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?", text))
    match = rng.choice(numbers)
    return text[: match.start()] + rng.choice(SPECIAL_TEXT) + text[match.end():]


@pytest.mark.parametrize("family", [byte_mutation, tree_mutation, special_value_text], ids=lambda f: f.__name__)
def test_fuzzed_files_load_or_are_refused_with_their_place(family) -> None:  # type: ignore[no-untyped-def]
    rng = random.Random(f"knotwork-{family.__name__}")
    outcomes = {"loaded": 0, "refused": 0}
    for case in range(CASES):
        raw = family(rng)
        try:
            outcomes[check_outcome(raw)] += 1
        except AssertionError:
            raise
        except Exception as exc:                                  # pragma: no cover - the failure report
            raise AssertionError(f"case {case}: {type(exc).__name__}: {exc}\n{raw[:2000]!r}") from exc
    assert outcomes["refused"] > 0


def test_special_files_are_refused(tmp_path: Path) -> None:
    (tmp_path / "folder").mkdir()
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "loop").symlink_to(tmp_path / "loop")
    (tmp_path / "empty").write_bytes(b"")
    (tmp_path / "bom-only").write_bytes(b"\xef\xbb\xbf")
    for path in [tmp_path / n for n in ("folder", "fifo", "loop", "empty", "bom-only", "missing")] + \
            [Path("/dev/zero"), Path("/dev/urandom"), Path("/proc/self/status")]:
        with pytest.raises(DesignFileError) as info:
            load_design(path)
        assert len(info.value.errors) == 1 and info.value.errors[0].startswith("file: "), (path, info.value.errors)


# ---------------------------------------------------------------------------- the importers
IMPORT_CASES = int(os.environ.get("KNOTWORK_IMPORT_FUZZ_CASES", "40"))
IMPORT_EXAMPLES = ("closed-cubic", "surface-modes", "tubes", "rational-circle", "degree-6-interior-knots")


@pytest.fixture(scope="module")
def exports(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    """The example designs exported as .3dm and .dxf (surfaces: .3dm only)."""
    pytest.importorskip("ezdxf")
    pytest.importorskip("rhino3dm")
    from core.exchange import ExchangeError, export_design

    folder = tmp_path_factory.mktemp("exports")
    out = []
    for name in IMPORT_EXAMPLES:
        design = load_design(Path(__file__).resolve().parents[2] / "resources" / "examples" / f"{name}.json")
        for suffix in (".3dm", ".dxf"):
            try:
                export_design(design, folder / f"{name}{suffix}")
            except ExchangeError:
                continue
            out.append(folder / f"{name}{suffix}")
    return out


def _truncated(rng: random.Random, data: bytes) -> bytes:
    return data[:rng.randrange(len(data))]


def _bit_flips(rng: random.Random, data: bytes) -> bytes:
    out = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        i = rng.randrange(len(out))
        out[i] ^= 1 << rng.randrange(8)
    return bytes(out)


def _mutated(rng: random.Random, data: bytes) -> bytes:
    """A DXF's text (numbers, codes, the Knotwork metadata) or a .3dm's bytes changed in place."""
    if data.startswith(b"  0\nSECTION"):
        text = data.decode("utf-8", "replace")
        tokens = list(re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?|\"[a-z_]+\":", text))
        for _ in range(rng.randint(1, 3)):
            match = rng.choice(tokens)
            new = rng.choice(["inf", "nan", "abc", "1e999", "-1", "0", "99999999", "1e308", '"display":5,"x":',
                              '"name":[[[[5]]]],"y":', '"mode":"closed","z":', ""])
            text = text[:match.start()] + new + text[match.end():]
            tokens = list(re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?|\"[a-z_]+\":", text))
        return text.encode()
    out = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        i = rng.randrange(len(out))
        out[i:i + rng.randint(1, 16)] = bytes(rng.randrange(256) for _ in range(rng.randint(0, 16)))
    return bytes(out)


@pytest.mark.parametrize("family", [_truncated, _bit_flips, _mutated], ids=lambda f: f.__name__.strip("_"))
def test_fuzzed_imports_are_exchange_errors_or_designs_that_reopen(
        family, exports: list[Path], tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    """Every damaged export ends in an ExchangeError naming the file, or a design that saves,
    reopens equal and draws; a reader that hangs is stopped (the probe's limit is shortened)."""
    from core.exchange import ExchangeError, import_design, reading

    monkeypatch.setattr(reading, "PROBE_SECONDS", 3.0)
    rng = random.Random(f"knotwork-import-{family.__name__}")
    outcomes = {"imported": 0, "refused": 0}
    for case in range(IMPORT_CASES):
        source = rng.choice(exports)
        damaged = tmp_path / f"case{source.suffix}"
        damaged.write_bytes(family(rng, source.read_bytes()))
        try:
            result = import_design(damaged)
        except ExchangeError as exc:
            assert str(damaged) in str(exc) and "\n" not in str(exc), (case, source.name, str(exc))
            outcomes["refused"] += 1
            continue
        except Exception as exc:                                  # pragma: no cover - the failure report
            raise AssertionError(f"case {case} ({source.name}): {type(exc).__name__}: {exc}") from exc
        assert loads(dumps(result.design)) == result.design, (case, source.name)
        assert_drawable(result.design)
        outcomes["imported"] += 1
    assert outcomes["refused"] + outcomes["imported"] == IMPORT_CASES
