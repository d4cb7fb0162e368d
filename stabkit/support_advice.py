"""Which support is best: the answer in words, the same in every command and the report.

:func:`support_advice` reads the support design of :mod:`stabkit.optimize` (the support of
largest certified least-stable damping in the bounds searched) against the design check of
:mod:`stabkit.rules` (the design's own support and the iso-damping map). When a support in
the bounds stabilises the rotor it gives that support with its damping ratio and
certificate; when none does it says so, gives the least unstable support there with its
growth rate [1/s] and its damping ratio (which lies in [-1, 1]), and says what would have
to change: a support the rules do not allow (where the map reaches one), or the film
itself (where no support in the map's range stabilises the rotor).

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1 (seed 002):
   the design rules' box and the iso-damping map.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .optimize import SupportDesign
from .rules import CONSTANT_COEFFICIENTS, DesignCheck

__all__ = ["RULES_BOX", "MAP_RANGE", "SupportAdvice", "support_advice"]

RULES_BOX = "the rules' box"
"""The bounds of a support search within the design rules (K_e up to its limit, C_e in its
range)."""

MAP_RANGE = "the map's range"
"""The bounds of a support search over the iso-damping map's range."""


@dataclass(frozen=True)
class SupportAdvice:
    """The best support in the bounds searched, in words an engineer can act on.

    Attributes
    ----------
    best : SupportDesign
        The support design.
    within : str
        The bounds searched (:data:`RULES_BOX` or :data:`MAP_RANGE`).
    stabilised : bool
        Whether a support in the bounds stabilises the rotor.
    damping_ratio : float
        Least-stable damping ratio on the best support [-], in [-1, 1].
    growth_rate : float or None
        Largest real part of the eigenvalues on the best support [1/s] when it does not
        stabilise the rotor; None otherwise.
    certified : float or None
        Certified lower bound of the least-stable damping ratio [-]; None when there is
        none (no stabilising support).
    short : str
        The answer in a few words.
    details : str
        The rest of the sentence: the numbers, and what would have to change.

    Examples
    --------
    The advice for the bundled spindle, from its study:

    >>> from stabkit.examples import bundled_example
    >>> advice = Study(load_design(bundled_example("spindle_film_given"))).support_advice()
    >>> advice.stabilised, advice.short.startswith("k_e = ")
    (True, True)
    """

    best: SupportDesign
    within: str
    stabilised: bool
    damping_ratio: float
    growth_rate: float | None
    certified: float | None
    short: str
    details: str

    @property
    def summary(self) -> str:
        """The whole sentence."""
        return f"{self.short} {self.details}"

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        best = self.best
        return {"method": f"convex support design (positive-realness SDP, cvxpy and "
                          f"Clarabel) within {self.within}", "status": best.status,
                "K_e": best.K_e, "C_e": best.C_e, "k_e": best.k_e, "c_e": best.c_e,
                "stabilised": self.stabilised, "zeta": self.damping_ratio,
                "growth_rate_per_s": self.growth_rate, "certified": self.certified,
                "summary": self.summary, "short": self.short, "details": self.details,
                "result": best.to_dict()}


def support_advice(check: DesignCheck, best: SupportDesign, within: str = RULES_BOX,
                   governing: float | None = None) -> SupportAdvice:
    """The best support of a support design, against the design's own, in words.

    The support design works on the point mass on the film coefficients of the design
    point (:data:`~stabkit.rules.CONSTANT_COEFFICIENTS`); where the design has a fuller
    model (``check.governing``), the damping ratio found is labelled as that of the
    constant coefficients, with the fuller model's value on the same support beside it
    when ``governing`` gives it.

    Parameters
    ----------
    check : DesignCheck
        The design check (its groups give the design's own K_e and C_e; its map what
        supports outside the bounds reach).
    best : SupportDesign
        The support design at the design point (:meth:`stabkit.study.Study.optimize`).
    within : str
        The bounds ``best`` searched: :data:`RULES_BOX` or :data:`MAP_RANGE`.
    governing : float, optional
        Least-stable damping ratio of the design's fullest model on the best support [-].

    Returns
    -------
    SupportAdvice
    """
    groups = check.groups
    label = ""
    if check.governing is not None:
        label = f" on {CONSTANT_COEFFICIENTS}" + (
            "" if governing is None else
            f" ({governing:.3g} for {check.governing.model})")
    design = f"The design has K_e = {groups.K_e:.3g}, C_e = {groups.C_e:.3g}."
    at = (f"k_e = {best.k_e * 1e-6:.3g} N/µm, c_e = {best.c_e:.3g} N s/m "
          f"(K_e = {best.K_e:.3g}, C_e = {best.C_e:.3g})")
    if not best.status.startswith("not stabilisable"):
        cert = float(np.min(best.certified)) if np.size(best.certified) else None
        cert = cert if cert is not None and np.isfinite(cert) else None
        short = f"k_e = {best.k_e * 1e-6:.3g} N/µm, c_e = {best.c_e:.3g} N s/m"
        details = (f"(K_e = {best.K_e:.3g}, C_e = {best.C_e:.3g}), within {within}: "
                   f"least-stable damping ratio {best.value:.3g}"
                   + (f", certified >= {cert:.3g}" if cert is not None else "") + label
                   + f"; {design[0].lower()}{design[1:]}")
        return SupportAdvice(best, within, True, float(best.value), None, cert, short,
                             details)
    zeta = float(np.min(best.damping))
    growth = -float(np.min(best.decay_rate))
    short = f"None within {within}"
    details = (f"stabilises the rotor: the least unstable support there, {at}, has a "
               f"growth rate of {growth:.4g} 1/s (least-stable damping ratio {zeta:.3g})"
               f"{label}; "
               f"{_what_would_change(check, within)} {design}")
    return SupportAdvice(best, within, False, zeta, growth, None, short, details)


def _what_would_change(check: DesignCheck, within: str) -> str:
    """What the iso-damping map reaches over its whole range, for a design that no support
    in the bounds searched stabilises."""
    if check.map is None:
        return "the map was not computed."
    K, C, z = check.map.optimum
    if z <= 0:
        either = " either" if within == RULES_BOX else ""
        return (f"no support in the map's range stabilises it{either} (the best, K_e = "
                f"{K:.3g}, C_e = {C:.3g}, has a damping ratio {z:.3g}): the film itself must "
                f"change (bearing type, clearance, load or speed).")
    edge = " (on the edge of the map: a wider range may reach more)" if any(
        np.isclose(v, lim) for v, lim in ((K, check.map.K_e.min()), (K, check.map.K_e.max()),
                                          (C, check.map.C_e.min()), (C, check.map.C_e.max()))
    ) else ""
    if within == RULES_BOX:
        return (f"outside the box the map reaches a damping ratio of {z:.3g} at K_e = "
                f"{K:.3g}, C_e = {C:.3g}{edge}: the rotor needs a support that the rules do "
                f"not allow.")
    return (f"the map reaches a damping ratio of {z:.3g} at K_e = {K:.3g}, C_e = {C:.3g}"
            f"{edge}, which the search did not reach: widen the bounds around it.")
