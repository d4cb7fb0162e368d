"""One validation case: a published (or seed) value, the stabkit value that is compared with
it, and the tolerance the source supports.

A case is data: where the reference comes from (document, table or figure, row), the
inputs, the reference value, one tolerance with the reason the source supports it, and the
name of the computation that gives the stabkit value. A case that stabkit is known to miss
says why in ``expected_miss``; the tests check that it still misses (a documented known
miss, not a skipped test). A value with no independent reference (a regression pin) is
labelled ``pin=True``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Case", "KINDS"]

#: How a case measures its error:
#: ``"relative"``: |value - reference| / |reference|;
#: ``"absolute"``: |value - reference| (in the unit of the quantity);
#: ``"of_largest"``: for a matrix given as a flat list, max |value - reference| over the
#: entries the source gives, divided by the largest |reference| entry.
KINDS = ("relative", "absolute", "of_largest")


@dataclass(frozen=True)
class Case:
    """A comparison of one stabkit quantity with one reference value.

    Parameters
    ----------
    id
        Unique name, ``source/table/row/quantity``.
    source
        The document, with its citation (authors, title, year, where it was read).
    table
        The table or figure of that document (and the reprint, where it matters).
    row
        The row of the table (its defining inputs, e.g. ``"eps = 0.4"``).
    quantity
        What is compared, with its unit in brackets.
    inputs
        The inputs of the computation (keyword arguments of ``computation``).
    reference
        The published value: a float, or a flat list of floats (row-major matrix) with
        ``None`` where the source gives no entry.
    tolerance
        The largest error the source supports, measured as ``kind`` says.
    kind
        One of :data:`KINDS`.
    tolerance_source
        Why the source supports this tolerance (its printed digits or stated accuracy).
    computation
        Name of the computation (in :data:`stabkit.validation.COMPUTATIONS`) that returns
        a dict of quantities for ``inputs``; ``key`` selects this case's one.
    key
        The entry of that dict compared here.
    expected_miss
        ``None``, or why stabkit is known to miss this case (checked to still miss).
    pin
        True for a regression pin: the reference is an earlier stabkit value, not an
        independent one.
    fast
        True when the computation takes well under a second (recomputed by the test that
        checks the committed results file).
    """

    id: str
    source: str
    table: str
    row: str
    quantity: str
    inputs: dict
    reference: float | tuple
    tolerance: float
    kind: str
    tolerance_source: str
    computation: str
    key: str
    expected_miss: str | None = None
    pin: bool = False
    fast: bool = False

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"case {self.id}: kind {self.kind!r} is not one of {KINDS}")
        if not self.tolerance > 0:
            raise ValueError(f"case {self.id}: the tolerance must be positive")

    def error(self, value) -> float:
        """The error of ``value`` against the reference, as ``kind`` measures it."""
        if self.kind == "of_largest":
            pairs = [(float(v), float(r)) for v, r in zip(value, self.reference, strict=True)
                     if r is not None]
            return max(abs(v - r) for v, r in pairs) / max(abs(r) for _, r in pairs)
        diff = abs(float(value) - float(self.reference))
        return diff / abs(float(self.reference)) if self.kind == "relative" else diff

    def passes(self, value) -> bool:
        """Whether ``value`` is within the tolerance (a NaN value never is)."""
        err = self.error(value)
        return math.isfinite(err) and err <= self.tolerance
