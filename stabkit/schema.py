"""The design file's schema: its sections, its fields and their validation.

A design file is TOML with the sections of :data:`SECTIONS` and the keys of :data:`SCHEMA`.
Physical values are strings with units ("6.67 g", "0.472 N/um", "500000 rpm"), read by
:func:`stabkit.units.parse_quantity`; bare numbers are taken as SI. The schema is the one
source of truth: :func:`field_values` checks a parsed TOML table against it (sections,
keys, forms, types, units and ranges) and converts every field to SI, and
``scripts/make_design_reference.py`` writes ``docs/design-file.md`` from it. Checks that
relate several fields (a clearance below 0.05 D, the nodes of a shaft) and the value
objects they build are in :mod:`stabkit.design`. :func:`tolerance_values` checks the
distributions of ``[tolerance]``, whose keys name the fields of the other sections.

Every mistake is answered with one :class:`~stabkit.errors.InputError` whose message is a
single sentence naming the field as ``section.key``.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .errors import InputError
from .fluids import ISO_VG_GRADES, Gas
from .film.mesh import MAX_GRID_CELLS
from .limits import MAX_SUPPORT_STIFFNESS
from .units import KINDS, Kind, format_quantity, parse_quantity, quote

__all__ = ["Field", "Section", "SECTIONS", "SCHEMA", "RULE_NAMES", "LIMIT_NAMES",
           "SEVERITIES", "BEARING_TYPES", "GASES", "GROOVED_TYPES", "LOBED_TYPES",
           "LUBRICANT_MEDIA", "QUANTITY_KINDS", "DISTRIBUTIONS", "check_sections", "convert",
           "display_unit", "field_values", "fields_of", "raw_value", "tolerable",
           "tolerance_values"]

LIMIT_NAMES = ("bush_mass_ratio_max", "support_stiffness_ratio_max",
               "support_stiffness_ratio_advice", "support_damping_ratio_range",
               "cross_coupling_ratio_max", "damping_ratio_min")
RULE_NAMES = ("bush_mass_ratio", "support_stiffness_ratio", "support_damping_ratio",
              "cross_coupling_ratio", "rigid_support_criterion", "stability")
"""Design rules whose severity a design file may override in ``[rules]``."""

SEVERITIES = ("fail", "advice", "off")
"""Severities a design rule can be given."""

SCALAR, MATRIX, SCALAR_OR_MATRIX, PAIR = "scalar", "2x2 table", "scalar or 2x2 table", "pair"
INTEGER_PAIR, LIST = "pair of integers", "list of values"
"""Shapes of a field's value."""

QUANTITY_KINDS: dict[str, Kind] = {
    **KINDS, "force": Kind((1, 1, -2, 0), "a force", "N", "5 kN"),
    "rate": Kind((0, 0, -1, 0), "a rate", "1/s", "2 1/s"),
    "unbalance": Kind((1, 1, 0, 0), "an unbalance (mass times radius)", "kg m", "111 g mm"),
}
"""Quantity kinds of design-file fields: :data:`stabkit.units.KINDS`, "force", "rate" (of
mass-proportional damping, 1/s) and "unbalance" (kg m), which belong in ``stabkit.units``
and are kept here until they move there."""

BEARING_TYPES: dict[str, str] = {
    "plain": "plain 360 deg bore (BearingGeometry.plain)",
    "axial_groove": "circular bore with equally spaced axial grooves, the first at "
                    "first_groove (BearingGeometry.axial_groove)",
    "two_axial_groove": "circular bore with two axial grooves at the horizontal split, 0 and "
                        "180 deg, so that a vertical load sits between them "
                        "(BearingGeometry.axial_groove with 2 grooves)",
    "partial_arc": "one arc from arc_start to arc_end, ambient pressure elsewhere "
                   "(BearingGeometry.partial_arc)",
    "elliptical": "two lobes, at the bottom and the top, split horizontal "
                  "(BearingGeometry.elliptical)",
    "three_lobe": "three lobes, one at the bottom (BearingGeometry.three_lobe)",
    "four_lobe": "four lobes, one at the bottom (BearingGeometry.four_lobe)",
    "offset_halves": "two lobes split horizontally, each with offset 1 by default "
                     "(BearingGeometry.offset_halves)",
    "wave": "wave-shaped bore h = c + a_w cos(n (theta - first_max)) with a relief groove at "
            "ambient pressure in the diverging part of each wave (BearingGeometry.wave; "
            "Waumans et al. 2011, Table 2)",
}
"""Bearing types of ``bearing.type``, with the bore each one stands for."""

GROOVED_TYPES = ("axial_groove", "two_axial_groove")
LOBED_TYPES = ("elliptical", "three_lobe", "four_lobe", "offset_halves")

GASES: dict[str, Callable[[float], Gas]] = {"air": Gas.air, "helium": Gas.helium}
"""Gases of ``lubricant.gas``: their :class:`~stabkit.fluids.Gas` constructors (Sutherland's
law at a temperature)."""

_OIL_FORMS = ("dynamic", "iso_vg", "kinematic")
_GAS_FORMS = ("gas", "gas_viscosity")
LUBRICANT_MEDIA: dict[str, tuple[str, ...]] = {"oil": _OIL_FORMS, "gas": _GAS_FORMS}
"""The forms of ``[lubricant]`` by medium: keys of an oil and of a gas may not be mixed."""


def _join(words: list[str], last: str = "and") -> str:
    """'a, b and c'."""
    return words[0] if len(words) == 1 else f"{', '.join(words[:-1])} {last} {words[-1]}"


_TYPE_NOUNS = {"string": "text", "integer": "an integer",
               "toleranced": "a value of the toleranced field's kind",
               "severity": _join([f'"{s}"' for s in SEVERITIES], "or")}


def _article(word: str) -> str:
    """'an elliptical', 'a plain'."""
    return f"{'an' if word[:1] in 'aeiou' else 'a'} {word}"


@dataclass(frozen=True)
class Section:
    """A section (TOML table, or array of tables) of the design file.

    Parameters
    ----------
    name : str
        Table name, as in ``[rotor]``.
    required : bool
        Whether the section must be present.
    description : str
        What the section holds (a lower-case phrase).
    alternative : str, optional
        A section that may stand in for this one: exactly one of the two must be given.
    offers : str, optional
        What the section gives as one of two alternatives, as messages offer it ("a point
        mass in [rotor]").
    required_with : str, optional
        A section that needs this one.
    only_with : (str, str), optional
        (section, reason): a section without which this one is an error, and the reason
        given in the message (a clause).
    array : bool
        Whether the section is an array of tables, ``[[disk]]``, each entry with the
        section's keys; messages name an entry from 1, as ``disk[2].node``.
    tolerable : bool
        Whether the single physical values of the section (see :func:`tolerable`) can be
        given a distribution in ``[tolerance]``.
    by_field : bool
        Whether the keys of the section are fields of the other sections, written as
        dotted keys ``section.key``, each with a table of the section's own keys
        (``[tolerance]``).
    """

    name: str
    required: bool
    description: str
    alternative: str | None = None
    offers: str | None = None
    required_with: str | None = None
    only_with: tuple[str, str] | None = None
    array: bool = False
    tolerable: bool = False
    by_field: bool = False

    @property
    def heading(self) -> str:
        """The section as written in TOML, ``[rotor]`` or ``[[disk]]``."""
        return f"[[{self.name}]]" if self.array else f"[{self.name}]"


@dataclass(frozen=True)
class Field:
    """One key of the design file.

    Parameters
    ----------
    section, key : str
        Where the field is: ``[section]`` and ``key = ...``.
    kind : str
        A quantity kind of :data:`QUANTITY_KINDS`, or "string", "integer", "severity",
        "choice" (one of ``choices``) or "toleranced" (a key of ``[tolerance]`` holding a
        value of the kind of the field it tolerances).
    description : str
        One line, with the unit one would write.
    required : bool
        Whether the key must be given when its section (and form) is present.
    default : Any
        Value used when the key is left out, as written in TOML; None for no value.
    example : Any
        A typical value as written in TOML.
    minimum, maximum : float, optional
        Allowed range in SI units; None for no bound. For a 2x2 table the range applies to
        the diagonal (direct) entries, for a pair to each of the two numbers.
    exclusive_minimum, exclusive_maximum : bool
        Whether the bounds themselves are excluded.
    shape : str
        SCALAR, MATRIX (a 2x2 table, rows force x, y and columns displacement x, y),
        SCALAR_OR_MATRIX (a scalar s means s times the identity), PAIR ([low, high]),
        INTEGER_PAIR (two integers, each in range) or LIST ([a, b, ...], at least one
        value, each in range).
    form : str, optional
        Name of one of alternative forms of a section (e.g. "isotropic" or "anisotropic"
        film); keys of two forms may not be mixed.
    unit : str
        Unit in which the range is written in messages and docs ("deg"); "" for the SI
        unit.
    choices : tuple
        The allowed values, for the kind "choice" (strings) or an "integer".
    only : tuple of str
        Variants of the section that use the key: bearing types for ``[bearing]``, forms
        for ``[lubricant]``; empty for all. The key is an error in the other variants.
    required_for : tuple of str
        Variants (bearing types, or forms of a section) in which the key is required.
    defaults_for : tuple of (str, Any)
        Defaults of particular variants, overriding ``default``.
    with_section : str, optional
        A section the key belongs with: the key is only allowed when that section is given
        (and ``required`` then applies), e.g. operating.load with [bearing].
    not_with : (str, str), optional
        (section, reason): a section with which the key is an error (and takes no value),
        and the reason given in the message (a clause), e.g. operating.load with [shaft].
    required_when : (str, tuple of str, str), optional
        (section, variants, words): the key is required when that other section is given
        in one of those variants, e.g. operating.whirl_ratio with a gas [lubricant];
        ``words`` name the case in messages and docs ("a gas [lubricant]").

    Notes
    -----
    The variant of a section is its form (for ``[film]`` and ``[lubricant]``, found from
    the keys given) or its ``type`` (for ``[bearing]``).
    """

    section: str
    key: str
    kind: str
    description: str
    required: bool = False
    default: Any = None
    example: Any = None
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    exclusive_maximum: bool = False
    shape: str = SCALAR
    form: str | None = None
    unit: str = ""
    choices: tuple = ()
    only: tuple[str, ...] = ()
    required_for: tuple[str, ...] = ()
    defaults_for: tuple[tuple[str, Any], ...] = ()
    with_section: str | None = None
    not_with: tuple[str, str] | None = None
    required_when: tuple[str, tuple[str, ...], str] | None = None

    @property
    def name(self) -> str:
        """The field as named in messages, "section.key"."""
        return f"{self.section}.{self.key}"

    @property
    def noun(self) -> str:
        """What the field holds, with its article ("a mass", "an integer")."""
        if self.choices:
            return "one of " + _join([quote(c) for c in self.choices], "or")
        if self.kind in QUANTITY_KINDS:
            return QUANTITY_KINDS[self.kind].noun
        return _TYPE_NOUNS[self.kind]

    def used_by(self, variant: str | None) -> bool:
        """Whether the key belongs to a variant of its section (a bearing type)."""
        return not self.only or variant in self.only

    def is_required(self, variant: str | None) -> bool:
        """Whether the key must be given in a variant of its section."""
        return self.required or (variant is not None and variant in self.required_for)

    def default_for(self, variant: str | None) -> Any:
        """The default (as written in TOML) in a variant of the section."""
        return dict(self.defaults_for).get(variant, self.default)

    def range_text(self) -> str:
        """The allowed range in words ("> 0 kg", "from 10 to 2000"); "" when unbounded."""
        unit = self.unit or (QUANTITY_KINDS[self.kind].si_unit
                             if self.kind in QUANTITY_KINDS else "")
        lo = None if self.minimum is None else format_quantity(self.minimum, unit)
        hi = None if self.maximum is None else format_quantity(self.maximum, unit)
        if lo is not None and hi is not None:
            if not (self.exclusive_minimum or self.exclusive_maximum):
                return f"from {lo} to {hi}"
            left = "(" if self.exclusive_minimum else "["
            right = ")" if self.exclusive_maximum else "]"
            return f"in {left}{lo}, {hi}{right}"
        if lo is not None:
            return f"{'>' if self.exclusive_minimum else '>='} {lo}"
        if hi is not None:
            return f"{'<' if self.exclusive_maximum else '<='} {hi}"
        return ""

    def contains(self, value: float) -> bool:
        """Whether an SI value lies in the allowed range."""
        if self.minimum is not None:
            if value < self.minimum or (self.exclusive_minimum and value == self.minimum):
                return False
        if self.maximum is not None:
            if value > self.maximum or (self.exclusive_maximum and value == self.maximum):
                return False
        return True


SECTIONS: tuple[Section, ...] = (
    Section("design", True, "name and description of the design"),
    Section("rotor", False, "a rigid rotor as a point mass: its mass and the number of "
            "bearings that share it; give [rotor], or [shaft] for a flexible rotor",
            alternative="shaft", offers="a point mass in [rotor]", tolerable=True),
    Section("shaft", False, "a flexible rotor (stabkit.fe.FERotor): a shaft of Timoshenko "
            "elements, either equal ones over a length (uniform form) or between given "
            "axial positions (nodes form), with its material and proportional damping "
            "C = alpha M + beta K, on two equal [bearing] at shaft.bearing_nodes, with the "
            "rigid disks of [[disk]]; it needs a [bearing] (not [film]): an oil, or a gas "
            "whose fitted impedance joins the FE model; the load on each bearing comes from "
            "the rotor: the weight of shaft and disks and the disk forces, along -y; the "
            "point-mass analyses (map, rules, optimiser) use half the rotor mass and the "
            "mean bearing load (half the total static force), at which the film is solved; "
            "the modes, the threshold and the [nonlinear_check] (oil only) use the full FE "
            "rotor, each bearing under its own reaction and, with [bush] and [support], in "
            "a floating bush on that support",
            alternative="rotor", offers="a flexible rotor in [shaft]", tolerable=True),
    Section("disk", False, "rigid disks on the nodes of the [shaft], one [[disk]] entry "
            "each (an array of tables): a uniform annular disk of a diameter, an axial length "
            "and a bore, with an unbalance and a static force on its node along -y (with "
            "gravity); a journal sleeve at a bearing is a disk with no unbalance and no force",
            only_with=("shaft", "disks sit on the nodes of a flexible rotor"), array=True),
    Section("operating", True, "operating point: the speed at which the film coefficients "
            "hold, the whirl ratio at which they are evaluated and, for a [bearing], the "
            "static load it carries", tolerable=True),
    Section("film", False, "linearised film coefficients of one bearing, either in the "
            "isotropic (centred film) form or as full 2x2 tables K and C; give [film], or "
            "[bearing] and [lubricant] to compute them", alternative="bearing",
            offers="the film coefficients in [film]", tolerable=True),
    Section("bearing", False, "a journal bearing whose film coefficients are computed by "
            "the Reynolds solver (stabkit.bearing.JournalBearing) at operating.speed: an oil "
            "film at its static equilibrium under operating.load (with [shaft], the mean "
            "bearing load of the rotor); a gas film at the whirl frequency "
            "operating.whirl_ratio x speed, with the journal centred or, when operating.load "
            "is given, at its static equilibrium under the load; the keys depend on the type "
            "(see the table below)", alternative="film",
            offers="a bearing in [bearing] with its oil or gas in [lubricant]",
            tolerable=True),
    Section("lubricant", False, "the lubricant of the [bearing]: an oil at its film "
            "temperature, in one of three forms (dynamic viscosity and density, ISO VG grade "
            "and temperature, or kinematic viscosity and density), or a gas, named (air or "
            "helium, whose viscosity follows Sutherland's law at the temperature) or given "
            "by a constant viscosity, with the ambient pressure; keys of an oil and of a gas "
            "may not be mixed", required_with="bearing",
            only_with=("bearing", "the lubricant is only used to solve the film of a "
                       "[bearing]"), tolerable=True),
    Section("bush", False, "floating bush of a flexible support; omit [bush] and [support] "
            "together for a rigid support",
            only_with=("support", "give the support stiffness and damping in [support], or "
                       "omit both for a rigid one"), tolerable=True),
    Section("support", False, "stiffness and damping between the bush and the housing "
            "(e.g. O-rings and a squeeze film); requires [bush]",
            only_with=("bush", "give the bush mass in [bush] for a flexible support, or omit "
                       "both for a rigid one"), tolerable=True),
    Section("map", False, "settings of the iso-damping map over the dimensionless support "
            "stiffness K_e = k_e/k_ii and damping C_e = c_e/c_ii"),
    Section("nonlinear_check", False, "a nonlinear check of the flexible rotor: at each "
            "speed the FE rotor of [shaft] on the nonlinear oil films of its two bearings is "
            "integrated in time from its static equilibrium (stabkit.transient, "
            "Study.transient_model), and the last revolutions give the orbit and full "
            "spectrum of a node", only_with=("shaft", "the nonlinear check integrates the "
                                             "flexible rotor of [shaft] in time")),
    Section("rules", False, "severity overrides of the design rules: \"fail\", \"advice\" "
            "or \"off\"; a rule left out keeps its own severity; and the limits of the "
            "rules, for a company's own design standard (the defaults are the seed paper's)"),
    Section("tolerance", False, "the distributions of a tolerance study: each key names a "
            "single physical value of the design as a dotted key section.key (a length, "
            "mass, stiffness, damping, viscosity, temperature, speed, angle or plain number "
            "of [rotor], [shaft], [operating], [film], [bearing], [lubricant], [bush] or "
            "[support] that the design holds, given or by default), with one distribution: "
            "tol (uniform on the nominal value plus or minus the tolerance), low and high "
            "(uniform between them), factor (log-uniform on the nominal value times "
            "[a, b]) or sigma (normal about the nominal value, truncated at the field's "
            "allowed range); the band of a uniform or log-uniform distribution must lie in "
            "the field's allowed range, or it is refused; relations between fields (a "
            "clearance below 0.05 D, a wave amplitude below the clearance, an ISO VG oil "
            "away from 40 degC only with its viscosity_100C) are checked with each "
            "toleranced field at the ends of its band, or one standard deviation either "
            "side of a normal distribution's nominal value, and the other fields nominal; "
            "each sample is the design rebuilt with its values and checked like a design "
            "file again", by_field=True),
)
"""The sections of a design file, in the order they are documented."""

_RULE_DESCRIPTIONS = {
    "bush_mass_ratio": "bush-to-rotor mass ratio M_b = m_b/m, with m the rotor mass per "
                       "bearing (guideline M_b <= 0.1, Waumans et al. section 3.1)",
    "support_stiffness_ratio": "support-to-film stiffness ratio K_e = k_e/k_ii (guideline "
                               "K_e <= 0.5, better 0.3, Waumans et al. section 3.1)",
    "support_damping_ratio": "support-to-film damping ratio C_e = c_e/c_ii (guideline "
                             "2 < C_e < 20, Waumans et al. section 3.1)",
    "cross_coupling_ratio": "film cross-coupling ratio kappa = k_ij/k_ii",
    "rigid_support_criterion": "rigid-support stability criterion |kappa| <= 2 zeta_n, with "
                               "zeta_n = c_ii/(2 m omega_n)",
    "stability": "damping of the least-stable mode of the rotor-film-bush-support model",
}

_POSITIVE = {"minimum": 0.0, "exclusive_minimum": True}
_NON_NEGATIVE = {"minimum": 0.0}
_OIL_ONLY = ("nonlinear_check", "the nonlinear check integrates oil films in time (a gas "
             "film's is not solved at every step), give an oil (viscosity, iso_vg or "
             "kinematic_viscosity) or leave out [nonlinear_check]")
_K_TABLE = [["0.472 N/um", "0.077 N/um"], ["-0.077 N/um", "0.472 N/um"]]
_C_TABLE = [["3 N s/m", "0 N s/m"], ["0 N s/m", "3 N s/m"]]

SCHEMA: tuple[Field, ...] = (
    Field("design", "name", "string", "name of the design, shown in reports",
          required=True, example="My spindle"),
    Field("design", "description", "string", "free text about the design", default=""),
    Field("rotor", "mass", "mass", "total rotor mass [g]", required=True, example="6.67 g",
          **_POSITIVE),
    Field("rotor", "bearings", "integer", "number of identical bearings sharing the rotor "
          "mass equally", default=1, example=2, minimum=1),
    Field("shaft", "length", "length", "shaft length [mm], divided into equal elements",
          required=True, example="700 mm", form="uniform", **_POSITIVE),
    Field("shaft", "elements", "integer", "number of equal elements (elements + 1 nodes)",
          required=True, example=18, form="uniform", minimum=1),
    Field("shaft", "nodes", "length", "axial positions of the nodes [mm], strictly "
          "increasing, at least two; element e joins nodes e and e + 1", required=True,
          example=["0 mm", "60 mm", "260 mm", "640 mm", "700 mm"], shape=LIST, form="nodes"),
    Field("shaft", "diameter", "length", "outer diameter of the shaft [mm]", required=True,
          example="15 mm", **_POSITIVE),
    Field("shaft", "inner_diameter", "length", "bore of a hollow shaft [mm], below diameter",
          default="0 mm", example="0 mm", **_NON_NEGATIVE),
    Field("shaft", "youngs_modulus", "pressure", "Young's modulus E of the shaft material "
          "[GPa]", default="200 GPa", example="200 GPa", **_POSITIVE),
    Field("shaft", "density", "density", "density of the shaft material [kg/m^3]",
          default="7800 kg/m^3", example="7800 kg/m^3", **_POSITIVE),
    Field("shaft", "poisson_ratio", "dimensionless", "Poisson's ratio nu of the shaft "
          "material, for its shear modulus E / (2 (1 + nu)) [-]", default=0.3, example=0.3,
          minimum=-1.0, maximum=0.5, exclusive_minimum=True, exclusive_maximum=True),
    Field("shaft", "alpha", "rate", "mass-proportional damping alpha of C = alpha M + beta K "
          "[1/s]", default=0, example="0 1/s", **_NON_NEGATIVE),
    Field("shaft", "beta", "time", "stiffness-proportional damping beta of C = alpha M + "
          "beta K [s]", default=0, example="1.5e-5 s", **_NON_NEGATIVE),
    Field("shaft", "bearing_nodes", "integer", "the nodes of the two bearings, both the "
          "[bearing], numbered from 1 at the first node (as the stations of a drawing): two "
          "different nodes from 1 to the number of nodes", required=True, example=[3, 17],
          shape=INTEGER_PAIR),
    Field("disk", "node", "integer", "the node the disk sits on, numbered from 1 like "
          "shaft.bearing_nodes", required=True, example=7),
    Field("disk", "diameter", "length", "outer diameter of the disk [mm]", required=True,
          example="94.7 mm", **_POSITIVE),
    Field("disk", "length", "length", "axial length (thickness) of the disk [mm]",
          required=True, example="47 mm", **_POSITIVE),
    Field("disk", "inner_diameter", "length", "bore of the disk [mm], below its diameter; "
          "default the shaft diameter (the shaft inside the disk is in its elements)",
          example="15 mm", **_NON_NEGATIVE),
    Field("disk", "density", "density", "density of the disk [kg/m^3]; default the shaft's",
          example="7800 kg/m^3", **_POSITIVE),
    Field("disk", "unbalance", "unbalance", "unbalance m e of the disk, turning with the "
          "shaft [g mm]", default="0 g mm", example="111 g mm", **_NON_NEGATIVE),
    Field("disk", "unbalance_phase", "angle", "angle of the unbalance from +x at t = 0, in "
          "the direction of rotation [deg]", default="0 deg", example="0 deg", unit="deg"),
    Field("disk", "force", "force", "static force on the disk node along -y, with gravity "
          "[N]", default="0 N", example="200 N", **_NON_NEGATIVE),
    Field("operating", "speed", "speed", "rotational speed [rpm]", required=True,
          example="500000 rpm", **_POSITIVE),
    Field("operating", "whirl_ratio", "dimensionless", "whirl frequency / speed at which "
          "the film coefficients are evaluated (0.5: half-synchronous) [-]; a gas film is "
          "solved at the whirl frequency whirl_ratio x speed, while with [film] or an oil "
          "[bearing] it is only recorded (an oil film does not depend on it)", example=0.5,
          required_when=("lubricant", _GAS_FORMS, "a gas [lubricant]"), **_POSITIVE),
    Field("operating", "load", "force", "static load on one bearing [kN]: an oil film is "
          "solved at the static equilibrium under it; a gas film too when it is given, and "
          "with the journal centred (no static load) when it is left out", example="5 kN",
          with_section="bearing", not_with=("shaft", "the load on each bearing comes from "
                                            "the rotor, half its static force"),
          required_when=("lubricant", _OIL_FORMS, "an oil [lubricant]"), **_POSITIVE),
    Field("operating", "speed_range", "speed", "[low, high] of the speeds in which "
          "`stabkit threshold` looks for the onset of instability [rpm]; default 0.05 to 3 "
          "times the speed", example=["20000 rpm", "1200000 rpm"], shape=PAIR,
          with_section="bearing", **_POSITIVE),
    Field("operating", "operating_range", "speed", "[low, high] of the speeds the rotor runs "
          "at [rpm], for `stabkit optimize --robust` (five speeds across it); default 0.8 to "
          "1.2 times the speed", example=["400000 rpm", "600000 rpm"], shape=PAIR,
          with_section="bearing", **_POSITIVE),
    Field("operating", "load_angle", "angle", "direction of the load on the journal from "
          "+x towards +y, the direction of rotation [deg]; -90 deg is gravity along -y",
          default="-90 deg", example="-90 deg", unit="deg", with_section="bearing",
          not_with=("shaft", "the load of a flexible rotor acts along -y, with gravity")),
    Field("film", "k_direct", "stiffness", "direct stiffness k_ii [N/um]", required=True,
          example="0.472 N/um", form="isotropic", **_POSITIVE),
    Field("film", "k_cross", "stiffness", "cross-coupled stiffness k_ij [N/um]; positive "
          "drives forward whirl", required=True, example="0.077 N/um", form="isotropic"),
    Field("film", "c_direct", "damping", "direct damping c_ii [N s/m]", required=True,
          example="3 N s/m", form="isotropic", **_POSITIVE),
    Field("film", "c_cross", "damping", "cross-coupled damping c_ij [N s/m]",
          default="0 N s/m", example="0 N s/m", form="isotropic"),
    Field("film", "K", "stiffness", "stiffness table [N/um], rows force x, y, columns "
          "displacement x, y", required=True, example=_K_TABLE, shape=MATRIX,
          form="anisotropic"),
    Field("film", "C", "damping", "damping table [N s/m], rows force x, y, columns "
          "velocity x, y", required=True, example=_C_TABLE, shape=MATRIX,
          form="anisotropic"),
    Field("bearing", "type", "choice", "bearing type (see the table below)", required=True,
          example="two_axial_groove", choices=tuple(BEARING_TYPES)),
    Field("bearing", "length", "length", "bearing length L [mm]", required=True,
          example="50 mm", **_POSITIVE),
    Field("bearing", "diameter", "length", "journal diameter D [mm]", required=True,
          example="100 mm", **_POSITIVE),
    Field("bearing", "clearance", "length", "radial clearance c [um], below 0.05 D; of a "
          "lobed bearing the lobe (machined) clearance, the assembled one being "
          "(1 - preload) c; of a wave bearing the mean film thickness of the centred "
          "journal", required=True, example="100 um", **_POSITIVE),
    Field("bearing", "preload", "dimensionless", "preload m of the lobes [-]", example=0.25,
          minimum=0.0, maximum=1.0, exclusive_maximum=True, only=LOBED_TYPES,
          required_for=LOBED_TYPES),
    Field("bearing", "offset", "dimensionless", "position of each lobe's middle line as a "
          "fraction of its arc (0.5: symmetric lobes) [-]", default=0.5, example=0.5,
          minimum=0.0, maximum=1.0, only=LOBED_TYPES, defaults_for=(("offset_halves", 1),)),
    Field("bearing", "amplitude", "length", "wave amplitude a_w [um], below the clearance "
          "c", example="5 um", only=("wave",), required_for=("wave",), **_POSITIVE),
    Field("bearing", "waves", "integer", "number of waves n around the circumference, each "
          "360/n deg long", default=3, example=3, minimum=1, only=("wave",)),
    Field("bearing", "grooves", "integer", "number of equally spaced axial grooves",
          default=2, example=2, minimum=1, only=("axial_groove",)),
    Field("bearing", "groove_width", "angle", "angular width of each groove [deg]; the "
          "grooves of a lobed bearing sit at the lobe junctions (0: none), the relief "
          "grooves of a wave bearing in the diverging part of each wave, at most "
          "180 deg / waves wide", default="20 deg", example="20 deg", minimum=0.0,
          maximum=2.0 * math.pi, exclusive_maximum=True, unit="deg",
          only=GROOVED_TYPES + LOBED_TYPES + ("wave",),
          defaults_for=(*((t, "0 deg") for t in LOBED_TYPES), ("wave", "36 deg"))),
    Field("bearing", "groove_position", "dimensionless", "where each relief groove sits in "
          "the diverging part of its wave, as the fraction of the free length before it: "
          "0 right after the smallest film, 1 ending at the next largest film (the reading "
          "of Waumans et al. that reproduces their k_ii and k_ij) [-]", default=1.0,
          example=1.0, minimum=0.0, maximum=1.0, only=("wave",)),
    Field("bearing", "first_max", "angle", "angle of the first largest film thickness from "
          "+x, in the direction of rotation [deg]", default="0 deg", example="0 deg",
          unit="deg", only=("wave",)),
    Field("bearing", "first_groove", "angle", "angle of the first groove centre from +x, "
          "in the direction of rotation [deg]", default="0 deg", example="0 deg",
          unit="deg", only=("axial_groove",)),
    Field("bearing", "arc_start", "angle", "start of the arc from +x, in the direction of "
          "rotation [deg]", example="180 deg", unit="deg", only=("partial_arc",),
          required_for=("partial_arc",)),
    Field("bearing", "arc_end", "angle", "end of the arc [deg], after arc_start and at most "
          "360 deg further", example="360 deg", unit="deg", only=("partial_arc",),
          required_for=("partial_arc",)),
    Field("bearing", "supply_pressure", "pressure", "groove pressure above ambient [bar]",
          default="0 bar", example="0 bar", minimum=0.0, unit="bar",
          only=GROOVED_TYPES + LOBED_TYPES),
    Field("bearing", "grid", "integer", "finite-volume cells [around the circumference, "
          "over half the length], at least 8 around, and a film solve of at most 2 GiB "
          "(about 8 n_theta n_z (1.5 (2 n_z + 1) + 100) bytes for oil, "
          "128 n_theta n_z (2 n_z + 1) for a gas, stabkit.limits.film_memory); left "
          "out, the default grid of stabkit.bearing.JournalBearing", example=[72, 12],
          minimum=2, maximum=MAX_GRID_CELLS, shape=INTEGER_PAIR),
    Field("lubricant", "viscosity", "dynamic_viscosity", "dynamic viscosity mu at the film "
          "temperature [mPa s]", required=True, example="27.622 mPa s", form="dynamic",
          **_POSITIVE),
    Field("lubricant", "iso_vg", "integer", "ISO VG grade (ISO 3448): the kinematic "
          "viscosity at 40 degC [cSt]", required=True, example=32, form="iso_vg",
          choices=ISO_VG_GRADES),
    Field("lubricant", "temperature", "temperature", "film temperature [degC] of an ISO VG "
          "oil, or of a gas named by gas (whose viscosity follows Sutherland's law)",
          default="40 degC", example="40 degC", minimum=243.15, maximum=523.15, unit="degC",
          only=("iso_vg", "gas"), defaults_for=(("gas", "20 degC"),)),
    Field("lubricant", "viscosity_100C", "kinematic_viscosity", "kinematic viscosity at "
          "100 degC from the oil's data sheet [cSt], needed at any temperature but 40 degC "
          "(ASTM D341 between 40 and 100 degC)", example="5.4 cSt", form="iso_vg",
          minimum=0.3e-6, exclusive_minimum=True, unit="cSt"),
    Field("lubricant", "kinematic_viscosity", "kinematic_viscosity", "kinematic viscosity "
          "nu at the film temperature [cSt]", required=True, example="22 cSt",
          form="kinematic", unit="cSt", **_POSITIVE),
    Field("lubricant", "density", "density", "density of an oil at the film temperature "
          "[kg/m^3] (a gas film's density follows its pressure)", default="870 kg/m^3",
          example="863 kg/m^3", required_for=("kinematic",), only=_OIL_FORMS, **_POSITIVE),
    Field("lubricant", "gas", "choice", "the gas, its viscosity by Sutherland's law at "
          "temperature: air (U.S. Standard Atmosphere 1976) or helium (fitted to the NIST "
          "correlation), see stabkit.fluids.Gas", required=True, example="air", form="gas",
          choices=tuple(GASES), not_with=_OIL_ONLY),
    Field("lubricant", "gas_viscosity", "dynamic_viscosity", "constant dynamic viscosity of "
          "a gas [Pa s], independent of temperature", required=True, example="1.82e-5 Pa s",
          form="gas_viscosity", not_with=_OIL_ONLY, **_POSITIVE),
    Field("lubricant", "ambient_pressure", "pressure", "ambient pressure p_a around a gas "
          "bearing, at its ends and in its relief grooves [kPa]", default="101.325 kPa",
          example="101.325 kPa", unit="kPa", only=_GAS_FORMS, **_POSITIVE),
    Field("bush", "mass", "mass", "mass of the floating bush [g]", required=True,
          example="0.74 g", **_POSITIVE),
    Field("support", "stiffness", "stiffness", "support stiffness k_e [N/um], a value or "
          "a 2x2 table like film.K; at most 1e5 N/um (stiffer is a rigid mount: leave out "
          "[bush] and [support])", required=True, example="0.04 N/um",
          shape=SCALAR_OR_MATRIX, maximum=MAX_SUPPORT_STIFFNESS, unit="N/um", **_NON_NEGATIVE),
    Field("support", "damping", "damping", "support damping c_e [N s/m], a value or a 2x2 "
          "table like film.C", required=True, example="17 N s/m", shape=SCALAR_OR_MATRIX,
          **_NON_NEGATIVE),
    Field("map", "K_e", "dimensionless", "[low, high] of the log-spaced K_e axis [-]",
          default=[0.01, 10], example=[0.01, 10], shape=PAIR, **_POSITIVE),
    Field("map", "C_e", "dimensionless", "[low, high] of the log-spaced C_e axis [-]",
          default=[0.1, 100], example=[0.1, 100], shape=PAIR, **_POSITIVE),
    Field("map", "points", "integer", "number of points per axis", default=200,
          example=200, minimum=10, maximum=2000),
    Field("nonlinear_check", "speeds", "speed", "shaft speeds of the runs [Hz or rpm]",
          required=True, example=["35 Hz", "60 Hz"], shape=LIST, **_POSITIVE),
    Field("nonlinear_check", "duration", "time", "time integrated at each speed from the "
          "static equilibrium [s]", default="1 s", example="1 s", **_POSITIVE),
    Field("nonlinear_check", "revolutions", "integer", "revolutions at the end of each run "
          "that make the orbit and the full spectrum, within the duration at the slowest "
          "speed", default=10, example=10, minimum=1),
    Field("nonlinear_check", "node", "integer", "the node whose orbit is shown, numbered "
          "from 1 like shaft.bearing_nodes; default the first bearing node", example=3),
    Field("nonlinear_check", "grid", "integer", "finite-volume cells of the films in the "
          "transient [around the circumference, over half the length], at least 12 around "
          "and a film solve of at most 2 GiB (stabkit.limits.film_memory); "
          "left out, the grid of the transient, stabkit.fe_films.TRANSIENT_GRID",
          example=[48, 6], minimum=2, maximum=MAX_GRID_CELLS,
          shape=INTEGER_PAIR),
    *(Field("rules", rule, "severity", description, example="advice")
      for rule, description in _RULE_DESCRIPTIONS.items()),
    Field("rules", "bush_mass_ratio_max", "dimensionless", "largest bush mass ratio M_b "
          "[-]", default=0.1, example=0.1, **_POSITIVE),
    Field("rules", "support_stiffness_ratio_max", "dimensionless", "largest support "
          "stiffness ratio K_e [-]", default=0.5, example=0.5, **_POSITIVE),
    Field("rules", "support_stiffness_ratio_advice", "dimensionless", "support stiffness "
          "ratio K_e above which the rule gives advice [-], at most "
          "support_stiffness_ratio_max", default=0.3, example=0.3, **_POSITIVE),
    Field("rules", "support_damping_ratio_range", "dimensionless", "[low, high] of the "
          "support damping ratio C_e, limits excluded [-]", default=[2, 20],
          example=[2, 20], shape=PAIR, **_POSITIVE),
    Field("rules", "cross_coupling_ratio_max", "dimensionless", "largest cross-coupling "
          "ratio |kappa| [-]", default=1.0, example=1.0, **_POSITIVE),
    Field("rules", "damping_ratio_min", "dimensionless", "least-stable damping ratio the "
          "model must exceed [-] (0: stable; a standard may ask for a margin such as 0.05)",
          default=0.0, example=0.05, minimum=0.0, maximum=1.0, exclusive_maximum=True),
    Field("tolerance", "tol", "toleranced", "tolerance about the nominal value, in a unit "
          "of the field: \"+/-2 um\" (or \"±2 um\") for nominal - 2 um to nominal + 2 um, "
          "\"+1/-3 um\" for nominal - 3 um to nominal + 1 um; uniform on that band",
          required=True, example="+/-2 um", form="tol"),
    Field("tolerance", "low", "toleranced", "lower end of a uniform distribution, a value "
          "of the field in its allowed range", required=True, example="20 mPa s",
          form="range"),
    Field("tolerance", "high", "toleranced", "upper end of the uniform distribution, "
          "above low", required=True, example="25 mPa s", form="range"),
    Field("tolerance", "factor", "dimensionless", "[a, b] with 0 < a < b: log-uniform on "
          "the nominal value times a to times b, for a positive nominal value (an O-ring's "
          "dynamic stiffness, several times its static one: [0.5, 3]) [-]", required=True,
          example=[0.5, 3], shape=PAIR, form="factor", **_POSITIVE),
    Field("tolerance", "sigma", "toleranced", "standard deviation of a normal distribution "
          "about the nominal value, in a unit of the field, > 0; the distribution is "
          "truncated at the field's allowed range (not on a side without a bound)",
          required=True, example="0.7 um", form="sigma"),
)
"""Every key of a design file, section by section."""




def _did_you_mean(word: str, choices: list[str], wrap: str = '"{}"') -> str:
    """' (did you mean "mass"?)' for the closest choice, or ""."""
    match = difflib.get_close_matches(word, choices, n=1)
    return f" (did you mean {wrap.format(match[0])}?)" if match else ""


def fields_of(section: str) -> list[Field]:
    return [f for f in SCHEMA if f.section == section]


def _section(name: str) -> Section:
    return next(s for s in SECTIONS if s.name == name)


def check_sections(data: dict) -> None:
    """Unknown, malformed and missing sections; one of two alternatives ([rotor] or
    [shaft], [film] or [bearing]); a [bearing] with [shaft], [film] not; sections that need another
    ([lubricant] with [bearing], [bush] with [support], [[disk]] with [shaft])."""
    names = [s.name for s in SECTIONS]
    for name, table in data.items():
        if name not in names:
            raise InputError(f"[{name}]: unknown section{_did_you_mean(name, names, '[{}]')}; "
                             f"the sections are {', '.join(s.heading for s in SECTIONS)}.")
        if not _section(name).array and not isinstance(table, dict):
            raise InputError(f"{name}: {quote(table)} is not a table; write the section "
                             f"as [{name}] followed by its keys.")
        if _section(name).array and isinstance(table, dict):
            raise InputError(f"{name}: [{name}] is a single table; write each entry as "
                             f"[[{name}]] followed by its keys (an array of tables).")
        if _section(name).array and not (isinstance(table, list)
                                         and all(isinstance(e, dict) for e in table)):
            raise InputError(f"{name}: {quote(table)} is not an array of tables; write each "
                             f"entry as [[{name}]] followed by its keys.")
    if "shaft" in data and "film" in data:
        raise InputError("film: [film] is given with [shaft]; a flexible rotor needs its "
                         "bearing film solved, so give [bearing] and an oil [lubricant] "
                         "instead of the film coefficients.")
    if "shaft" in data and "bearing" not in data:
        raise InputError("[bearing]: required section is missing with [shaft]; a flexible "
                         "rotor needs a journal bearing whose film is solved, give [bearing] "
                         "and an oil [lubricant].")
    for section in SECTIONS:
        other = section.alternative
        if section.required and section.name not in data:
            raise InputError(f"[{section.name}]: required section is missing; it gives the "
                             f"{section.description}.")
        if other is None:
            continue
        offers = f"{section.offers}, or {_section(other).offers}"
        if section.name not in data and other not in data:
            raise InputError(f"[{section.name}]: required section is missing; give "
                             f"{offers}.")
        if section.name in data and other in data:
            first, second = sorted((section.name, other), key=names.index)
            raise InputError(f"{second}: [{first}] and [{second}] are both given; give "
                             f"{offers}, not both.")
    for section in SECTIONS:
        needs = section.required_with
        if needs is not None and needs in data and section.name not in data:
            raise InputError(f"[{section.name}]: required section is missing with "
                             f"[{needs}]; it gives {section.description}.")
    for section in SECTIONS:
        if section.only_with is None:
            continue
        needs, reason = section.only_with
        if section.name in data and needs not in data:
            raise InputError(f"{section.name}: {section.heading} is given without "
                             f"[{needs}]; {reason}.")


def _check_keys(section: Section, table: dict, label: str) -> None:
    """Keys that the schema does not know, named as ``label.key``."""
    keys = [f.key for f in fields_of(section.name)]
    for key in table:
        if key not in keys:
            raise InputError(f"{label}.{key}: unknown key{_did_you_mean(key, keys)}; "
                             f"the keys of {section.heading} are {', '.join(keys)}.")


_FORM_WHAT = {"film": "coefficients", "lubricant": "viscosity", "shaft": "nodes"}


def _active_form(section: str, table: dict) -> str | None:
    """The alternative form used by a section, or None when it has no alternatives."""
    forms: dict[str, list[str]] = {}
    for f in fields_of(section):
        if f.form is not None:
            forms.setdefault(f.form, []).append(f.key)
    if not forms:
        return None
    used = {form: [k for k in keys if k in table] for form, keys in forms.items()}
    used = {form: keys for form, keys in used.items() if keys}
    media = _MEDIA.get(section)
    if media is not None and len({_medium(section, form) for form in used}) > 1:
        raise _mixed_media(section, table)
    if media is not None and used:     # the forms of the medium in use
        medium = media[_medium(section, next(iter(used)))]
        forms = {form: keys for form, keys in forms.items() if form in medium}
    options = " or ".join(f"{_join(keys)} ({form} form)" for form, keys in forms.items())
    if len(used) > 1:
        found = " and ".join(keys[0] for keys in used.values())
        if len(forms) == 2:
            raise InputError(f"{section}: give either {options}, not both; found {found}.")
        raise InputError(f"{section}: give the keys of one form only, {options}; "
                         f"found {found}.")
    if not used:
        if media is not None:
            options = " or ".join(f"{_article(name)} ({_media_keys(section, name)})"
                                  for name in media)
        raise InputError(f"{section}: no {_FORM_WHAT.get(section, 'values')} given; "
                         f"expected {options}.")
    return next(iter(used))


_MEDIA = {"lubricant": LUBRICANT_MEDIA}
"""Sections whose forms fall into media (oil, gas) that may not be mixed."""


def _medium(section: str, variant: str | None) -> str | None:
    """The medium ("oil", "gas") of a form of a section; None if the section has none."""
    return next((name for name, forms in _MEDIA.get(section, {}).items()
                 if variant in forms), None)


def _media_keys(section: str, medium: str) -> str:
    """'viscosity, iso_vg or kinematic_viscosity': the keys that choose a form of a medium."""
    return _join([next(f.key for f in fields_of(section) if f.form == form and f.required)
                  for form in _MEDIA[section][medium]], "or")


def _form_keys(section: str, table: dict) -> list[str]:
    """The keys of a section's table that belong to a form, in the order written."""
    keys = {f.key for f in fields_of(section) if f.form is not None}
    return [k for k in table if k in keys]


def _medium_of_key(section: str, key: str) -> str | None:
    """The medium a key of a section belongs to, None when it is shared."""
    field = next(f for f in fields_of(section) if f.key == key)
    variants = (field.form,) if field.form is not None else field.only
    media = {_medium(section, v) for v in variants} if variants else {None}
    return media.pop() if len(media) == 1 else None


def _written(section: str, table: dict, key: str) -> str:
    """'gas = "air"'."""
    return f"{key} = {quote(table[key])}"


def _mixed_media(section: str, table: dict) -> InputError:
    """Keys of an oil and a gas together: name the first key that departs from the medium
    of the first form key written."""
    first = _form_keys(section, table)[0]
    medium = _medium_of_key(section, first)
    later = next(k for k in table if _medium_of_key(section, k) not in (None, medium))
    other = _medium_of_key(section, later)
    choices = " or ".join(f"{_article(name)} ({_media_keys(section, name)})"
                          for name in _MEDIA[section])
    return InputError(f"{section}.{later}: a key of {_article(other)}, but "
                      f"{_written(section, table, first)} gives {_article(medium)}; give "
                      f"either {choices}, not both.")


def _type_field(section: str) -> Field | None:
    """The ``type`` field that selects the variant of a section ([bearing])."""
    return next((f for f in fields_of(section) if f.key == "type" and f.choices), None)


def _variant(section: str, table: dict) -> str | None:
    """The variant of a section: its form, or its type; None when it has neither."""
    form = _active_form(section, table)
    if form is not None:
        return form
    field = _type_field(section)
    if field is None:
        return None
    if field.key not in table:
        raise InputError(f"{field.name}: required key is missing; expected {field.noun}, "
                         f"e.g. {field.key} = {quote(field.example)}.")
    return convert(field, table[field.key])


def _not_used(field: Field, variant: str, table: dict) -> InputError:
    """A key that the variant (bearing type, form) of its section does not use."""
    section = field.section
    if _type_field(section) is not None:
        keys = [f.key for f in fields_of(section) if f.used_by(variant) and f.form is None]
        kind = f"{_article(variant)} {section}"
        return InputError(f"{field.name}: not used by {kind}; the keys of {kind} are "
                          f"{_join(keys)}.")
    medium, own = _medium(section, variant), _medium_of_key(section, field.key)
    first = _form_keys(section, table)[0]
    if medium is not None and own is not None and own != medium:
        return InputError(f"{field.name}: a key of {_article(own)}, but "
                          f"{_written(section, table, first)} gives {_article(medium)}; "
                          f"leave {field.key} out, or give {_article(own)} instead "
                          f"({_media_keys(section, own)}).")
    keys = [f.key for f in fields_of(section)
            if f.form == variant or (f.form is None and f.used_by(variant))]
    return InputError(f"{field.name}: not used in the {variant} form "
                      f"({_written(section, table, first)}); the keys of the {variant} form "
                      f"are {_join(keys)}.")


def _out_of_range(field: Field, name: str, raw: Any) -> InputError:
    return InputError(f"{name}: {quote(raw)} is out of range; expected {field.noun} "
                      f"{field.range_text()}.")


def _parse(raw: Any, kind: str, name: str) -> float:
    """:func:`stabkit.units.parse_quantity` for the kinds of :data:`QUANTITY_KINDS`."""
    return parse_quantity(raw, QUANTITY_KINDS[kind], name)


#: The magnitudes [SI] a non-zero value of each kind may have in a design file: wide enough
#: for any machine (a 1 nm film to a 100 m shaft, a 1 ug part to a 10,000 t rotor, a steel's
#: Young's modulus), narrow enough that no computation overflows or underflows on them.
PHYSICAL_RANGE: dict[str, tuple[float, float]] = {
    "length": (1e-9, 100.0), "mass": (1e-9, 1e7), "stiffness": (1e-6, 1e13),
    "damping": (1e-9, 1e9), "speed": (1e-6, 1e7), "frequency": (1e-6, 1e7),
    "dynamic_viscosity": (1e-7, 1e3), "kinematic_viscosity": (1e-9, 1.0),
    "density": (1e-3, 3e4), "pressure": (1e-3, 1e13), "temperature": (1.0, 2000.0),
    "angle": (1e-9, 100.0), "time": (1e-12, 1e6), "power": (1e-9, 1e12),
    "dimensionless": (1e-12, 1e12), "force": (1e-12, 1e10), "rate": (1e-12, 1e9),
    "unbalance": (1e-12, 1e3),
}


def _physical(field: Field, value: float, name: str, raw: Any) -> None:
    """Refuse a value that is not finite or whose magnitude lies outside
    :data:`PHYSICAL_RANGE`, in the field's own unit."""
    lo, hi = PHYSICAL_RANGE.get(field.kind, (0.0, math.inf))
    if math.isfinite(value) and (value == 0 or lo <= abs(value) <= hi):
        return
    unit = field.unit or QUANTITY_KINDS[field.kind].si_unit
    raise InputError(f"{name}: {quote(raw)} is out of range; expected {field.noun} of "
                     f"magnitude {format_quantity(lo, unit)} to {format_quantity(hi, unit)} "
                     f"(or 0 where the field allows it).")


def _quantity(field: Field, raw: Any, name: str, check_range: bool = True) -> float:
    value = _parse(raw, field.kind, name)
    _physical(field, value, name, raw)
    if check_range and not field.contains(value):
        raise _out_of_range(field, name, raw)
    return value


def _table(field: Field, raw: Any) -> np.ndarray:
    """A 2x2 table of quantities; the range applies to its diagonal."""
    if not (isinstance(raw, list) and len(raw) == 2
            and all(isinstance(row, list) and len(row) == 2 for row in raw)):
        raise InputError(f"{field.name}: {quote(raw)} is not a 2x2 table; expected "
                         f"[[xx, xy], [yx, yy]] with {field.noun} in each entry, "
                         f"e.g. {quote(_K_TABLE if field.kind == 'stiffness' else _C_TABLE)}.")
    axes = "xy"
    return np.array([[_quantity(field, raw[i][j], f"{field.name}[{axes[i]}][{axes[j]}]",
                                check_range=(i == j)) for j in range(2)] for i in range(2)])


def _pair(field: Field, raw: Any) -> tuple[float, float]:
    """[low, high] with low < high, each in range."""
    if not (isinstance(raw, list) and len(raw) == 2):
        raise InputError(f"{field.name}: {quote(raw)} is not a pair; expected [low, high], "
                         f"e.g. {quote(field.default or field.example)}.")
    low, high = (_quantity(field, v, f"{field.name}[{i}]") for i, v in enumerate(raw))
    if not low < high:
        raise InputError(f"{field.name}: {quote(raw)} is not increasing; expected "
                         f"[low, high] with low < high, e.g. {quote(field.default or field.example)}.")
    return low, high


def _list(field: Field, raw: Any) -> tuple[float, ...]:
    """[a, b, ...], at least one value, each in range."""
    if not isinstance(raw, list):
        raise InputError(f"{field.name}: {quote(raw)} is not a list; expected [a, b, ...] "
                         f"with {field.noun} in each entry, e.g. {quote(field.example)}.")
    if not raw:
        raise InputError(f"{field.name}: [] is empty; expected at least one value, "
                         f"e.g. {quote(field.example)}.")
    return tuple(_quantity(field, v, f"{field.name}[{i}]") for i, v in enumerate(raw))


def _not_a_choice(field: Field, name: str, raw: Any) -> InputError:
    if all(isinstance(c, str) for c in field.choices):
        hint = _did_you_mean(raw, list(field.choices)) if isinstance(raw, str) else ""
    else:   # numbers: the nearest on a log scale
        near = min(field.choices, key=lambda c: abs(math.log(c / raw))) if raw > 0 else None
        hint = "" if near is None else f" (did you mean {near}?)"
    return InputError(f"{name}: {quote(raw)} is not one of the allowed values{hint}; "
                      f"expected {field.noun}.")


def _integer(field: Field, raw: Any, name: str | None = None) -> int:
    name = name or field.name
    if not isinstance(raw, int) or isinstance(raw, bool):
        wanted = field.noun if field.choices else f"an integer {field.range_text()}".rstrip()
        raise InputError(f"{name}: {quote(raw)} is not an integer; expected {wanted}.")
    if field.choices and raw not in field.choices:
        raise _not_a_choice(field, name, raw)
    if not field.contains(raw):
        raise _out_of_range(field, name, raw)
    return raw


def _integer_pair(field: Field, raw: Any) -> tuple[int, int]:
    if not (isinstance(raw, list) and len(raw) == 2):
        each = f"an integer {field.range_text()}".rstrip()
        raise InputError(f"{field.name}: {quote(raw)} is not a pair of integers; expected "
                         f"[a, b] with each {each}, e.g. {quote(field.example)}.")
    return tuple(_integer(field, v, f"{field.name}[{i}]") for i, v in enumerate(raw))


def _choice(field: Field, raw: Any) -> str:
    if not isinstance(raw, str):
        raise InputError(f"{field.name}: {quote(raw)} is not text; expected {field.noun}.")
    if raw not in field.choices:
        raise _not_a_choice(field, field.name, raw)
    return raw


def _string(field: Field, raw: Any) -> str:
    if not isinstance(raw, str):
        raise InputError(f"{field.name}: {quote(raw)} is not text; expected a quoted "
                         f"string, e.g. {field.key} = {quote(field.example or 'text')}.")
    if field.required and not raw.strip():
        raise InputError(f"{field.name}: {quote(raw)} is empty; expected a quoted string, "
                         f"e.g. {field.key} = {quote(field.example)}.")
    return raw


def _severity(field: Field, raw: Any) -> str:
    if raw not in SEVERITIES:
        raise InputError(f"{field.name}: {quote(raw)} is not a severity; expected "
                         f"{field.noun}.")
    return raw


def convert(field: Field, raw: Any) -> Any:
    """A TOML value checked against its field and converted to SI."""
    if field.kind == "string":
        return _string(field, raw)
    if field.kind == "integer":
        return _integer_pair(field, raw) if field.shape == INTEGER_PAIR else _integer(field, raw)
    if field.kind == "severity":
        return _severity(field, raw)
    if field.kind == "choice":
        return _choice(field, raw)
    if field.shape == PAIR:
        return _pair(field, raw)
    if field.shape == LIST:
        return _list(field, raw)
    if field.shape == MATRIX or (field.shape == SCALAR_OR_MATRIX and isinstance(raw, list)):
        return _table(field, raw)
    value = _quantity(field, raw, field.name)
    return value * np.eye(2) if field.shape == SCALAR_OR_MATRIX else value


def field_values(data: dict) -> tuple[dict[str, Any], dict[str, str | None]]:
    """All fields by "section.key", converted, left-out keys taking their default or None,
    and for an array section the list of its entries, each a dict by key; and the variant
    (form or type) of each section, None when it has none or is absent."""
    values: dict[str, Any] = {}
    variants: dict[str, str | None] = {}
    for section in SECTIONS:
        table = data.get(section.name)
        if section.by_field:
            continue
        if section.array:
            values[section.name] = [_table_values(section, entry, data,
                                                  f"{section.name}[{i}]")[0]
                                    for i, entry in enumerate(table or [], start=1)]
            variants[section.name] = None
            continue
        own, variants[section.name] = _table_values(section, table, data, section.name)
        values.update({f"{section.name}.{key}": value for key, value in own.items()})
    for field in SCHEMA:
        if field.required_when is None or values[field.name] is not None:
            continue
        section, forms, words = field.required_when
        excluded = field.not_with is not None and field.not_with[0] in data
        if field.section in data and variants[section] in forms and not excluded:
            raise InputError(f"{field.name}: required key is missing with {words}; expected "
                             f"{field.noun}, e.g. {field.key} = {quote(field.example)}.")
    return values, variants


def _table_values(section: Section, table: dict | None, data: dict, label: str
                  ) -> tuple[dict[str, Any], str | None]:
    """The fields of one table of a section (None when absent) by key, converted, left-out
    keys taking their default or None; and the table's variant. Messages name the table
    as ``label`` ("disk[2]" for an entry of an array)."""
    values: dict[str, Any] = {}
    if table is not None:
        _check_keys(section, table, label)
    variant = None if table is None else _variant(section.name, table)
    for field in fields_of(section.name):
        key = field.key
        if label != section.name:
            field = replace(field, section=label)
        if field.form is not None and field.form != variant:
            continue
        if field.not_with is not None and field.not_with[0] in data:
            if table is not None and key in table:
                raise InputError(f"{field.name}: not used with [{field.not_with[0]}]; "
                                 f"{field.not_with[1]}.")
            values[key] = None
            continue
        if field.with_section is not None and field.with_section not in data:
            if table is not None and key in table:
                raise InputError(f"{field.name}: only used with [{field.with_section}]; "
                                 f"leave {key} out, or give [{field.with_section}].")
            values[key] = None if field.default is None else convert(field, field.default)
            continue
        if table is not None and not field.used_by(variant):
            if key in table:
                raise _not_used(field, variant, table)
            values[key] = None
            continue
        default = field.default_for(variant)
        if table is not None and key in table:
            values[key] = convert(field, table[key])
        elif table is not None and field.is_required(variant):
            where = (f" with [{field.with_section}]" if field.with_section
                     else "" if field.required else _for(section.name, variant))
            raise InputError(f"{field.name}: required key is missing{where}"
                             f"; expected {field.noun}, e.g. {key} = "
                             f"{quote(field.example)}.")
        elif default is not None and field.used_by(variant):
            values[key] = convert(field, default)
        else:
            values[key] = None
    return values, variant


def _for(section: str, variant: str) -> str:
    """' for a three_lobe bearing', ' in the kinematic form'."""
    if _type_field(section) is not None:
        return f" for {_article(variant)} {section}"
    return f" in the {variant} form"



def raw_value(data: dict, name: str) -> Any:
    """The value of "section.key" as written in the file."""
    section, key = name.split(".")
    return data[section][key]



DISTRIBUTIONS = ("uniform", "log-uniform", "normal")
"""The distributions of ``[tolerance]``: uniform (``tol``, ``low`` and ``high``),
log-uniform (``factor``) and normal truncated at the field's allowed range (``sigma``)."""

_NUM = r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_SYMMETRIC = re.compile(rf"^\s*(?:\+/-|\+-|±)\s*({_NUM})\s*(.*?)\s*$")
_ASYMMETRIC = re.compile(rf"^\s*\+\s*({_NUM})\s*/\s*-\s*({_NUM})\s*(.*?)\s*$")
_NUMBER_UNIT = re.compile(rf"^\s*([+-]?{_NUM})\s*(.*?)\s*$")


def tolerable(field: Field) -> bool:
    """Whether a field can be given a distribution in ``[tolerance]``: a single physical
    value (a quantity of :data:`QUANTITY_KINDS`, a scalar, or the scalar form of a 2x2
    table) of a section whose :attr:`Section.tolerable` is set."""
    return (_section(field.section).tolerable and field.kind in QUANTITY_KINDS
            and field.shape in (SCALAR, SCALAR_OR_MATRIX))


def display_unit(field: Field) -> str:
    """The unit in which a field is documented and shown ("um" for bearing.clearance):
    :attr:`Field.unit`, else that of its example, else its SI unit; "" for a number."""
    if field.unit:
        return field.unit
    if isinstance(field.example, str):
        match = _NUMBER_UNIT.match(field.example)
        if match:
            return match.group(2)
    return QUANTITY_KINDS[field.kind].si_unit


def _tolerable_sections() -> str:
    return _join([s.heading for s in SECTIONS if s.tolerable], "or")


def _tolerance_field(section: str, key: str, data: dict) -> Field:
    """The field that ``tolerance.section.key`` names, checked to be tolerable."""
    name = f"tolerance.{section}"
    names = [s.name for s in SECTIONS if s.tolerable]
    fields = [f for f in SCHEMA if tolerable(f)]
    if section not in [s.name for s in SECTIONS] or _section(section).by_field:
        same_key = [f.name for f in fields if f.key == section]
        hint = (f" (did you mean {same_key[0]}?)" if same_key
                else _did_you_mean(section, names, "[{}]"))
        raise InputError(f"{name}: unknown section{hint}; name a field as section.key, "
                         f"e.g. bearing.clearance = {{ tol = \"+/-2 um\" }}.")
    keys = [f.key for f in fields_of(section)]
    if key not in keys:
        raise InputError(f"{name}.{key}: unknown key of [{section}]"
                         f"{_did_you_mean(key, keys)}; the keys of [{section}] are "
                         f"{', '.join(keys)}.")
    field = next(f for f in fields_of(section) if f.key == key)
    if not tolerable(field):
        if not _section(section).tolerable:
            what = f"a key of {_section(section).heading}"
        elif field.kind not in QUANTITY_KINDS:
            what = {"choice": "a choice of text", "string": "text", "integer": "an integer",
                    "severity": "a severity"}[field.kind]
        else:
            what = _article(field.shape)
        raise InputError(f"{name}.{key}: {field.name} is {what}; only numbers can be "
                         f"toleranced, single physical values of "
                         f"{_tolerable_sections()}.")
    if isinstance(data.get(section, {}).get(key), list):
        raise InputError(f"{name}.{key}: {field.name} is given as a 2x2 table; only a "
                         f"single value can be toleranced, give {field.name} as one value "
                         f"(s for s times the identity).")
    return field


def _difference(number: str, unit: str, field: Field, name: str) -> float:
    """The SI size of an interval written as a number and a unit of the field's kind (a
    temperature interval in degC is one in K)."""
    text = f"{number} {unit}".strip()
    zero = f"0 {unit}".strip()
    return _parse(text, field.kind, name) - _parse(zero, field.kind, name)


def _band(field: Field, raw: Any, nominal: float, name: str) -> tuple[float, float, str]:
    """(low, high) of a ``tol`` entry [SI] and the unit it was written in."""
    example = f'expected "+/-2 {display_unit(field)}" or "+1/-3 {display_unit(field)}"'
    text = raw if isinstance(raw, str) else ""
    symmetric, asymmetric = _SYMMETRIC.match(text), _ASYMMETRIC.match(text)
    if symmetric:
        unit = symmetric.group(2)
        plus = minus = _difference(symmetric.group(1), unit, field, name)
    elif asymmetric:
        unit = asymmetric.group(3)
        plus = _difference(asymmetric.group(1), unit, field, name)
        minus = _difference(asymmetric.group(2), unit, field, name)
    else:
        raise InputError(f"{name}: {quote(raw)} is not a tolerance; {example} (a band "
                         f"about the nominal value).")
    if not plus + minus > 0:
        raise InputError(f"{name}: {quote(raw)} is an empty band; {example}, with a "
                         f"tolerance > 0.")
    return nominal - minus, nominal + plus, unit


def _check_band(field: Field, raw: Any, low: float, high: float, unit: str,
                name: str) -> None:
    """Refuse a uniform or log-uniform band that leaves the field's allowed range or the
    magnitudes of :data:`PHYSICAL_RANGE`."""
    if not (field.contains(low) and field.contains(high)):
        raise InputError(f"{name}: {quote(raw)} spans {format_quantity(low, unit)} to "
                         f"{format_quantity(high, unit)}, outside the range of "
                         f"{field.name}; expected a band {field.range_text()}.")
    for end in (low, high):
        _physical(field, end, name, raw)


def _distribution(field: Field, entry: Any, nominal: float, name: str
                  ) -> tuple[str, float, float, float | None]:
    """(distribution, low, high, sigma) [SI] of one ``[tolerance]`` entry."""
    own = fields_of("tolerance")
    keys = [f.key for f in own]
    forms = _join([" and ".join(f.key for f in own if f.form == form)
                   for form in dict.fromkeys(f.form for f in own)], "or")
    example = f'e.g. {field.key} = {{ tol = "+/-2 {display_unit(field)}" }}'
    if not isinstance(entry, dict):
        raise InputError(f"{name}: {quote(entry)} is not a distribution; expected a table "
                         f"with {forms}, {example}.")
    for key in entry:
        if key not in keys:
            raise InputError(f"{name}.{key}: unknown key{_did_you_mean(key, keys)}; a "
                             f"distribution has {forms}.")
    used = list(dict.fromkeys(f.form for f in own if f.key in entry))
    if len(used) != 1:
        found = f"; found {_join(list(entry))}" if entry else ""
        raise InputError(f"{name}: give one distribution, {forms}{found}.")
    form = used[0]
    missing = [f.key for f in own if f.form == form and f.key not in entry]
    if missing:
        raise InputError(f"{name}.{missing[0]}: required key is missing with "
                         f"{_join(list(entry))}; a uniform distribution from low to high "
                         f"needs both, each {field.noun}.")
    if form == "tol":
        low, high, unit = _band(field, entry["tol"], nominal, f"{name}.tol")
        _check_band(field, entry["tol"], low, high, unit, f"{name}.tol")
        return "uniform", low, high, None
    if form == "range":
        low, high = (_quantity(field, entry[k], f"{name}.{k}") for k in ("low", "high"))
        if not low < high:
            raise InputError(f"{name}.high: {quote(entry['high'])} is not above low = "
                             f"{quote(entry['low'])}; expected low < high.")
        return "uniform", low, high, None
    if form == "factor":
        factor = next(f for f in own if f.key == "factor")
        a, b = convert(replace(factor, section=name), entry["factor"])
        if not nominal > 0:
            raise InputError(f"{name}.factor: {field.name} = "
                             f"{format_quantity(nominal, display_unit(field))} is not "
                             f"positive; a factor multiplies a positive nominal value, give "
                             f"tol, sigma or low and high instead.")
        _check_band(field, entry["factor"], a * nominal, b * nominal, display_unit(field),
                    f"{name}.factor")
        return "log-uniform", a * nominal, b * nominal, None
    raw = entry["sigma"]
    match = _NUMBER_UNIT.match(raw) if isinstance(raw, str) else None
    sigma = (_parse(raw, field.kind, f"{name}.sigma") if match is None else
             _difference(match.group(1), match.group(2), field, f"{name}.sigma"))
    if not sigma > 0:
        raise InputError(f"{name}.sigma: {quote(raw)} is not positive; expected a standard "
                         f"deviation > 0.")
    low = -math.inf if field.minimum is None else field.minimum
    high = math.inf if field.maximum is None else field.maximum
    return "normal", low, high, sigma


def tolerance_values(data: dict, values: dict[str, Any]
                     ) -> list[tuple[str, str, float, float, float, float | None]]:
    """The distributions of ``[tolerance]``, section by section in the order each first
    appears (TOML gathers the dotted keys of a section), in the order written within it.

    Parameters
    ----------
    data : dict
        The design file's TOML table.
    values : dict
        The converted fields of :func:`field_values` (the nominal values).

    Returns
    -------
    list of (str, str, float, float, float, float or None)
        (field "section.key", distribution of :data:`DISTRIBUTIONS`, nominal, low, high,
        sigma) in SI units: the band of a uniform or log-uniform distribution, or the
        truncation bounds (infinite without a bound) and standard deviation of a normal.
    """
    entries = []
    for section, table in data.get("tolerance", {}).items():
        if not isinstance(table, dict):
            raise InputError(f"tolerance.{section}: {quote(table)} is not a field; name a "
                             f"field as section.key, e.g. bearing.clearance = "
                             f'{{ tol = "+/-2 um" }}.')
        for key, entry in table.items():
            field = _tolerance_field(section, key, data)
            value = values.get(field.name)
            if value is None:
                raise InputError(f"tolerance.{field.name}: the design has no {field.name} "
                                 f"(its [{section}] is absent or does not use the key); "
                                 f"give it, or leave the tolerance out.")
            nominal = float(np.asarray(value).flat[0])
            dist, low, high, sigma = _distribution(field, entry, nominal,
                                                   f"tolerance.{field.name}")
            entries.append((field.name, dist, nominal, low, high, sigma))
    return entries
