"""STEP / IGES refusals in plain words: the file, the entity, what is wrong; never OCCT's own
exception text (``Standard_DomainError: GeomConvert::...``) or a wrong field."""
from __future__ import annotations

from pathlib import Path

import pytest

from core.exchange import ExchangeError, import_design
from core.exchange.occt_errors import REASONS, overflowing_real, plain_reason

HOSTILE = Path(__file__).resolve().parents[1] / "data" / "hostile"
#: words of OCCT's exception texts and class names that must never reach a user
OCCT_WORDS = ("Standard_", "Transfer_", "GeomConvert", "::", "TransferProcess", "Geom_")


def refusal(name: str) -> str:
    path = HOSTILE / name
    with pytest.raises(ExchangeError) as exc:
        import_design(path)
    text = str(exc.value)
    assert "\n" not in text and text.startswith(f"{path}: ")
    assert not any(word in text for word in OCCT_WORDS), text
    return text.removeprefix(f"{path}: ")


def test_an_empty_iges_file_is_not_a_readable_iges_file() -> None:
    pytest.importorskip("OCP")
    assert refusal("empty.igs") == "not a readable IGES file (it is empty)"


@pytest.mark.parametrize("text", ["", "   \n\n", "S      1\nG      1\n"])
def test_a_file_with_no_entities_is_not_readable(tmp_path: Path, text: str) -> None:
    pytest.importorskip("OCP")
    path = tmp_path / "blank.igs"
    path.write_text(text)
    with pytest.raises(ExchangeError) as exc:
        import_design(path)
    assert "not a readable IGES file" in str(exc.value) and "\n" not in str(exc.value)


def test_an_overflowing_knot_is_named_as_a_knot() -> None:
    pytest.importorskip("OCP")
    assert refusal("step-knot-1E400-wrong-field.step") == (
        "not importable: entity #17 (B_SPLINE_CURVE_WITH_KNOTS): its knot 1.E400 is beyond the largest number a "
        "file may hold (1.8e+308)")


def test_an_overflowing_iges_coordinate_is_refused_at_once_not_after_the_time_limit() -> None:
    pytest.importorskip("OCP")
    assert refusal("iges-line-real-1D400-over60s.igs") == (
        "not importable: entity DE 261 (line): its end point 1.0D400 is beyond the largest number a file may "
        "hold (1.8e+308)")


def test_a_transfer_failure_names_the_entity() -> None:
    pytest.importorskip("OCP")
    assert refusal("iges-dupline-transferfailure.igs") == (
        "not importable: entity DE 17 (line): OpenCASCADE could not translate it")


@pytest.mark.parametrize("name, reason", [
    ("step-ref0-domainerror.step", "its geometry is unbounded (an infinite plane, line or cylinder), which has no "
                                   "B-spline form"),
    ("step-point-1e308-constructionerror.step", "a parameter or index lies outside its allowed range"),
])
def test_a_face_occt_cannot_convert_is_skipped_in_plain_words_and_the_rest_imported(name: str, reason: str) -> None:
    pytest.importorskip("OCP")
    design, skipped = import_design(HOSTILE / name)
    assert len(design.objects) == 2
    assert skipped == (("face 3", reason),)


# ---------------------------------------------------------------------------- the lexical check, alone
def test_overflowing_reals_are_found_with_their_entity_and_field() -> None:
    step = ("DATA;\n#1 = CARTESIAN_POINT('1E999 in a name is text',(0.,2.5E+400,0.));\n"
            "#2 = B_SPLINE_SURFACE_WITH_KNOTS('',1,1,((#1,#1),(#1,#1)),.UNSPECIFIED.,.F.,.F.,.F.,(2),(2),"
            "(0.,1.),(0.,-9.9E999),.UNSPECIFIED.);\nENDSEC;\n")
    assert overflowing_real(step, "step") == ("entity #1 (CARTESIAN_POINT): its coordinate 2.5E+400 is beyond "
                                              "the largest number a file may hold (1.8e+308)")
    assert overflowing_real(step.replace("2.5E+400", "2.5E+300"), "step") == (
        "entity #2 (B_SPLINE_SURFACE_WITH_KNOTS): its v knot -9.9E999 is beyond the largest number a file may "
        "hold (1.8e+308)")
    assert overflowing_real(step.replace("2.5E+400", "1.7E308").replace("-9.9E999", "-1.7E+308"), "step") is None


def test_an_iges_b_spline_curve_names_its_knots_weights_and_points() -> None:
    def iges(values: list[str]) -> str:
        body = ",".join(values) + ";"
        return "".join(f"{body[i:i + 64]:<64}{1:>8}P{k + 1:>7}\n" for k, i in enumerate(range(0, len(body), 64)))

    # K = 1, M = 1: knots T(-1)..T(2) (4), weights W(0), W(1), points P(0), P(1), then V0 V1 and the normal
    values = ["126", "1", "1", "1", "0", "1", "0", "0.", "0.", "1.", "1.", "1.", "1.", "0.", "0.", "0.",
              "1.", "1.", "0.", "0.", "1.", "0.", "0.", "1."]
    for index, field in [(7, "knot"), (11, "weight"), (13, "control point"), (18, "control point")]:
        changed = list(values)
        changed[index] = "1.D400"
        assert overflowing_real(iges(changed), "iges") == (
            f"entity DE 1 (B-spline curve): its {field} 1.D400 is beyond the largest number a file may hold "
            "(1.8e+308)"), index
    assert overflowing_real(iges(values), "iges") is None


def test_a_plain_reason_never_quotes_occt() -> None:
    ocp = pytest.importorskip("OCP.Standard")
    for kind in ("Standard_DomainError", "Standard_ConstructionError", "Standard_OutOfRange", "Standard_Failure"):
        cls = getattr(ocp, kind)
        try:
            exc = cls("GeomConvert::SurfaceToBSplineSurface() - something")
        except TypeError:
            pytest.skip("OCP's exceptions take no message here")
        reason = plain_reason(exc)
        assert reason in {plain for _, plain in REASONS} | {"OpenCASCADE could not convert it"}, reason
        assert not any(word in reason for word in OCCT_WORDS)
    assert plain_reason(ValueError("a\nb")) == "a b"
