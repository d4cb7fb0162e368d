"""Every validation case of ``stabkit.validation`` at the tolerance its source supports.

A case with ``expected_miss`` is a documented known miss: the test checks that it still
misses (so that a fix, or a change in the reference, is noticed and the case updated).
"""

import math

import pytest

from stabkit.validation import Case, cases, compute, film

CASES = cases()


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_case(case):
    value = compute(case)
    err = case.error(value)
    if case.expected_miss:
        assert not case.passes(value), (
            f"{case.id} is marked as a known miss ({case.expected_miss}) but now agrees "
            f"(error {err:.3g} <= {case.tolerance:g}): remove the mark")
    else:
        assert case.passes(value), (f"{case.source}, {case.table}, {case.row}: "
                                    f"{case.quantity} error {err:.3g} > {case.tolerance:g}")


def test_cases_are_unique_and_complete():
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids))
    for c in CASES:
        assert c.source and c.table and c.row and c.tolerance_source, c.id
        assert c.expected_miss is None or len(c.expected_miss) > 20, c.id


def test_case_error_kinds():
    """The error of each kind, and a NaN never passing."""
    base = dict(id="x", source="s", table="t", row="r", quantity="q", inputs={},
                tolerance=0.1, tolerance_source="digits", computation="c", key="k")
    rel = Case(reference=2.0, kind="relative", **base)
    assert rel.error(2.1) == pytest.approx(0.05)
    assert rel.passes(2.19) and not rel.passes(2.21) and not rel.passes(math.nan)
    ab = Case(reference=2.0, kind="absolute", **base)
    assert ab.error(1.85) == pytest.approx(0.15) and not ab.passes(1.85)
    mat = Case(reference=(4.0, None, -1.0, 2.0), kind="of_largest", **base)
    assert mat.error([4.2, 99.0, -1.0, 2.0]) == pytest.approx(0.05)
    assert not mat.passes([4.0, 0.0, -1.5, 2.0])
    with pytest.raises(ValueError):
        Case(reference=1.0, kind="percent", **base)


@pytest.mark.parametrize("table, prefix", [
    ("raimondi_boyd_1958", "raimondi_boyd_1958/"),
    ("lund_thomsen_1978_two_axial_groove", "lund_thomsen_1978/two_axial_groove/"),
    ("lund_thomsen_1978_elliptical", "lund_thomsen_1978/elliptical/"),
    ("someya_1989_two_axial_groove", "someya_1989/two_axial_groove/"),
    ("someya_1989_two_lobe", "someya_1989/two_lobe/")])
def test_every_row_of_a_table_is_a_case(table, prefix):
    """Every row of each reference table gives cases (the L/D = 1/4 rows of Raimondi and
    Boyd, the elliptical Lund and Thomsen and the Someya tables included)."""
    rows = {c.id.rsplit("/", 1)[0] for c in CASES if c.id.startswith(prefix)}
    assert len(rows) == len(film.read_table(table))
