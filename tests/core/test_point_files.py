"""Point files (x y [z] rows): numpy's loadtxt as the oracle for good files, and the line
named by every refusal."""
from __future__ import annotations

import io

import numpy as np
import pytest

from core.design.point_files import PointFileError, check_point_count, parse_point_lines, read_point_text


@pytest.mark.parametrize("width", [2, 3])
@pytest.mark.parametrize("separator", [" ", "\t", ",", ";", " , "])
def test_rows_agree_with_loadtxt(width: int, separator: str) -> None:
    rows = np.random.default_rng(width).normal(size=(257, width)) * 1e3
    text = "\n".join(separator.join(repr(float(v)) for v in row) for row in rows)
    delimiter = separator.strip() or None
    expected = np.loadtxt(io.StringIO(text), delimiter=delimiter, ndmin=2)
    np.testing.assert_array_equal(read_point_text(text), expected)
    np.testing.assert_array_equal(read_point_text(text), rows)      # shortest repr reads back exactly


def test_comments_blank_lines_and_a_header_comment_are_skipped() -> None:
    text = "# x y z\n\n1 2 3  # first\n   \n4 5 6\n"
    np.testing.assert_array_equal(read_point_text(text), [[1, 2, 3], [4, 5, 6]])


def test_the_fast_and_the_line_reader_agree_on_odd_separators() -> None:
    odd = ["1,2,", ",3;4", "5,,6", "7 ; 8"]
    expected = [[1, 2], [3, 4], [5, 6], [7, 8]]
    np.testing.assert_array_equal(read_point_text("\n".join(odd)), expected)
    with pytest.raises(PointFileError, match=r"^line 5: 'z' is not a number"):   # line reader path
        read_point_text("\n".join(odd + ["z 1"]))
    np.testing.assert_array_equal(read_point_text("\n".join(odd + ["9 10 # nan"])), expected + [[9, 10]])


@pytest.mark.parametrize("text, message", [
    ("0 0\n1 1\n\n2 x\n", "line 4: 'x' is not a number"),
    ("0 0\n1 1 1\n", "line 2: expected 2 numbers like the first point, got 3"),
    ("# header\n5\n", "line 2: a point is 2 or 3 numbers (x y [z]), got 1"),
    ("1 2 3 4\n", "line 1: a point is 2 or 3 numbers (x y [z]), got 4"),
    ("0 0\n1 inf\n", "line 2: 'inf' is not a finite number"),
    ("0 0\nnan 1\n", "line 2: 'nan' is not a finite number"),
    ("# nothing\n", "points: a fit needs at least 2 points, the file has 0"),
])
def test_refusals_name_the_line(text: str, message: str) -> None:
    with pytest.raises(PointFileError) as error:
        read_point_text(text)
    assert str(error.value) == message


def test_chunks_keep_the_file_width_and_line_numbers() -> None:
    lines = [f"{i} {2 * i}" for i in range(10)] + ["1 2 3"]
    first = parse_point_lines(lines[:6], 1)
    second = parse_point_lines(lines[6:10], 7, width=first.shape[1])
    np.testing.assert_array_equal(np.vstack([first, second]), [[i, 2 * i] for i in range(10)])
    with pytest.raises(PointFileError, match=r"^line 11: expected 2 numbers"):
        parse_point_lines(lines[10:], 11, width=2)
    assert parse_point_lines(["", "# c"], 3).shape == (0, 0)
    assert check_point_count(first).shape == (6, 2)
