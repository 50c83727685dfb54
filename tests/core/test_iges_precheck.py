"""The importer's look for reals beyond the largest double reads only IGES parameter data: an IGES
file written by OpenCASCADE itself (its directory entries hold fields such as ``000010200D0000305``)
passes, and ``1.0D400`` in a parameter line is still named."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from core.design.model import CurveObject, Design
from core.exchange.occt_errors import overflowing_real
from core.geometry.curve import BSplineCurve

pytest.importorskip("OCP")


def test_an_iges_file_written_by_occt_has_no_overflowing_real(tmp_path: Path) -> None:
    from core.exchange import export_design

    curve = BSplineCurve(np.array([[0.0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 0, 2]]), 3)
    out = tmp_path / "c.igs"
    # enough entities for directory sequence numbers past 309: a status field then "D0000310"
    export_design(Design(tuple(CurveObject(f"c{i}", curve) for i in range(200))), out)
    text = out.read_text("latin-1")
    directory = "".join(line for line in text.splitlines(keepends=True) if len(line) >= 73 and line[72] == "D")
    assert overflowing_real(directory, "step") is not None, "a directory field reads as a huge real"
    assert overflowing_real(text, "iges") is None


def test_a_real_beyond_the_largest_double_in_parameter_data_is_named() -> None:
    text = Path(__file__).resolve().parents[2].joinpath("tests", "data", "hostile")
    sample = next(iter(sorted(text.glob("*1D400*.igs"))), None)
    if sample is None:
        pytest.skip("the hostile IGES sample is not in tests/data/hostile")
    where = overflowing_real(sample.read_text("latin-1"), "iges")
    assert where is not None and "1.0D400" in where
