"""Markdown of the validation pages from the results file (:mod:`stabkit.validation.results`):
the case tables, and the pages assembled from case tables and study sections.

Rendering is pure: the same results give the same text, which is how
``tests/test_validation_results.py`` checks that the committed pages are current.
"""

from __future__ import annotations

from . import cases as all_cases
from .case import Case

__all__ = ["case_table", "markdown", "render_page", "render_pages"]


def markdown(lines: list[str]) -> dict:
    """A study block of a page: its markdown lines."""
    return {"markdown": "\n".join(lines)}


def _number(x, digits: int = 4) -> str:
    if x is None:
        return "n/a"
    if isinstance(x, (list, tuple)):
        return ", ".join("–" if v is None else f"{v:.{digits - 1}f}" for v in x)
    return f"{x:.{max(digits, len(f'{abs(x):.0f}'))}g}"


def _error(case: Case, error) -> str:
    if error is None:
        return "n/a"
    if case.kind == "absolute":
        return f"{error:.3g}"
    return f"{100 * error:.2f} %"


def _tolerance(case: Case) -> str:
    return f"{case.tolerance:g}" if case.kind == "absolute" else f"{100 * case.tolerance:.3g} %"


def case_table(prefix: str, results: dict, cases: list[Case] | None = None) -> list[str]:
    """A table of the cases whose id starts with ``prefix``: row, quantity, reference,
    stabkit value, error (relative, of the largest entry or absolute, as the case measures
    it), tolerance and result; below it, the source, the reasons for the tolerances and
    for each known miss (numbered)."""
    chosen = [c for c in (all_cases() if cases is None else cases) if c.id.startswith(prefix)]
    if not chosen:
        raise KeyError(f"no validation case starts with {prefix!r}")
    lines = ["| row | quantity | reference | stabkit | error | tolerance | result |",
             "|---|---|---|---|---|---|---|"]
    reasons: list[str] = []
    for c in chosen:
        entry = results["cases"][c.id]
        ok = entry["passes"]
        if c.expected_miss:
            if c.expected_miss not in reasons:
                reasons.append(c.expected_miss)
            result = f"known miss ({reasons.index(c.expected_miss) + 1})"
        else:
            result = "pin" if c.pin else "ok"
        if ok == bool(c.expected_miss):
            result = f"**{'agrees' if ok else 'MISSES'} (unexpected)**"
        digits = 4 if c.kind == "of_largest" else 5
        lines.append(f"| {c.row} | {c.quantity} | {_number(c.reference, digits)} | "
                     f"{_number(entry['value'], digits)} | {_error(c, entry['error'])} | "
                     f"{_tolerance(c)} | {result} |")
    n_miss = sum(bool(c.expected_miss) for c in chosen)
    n_pin = sum(c.pin for c in chosen)
    summary = (f"{len(chosen)} comparisons: {len(chosen) - n_miss - n_pin} within the "
               f"tolerance of the source, {n_miss} known miss{'es' * (n_miss != 1)}")
    out = lines + ["", summary + (f", {n_pin} regression pin{'s' * (n_pin != 1)} (an earlier "
                                  "stabkit value, no independent reference)." if n_pin
                                  else ".")]
    sources = list(dict.fromkeys(c.source for c in chosen))
    out += ["", "Source: " + "; ".join(sources) + "."]
    basis = list(dict.fromkeys(c.tolerance_source for c in chosen))
    out += ["", "Tolerance: " + "; ".join(basis) + "."]
    if reasons:
        out += ["", "Known misses:", ""] + [f"{i}. {r}." for i, r in enumerate(reasons, 1)]
    return out + [""]


def render_page(blocks: list[dict], results: dict, cases: list[Case] | None = None) -> str:
    """The text of one page from its blocks (``{"cases": prefix}`` or
    ``{"markdown": text}``)."""
    parts: list[str] = []
    for block in blocks:
        if "cases" in block:
            parts.append("\n".join(case_table(block["cases"], results, cases)))
        else:
            parts.append(block["markdown"])
    return "\n".join(parts)


def render_pages(results: dict) -> dict[str, str]:
    """Page name (relative to ``docs/``) -> text, for every page of the results file."""
    cases = all_cases()
    return {name: render_page(blocks, results, cases)
            for name, blocks in results["pages"].items()}
