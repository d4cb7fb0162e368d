"""Validation cases as data: every comparison of stabkit with a published or seed value.

:func:`cases` lists them (:class:`~stabkit.validation.case.Case`: source, table and row,
inputs, reference value, the tolerance the source supports, known misses and regression
pins); :func:`compute` gives the stabkit value of one case. ``tests/test_validation.py``
asserts every case; ``scripts/make_validation_results.py`` computes them all into
``results.json`` here, from which the validation pages of ``docs/`` are rendered.
"""

from __future__ import annotations

from . import fe, film, viana, waumans
from .case import KINDS, Case

__all__ = ["COMPUTATIONS", "KINDS", "Case", "cases", "compute"]

COMPUTATIONS = {**film.COMPUTATIONS, **waumans.COMPUTATIONS, **fe.COMPUTATIONS,
                **viana.COMPUTATIONS}
"""Computation name -> function of the case's inputs returning a dict of quantities."""


def cases() -> list[Case]:
    """Every validation case of the package, in page order."""
    return film.cases() + waumans.cases() + fe.cases() + viana.cases()


def compute(case: Case):
    """The stabkit value of ``case`` (a float, or a flat list for a matrix)."""
    return COMPUTATIONS[case.computation](**case.inputs)[case.key]
