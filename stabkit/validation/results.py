"""The committed results file of the validation: every case's stabkit value and error, and
the study sections of the validation pages.

``results.json`` (beside this module) holds

* ``"cases"``: case id -> ``{"value", "error", "passes"}`` (values as computed; NaN is
  written as ``null``, so the file is strict JSON);
* ``"pages"``: page name (e.g. ``"validation-film.md"``) -> list of blocks, each either
  ``{"cases": prefix}`` (a table of the cases whose id starts with ``prefix``, rendered by
  :mod:`stabkit.validation.render`) or ``{"markdown": text}`` (a study section: grid
  convergence, figures, model descriptions, written by the page's script in ``scripts/``).

:func:`compute_cases` computes the cases; the scripts add their pages' study sections;
:func:`stabkit.validation.render.render_pages` writes the pages from the file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from . import cases as all_cases
from . import compute
from .case import Case

__all__ = ["RESULTS", "case_entry", "compute_cases", "dumps", "load", "save"]

RESULTS = Path(__file__).resolve().parent / "results.json"


def _strict(value):
    """``value`` with NaN and inf as None (strict JSON), floats kept exact."""
    if isinstance(value, (list, tuple)):
        return [_strict(v) for v in value]
    value = float(value)
    return value if math.isfinite(value) else None


def case_entry(case: Case) -> dict:
    """The results entry of one case: its value, error and whether it passes."""
    value = compute(case)
    error = case.error(value)
    return {"value": _strict(value), "error": _strict(error), "passes": case.passes(value)}


def compute_cases(cases: list[Case] | None = None) -> dict:
    """Case id -> :func:`case_entry` for ``cases`` (every case by default)."""
    return {c.id: case_entry(c) for c in (all_cases() if cases is None else cases)}


def load(path: Path = RESULTS) -> dict:
    """The results file (``{"cases": {}, "pages": {}}`` if there is none yet)."""
    if not Path(path).is_file():
        return {"cases": {}, "pages": {}}
    return json.loads(Path(path).read_text())


def dumps(results: dict) -> str:
    """The file's text: strict JSON, sorted keys, one entry per line."""
    return json.dumps(results, indent=1, sort_keys=True, allow_nan=False) + "\n"


def save(results: dict, path: Path = RESULTS) -> Path:
    """Write ``results`` atomically to ``path``."""
    from ..files import write_text

    write_text(Path(path), dumps(results))
    return Path(path)
