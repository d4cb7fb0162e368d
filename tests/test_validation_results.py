"""The committed results file (stabkit/validation/results.json) and the validation pages
written from it: the pages are exactly its rendering, every case is in it, and a fast
subset of the cases recomputes to the stored values."""

import math
from pathlib import Path

import pytest

from stabkit.validation import cases, results
from stabkit.validation.render import render_pages

DOCS = Path(__file__).resolve().parents[1] / "docs"
RESULTS = results.load()
CASES = cases()
PAGES = ("validation.md", "validation-film.md", "validation-gas.md")


def test_results_file_is_strict_json_in_its_own_format():
    text = results.RESULTS.read_text()
    assert results.dumps(RESULTS) == text
    assert set(RESULTS) == {"cases", "pages"}
    assert set(PAGES) <= set(RESULTS["pages"])


@pytest.mark.parametrize("page", PAGES)
def test_page_is_the_rendering_of_the_results_file(page):
    """Rerun the page's script (scripts/make_*validation.py) when this fails."""
    assert render_pages(RESULTS)[page] == (DOCS / page).read_text()


def test_every_case_is_in_the_results_file_and_shown_on_a_page():
    stored = RESULTS["cases"]
    missing = [c.id for c in CASES if c.id not in stored]
    assert not missing, f"not in results.json (run scripts/make_validation_results.py): " \
                        f"{missing[:5]}"
    assert set(stored) == {c.id for c in CASES}, "results.json holds cases that no longer exist"
    shown = [b["cases"] for blocks in RESULTS["pages"].values() for b in blocks if "cases" in b]
    assert all(c.id.startswith(tuple(shown)) for c in CASES)


def test_stored_verdicts_match_the_cases():
    """Every stored known miss misses and every other case agrees (as stored)."""
    for c in CASES:
        assert RESULTS["cases"][c.id]["passes"] == (c.expected_miss is None), c.id


FAST = [c for c in CASES if c.fast]


@pytest.mark.parametrize("case", FAST, ids=[c.id for c in FAST])
def test_fast_cases_recompute_to_the_stored_values(case):
    stored = RESULTS["cases"][case.id]
    fresh = results.case_entry(case)
    assert fresh["passes"] == stored["passes"]
    values = fresh["value"] if isinstance(fresh["value"], list) else [fresh["value"]]
    kept = stored["value"] if isinstance(stored["value"], list) else [stored["value"]]
    for a, b in zip(values, kept, strict=True):
        assert (a is None and b is None) or math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
