"""Support design rules of the seed paper, and the design check that applies them.

The rules (Waumans et al. 2011, section 3.1):

=========================  ==============================  ===============================
rule                       limit                           source
=========================  ==============================  ===============================
bush_mass_ratio            M_b <= 0.1                      guideline (i)
support_stiffness_ratio    K_e <= 0.5 (advice above 0.3)   guideline (ii)
support_damping_ratio      2 < C_e < 20                    guideline (iii)
cross_coupling_ratio       kappa <= 1                      second guideline
rigid_support_criterion    |kappa| <= 2 zeta_n             eq. 12
stability                  least-stable zeta > 0           eigenvalues of the model
=========================  ==============================  ===============================

The paper calls its guidelines rules of thumb, so :func:`check_design` also reports the
damping reached at the design point and at the optimum of the iso-damping map, and says
when that optimum lies outside the rules' box.

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1 (seed 002).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .schema import SEVERITIES
from .errors import InputError
from .maps import RULE_BOX, IsoDampingMap, iso_damping_map_si
from .models import DimensionlessGroups, RotorBearingSystem
from .stability import ModalAnalysis, modal_analysis
from .textout import clean_text

__all__ = ["RULES", "DEFAULT_LIMITS", "CONSTANT_COEFFICIENTS", "rule_box", "RuleResult",
           "evaluate_rules", "GoverningDamping", "DesignCheck", "check_design", "SEVERITIES"]

_SOURCE = "Waumans et al. (2011), section 3.1"

#: name -> (description, source)
RULES: dict[str, tuple[str, str]] = {
    "bush_mass_ratio": ("bush mass ratio M_b = m_b/m <= 0.1", f"{_SOURCE}, guideline (i)"),
    "support_stiffness_ratio": ("support stiffness ratio K_e = k_e/k_ii <= 0.5 "
                                "(better <= 0.3)", f"{_SOURCE}, guideline (ii)"),
    "support_damping_ratio": ("support damping ratio 2 < C_e = c_e/c_ii < 20",
                              f"{_SOURCE}, guideline (iii)"),
    "cross_coupling_ratio": ("cross-coupling ratio kappa = k_ij/k_ii <= 1",
                             f"{_SOURCE}, film guideline"),
    "rigid_support_criterion": ("rigid-support criterion |kappa| <= 2 zeta_n",
                                "Waumans et al. (2011), eq. 12"),
    "stability": ("least-stable damping ratio > 0", "eigenvalues of the model"),
}


@dataclass(frozen=True)
class RuleResult:
    """Outcome of one rule.

    Attributes
    ----------
    rule : str
        Rule name (as in a design file's ``[rules]`` section).
    description : str
        The rule in words.
    value : float or None
        The value checked [-]; None when the rule does not apply.
    limit : str
        The limit, e.g. "<= 0.1".
    status : str
        "pass", "advice", "fail", "off" (turned off by the design) or "n/a".
    source : str
        Where the rule comes from.
    note : str
        Why the status is what it is, when that is not obvious.

    Examples
    --------
    On a rigid mount the support rules do not apply:

    >>> groups = DimensionlessGroups(kappa=0.1, zeta_n=0.06)
    >>> [(r.rule, r.status) for r in evaluate_rules(groups)]  # doctest: +NORMALIZE_WHITESPACE
    [('bush_mass_ratio', 'n/a'), ('support_stiffness_ratio', 'n/a'),
     ('support_damping_ratio', 'n/a'), ('cross_coupling_ratio', 'pass'),
     ('rigid_support_criterion', 'pass')]
    """

    rule: str
    description: str
    value: float | None
    limit: str
    status: str
    source: str
    note: str = ""

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return dict(rule=self.rule, description=self.description, value=self.value,
                    limit=self.limit, status=self.status, source=self.source,
                    note=self.note)


def _result(rule: str, value, limit: str, status: str, note: str = "") -> RuleResult:
    desc, src = RULES[rule]
    return RuleResult(rule, desc, None if value is None else float(value), limit, status,
                      src, note)


#: The seed paper's limits (section 3.1), which a design file's [rules] can change.
DEFAULT_LIMITS = {"bush_mass_ratio_max": 0.1,
                  "support_stiffness_ratio_max": RULE_BOX["K_e_max"],
                  "support_stiffness_ratio_advice": RULE_BOX["K_e_better"],
                  "support_damping_ratio_range": (RULE_BOX["C_e_min"], RULE_BOX["C_e_max"]),
                  "cross_coupling_ratio_max": 1.0,
                  "damping_ratio_min": 0.0}


def rule_box(limits: dict | None = None) -> tuple[tuple[float, float], tuple[float, float]]:
    """The supports the rules allow, as bounds on (K_e, C_e) for a search: K_e from 1e-3 to
    its limit, C_e in its range (:data:`DEFAULT_LIMITS` unless ``limits`` change them) [-]."""
    lim = {**DEFAULT_LIMITS, **(limits or {})}
    return (1e-3, lim["support_stiffness_ratio_max"]), tuple(lim["support_damping_ratio_range"])


def evaluate_rules(groups: DimensionlessGroups, zeta_min: float | None = None,
                   severities: dict[str, str] | None = None,
                   limits: dict | None = None) -> list[RuleResult]:
    """Apply the design rules to a design's dimensionless groups.

    Parameters
    ----------
    groups : DimensionlessGroups
        kappa, zeta_n and, for a flexible support, M_b, K_e, C_e.
    zeta_min : float, optional
        Least-stable damping ratio of the design, for the ``stability`` rule.
    severities : dict, optional
        Rule name -> "fail" (default), "advice" (a failure is reported as advice) or
        "off".
    limits : dict, optional
        Limits that differ from :data:`DEFAULT_LIMITS` (a company's own standard).

    Returns
    -------
    list of RuleResult
        In the order of :data:`RULES`. Each rule passes at its limit and fails just past it
        (strict limits, the C_e range and the least damping ratio, fail at the limit).

    Examples
    --------
    The support rules of Waumans et al. (2011) on the dimensionless groups:

    >>> g = DimensionlessGroups(kappa=0.16, zeta_n=0.04, M_b=0.22, K_e=0.085, C_e=5.7)
    >>> [(r.rule, r.status) for r in evaluate_rules(g)][:3]
    [('bush_mass_ratio', 'fail'), ('support_stiffness_ratio', 'pass'), ('support_damping_ratio', 'pass')]
    """
    severities = dict(severities or {})
    for name, sev in severities.items():
        if name not in RULES:
            raise InputError(f"rules.{name}: unknown rule; known rules are "
                             f"{', '.join(RULES)}.")
        if sev not in SEVERITIES:
            raise InputError(f"rules.{name}: severity \"{sev}\" is not one of "
                             f"{', '.join(SEVERITIES)}.")
    unknown = set(limits or {}) - set(DEFAULT_LIMITS)
    if unknown:
        raise InputError(f"rules.{sorted(unknown)[0]}: unknown limit; known limits are "
                         f"{', '.join(DEFAULT_LIMITS)}.")
    lim = {**DEFAULT_LIMITS, **(limits or {})}
    mb_max, k_max = lim["bush_mass_ratio_max"], lim["support_stiffness_ratio_max"]
    k_advice, (c_lo, c_hi) = lim["support_stiffness_ratio_advice"], \
        lim["support_damping_ratio_range"]
    kappa_max, zeta_floor = lim["cross_coupling_ratio_max"], lim["damping_ratio_min"]
    k_text = f"<= {k_max:g} (advice above {k_advice:g})"
    c_text = f"> {c_lo:g} and < {c_hi:g}"
    flexible = groups.K_e is not None
    out: list[RuleResult] = []
    na = "the bearing is rigidly mounted"
    if flexible:
        out.append(_result("bush_mass_ratio", groups.M_b, f"<= {mb_max:g}",
                           "pass" if groups.M_b <= mb_max else "fail"))
        K = groups.K_e
        status = "pass" if K <= k_advice else "advice" if K <= k_max else "fail"
        note = (f"above {k_advice:g}: the paper prefers a factor 3 below k_ii"
                if status == "advice" else "")
        out.append(_result("support_stiffness_ratio", K, k_text, status, note))
        C = groups.C_e
        out.append(_result("support_damping_ratio", C, c_text,
                           "pass" if c_lo < C < c_hi else "fail"))
    else:
        for rule, limit in (("bush_mass_ratio", f"<= {mb_max:g}"),
                            ("support_stiffness_ratio", k_text),
                            ("support_damping_ratio", c_text)):
            out.append(_result(rule, None, limit, "n/a", na))
    kappa = abs(groups.kappa)
    out.append(_result("cross_coupling_ratio", kappa, f"<= {kappa_max:g}",
                       "pass" if kappa <= kappa_max else "fail"))
    margin_ok = abs(groups.kappa) <= 2 * groups.zeta_n
    if margin_ok:
        status, note = "pass", ""
    elif flexible:
        status, note = "advice", ("the film alone is unstable on a rigid mount; the "
                                  "flexible support has to stabilise it")
    else:
        status, note = "fail", ""
    out.append(_result("rigid_support_criterion", abs(groups.kappa),
                       f"<= 2 zeta_n = {2 * groups.zeta_n:.4g}", status, note))
    if zeta_min is not None:
        out.append(_result("stability", zeta_min, f"> {zeta_floor:g}",
                           "pass" if zeta_min > zeta_floor else "fail"))
    for i, r in enumerate(out):
        sev = severities.get(r.rule, "fail")
        if sev == "off" and r.status != "n/a":
            out[i] = RuleResult(r.rule, r.description, r.value, r.limit, "off", r.source,
                                "turned off in the design file")
        elif sev == "advice" and r.status == "fail":
            out[i] = RuleResult(r.rule, r.description, r.value, r.limit, "advice", r.source,
                                "a failure reported as advice, as the design file asks")
    return out


CONSTANT_COEFFICIENTS = "the point mass on the film coefficients of the design point"
"""The model of the rules' groups and the iso-damping map, in words."""


@dataclass(frozen=True)
class GoverningDamping:
    """The least-stable damping ratio that decides whether the design is stable, and the
    model that gives it.

    The rules' groups and the iso-damping map use the point mass on constant film
    coefficients (:data:`CONSTANT_COEFFICIENTS`); where the design has a fuller model (a
    gas film solved over frequency, a flexible rotor), that model's damping governs.

    Attributes
    ----------
    damping_ratio : float
        Least-stable damping ratio at the design point [-], in [-1, 1].
    growth_rate : float
        Largest real part of the model's eigenvalues [1/s]; positive when unstable.
    model : str
        The model, in words (e.g. "the flexible rotor (FE) on its films").

    Examples
    --------
    >>> GoverningDamping(0.05, -120.0, CONSTANT_COEFFICIENTS).stable
    True
    """

    damping_ratio: float
    growth_rate: float
    model: str

    @property
    def stable(self) -> bool:
        """True when every eigenvalue lies in the open left half-plane."""
        return self.growth_rate < 0

    @classmethod
    def of_modes(cls, modes: ModalAnalysis, model: str) -> GoverningDamping:
        """The least-stable damping ratio and the growth rate of a modal analysis."""
        return cls(modes.least_stable.damping_ratio, float(np.max(modes.eigenvalues.real)),
                   model)

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"damping_ratio": self.damping_ratio, "growth_rate_per_s": self.growth_rate,
                "model": self.model}


@dataclass(frozen=True)
class DesignCheck:
    """Design rules and the damping actually reached.

    Attributes
    ----------
    results : list of RuleResult
    groups : DimensionlessGroups
    modes : ModalAnalysis
        Modes of the point mass on the film coefficients of the design point (the model of
        the groups and the map).
    map : IsoDampingMap or None
        Map over the support (None for a rigid mount).
    name : str
        Design name.
    notes : list of str
        What the rules' results alone do not say.
    governing : GoverningDamping or None
        The damping that decides the stability rule, when it comes from a fuller model
        than :attr:`modes` (None: that of :attr:`modes`).

    Examples
    --------
    A check as JUnit XML for a CI job:

    >>> chk = check_design(RotorBearingSystem(1.0, FilmCoefficients.isotropic(1e6, 0.0, 200.0)),
    ...                    points=10)
    >>> chk.passed, chk.to_junit().startswith("<?xml")
    (True, True)
    """

    results: list[RuleResult]
    groups: DimensionlessGroups
    modes: ModalAnalysis
    map: IsoDampingMap | None
    name: str = ""
    notes: list[str] = field(default_factory=list)
    governing: GoverningDamping | None = None

    @property
    def passed(self) -> bool:
        """True when no rule fails."""
        return not any(r.status == "fail" for r in self.results)

    @property
    def design_damping(self) -> GoverningDamping:
        """The damping that decides the design's stability, with its model."""
        return self.governing or GoverningDamping.of_modes(self.modes, CONSTANT_COEFFICIENTS)

    @property
    def zeta_design(self) -> float:
        """Least-stable damping ratio at the design point, of the governing model [-]."""
        return self.design_damping.damping_ratio

    @property
    def zeta_constant_coefficients(self) -> float:
        """Least-stable damping ratio of the point mass on the film coefficients of the
        design point (the model of the groups and the map) [-]."""
        return self.modes.least_stable.damping_ratio

    @property
    def optimum_in_box(self) -> bool | None:
        """Whether the map optimum satisfies K_e <= 0.5 and 2 < C_e < 20."""
        if self.map is None:
            return None
        K, C, _ = self.map.optimum
        return bool(K <= RULE_BOX["K_e_max"] and RULE_BOX["C_e_min"] < C < RULE_BOX["C_e_max"])

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        g = self.groups
        return {"name": self.name, "passed": self.passed,
                "groups": {"kappa": g.kappa, "zeta_n": g.zeta_n, "M_b": g.M_b,
                           "K_e": g.K_e, "C_e": g.C_e},
                "zeta_design": self.zeta_design,
                "zeta_model": self.design_damping.model,
                "zeta_constant_coefficients": self.zeta_constant_coefficients,
                "optimum": None if self.map is None else dict(
                    zip(("K_e", "C_e", "zeta"), self.map.optimum)),
                "optimum_in_rule_box": self.optimum_in_box,
                "rules": [r.to_dict() for r in self.results],
                "modes": self.modes.to_dict(), "notes": self.notes}

    def to_junit(self) -> str:
        """JUnit XML: one test case per rule, for a CI pipeline's test report.

        A failing rule is a ``<failure>``, a rule turned off or not applicable is
        ``<skipped>``, and advice passes with the advice in ``<system-out>``. Control
        characters of the texts (the design's name) are written as visible escapes
        (:func:`stabkit.textout.clean_text`), so the XML is well-formed.
        """
        from xml.etree import ElementTree as ET

        failures = sum(r.status == "fail" for r in self.results)
        skipped = sum(r.status in ("off", "n/a") for r in self.results)
        suite = ET.Element("testsuite", name=f"stabkit design rules: {clean_text(self.name)}",
                           tests=str(len(self.results)), failures=str(failures),
                           errors="0", skipped=str(skipped))
        for r in self.results:
            case = ET.SubElement(suite, "testcase", classname="stabkit.rules", name=r.rule)
            value = "n/a" if r.value is None else f"{r.value:.6g}"
            text = clean_text(f"{r.description}: value {value}, limit {r.limit}" + (
                f" ({r.note})" if r.note else ""))
            if r.status == "fail":
                ET.SubElement(case, "failure", message=text, type="DesignRule").text = \
                    clean_text(f"source: {r.source}")
            elif r.status in ("off", "n/a"):
                ET.SubElement(case, "skipped", message=f"{r.status}: {text}")
            elif r.status == "advice":
                ET.SubElement(case, "system-out").text = f"advice: {text}"
        suites = ET.Element("testsuites", name="stabkit check")
        suites.append(suite)
        ET.indent(suites)
        return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(
            suites, encoding="unicode") + "\n"

    def plot(self, ax=None):
        """The iso-damping map with the design point, or the modes for a rigid mount."""
        if self.map is not None:
            label = f"design ζ = {self.zeta_design:.3f}"
            if self.governing is not None:
                label += f"\n({self.governing.model};\n{self.zeta_constant_coefficients:.3f} on this map)"
            return self.map.plot(ax=ax, design_label=label)
        return self.modes.plot(ax=ax)


def check_design(system: RotorBearingSystem, severities: dict[str, str] | None = None,
                 K_e=(0.01, 10.0), C_e=(0.1, 100.0), points=200,
                 name: str = "", limits: dict | None = None,
                 governing: GoverningDamping | None = None) -> DesignCheck:
    """Check a design against the rules and report the damping reached.

    Parameters
    ----------
    system : RotorBearingSystem
        The design.
    severities : dict, optional
        Severity overrides per rule (see :func:`evaluate_rules`).
    K_e, C_e : (float, float)
        Ranges of the iso-damping map [-].
    points : int
        Map grid points per axis.
    name : str
        Design name for the report.
    limits : dict, optional
        Rule limits that differ from :data:`DEFAULT_LIMITS`.
    governing : GoverningDamping, optional
        The least-stable damping of a fuller model of the design (the gas film solved over
        frequency, the flexible rotor), which then decides the ``stability`` rule; the
        groups and the map stay those of ``system``.

    Returns
    -------
    DesignCheck

    Examples
    --------
    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> spindle = RotorBearingSystem(3.335e-3, film, bush_mass=0.74e-3,
    ...                              support_stiffness=0.04e6, support_damping=17.0)
    >>> check = check_design(spindle, points=30)
    >>> check.passed, [r.status for r in check.results if r.rule == "bush_mass_ratio"]
    (False, ['fail'])
    """
    modes = modal_analysis(system.model())
    groups = system.groups()
    constant = GoverningDamping.of_modes(modes, CONSTANT_COEFFICIENTS)
    design = governing or constant
    results = evaluate_rules(groups, design.damping_ratio, severities, limits)
    results[-1] = replace(results[-1], note=results[-1].note or design.model)
    notes = []
    if governing is not None:
        uses = "groups use" if system.rigid_support else "groups and the map use"
        notes.append(f"the design's least-stable damping ratio {design.damping_ratio:.4g} is "
                     f"that of {design.model}; {CONSTANT_COEFFICIENTS}, which the rules' "
                     f"{uses}, gives {constant.damping_ratio:.4g}.")
    imap = None
    if not system.rigid_support:
        k, c = system.film.k_direct, system.film.c_direct
        imap = iso_damping_map_si(system, (K_e[0] * k, K_e[1] * k), (C_e[0] * c, C_e[1] * c),
                                  points)
        Ko, Co, zo = imap.optimum
        notes.append(f"least-stable damping ratio on the map {constant.damping_ratio:.4g} at "
                     f"the design point K_e = {groups.K_e:.3g}, C_e = {groups.C_e:.3g}, "
                     f"{zo:.4g} at the map optimum K_e = {Ko:.3g}, C_e = {Co:.3g}.")
        if not (Ko <= RULE_BOX["K_e_max"] and RULE_BOX["C_e_min"] < Co < RULE_BOX["C_e_max"]):
            notes.append("the map optimum lies outside the rules' box (K_e <= 0.5, "
                         "2 < C_e < 20).")
        if not (imap.K_e[0] < Ko < imap.K_e[-1] and imap.C_e[0] < Co < imap.C_e[-1]):
            notes.append("the map optimum lies on the edge of the map: widen its range.")
        if not system.film.is_isotropic or not np.allclose(
                system.support_stiffness, system.support_stiffness[0, 0] * np.eye(2)):
            notes.append("anisotropic film or support: the groups use mean direct and skew "
                         "parts; the eigenvalues use the full matrices.")
    return DesignCheck(results, groups, modes, imap, name, notes, governing)
