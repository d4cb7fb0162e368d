"""A study of a design: the design-point film, the system and the analyses, in one place.

:class:`Study` takes a :class:`~stabkit.design.Design` (read from a file by
:func:`~stabkit.design.load_design`, or built in Python from its value objects) and owns
everything computed from it:

* the film at the design point: the coefficients of ``[film]``, or the
  :class:`~stabkit.bearing.JournalBearing` of ``[bearing]`` solved at the static
  equilibrium under the load (a gas film at the whirl frequency ``whirl_ratio * speed``,
  with the journal centred when there is no load), solved once and shared by the analyses;
* the system: the point mass on its film (:class:`~stabkit.models.RotorBearingSystem`, with
  or without bush and support), the same over speed
  (:class:`~stabkit.speed.SpeedDependentSystem`), or the flexible rotor of ``[shaft]`` on its
  bearings (:class:`~stabkit.flexible.FlexibleSpeedSystem`); the choice between the rigid
  and the flexible rotor is made here only (:attr:`Study.flexible`);
* the analyses, each returning its result dataclass: :meth:`Study.modes`,
  :meth:`Study.check`, :meth:`Study.threshold`, :meth:`Study.map`, :meth:`Study.optimize`
  and :meth:`Study.nonlinear_check`.

:meth:`Study.run` runs the analyses asked for and returns one :class:`StudyResult`: plain
data that pickles (to send to another process) and whose :meth:`StudyResult.to_dict` is
strict JSON. Nothing here draws; the report (:mod:`stabkit.report`) and the command line
(:mod:`stabkit.cli`) render a result.

Examples
--------
>>> from stabkit import Study, load_design
>>> from stabkit.examples import bundled_example
>>> study = Study(load_design(bundled_example("spindle_film_given")))
>>> result = study.run(["check"])
>>> result.check.passed
True
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Iterable, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, fields, replace
from functools import cached_property
from typing import Any

import numpy as np

from .bearing import DEFAULT_GRID, JournalBearing
from .design import Design
from .errors import CapacityExceeded, ConvergenceError, InputError, SearchRangeError
from .fe_films import TRANSIENT_GRID
from .fe_modes import FEModes
from .film.coefficients import FilmCoefficients
from .film.incompressible import Equilibrium
from .flexible import FlexibleSpeedSystem, FlexibleStability, flexible_stability
from .maps import IsoDampingMap
from .models import RotorBearingSystem
from .nonlinear_check import NonlinearCheck, nonlinear_check
from .optimize import SupportDesign, design_support_si
from .progress import progress
from .rules import DesignCheck, GoverningDamping, check_design, rule_box
from .speed import SpeedDependentSystem
from .stability import ModalAnalysis, ThresholdSpeed, modal_analysis, threshold_speed
from .support_advice import MAP_RANGE, RULES_BOX, SupportAdvice, support_advice
from .textout import strict_data
from .threads import one_blas_thread
from .threshold import ThresholdSummary, threshold_summary
from .transient import TransientModel
from .units import format_quantity

__all__ = ["ANALYSES", "FLEXIBLE_MODES", "DesignPoint", "FilmsOverSpeed", "StudyModes", "Study",
           "StudyResult", "run"]

ANALYSES = ("modes", "check", "threshold", "map", "optimize", "nonlinear_check")
"""The analyses a study runs, in the order :meth:`Study.run` runs them."""

FLEXIBLE_MODES = 8
"""Modes of lowest natural frequency that :meth:`Study.modes` keeps for a flexible rotor."""


@dataclass(frozen=True)
class _GasEquilibrium(Equilibrium):
    """The equilibrium of a gas film, with the attitude angle found from the load and the
    journal position (a :class:`~stabkit.film.compressible.GasFilmSolution` has no
    attitude angle of its own, which :attr:`Equilibrium.attitude_angle` asks for)."""

    @property
    def attitude_angle(self) -> float:
        """Angle from the load to the line of centres in the direction of rotation [rad]."""
        load_dir = math.atan2(self.load[1], self.load[0])
        ecc_dir = math.atan2(self.eccentricity[1], self.eccentricity[0])
        return (ecc_dir - load_dir + math.pi) % (2 * math.pi) - math.pi


def _with_attitude(eq: Equilibrium) -> Equilibrium:
    """``eq``, as a :class:`_GasEquilibrium` when its film solution has no attitude angle."""
    if hasattr(eq.solution, "attitude_angle"):
        return eq
    return _GasEquilibrium(**{f.name: getattr(eq, f.name) for f in fields(eq)})


@dataclass(frozen=True, eq=False)
class DesignPoint:
    """The film of one bearing at the design point.

    Attributes
    ----------
    film : FilmCoefficients
        Film coefficients at ``speed`` (and, for a gas, at ``whirl_ratio * speed``).
    bearing : JournalBearing or None
        The bearing whose film gave ``film``; None when it was given in ``[film]``.
    equilibrium : Equilibrium or None
        Static equilibrium of the journal under the load (eccentricity, attitude angle,
        Newton diagnostics), at which ``film`` holds; None without a load (a centred gas
        film, or ``[film]``). For a gas its K and C are the static ones (whirl frequency
        0), while ``film`` holds at the whirl frequency.
    """

    film: FilmCoefficients
    bearing: JournalBearing | None = None
    equilibrium: Equilibrium | None = None

    def equilibrium_dict(self) -> dict | None:
        """Plain-Python form (SI) of the static equilibrium; None without one."""
        eq = self.equilibrium
        if eq is None:
            return None
        return {"eccentricity": [float(v) for v in eq.eccentricity],
                "eccentricity_ratio": eq.eccentricity_ratio,
                "attitude_angle": float(eq.attitude_angle), "iterations": int(eq.iterations),
                "residual": float(eq.residual)}


@dataclass(frozen=True, eq=False)
class FilmsOverSpeed:
    """The film coefficients at every speed a threshold analysis solved.

    Attributes
    ----------
    speeds : tuple of float
        Speeds, increasing [rad/s].
    films : tuple of FilmCoefficients
        The film at each speed (of the bearing at ``node`` for a flexible rotor).
    whirl_ratio : float or None
        Whirl frequency / speed at which a gas film's coefficients are taken; None for oil.
    node : int or None
        The bearing node (from 0) of a flexible rotor; None for a point mass.
    """

    speeds: tuple[float, ...]
    films: tuple[FilmCoefficients, ...]
    whirl_ratio: float | None = None
    node: int | None = None

    def to_dict(self) -> dict:
        """Plain-Python form (SI units)."""
        return {"speeds": list(self.speeds), "films": [f.to_dict() for f in self.films],
                "whirl_ratio": self.whirl_ratio,
                "node": None if self.node is None else self.node + 1}


@dataclass(frozen=True, eq=False)
class StudyModes:
    """The modes of a design at its speed.

    Attributes
    ----------
    supported : ModalAnalysis or None
        Modes of the point mass on its film, bush and support; None for a rigid support
        or a flexible rotor.
    rigid : ModalAnalysis or None
        Modes of the point mass on its film in a rigid mount; None for a flexible rotor.
    flexible : FEModes or None
        The :data:`FLEXIBLE_MODES` lowest modes of the flexible rotor on the eight
        coefficients of each bearing; None for a point mass.
    """

    supported: ModalAnalysis | None = None
    rigid: ModalAnalysis | None = None
    flexible: FEModes | None = None

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"supported": None if self.supported is None else self.supported.to_dict(),
                "rigid": None if self.rigid is None else self.rigid.to_dict(),
                "flexible": None if self.flexible is None else [
                    {**m.mode.to_dict(), "frequency_Hz": m.frequency}
                    for m in self.flexible.modes]}


@dataclass(eq=False)
class Study:
    """A design and everything computed from it, each part computed once when asked for.

    Parameters
    ----------
    design : Design
        The design: read by :func:`~stabkit.design.load_design`, or built in Python.

    Examples
    --------
    >>> from stabkit import Study, load_design
    >>> from stabkit.examples import bundled_example
    >>> study = Study(load_design(bundled_example("oil_two_axial_groove")))
    >>> round(study.equilibrium.eccentricity_ratio, 3)
    0.584
    """

    design: Design

    @property
    def flexible(self) -> bool:
        """True for a flexible (FE) rotor in ``[shaft]``, False for a point mass: the one
        place where the rigid and flexible analyses part."""
        return self.design.fe_rotor is not None

    # ------------------------------------------------------------------ the design point

    @cached_property
    def bearing(self) -> JournalBearing | None:
        """The journal bearing of ``[bearing]``; None with ``[film]``."""
        spec = self.design.bearing
        if spec is None:
            return None
        options: dict[str, Any] = {"grid": DEFAULT_GRID if spec.grid is None else spec.grid}
        if spec.is_gas:
            options["ambient_pressure"] = spec.ambient_pressure
        return JournalBearing(spec.geometry, spec.fluid, **options)

    @cached_property
    def point(self) -> DesignPoint:
        """The film at the design point, solved on first use.

        Raises
        ------
        InputError
            When the film cannot be solved at the speed, or the load is more than the
            film carries (named as ``operating.load``, or as ``shaft`` for the mean bearing
            load of a flexible rotor).
        ConvergenceError
            When the equilibrium or film solver stops without an answer, with the field
            most likely responsible in front of its message.
        """
        d = self.design
        if self.bearing is None:
            return DesignPoint(d.film)
        return DesignPoint(*self._solve(self.bearing))

    def _solve(self, bearing: JournalBearing
               ) -> tuple[FilmCoefficients, JournalBearing, Equilibrium | None]:
        """The bearing's film under the design's load (or centred, for a gas without one)."""
        d = self.design
        gas, load, speed = bearing.is_gas, d.load, d.speed
        # a gas film depends on the whirl frequency (required with a gas by the schema); an
        # oil film only records it
        whirl_freq = None if d.whirl_ratio is None else d.whirl_ratio * speed
        where = f"at {format_quantity(speed, 'rpm')}"
        if load is not None:
            where = f"under {d.load_text or format_quantity(load, 'N')} {where}"
        eq = None
        try:
            if load is not None:
                eq = _with_attitude(bearing.equilibrium(tuple(d.load_vector), speed))
            # the same coefficients as bearing.coefficients(speed, whirl_freq, load=load),
            # without a second Newton solve for the equilibrium
            position = (0.0, 0.0) if eq is None else eq.eccentricity
            film = bearing.coefficients(speed, whirl_freq, eccentricity=position)
        except CapacityExceeded as err:          # the load is more than the film carries
            raise InputError(f"{d.load_field}: the bearing finds no static equilibrium "
                             f"{where}: {err}.") from None
        except ConvergenceError as err:          # the solver did not find an answer
            if eq is not None or load is None:
                raise err.at(f"bearing: the {'gas' if gas else 'oil'} film solved {where}"
                             ) from None
            raise err.at(f"{d.load_field}: the bearing's static equilibrium {where}"
                         ) from None
        except InputError as err:
            raise InputError(f"bearing: the film cannot be solved ({err})") from None
        except RuntimeError as err:
            if not gas:
                raise
            # near the bore the gas solver's sparse LU may find its Jacobian singular
            # (scipy raises a plain RuntimeError), on the way to the equilibrium or at it
            if load is None:
                raise InputError(f"bearing: the gas film cannot be solved {where} (the film "
                                 f"solver failed: {err}).") from None
            raise InputError(f"{d.load_field}: the gas film cannot be solved {where} (the "
                             f"film solver failed: {err}); a smaller load keeps the journal "
                             f"further from the bore.") from None
        return film, bearing, eq

    @property
    def film(self) -> FilmCoefficients:
        """Film coefficients of one bearing at the design point."""
        return self.point.film

    @property
    def equilibrium(self) -> Equilibrium | None:
        """Static equilibrium at the design point; None without a load."""
        return self.point.equilibrium

    def design_dict(self) -> dict:
        """The design as read (:meth:`Design.to_dict`) with its solved film: the
        coefficients, the bearing's grid and the equilibrium, and the transient's grid of
        a nonlinear check."""
        out = self.design.to_dict()
        out["film"] = self.film.to_dict()
        if out["bearing"] is not None:
            out["bearing"]["grid"] = [int(n) for n in self.bearing.grid]
        if out["nonlinear_check"] is not None:
            out["nonlinear_check"]["grid"] = list(self._transient_grid)
        items = list(out.items())
        at = list(out).index("load_angle") + 1          # the equilibrium after the load
        return dict(items[:at] + [("equilibrium", self.point.equilibrium_dict())]
                    + items[at:])

    # ------------------------------------------------------------------ the systems

    def system(self) -> RotorBearingSystem:
        """The point mass (mass per bearing) on its film at the design point, with the bush
        and support of the design when it has them."""
        d = self.design
        if d.rigid_support:
            return RotorBearingSystem(d.mass_per_bearing, self.film)
        return RotorBearingSystem(d.mass_per_bearing, self.film, d.bush_mass,
                                  d.support_stiffness, d.support_damping)

    @cached_property
    def speed_system(self) -> SpeedDependentSystem:
        """The point mass, bush and support on the bearing with its film solved at any
        speed: at the equilibrium under the load or, for a gas without a load, with the
        journal centred; a gas film's coefficients are frequency dependent (a fitted
        rational model).

        Raises
        ------
        InputError
            When the film is given in ``[film]``: it holds at one speed only.
        """
        d = self.design
        if self.bearing is None:
            raise InputError(f"{d.source}: a threshold speed needs a [bearing] whose film "
                             "can be solved at every speed; [film] coefficients hold at one "
                             "speed only.")
        where = ({"load": tuple(d.load_vector)} if d.load is not None
                 else {"eccentricity": (0.0, 0.0)})
        return SpeedDependentSystem(self.bearing, d.mass_per_bearing, d.bush_mass,
                                    d.support_stiffness, d.support_damping,
                                    whirl_ratio=d.whirl_ratio or 0.5, **where)

    def _needs_shaft(self, purpose: str = "") -> Design:
        """The design, when it has a flexible rotor (``purpose``: " to integrate in time")."""
        if not self.flexible:
            raise InputError(f"[shaft]: the design has no flexible rotor{purpose}; describe "
                             f"{'the rotor' if purpose else 'it'} in [shaft] instead of "
                             f"[rotor].")
        return self.design

    @cached_property
    def flexible_system(self) -> FlexibleSpeedSystem:
        """The flexible rotor on its two bearings at any speed, the films on the bearing's
        own grid, in their bushes on their supports when the design has them.

        Raises
        ------
        InputError
            When the design has no ``[shaft]``.
        """
        d = self._needs_shaft()
        return FlexibleSpeedSystem(d.fe_rotor, {j: self.bearing for j in d.bearing_nodes},
                                   d.static_force, d.unbalance, self.bearing.grid,
                                   d.bush_mass, d.support_stiffness, d.support_damping,
                                   d.whirl_ratio or 0.5)

    @property
    def _transient_grid(self) -> tuple[int, int]:
        settings = self.design.nonlinear
        return TRANSIENT_GRID if settings is None or settings.grid is None else settings.grid

    def transient_model(self, speed: float, grid: tuple[int, int] | None = None
                        ) -> TransientModel:
        """The flexible rotor on the nonlinear films of its two bearings, for time
        integration.

        Parameters
        ----------
        speed : float
            Shaft speed [rad/s].
        grid : (int, int), optional
            Film grid of the transient; by default ``nonlinear_check.grid``, or
            :data:`~stabkit.fe_films.TRANSIENT_GRID`.

        Returns
        -------
        TransientModel
            The FE rotor at ``speed`` with the bearing at both bearing nodes, the static
            force and the unbalances; with ``[bush]`` and ``[support]``, each film in a bush
            of that mass on that support.

        Raises
        ------
        InputError
            When the design has no ``[shaft]``.
        """
        self._needs_shaft(" to integrate in time")
        return self.flexible_system.transient_model(
            speed, self._transient_grid if grid is None else grid)

    # ------------------------------------------------------------------ the analyses

    def modes(self) -> StudyModes:
        """The modes at the design speed: of the point mass on its support and in a rigid
        mount, or the :data:`FLEXIBLE_MODES` lowest of the flexible rotor on its films."""
        if self.flexible:
            modes = self.flexible_system.at(self.design.speed).modes()
            return StudyModes(flexible=replace(modes, modes=modes.modes[:FLEXIBLE_MODES]))
        system = self.system()
        rigid = modal_analysis(system.rigidly_supported().model())
        supported = None if system.rigid_support else modal_analysis(system.model())
        return StudyModes(supported, rigid)

    @cached_property
    def governing_damping(self) -> GoverningDamping | None:
        """The least-stable damping at the design speed of the design's fullest model,
        which decides its stability: the flexible rotor (FE) on its films, or the point
        mass with a gas film solved over frequency (its fitted impedance); None when that
        is the point mass on the film coefficients of the design point (an oil film or
        ``[film]``)."""
        d = self.design
        if self.flexible:
            modes = self.flexible_system.at(d.speed).modes()
            least = min(modes.modes, key=lambda m: m.mode.damping_ratio).mode
            return GoverningDamping(least.damping_ratio, float(np.max(modes.eigenvalues.real)),
                                    f"the flexible rotor (FE) on "
                                    f"{self.flexible_system.film_model}")
        if self.bearing is not None and self.bearing.is_gas:
            return GoverningDamping.of_modes(
                modal_analysis(self.speed_system.at(d.speed).model()),
                "the point mass on the gas film solved over frequency")
        return None

    @cached_property
    def _check(self) -> DesignCheck:
        d = self.design
        return check_design(self.system(), d.rules, d.map_K_e, d.map_C_e, d.map_points,
                            name=d.name, limits=d.rule_limits,
                            governing=self.governing_damping)

    def check(self) -> DesignCheck:
        """The design rules and the damping at the design point, with the iso-damping map
        when the design has a support (:func:`~stabkit.rules.check_design`).

        The rules' groups and the map are those of the point mass on the film coefficients
        of the design point (for a flexible rotor half its mass on one film at the mean
        bearing load), as the rules are defined; the stability rule takes the damping of
        the design's fullest model (:attr:`governing_damping`)."""
        return self._check

    def map(self) -> IsoDampingMap:
        """The iso-damping map of the support (that of :meth:`check`).

        Raises
        ------
        InputError
            For a rigid support: there is no support to map.
        """
        if self.design.rigid_support:
            raise InputError(f"{self.design.source}: a map needs [bush] and [support] "
                             f"sections.")
        return self._check.map

    def threshold(self, speed_range: tuple[float, float] | None = None, *, points: int = 8,
                  campbell_points: int = 25) -> ThresholdSummary | FlexibleStability:
        """Onset speed of instability, whirl frequency, critical mode and margin.

        Parameters
        ----------
        speed_range : (float, float), optional
            Speeds to search [rad/s]; ``operating.speed_range``, or 0.05 to 3 times the
            design speed.
        points : int
            Starting grid of the threshold search.
        campbell_points : int
            Speeds of the Campbell diagram (with the design speed and the onset added).

        Returns
        -------
        ThresholdSummary or FlexibleStability
            Of the point mass with its film solved over speed and frequency, or of the
            flexible rotor on the eight coefficients of each oil film (the fitted impedance
            of each gas film).
        """
        d = self.design
        speed_range = speed_range or self.speed_range
        with self._search_errors():
            if self.flexible:
                return flexible_stability(self.flexible_system, d.speed, speed_range, points,
                                          campbell_points)
            return threshold_summary(self.speed_system, d.speed, speed_range, points,
                                     campbell_points)

    def onset(self, speed_range: tuple[float, float] | None = None, *,
              points: int = 8) -> ThresholdSpeed:
        """The onset speed of instability alone: the search of :meth:`threshold` without
        its Campbell diagram and design modes (what a tolerance study asks of every sample).

        Parameters
        ----------
        speed_range : (float, float), optional
            Speeds to search [rad/s]; default :attr:`speed_range`.
        points : int
            Starting grid of the search.

        Raises
        ------
        SearchRangeError
            When the design is already unstable at the lowest speed of the range.
        """
        lo, hi = speed_range or self.speed_range
        with self._search_errors():
            if self.flexible:
                with one_blas_thread():
                    return threshold_speed(self.flexible_system.at, (lo, hi), points=points)
            return self.speed_system.threshold((lo, hi), points=points)

    @property
    def speed_range(self) -> tuple[float, float]:
        """Speeds a threshold search covers [rad/s]: ``operating.speed_range``, or 0.05 to
        3 times the design speed."""
        d = self.design
        return d.speed_range or (0.05 * d.speed, 3.0 * d.speed)

    @contextmanager
    def _search_errors(self):
        """A search over speed's errors named by the design's fields."""
        d = self.design
        field = ("operating.speed_range" if d.speed_range else "operating.speed_range "
                 "(by default 0.05 to 3 times operating.speed)")
        try:
            yield
        except SearchRangeError as err:
            raise SearchRangeError(f"{field}: {err}") from None
        except ConvergenceError as err:      # a film at a speed of the search
            raise err.at(field if d.load is None else f"{field} or {d.load_field}") from None

    def films_over_speed(self, threshold: ThresholdSummary | FlexibleStability
                         ) -> FilmsOverSpeed:
        """The film coefficients at the speeds a threshold analysis solved (at the first
        bearing for a flexible rotor)."""
        if self.flexible:
            node = self.design.bearing_nodes[0]
            speeds = threshold.campbell.speeds
            return FilmsOverSpeed(tuple(float(w) for w in speeds),
                                  tuple(threshold.system.at(w).films[node] for w in speeds),
                                  None, node)
        pairs = sorted(self.speed_system.cache.films.items(), key=lambda p: p[0])
        return FilmsOverSpeed(tuple(w for w, _ in pairs), tuple(f for _, (f, _) in pairs),
                              self.speed_system.whirl_ratio if self.bearing.is_gas else None)

    def impedance_fit_error(self) -> float | None:
        """Largest error of the rational fit of the gas-film impedance over the speeds
        solved, relative to its largest value [-]; None without a fitted film."""
        if self.flexible or self.bearing is None or not self.bearing.is_gas:
            return None
        errors = [m.fit_error for _, m in self.speed_system.cache.films.values()
                  if m is not None]
        return max(errors) if errors else None

    def operating_speeds(self, robust: bool = False) -> np.ndarray:
        """The speeds a support is designed for [rad/s]: the design speed, or five across
        ``operating.operating_range`` (0.8 to 1.2 times the speed by default)."""
        d = self.design
        if not robust:
            return np.array([d.speed])
        lo, hi = d.operating_range or (0.8 * d.speed, 1.2 * d.speed)
        return np.linspace(lo, hi, 5)

    def optimize(self, robust: bool = False, within_rules: bool = True) -> SupportDesign:
        """The support of largest certified least-stable damping (convex support design,
        :func:`~stabkit.optimize.design_support_si`).

        Parameters
        ----------
        robust : bool
            One support for the five speeds of :meth:`operating_speeds`, each on the film
            coefficients at the whirl ratio (one polynomial degree for all speeds);
            otherwise the design point.
        within_rules : bool
            Search the rules' box (K_e up to its limit, C_e in its range) rather than the
            map's range.

        Raises
        ------
        InputError
            For a rigid support.
        """
        d = self.design
        if d.rigid_support:
            raise InputError(f"{d.source}: a support design needs [bush] and [support].")
        if robust:
            at = self.speed_system.at
            speeds = self.operating_speeds(robust)
            systems = [replace(at(w), film_model=None)
                       for w in progress(speeds, "films at the operating speeds")]
        else:
            systems = [self.system()]
        k, c = systems[0].film.k_direct, systems[0].film.c_direct
        K, C = rule_box(d.rule_limits) if within_rules else (d.map_K_e, d.map_C_e)
        return design_support_si(systems, (K[0] * k, K[1] * k), (C[0] * c, C[1] * c))

    def support_advice(self, within_rules: bool = True) -> SupportAdvice:
        """Which support is best, in words (:func:`~stabkit.support_advice.support_advice`):
        the support design at the design point within the rules' box (or the map's range),
        against the design's own support and the map.

        Raises
        ------
        InputError
            For a rigid support.
        """
        return self.advice_on(self.optimize(within_rules=within_rules), within_rules)

    def advice_on(self, best: SupportDesign, within_rules: bool = True) -> SupportAdvice:
        """:meth:`support_advice` for a support design already made: with a gas film, the
        damping of the best support with the film solved over frequency beside it."""
        over_frequency = None
        if self.governing_damping is not None and not self.flexible:
            over_frequency = self.damping_over_frequency(best, [self.design.speed])[0]
        return support_advice(self.check(), best, RULES_BOX if within_rules else MAP_RANGE,
                              over_frequency)

    def damping_over_frequency(self, support: SupportDesign, speeds: Sequence[float]
                               ) -> list[float | None]:
        """Least-stable damping ratio of the design on a support at each speed, with the
        film solved over frequency (a gas film's rational model); None at a speed whose
        film has no such model (oil)."""
        out = []
        for w in speeds:
            system = self.speed_system.at(w)
            if system.film_model is None:
                out.append(None)
                continue
            check = modal_analysis(system.with_support(support.k_e, support.c_e).model())
            out.append(check.least_stable.damping_ratio)
        return out

    def nonlinear_check(self, speeds: Sequence[float] | None = None,
                        duration: float | None = None, *, node: int | None = None,
                        revolutions: int | None = None, tolerance: float = 0.1,
                        **simulate) -> NonlinearCheck:
        """The nonlinear check of a flexible rotor (:func:`stabkit.nonlinear_check.
        nonlinear_check`), with the settings of ``[nonlinear_check]`` unless given.

        Parameters
        ----------
        speeds : sequence of float, optional
            Shaft speeds [rad/s].
        duration : float, optional
            Simulated time of each run [s].
        node, revolutions : int, optional
            Node of the orbits (from 0) and the revolutions that make them.
        tolerance : float
            Agreement tolerance [-].
        **simulate
            Further arguments of :meth:`TransientModel.simulate`.

        Raises
        ------
        InputError
            Without ``[nonlinear_check]`` and without speeds and a duration, or without
            ``[shaft]``.
        """
        settings = self.design.nonlinear
        if settings is None and (speeds is None or duration is None):
            raise InputError("the design has no [nonlinear_check]: give the speeds and the "
                             "duration.")
        speeds = settings.speeds if speeds is None else tuple(speeds)
        duration = settings.duration if duration is None else duration
        node = settings.node if node is None and settings is not None else node
        revolutions = (settings.revolutions if settings is not None else 10) \
            if revolutions is None else revolutions
        self._needs_shaft(" to integrate in time")
        return nonlinear_check(self.transient_model, speeds, duration, node=node,
                               revolutions=revolutions, tolerance=tolerance, **simulate)

    def applicable(self) -> tuple[str, ...]:
        """The analyses of :data:`ANALYSES` that the design supports: the check always;
        the threshold with a ``[bearing]``; the map and the support design with a bush and
        support; the nonlinear check with ``[nonlinear_check]``."""
        d = self.design
        out = ["check"]
        if self.flexible or d.bearing is not None:
            out.append("threshold")
        if not d.rigid_support:
            out += ["map", "optimize"]
        if d.nonlinear is not None:
            out.append("nonlinear_check")
        return tuple(out)

    def run(self, analyses: Iterable[str] | None = None, **options: dict) -> StudyResult:
        """Run analyses and keep their results.

        The film at the design point is solved first; the warnings the analyses give
        (a film leaving the laminar regime at some speed, ...) are kept in the result.

        Parameters
        ----------
        analyses : iterable of str, optional
            Names of :data:`ANALYSES`; by default those the design supports
            (:meth:`applicable`).
        **options : dict
            Keyword arguments of an analysis by its name, e.g.
            ``optimize={"robust": True}``.

        Returns
        -------
        StudyResult

        Raises
        ------
        InputError
            For an unknown analysis, or one the design does not support.
        """
        names = self.applicable() if analyses is None else tuple(analyses)
        for name in [*names, *options]:
            if name not in ANALYSES:
                raise InputError(f"unknown analysis {name!r}; the analyses are "
                                 f"{', '.join(ANALYSES)}.")
        t0 = time.perf_counter()
        self.point                                   # its own warnings are not the analyses'
        results: dict[str, Any] = {}
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            for name in ANALYSES:
                if name in names:
                    results[name] = getattr(self, name)(**options.get(name, {}))
        threshold = results.get("threshold")
        return StudyResult(
            design=self.design, design_dict=self.design_dict(), point=self.point,
            modes=results.get("modes"), check=results.get("check"), threshold=threshold,
            films_over_speed=None if threshold is None else self.films_over_speed(threshold),
            impedance_fit_error=self.impedance_fit_error() if "threshold" in results
            else None, map=results.get("map"), optimize=results.get("optimize"),
            support_advice=None if "optimize" not in results else self.advice_on(
                results["optimize"], options.get("optimize", {}).get("within_rules", True)),
            nonlinear_check=results.get("nonlinear_check"),
            warnings=tuple(sorted({str(w.message) for w in caught})),
            elapsed=time.perf_counter() - t0)


def run(design: Design, analyses: Iterable[str] | None = None, **options: dict
        ) -> StudyResult:
    """``Study(design).run(analyses, **options)``: see :meth:`Study.run`.

    Examples
    --------
    The analyses a design asks for, in one picklable result with a strict-JSON form:

    >>> import json
    >>> from stabkit.examples import bundled_example
    >>> result = run(load_design(bundled_example("spindle_film_given")), ["check"])
    >>> result.check.passed
    True
    >>> json.loads(json.dumps(result.to_dict(), allow_nan=False))["check"]["passed"]
    True
    """
    return Study(design).run(analyses, **options)


@dataclass(frozen=True, eq=False)
class StudyResult:
    """The results of a study: plain data that pickles, with a strict-JSON form.

    Attributes
    ----------
    design : Design
        The design studied.
    design_dict : dict
        :meth:`Study.design_dict`: the design with its solved film, in plain Python.
    point : DesignPoint
        The film at the design point.
    modes : StudyModes or None
    check : DesignCheck or None
    threshold : ThresholdSummary or FlexibleStability or None
    films_over_speed : FilmsOverSpeed or None
        The films the threshold analysis solved.
    impedance_fit_error : float or None
        Largest error of the rational fit of a gas film's impedance over those speeds [-].
    map : IsoDampingMap or None
    optimize : SupportDesign or None
    nonlinear_check : NonlinearCheck or None
        The results of the analyses run; None for one not run.
    support_advice : SupportAdvice or None
        Which support is best, in words (:meth:`Study.advice_on` the support design); None
        without the support design.
    warnings : tuple of str
        The warnings the analyses gave, each once.
    elapsed : float
        Wall time of the analyses [s].

    Examples
    --------
    A result pickles, to be sent to another process:

    >>> import pickle
    >>> from stabkit.examples import bundled_example
    >>> result = Study(load_design(bundled_example("spindle_film_given"))).run(["check"])
    >>> pickle.loads(pickle.dumps(result)).check.passed
    True
    """

    design: Design
    design_dict: dict
    point: DesignPoint
    modes: StudyModes | None = None
    check: DesignCheck | None = None
    threshold: ThresholdSummary | FlexibleStability | None = None
    films_over_speed: FilmsOverSpeed | None = None
    impedance_fit_error: float | None = None
    map: IsoDampingMap | None = None
    optimize: SupportDesign | None = None
    nonlinear_check: NonlinearCheck | None = None
    support_advice: SupportAdvice | None = None
    warnings: tuple[str, ...] = ()
    elapsed: float = 0.0

    def to_dict(self) -> dict:
        """Plain-Python form for JSON (SI units, except where a key names its unit), strict:
        a value that is not finite is None, and ``unknown`` lists where and why."""
        parts = {name: getattr(self, name) for name in ("modes", "check", "threshold",
                                                         "films_over_speed", "map",
                                                         "optimize", "nonlinear_check",
                                                         "support_advice")}
        raw = {"design": self.design_dict,
               **{k: None if v is None else v.to_dict() for k, v in parts.items()},
               "impedance_fit_error": self.impedance_fit_error,
               "warnings": list(self.warnings), "elapsed": self.elapsed}
        return strict_data(raw)

