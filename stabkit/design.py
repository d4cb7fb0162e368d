"""The design file read into a :class:`Design`: value objects in SI units, nothing solved.

A design file is TOML with the sections and keys of :mod:`stabkit.schema`, which checks
every field and converts it to SI. This module checks what relates several fields (a
clearance below 0.05 D, the nodes of a shaft, the revolutions within the duration) and
builds the value objects: the bore (:class:`~stabkit.film.geometry.BearingGeometry`) and
lubricant (:class:`~stabkit.fluids.Oil` or :class:`~stabkit.fluids.Gas`) of a
``[bearing]`` in a :class:`BearingSpec`, or the film coefficients of ``[film]``; the point
mass of ``[rotor]``, or the flexible rotor (:class:`~stabkit.fe.FERotor`) of ``[shaft]`` and
its ``[[disk]]`` entries with their unbalances and static force; the bush, the support, the
operating point, the rules, the analysis settings and the distributions of ``[tolerance]``
(:class:`Tolerance`). :meth:`Design.varied` gives the design of one sample of them, read
again through the same checks, and :meth:`Design.toml` its design file.

Reading a design solves nothing: the oil or gas film of a ``[bearing]``, its static
equilibrium under ``operating.load`` (or, with ``[shaft]``, under the rotor's mean bearing
load, half its static force), the systems and the analyses are those of a
:class:`stabkit.study.Study` of the design.

Every mistake is answered with one :class:`~stabkit.errors.InputError` whose message is a
single sentence naming the field as ``section.key``.
"""

from __future__ import annotations

import copy
import math
import numbers
import os
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .errors import InputError
from .fe import Disk, FERotor, Material, Shaft, Unbalance
from .film.coefficients import FilmCoefficients
from .film.geometry import BearingGeometry
from .fluids import Gas, Oil
from .limits import check_film_grid
from .schema import (GASES, GROOVED_TYPES, LIMIT_NAMES, LOBED_TYPES, RULE_NAMES, SCHEMA,
                     check_sections, display_unit, field_values, fields_of, raw_value,
                     tolerable, tolerance_values)
from .tomlfile import dumps
from .units import format_quantity, quote

__all__ = ["BearingSpec", "Design", "NonlinearCheckSettings", "Tolerance", "load_design",
           "parse_design"]

_LOBES = {"elliptical": 2, "three_lobe": 3, "four_lobe": 4, "offset_halves": 2}


@dataclass(frozen=True)
class BearingSpec:
    """The journal bearing of ``[bearing]`` and ``[lubricant]``, as written: nothing solved.

    Parameters
    ----------
    type : str
        ``bearing.type`` as written in the file ("two_axial_groove").
    geometry : BearingGeometry
        The bore.
    fluid : Oil or Gas
        The lubricant at its film temperature.
    grid : (int, int) or None
        Finite-volume cells (around the circumference, over half the length) of
        ``bearing.grid``; None for the default grid of
        :class:`~stabkit.bearing.JournalBearing`.
    ambient_pressure : float or None
        Ambient pressure p_a around a gas bearing [Pa]; None for an oil.

    Examples
    --------
    The bearing of a design file as values: bore, lubricant and grid, solved later by the
    study:

    >>> from stabkit.examples import bundled_example
    >>> spec = load_design(bundled_example("spindle")).bearing
    >>> spec.type, spec.fluid.name, spec.is_gas
    ('wave', 'air', True)
    """

    type: str
    geometry: BearingGeometry
    fluid: Oil | Gas
    grid: tuple[int, int] | None = None
    ambient_pressure: float | None = None

    @property
    def is_gas(self) -> bool:
        """True for a gas film."""
        return isinstance(self.fluid, Gas)

    def to_dict(self) -> dict:
        """Plain-Python form (SI): bore, lobes, grooves, lubricant and grid (None for the
        default). The lubricant of an oil has its density; that of a gas its film
        temperature (None for a constant viscosity) and the ambient pressure."""
        g, fluid = self.geometry, self.fluid
        if self.is_gas:
            lubricant = {"name": fluid.name, "gas": True, "viscosity": fluid.viscosity,
                         "temperature": (None if fluid.sutherland_constant is None
                                         else fluid.temperature),
                         "ambient_pressure": self.ambient_pressure}
        else:
            lubricant = {"name": fluid.name, "gas": False, "viscosity": fluid.viscosity,
                         "density": fluid.density}
        return {
            "type": self.type, "name": g.name, "length": g.length, "diameter": g.diameter,
            "clearance": g.clearance,
            "lobes": [{"start": lb.start, "end": lb.end, "preload": lb.preload,
                       "offset": lb.offset, "wave_amplitude": lb.wave_amplitude * g.clearance,
                       "waves": int(lb.waves), "wave_phase": lb.wave_phase}
                      for lb in g.lobes],
            "grooves": [{"center": gr.center, "width": gr.width, "pressure": gr.pressure}
                        for gr in g.grooves],
            "lubricant": lubricant,
            "grid": None if self.grid is None else [int(n) for n in self.grid],
        }


@dataclass(frozen=True)
class NonlinearCheckSettings:
    """The runs of ``[nonlinear_check]``.

    Parameters
    ----------
    speeds : tuple of float
        Shaft speeds of the runs [rad/s].
    duration : float
        Time integrated at each speed from the static equilibrium [s].
    revolutions : int
        Revolutions at the end of each run that make the orbit and the full spectrum.
    node : int
        Node whose orbit is shown (from 0).
    grid : (int, int) or None
        Film grid of the transient (cells around the circumference, over half the length);
        None for the transient's own, :data:`stabkit.fe_films.TRANSIENT_GRID`.
    """

    speeds: tuple[float, ...]
    duration: float
    revolutions: int
    node: int
    grid: tuple[int, int] | None = None

    def to_dict(self) -> dict:
        """Plain-Python form (SI units), the node numbered from 1 as in the design file."""
        return {"speeds": list(self.speeds), "duration": self.duration,
                "revolutions": self.revolutions, "node": self.node + 1,
                "grid": None if self.grid is None else list(self.grid)}



@dataclass(frozen=True)
class Tolerance:
    """The distribution of one field in ``[tolerance]``, in SI units.

    Parameters
    ----------
    field : str
        The toleranced field, "section.key" ("bearing.clearance").
    distribution : str
        "uniform" on [low, high], "log-uniform" on [low, high] (uniform in log x), or
        "normal" with mean ``nominal`` and standard deviation ``sigma`` truncated to
        [low, high] (of :data:`stabkit.schema.DISTRIBUTIONS`).
    nominal : float
        The field's value in the design [SI].
    low, high : float
        The band of a uniform or log-uniform distribution, the truncation bounds of a
        normal one (-inf or inf on a side without a bound) [SI].
    sigma : float or None
        Standard deviation of a normal distribution [SI]; None for the others.
    unit : str
        The unit the field is shown in ("um"; "" for a plain number).

    Examples
    --------
    >>> from stabkit.examples import bundled_example
    >>> text = bundled_example("spindle").read_text()
    >>> design = parse_design(text + '[tolerance]\\nbearing.clearance = { tol = "+/-2 um" }')
    >>> t = design.tolerances[0]
    >>> t.field, t.distribution, round(t.low * 1e6, 9), round(t.high * 1e6, 9), t.unit
    ('bearing.clearance', 'uniform', 8.0, 12.0, 'um')
    """

    field: str
    distribution: str
    nominal: float
    low: float
    high: float
    sigma: float | None = None
    unit: str = ""

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for strict JSON: an infinite bound is None."""
        def bound(x: float) -> float | None:
            return x if math.isfinite(x) else None

        return {"field": self.field, "distribution": self.distribution,
                "nominal": self.nominal, "low": bound(self.low), "high": bound(self.high),
                "sigma": self.sigma, "unit": self.unit}


@dataclass(frozen=True, eq=False)
class Design:
    """A validated design, in SI units: what :func:`parse_design` reads, or what one builds
    in Python from the same value objects; a :class:`stabkit.study.Study` computes from it.

    Parameters
    ----------
    name, description : str
        Name and free text of the design.
    rotor_mass : float
        Total rotor mass [kg]; with ``[shaft]`` the mass of the FE rotor (shaft and disks).
    bearings : int
        Number of identical bearings sharing the rotor mass equally (2 with ``[shaft]``).
    speed : float
        Rotational speed [rad/s].
    whirl_ratio : float or None
        Whirl frequency / speed at which the film coefficients are evaluated [-].
    film : FilmCoefficients or None
        Film coefficients of one bearing given in ``[film]``, at ``speed`` and
        ``whirl_ratio * speed``; None with a ``[bearing]``, whose film a study solves.
    bush_mass : float or None
        Mass of the floating bush [kg]; None for a rigid support.
    support_stiffness : numpy.ndarray or None
        2x2 support stiffness [N/m]; None for a rigid support.
    support_damping : numpy.ndarray or None
        2x2 support damping [N s/m]; None for a rigid support.
    map_K_e, map_C_e : tuple of float
        (low, high) of the log-spaced axes of the iso-damping map [-].
    map_points : int
        Number of map points per axis.
    rules : dict of str to str
        Severity overrides, rule name -> "fail", "advice" or "off".
    rule_limits : dict
        Limits of the rules (:data:`LIMIT_NAMES` -> value), the seed paper's by default.
    source : str
        Where the design was read from (a path or "<string>").
    bearing : BearingSpec or None
        The bearing of ``[bearing]`` and ``[lubricant]``; None when the coefficients are
        given in ``[film]``.
    load : float or None
        Static load on one bearing [N] (with ``[bearing]``); with ``[shaft]`` the mean
        bearing load, half the total static force; None for a gas film evaluated with the
        journal centred.
    load_angle : float
        Direction of the load on the journal from +x towards +y [rad]; the load vector is
        ``load * (cos(load_angle), sin(load_angle))``.
    load_field : str
        Where the load comes from, as messages name it: "operating.load", or "shaft" for
        the mean bearing load of a flexible rotor.
    load_text : str or None
        The load as messages show it: as written in the file (quoted), or in words for a
        flexible rotor; None shows it in newtons.
    speed_range : (float, float) or None
        Speeds in which to look for the threshold [rad/s] (``operating.speed_range``).
    operating_range : (float, float) or None
        Speeds the rotor runs at [rad/s] (``operating.operating_range``), for a robust
        support design.
    fe_rotor : FERotor or None
        The flexible rotor of ``[shaft]`` and ``[[disk]]``; None for a point mass.
    bearing_nodes : (int, int) or None
        Nodes of the two bearings (from 0), both ``bearing``; None without ``[shaft]``.
    unbalance : tuple of Unbalance
        Unbalances of the disks [kg m] at their nodes (from 0).
    static_force : numpy.ndarray or None
        Static force vector of the FE rotor (n_dof,) [N, N m], read-only: the weight of
        shaft and disks and the disk forces, along -y; None without ``[shaft]``.
    nonlinear : NonlinearCheckSettings or None
        The runs of ``[nonlinear_check]``; None when it is not asked for.
    tolerances : tuple of Tolerance
        The distributions of ``[tolerance]``, section by section as TOML gathers its
        dotted keys, in the order written within each; empty without one.
    file_table : dict or None
        The design file's TOML table as read, from which :meth:`varied` and :meth:`toml`
        work; None for a design built in Python. A design changed with
        :func:`dataclasses.replace` keeps the table of its file.

    Examples
    --------
    Values in SI: the bundled spindle's speed in rad/s, shown in rpm:

    >>> from stabkit.examples import bundled_example
    >>> round(load_design(bundled_example("spindle")).speed * 30 / np.pi)
    500000
    """

    name: str
    description: str
    rotor_mass: float
    bearings: int
    speed: float
    whirl_ratio: float | None
    film: FilmCoefficients | None
    bush_mass: float | None
    support_stiffness: np.ndarray | None
    support_damping: np.ndarray | None
    map_K_e: tuple[float, float]
    map_C_e: tuple[float, float]
    map_points: int
    rules: dict[str, str]
    source: str
    rule_limits: dict = field(default_factory=dict)
    bearing: BearingSpec | None = None
    load: float | None = None
    load_angle: float = -0.5 * math.pi
    load_field: str = "operating.load"
    load_text: str | None = None
    speed_range: tuple[float, float] | None = None
    operating_range: tuple[float, float] | None = None
    fe_rotor: FERotor | None = None
    bearing_nodes: tuple[int, int] | None = None
    unbalance: tuple[Unbalance, ...] = ()
    static_force: np.ndarray | None = None
    nonlinear: NonlinearCheckSettings | None = None
    tolerances: tuple[Tolerance, ...] = ()
    file_table: dict | None = field(default=None, repr=False)

    @property
    def mass_per_bearing(self) -> float:
        """Rotor mass carried by one bearing, m = rotor_mass / bearings [kg]."""
        return self.rotor_mass / self.bearings

    @property
    def rigid_support(self) -> bool:
        """True when the bearing is held rigidly (no [bush] and [support])."""
        return self.bush_mass is None

    @property
    def load_vector(self) -> np.ndarray | None:
        """Load on the journal (W_x, W_y) [N]; None without a [bearing]."""
        if self.load is None:
            return None
        return self.load * np.array([math.cos(self.load_angle), math.sin(self.load_angle)])

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON output: the design as read (the film of a
        ``[bearing]`` and its equilibrium are in :meth:`stabkit.study.StudyResult.to_dict`)."""
        def table(a: np.ndarray | None) -> list | None:
            return None if a is None else a.tolist()

        return {
            "name": self.name, "description": self.description,
            "rotor_mass": self.rotor_mass, "bearings": self.bearings, "speed": self.speed,
            "whirl_ratio": self.whirl_ratio,
            "film": None if self.film is None else self.film.to_dict(),
            "bush_mass": self.bush_mass, "support_stiffness": table(self.support_stiffness),
            "support_damping": table(self.support_damping), "map_K_e": list(self.map_K_e),
            "map_C_e": list(self.map_C_e), "map_points": self.map_points,
            "rules": dict(self.rules), "rule_limits": {
                k: list(v) if isinstance(v, tuple) else v for k, v in self.rule_limits.items()},
            "source": self.source,
            "bearing": None if self.bearing is None else self.bearing.to_dict(),
            "load": self.load, "load_angle": self.load_angle,
            "shaft": None if self.fe_rotor is None else self._shaft_dict(),
            "nonlinear_check": None if self.nonlinear is None else self.nonlinear.to_dict(),
        }

    def varied(self, values: Mapping[str, float]) -> Design:
        """The design with some fields set to other values: one sample of a tolerance
        study.

        The design file's table with the values written in (as SI numbers) is read again
        through every check of a design file, so that a sample the design cannot hold is
        an :class:`~stabkit.errors.InputError` naming its field. The sample has no
        ``[tolerance]``: its :attr:`tolerances` are empty.

        Parameters
        ----------
        values : mapping of str to float
            New values by field, "section.key" -> value [SI]; each a field that
            ``[tolerance]`` could name (:func:`stabkit.schema.tolerable`), which the
            design holds.

        Returns
        -------
        Design
            The varied design, with the same :attr:`source`.

        Raises
        ------
        InputError
            For a field that cannot be varied or that the design does not hold, a value
            that is not a finite number, and a value the design cannot hold (out of the
            field's range, or against another field: a clearance of 0.05 D or more).
        ValueError
            For a design built in Python, which has no design file to vary.

        Examples
        --------
        >>> from stabkit.examples import bundled_example
        >>> design = load_design(bundled_example("spindle"))
        >>> design.varied({"bearing.clearance": 9.5e-6}).bearing.geometry.clearance
        9.5e-06
        """
        return _varied(self._table(), values, self.source)

    def toml(self) -> str:
        """The design file of the design: TOML that :func:`parse_design` reads back to
        the same design, with every field equal (its values as written, unit strings or
        SI numbers).

        Raises
        ------
        ValueError
            For a design built in Python, which has no design file.

        Examples
        --------
        >>> from stabkit.examples import bundled_example
        >>> sample = load_design(bundled_example("spindle")).varied({"rotor.mass": 0.0068})
        >>> parse_design(sample.toml()).rotor_mass
        0.0068
        """
        return dumps(self._table())

    def _table(self) -> dict:
        """A copy of the design file's table."""
        if self.file_table is None:
            raise ValueError("the design was built in Python and has no design file; "
                             "varied() and toml() need a design read by parse_design.")
        return copy.deepcopy(self.file_table)

    def _shaft_dict(self) -> dict:
        """Plain-Python form (SI) of the flexible rotor, nodes numbered from 1 as in the
        design file."""
        shaft = self.fe_rotor.shaft
        material = shaft.material[0]
        return {
            "nodes": shaft.nodes.tolist(), "diameter": float(shaft.outer_diameter[0]),
            "inner_diameter": float(shaft.inner_diameter[0]),
            "material": {"youngs_modulus": material.youngs_modulus,
                         "density": material.density,
                         "poisson_ratio": material.poisson_ratio},
            "alpha": self.fe_rotor.alpha, "beta": self.fe_rotor.beta,
            "bearing_nodes": [j + 1 for j in self.bearing_nodes],
            "disks": [{"node": d.node + 1, "mass": d.mass, "polar_inertia": d.polar_inertia,
                       "diametral_inertia": d.diametral_inertia} for d in self.fe_rotor.disks],
            "unbalance": [{"node": u.node + 1, "magnitude": u.magnitude, "phase": u.phase}
                          for u in self.unbalance],
            "static_force": self.static_force.tolist(),
        }



def _film(values: dict[str, Any], speed: float, whirl_ratio: float | None) -> FilmCoefficients:
    whirl_freq = None if whirl_ratio is None else whirl_ratio * speed
    if values.get("film.K") is not None:
        for key, unit, scale in (("K", "N/um", 1e-6), ("C", "N s/m", 1.0)):
            table = np.asarray(values[f"film.{key}"], dtype=float)
            mean = 0.5 * (table[0, 0] + table[1, 1])
            if not mean > 0:
                raise InputError(f"film.{key}: the mean of the direct terms, ({key}[0][0] + "
                                 f"{key}[1][1])/2 = {mean * scale:.4g} {unit}, must be > 0; "
                                 f"it scales the rules' groups (the film's "
                                 f"{'k_ii' if key == 'K' else 'c_ii'}).")
        return FilmCoefficients(values["film.K"], values["film.C"], speed=speed,
                                whirl_freq=whirl_freq)
    return FilmCoefficients.isotropic(values["film.k_direct"], values["film.k_cross"],
                                      values["film.c_direct"], values["film.c_cross"],
                                      speed=speed, whirl_freq=whirl_freq)


def _read_only(a: np.ndarray | None) -> np.ndarray | None:
    if a is not None:
        a.setflags(write=False)
    return a

def _fluid(form: str, values: dict[str, Any], data: dict) -> Oil | Gas:
    """The lubricant of [lubricant], in any of its forms: an oil or a gas."""
    if form == "gas":
        name = values["lubricant.gas"]
        return GASES[name](values["lubricant.temperature"])
    if form == "gas_viscosity":
        return Gas.from_viscosity(values["lubricant.gas_viscosity"])
    density = values["lubricant.density"]
    if form == "dynamic":
        return Oil(values["lubricant.viscosity"], density)
    if form == "kinematic":
        return _oil_of_density(lambda: Oil.from_kinematic(
            values["lubricant.kinematic_viscosity"], density), data)
    grade, temperature = values["lubricant.iso_vg"], values["lubricant.temperature"]
    nu_100 = values["lubricant.viscosity_100C"]
    at_40 = abs(temperature - (40.0 + 273.15)) < 1e-9
    if not at_40 and nu_100 is None:
        raise InputError(f"lubricant.viscosity_100C: required key is missing at temperature "
                         f"= {quote(data['lubricant']['temperature'])}; ISO VG {grade} away "
                         f"from 40 degC needs its kinematic viscosity at 100 degC from the "
                         f'data sheet, e.g. viscosity_100C = "5.4 cSt".')
    if nu_100 is not None and not nu_100 < grade * 1e-6:
        raise InputError(f"lubricant.viscosity_100C: "
                         f"{quote(raw_value(data, 'lubricant.viscosity_100C'))} is not below the "
                         f"{grade} cSt at 40 degC of ISO VG {grade}; expected the kinematic "
                         f"viscosity at 100 degC, which is smaller.")
    return _oil_of_density(lambda: Oil.iso_vg(grade, temperature, density, nu_100), data)


def _oil_of_density(make: Callable[[], Oil], data: dict) -> Oil:
    """An oil whose dynamic viscosity is its kinematic viscosity (at its temperature) times
    lubricant.density: an out-of-range result is named by the section the user wrote."""
    try:
        return make()
    except InputError as err:
        raise InputError(f"lubricant: the kinematic viscosity, temperature and density "
                         f"given make an oil out of range ({err}).") from None


def _geometry(kind: str, values: dict[str, Any], data: dict) -> BearingGeometry:
    """The bore of [bearing], checked against the type's limits."""
    def v(key: str) -> Any:
        return values[f"bearing.{key}"]

    L, D, c = v("length"), v("diameter"), v("clearance")
    if not c < 0.05 * D:
        raise InputError(f"bearing.clearance: {quote(raw_value(data, 'bearing.clearance'))} is out "
                         f"of range; expected a length below 0.05 D = "
                         f"{format_quantity(0.05 * D, 'mm')} (c/D < 0.05).")
    if kind == "plain":
        return BearingGeometry.plain(L, D, c)
    if kind == "wave":
        return _wave(values, data)
    if kind == "partial_arc":
        start, end = v("arc_start"), v("arc_end")
        if not 0 < end - start <= 2 * math.pi + 1e-12:
            raise InputError(f"bearing.arc_end: {quote(raw_value(data, 'bearing.arc_end'))} does "
                             f"not close an arc from arc_start = "
                             f"{quote(raw_value(data, 'bearing.arc_start'))}; expected an angle "
                             f"after arc_start and at most 360 deg beyond it.")
        return BearingGeometry.partial_arc(L, D, c, start, end)
    width, pressure = v("groove_width"), v("supply_pressure")
    count = v("grooves") if kind == "axial_groove" else 2 if kind in GROOVED_TYPES else _LOBES[kind]
    if count * width >= 2 * math.pi:
        what = "grooves" if kind in GROOVED_TYPES else "lobe junctions"
        default = next(f for f in fields_of("bearing") if f.key == "groove_width").default
        written = quote(data["bearing"].get("groove_width", default))
        raise InputError(f"bearing.groove_width: {written} is too wide for {count} {what}; "
                         f"expected {count} x groove_width below 360 deg.")
    if kind in LOBED_TYPES and width == 0 and pressure > 0:
        raise InputError(f"bearing.supply_pressure: "
                         f"{quote(raw_value(data, 'bearing.supply_pressure'))} is given but the "
                         f"{kind} bearing has no grooves; give bearing.groove_width for "
                         f"grooves at the lobe junctions, or leave supply_pressure out.")
    if kind == "axial_groove":
        return BearingGeometry.axial_groove(L, D, c, v("grooves"), width, v("first_groove"),
                                            pressure)
    if kind == "two_axial_groove":
        return BearingGeometry.axial_groove(L, D, c, 2, width, 0.0, pressure)
    preload, offset = v("preload"), v("offset")
    lobed = {"groove_width": width, "supply_pressure": pressure}
    if kind == "offset_halves":
        if offset == 1.0:
            return BearingGeometry.offset_halves(L, D, c, preload, **lobed)
        return BearingGeometry.lobed(L, D, c, 2, preload, offset, first_lobe=-0.5 * math.pi,
                                     name="offset halves", **lobed)
    constructor = {"elliptical": BearingGeometry.elliptical,
                   "three_lobe": BearingGeometry.three_lobe,
                   "four_lobe": BearingGeometry.four_lobe}[kind]
    return constructor(L, D, c, preload, offset=offset, **lobed)

def _wave(values: dict[str, Any], data: dict) -> BearingGeometry:
    """The wave-shaped bore of a ``type = "wave"`` bearing, checked against its limits."""
    def v(key: str) -> Any:
        return values[f"bearing.{key}"]

    c, amplitude, waves, width = v("clearance"), v("amplitude"), v("waves"), v("groove_width")
    if not amplitude < c:
        raise InputError(f"bearing.amplitude: {quote(raw_value(data, 'bearing.amplitude'))} is out "
                         f"of range; expected a length below the clearance c = "
                         f"{format_quantity(c, 'um')} (0 < a_w < c).")
    diverging = math.pi / waves           # from a smallest film to the next largest
    if width > diverging * (1 + 1e-12):
        field = next(f for f in fields_of("bearing") if f.key == "groove_width")
        written = quote(data["bearing"].get("groove_width", field.default_for("wave")))
        raise InputError(f"bearing.groove_width: {written} is too wide for {waves} waves; "
                         f"expected at most the diverging part of a wave, 180 deg / "
                         f"{waves} = {format_quantity(diverging, 'deg')}.")
    return BearingGeometry.wave(v("length"), v("diameter"), c, amplitude, waves,
                                min(width, diverging), v("groove_position"), v("first_max"))

def _node(name: str, raw: int, n_nodes: int) -> int:
    """A node numbered from 1 in the file, checked against the shaft, from 0."""
    if not 1 <= raw <= n_nodes:
        raise InputError(f"{name}: {raw} is out of range; expected a node from 1 to "
                         f"{n_nodes}, the number of nodes of the shaft.")
    return raw - 1


def _shaft(values: dict[str, Any], variants: dict[str, str | None], data: dict) -> Shaft:
    """The shaft of [shaft] in either form, its bore and nodes checked."""
    def v(key: str) -> Any:
        return values[f"shaft.{key}"]

    outer, inner = v("diameter"), v("inner_diameter")
    if not inner < outer:
        raise InputError(f"shaft.inner_diameter: {quote(raw_value(data, 'shaft.inner_diameter'))} "
                         f"is out of range; expected a length below shaft.diameter = "
                         f"{quote(raw_value(data, 'shaft.diameter'))}.")
    material = Material(v("youngs_modulus"), v("density"), poisson_ratio=v("poisson_ratio"))
    if variants["shaft"] == "uniform":
        return Shaft.uniform(v("length"), outer, v("elements"), inner_diameter=inner,
                             material=material)
    nodes, raw = v("nodes"), raw_value(data, "shaft.nodes")
    if len(nodes) < 2:
        raise InputError(f"shaft.nodes: {quote(raw)} has one node; expected at least two "
                         f"axial positions, e.g. {quote(['0 mm', '700 mm'])}.")
    for i in range(1, len(nodes)):
        if not nodes[i] > nodes[i - 1]:
            raise InputError(f"shaft.nodes[{i}]: {quote(raw[i])} is not beyond "
                             f"shaft.nodes[{i - 1}] = {quote(raw[i - 1])}; expected strictly "
                             f"increasing axial positions.")
    return Shaft(np.array(nodes), outer, inner, material)


def _flexible(values: dict[str, Any], variants: dict[str, str | None], data: dict
              ) -> dict[str, Any]:
    """The flexible rotor of [shaft], [[disk]] and [nonlinear_check], as the fields of
    :class:`Design`: fe_rotor, bearing_nodes, unbalance, static_force and nonlinear."""
    shaft = _shaft(values, variants, data)
    n = shaft.nodes.size
    first, second = (_node(f"shaft.bearing_nodes[{i}]", j, n)
                     for i, j in enumerate(values["shaft.bearing_nodes"]))
    if first == second:
        raise InputError(f"shaft.bearing_nodes: {quote(raw_value(data, 'shaft.bearing_nodes'))} "
                         f"names node {first + 1} twice; expected two different nodes, one "
                         f"for each bearing.")
    disks, unbalance, forces = [], [], []
    for i, (entry, raw) in enumerate(zip(values["disk"], data.get("disk", [])), start=1):
        node = _node(f"disk[{i}].node", entry["node"], n)
        outer = entry["diameter"]
        inner = shaft.outer_diameter[0] if entry["inner_diameter"] is None \
            else entry["inner_diameter"]
        if not inner < outer:
            if "inner_diameter" in raw:
                raise InputError(f"disk[{i}].inner_diameter: {quote(raw['inner_diameter'])} "
                                 f"is out of range; expected a length below disk[{i}].diameter "
                                 f"= {quote(raw['diameter'])}.")
            raise InputError(f"disk[{i}].diameter: {quote(raw['diameter'])} is out of range; "
                             f"expected a length above its bore, the shaft diameter "
                             f"{quote(raw_value(data, 'shaft.diameter'))} unless "
                             f"disk[{i}].inner_diameter is given.")
        density = shaft.material[0].density if entry["density"] is None else entry["density"]
        disks.append(Disk.from_geometry(node, outer, entry["length"], inner_diameter=inner,
                                        density=density))
        if entry["unbalance"] > 0:
            unbalance.append(Unbalance(node, entry["unbalance"], entry["unbalance_phase"]))
        forces.append((node, entry["force"]))
    rotor = FERotor(shaft, tuple(disks), alpha=values["shaft.alpha"],
                    beta=values["shaft.beta"])
    static_force = rotor.gravity_force()
    for node, force in forces:
        static_force += rotor.point_force(node, fy=-force)
    return {"fe_rotor": rotor, "bearing_nodes": (first, second),
            "unbalance": tuple(unbalance), "static_force": _read_only(static_force),
            "nonlinear": _nonlinear(values, data, n, first)}


def _nonlinear(values: dict[str, Any], data: dict, n_nodes: int, first_bearing: int
               ) -> NonlinearCheckSettings | None:
    """The runs of [nonlinear_check], checked against the shaft; None when absent."""
    if "nonlinear_check" not in data:
        return None

    def v(key: str) -> Any:
        return values[f"nonlinear_check.{key}"]

    speeds, duration, revolutions, grid = (v(key) for key in ("speeds", "duration",
                                                              "revolutions", "grid"))
    if grid is not None:
        check_film_grid("nonlinear_check.grid", grid)
    if grid is not None and grid[0] < 12:
        raise InputError(f"nonlinear_check.grid[0]: {grid[0]} is out of range; expected at "
                         f"least 12 cells around the circumference.")
    slowest = min(speeds)
    needed = revolutions * 2 * math.pi / slowest
    if needed > duration:
        written = quote(data["nonlinear_check"].get("duration", format_quantity(duration, "s")))
        raise InputError(f"nonlinear_check.revolutions: {revolutions} revolutions at "
                         f"{format_quantity(slowest, 'Hz')} take "
                         f"{format_quantity(needed, 's')}, longer than duration = {written}; "
                         f"expected fewer revolutions or a longer duration.")
    node = first_bearing if v("node") is None else _node("nonlinear_check.node", v("node"),
                                                          n_nodes)
    return NonlinearCheckSettings(speeds, duration, revolutions, node, grid)


def _bearing_spec(values: dict[str, Any], variants: dict[str, str | None], data: dict
                  ) -> BearingSpec:
    """The bearing of [bearing] and [lubricant]: its bore, lubricant and grid checked."""
    kind = variants["bearing"]
    grid = values["bearing.grid"]
    if grid is not None and grid[0] < 8:
        raise InputError(f"bearing.grid[0]: {grid[0]} is out of range; expected at least 8 "
                         f"cells around the circumference.")
    try:
        geometry = _geometry(kind, values, data)
    except InputError as err:
        if str(err).startswith("bearing."):
            raise
        raise InputError(f"bearing: {err}") from None
    fluid = _fluid(variants["lubricant"], values, data)
    if grid is not None:
        check_film_grid("bearing.grid", grid, gas=isinstance(fluid, Gas))
    ambient = values["lubricant.ambient_pressure"] if isinstance(fluid, Gas) else None
    return BearingSpec(kind, geometry, fluid, grid, ambient)


def parse_design(text: str, source: str = "<string>") -> Design:
    """Validate the text of a design file and build the :class:`Design`.

    Nothing is solved: a ``[bearing]`` becomes a :class:`BearingSpec` whose film a
    :class:`stabkit.study.Study` solves; with ``[shaft]`` the FE rotor is built and its
    mean bearing load, half its static force, becomes :attr:`Design.load`.

    Parameters
    ----------
    text : str
        TOML text of the design file.
    source : str
        Where the text came from, kept in :attr:`Design.source` and named in TOML syntax
        errors.

    Returns
    -------
    Design
        The design in SI units.

    Raises
    ------
    InputError
        For invalid TOML (with its line), unknown sections or keys (with a "did you mean"
        hint), missing required keys, wrong units, types or ranges, [bush] without
        [support] or the reverse, a film given in two forms at once, [film] and [bearing]
        together or neither, [rotor] and [shaft] together or neither, [shaft] without an
        oil [bearing], [[disk]] or [nonlinear_check] without [shaft], a [disk] written as
        one table, nodes outside the shaft, keys that the bearing type does not use, keys
        of an oil and a gas in one [lubricant], and a gas without operating.whirl_ratio or
        an oil without operating.load.
    """
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"{source}: invalid TOML: {err}.") from None
    except RecursionError:
        raise InputError(f"{source}: invalid TOML: arrays or tables nested too deeply for "
                         f"a design file.") from None
    return _design(data, source)


def _design(data: dict, source: str) -> Design:
    """The :class:`Design` of a design file's TOML table, checked."""
    check_sections(data)
    values, variants = field_values(data)
    speed = values["operating.speed"]
    whirl_ratio = values["operating.whirl_ratio"]
    rules = {rule: values[f"rules.{rule}"] for rule in RULE_NAMES
             if values[f"rules.{rule}"] is not None}
    limits = {key: values[f"rules.{key}"] for key in LIMIT_NAMES}
    if limits["support_stiffness_ratio_advice"] > limits["support_stiffness_ratio_max"]:
        raise InputError(f"rules.support_stiffness_ratio_advice: "
                         f"{limits['support_stiffness_ratio_advice']:g} is above "
                         f"rules.support_stiffness_ratio_max = "
                         f"{limits['support_stiffness_ratio_max']:g}.")
    flexible: dict[str, Any] = {}
    mass, bearings = values["rotor.mass"], values["rotor.bearings"]
    load, angle = values["operating.load"], values["operating.load_angle"]
    load_field, load_text = "operating.load", quote(data["operating"].get("load"))
    if "shaft" in data:
        flexible = _flexible(values, variants, data)
        mass, bearings = flexible["fe_rotor"].mass, 2
        # the mean bearing reaction: half the total static force, along -y
        load, angle = -0.5 * float(np.sum(flexible["static_force"][1::4])), -0.5 * math.pi
        load_field, load_text = "shaft", (f"the rotor's mean bearing load "
                                          f"{format_quantity(load, 'N')}")
    bearing = _bearing_spec(values, variants, data) if "bearing" in data else None
    film = None if bearing is not None else _film(values, speed, whirl_ratio)
    units = {f.name: display_unit(f) for f in SCHEMA if tolerable(f)}
    tolerances = tuple(Tolerance(*entry, unit=units[entry[0]])
                       for entry in tolerance_values(data, values))
    for tolerance in tolerances:
        _check_band_ends(tolerance, data, source)
    return Design(
        name=values["design.name"], description=values["design.description"],
        rotor_mass=mass, bearings=bearings, speed=speed,
        whirl_ratio=whirl_ratio, film=film,
        bush_mass=values["bush.mass"],
        support_stiffness=_read_only(values["support.stiffness"]),
        support_damping=_read_only(values["support.damping"]),
        map_K_e=values["map.K_e"], map_C_e=values["map.C_e"],
        map_points=values["map.points"], rules=rules, rule_limits=limits, source=source,
        bearing=bearing, load=load, load_angle=angle, load_field=load_field,
        load_text=load_text, speed_range=values["operating.speed_range"],
        operating_range=values["operating.operating_range"], **flexible,
        tolerances=tolerances, file_table=data,
    )


def _varied(table: dict, values: Mapping[str, float], source: str) -> Design:
    """The design of a design file's table (a copy, changed here) with the fields of
    ``values`` set [SI] and no ``[tolerance]``, checked like a design file."""
    table.pop("tolerance", None)
    for name, value in values.items():
        field = next((f for f in SCHEMA if f.name == name and tolerable(f)), None)
        if field is None:
            raise InputError(f"{name}: not a field that can be varied; expected a single "
                             f"physical value as section.key, e.g. bearing.clearance.")
        if field.section not in table:
            raise InputError(f"{name}: the design has no [{field.section}] to vary.")
        if not isinstance(value, numbers.Real) or isinstance(value, bool):
            raise InputError(f"{name}: {quote(value)} is not a number; expected the "
                             f"value in SI units.")
        table[field.section][field.key] = float(value)
    return _design(table, source)


def _check_band_ends(tolerance: Tolerance, data: dict, source: str) -> None:
    """Refuse a distribution at whose ends, the other fields nominal, the design is
    invalid (a clearance band reaching 0.05 D, an ISO VG oil away from 40 degC without its
    viscosity at 100 degC): the ends of a uniform or log-uniform band, or one standard
    deviation either side of the nominal value of a normal distribution (within its
    truncation)."""
    t = tolerance
    if t.distribution == "normal":
        ends, where = (max(t.low, t.nominal - t.sigma), min(t.high, t.nominal + t.sigma)), \
            "one standard deviation from the nominal value"
    else:
        ends, where = (t.low, t.high), "an end of the band"
    for end in ends:
        try:
            _varied(copy.deepcopy(data), {t.field: end}, source)
        except InputError as err:
            raise InputError(f"tolerance.{t.field}: the design is invalid at "
                             f"{format_quantity(end, t.unit)}, {where} "
                             f"({str(err).rstrip('.')}).") from None


def load_design(path: str | os.PathLike) -> Design:
    """Read a design file (UTF-8, with or without a byte-order mark).

    Parameters
    ----------
    path : str or os.PathLike
        Path of a TOML design file; always a path, whatever characters it holds
        (:func:`parse_design` takes the TOML text itself).

    Returns
    -------
    Design
        The design in SI units, with :attr:`Design.source` the path.

    Raises
    ------
    InputError
        When the path is empty, the file cannot be read or the design is invalid (see
        :func:`parse_design`).

    Examples
    --------
    A bundled design, read and validated (nothing is solved while reading):

    >>> from stabkit.examples import bundled_example
    >>> design = load_design(bundled_example("spindle_film_given"))
    >>> design.rotor_mass, design.bearings, design.film.k_direct      # kg, -, N/m
    (0.00667, 2, 472000.0)
    """
    if isinstance(path, str) and not path:      # Path("") would be the current folder
        raise InputError("design file: an empty path was given (an unset variable?).")
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise InputError(f'design file "{path}" not found.') from None
    except UnicodeDecodeError:
        raise InputError(f'design file "{path}" is not UTF-8 text.') from None
    except OSError as err:
        raise InputError(f'design file "{path}" cannot be read ({err.strerror}).') from None
    return parse_design(text, source=str(path))
